#pragma once
// Obstacles queried through FCL: a DynamicAABBTree broad phase over their objects, libccd GJK
// between each body capsule and the candidates it returns. FCL's meshes are surfaces; a solid
// mesh's inside is added here: the body is one connected chain of capsules, so when none touches
// the mesh's surface the whole body lies on one side of it, and the winding number at one body
// point (MeshWinding.hpp) says which.
#include "crplan/collision/detail/ObstacleModel.hpp"
#include "crplan/scene/Scene.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>

#include <memory>
#include <vector>

namespace crplan
{
    class FclObstacles : public ObstacleModel
    {
    public:
        /// Builds every listed scene obstacle (validated) with fclObject(obstacle, clip).
        FclObstacles(const Scene &scene, const std::vector<std::size_t> &sceneIndices, const Eigen::AlignedBox3d &clip);

        bool touches(BodyQuery &query) const override;
        double clearance(BodyQuery &query, double bound) const override;
        void clearances(BodyQuery &query, double *out) const override;

    private:
        /// A solid mesh of the scene and its world bounds, for the inside test.
        struct Solid
        {
            Obstacle obstacle;
            Eigen::AlignedBox3d bounds;
            std::size_t sceneIndex;

            /// Encloses `body`, given that no capsule of it touches the mesh's surface.
            bool encloses(const CapsuleChain &body) const;
        };

        /// Some solid mesh encloses `body`, given that no capsule touches any surface.
        bool enclosed(const CapsuleChain &body) const;

        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
        std::vector<std::size_t> sceneIndex_; ///< of objects_[i]; obstacles without geometry get +inf
        std::vector<std::size_t> absent_;     ///< scene indices of octomaps with nothing occupied
        std::vector<Solid> solids_;
        fcl::DynamicAABBTreeCollisionManagerd manager_;
    };
} // namespace crplan
