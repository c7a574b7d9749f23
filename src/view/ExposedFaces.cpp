#include "crplan/view/detail/ExposedFaces.hpp"

#include <bitset>

namespace crplan::view::detail
{
    namespace
    {
        /// Whether the cell of the given depth at `point` is occupied space as a whole: an occupied
        /// leaf of that depth or a larger one holding it. Unknown space, free space, space outside
        /// the tree and subdivided cells do not hide a face.
        bool solidCell(const octomap::OcTree &tree, const octomap::point3d &point, unsigned depth)
        {
            const octomap::OcTreeNode *node = tree.search(point, depth);
            return node != nullptr && !tree.nodeHasChildren(node) && tree.isNodeOccupied(node);
        }
    } // namespace

    std::vector<ExposedLeaf> exposedLeaves(const octomap::OcTree &tree)
    {
        std::vector<ExposedLeaf> leaves;
        for (auto leaf = tree.begin_leafs(), end = tree.end_leafs(); leaf != end; ++leaf)
        {
            if (!tree.isNodeOccupied(*leaf))
                continue;
            const octomap::point3d centre = leaf.getCoordinate();
            const double size = leaf.getSize();
            std::uint8_t faces = 0;
            for (int k = 0; k < faceDirections; ++k)
            {
                octomap::point3d neighbour = centre;
                neighbour(k / 2) += float(k % 2 == 0 ? -size : size);
                if (!solidCell(tree, neighbour, leaf.getDepth()))
                    faces |= std::uint8_t(1u << k);
            }
            if (faces != 0)
                leaves.push_back({centre, size, faces});
        }
        return leaves;
    }

    std::size_t faceCount(const std::vector<ExposedLeaf> &leaves)
    {
        std::size_t count = 0;
        for (const ExposedLeaf &leaf : leaves)
            count += std::bitset<faceDirections>(leaf.faces).count();
        return count;
    }
} // namespace crplan::view::detail
