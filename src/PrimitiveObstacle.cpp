#include "crplan/PrimitiveObstacle.hpp"

#include "crplan/AnalyticDistance.hpp"
#include "crplan/HotLoop.hpp"
#include "crplan/ObstacleGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crplan
{
    PrimitiveObstacle::PrimitiveObstacle(const Obstacle &obstacle, std::size_t sceneIndex)
        : type_(obstacle.type)
        , infinite_(!std::isfinite(obstacle.length))
        , toLocal_(obstacleFrame(obstacle).inverse())
        , across_(toLocal_.matrix().topRows<2>())
        , center_(obstacle.center)
        , a_(obstacle.a)
        , b_(obstacle.b)
        , half_(0.5 * obstacle.size)
        , radius_(obstacle.radius)
        , halfLength_(0.5 * obstacle.length)
        , bounds_(obstacleBounds(obstacle))
        , sceneIndex_(sceneIndex)
    {
    }

    bool PrimitiveObstacle::handles(Obstacle::Type type)
    {
        return type != Obstacle::Type::Mesh && type != Obstacle::Type::Octomap;
    }

    double PrimitiveObstacle::distance(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
    {
        switch (type_)
        {
        case Obstacle::Type::Cylinder:
            if (infinite_)
            {
                const Eigen::Vector2d p = across(a), q = across(b);
                return std::max(0.0, std::sqrt(segmentOriginDistanceSquared(p.x(), p.y(), q.x(), q.y())) - radius_);
            }
            return segmentCylinderDistance(toLocal_ * a, toLocal_ * b, radius_, halfLength_);
        case Obstacle::Type::Box:
            return segmentBoxDistance(toLocal_ * a, toLocal_ * b, half_);
        case Obstacle::Type::Sphere:
            return std::max(0.0, segmentPointDistance(a, b, center_) - radius_);
        case Obstacle::Type::Capsule:
            return std::max(0.0, segmentSegmentDistance(a, b, a_, b_) - radius_);
        default:
            return std::numeric_limits<double>::quiet_NaN(); // excluded by handles()
        }
    }

    bool PrimitiveObstacle::touches(BodyQuery &query) const
    {
        const CapsuleChain &body = query.body;
        if (!body.bounds().intersects(bounds_))
            return false;
        for (std::size_t k = 0; k < body.size(); ++k)
            if (body.box(k).intersects(bounds_) && distance(body.start(k), body.end(k)) <= body.radius(k))
                return true;
        return false;
    }

    double PrimitiveObstacle::clearance(BodyQuery &query, double bound) const
    {
        const CapsuleChain &body = query.body;
        double best = bound;
        for (std::size_t k = 0; k < body.size() && best > 0.0; ++k)
            // The grown capsule's box holds its surface: the boxes' gap bounds the clearance below.
            if (boxGap(body.box(k), bounds_) < best)
                best = std::min(best, std::max(0.0, distance(body.start(k), body.end(k)) - body.radius(k)));
        return best;
    }

    void PrimitiveObstacle::clearances(BodyQuery &query, double *out) const
    {
        out[sceneIndex_] = clearance(query, std::numeric_limits<double>::infinity());
    }

    void PrimitiveObstacle::lowerClearances(const Eigen::Vector3d *points, std::size_t count, double radius,
                                            double *out) const
    {
        double &best = out[sceneIndex_];
        if (type_ == Obstacle::Type::Cylinder && infinite_)
        {
            // The square root is monotonic: the root of the least square is the least root.
            best = std::min(best, std::max(0.0, std::sqrt(chainAxisDistanceSquared(points, count)) - radius_ - radius));
            return;
        }
        const Eigen::Vector3d grow = Eigen::Vector3d::Constant(radius);
        for (std::size_t k = 0; k + 1 < count && best > 0.0; ++k)
        {
            const Eigen::Vector3d &a = points[k], &b = points[k + 1];
            // As clearance(): the grown capsule's box gap bounds its clearance below (compared
            // squared: no square root for the capsules it rules out).
            const Eigen::Vector3d gap =
                (a.cwiseMin(b) - grow - bounds_.max()).cwiseMax(bounds_.min() - a.cwiseMax(b) - grow);
            if (gap.cwiseMax(0.0).squaredNorm() < best * best)
                best = std::min(best, std::max(0.0, distance(a, b) - radius));
        }
    }

    CRPLAN_HOT_LOOP double PrimitiveObstacle::chainAxisDistanceSquared(const Eigen::Vector3d *points,
                                                                       std::size_t count) const
    {
        // Each point projected across the axis once, then the segments in blocks of plain arrays,
        // a loop the compiler vectorises; the minimum is taken after it.
        constexpr std::size_t block = 32;
        double x[block], y[block], squared[block];
        double nearest[4];
        std::fill_n(nearest, 4, std::numeric_limits<double>::infinity());
        for (std::size_t first = 0; first + 1 < count; first += block - 1)
        {
            const std::size_t n = std::min(block, count - first);
            for (std::size_t k = 0; k < n; ++k)
            {
                const Eigen::Vector2d q = across(points[first + k]);
                x[k] = q.x();
                y[k] = q.y();
            }
            for (std::size_t k = 0; k + 1 < n; ++k)
                squared[k] = segmentOriginDistanceSquared(x[k], y[k], x[k + 1], y[k + 1]);
            // Four running minima: independent comparisons instead of one chain of them.
            for (std::size_t k = 0; k + 1 < n; ++k)
                nearest[k % 4] = std::min(nearest[k % 4], squared[k]);
        }
        return std::min(std::min(nearest[0], nearest[1]), std::min(nearest[2], nearest[3]));
    }
} // namespace crplan
