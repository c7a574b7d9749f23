#include "crplan/base/detail/ShapeStepObjective.hpp"

#include "crplan/base/detail/BoundedRejectionSampler.hpp"
#include "crplan/base/detail/HeuristicMargin.hpp"

namespace crplan
{
    ShapeStepObjective::ShapeStepObjective(const ompl::base::SpaceInformationPtr &si, std::string description,
                                           ShapeStep step)
        : ompl::base::OptimizationObjective(si)
        , space_(requireShapeStateSpace(*si->getStateSpace(), "objective"))
        , step_(std::move(step))
    {
        description_ = std::move(description);
    }

    ompl::base::Cost ShapeStepObjective::stateCost(const ompl::base::State *) const { return identityCost(); }

    ompl::base::Cost ShapeStepObjective::motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        return ompl::base::Cost(step_(space_.robot(), space_.toShape(s1), space_.toShape(s2)));
    }

    ompl::base::Cost ShapeStepObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                             const ompl::base::State *s2) const
    {
        return ompl::base::Cost(strictlyBelow(motionCost(s1, s2).value()));
    }

    ompl::base::InformedSamplerPtr
    ShapeStepObjective::allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                  unsigned int maxNumberCalls) const
    {
        return allocBoundedRejectionSampler(probDefn, maxNumberCalls);
    }
} // namespace crplan
