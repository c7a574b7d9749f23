// The thesis' IK variant (docs/kinematics.md §4 acos form, §6 on-axis test) against the default half-angle IK.
#include "Randomized.hpp"

#include "crplan/core/Kinematics.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/base/ShapeSampling.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crplan;

namespace
{
    IkOptions thesisIk()
    {
        IkOptions o;
        o.variant = IkVariant::Thesis;
        return o;
    }

    /// acos loses precision where its argument nears ±1 (θ near 0 or π): keep away from those.
    bool wellConditioned(const SectionShape &shape)
    {
        const double theta = shape.theta();
        return std::abs(std::sin(theta)) > 0.05 && std::abs(std::cos(theta) + 1.0) > 1e-3;
    }
} // namespace

TEST(ThesisIk, AgreesWithTheHalfAngleFormAwayFromTheAxis)
{
    ompl::RNG rng(7);
    std::size_t compared = 0;
    for (std::size_t trial = 0; trial < test::trials(20000); ++trial)
    {
        const double s = rng.uniformReal(5.0, 60.0);
        const SectionShape shape{s, rng.uniformReal(0.0, 6.2) / s, rng.uniformReal(-M_PI, M_PI)};
        if (!wellConditioned(shape))
            continue;
        const Eigen::Vector3d end = sectionEndpoint(shape);
        SectionShape halfAngle, thesis;
        ASSERT_EQ(solveSection(end, 0.0, halfAngle), IkFailure::None);
        ASSERT_EQ(solveSection(end, 0.0, thesis, thesisIk()), IkFailure::None) << end.transpose();
        EXPECT_NEAR(thesis.s, halfAngle.s, 1e-9);
        EXPECT_NEAR(thesis.kappa, halfAngle.kappa, 1e-9);
        EXPECT_NEAR(thesis.phi, halfAngle.phi, 1e-9);
        EXPECT_NEAR(thesis.s, shape.s, 1e-9);
        ++compared;
    }
    EXPECT_GT(compared, test::trials(20000) / 2);
}

TEST(ThesisIk, ChainAgreesOnTheOctArm)
{
    // Section by section in the frame left by the previous section (docs/kinematics.md §4), both variants.
    const Robot robot = loadRobot(bundledFile("robots/octarm6.yaml"));
    ompl::RNG rng(3);
    for (std::size_t trial = 0; trial < test::trials(2000); ++trial)
    {
        const Shape shape = sampleShape(robot, rng);
        bool conditioned = true;
        for (const SectionShape &section : shape)
            conditioned = conditioned && wellConditioned(section);
        if (!conditioned)
            continue;
        const Points end = forwardKinematics(robot, shape);
        const Shape halfAngle = inverseKinematics(robot, end);
        const Shape thesis = inverseKinematics(robot, end, thesisIk());
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            EXPECT_NEAR(thesis[i].s, halfAngle[i].s, 1e-9);
            EXPECT_NEAR(thesis[i].kappa, halfAngle[i].kappa, 1e-9);
            EXPECT_NEAR(thesis[i].phi, halfAngle[i].phi, 1e-9);
        }
    }
}

TEST(ThesisIk, OnAxisTestOfTheThesis)
{
    // |x| < 1e-4 and |y| < 1e-4: straight, φ = 0 (not the previous φ), s = z.
    SectionShape out;
    ASSERT_EQ(solveSection({5e-5, -9e-5, 30.0}, 1.0, out, thesisIk()), IkFailure::None);
    EXPECT_EQ(out.s, 30.0);
    EXPECT_EQ(out.kappa, 0.0);
    EXPECT_EQ(out.phi, 0.0);
    // The half-angle form bends there (its tolerance is 1e-12 cm).
    SectionShape bent;
    ASSERT_EQ(solveSection({5e-5, -9e-5, 30.0}, 1.0, bent), IkFailure::None);
    EXPECT_GT(bent.kappa, 0.0);
    // Only one coordinate inside: not on the axis.
    ASSERT_EQ(solveSection({2e-4, 0.0, 30.0}, 1.0, out, thesisIk()), IkFailure::None);
    EXPECT_GT(out.kappa, 0.0);
    EXPECT_NEAR(out.phi, 0.0, 1e-12);
    // At the base and straight behind it there is no section.
    EXPECT_EQ(solveSection({0.0, 0.0, 0.0}, 0.0, out, thesisIk()), IkFailure::AtOrigin);
    EXPECT_EQ(solveSection({1e-5, 0.0, -3.0}, 0.0, out, thesisIk()), IkFailure::OnNegativeAxis);
    EXPECT_EQ(solveSection({NAN, 0.0, 3.0}, 0.0, out, thesisIk()), IkFailure::NonFinite);
}

TEST(ThesisIk, BentPastHalfATurnUsesTheSecondBranch)
{
    // z ≤ 0: θ = 2π − acos(1 − κr). A quarter circle past a half turn (θ = 3π/2).
    const SectionShape shape{30.0, 1.5 * M_PI / 30.0, 0.7};
    const Eigen::Vector3d end = sectionEndpoint(shape);
    ASSERT_LT(end.z(), 0.0);
    SectionShape out;
    ASSERT_EQ(solveSection(end, 0.0, out, thesisIk()), IkFailure::None);
    EXPECT_NEAR(out.s, shape.s, 1e-9);
    EXPECT_NEAR(out.kappa, shape.kappa, 1e-12);
    EXPECT_NEAR(out.phi, shape.phi, 1e-12);
}
