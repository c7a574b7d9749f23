#include "crplan/base/PlanningContext.hpp"

#include "crplan/base/ArmMotionValidator.hpp"
#include "crplan/base/ArmValidityChecker.hpp"
#include "crplan/base/EndpointGoal.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <ompl/base/ScopedState.h>

namespace crplan
{
    PlanningContext::PlanningContext(Scene scene, PlanningOptions options)
        : scene_(std::move(scene))
        , options_(options)
        , world_(std::make_shared<const CollisionWorld>(scene_, options.body))
        , space_(std::make_shared<ShapeStateSpace>(scene_.robot, scene_.motionMode))
        , si_(std::make_shared<ompl::base::SpaceInformation>(space_))
    {
        // The loader checked the limits; a start, waypoint or goal inside an obstacle is bad input too.
        requireCollisionFree(scene_, [this](const Shape &shape) { return world_->inCollision(shape.data()); });
        space_->setInterpolation(scene_.interpolation);
        si_->setStateValidityChecker(std::make_shared<ArmValidityChecker>(si_, world_));
        si_->setMotionValidator(std::make_shared<ArmMotionValidator>(si_, options.certification, options.rememberMotions));
        si_->setup();
    }

    ompl::base::ProblemDefinitionPtr PlanningContext::problem(const Shape &start, const Points &goal,
                                                              PathObjective objective) const
    {
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si_);
        ompl::base::ScopedState<> s(si_);
        space_->fromShape(start, s.get());
        pdef->addStartState(s);
        pdef->setGoal(std::make_shared<EndpointGoal>(si_, goal, scene_.goalTolerance));
        pdef->setOptimizationObjective(makeObjective(objective, si_));
        return pdef;
    }
} // namespace crplan
