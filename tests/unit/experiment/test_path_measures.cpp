// Path measures η1…η6 (docs/path-measures.md, eq. 63-68) on hand-made paths whose values are worked out by hand.
#include "crplan/experiment/PathMeasures.hpp"
#include "crplan/core/ConfigurationDistances.hpp"

#include "InputErrors.hpp"
#include "Robots.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crplan;

namespace
{
    using test::octArm;
    using test::oneSection;

    Shape straight(double s1, double s2, double s3)
    {
        return {{s1, 0.0, 0.0}, {s2, 0.0, 0.0}, {s3, 0.0, 0.0}};
    }

    /// U_obs = the total arc length of the configuration: a value known by hand for every shape.
    class TotalLengthPotential final : public ObstaclePotential
    {
    public:
        double evaluate(const SectionShape *shape, const Backbone &backbone) const override
        {
            EXPECT_EQ(backbone.points.size(), 1u + 3u * 18u); // base origin + 18 samples per section
            return shape[0].s + shape[1].s + shape[2].s;
        }
    };

    /// κ_max of the base section at s = 35, φ = 0, by hand (docs/jones-limits.md): f = (0, √3/2, −√3/2), the
    /// switch length (f_max·l_min − f_min·l_max)/(f_max − f_min) = 35, so κ_max = (l_max − s)/(s·d·f_max).
    const double baseKappaMaxAt35 = (42.0 - 35.0) / (35.0 * 3.0 * std::sqrt(3.0) / 2.0);
} // namespace

TEST(PathMeasures, SingleConfigurationHasNoLengthAndItsOwnObstacleTerm)
{
    const TotalLengthPotential potential;
    const PathMeasures m = measurePath(octArm(), {straight(30, 30, 35)}, potential);
    EXPECT_EQ(m.eta1, 0.0);
    EXPECT_EQ(m.eta4, 0.0);
    EXPECT_DOUBLE_EQ(m.eta2, 95.0);
    EXPECT_DOUBLE_EQ(m.eta3, 95.0);
    EXPECT_EQ(m.eta5, 0.0); // straight: κ = 0
    EXPECT_EQ(m.eta6, 0.0);
}

TEST(PathMeasures, LengtheningStraightSectionsMovesEveryLaterEndpoint)
{
    // Section 1 grows by 1 and section 3 by 2: end-points move along z by (1, 1, 3).
    const Robot robot = octArm();
    const Shape a = straight(30, 30, 35), b = straight(31, 30, 37);
    EXPECT_NEAR(workspaceStep(robot, a, b), std::sqrt(1.0 + 1.0 + 9.0), 1e-12);
    // Straight sections: every actuator length equals s, so 3·1 + 3·2.
    EXPECT_NEAR(actuatorStep(robot, a, b), 9.0, 1e-12);
    EXPECT_NEAR(actuatorStep(robot, b, a), 9.0, 1e-12);
}

TEST(PathMeasures, SumsAndMaximaOverAThreeConfigurationPath)
{
    const Robot robot = octArm();
    const TotalLengthPotential potential;
    const PathMeasures m = measurePath(robot, {straight(30, 30, 35), straight(31, 30, 35), straight(31, 32, 35)}, potential);
    // Steps: z of all three end-points +1, then z of end-points 2 and 3 +2.
    EXPECT_NEAR(m.eta1, std::sqrt(3.0) + std::sqrt(8.0), 1e-12);
    EXPECT_NEAR(m.eta4, 3.0 + 6.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.eta2, 95.0 + 96.0 + 98.0);
    EXPECT_DOUBLE_EQ(m.eta3, 98.0);
}

TEST(PathMeasures, BendingToHalfTheLimitCurvature)
{
    const Robot robot = oneSection();
    const double kappa = 0.5 * baseKappaMaxAt35;
    const Shape straightSection = {{35.0, 0.0, 0.0}}, bent = {{35.0, kappa, 0.0}};
    // Actuators s·(1 + κ·d·f_j) with f = (0, √3/2, −√3/2): 35, 35 + 3.5, 35 − 3.5.
    EXPECT_NEAR(actuatorStep(robot, straightSection, bent), 7.0, 1e-9);
    // End-point of the arc (eq. 33), φ = 0: ((1 − cos θ)/κ, 0, sin θ/κ), θ = 35κ.
    const double theta = 35.0 * kappa;
    const Eigen::Vector3d end((1.0 - std::cos(theta)) / kappa, 0.0, std::sin(theta) / kappa);
    EXPECT_NEAR(workspaceStep(robot, straightSection, bent), (end - Eigen::Vector3d(0, 0, 35)).norm(), 1e-9);

    class Zero final : public ObstaclePotential
    {
    public:
        double evaluate(const SectionShape *, const Backbone &) const override { return 0.0; }
    } zero;
    const Shape fullyBent = {{35.0, baseKappaMaxAt35, 0.0}};
    const PathMeasures m = measurePath(robot, {straightSection, bent, fullyBent, bent}, zero);
    EXPECT_NEAR(m.eta5, 0.0 + 0.5 + 1.0 + 0.5, 1e-9);
    EXPECT_NEAR(m.eta6, 1.0, 1e-9);
    EXPECT_NEAR(m.eta4, 7.0 + 7.0 + 7.0, 1e-9);
}

TEST(PathMeasures, SectionsAtALengthLimitAddNoCurvatureRatio)
{
    // s = l_max: κ_max = 0, the ratio is undefined and left out (docs/path-measures.md "where κ_max > 0").
    const Robot robot = oneSection();
    class Zero final : public ObstaclePotential
    {
    public:
        double evaluate(const SectionShape *, const Backbone &) const override { return 0.0; }
    } zero;
    const PathMeasures m = measurePath(robot, {{{42.0, 0.0, 0.0}}}, zero);
    EXPECT_EQ(m.eta5, 0.0);
    EXPECT_TRUE(std::isfinite(m.eta6));
}

TEST(PathMeasures, ContactMakesTheObstacleMeasuresInfinite)
{
    class ContactAtLongBase final : public ObstaclePotential
    {
    public:
        double evaluate(const SectionShape *shape, const Backbone &) const override
        {
            return shape[0].s > 30.5 ? std::numeric_limits<double>::infinity() : 2.0;
        }
    } potential;
    const PathMeasures m = measurePath(octArm(), {straight(30, 30, 35), straight(31, 30, 35)}, potential);
    EXPECT_TRUE(std::isinf(m.eta2));
    EXPECT_TRUE(std::isinf(m.eta3));
}

TEST(PathMeasures, BadInputIsRejected)
{
    const Robot robot = octArm();
    const TotalLengthPotential potential;
    test::expectInputError([&] { measurePath(robot, {}, potential); }, {"no configurations"});
    test::expectInputError([&] { measurePath(robot, {straight(30, 30, 35), {{30, 0, 0}}}, potential); },
                           {"configuration 1", "1 given"});
    test::expectInputError([&] { actuatorStep(robot, straight(30, 30, 35), {{30, 0, 0}}); }, {"1 given"});
    EXPECT_THROW(workspaceStep(robot, straight(30, 30, 35), {{30, 0, 0}}), InputError);
}
