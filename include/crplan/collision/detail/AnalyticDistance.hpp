#pragma once
// Exact distances from a line segment to solid primitives, the closed-form side of the body's
// clearance (docs/potentials.md: a capsule of radius r around segment [a, b] clears an obstacle by
// distance(segment, obstacle) − r). Every function returns 0 when the segment touches or enters
// the solid. Box and cylinder forms take the segment in the solid's own frame.
#include "crplan/core/detail/Lanes.hpp"

#include <Eigen/Core>

#include <algorithm>

namespace crplan::detail
{
    /// Distance from segment [a, b] to point p.
    double segmentPointDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &p);

    /// Squared distance from the origin to the planar segment [(ax, ay), (bx, by)]. Seen along an
    /// infinite line, the line is a point and a segment stays a segment: with both ends in
    /// coordinates across the line, this is the squared segment–line distance. Inline and
    /// branch-free, for `double` and for Lanes4.
    template <class T>
    inline T segmentOriginDistanceSquared(const T &ax, const T &ay, const T &bx, const T &by)
    {
        const T ux = bx - ax, uy = by - ay;
        const T uu = ux * ux + uy * uy;
        const T zero{}, one = zero + 1.0;
        // t = clamp(−a·u / u·u, 0, 1), the clamp taken before the division (0 for a point segment).
        const T along = lanesMin(lanesMax(T(-(ax * ux + ay * uy)), zero), uu);
        const T t = along / (uu > zero ? uu : one);
        const T ex = ax + t * ux, ey = ay + t * uy;
        return ex * ex + ey * ey;
    }

    /// Distance between segments [a, b] and [c, d].
    double segmentSegmentDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                                  const Eigen::Vector3d &d);

    /// Distance from segment [a, b] to the solid box [−half, half] (axis-aligned, centred at the origin).
    double segmentBoxDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &half);

    /// Distance from segment [a, b] to the solid cylinder of `radius` about the z axis, |z| ≤ halfLength.
    double segmentCylinderDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius,
                                   double halfLength);
} // namespace crplan::detail
