#pragma once
// Best-first search over the potential planners' end-point lattice: the non-greedy variant the
// thesis names as the next step (SPEC §6) — a priority queue on potential and a visited set, so a
// local minimum is left by backing up to the next-best open configuration.
#include "crplan/planners/PotentialPlanner.hpp"

namespace crplan
{
    /// Weighted A* on the lattice. Priority f = g + w·U: U is eq. 48's total potential in raw units
    /// (α·U_attr + β·U_limit + λ·U_obs, attractive eq. 50 by default, so U is in cm), g the path's
    /// length so far, Σ_i ‖Δp_i‖ over its lattice moves (the eq. 50 metric), w = `heuristic_weight`.
    /// With β = λ = 0, U is a consistent lower bound on the remaining length; g is what lets the
    /// search back out of a basin of U (a pure U priority must flood the whole basin first). Equal
    /// priorities go to the lower potential, then to the configuration found first. Motions are
    /// checked lazily, when a configuration is expanded (or accepted as the goal).
    class BestFirstPotential : public PotentialPlanner
    {
    public:
        BestFirstPotential(const ompl::base::SpaceInformationPtr &si, PlanningContextPtr context);

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;

        std::size_t expansions() const { return expansions_; }
        std::size_t evaluations() const { return evaluations_; }

    private:
        double heuristicWeight_{16.0};
        std::size_t expansions_{0}, evaluations_{0};
    };
} // namespace crplan
