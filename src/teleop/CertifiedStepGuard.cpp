#include "crplan/teleop/CertifiedStepGuard.hpp"

namespace crplan
{
    CertifiedStepGuard::CertifiedStepGuard(const Robot &robot, MotionMode motion, ShapeInterpolation interpolation,
                                           unsigned samplesPerSection, ShapeExcess excess)
        : certifier_(robot, motion, interpolation, samplesPerSection, std::move(excess))
    {
    }

    bool CertifiedStepGuard::accepts(const Shape &from, const Shape &to) const
    {
        return certifier_.certifies(from.data(), to.data());
    }
} // namespace crplan
