#pragma once
// Best-first search over the potential planners' end-point lattice: the non-greedy variant the
// thesis names as the next step (docs/planners.md) — a priority queue on potential and a visited set, so a
// local minimum is left by backing up to the next-best open configuration.
#include "crplan/planners/PotentialPlanner.hpp"

namespace crplan
{
    /// Weighted A* on the lattice. Priority f = g + w·U: U is eq. 48's total potential in raw units
    /// (α·U_attr + β·U_limit + λ·U_obs, attractive eq. 50 by default, so U is in cm), g the path's
    /// length so far, Σ_i ‖Δp_i‖ over its lattice moves (the eq. 50 metric), w = `heuristic_weight`
    /// (default 16). With β = λ = 0, U is a consistent lower bound on the remaining length.
    /// Equal priorities go to the lower potential, then to the configuration found first. Motions
    /// are checked lazily, when a configuration is expanded (or accepted as the goal).
    ///
    /// Why not U alone (docs/experiment.md pipe without waypoint): the way under the pipe first raises U above
    /// its start value (the middle end-point has to swing to +y), so a U-ordered search must flood
    /// every configuration below that saddle — nearly all of the 6-D/9-D reachable lattice — before
    /// it backs out; at δ = 1 that is far beyond 200,000 expansions. What makes it affordable: a
    /// coarser lattice (default δ = 6 cm), the 9^n in-plane neighbourhood in planar scenes (its
    /// diagonal moves pass under the pipe where axis moves at δ ≥ 5 do not). g does not cut the
    /// expansions much; it keeps the path short (spatial: 71 states at w = 16, 121 for w → ∞).
    /// Measured figures: benchmarks/README.md.
    class BestFirstPotential : public PotentialPlanner
    {
    public:
        /// `si` must be over a ShapeStateSpace (else InputError). The rest is found through `si`
        /// and the problem definition at setup() and solve() (PotentialPlanner, docs/planners.md
        /// §5), so this is all an ompl::base::PlannerAllocator has to call.
        explicit BestFirstPotential(const ompl::base::SpaceInformationPtr &si);

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;

        std::size_t expansions() const { return expansions_; }
        std::size_t evaluations() const { return evaluations_; }

    private:
        double heuristicWeight_{16.0};
        std::size_t expansions_{0}, evaluations_{0};
    };
} // namespace crplan
