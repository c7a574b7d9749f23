#include "crplan/collision/detail/FclObstacles.hpp"

#include "crplan/collision/detail/FclGeometry.hpp"
#include "crplan/collision/detail/MeshWinding.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"

#include <algorithm>
#include <limits>

namespace crplan
{
    namespace
    {
        Eigen::AlignedBox3d box(const fcl::CollisionObjectd &o)
        {
            return {o.getAABB().min_, o.getAABB().max_};
        }

        bool collideCallback(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *data)
        {
            bool &hit = *static_cast<bool *>(data);
            hit = hit || detail::fclCollide(*a, *b);
            return hit;
        }

        /// The running minimum over all capsules, and how far it may be approximated.
        struct Nearest
        {
            double best;
            detail::ClearanceTolerance tolerance;
        };

        /// Handing tolerance.cut(best) back as `dist` lets the broad phase prune candidates farther
        /// than that (exactly what was already found, without a tolerance).
        bool distanceCallback(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *data, double &dist)
        {
            Nearest &nearest = *static_cast<Nearest *>(data);
            if (boxGap(box(*a), box(*b)) < nearest.tolerance.cut(nearest.best))
                nearest.best = std::min(nearest.best, detail::fclDistance(*a, *b, nearest.tolerance.relative));
            dist = nearest.tolerance.cut(nearest.best);
            return nearest.best <= 0.0;
        }
    } // namespace

    detail::FclObstacles::FclObstacles(const Scene &scene, const std::vector<std::size_t> &sceneIndices,
                               const Eigen::AlignedBox3d &clip)
    {
        for (const std::size_t i : sceneIndices)
        {
            auto object = detail::fclObject(scene.obstacles[i], clip);
            if (!object)
            {
                absent_.push_back(i);
                continue;
            }
            manager_.registerObject(object.get());
            objects_.push_back(std::move(object));
            sceneIndex_.push_back(i);
            // Every body starts at the base origin (CapsuleChain): the one point to test.
            if (detail::insideSolidMesh(scene.obstacles[i], scene.robot.base().translation()))
                holdingBase_.push_back(i);
        }
        manager_.setup();
    }

    bool detail::FclObstacles::touches(detail::BodyQuery &query) const
    {
        if (!holdingBase_.empty())
            return true; // every body starts inside a solid
        query.fcl.sync(query.body);
        bool hit = false;
        for (std::size_t k = 0; k < query.fcl.size() && !hit; ++k)
            manager_.collide(&query.fcl.capsule(k), &hit, collideCallback);
        return hit;
    }

    double detail::FclObstacles::clearance(detail::BodyQuery &query, double bound) const
    {
        return lowerClearance(query, bound, {});
    }

    double detail::FclObstacles::lowerClearance(detail::BodyQuery &query, double bound, const detail::ClearanceTolerance &tolerance) const
    {
        if (!holdingBase_.empty())
            return 0.0;
        query.fcl.sync(query.body);
        // FCL approximates a BVH distance from above, within its relative error: that keeps the
        // sign only against a floor of 0, so with a margin the search is exact.
        const detail::ClearanceTolerance usable{tolerance.floor, tolerance.floor == 0.0 ? tolerance.relative : 0.0};
        Nearest nearest{bound, usable};
        for (std::size_t k = 0; k < query.fcl.size() && nearest.best > 0.0; ++k)
            manager_.distance(&query.fcl.capsule(k), &nearest, distanceCallback);
        // Whatever was pruned or approximated lies at least cut(best) away: a lower bound.
        return std::min(nearest.best, usable.cut(nearest.best));
    }

    void detail::FclObstacles::clearances(detail::BodyQuery &query, double *out) const
    {
        query.fcl.sync(query.body);
        for (std::size_t i = 0; i < objects_.size(); ++i)
        {
            const Eigen::AlignedBox3d obstacle = box(*objects_[i]);
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k < query.fcl.size() && best > 0.0; ++k)
                if (boxGap(box(query.fcl.capsule(k)), obstacle) < best)
                    best = std::min(best, detail::fclDistance(query.fcl.capsule(k), *objects_[i]));
            out[sceneIndex_[i]] = best;
        }
        for (const std::size_t i : holdingBase_)
            out[i] = 0.0;
        for (const std::size_t i : absent_)
            out[i] = std::numeric_limits<double>::infinity();
    }
} // namespace crplan
