#include "crplan/collision/Voxelizer.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/collision/PointObstacleDistance.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <vector>

namespace crplan
{
    namespace
    {
        octomap::OcTreeKey keyOf(const octomap::OcTree &tree, const Eigen::Vector3d &p)
        {
            octomap::OcTreeKey key;
            if (!tree.coordToKeyChecked(p.x(), p.y(), p.z(), key))
                throw InputError("voxelize: region corner (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                                 ", " + std::to_string(p.z()) + ") is outside the octree's range at resolution " +
                                 std::to_string(tree.getResolution()));
            return key;
        }

        /// Voxels of `box`: the keys from its lower to its upper corner.
        double voxelCount(const octomap::OcTree &tree, const Eigen::AlignedBox3d &box)
        {
            const octomap::OcTreeKey lo = keyOf(tree, box.min()), hi = keyOf(tree, box.max());
            double count = 1.0;
            for (int axis = 0; axis < 3; ++axis)
                count *= double(hi[axis]) - double(lo[axis]) + 1.0;
            return count;
        }

        /// Marks every voxel of `box` whose centre passes the occupancy rule for `obstacle`; `marked`
        /// counts the voxels marked so far, up to `maxOccupied` (the tree's memory).
        void mark(octomap::OcTree &tree, const Obstacle &obstacle, const Eigen::AlignedBox3d &box, double threshold,
                  std::size_t maxOccupied, std::size_t &marked)
        {
            const octomap::OcTreeKey lo = keyOf(tree, box.min()), hi = keyOf(tree, box.max());
            const float occupied = tree.getClampingThresMaxLog();
            for (unsigned x = lo[0]; x <= hi[0]; ++x)
                for (unsigned y = lo[1]; y <= hi[1]; ++y)
                    for (unsigned z = lo[2]; z <= hi[2]; ++z)
                    {
                        const octomap::OcTreeKey key(x, y, z);
                        const Eigen::Vector3d centre(tree.keyToCoord(key[0]), tree.keyToCoord(key[1]),
                                                     tree.keyToCoord(key[2]));
                        if (signedDistance(obstacle, centre) > threshold)
                            continue;
                        if (++marked > maxOccupied)
                            throw InputError("voxelize: more than " + std::to_string(maxOccupied) +
                                             " occupied voxels at resolution " + std::to_string(tree.getResolution()) +
                                             " (the bound on the map's memory; solid obstacles fill their inside), "
                                             "use a coarser resolution");
                        tree.setNodeValue(key, occupied, true);
                    }
        }
    } // namespace

    std::unique_ptr<octomap::OcTree> voxelize(const std::vector<Obstacle> &obstacles, const Eigen::AlignedBox3d &region,
                                              double resolution, std::size_t maxOccupied)
    {
        if (!(std::isfinite(resolution) && resolution > 0.0))
            throw InputError("voxelize: resolution must be a finite number > 0, got " + std::to_string(resolution));
        auto tree = std::make_unique<octomap::OcTree>(resolution);
        const double threshold = 0.5 * std::sqrt(3.0) * resolution;
        // Each obstacle's voxels to test, all counted before any is tested: each is a signed-distance
        // query, so their number bounds the time; mark() bounds the memory by the voxels it marks.
        std::vector<Eigen::AlignedBox3d> boxes;
        double voxels = 0.0;
        for (const Obstacle &obstacle : obstacles)
        {
            if (obstacle.type == Obstacle::Type::Octomap)
                throw InputError("voxelize: obstacle '" + obstacle.name +
                                 "' is already an octomap; only primitives and meshes are voxelised");
            const Eigen::AlignedBox3d reach = obstacle.isInfinite() ? region : obstacle.bounds();
            const Eigen::Vector3d pad = Eigen::Vector3d::Constant(threshold);
            boxes.push_back(Eigen::AlignedBox3d(reach.min() - pad, reach.max() + pad).intersection(region));
            if (!boxes.back().isEmpty())
                voxels += voxelCount(*tree, boxes.back());
        }
        if (voxels > double(bounds::voxelizedVoxels))
            throw InputError("voxelize: " + std::to_string(std::llround(voxels)) + " voxels to test at resolution " +
                             std::to_string(resolution) + ", more than the bound of " +
                             std::to_string(bounds::voxelizedVoxels) + " (a coarser resolution has 8 times fewer per halving)");
        std::size_t marked = 0;
        for (std::size_t i = 0; i < obstacles.size(); ++i)
            if (!boxes[i].isEmpty())
                mark(*tree, obstacles[i], boxes[i], threshold, maxOccupied, marked);
        tree->updateInnerOccupancy();
        tree->prune();
        return tree;
    }
} // namespace crplan
