#pragma once
// Exact distances from a line segment to solid primitives, the closed-form side of the body's
// clearance (SPEC §5: a capsule of radius r around segment [a, b] clears an obstacle by
// distance(segment, obstacle) − r). Every function returns 0 when the segment touches or enters
// the solid. Box and cylinder forms take the segment in the solid's own frame.
#include <Eigen/Core>

namespace crplan
{
    /// Distance from segment [a, b] to point p.
    double segmentPointDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &p);

    /// The squares of segmentPointDistance and segmentLineDistance (those are their square roots):
    /// a minimum over many segments can be taken squared and rooted once, to the same value.
    double segmentPointDistanceSquared(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &p);
    double segmentLineDistanceSquared(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &point,
                                      const Eigen::Vector3d &direction);

    /// Distance between segments [a, b] and [c, d].
    double segmentSegmentDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                                  const Eigen::Vector3d &d);

    /// Distance from segment [a, b] to the infinite line through `point` along the unit vector `direction`.
    double segmentLineDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &point,
                               const Eigen::Vector3d &direction);

    /// Distance from segment [a, b] to the solid box [−half, half] (axis-aligned, centred at the origin).
    double segmentBoxDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &half);

    /// Distance from segment [a, b] to the solid cylinder of `radius` about the z axis, |z| ≤ halfLength.
    double segmentCylinderDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius,
                                   double halfLength);
} // namespace crplan
