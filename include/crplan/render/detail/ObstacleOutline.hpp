#pragma once
// Outlines of scene obstacles on a scene picture: a convex primitive (sphere, box, cylinder,
// capsule) projects orthographically to the convex hull of its projected surface, so its true
// outline is that hull; meshes project triangle by triangle; octomaps voxel by voxel, counted per
// pixel so maps of any size cost one pass over their leaves.
#include "crplan/scene/Scene.hpp"
#include "crplan/render/SceneProjection.hpp"

#include <cstdint>
#include <vector>

namespace crplan::detail
{
    using Outline = std::vector<Eigen::Vector2d>; ///< closed polygon, picture coordinates

    /// A primitive's outline; an infinite cylinder is cut to `clip` (empty when it misses it).
    /// InputError for meshes and octomaps.
    Outline primitiveOutline(const Obstacle &obstacle, const SceneProjection &projection,
                             const Eigen::AlignedBox3d &clip);

    /// A mesh's triangles on the picture.
    std::vector<Outline> meshTriangles(const Obstacle &obstacle, const SceneProjection &projection);

    /// Occupied octomap leaves (world placement pose · scale) over a width × height pixel grid:
    /// per pixel, the number of leaves whose projected footprint covers it (row-major).
    std::vector<std::uint32_t> voxelCoverage(const Obstacle &obstacle, const SceneProjection &projection, int width,
                                             int height);
} // namespace crplan::detail
