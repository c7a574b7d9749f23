#pragma once
// How far crplan's objectives keep their heuristic motion costs below the true costs. OMPL 1.5.2's
// BIT* and ABIT* prune the goal vertex of their current solution when the heuristic through it
// equals the solution's cost, as it does for a direct start–goal motion under an exact heuristic,
// and then crash walking the pruned solution (ompl/ompl#949, fixed in OMPL 1.7); docs/planners.md §8.
namespace crplan::detail
{
    /// Relative margin: far above rounding, far below anything a planner's ordering would notice.
    constexpr double kHeuristicMargin = 1e-6;

    /// A lower bound on `cost` (>= 0) that is strictly below it when it is positive.
    inline double strictlyBelow(double cost) { return cost * (1.0 - kHeuristicMargin); }
} // namespace crplan::detail
