#include "crplan/collision/detail/OctreeGeometry.hpp"

#include <octomap/OcTree.h>

#include <sstream>

namespace crplan
{
    Eigen::AlignedBox3d detail::occupiedBounds(const octomap::OcTree &tree)
    {
        Eigen::AlignedBox3d box;
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
            if (tree.isNodeOccupied(*it))
            {
                const Eigen::Vector3d center(it.getX(), it.getY(), it.getZ());
                const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * it.getSize());
                box.extend(center - half);
                box.extend(center + half);
            }
        return box;
    }

    std::shared_ptr<octomap::OcTree> detail::scaledOctree(const octomap::OcTree &tree, double scale)
    {
        // Keys do not depend on the resolution: the same node data under a scaled resolution is
        // the scaled map.
        auto scaled = std::make_shared<octomap::OcTree>(tree.getResolution() * scale);
        scaled->setOccupancyThres(tree.getOccupancyThres());
        scaled->setProbHit(tree.getProbHit());
        scaled->setProbMiss(tree.getProbMiss());
        scaled->setClampingThresMin(tree.getClampingThresMin());
        scaled->setClampingThresMax(tree.getClampingThresMax());
        if (tree.size() == 0)
            return scaled; // readData would invent a root node
        std::stringstream data;
        tree.writeData(data);
        scaled->readData(data);
        return scaled;
    }
} // namespace crplan
