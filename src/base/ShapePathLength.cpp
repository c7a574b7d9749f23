#include "crplan/base/detail/ShapePathLength.hpp"

#include <ompl/base/samplers/informed/RejectionInfSampler.h>

namespace crplan
{
    ompl::base::InformedSamplerPtr
    ShapePathLength::allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                               unsigned int maxNumberCalls) const
    {
        return std::make_shared<ompl::base::RejectionInfSampler>(probDefn, maxNumberCalls);
    }
} // namespace crplan
