#include "crplan/core/BendingVector.hpp"

#include <cmath>

namespace crplan
{
    double wrapAngle(double phi)
    {
        // IEEE remainder is exact and leaves |φ| < π untouched; it yields [−π, π], so fold +π over.
        const double wrapped = std::remainder(phi, 2.0 * M_PI);
        return wrapped >= M_PI ? wrapped - 2.0 * M_PI : wrapped;
    }

    Eigen::Vector2d bendingVector(const SectionShape &shape, MotionMode motion)
    {
        if (motion == MotionMode::PlanarYZ)
            return {0.0, shape.kappa * std::sin(shape.phi)};
        return {shape.kappa * std::cos(shape.phi), shape.kappa * std::sin(shape.phi)};
    }

    SectionShape fromBendingVector(double s, const Eigen::Vector2d &bending, MotionMode motion, double phiIfStraight)
    {
        if (motion == MotionMode::PlanarYZ)
        {
            const double signedKappa = bending.y();
            const bool negative = signedKappa < 0.0 || (signedKappa == 0.0 && phiIfStraight < 0.0);
            return {s, std::abs(signedKappa), negative ? -M_PI / 2.0 : M_PI / 2.0};
        }
        if (bending.x() == 0.0 && bending.y() == 0.0)
            return {s, 0.0, wrapAngle(phiIfStraight)};
        return {s, std::hypot(bending.x(), bending.y()), wrapAngle(std::atan2(bending.y(), bending.x()))};
    }

    SectionShape interpolateSection(const SectionShape &from, const SectionShape &to, double t, MotionMode motion)
    {
        const Eigen::Vector2d a = bendingVector(from, motion);
        const Eigen::Vector2d bend = a + (bendingVector(to, motion) - a) * t;
        return fromBendingVector(from.s + (to.s - from.s) * t, bend, motion, from.phi);
    }
} // namespace crplan
