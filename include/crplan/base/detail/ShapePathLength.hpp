#pragma once
// Path length in the ShapeStateSpace's metric as an OMPL objective that informed planners
// (InformedRRTstar, BIT*, ABIT*, AIT*) can use: OMPL's direct informed sampler only supports
// Euclidean-like spaces, so informed sampling falls back to rejection sampling here.
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace crplan
{
    class ShapePathLength : public ompl::base::PathLengthOptimizationObjective
    {
    public:
        using ompl::base::PathLengthOptimizationObjective::PathLengthOptimizationObjective;

        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override;
    };
} // namespace crplan
