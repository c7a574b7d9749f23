#pragma once
// Best-first search over the potential planners' end-point lattice: the non-greedy variant the
// thesis names as the next step (SPEC §6) — a priority queue on potential and a visited set, so a
// local minimum is left by backing up to the next-best open configuration.
#include "crplan/planners/PotentialPlanner.hpp"

namespace crplan
{
    /// Priority: eq. 48's weighted sum with each term rescaled by the min/max of eq. 58-60 taken once
    /// over the start's neighbourhood and then frozen, so priorities stay comparable across the
    /// whole search (per-neighbourhood normalisation would not be). Default lattice: axis (6n
    /// neighbours per expansion).
    class BestFirstPotential : public PotentialPlanner
    {
    public:
        BestFirstPotential(const ompl::base::SpaceInformationPtr &si, PlanningContextPtr context);

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;

        std::size_t expansions() const { return expansions_; }
        std::size_t evaluations() const { return evaluations_; }

    private:
        std::size_t expansions_{0}, evaluations_{0};
    };
} // namespace crplan
