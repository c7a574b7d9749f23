// Densified, timed trajectories from a path (docs/trajectories.md): ends, timing, speed and
// acceleration limits, the Jones limits in between.
#include "InputErrors.hpp"
#include "Randomized.hpp"
#include "Robots.hpp"

#include "crplan/base/ShapeSampling.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/teleop/ActuatorTrajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        using test::octArm;

        /// Largest first and second differences of any actuator over consecutive samples, with the
        /// arm at rest before the first and after the last.
        std::pair<double, double> largestDifferences(const Robot &robot, const std::vector<TimedShape> &samples)
        {
            std::vector<Shape> all{samples.front().shape, samples.front().shape};
            for (const TimedShape &sample : samples)
                all.push_back(sample.shape);
            all.push_back(samples.back().shape);
            double first = 0.0, second = 0.0;
            for (std::size_t k = 1; k + 1 < all.size(); ++k)
                for (std::size_t i = 0; i < robot.size(); ++i)
                {
                    const JonesLimits limits(robot.section(i));
                    const auto l0 = limits.actuatorLengths(all[k - 1][i]), l1 = limits.actuatorLengths(all[k][i]),
                               l2 = limits.actuatorLengths(all[k + 1][i]);
                    for (int j = 0; j < 3; ++j)
                    {
                        first = std::max(first, std::abs(l1[j] - l0[j]));
                        second = std::max(second, std::abs(l2[j] - 2.0 * l1[j] + l0[j]));
                    }
                }
            return {first, second};
        }

        TEST(ActuatorTrajectory, StraightExtensionAtConstantSpeed)
        {
            const Robot robot = test::oneSection();
            const std::vector<Shape> path{{{30.0, 0.0, 0.0}}, {{31.0, 0.0, 0.0}}};
            const auto samples = timeParameterise(robot, MotionMode::Spatial, path, ShapeInterpolation::ActuatorLengths,
                                                  {10.0, 1.0, {}});
            ASSERT_EQ(samples.size(), 11u);
            EXPECT_EQ(samples.front().t, 0.0);
            EXPECT_EQ(samples.back().t, 1.0);
            EXPECT_NEAR(samples[5].shape[0].s, 30.5, 1e-12);
            EXPECT_EQ(samples.back().shape[0].s, 31.0);
        }

        TEST(ActuatorTrajectory, StraightExtensionWithAnAccelerationLimit)
        {
            // 1 cm at 1 cm/s and 1 cm/s²: a triangle of 2 s, at half way after 1 s.
            const Robot robot = test::oneSection();
            const std::vector<Shape> path{{{30.0, 0.0, 0.0}}, {{31.0, 0.0, 0.0}}};
            const auto samples = timeParameterise(robot, MotionMode::Spatial, path, ShapeInterpolation::ActuatorLengths,
                                                  {10.0, 1.0, 1.0});
            ASSERT_EQ(samples.size(), 21u);
            EXPECT_NEAR(samples[5].shape[0].s, 30.125, 1e-12);
            EXPECT_NEAR(samples[10].shape[0].s, 30.5, 1e-12);
            EXPECT_NEAR(samples[15].shape[0].s, 30.875, 1e-12);
        }

        TEST(ActuatorTrajectory, RandomPathsKeepEveryLimitAndEndAtThePathsEnds)
        {
            const Robot robot = octArm();
            ompl::RNG rng(3);
            for (const ShapeInterpolation interpolation :
                 {ShapeInterpolation::ActuatorLengths, ShapeInterpolation::BendingVector})
                for (int n = 0; n < 10; ++n)
                {
                    std::vector<Shape> path(4);
                    for (Shape &state : path)
                        state = sampleShape(robot, rng);
                    const TrajectoryLimits limits{20.0, 5.0, n % 2 ? std::optional(4.0) : std::nullopt};
                    const auto samples = timeParameterise(robot, MotionMode::Spatial, path, interpolation, limits);
                    EXPECT_EQ(samples.front().shape[0].kappa, path.front()[0].kappa);
                    EXPECT_EQ(samples.back().shape[2].phi, path.back()[2].phi);
                    EXPECT_EQ(samples.back().segment, 2u);
                    for (std::size_t k = 1; k < samples.size(); ++k)
                        ASSERT_NEAR(samples[k].t - samples[k - 1].t, 0.05, 1e-12);
                    const auto [first, second] = largestDifferences(robot, samples);
                    EXPECT_LE(first, 5.0 / 20.0 * (1.0 + 1e-9));
                    if (limits.maxAccel)
                        EXPECT_LE(second, 4.0 / 400.0 * (1.0 + 1e-9));
                    if (interpolation == ShapeInterpolation::ActuatorLengths)
                        for (const TimedShape &sample : samples)
                            ASSERT_TRUE(withinLimits(robot, sample.shape.data())) << sample.t;
                }
        }

        TEST(ActuatorTrajectory, ASingleStateIsOneSample)
        {
            const Robot robot = test::oneSection();
            const auto samples =
                timeParameterise(robot, MotionMode::Spatial, {{{30.0, 0.01, 0.0}}, {{30.0, 0.01, 0.0}}},
                                 ShapeInterpolation::BendingVector, {});
            EXPECT_EQ(samples.size(), 1u);
        }

        TEST(ActuatorTrajectory, BadLimitsAreInputErrors)
        {
            const Robot robot = test::oneSection();
            const std::vector<Shape> path{{{30.0, 0.0, 0.0}}};
            const auto timed = [&](TrajectoryLimits limits) {
                return [=]
                { timeParameterise(robot, MotionMode::Spatial, path, ShapeInterpolation::ActuatorLengths, limits); };
            };
            test::expectInputError(timed({0.0, 1.0, {}}), {"rate"});
            test::expectInputError(timed({10.0, -1.0, {}}), {"speed"});
            test::expectInputError(timed({10.0, 1.0, 0.0}), {"acceleration"});
            test::expectInputError(
                [&] { timeParameterise(robot, MotionMode::Spatial, {}, ShapeInterpolation::ActuatorLengths, {}); },
                {"no states"});
            test::expectInputError([] { parseShapeInterpolation("spline", "--interpolation"); }, {"spline"});
        }
    } // namespace
} // namespace crplan
