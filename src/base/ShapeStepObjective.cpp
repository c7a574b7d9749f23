#include "crplan/base/detail/ShapeStepObjective.hpp"

#include "crplan/base/detail/BoundedRejectionSampler.hpp"
#include "crplan/base/detail/HeuristicMargin.hpp"

namespace crplan
{
    detail::ShapeStepObjective::ShapeStepObjective(const ompl::base::SpaceInformationPtr &si, std::string description,
                                           detail::ShapeStep step)
        : ompl::base::OptimizationObjective(si)
        , space_(requireShapeStateSpace(*si->getStateSpace(), "objective"))
        , step_(std::move(step))
    {
        description_ = std::move(description);
    }

    ompl::base::Cost detail::ShapeStepObjective::stateCost(const ompl::base::State *) const { return identityCost(); }

    ompl::base::Cost detail::ShapeStepObjective::motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        return ompl::base::Cost(step_(space_.robot(), space_.toShape(s1), space_.toShape(s2)));
    }

    ompl::base::Cost detail::ShapeStepObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                             const ompl::base::State *s2) const
    {
        return ompl::base::Cost(detail::strictlyBelow(motionCost(s1, s2).value()));
    }

    ompl::base::InformedSamplerPtr
    detail::ShapeStepObjective::allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                  unsigned int maxNumberCalls) const
    {
        return detail::allocBoundedRejectionSampler(probDefn, maxNumberCalls);
    }
} // namespace crplan
