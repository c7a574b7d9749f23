#include "crplan/collision/detail/VoxelObstacle.hpp"

#include "crplan/collision/detail/AnalyticDistance.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"
#include "crplan/collision/detail/OctreeGeometry.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace crplan
{
    namespace
    {
        /// Per-axis distance from capsule k's segment box to a cube (negative where they overlap).
        Eigen::Vector3d axisGaps(const detail::LocalCapsules &local, std::size_t k, const Eigen::Vector3d &center, double half)
        {
            const Eigen::Vector3d &a = local.points[k], &b = local.points[k + 1];
            return (0.5 * (a + b) - center).cwiseAbs() - 0.5 * (b - a).cwiseAbs() - Eigen::Vector3d::Constant(half);
        }

        Eigen::AlignedBox3d cube(const Eigen::Vector3d &center, double half)
        {
            const Eigen::Vector3d h = Eigen::Vector3d::Constant(half);
            return {center - h, center + h};
        }

        /// Lower bound on capsule k's clearance from anything inside the cube.
        double clearanceBound(const detail::LocalCapsules &local, std::size_t k, const Eigen::Vector3d &center, double half)
        {
            return axisGaps(local, k, center, half).cwiseMax(0.0).norm() - local.radius[k];
        }

        double capsuleCubeClearance(const detail::LocalCapsules &local, std::size_t k, const Eigen::Vector3d &center,
                                    double half)
        {
            const double d = detail::segmentBoxDistance(local.points[k] - center, local.points[k + 1] - center,
                                                Eigen::Vector3d::Constant(half));
            return std::max(0.0, d - local.radius[k]);
        }

        /// capsuleCubeClearance(…) ≤ 0, mostly without it: the cube holds its centre and lies within
        /// its half diagonal of it, so the segment's distance to the centre settles most cubes.
        bool capsuleTouchesCube(const detail::LocalCapsules &local, std::size_t k, const Eigen::Vector3d &center, double half)
        {
            const double d = detail::segmentPointDistance(local.points[k], local.points[k + 1], center);
            if (d <= local.radius[k])
                return true;
            if (d > local.radius[k] + std::sqrt(3.0) * half)
                return false;
            return capsuleCubeClearance(local, k, center, half) <= 0.0;
        }
    } // namespace

    detail::VoxelObstacle::VoxelObstacle(const Obstacle &obstacle, std::size_t sceneIndex)
        : tree_(obstacle.octree)
        , toMap_(obstacle.pose.inverse())
        , scale_(obstacle.scale)
        , bounds_(obstacle.octree->getRoot() ? detail::occupiedBounds(*obstacle.octree) : Eigen::AlignedBox3d())
        , sceneIndex_(sceneIndex)
    {
        if (!bounds_.isEmpty())
            bounds_ = transformedBox({scale_ * bounds_.min(), scale_ * bounds_.max()}, obstacle.pose);
    }

    detail::VoxelObstacle::Node detail::VoxelObstacle::root() const
    {
        // The root cube spans keys [0, 2^depth): centred on the origin.
        const double half = 0.5 * tree_->getResolution() * double(1u << tree_->getTreeDepth());
        return {tree_->getRoot(), Eigen::Vector3d::Zero(), half};
    }

    detail::VoxelObstacle::Node detail::VoxelObstacle::child(const Node &parent, unsigned i) const
    {
        // octomap's child index: bit 0 → +x, bit 1 → +y, bit 2 → +z.
        const double half = 0.5 * parent.half;
        const Eigen::Vector3d offset((i & 1) ? half : -half, (i & 2) ? half : -half, (i & 4) ? half : -half);
        return {tree_->getNodeChild(parent.node, i), parent.center + offset, half};
    }

    bool detail::VoxelObstacle::isLeaf(const Node &n) const
    {
        return !tree_->nodeHasChildren(n.node);
    }

    bool detail::VoxelObstacle::occupied(const Node &n) const
    {
        return tree_->isNodeOccupied(n.node);
    }

    void detail::VoxelObstacle::toLocal(detail::BodyQuery &query) const
    {
        const detail::CapsuleChain &body = query.body;
        detail::LocalCapsules &local = query.local;
        local.points.resize(body.size() + 1);
        local.radius.resize(body.size());
        local.boxes.resize(body.size());
        for (std::size_t k = 0; k <= body.size(); ++k)
            local.points[k] = toMap_ * body.backbone().points[k] / scale_;
        for (std::size_t k = 0; k < body.size(); ++k)
        {
            local.radius[k] = body.radius(k) / scale_;
            const Eigen::Vector3d r = Eigen::Vector3d::Constant(local.radius[k]);
            const Eigen::Vector3d &a = local.points[k], &b = local.points[k + 1];
            local.boxes[k] = Eigen::AlignedBox3d(a.cwiseMin(b) - r, a.cwiseMax(b) + r);
        }
        query.indices.resize((tree_->getTreeDepth() + 1) * body.size());
    }

    bool detail::VoxelObstacle::touchesBelow(const Node &n, const detail::LocalCapsules &local, const Eigen::AlignedBox3d &around,
                                     std::uint32_t *active, std::size_t count, std::size_t stride) const
    {
        // `around` bounds the active capsules: it settles most children with one test.
        if (!occupied(n))
            return false;
        if (isLeaf(n))
        {
            for (std::size_t j = 0; j < count; ++j)
                if (capsuleTouchesCube(local, active[j], n.center, n.half))
                    return true;
            return false;
        }
        std::uint32_t *next = active + stride; // the next level's slice of the scratch
        for (unsigned i = 0; i < 8; ++i)
        {
            if (!tree_->nodeChildExists(n.node, i))
                continue;
            const Node c = child(n, i);
            const Eigen::AlignedBox3d box = cube(c.center, c.half);
            if (!box.intersects(around))
                continue;
            if (box.contains(around))
            {
                if (touchesBelow(c, local, around, active, count, stride))
                    return true;
                continue;
            }
            std::size_t kept = 0;
            Eigen::AlignedBox3d keptBox;
            // A capsule farther than its radius from the child's cube touches nothing inside it:
            // the exact test drops the corners of its box, where most of a map's leaves near a
            // capsule lie.
            for (std::size_t j = 0; j < count; ++j)
                if (local.boxes[active[j]].intersects(box) && capsuleTouchesCube(local, active[j], c.center, c.half))
                {
                    keptBox.extend(local.boxes[active[j]]);
                    next[kept++] = active[j];
                }
            if (kept > 0 && touchesBelow(c, local, keptBox, next, kept, stride))
                return true;
        }
        return false;
    }

    bool detail::VoxelObstacle::touches(detail::BodyQuery &query) const
    {
        return touchesListed(query, query.body.size(), [](std::size_t k) { return std::uint32_t(k); });
    }

    bool detail::VoxelObstacle::touchesAmong(detail::BodyQuery &query, const std::vector<std::uint32_t> &capsules) const
    {
        return touchesListed(query, capsules.size(), [&](std::size_t j) { return capsules[j]; });
    }

    template <class Capsule>
    bool detail::VoxelObstacle::touchesListed(detail::BodyQuery &query, std::size_t listed, Capsule capsule) const
    {
        if (empty() || listed == 0 || !query.body.bounds().intersects(bounds_))
            return false;
        toLocal(query);
        std::size_t count = 0;
        Eigen::AlignedBox3d around;
        for (std::size_t j = 0; j < listed; ++j)
        {
            const std::uint32_t k = capsule(j);
            if (query.body.box(k).intersects(bounds_))
            {
                query.indices[count++] = k;
                around.extend(query.local.boxes[k]);
            }
        }
        return count > 0 && touchesBelow(root(), query.local, around, query.indices.data(), count, query.body.size());
    }

    void detail::VoxelObstacle::nearestBelow(const Node &n, const detail::LocalCapsules &local, const Eigen::AlignedBox3d &around,
                                     std::uint32_t *active, std::size_t count, std::size_t stride,
                                     Nearest &nearest) const
    {
        if (isLeaf(n))
        {
            for (std::size_t j = 0; j < count; ++j)
                nearest.best = std::min(nearest.best, capsuleCubeClearance(local, active[j], n.center, n.half));
            return;
        }
        // Branch and bound. The active capsules lie in `around`, so its gap to a child bounds
        // their clearance from it below; nearer children first, so that `best` shrinks early.
        std::array<std::pair<double, Node>, 8> children;
        std::size_t m = 0;
        for (unsigned i = 0; i < 8; ++i)
            if (tree_->nodeChildExists(n.node, i))
            {
                const Node c = child(n, i);
                if (!occupied(c))
                    continue;
                const double gap = boxGap(cube(c.center, c.half), around);
                if (gap >= nearest.cut())
                {
                    nearest.pruned = std::min(nearest.pruned, gap);
                    continue;
                }
                std::size_t j = m++; // insertion keeps them ordered by gap
                for (; j > 0 && children[j - 1].first > gap; --j)
                    children[j] = children[j - 1];
                children[j] = {gap, c};
            }
        std::uint32_t *next = active + stride; // the next level's slice of the scratch
        for (std::size_t j = 0; j < m; ++j)
        {
            if (children[j].first >= nearest.cut())
            {
                nearest.pruned = std::min(nearest.pruned, children[j].first);
                continue;
            }
            const Node &c = children[j].second;
            std::size_t kept = 0;
            Eigen::AlignedBox3d keptBox;
            for (std::size_t q = 0; q < count; ++q)
            {
                const double lower = clearanceBound(local, active[q], c.center, c.half);
                if (lower < nearest.cut())
                {
                    keptBox.extend(local.boxes[active[q]]);
                    next[kept++] = active[q];
                }
                else
                    nearest.pruned = std::min(nearest.pruned, lower);
            }
            if (kept > 0)
                nearestBelow(c, local, keptBox, next, kept, stride, nearest);
        }
    }

    double detail::VoxelObstacle::clearance(detail::BodyQuery &query, double bound) const
    {
        return lowerClearance(query, bound, {});
    }

    double detail::VoxelObstacle::lowerClearance(detail::BodyQuery &query, double bound, const detail::ClearanceTolerance &tolerance) const
    {
        if (empty())
            return bound;
        toLocal(query);
        const Node top = root();
        if (!occupied(top))
            return bound;
        Eigen::AlignedBox3d around;
        for (std::size_t k = 0; k < query.body.size(); ++k)
        {
            query.indices[k] = std::uint32_t(k);
            around.extend(query.local.boxes[k]);
        }
        Nearest nearest{{tolerance.floor / scale_, tolerance.relative}, bound / scale_,
                        std::numeric_limits<double>::infinity()};
        nearestBelow(top, query.local, around, query.indices.data(), query.body.size(), query.body.size(), nearest);
        // What was dropped is at least `pruned` away: the least of the two is a lower bound.
        return std::min(nearest.best, std::max(0.0, nearest.pruned)) * scale_;
    }

    void detail::VoxelObstacle::clearances(detail::BodyQuery &query, double *out) const
    {
        out[sceneIndex_] = clearance(query, std::numeric_limits<double>::infinity());
    }
} // namespace crplan
