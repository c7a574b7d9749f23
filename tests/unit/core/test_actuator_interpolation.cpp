// Shapes from actuator lengths and the actuator-length interpolation (docs/trajectories.md §2).
#include "Randomized.hpp"
#include "Robots.hpp"

#include "crplan/base/ShapeSampling.hpp"
#include "crplan/core/ActuatorInterpolation.hpp"
#include "crplan/core/BendingVector.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        TEST(ActuatorInterpolation, LengthsRoundTripToTheShape)
        {
            const SectionParams p = test::oneSection().section(0);
            for (const SectionShape shape :
                 {SectionShape{35.0, 0.05, 0.7}, SectionShape{30.0, 0.02, -2.9}, SectionShape{40.0, 0.01, M_PI / 2.0}})
            {
                const SectionShape back = shapeFromActuatorLengths(p, JonesLimits(p).actuatorLengths(shape), 0.0);
                EXPECT_NEAR(back.s, shape.s, 1e-12);
                EXPECT_NEAR(back.kappa, shape.kappa, 1e-14);
                EXPECT_NEAR(back.phi, shape.phi, 1e-12);
            }
            // Equal lengths: straight, with the given φ.
            const SectionShape straight = shapeFromActuatorLengths(p, {33.0, 33.0, 33.0}, 1.5);
            EXPECT_EQ(straight.s, 33.0);
            EXPECT_EQ(straight.kappa, 0.0);
            EXPECT_EQ(straight.phi, 1.5);
        }

        TEST(ActuatorInterpolation, ActuatorsMoveLinearly)
        {
            const SectionParams p = test::oneSection().section(0);
            const JonesLimits limits(p);
            const SectionShape a{30.0, 0.06, 0.3}, b{40.0, 0.03, -2.0};
            const auto la = limits.actuatorLengths(a), lb = limits.actuatorLengths(b);
            const auto mid = limits.actuatorLengths(interpolateActuatorLengths(p, a, b, 0.25));
            for (int j = 0; j < 3; ++j)
                EXPECT_NEAR(mid[j], 0.75 * la[j] + 0.25 * lb[j], 1e-11);
            EXPECT_EQ(interpolateActuatorLengths(p, a, b, 0.0).phi, a.phi);
            EXPECT_EQ(interpolateActuatorLengths(p, a, b, 1.0).kappa, b.kappa);
        }

        TEST(ActuatorInterpolation, StaysWithinTheLimitsBetweenValidEnds)
        {
            ompl::RNG rng(8);
            for (std::size_t n = 0; n < test::trials(2000); ++n)
            {
                const SectionParams p = test::randomSectionParams(rng);
                const JonesLimits limits(p);
                // Ends on the limit surface are where a bending-vector interpolation leaves it most.
                SectionShape a = sampleSection(limits, rng), b = sampleSection(limits, rng);
                a.kappa = limits.kappaMax(a.s, a.phi);
                b.kappa = limits.kappaMax(b.s, b.phi);
                for (int k = 0; k <= 20; ++k)
                    ASSERT_TRUE(limits.contains(interpolateActuatorLengths(p, a, b, k / 20.0))) << n << " " << k;
            }
        }
    } // namespace
} // namespace crplan
