#include "crplan/collision/detail/AnalyticDistance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace crplan
{
    namespace
    {
        double clamp01(double t)
        {
            return std::clamp(t, 0.0, 1.0);
        }

        /// Offset of p from its nearest point in the box [−half, half] (zero inside).
        Eigen::Vector3d boxExcess(const Eigen::Vector3d &p, const Eigen::Vector3d &half)
        {
            return p - p.cwiseMax(-half).cwiseMin(half);
        }

        /// Offset of p from its nearest point in the solid cylinder (zero inside).
        Eigen::Vector3d cylinderExcess(const Eigen::Vector3d &p, double radius, double halfLength)
        {
            const double rho = std::hypot(p.x(), p.y());
            const double radial = rho > radius ? 1.0 - radius / rho : 0.0;
            return {p.x() * radial, p.y() * radial, p.z() - std::clamp(p.z(), -halfLength, halfLength)};
        }
    } // namespace

    double detail::segmentPointDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &p)
    {
        const Eigen::Vector3d u = b - a;
        const double uu = u.squaredNorm();
        const double along = (p - a).dot(u);
        // The clamped ends need no division (along/uu would clamp to the same 0 or 1).
        const double t = !(uu > 0.0) || along <= 0.0 ? 0.0 : along >= uu ? 1.0 : clamp01(along / uu);
        return (a + t * u - p).norm();
    }

    double detail::segmentSegmentDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                                  const Eigen::Vector3d &d)
    {
        // Minimise |a + s·u − c − t·v|² over the unit square: the unconstrained optimum for s,
        // clamped, then the best t for it, clamped, then s re-fitted to that t.
        const Eigen::Vector3d u = b - a, v = d - c, w = a - c;
        const double uu = u.squaredNorm(), vv = v.squaredNorm(), uv = u.dot(v);
        const double uw = u.dot(w), vw = v.dot(w);
        if (uu == 0.0)
            return detail::segmentPointDistance(c, d, a);
        if (vv == 0.0)
            return detail::segmentPointDistance(a, b, c);
        const double denominator = uu * vv - uv * uv;
        // Parallel (to rounding): every s gives the same distance once t is fitted.
        double s = denominator > 1e-14 * uu * vv ? clamp01((uv * vw - vv * uw) / denominator) : 0.0;
        double t = (uv * s + vw) / vv;
        if (t < 0.0 || t > 1.0)
        {
            t = clamp01(t);
            s = clamp01((t * uv - uw) / uu);
        }
        return (w + s * u - t * v).norm();
    }

    double detail::segmentBoxDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &half)
    {
        // The squared distance is a sum of per-axis terms max(0, |x_i(t)| − h_i)², quadratic in t
        // between the (at most six) parameters where the segment crosses a face plane: minimise
        // each quadratic piece exactly and keep the best.
        const Eigen::Vector3d u = b - a;
        std::array<double, 8> breaks{};
        std::size_t count = 0;
        const auto insertSorted = [&](double t)
        {
            std::size_t j = count++;
            for (; j > 0 && breaks[j - 1] > t; --j)
                breaks[j] = breaks[j - 1];
            breaks[j] = t;
        };
        insertSorted(0.0);
        insertSorted(1.0);
        for (int i = 0; i < 3; ++i)
            if (u[i] != 0.0)
                for (const double face : {-half[i], half[i]})
                {
                    const double t = (face - a[i]) / u[i];
                    if (t > 0.0 && t < 1.0)
                        insertSorted(t);
                }

        double best = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k + 1 < count; ++k)
        {
            const double lo = breaks[k], hi = breaks[k + 1];
            const Eigen::Vector3d mid = a + 0.5 * (lo + hi) * u;
            double quadratic = 0.0, linear = 0.0; // of the active terms (x_i(t) − face_i)²
            for (int i = 0; i < 3; ++i)
            {
                if (std::abs(mid[i]) <= half[i])
                    continue;
                const double face = mid[i] > 0.0 ? half[i] : -half[i];
                quadratic += u[i] * u[i];
                linear += (a[i] - face) * u[i];
            }
            const double t = quadratic > 0.0 ? std::clamp(-linear / quadratic, lo, hi) : lo;
            best = std::min(best, boxExcess(a + t * u, half).squaredNorm());
        }
        return std::sqrt(best);
    }

    double detail::segmentCylinderDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius, double halfLength)
    {
        // The squared distance to a convex solid is convex and C¹ along the segment, its derivative
        // 2·excess(t)·u monotone: bisect on the derivative's sign (the rim makes the optimum a
        // quartic root, so there is no short closed form).
        const Eigen::Vector3d u = b - a;
        const auto slope = [&](double t) { return cylinderExcess(a + t * u, radius, halfLength).dot(u); };
        double t = 0.0;
        if (slope(0.0) < 0.0)
        {
            if (slope(1.0) <= 0.0)
                t = 1.0;
            else
            {
                double lo = 0.0, hi = 1.0;
                // 2^-50 of the segment: far below the 1e-9 cm the callers resolve.
                for (int i = 0; i < 50; ++i)
                {
                    const double mid = 0.5 * (lo + hi);
                    const double g = slope(mid);
                    if (g == 0.0)
                    {
                        lo = hi = mid;
                        break;
                    }
                    (g < 0.0 ? lo : hi) = mid;
                }
                t = 0.5 * (lo + hi);
            }
        }
        return cylinderExcess(a + t * u, radius, halfLength).norm();
    }
} // namespace crplan
