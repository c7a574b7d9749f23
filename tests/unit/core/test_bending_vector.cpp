// The bending-vector chart (κ cos φ, κ sin φ) of docs/path-measures.md and the φ convention around it.
#include "crplan/core/BendingVector.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        TEST(BendingVectorWrapAngle, LeavesCanonicalRangeUntouchedAndFoldsTheRest)
        {
            for (const double phi : {-M_PI, -1.0, 0.0, 0.5, std::nextafter(M_PI, 0.0)})
                EXPECT_EQ(wrapAngle(phi), phi);
            EXPECT_EQ(wrapAngle(M_PI), -M_PI);
            EXPECT_NEAR(wrapAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-15);
            EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2.0 * M_PI, 1e-15);
            EXPECT_NEAR(wrapAngle(20.0), 20.0 - 6.0 * M_PI, 1e-14);
        }

        TEST(BendingVector, KnownValuesAndRoundTrip)
        {
            const SectionShape shape{30.0, 0.05, 2.0};
            const Eigen::Vector2d b = bendingVector(shape, MotionMode::Spatial);
            EXPECT_NEAR(b.x(), 0.05 * std::cos(2.0), 1e-17);
            EXPECT_NEAR(b.y(), 0.05 * std::sin(2.0), 1e-17);
            const SectionShape back = fromBendingVector(shape.s, b, MotionMode::Spatial, 0.0);
            EXPECT_EQ(back.s, shape.s);
            EXPECT_NEAR(back.kappa, shape.kappa, 1e-17);
            EXPECT_NEAR(back.phi, shape.phi, 1e-15);
        }

        TEST(BendingVector, NegativeXAxisGivesMinusPi)
        {
            // atan2 returns +π here; the canonical range is [−π, π).
            EXPECT_EQ(fromBendingVector(1.0, {-0.1, 0.0}, MotionMode::Spatial, 0.0).phi, -M_PI);
        }

        TEST(BendingVector, StraightKeepsTheGivenAngle)
        {
            const SectionShape straight = fromBendingVector(40.0, Eigen::Vector2d::Zero(), MotionMode::Spatial, 1.25);
            EXPECT_EQ(straight.kappa, 0.0);
            EXPECT_EQ(straight.phi, 1.25);
            EXPECT_EQ(fromBendingVector(40.0, Eigen::Vector2d::Zero(), MotionMode::Spatial, 4.0).phi, wrapAngle(4.0));
        }

        TEST(BendingVector, PlanarIsTheSignedCurvature)
        {
            EXPECT_EQ(bendingVector({30.0, 0.07, M_PI / 2.0}, MotionMode::PlanarYZ), Eigen::Vector2d(0.0, 0.07));
            EXPECT_EQ(bendingVector({30.0, 0.07, -M_PI / 2.0}, MotionMode::PlanarYZ), Eigen::Vector2d(0.0, -0.07));
            // Off-plane shapes project orthogonally onto the plane.
            EXPECT_NEAR(bendingVector({30.0, 0.07, M_PI / 6.0}, MotionMode::PlanarYZ).y(), 0.035, 1e-17);

            const SectionShape down = fromBendingVector(30.0, {0.0, -0.02}, MotionMode::PlanarYZ, M_PI / 2.0);
            EXPECT_EQ(down.kappa, 0.02);
            EXPECT_EQ(down.phi, -M_PI / 2.0);
            EXPECT_EQ(fromBendingVector(30.0, {0.0, 0.02}, MotionMode::PlanarYZ, -M_PI / 2.0).phi, M_PI / 2.0);
            // Straight: keeps the side of the given angle.
            EXPECT_EQ(fromBendingVector(30.0, {0.0, 0.0}, MotionMode::PlanarYZ, -M_PI / 2.0).phi, -M_PI / 2.0);
            EXPECT_EQ(fromBendingVector(30.0, {0.0, 0.0}, MotionMode::PlanarYZ, 0.0).phi, M_PI / 2.0);
        }

        TEST(BendingVectorInterpolateSection, IsLinearInSAndTheBendingVector)
        {
            const SectionShape from{30.0, 0.04, 0.0}, to{40.0, 0.04, M_PI / 2.0};
            const SectionShape half = interpolateSection(from, to, 0.5, MotionMode::Spatial);
            EXPECT_DOUBLE_EQ(half.s, 35.0);
            // b goes from (0.04, 0) to (0, 0.04): halfway is (0.02, 0.02).
            EXPECT_NEAR(half.kappa, 0.02 * std::sqrt(2.0), 1e-15);
            EXPECT_NEAR(half.phi, M_PI / 4.0, 1e-15);
            const SectionShape end = interpolateSection(from, to, 1.0, MotionMode::Spatial);
            EXPECT_DOUBLE_EQ(end.s, 40.0);
            EXPECT_NEAR(end.phi, M_PI / 2.0, 1e-15);
            // Opposite bends pass through straight.
            const SectionShape straight = interpolateSection({30.0, 0.02, 0.3}, {30.0, 0.02, 0.3 + M_PI}, 0.5,
                                                             MotionMode::Spatial);
            EXPECT_NEAR(straight.kappa, 0.0, 1e-17);
        }
    } // namespace
} // namespace crplan
