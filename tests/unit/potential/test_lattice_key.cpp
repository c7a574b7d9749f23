// A configuration's lattice coordinates as one key (detail/LatticeKey.hpp), as the potential planners' visited
// sets compare, order and hash them.
#include "crplan/potential/LatticeKey.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace crplan;

TEST(LatticeKey, EqualCoordinatesGiveEqualKeysAndHashes)
{
    const std::vector<Eigen::Vector3i> a{{1, -2, 3}, {0, 0, 7}}, b = a;
    std::vector<Eigen::Vector3i> moved = a;
    moved[1].z() = 8;
    // The same integers split differently over sections are a different configuration.
    const std::vector<Eigen::Vector3i> threeSections{{1, -2, 3}, {0, 0, 7}, {0, 0, 0}};
    EXPECT_EQ(LatticeKey(a), LatticeKey(b));
    EXPECT_EQ(LatticeKey::Hash{}(LatticeKey(a)), LatticeKey::Hash{}(LatticeKey(b)));
    EXPECT_FALSE(LatticeKey(a) == LatticeKey(moved));
    EXPECT_FALSE(LatticeKey(a) == LatticeKey(threeSections));
    EXPECT_TRUE(LatticeKey(a) < LatticeKey(moved) != LatticeKey(moved) < LatticeKey(a));
}
