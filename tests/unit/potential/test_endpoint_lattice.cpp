// The end-point lattice (EndpointLattice.hpp, docs/planners.md): neighbourhood sizes, the thesis'
// candidate order and the current candidate's index.
#include "crplan/potential/EndpointLattice.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

using namespace crplan;

TEST(EndpointLattice, SizesAndCurrentIndexFollowTheThesisOrder)
{
    const EndpointLattice full(3, 1.0, Neighbourhood::Full);
    EXPECT_EQ(full.size(), 19683u);
    const EndpointLattice planar(3, 1.0, Neighbourhood::PlanarYZ);
    EXPECT_EQ(planar.size(), 729u);
    const EndpointLattice axis(3, 1.0, Neighbourhood::Axis);
    EXPECT_EQ(axis.size(), 19u);
    for (const EndpointLattice *l : {&full, &planar, &axis})
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_EQ(l->offset(l->currentIndex(), i), Eigen::Vector3i::Zero());
    // Candidate 0 is all −δ; section 1's x varies fastest, then y, then z, then section 2.
    EXPECT_EQ(full.offset(0, 0), Eigen::Vector3i(-1, -1, -1));
    EXPECT_EQ(full.offset(1, 0), Eigen::Vector3i(0, -1, -1));
    EXPECT_EQ(full.offset(3, 0), Eigen::Vector3i(-1, 0, -1));
    EXPECT_EQ(full.offset(27, 0), Eigen::Vector3i(-1, -1, -1));
    EXPECT_EQ(full.offset(27, 1), Eigen::Vector3i(0, -1, -1));
    // Planar moves y then z, never x.
    EXPECT_EQ(planar.offset(1, 0), Eigen::Vector3i(0, 0, -1));
    EXPECT_EQ(planar.offset(3, 0), Eigen::Vector3i(0, -1, 0));
    for (std::size_t c = 0; c < planar.size(); ++c)
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_EQ(planar.offset(c, i).x(), 0);
    // Every full candidate is distinct.
    std::set<std::vector<int>> seen;
    for (std::size_t c = 0; c < full.size(); ++c)
    {
        std::vector<int> key;
        for (std::size_t i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                key.push_back(full.offset(c, i)[j]);
        EXPECT_TRUE(seen.insert(key).second);
    }
}
