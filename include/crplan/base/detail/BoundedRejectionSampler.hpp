#pragma once
// The informed sampler of crplan's objectives: OMPL's rejection sampler with at most
// kInformedDraws uniform draws per requested sample. BIT* and ABIT* ask for samples with
// unlimited draws and do not check their termination condition while sampling, so a small (or,
// with an inadmissible heuristic, empty) informed set would hang them (docs/planners.md §8).
#include <ompl/base/samplers/InformedStateSampler.h>

namespace crplan::detail
{
    /// OMPL's default draw count per sample of RRT*'s informed sampling (its sample_attempts).
    constexpr unsigned int kInformedDraws = 100;

    /// A RejectionInfSampler making at most min(maxNumberCalls, kInformedDraws) draws per sample:
    /// sampleUniform returns false when none of them lies in the informed set.
    ompl::base::InformedSamplerPtr allocBoundedRejectionSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                unsigned int maxNumberCalls);
} // namespace crplan::detail
