#pragma once
// Obstacles queried through FCL: a DynamicAABBTree broad phase over their objects, libccd GJK
// between each body capsule and the candidates it returns. FCL's meshes are surfaces; a solid
// mesh's inside is added here. Every body is one connected chain of capsules from the base origin:
// when no capsule touches a solid's surface, the whole body lies on the base origin's side of it.
// So a solid holding the base origin (by its winding number, MeshWinding.hpp, tested once at
// construction) is in contact with every body, and any other solid only where FCL finds contact.
#include "crplan/collision/detail/ObstacleModel.hpp"
#include "crplan/scene/Scene.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>

#include <memory>
#include <vector>

namespace crplan::detail
{
    class FclObstacles : public ObstacleModel
    {
    public:
        /// Builds every listed scene obstacle (validated) with fclObject(obstacle, clip).
        FclObstacles(const Scene &scene, const std::vector<std::size_t> &sceneIndices, const Eigen::AlignedBox3d &clip);

        bool touches(BodyQuery &query) const override;
        double clearance(BodyQuery &query, double bound) const override;
        /// Broad phase pruned at tolerance.cut(best); against a floor of 0, FCL's own relative error
        /// for mesh distances too.
        double lowerClearance(BodyQuery &query, double bound, const ClearanceTolerance &tolerance) const override;
        void clearances(BodyQuery &query, double *out) const override;

    private:
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
        std::vector<std::size_t> sceneIndex_; ///< of objects_[i]; obstacles without geometry get +inf
        std::vector<std::size_t> absent_;     ///< scene indices of octomaps with nothing occupied
        std::vector<std::size_t> holdingBase_; ///< scene indices of solid meshes around the base origin
        fcl::DynamicAABBTreeCollisionManagerd manager_;
    };
} // namespace crplan::detail
