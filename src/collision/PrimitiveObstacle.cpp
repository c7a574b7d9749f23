#include "crplan/collision/detail/PrimitiveObstacle.hpp"

#include "crplan/collision/detail/AnalyticDistance.hpp"
#include "crplan/core/detail/HotLoop.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace crplan
{
    namespace
    {
        /// Half extents of the solid's box in its own frame (obstacleFrame: centred, a round
        /// solid's axis along z).
        Eigen::Vector3d localHalfExtents(const Obstacle &o)
        {
            switch (o.type)
            {
            case Obstacle::Type::Box:
                return 0.5 * o.size;
            case Obstacle::Type::Cylinder:
                return {o.radius, o.radius, 0.5 * o.length};
            case Obstacle::Type::Capsule:
                return {o.radius, o.radius, 0.5 * (o.b - o.a).norm() + o.radius};
            default: // a sphere
                return Eigen::Vector3d::Constant(o.radius);
            }
        }
    } // namespace

    detail::PrimitiveObstacle::PrimitiveObstacle(const Obstacle &obstacle, std::size_t sceneIndex)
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
        , localHalf_(localHalfExtents(obstacle))
        , bounds_(obstacleBounds(obstacle))
        , sceneIndex_(sceneIndex)
    {
    }

    bool detail::PrimitiveObstacle::handles(Obstacle::Type type)
    {
        return type != Obstacle::Type::Mesh && type != Obstacle::Type::Octomap;
    }

    double detail::PrimitiveObstacle::distance(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
    {
        switch (type_)
        {
        case Obstacle::Type::Cylinder:
            if (infinite_)
            {
                double pu, pv, qu, qv;
                across(a.x(), a.y(), a.z(), pu, pv);
                across(b.x(), b.y(), b.z(), qu, qv);
                return std::max(0.0, std::sqrt(detail::segmentOriginDistanceSquared(pu, pv, qu, qv)) - radius_);
            }
            return detail::segmentCylinderDistance(toLocal_ * a, toLocal_ * b, radius_, halfLength_);
        case Obstacle::Type::Box:
            return detail::segmentBoxDistance(toLocal_ * a, toLocal_ * b, half_);
        case Obstacle::Type::Sphere:
            return std::max(0.0, detail::segmentPointDistance(a, b, center_) - radius_);
        case Obstacle::Type::Capsule:
            return std::max(0.0, detail::segmentSegmentDistance(a, b, a_, b_) - radius_);
        default:
            return std::numeric_limits<double>::quiet_NaN(); // excluded by handles()
        }
    }

    bool detail::PrimitiveObstacle::touches(detail::BodyQuery &query) const
    {
        const detail::CapsuleChain &body = query.body;
        if (!body.bounds().intersects(bounds_))
            return false;
        for (std::size_t k = 0; k < body.size(); ++k)
            if (body.box(k).intersects(bounds_) && distance(body.start(k), body.end(k)) <= body.radius(k))
                return true;
        return false;
    }

    double detail::PrimitiveObstacle::clearance(detail::BodyQuery &query, double bound) const
    {
        const detail::CapsuleChain &body = query.body;
        double best = bound;
        for (std::size_t k = 0; k < body.size() && best > 0.0; ++k)
            // The grown capsule's box holds its surface: the boxes' gap bounds the clearance below.
            if (boxGap(body.box(k), bounds_) < best)
                best = std::min(best, std::max(0.0, distance(body.start(k), body.end(k)) - body.radius(k)));
        return best;
    }

    void detail::PrimitiveObstacle::clearances(detail::BodyQuery &query, double *out) const
    {
        out[sceneIndex_] = clearance(query, std::numeric_limits<double>::infinity());
    }

    void detail::PrimitiveObstacle::lowerClearances(const SampleBatch &batch, double radius, double *out,
                                            std::size_t perLane) const
    {
        const std::size_t lanes = batch.lanes();
        // Each lane's capsule radii: its arc chords' (grown by the sagitta), its dead length's.
        double arcRadius[SampleBatch::kMaxLanes], deadRadius[SampleBatch::kMaxLanes];
        for (std::size_t l = 0; l < batch.paddedLanes(); ++l)
        {
            arcRadius[l] = radius + batch.sagitta(l);
            deadRadius[l] = radius;
        }
        if (type_ == Obstacle::Type::Cylinder && infinite_)
        {
            double arc[SampleBatch::kMaxLanes], dead[SampleBatch::kMaxLanes];
            chainAxisDistanceSquared(batch, 1, batch.arcSegments() + 1, arc);
            chainAxisDistanceSquared(batch, batch.arcSegments() + 1, batch.points(), dead);
            // The square root is monotonic: the root of the least square is the least root.
            for (std::size_t l = 0; l < lanes; ++l)
            {
                double &best = out[l * perLane + sceneIndex_];
                best = std::min(best, std::max(0.0, std::sqrt(arc[l]) - radius_ - arcRadius[l]));
                best = std::min(best, std::max(0.0, std::sqrt(dead[l]) - radius_ - deadRadius[l]));
            }
            return;
        }
        double best[SampleBatch::kMaxLanes];
        for (std::size_t l = 0; l < batch.paddedLanes(); ++l) // padded lanes repeat the last real one
            best[l] = out[std::min(l, lanes - 1) * perLane + sceneIndex_];
        LocalPoints local[2];
        toLocal(batch, 0, local[0]);
        for (std::size_t k = 1; k < batch.points(); ++k)
        {
            const double *radii = k <= batch.arcSegments() ? arcRadius : deadRadius;
            toLocal(batch, k, local[k % 2]);
            const std::uint32_t near = gapMask(local[(k - 1) % 2], local[k % 2], batch.paddedLanes(), radii, best);
            for (std::size_t l = 0; l < lanes; ++l)
                if (near >> l & 1u)
                    best[l] = std::min(best[l],
                                       std::max(0.0, distance(batch.point(k - 1, l), batch.point(k, l)) - radii[l]));
        }
        for (std::size_t l = 0; l < lanes; ++l)
            out[l * perLane + sceneIndex_] = best[l];
    }

    CRPLAN_HOT_LOOP void detail::PrimitiveObstacle::toLocal(const SampleBatch &batch, std::size_t j, LocalPoints &local) const
    {
        const Eigen::Matrix3d &rotation = toLocal_.linear();
        const Eigen::Vector3d &shift = toLocal_.translation();
        for (std::size_t l = 0; l < batch.paddedLanes(); l += kLanes4)
        {
            const Lanes4 x = loadLanes(batch.x(j) + l), y = loadLanes(batch.y(j) + l), z = loadLanes(batch.z(j) + l);
            for (int r = 0; r < 3; ++r)
                storeLanes(local[r] + l, rotation(r, 0) * x + rotation(r, 1) * y + rotation(r, 2) * z + shift[r]);
        }
    }

    CRPLAN_HOT_LOOP std::uint32_t detail::PrimitiveObstacle::gapMask(const LocalPoints &a, const LocalPoints &b,
                                                             std::size_t paddedLanes, const double *radii,
                                                             const double *best) const
    {
        // In the obstacle's frame, the gap between the grown capsule's box and the solid's box
        // bounds its clearance below: tight for a box, and for tilted round solids far tighter
        // than the world's boxes. Compared squared: no square root for the capsules it rules out.
        const Lanes4 zero{};
        std::uint32_t near = 0;
        for (std::size_t l = 0; l < paddedLanes; l += kLanes4)
        {
            Lanes4 gapSquared = zero;
            const Lanes4 radius = loadLanes(radii + l);
            for (int r = 0; r < 3; ++r)
            {
                const Lanes4 p = loadLanes(a[r] + l), q = loadLanes(b[r] + l);
                const Lanes4 above = lanesMin(p, q) - radius - localHalf_[r];
                const Lanes4 below = -localHalf_[r] - lanesMax(p, q) - radius;
                const Lanes4 gap = lanesMax(lanesMax(above, below), zero);
                gapSquared += gap * gap;
            }
            const Lanes4 least = loadLanes(best + l);
            const auto closer = gapSquared < least * least;
            for (unsigned i = 0; i < kLanes4; ++i)
                near |= std::uint32_t(closer[i] != 0) << (l + i);
        }
        return near;
    }

    CRPLAN_HOT_LOOP void detail::PrimitiveObstacle::chainAxisDistanceSquared(const SampleBatch &batch, std::size_t first,
                                                                     std::size_t end, double *squared) const
    {
        // Each point projected across the axis once, four lanes at a time.
        const auto project = [&](std::size_t j, std::size_t l, Lanes4 &u, Lanes4 &v)
        { across(loadLanes(batch.x(j) + l), loadLanes(batch.y(j) + l), loadLanes(batch.z(j) + l), u, v); };
        for (std::size_t l = 0; l < batch.paddedLanes(); l += kLanes4)
        {
            Lanes4 u, v;
            project(first - 1, l, u, v);
            Lanes4 nearest = Lanes4{} + std::numeric_limits<double>::infinity();
            for (std::size_t j = first; j < end; ++j)
            {
                Lanes4 pu, pv;
                project(j, l, pu, pv);
                nearest = lanesMin(nearest, detail::segmentOriginDistanceSquared(u, v, pu, pv));
                u = pu;
                v = pv;
            }
            storeLanes(squared + l, nearest);
        }
    }
} // namespace crplan
