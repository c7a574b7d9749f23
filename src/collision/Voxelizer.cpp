#include "crplan/collision/Voxelizer.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/collision/PointObstacleDistance.hpp"

#include <octomap/OcTree.h>

#include <cmath>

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

        /// Marks every voxel of `box` whose centre passes the occupancy rule for `obstacle`.
        void mark(octomap::OcTree &tree, const Obstacle &obstacle, const Eigen::AlignedBox3d &box, double threshold)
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
                        if (signedDistance(obstacle, centre) <= threshold)
                            tree.setNodeValue(key, occupied, true);
                    }
        }
    } // namespace

    std::unique_ptr<octomap::OcTree> voxelize(const std::vector<Obstacle> &obstacles, const Eigen::AlignedBox3d &region,
                                              double resolution)
    {
        if (!(std::isfinite(resolution) && resolution > 0.0))
            throw InputError("voxelize: resolution must be a finite number > 0, got " + std::to_string(resolution));
        auto tree = std::make_unique<octomap::OcTree>(resolution);
        const double threshold = 0.5 * std::sqrt(3.0) * resolution;
        for (const Obstacle &obstacle : obstacles)
        {
            if (obstacle.type == Obstacle::Type::Octomap)
                throw InputError("voxelize: obstacle '" + obstacle.name +
                                 "' is already an octomap; only primitives and meshes are voxelised");
            const Eigen::AlignedBox3d reach = obstacle.isInfinite() ? region : obstacle.bounds();
            const Eigen::Vector3d pad = Eigen::Vector3d::Constant(threshold);
            const Eigen::AlignedBox3d box =
                Eigen::AlignedBox3d(reach.min() - pad, reach.max() + pad).intersection(region);
            if (!box.isEmpty())
                mark(*tree, obstacle, box, threshold);
        }
        tree->updateInnerOccupancy();
        tree->prune();
        return tree;
    }
} // namespace crplan
