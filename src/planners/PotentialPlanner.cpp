#include "crplan/planners/PotentialPlanner.hpp"

#include "crplan/base/ArmValidityChecker.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

namespace crplan
{
    PotentialPlanner::PotentialPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                                       PotentialPlannerSettings defaults)
        : ompl::base::Planner(si, name)
        , space_(requireShapeStateSpace(*si->getStateSpace(), name))
        , settings_(std::move(defaults))
    {
        specs_.approximateSolutions = true;
        declarePotentialParams(*this, settings_);
    }

    PotentialPlanner::~PotentialPlanner()
    {
        freePath();
    }

    void PotentialPlanner::freePath()
    {
        for (auto *s : path_)
            si_->freeState(s);
        path_.clear();
    }

    void PotentialPlanner::clear()
    {
        Planner::clear();
        freePath();
        stopReason_.clear();
    }

    void PotentialPlanner::setup()
    {
        // The validity checker may be set after construction but must be there by now: a missing one
        // is reported before the first solve() (which takes the checker in force then), and before
        // SpaceInformation::setup() would put an all-valid one in its place.
        const CollisionWorld &obstacles = requireArmValidityChecker(*si_, getName()).world();
        Planner::setup();
        // The clearance term reads the octomaps' and meshes' distance fields (docs/potentials.md §4.4):
        // built, or read from the cache, here and not at the first solve(), so that their cost never
        // counts against a solve's time limit and the path is the same whatever the cache holds.
        if (!settings_.thesisCompat)
            obstacles.distanceFields();
    }

    const CollisionWorld &PotentialPlanner::world() const
    {
        return requireArmValidityChecker(*si_, getName()).world();
    }

    ompl::base::PlannerStatus PotentialPlanner::report(const std::vector<const Candidate *> &configurations,
                                                       const PotentialField &field, const PotentialProblem &problem)
    {
        freePath();
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        path->append(pdef_->getStartState(0));
        for (const Candidate *c : configurations)
        {
            ompl::base::State *s = si_->allocState();
            space_.fromShape(c->shape, s);
            path_.push_back(s);
            path->append(s);
        }
        const Points &last = configurations.empty() ? problem.start.xyz : configurations.back()->xyz;
        const double distance = field.goalDistance(last);
        const bool exact = distance <= problem.tolerance;
        pdef_->addSolutionPath(path, !exact, exact ? 0.0 : distance, getName());
        return {true, !exact};
    }

    MotionCheck PotentialPlanner::motionCheck() const
    {
        if (settings_.thesisCompat)
            return {};
        return [this](const Candidate &from, const Candidate &to)
        {
            ompl::base::ScopedState<> a(si_), b(si_);
            space_.fromShape(from.shape, a.get());
            space_.fromShape(to.shape, b.get());
            return si_->checkMotion(a.get(), b.get());
        };
    }

    void PotentialPlanner::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (!pdef_ || pdef_->getStartStateCount() == 0)
            return;
        const ompl::base::State *previous = pdef_->getStartState(0);
        data.addStartVertex(ompl::base::PlannerDataVertex(previous));
        for (const auto *s : path_)
        {
            data.addEdge(ompl::base::PlannerDataVertex(previous), ompl::base::PlannerDataVertex(s));
            previous = s;
        }
    }
} // namespace crplan
