#pragma once
// OctoMap helpers for collision geometry: the extent of what is occupied, and a copy of a map
// rescaled (e.g. metres → cm) for consumers that cannot scale, such as fcl::OcTree.
#include <Eigen/Geometry>
#include <memory>

namespace octomap
{
    class OcTree;
}

namespace crplan::detail
{
    /// Box around the occupied leaves, in the map's own coordinates; empty when none is occupied.
    Eigen::AlignedBox3d occupiedBounds(const octomap::OcTree &tree);

    /// The same tree (structure, log-odds, thresholds) with every length multiplied by `scale`.
    std::shared_ptr<octomap::OcTree> scaledOctree(const octomap::OcTree &tree, double scale);
} // namespace crplan::detail
