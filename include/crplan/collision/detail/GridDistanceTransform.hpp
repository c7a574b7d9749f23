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

namespace crplan::detail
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

    /// How markOccupiedLeaves placed the leaves (docs/potentials.md §4.4 "Occupancy").
    struct LeafMarking
    {
        /// The marked cells are exactly the leaves' volume (a leaf lattice on the grid's lattice):
        /// every marked centre lies in a leaf.
        bool onCells{false};
        /// How far the placement used may be from the true one (a near quarter turn taken exact).
        double displacement{0.0};
    };

    /// A rotation within `tolerance` (largest entry) of an axis permutation with signs, the
    /// permutation written to `permutation`: its entries are R's rounded to −1, 0 or 1.
    bool nearAxisPermutation(const Eigen::Matrix3d &rotation, double tolerance, Eigen::Matrix3d &permutation);

    /// Marks the cells that the occupied leaves of `tree`, placed in the world by x ↦ pose·(scale·x),
    /// overlap. When the pose's rotation moves no occupied point more than 1 % of a cell from an
    /// axis permutation P (quarter turns: rpy [0, −1.5708, 0] is 4e-6 from one), the leaves are
    /// placed with P: their boxes stay axis-aligned boxes, and the cells each shares volume with
    /// are marked. Otherwise the cells whose centre lies within half a cell diagonal of a leaf are.
    /// Either way every point of a leaf (as placed) lies in a marked cell and every marked centre
    /// lies within half a cell diagonal of a leaf.
    LeafMarking markOccupiedLeaves(const octomap::OcTree &tree, const Eigen::Isometry3d &pose, double scale,
                                   OccupancyGrid &grid);

    /// Each cell centre's distance (world units) to the nearest occupied cell centre, 0 in
    /// occupied cells; +inf everywhere when none is occupied.
    std::vector<float> euclideanDistances(const OccupancyGrid &grid);
} // namespace crplan::detail
