#pragma once
// The occupancy grid a distance field is computed from, and its Euclidean distance transform
// (OctoMap's dynamicEDT3D, docs/potentials.md §4.4).
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace octomap
{
    class OcTree;
}

namespace crplan
{
    /// Cells of edge h with centres origin + (i + ½)·h, x fastest.
    struct OccupancyGrid
    {
        OccupancyGrid(Eigen::Vector3d origin, double h, Eigen::Vector3i cells);

        std::size_t index(int x, int y, int z) const
        {
            return (std::size_t(z) * std::size_t(n.y()) + std::size_t(y)) * std::size_t(n.x()) + std::size_t(x);
        }
        Eigen::Vector3d centre(int x, int y, int z) const
        {
            return origin + h * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
        }
        Eigen::AlignedBox3d bounds() const { return {origin, origin + h * n.cast<double>()}; }

        Eigen::Vector3d origin;
        double h;
        Eigen::Vector3i n;
        std::vector<std::uint8_t> occupied;
        std::size_t occupiedCount{0};
    };

    /// Marks the cells that the occupied leaves of `tree`, placed in the world by x ↦ pose·(scale·x),
    /// overlap: for an unrotated pose the cells a leaf's box shares volume with, otherwise the cells
    /// whose centre lies within half a cell diagonal of it. Either way every point of a leaf lies in
    /// a marked cell and every marked centre lies within half a cell diagonal of a leaf.
    void markOccupiedLeaves(const octomap::OcTree &tree, const Eigen::Isometry3d &pose, double scale,
                            OccupancyGrid &grid);

    /// Each cell centre's distance (world units) to the nearest occupied cell centre, 0 in
    /// occupied cells; +inf everywhere when none is occupied.
    std::vector<float> euclideanDistances(const OccupancyGrid &grid);
} // namespace crplan
