#include "crplan/collision/detail/GridDistanceTransform.hpp"

#include "crplan/collision/detail/OctreeGeometry.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"

#include <dynamicEDT3D/dynamicEDT3D.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crplan
{
    namespace
    {
        /// Cell index range [lo, hi] (inclusive, clipped) of the cells that `box` reaches into by
        /// more than a rounding error along every axis.
        bool cellRange(const detail::OccupancyGrid &grid, const Eigen::AlignedBox3d &box, Eigen::Vector3i &lo,
                       Eigen::Vector3i &hi)
        {
            constexpr double kSlack = 1e-9; // of a cell: a leaf face on a cell face stays out of the next cell
            for (int r = 0; r < 3; ++r)
            {
                const double a = (box.min()[r] - grid.origin[r]) / grid.h, b = (box.max()[r] - grid.origin[r]) / grid.h;
                lo[r] = std::max(0, int(std::floor(a + kSlack)));
                hi[r] = std::min(grid.n[r] - 1, int(std::ceil(b - kSlack)) - 1);
                if (lo[r] > hi[r])
                    return false;
            }
            return true;
        }

        void mark(detail::OccupancyGrid &grid, int x, int y, int z)
        {
            std::uint8_t &cell = grid.occupied[grid.index(x, y, z)];
            grid.occupiedCount += cell == 0;
            cell = 1;
        }
    } // namespace

    detail::OccupancyGrid::OccupancyGrid(Eigen::Vector3d origin_, double h_, Eigen::Vector3i cells)
        : origin(std::move(origin_))
        , h(h_)
        , n(std::move(cells))
        , occupied(std::size_t(n.x()) * std::size_t(n.y()) * std::size_t(n.z()), 0)
    {
    }

    bool detail::nearAxisPermutation(const Eigen::Matrix3d &rotation, double tolerance, Eigen::Matrix3d &permutation)
    {
        permutation = rotation.array().round().matrix();
        // One ±1 per row and column: the rows of a signed permutation are ±unit vectors.
        return (permutation.cwiseAbs() * Eigen::Vector3d::Ones()).isOnes(0.0) &&
               (permutation.cwiseAbs().transpose() * Eigen::Vector3d::Ones()).isOnes(0.0) &&
               (rotation - permutation).cwiseAbs().maxCoeff() <= tolerance;
    }

    detail::LeafMarking detail::markOccupiedLeaves(const octomap::OcTree &tree, const Eigen::Isometry3d &pose, double scale,
                                   detail::OccupancyGrid &grid)
    {
        const double nearby = 0.5 * std::sqrt(3.0) * grid.h; // half a cell diagonal
        // A leaf point x is placed at R·(scale·x) + t; with P for R it moves by at most
        // ‖R − P‖·scale·|x| ≤ ‖R − P‖_F·scale·(the farthest occupied corner's norm).
        const Eigen::AlignedBox3d occupied = detail::occupiedBounds(tree);
        const double farthest =
            occupied.isEmpty() ? 0.0 : scale * occupied.min().cwiseAbs().cwiseMax(occupied.max().cwiseAbs()).norm();
        constexpr double kSnapCells = 0.01;
        Eigen::Matrix3d permutation;
        const bool snapped =
            detail::nearAxisPermutation(pose.linear(), 1.0, permutation) &&
            (pose.linear() - permutation).norm() * farthest <= kSnapCells * grid.h;
        Eigen::Isometry3d placed = pose;
        detail::LeafMarking marking;
        if (snapped)
        {
            placed.linear() = permutation;
            marking.displacement = (pose.linear() - permutation).norm() * farthest;
        }
        // The grid as a box in the map's frame: only leaves there can mark a cell.
        const Eigen::AlignedBox3d world(grid.bounds().min() - Eigen::Vector3d::Constant(nearby),
                                        grid.bounds().max() + Eigen::Vector3d::Constant(nearby));
        const Eigen::AlignedBox3d local = transformedBox(world, placed.inverse());
        const Eigen::Vector3d lo = local.min() / scale, hi = local.max() / scale;
        for (auto it = tree.begin_leafs_bbx(octomap::point3d(float(lo.x()), float(lo.y()), float(lo.z())),
                                            octomap::point3d(float(hi.x()), float(hi.y()), float(hi.z()))),
                  end = tree.end_leafs_bbx();
             it != end; ++it)
        {
            if (!tree.isNodeOccupied(*it))
                continue;
            const Eigen::Vector3d centre(it.getX(), it.getY(), it.getZ());
            const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * it.getSize());
            const Eigen::AlignedBox3d leaf(scale * (centre - half), scale * (centre + half));
            Eigen::Vector3i a, b;
            if (snapped)
            {
                // A signed permutation maps the box onto a box exactly (its corners onto corners).
                if (cellRange(grid, transformedBox(leaf, placed), a, b))
                    for (int z = a.z(); z <= b.z(); ++z)
                        for (int y = a.y(); y <= b.y(); ++y)
                            for (int x = a.x(); x <= b.x(); ++x)
                                mark(grid, x, y, z);
                continue;
            }
            const Eigen::AlignedBox3d grown(leaf.min() - Eigen::Vector3d::Constant(nearby),
                                            leaf.max() + Eigen::Vector3d::Constant(nearby));
            if (!cellRange(grid, transformedBox(grown, pose), a, b))
                continue;
            const Eigen::Isometry3d toMap = pose.inverse();
            for (int z = a.z(); z <= b.z(); ++z)
                for (int y = a.y(); y <= b.y(); ++y)
                    for (int x = a.x(); x <= b.x(); ++x)
                        if (leaf.exteriorDistance(toMap * grid.centre(x, y, z)) <= nearby)
                            mark(grid, x, y, z);
        }
        // Leaves fill whole cells when the voxel is the cell and the lattices meet: the grid is
        // anchored on the map's origin (DistanceField.cpp), so its lattice is the voxels' when h
        // is the voxel's edge (times the scale).
        const double voxel = scale * tree.getResolution();
        marking.onCells = snapped && std::abs(grid.h - voxel) <= 1e-12 * voxel;
        return marking;
    }

    std::vector<float> detail::euclideanDistances(const detail::OccupancyGrid &grid)
    {
        const std::size_t count = grid.occupied.size();
        if (grid.occupiedCount == 0)
            return std::vector<float>(count, std::numeric_limits<float>::infinity());
        // No distance cap: the squared grid diagonal, in cells, bounds every distance.
        const long diagonal = long(grid.n.x()) * grid.n.x() + long(grid.n.y()) * grid.n.y() +
                              long(grid.n.z()) * grid.n.z();
        DynamicEDT3D edt(int(std::min<long>(diagonal + 1, std::numeric_limits<int>::max())));
        edt.initializeEmpty(grid.n.x(), grid.n.y(), grid.n.z(), true);
        for (int z = 0; z < grid.n.z(); ++z)
            for (int y = 0; y < grid.n.y(); ++y)
                for (int x = 0; x < grid.n.x(); ++x)
                    if (grid.occupied[grid.index(x, y, z)])
                        edt.occupyCell(x, y, z);
        edt.update(true);
        std::vector<float> distances(count);
        for (int z = 0; z < grid.n.z(); ++z)
            for (int y = 0; y < grid.n.y(); ++y)
                for (int x = 0; x < grid.n.x(); ++x)
                    distances[grid.index(x, y, z)] = float(grid.h * edt.getDistance(x, y, z));
        return distances;
    }
} // namespace crplan
