#pragma once
// The faces of an octomap's occupied leaves that can be seen from outside the map (docs/viewer.md
// "Octomap voxels"): a face is exposed unless the cell beside it is occupied and at least as large.
#include <octomap/OcTree.h>

#include <cstdint>
#include <vector>

namespace crplan::view::detail
{
    /// Face bits, in the order the page's script reads them: -x, +x, -y, +y, -z, +z.
    constexpr int faceDirections = 6;

    struct ExposedLeaf
    {
        octomap::point3d centre; ///< in the map's own frame
        double size;             ///< edge length, in the map's units
        std::uint8_t faces;      ///< bit k set: face k (see faceDirections) is exposed
    };

    /// Every occupied leaf with at least one exposed face. A neighbour that is subdivided (leaves
    /// smaller than this one) counts as open, so the face is drawn whole: what its occupied small
    /// cells hide of it is behind them anyway.
    std::vector<ExposedLeaf> exposedLeaves(const octomap::OcTree &tree);

    /// The number of exposed faces of the leaves.
    std::size_t faceCount(const std::vector<ExposedLeaf> &leaves);
} // namespace crplan::view::detail
