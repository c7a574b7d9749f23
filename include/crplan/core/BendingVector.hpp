#pragma once
// A section's bending vector b = (κ cos φ, κ sin φ): the coordinates in which docs/path-measures.md interpolates
// curvature. It is a smooth chart where (κ, φ) is not: at κ = 0 every φ names the same straight shape.
#include "crplan/core/Kinematics.hpp"
#include "crplan/core/MotionMode.hpp"

#include <Eigen/Core>

namespace crplan
{
    /// φ mapped to [−π, π); exact (no change) for φ already in that range.
    double wrapAngle(double phi);

    /// (κ cos φ, κ sin φ). Planar (YZ) motion bends along the base y axis only, so there b = (0, κ sin φ):
    /// the signed curvature, and the orthogonal projection of an off-plane shape onto the plane.
    Eigen::Vector2d bendingVector(const SectionShape &shape, MotionMode motion);

    /// Inverse of bendingVector: κ = |b|, φ = atan2(b_y, b_x) in [−π, π); planar: φ = ±π/2 by the sign of
    /// b_y. At b = 0 (straight) φ is `phiIfStraight` (wrapped; planar: +π/2 unless it is negative).
    SectionShape fromBendingVector(double s, const Eigen::Vector2d &bending, MotionMode motion, double phiIfStraight);

    /// The shape a fraction t of the way from `from` to `to` (docs/path-measures.md): s and the bending
    /// vector linear in t; where the interpolated bending vector is exactly zero, φ is from's.
    SectionShape interpolateSection(const SectionShape &from, const SectionShape &to, double t, MotionMode motion);
} // namespace crplan
