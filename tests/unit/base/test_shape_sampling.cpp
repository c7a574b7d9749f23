// The shape sampler (ShapeSampling.hpp, docs/jones-limits.md): every draw within the Jones limits, in
// both motion modes, and the draws cover the limits.
#include "Randomized.hpp"
#include "Robots.hpp"

#include "crplan/base/ShapeSampling.hpp"
#include "crplan/core/JonesLimits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace crplan
{
    namespace
    {
        using test::octArm;
    } // namespace

    TEST(ShapeSampling, EveryDrawIsWithinLimits)
    {
        const Robot robot = octArm();
        for (const MotionMode motion : {MotionMode::Spatial, MotionMode::PlanarYZ})
        {
            ompl::RNG rng(25);
            std::size_t valid = 0;
            const std::size_t draws = test::trials(100000);
            std::vector<double> lowestS(3, 1e9), highestS(3, 0.0), highestKappaFraction(3, 0.0);
            for (std::size_t n = 0; n < draws; ++n)
            {
                const Shape shape = sampleShape(robot, rng, motion);
                valid += withinLimits(robot, shape.data());
                for (std::size_t i = 0; i < 3; ++i)
                {
                    const double kappaMax = JonesLimits(robot.section(i)).kappaMax(shape[i].s, shape[i].phi);
                    lowestS[i] = std::min(lowestS[i], shape[i].s);
                    highestS[i] = std::max(highestS[i], shape[i].s);
                    if (kappaMax > 0)
                        highestKappaFraction[i] = std::max(highestKappaFraction[i], shape[i].kappa / kappaMax);
                    if (motion == MotionMode::PlanarYZ)
                        EXPECT_EQ(std::abs(shape[i].phi), M_PI / 2);
                }
            }
            EXPECT_EQ(valid, draws);
            // ...and the draws cover the limits, not a corner of them.
            for (std::size_t i = 0; i < 3; ++i)
            {
                const SectionParams &p = robot.section(i);
                EXPECT_LT(lowestS[i], p.lMin + 0.01 * (p.lMax - p.lMin));
                EXPECT_GT(highestS[i], p.lMax - 0.01 * (p.lMax - p.lMin));
                EXPECT_GT(highestKappaFraction[i], 0.99);
            }
        }
    }
} // namespace crplan
