#include "crplan/teleop/CertifiedStepGuard.hpp"

namespace crplan
{
    CertifiedStepGuard::CertifiedStepGuard(MotionCertifier certifier)
        : certifier_(std::move(certifier))
    {
    }

    bool CertifiedStepGuard::accepts(const Shape &from, const Shape &to) const
    {
        return certifier_.certifies(from.data(), to.data());
    }
} // namespace crplan
