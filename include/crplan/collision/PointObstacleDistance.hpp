#pragma once
// Exact point–obstacle distance, independent of the collision engine: used to voxelise scenes
// and to check bundled configurations by construction.
#include "crplan/scene/Scene.hpp"

namespace crplan
{
    /// Signed Euclidean distance (world units) from `point` to the obstacle's surface, negative
    /// inside. Exact for cylinders (capped, or infinite), boxes, spheres and capsules. Meshes:
    /// distance to the nearest triangle, negative inside a solid mesh (non-zero winding number,
    /// MeshWinding.hpp); a surface (open) mesh has no inside, its distance is never negative.
    /// Octomaps have no surface here: throws std::invalid_argument.
    double signedDistance(const Obstacle &obstacle, const Eigen::Vector3d &point);

    /// `point` is more than `clearance` from the obstacle. Octomaps, conservatively: no occupied
    /// voxel centre lies within clearance + a voxel's half-diagonal (pruned leaves count as all
    /// their finest voxels).
    bool isClear(const Obstacle &obstacle, const Eigen::Vector3d &point, double clearance);
}  // namespace crplan
