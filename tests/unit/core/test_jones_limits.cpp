// Actuator lengths and the Jones actuator-length limits (docs/jones-limits.md, eq. 51-53, 55).
#include "Randomized.hpp"
#include "Robots.hpp"

#include "crplan/core/JonesLimits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crplan
{
    namespace
    {
        using test::octArm;

        /// Where the three actuators sit around the backbone (angle in the section's cross-section):
        /// +y, then 120° apart. The actuator facing the bending direction φ is on the inside of
        /// the bend and shortens most.
        constexpr double actuatorAngles[3] = {M_PI / 2, -5 * M_PI / 6, -M_PI / 6};

        /// An actuator at offset δ towards the centre of curvature runs on a circle of radius
        /// 1/κ − δ over the same θ: its length is s·(1 − κ·δ).
        double offsetCurveLength(const SectionShape &q, double d, double actuatorAngle)
        {
            return q.s * (1.0 - q.kappa * d * std::cos(actuatorAngle - q.phi));
        }

        /// docs/jones-limits.md's piecewise κ_max, from the actuator geometry above.
        double specKappaMax(const SectionParams &p, double s, double phi)
        {
            double fMax = -2.0, fMin = 2.0;
            for (const double angle : actuatorAngles)
            {
                const double f = -std::cos(angle - phi);
                fMax = std::max(fMax, f);
                fMin = std::min(fMin, f);
            }
            const double switchLength = (fMax * p.lMin - fMin * p.lMax) / (fMax - fMin);
            return s >= switchLength ? (p.lMax - s) / (s * p.d * fMax) : (p.lMin - s) / (s * p.d * fMin);
        }

        /// The OctArm VI sections and as many random ones.
        std::vector<SectionParams> sectionsUnderTest()
        {
            std::vector<SectionParams> out = octArm().sections();
            ompl::RNG rng(21);
            for (int i = 0; i < 3; ++i)
                out.push_back(test::randomSectionParams(rng));
            return out;
        }

        /// Golden-section search for the maximum of a unimodal f on [a, b].
        template <typename F> double maximize(F f, double a, double b)
        {
            const double g = (std::sqrt(5.0) - 1.0) / 2.0;
            for (int n = 0; n < 200; ++n)
            {
                const double c = b - g * (b - a), d = a + g * (b - a);
                if (f(c) > f(d))
                    b = d;
                else
                    a = c;
            }
            return f(0.5 * (a + b));
        }
    } // namespace

    TEST(JonesLimits, StraightSectionHasEveryActuatorAtItsLength)
    {
        const JonesLimits limits(octArm().section(0));
        for (const double phi : {-3.0, 0.0, 0.4, 2.0})
            for (const double l : limits.actuatorLengths({33.0, 0.0, phi}))
                EXPECT_EQ(l, 33.0);
    }

    TEST(JonesLimits, ActuatorLengthsByHand)
    {
        // d = 3, s = 30, κ = 0.05: κ·d = 0.15. Bending towards −y (φ = −π/2) stretches the +y
        // actuator by s·κ·d and shortens the other two by half that; bending along +x (φ = 0)
        // leaves the +y actuator alone and moves the others by ±s·κ·d·√3/2.
        const JonesLimits limits(octArm().section(0));
        const auto down = limits.actuatorLengths({30.0, 0.05, -M_PI / 2});
        EXPECT_NEAR(down[0], 34.5, 1e-12);
        EXPECT_NEAR(down[1], 27.75, 1e-12);
        EXPECT_NEAR(down[2], 27.75, 1e-12);
        const auto along = limits.actuatorLengths({30.0, 0.05, 0.0});
        EXPECT_NEAR(along[0], 30.0, 1e-12);
        EXPECT_NEAR(along[1], 30.0 + 4.5 * std::sqrt(3.0) / 2, 1e-12);
        EXPECT_NEAR(along[2], 30.0 - 4.5 * std::sqrt(3.0) / 2, 1e-12);
    }

    TEST(JonesLimits, ActuatorLengthsAreOffsetCurveLengths)
    {
        ompl::RNG rng(22);
        for (const SectionParams &p : sectionsUnderTest())
        {
            const JonesLimits limits(p);
            for (int n = 0; n < 1000; ++n)
            {
                const SectionShape q{rng.uniformReal(p.lMin, p.lMax), rng.uniformReal(0, 0.3),
                                     rng.uniformReal(-M_PI, M_PI)};
                const auto l = limits.actuatorLengths(q);
                for (int j = 0; j < 3; ++j)
                    EXPECT_NEAR(l[j], offsetCurveLength(q, p.d, actuatorAngles[j]), 1e-12 * q.s);
                // Equally spaced actuators: the backbone is their mean.
                EXPECT_NEAR((l[0] + l[1] + l[2]) / 3.0, q.s, 1e-12 * q.s);
            }
        }
    }

    TEST(JonesLimits, KappaMaxMatchesTheSpecsPiecewiseFormula)
    {
        ompl::RNG rng(23);
        for (const SectionParams &p : sectionsUnderTest())
        {
            const JonesLimits limits(p);
            for (int n = 0; n < 10000; ++n)
            {
                const double s = rng.uniformReal(p.lMin, p.lMax), phi = rng.uniformReal(-4.0, 4.0);
                const double expected = specKappaMax(p, s, phi);
                EXPECT_NEAR(limits.kappaMax(s, phi), expected, 1e-12 * std::max(expected, 1e-3)) << s << " " << phi;
            }
            EXPECT_EQ(limits.kappaMax(p.lMin, 0.3), 0.0);
            EXPECT_EQ(limits.kappaMax(p.lMin * 0.99, 0.3), 0.0);
            EXPECT_EQ(limits.kappaMax(p.lMax * 1.01, 0.3), 0.0);
        }
    }

    TEST(JonesLimits, KappaMaxBoundIffActuatorsWithinTheirRange)
    {
        // κ <= κ_max(s, φ) ⟺ all three actuator lengths in [l_min, l_max] (docs/jones-limits.md), and
        // kappaBound() bounds κ_max everywhere.
        const std::vector<SectionParams> sections = sectionsUnderTest();
        ompl::RNG rng(24);
        std::size_t within = 0;
        const std::size_t total = test::trials(120000);
        for (std::size_t n = 0; n < total; ++n)
        {
            const SectionParams &p = sections[n % sections.size()];
            const JonesLimits limits(p);
            const SectionShape q{rng.uniformReal(p.lMin, p.lMax), rng.uniformReal(0.0, 1.5 * limits.kappaBound()),
                                 rng.uniformReal(-M_PI, M_PI)};
            const double kappaMax = limits.kappaMax(q.s, q.phi);
            const auto l = limits.actuatorLengths(q);
            const bool actuatorsInRange =
                std::all_of(l.begin(), l.end(), [&](double x) { return x >= p.lMin && x <= p.lMax; });
            const bool belowKappaMax = q.kappa <= kappaMax;
            ASSERT_EQ(belowKappaMax, actuatorsInRange) << q.s << " " << q.kappa << " " << q.phi;
            EXPECT_EQ(limits.contains(q), belowKappaMax);
            EXPECT_EQ(limits.report(q).within, belowKappaMax);
            EXPECT_LE(kappaMax, limits.kappaBound());
            within += belowKappaMax;
        }
        // Both sides of the boundary were exercised.
        EXPECT_GT(within, total / 10);
        EXPECT_LT(within, total - total / 10);
    }

    TEST(JonesLimits, KappaBoundIsAttained)
    {
        for (const SectionParams &p : sectionsUnderTest())
        {
            const JonesLimits limits(p);
            // For each φ, κ_max(·, φ) rises then falls in s (the two branches of docs/jones-limits.md), so
            // both searches below are over unimodal functions; φ has period 2π/3.
            const auto bestOverS = [&](double phi)
            { return maximize([&](double s) { return limits.kappaMax(s, phi); }, p.lMin, p.lMax); };
            const int steps = 1000;
            const double step = (2 * M_PI / 3) / steps;
            double bestPhi = 0.0, best = 0.0;
            for (int k = 0; k < steps; ++k)
            {
                const double phi = -M_PI + (k + 0.5) * step;
                if (const double v = bestOverS(phi); v > best)
                {
                    best = v;
                    bestPhi = phi;
                }
            }
            best = maximize(bestOverS, bestPhi - step, bestPhi + step);
            EXPECT_NEAR(best, limits.kappaBound(), 1e-6);
            EXPECT_LE(best, limits.kappaBound() * (1 + 1e-12));

            // Where it is attained one actuator is at l_max and the other two at l_min.
            const double s = (2 * p.lMin + p.lMax) / 3;
            auto l = limits.actuatorLengths({s, limits.kappaBound(), -M_PI / 2});
            std::sort(l.begin(), l.end());
            EXPECT_NEAR(l[0], p.lMin, 1e-9);
            EXPECT_NEAR(l[1], p.lMin, 1e-9);
            EXPECT_NEAR(l[2], p.lMax, 1e-9);
        }
    }

    TEST(JonesLimits, ReportNamesTheReason)
    {
        const SectionParams p = octArm().section(0); // l in [28, 42], d = 3
        const JonesLimits limits(p);
        const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
        struct Case
        {
            SectionShape shape;
            LimitViolation violation;
            const char *text;
        };
        const Case cases[] = {
            {{35.0, 0.01, 0.3}, LimitViolation::None, "within limits"},
            {{35.0, 0.0, 0.0}, LimitViolation::None, "within limits"},
            {{27.0, 0.0, 0.0}, LimitViolation::LengthBelowMin, "below l_min"},
            {{43.0, 0.0, 0.0}, LimitViolation::LengthAboveMax, "above l_max"},
            {{35.0, 0.09, 0.3}, LimitViolation::CurvatureAboveMax, "above kappa_max"},
            {{35.0, -0.01, 0.3}, LimitViolation::NegativeCurvature, "negative"},
            {{nan, 0.01, 0.3}, LimitViolation::NonFinite, "not finite"},
            {{35.0, nan, 0.3}, LimitViolation::NonFinite, "not finite"},
            {{35.0, 0.01, nan}, LimitViolation::NonFinite, "not finite"},
            {{35.0, inf, 0.3}, LimitViolation::NonFinite, "not finite"},
        };
        for (const Case &k : cases)
        {
            const SectionLimitReport r = limits.report(k.shape);
            EXPECT_EQ(r.violation, k.violation) << r.describe();
            EXPECT_EQ(r.within, k.violation == LimitViolation::None);
            EXPECT_EQ(limits.contains(k.shape), r.within) << r.describe();
            EXPECT_NE(r.describe().find(k.text), std::string::npos) << r.describe();
        }
        // The report carries the numbers behind its verdict.
        const SectionLimitReport bent = limits.report({35.0, 0.09, 0.3});
        EXPECT_DOUBLE_EQ(bent.kappaMax, limits.kappaMax(35.0, 0.3));
        EXPECT_GT(*std::max_element(bent.actuatorLengths.begin(), bent.actuatorLengths.end()), p.lMax);
    }

    TEST(JonesLimits, RobotReportsEverySection)
    {
        const Robot robot = octArm();
        const Shape shape{{30, 0, 0}, {20, 0, 0}, {40, 0.5, 0}};
        EXPECT_FALSE(withinLimits(robot, shape.data()));
        const auto reports = limitReport(robot, shape);
        ASSERT_EQ(reports.size(), 3u);
        EXPECT_EQ(reports[0].violation, LimitViolation::None);
        EXPECT_EQ(reports[1].violation, LimitViolation::LengthBelowMin);
        EXPECT_EQ(reports[2].violation, LimitViolation::CurvatureAboveMax);
        const Shape start{{30, 0, 0}, {30, 0, 0}, {35, 0, 0}};
        EXPECT_TRUE(withinLimits(robot, start.data()));
        EXPECT_THROW(limitReport(robot, Shape(2)), InputError);
    }
} // namespace crplan
