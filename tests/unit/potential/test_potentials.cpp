// The potential terms (Potentials.hpp, docs/potentials.md) against hand computations, and their
// normalisation over a neighbourhood.
#include "crplan/potential/Potentials.hpp"

#include "Robots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace crplan;

namespace
{
    using test::oneSection;
} // namespace

TEST(Potentials, NormalisationKeepsInfinityAndDefinesPlateaus)
{
    std::vector<double> v{2.0, 4.0, std::numeric_limits<double>::infinity(), 3.0};
    normalisePotentials(v);
    EXPECT_DOUBLE_EQ(v[0], 0.0);
    EXPECT_DOUBLE_EQ(v[1], 1.0);
    EXPECT_TRUE(std::isinf(v[2]));
    EXPECT_DOUBLE_EQ(v[3], 0.5);
    std::vector<double> flat{5.0, 5.0};
    normalisePotentials(flat);
    EXPECT_EQ(flat, std::vector<double>({0.0, 0.0}));
}

TEST(Potentials, KnownValues)
{
    const Points a{{0, 0, 0}, {0, 0, 0}}, b{{3, 4, 0}, {0, 0, 12}};
    EXPECT_DOUBLE_EQ(attractivePotential(a.data(), b.data(), 2, AttractiveVariant::Eq49), 13.0);
    EXPECT_DOUBLE_EQ(attractivePotential(a.data(), b.data(), 2, AttractiveVariant::Eq50), 17.0);
    const Robot robot = oneSection();
    const SectionShape mid{35.0, 0.0, 0.0}, top{42.0, 0.0, 0.0}, beyond{43.0, 0.0, 0.0};
    EXPECT_DOUBLE_EQ(limitPotential(robot, &mid, 2), 0.0);
    EXPECT_DOUBLE_EQ(limitPotential(robot, &top, 2), 1.0);
    EXPECT_DOUBLE_EQ(limitPotential(robot, &top, 4), 1.0);
    const SectionShape quarter{38.5, 0.0, 0.0}; // halfway between mid and top: (2·3.5/14)^2
    EXPECT_DOUBLE_EQ(limitPotential(robot, &quarter, 2), 0.25);
    EXPECT_TRUE(std::isinf(limitPotential(robot, &beyond, 2)));
}
