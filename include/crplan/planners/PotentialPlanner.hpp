#pragma once
// What the lattice potential planners share: their settings, where they find their problem, the
// path they found, and how it is reported to OMPL (exact or approximate, truthfully).
#include "crplan/planners/GreedyWalk.hpp"
#include "crplan/planners/PotentialPlannerSettings.hpp"

#include <ompl/base/Planner.h>

namespace crplan
{
    /// A plain OMPL planner (docs/planners.md §5): it needs nothing but the SpaceInformation and
    /// the problem definition. The robot and motion mode are the ShapeStateSpace's, the obstacles
    /// the CollisionWorld of the SpaceInformation's ArmValidityChecker, the start the problem's one
    /// start state and the target its EndpointGoal (end-points and tolerance).
    class PotentialPlanner : public ompl::base::Planner
    {
    public:
        ~PotentialPlanner() override;

        /// Throws InputError when the SpaceInformation has no ArmValidityChecker. Builds the
        /// CollisionWorld's distance fields when the obstacle term reads them (not thesis_compat), so
        /// that a solve's time limit is the search's alone.
        void setup() override;
        void clear() override;
        /// The start and the found configurations as a chain.
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /// Which stop rule ended the last solve() (docs/planners.md §2 and §4), e.g. "no move" or
        /// "goal reached"; empty before the first.
        const std::string &stopReason() const { return stopReason_; }

        PotentialPlannerSettings &settings() { return settings_; }
        const PotentialPlannerSettings &settings() const { return settings_; }

    protected:
        /// Throws InputError when `si` is not over a ShapeStateSpace.
        PotentialPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                         PotentialPlannerSettings defaults);

        /// The obstacles: the collision world of the ArmValidityChecker set on the SpaceInformation
        /// now (it may be replaced between solves); throws InputError when there is none.
        const CollisionWorld &world() const;

        /// Stores `configurations` (after the start) as the path, adds it to the problem as exact
        /// when its last configuration is within the goal tolerance, else approximate with that
        /// goal distance, and returns the matching status.
        ompl::base::PlannerStatus report(const std::vector<const Candidate *> &configurations,
                                         const PotentialField &field, const PotentialProblem &problem);

        /// The space information's motion validator between two lattice configurations; empty in
        /// thesis_compat mode, which, like the thesis, checks configurations only.
        MotionCheck motionCheck() const;

        const ShapeStateSpace &space_;
        PotentialPlannerSettings settings_;
        std::string stopReason_;

    private:
        void freePath();
        std::vector<ompl::base::State *> path_;
    };
} // namespace crplan
