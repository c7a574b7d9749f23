#include "crplan/collision/detail/PrimitiveObstacle.hpp"

#include "crplan/collision/detail/AnalyticDistance.hpp"
#include "crplan/core/detail/HotLoop.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"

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
                double pu, pv, qu, qv;
                across(a.x(), a.y(), a.z(), pu, pv);
                across(b.x(), b.y(), b.z(), qu, qv);
                return std::max(0.0, std::sqrt(segmentOriginDistanceSquared(pu, pv, qu, qv)) - radius_);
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

    void PrimitiveObstacle::lowerClearances(const SampleBatch &batch, double radius, double *out,
                                            std::size_t perLane) const
    {
        const std::size_t lanes = batch.lanes();
        if (type_ == Obstacle::Type::Cylinder && infinite_)
        {
            double squared[SampleBatch::kMaxLanes];
            chainAxisDistanceSquared(batch, squared);
            // The square root is monotonic: the root of the least square is the least root.
            for (std::size_t l = 0; l < lanes; ++l)
            {
                double &best = out[l * perLane + sceneIndex_];
                best = std::min(best, std::max(0.0, std::sqrt(squared[l]) - radius_ - radius));
            }
            return;
        }
        const Eigen::Vector3d grow = Eigen::Vector3d::Constant(radius);
        for (std::size_t l = 0; l < lanes; ++l)
        {
            double &best = out[l * perLane + sceneIndex_];
            Eigen::Vector3d a = batch.point(0, l);
            for (std::size_t k = 1; k < batch.points() && best > 0.0; ++k)
            {
                const Eigen::Vector3d b = batch.point(k, l);
                // As clearance(): the grown capsule's box gap bounds its clearance below (compared
                // squared: no square root for the capsules it rules out).
                const Eigen::Vector3d gap =
                    (a.cwiseMin(b) - grow - bounds_.max()).cwiseMax(bounds_.min() - a.cwiseMax(b) - grow);
                if (gap.cwiseMax(0.0).squaredNorm() < best * best)
                    best = std::min(best, std::max(0.0, distance(a, b) - radius));
                a = b;
            }
        }
    }

    CRPLAN_HOT_LOOP void PrimitiveObstacle::chainAxisDistanceSquared(const SampleBatch &batch, double *squared) const
    {
        // Each point projected across the axis once, four lanes at a time.
        const auto project = [&](std::size_t j, std::size_t l, Lanes4 &u, Lanes4 &v)
        { across(loadLanes(batch.x(j) + l), loadLanes(batch.y(j) + l), loadLanes(batch.z(j) + l), u, v); };
        for (std::size_t l = 0; l < batch.paddedLanes(); l += kLanes4)
        {
            Lanes4 u, v;
            project(0, l, u, v);
            Lanes4 nearest = Lanes4{} + std::numeric_limits<double>::infinity();
            for (std::size_t j = 1; j < batch.points(); ++j)
            {
                Lanes4 pu, pv;
                project(j, l, pu, pv);
                nearest = lanesMin(nearest, segmentOriginDistanceSquared(u, v, pu, pv));
                u = pu;
                v = pv;
            }
            storeLanes(squared + l, nearest);
        }
    }
} // namespace crplan
