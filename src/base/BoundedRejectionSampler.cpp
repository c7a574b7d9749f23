#include "crplan/base/detail/BoundedRejectionSampler.hpp"

#include <ompl/base/samplers/informed/RejectionInfSampler.h>

#include <algorithm>

namespace crplan
{
    ompl::base::InformedSamplerPtr detail::allocBoundedRejectionSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                unsigned int maxNumberCalls)
    {
        return std::make_shared<ompl::base::RejectionInfSampler>(probDefn, std::min(maxNumberCalls, detail::kInformedDraws));
    }
} // namespace crplan
