#pragma once
// What the lattice potential planners share: their context and settings, the path they found,
// and how it is reported to OMPL (exact or approximate, truthfully).
#include "crplan/planners/GreedyWalk.hpp"
#include "crplan/planners/PotentialPlannerSettings.hpp"

#include <ompl/base/Planner.h>

namespace crplan
{
    class PotentialPlanner : public ompl::base::Planner
    {
    public:
        ~PotentialPlanner() override;

        void clear() override;
        /// The start and the found configurations as a chain.
        void getPlannerData(ompl::base::PlannerData &data) const override;

        PotentialPlannerSettings &settings() { return settings_; }
        const PotentialPlannerSettings &settings() const { return settings_; }

    protected:
        PotentialPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name, PlanningContextPtr context,
                         PotentialPlannerSettings defaults);

        /// Stores `configurations` (after the start) as the path, adds it to the problem as exact
        /// when its last configuration is within the goal tolerance, else approximate with that
        /// goal distance, and returns the matching status.
        ompl::base::PlannerStatus report(const std::vector<const Candidate *> &configurations,
                                         const PotentialField &field, const PotentialProblem &problem);

        /// The space information's motion validator between two lattice configurations; empty in
        /// thesis_compat mode, which, like the thesis, checks configurations only.
        MotionCheck motionCheck() const;

        PlanningContextPtr context_;
        PotentialPlannerSettings settings_;

    private:
        void freePath();
        std::vector<ompl::base::State *> path_;
    };
} // namespace crplan
