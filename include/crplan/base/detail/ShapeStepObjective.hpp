#pragma once
// An additive OMPL objective whose motion cost is a step measure between the two configurations
// (e.g. η1's workspaceStep or η4's actuatorStep, docs/path-measures.md), so a path's cost is that measure of
// the path. The step must be a metric on configurations (triangle inequality), which makes the
// direct step an admissible heuristic for any motion.
#include "crplan/base/ShapeStateSpace.hpp"

#include <ompl/base/OptimizationObjective.h>

#include <functional>

namespace crplan::detail
{
    using ShapeStep = std::function<double(const Robot &robot, const Shape &a, const Shape &b)>;

    class ShapeStepObjective : public ompl::base::OptimizationObjective
    {
    public:
        /// `si`'s state space must be a ShapeStateSpace; throws InputError otherwise.
        ShapeStepObjective(const ompl::base::SpaceInformationPtr &si, std::string description, ShapeStep step);

        /// 0: the measure lives on motions only.
        ompl::base::Cost stateCost(const ompl::base::State *state) const override;
        ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        /// The step less the margin of HeuristicMargin.hpp.
        ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        /// Bounded rejection sampling (BoundedRejectionSampler.hpp): OMPL's direct informed samplers need a
        /// Euclidean-like space.
        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override;

    private:
        const ShapeStateSpace &space_;
        ShapeStep step_;
    };
} // namespace crplan::detail
