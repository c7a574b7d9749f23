#pragma once
// Turning primitive and mesh obstacles into an occupancy octree (`crplan voxelize`).
#include "crplan/core/InputBounds.hpp"
#include "crplan/scene/Scene.hpp"

#include <memory>

namespace octomap
{
    class OcTree;
}

namespace crplan
{
    /// Voxelises `obstacles` at `resolution` (world units; the tree is in world units too, so a
    /// scene uses it with scale 1). A voxel is occupied iff its centre is inside an obstacle (a
    /// surface mesh has no inside, a solid one does) or within half a voxel diagonal of its
    /// surface (signedDistance <= √3/2·resolution): every voxel the obstacle touches is occupied,
    /// so the map never under-approximates. Only voxels meeting `region` are considered; infinite
    /// cylinders are clipped to it. Other voxels stay unknown. Octomap obstacles, a non-positive resolution or a region past the tree's
    /// key range throw InputError, and so do more voxels to test than bounds::voxelizedVoxels (counted
    /// before any is tested) or more than `maxOccupied` marked occupied (the tree's memory).
    std::unique_ptr<octomap::OcTree> voxelize(const std::vector<Obstacle> &obstacles, const Eigen::AlignedBox3d &region,
                                              double resolution,
                                              std::size_t maxOccupied = bounds::voxelizedOccupied);
} // namespace crplan
