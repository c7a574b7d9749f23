// MotionBound's proven rates and limitsHoldAlong (docs/motion-model.md §2-3) against dense sampling
// of the motion itself: backbone points by BackboneSampler, limits by JonesLimits.
#include "Randomized.hpp"
#include "Robots.hpp"

#include "crplan/base/ShapeSampling.hpp"
#include "crplan/core/BackboneSampler.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/core/MotionBound.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        Shape randomShape(const Robot &robot, ompl::RNG &rng, MotionMode motion)
        {
            Shape shape;
            for (std::size_t i = 0; i < robot.size(); ++i)
                shape.push_back(sampleSection(JonesLimits(robot.section(i)), rng, motion));
            return shape;
        }

        Shape along(const Robot &robot, MotionMode motion, ShapeInterpolation model, const Shape &a, const Shape &b,
                    double t)
        {
            Shape out(a.size());
            for (std::size_t i = 0; i < a.size(); ++i)
                out[i] = interpolateShape(robot.section(i), motion, model, a[i], b[i], t);
            return out;
        }

        /// The largest speed of any backbone point over `steps` equal steps of the motion (cm per unit t).
        double sampledPointSpeed(const Robot &robot, MotionMode motion, ShapeInterpolation model, const Shape &a,
                                 const Shape &b, unsigned steps)
        {
            const BackboneSampler sampler(16);
            Backbone previous = sampler.sample(robot, a), current;
            double fastest = 0.0;
            for (unsigned k = 1; k <= steps; ++k)
            {
                current = sampler.sample(robot, along(robot, motion, model, a, b, double(k) / steps));
                for (std::size_t p = 0; p < current.points.size(); ++p)
                    fastest = std::max(fastest, (current.points[p] - previous.points[p]).norm() * steps);
                std::swap(previous, current);
            }
            return fastest;
        }

        struct Case
        {
            MotionMode motion;
            ShapeInterpolation model;
        };
        const Case cases[] = {{MotionMode::Spatial, ShapeInterpolation::ActuatorLengths},
                              {MotionMode::Spatial, ShapeInterpolation::BendingVector},
                              {MotionMode::PlanarYZ, ShapeInterpolation::ActuatorLengths},
                              {MotionMode::PlanarYZ, ShapeInterpolation::BendingVector}};

        TEST(MotionBound, NoBackbonePointMovesFasterThanTheBound)
        {
            const Robot robot = test::octArm();
            ompl::RNG rng(5);
            for (const Case &c : cases)
            {
                double tightest = 0.0;
                for (std::size_t trial = 0; trial < test::trials(200); ++trial)
                {
                    const Shape a = randomShape(robot, rng, c.motion), b = randomShape(robot, rng, c.motion);
                    const MotionBound bound(robot, c.motion, c.model, a.data(), b.data(), 16);
                    const double sampled = sampledPointSpeed(robot, c.motion, c.model, a, b, 400);
                    ASSERT_LE(sampled, bound.pointRate()) << toString(c.model) << " trial " << trial;
                    tightest = std::max(tightest, sampled / bound.pointRate());
                }
                // Not vacuous: the bound is within a small factor of what the arm does somewhere.
                EXPECT_GT(tightest, 0.2) << toString(c.model);
            }
        }

        TEST(MotionBound, StandingStillHasRateZero)
        {
            const Robot robot = test::octArm();
            const Shape shape{{30, 0.02, 0.4}, {35, 0.0, 0.0}, {40, 0.05, -2.0}};
            for (const Case &c : cases)
            {
                const MotionBound bound(robot, c.motion, c.model, shape.data(), shape.data(), 16);
                EXPECT_EQ(bound.clearanceRate(), 0.0);
            }
        }

        TEST(MotionBound, SagittaRateBoundsTheChordAllowance)
        {
            // The sagitta of a chord spanning s/m of an arc of curvature κ: (1 − cos(κs/2m))/κ.
            const auto sagitta = [](const SectionShape &shape, double m)
            { return shape.kappa == 0.0 ? 0.0 : (1.0 - std::cos(shape.kappa * shape.s / (2.0 * m))) / shape.kappa; };
            const Robot robot = test::octArm();
            ompl::RNG rng(6);
            for (const Case &c : cases)
                for (std::size_t trial = 0; trial < test::trials(100); ++trial)
                {
                    const Shape a = randomShape(robot, rng, c.motion), b = randomShape(robot, rng, c.motion);
                    const MotionBound bound(robot, c.motion, c.model, a.data(), b.data(), 16);
                    const unsigned steps = 400;
                    Shape previous = a;
                    for (unsigned k = 1; k <= steps; ++k)
                    {
                        const Shape current = along(robot, c.motion, c.model, a, b, double(k) / steps);
                        for (std::size_t i = 0; i < a.size(); ++i)
                            ASSERT_LE(std::abs(sagitta(current[i], 16) - sagitta(previous[i], 16)) * steps,
                                      bound.sagittaRate() + 1e-12);
                        previous = current;
                    }
                }
        }

        TEST(MotionBound, LimitsHoldAlongAgreesWithDenseSampling)
        {
            const Robot robot = test::octArm();
            ompl::RNG rng(7);
            unsigned leaving = 0;
            for (const Case &c : cases)
                for (std::size_t trial = 0; trial < test::trials(400); ++trial)
                {
                    const Shape a = randomShape(robot, rng, c.motion), b = randomShape(robot, rng, c.motion);
                    const bool holds = limitsHoldAlong(robot, c.motion, c.model, a.data(), b.data());
                    bool sampled = true;
                    for (unsigned k = 1; k < 1000 && sampled; ++k)
                    {
                        const Shape s = along(robot, c.motion, c.model, a, b, k / 1000.0);
                        sampled = withinLimits(robot, s.data());
                    }
                    if (c.model == ShapeInterpolation::ActuatorLengths)
                        ASSERT_TRUE(holds && sampled) << "trial " << trial;
                    else if (!sampled)
                        ASSERT_FALSE(holds) << "trial " << trial; // every dense violation is found
                    leaving += !holds;
                }
            EXPECT_GT(leaving, 0u); // bending motions do leave the limits
        }
    } // namespace
} // namespace crplan
