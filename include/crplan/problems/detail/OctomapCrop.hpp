#pragma once
// Maps made for the scan family: a crop of a bundled octomap, and a sensor-like map made by
// ray-casting a scene into an OcTree with OctoMap's insertPointCloud.
#include "crplan/problems/detail/ProblemDraw.hpp"
#include "crplan/scene/Scene.hpp"

#include <octomap/OcTree.h>

#include <memory>

namespace crplan::detail
{
    /// The occupied voxels of `map` inside the box [lo, hi] (map coordinates), at the map's
    /// resolution; coarse (pruned) leaves are kept as the finest voxels they stand for.
    std::unique_ptr<octomap::OcTree> cropOccupied(const octomap::OcTree &map, const Eigen::Vector3d &lo,
                                                  const Eigen::Vector3d &hi);

    /// What a depth sensor at each of `origins` sees of `obstacles`: rays on a regular grid of
    /// directions, each marched by the obstacles' signed distance to its first hit within `range`,
    /// the hit perturbed by `noise` (cm, normal), the rays inserted with insertPointCloud; the
    /// occupied voxels of the result.
    std::unique_ptr<octomap::OcTree> rayCastMap(const std::vector<Obstacle> &obstacles,
                                                const std::vector<Eigen::Vector3d> &origins, double range,
                                                double resolution, double noise, ProblemRandom &random);
} // namespace crplan::detail
