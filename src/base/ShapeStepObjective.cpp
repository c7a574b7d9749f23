#include "crplan/base/detail/ShapeStepObjective.hpp"

#include <ompl/base/samplers/informed/RejectionInfSampler.h>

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
        return motionCost(s1, s2);
    }

    ompl::base::InformedSamplerPtr
    ShapeStepObjective::allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                  unsigned int maxNumberCalls) const
    {
        return std::make_shared<ompl::base::RejectionInfSampler>(probDefn, maxNumberCalls);
    }
} // namespace crplan
