// view/detail/ExposedFaces: which faces of an octomap's occupied leaves can be seen, on small trees
// whose answer is known by counting.
#include "crplan/view/detail/ExposedFaces.hpp"

#include <gtest/gtest.h>

using crplan::view::detail::exposedLeaves;
using crplan::view::detail::faceCount;

namespace
{
    /// The 2x2x2 cells of one parent octant, [0, 2]^3: the tree prunes them into one 2-unit leaf.
    std::vector<octomap::point3d> prunedBlock()
    {
        std::vector<octomap::point3d> cells;
        for (float x : {0.5f, 1.5f})
            for (float y : {0.5f, 1.5f})
                for (float z : {0.5f, 1.5f})
                    cells.emplace_back(x, y, z);
        return cells;
    }

    /// A tree of 1-unit cells with the cells at the given centres occupied.
    octomap::OcTree treeWith(const std::vector<octomap::point3d> &occupied)
    {
        octomap::OcTree tree(1.0);
        for (const octomap::point3d &p : occupied)
            tree.updateNode(p, true);
        return tree;
    }

    /// The eight cells around the origin: each in another octant of the tree, so they are never
    /// pruned into one larger leaf.
    std::vector<octomap::point3d> blockAroundOrigin()
    {
        std::vector<octomap::point3d> cells;
        for (float x : {-0.5f, 0.5f})
            for (float y : {-0.5f, 0.5f})
                for (float z : {-0.5f, 0.5f})
                    cells.emplace_back(x, y, z);
        return cells;
    }
} // namespace

TEST(ExposedFaces, ASingleVoxelShowsAllSixFaces)
{
    const auto leaves = exposedLeaves(treeWith({{3.5f, 2.5f, -1.5f}}));
    ASSERT_EQ(leaves.size(), 1u);
    EXPECT_EQ(leaves[0].faces, 0b111111);
    EXPECT_DOUBLE_EQ(leaves[0].size, 1.0);
    EXPECT_EQ(faceCount(leaves), 6u);
}

TEST(ExposedFaces, TwoByTwoByTwoBlockShowsTwentyFourFaces)
{
    const auto leaves = exposedLeaves(treeWith(blockAroundOrigin()));
    ASSERT_EQ(leaves.size(), 8u);
    for (const auto &leaf : leaves)
    {
        // Each cell shows the three faces pointing away from the origin: bit 2a for -axis, 2a+1 for +axis.
        std::uint8_t outward = 0;
        for (int axis = 0; axis < 3; ++axis)
            outward |= std::uint8_t(1u << (2 * axis + (leaf.centre(axis) > 0 ? 1 : 0)));
        EXPECT_EQ(leaf.faces, outward) << leaf.centre;
    }
    EXPECT_EQ(faceCount(leaves), 24u);
}

TEST(ExposedFaces, TwoVoxelsSideBySideHideTheFacesTheyShare)
{
    const auto leaves = exposedLeaves(treeWith({{0.5f, 0.5f, 0.5f}, {-0.5f, 0.5f, 0.5f}}));
    EXPECT_EQ(faceCount(leaves), 10u);
}

TEST(ExposedFaces, APrunedBlockIsOneLargeLeafWithSixFaces)
{
    const auto leaves = exposedLeaves(treeWith(prunedBlock()));
    ASSERT_EQ(leaves.size(), 1u);
    EXPECT_DOUBLE_EQ(leaves[0].size, 2.0);
    EXPECT_EQ(faceCount(leaves), 6u);
}

TEST(ExposedFaces, FreeCellsDoNotHideFaces)
{
    octomap::OcTree tree = treeWith({{0.5f, 0.5f, 0.5f}});
    tree.updateNode(octomap::point3d(1.5f, 0.5f, 0.5f), false);
    const auto leaves = exposedLeaves(tree);
    ASSERT_EQ(leaves.size(), 1u);
    EXPECT_EQ(faceCount(leaves), 6u);
}

TEST(ExposedFaces, ALargerLeafHidesASmallNeighboursFaceButNotTheOtherWayRound)
{
    std::vector<octomap::point3d> cells = prunedBlock();
    cells.emplace_back(2.5f, 0.5f, 0.5f); // against the block's +x face
    const auto leaves = exposedLeaves(treeWith(cells));
    ASSERT_EQ(leaves.size(), 2u);
    for (const auto &leaf : leaves)
        if (leaf.size == 1.0)
            EXPECT_EQ(leaf.faces, 0b111110) << "its -x face lies on the block";
        else
            EXPECT_EQ(leaf.faces, 0b111111) << "its +x face is only partly covered, so it is drawn";
    EXPECT_EQ(faceCount(leaves), 11u);
}
