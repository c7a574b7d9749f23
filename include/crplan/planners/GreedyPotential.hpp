#pragma once
// The thesis' greedy potential-field planner (docs/potentials.md, docs/planners.md) as an OMPL planner.
#include "crplan/planners/GreedyWalk.hpp"
#include "crplan/planners/PotentialPlanner.hpp"

namespace crplan
{
    /// One leg: from the problem's start towards its EndpointGoal, walking the lattice greedily
    /// until a stop rule of docs/planners.md fires. Exact when the last configuration is within the goal
    /// tolerance, approximate (with its goal distance) otherwise.
    class GreedyPotential : public PotentialPlanner
    {
    public:
        /// `si` must be over a ShapeStateSpace (else InputError). The rest is found through `si`
        /// and the problem definition at setup() and solve() (PotentialPlanner, docs/planners.md
        /// §5), so this is all an ompl::base::PlannerAllocator has to call.
        explicit GreedyPotential(const ompl::base::SpaceInformationPtr &si);

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;

        /// Outcome of the last solve().
        GreedyStop lastStop() const { return lastStop_; }
        std::size_t iterations() const { return iterations_; }
        std::size_t evaluations() const { return evaluations_; }

    private:
        GreedyStop lastStop_{GreedyStop::NoMove};
        std::size_t iterations_{0}, evaluations_{0};
    };
} // namespace crplan
