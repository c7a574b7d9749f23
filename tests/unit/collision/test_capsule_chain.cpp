// CapsuleChain: the conservative body (docs/kinematics.md §3 "A conservative body"). Each arc
// chord's capsule is grown by its sagitta, so the reported clearance is never above the true
// tube's, which is measured here independently: the backbone curve from sectionFrames and
// sectionPoint (not the sampler's chords), point distances from PointObstacleDistance, and a 1-D
// minimisation along the curve.
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/collision/detail/CapsuleChain.hpp"

#include "crplan/base/ShapeSampling.hpp"
#include "crplan/collision/PointObstacleDistance.hpp"
#include "crplan/core/JonesLimits.hpp"

#include "Randomized.hpp"
#include "Scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace crplan
{
    namespace
    {
        constexpr double inf = std::numeric_limits<double>::infinity();

        /// The least of f over [0, 1]: f sampled at `samples` + 1 points, then each sampled local
        /// minimum refined by golden-section search between its neighbours (f is smooth there).
        double minimiseAlong(const std::function<double(double)> &f, int samples)
        {
            std::vector<double> values(std::size_t(samples) + 1);
            for (int j = 0; j <= samples; ++j)
                values[std::size_t(j)] = f(double(j) / samples);
            double best = *std::min_element(values.begin(), values.end());
            const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
            for (int j = 0; j <= samples; ++j)
            {
                const double v = values[std::size_t(j)];
                if ((j > 0 && values[std::size_t(j - 1)] < v) || (j < samples && values[std::size_t(j + 1)] < v))
                    continue;
                double a = double(std::max(j - 1, 0)) / samples, b = double(std::min(j + 1, samples)) / samples;
                double c = b - golden * (b - a), d = a + golden * (b - a);
                double fc = f(c), fd = f(d);
                for (int i = 0; i < 80 && b - a > 1e-15; ++i)
                {
                    if (fc < fd)
                    {
                        b = d, d = c, fd = fc;
                        c = b - golden * (b - a), fc = f(c);
                    }
                    else
                    {
                        a = c, c = d, fc = fd;
                        d = a + golden * (b - a), fd = f(d);
                    }
                }
                best = std::min({best, fc, fd});
            }
            return best;
        }

        /// The true tube's clearance: the least signed distance from the backbone curve (every
        /// section's arc and dead length) to each obstacle, less the section's radius, at least 0.
        double tubeClearance(const Robot &robot, const Shape &shape, const std::vector<Obstacle> &obstacles)
        {
            const std::vector<SectionFrames> frames = sectionFrames(robot, shape);
            double best = inf;
            for (const Obstacle &o : obstacles)
                for (std::size_t i = 0; i < robot.size(); ++i)
                {
                    const SectionParams &section = robot.section(i);
                    const auto arc = [&](double t)
                    { return signedDistance(o, frames[i].base.apply(sectionPoint(shape[i], t))); };
                    const Frame &end = frames[i].arcEnd;
                    const auto dead = [&](double t)
                    { return signedDistance(o, end.p + t * section.deadLength * end.R.col(2)); };
                    best = std::min(best, minimiseAlong(arc, 2000) - section.radius);
                    if (section.deadLength > 0.0)
                        best = std::min(best, minimiseAlong(dead, 200) - section.radius);
                }
            return std::max(0.0, best);
        }

        /// The clearance of the body as it was before the sagitta: capsules of the section's radius
        /// on the chords between the backbone samples.
        double chordClearance(const Robot &robot, const Shape &shape, const std::vector<Obstacle> &obstacles)
        {
            const Backbone backbone = BackboneSampler(16).sample(robot, shape);
            double best = inf;
            for (const Obstacle &o : obstacles)
                for (std::size_t k = 0; k + 1 < backbone.points.size(); ++k)
                {
                    const Eigen::Vector3d a = backbone.points[k], b = backbone.points[k + 1];
                    const auto along = [&](double t) { return signedDistance(o, a + t * (b - a)); };
                    best = std::min(best, minimiseAlong(along, 8) - robot.section(backbone.section[k + 1]).radius);
                }
            return std::max(0.0, best);
        }
    } // namespace

    TEST(CapsuleChain, SagittaIsTheArcsDistanceFromItsChord)
    {
        // 90° of arc per chord at radius 10 cm: the chord's midpoint is 10·(1 − cos 45°) from the arc.
        const SectionShape quarter{M_PI / 2 * 10.0 * 16, 0.1, 0.3};
        EXPECT_NEAR(arcChordSagitta(quarter, 16), 10.0 * (1.0 - std::cos(M_PI / 4)), 1e-12);
        // Straight sections have none; nearly straight ones ~ κΔσ²/8, without cancellation.
        EXPECT_EQ(arcChordSagitta({30.0, 0.0, 0.0}, 16), 0.0);
        const double step = 30.0 / 16;
        EXPECT_NEAR(arcChordSagitta({30.0, 1e-9, 0.0}, 16) / (1e-9 * step * step / 8), 1.0, 1e-9);
        // Past a whole turn per chord every point of the circle is within its diameter.
        EXPECT_EQ(arcChordSagitta({2.5 * M_PI * 16, 1.0, 0.0}, 16), 2.0);
    }

    TEST(CapsuleChain, ArcChordCapsulesAreGrownByTheirSagittaAndDeadLengthsAreNot)
    {
        const Scene &scene = test::bundledScene("octarm6_pipe.yaml");
        const Robot &robot = scene.robot;
        detail::CapsuleChain body(robot, 16);
        const Shape shape = {{30.0, 0.03, 0.2}, {32.0, 0.0, 1.0}, {35.0, 0.05, -2.0}};
        body.update(robot, shape.data());
        ASSERT_EQ(body.size(), robot.size() * 18);
        for (std::size_t k = 0; k < body.size(); ++k)
        {
            const std::size_t i = k / 18;
            const double expected = robot.section(i).radius + (k % 18 < 16 ? arcChordSagitta(shape[i], 16) : 0.0);
            EXPECT_EQ(body.radius(k), expected) << "capsule " << k;
        }
        EXPECT_GT(body.radius(0), robot.section(0).radius);
        EXPECT_EQ(body.radius(16 + 18), robot.section(1).radius);
    }

    TEST(CapsuleChain, ReportedClearanceIsNeverAboveTheTrueTubes)
    {
        // 300 random limit-valid configurations of the pipe scene: CollisionWorld's clearance is at
        // most the true tube's (1e-9 cm for rounding), and the chords alone, as the body was, report
        // more than the tube has; the body gives away
        // at most twice its largest sagitta.
        const Scene &scene = test::bundledScene("octarm6_pipe.yaml");
        const CollisionWorld world(scene);
        const Robot &robot = scene.robot;
        ompl::RNG rng(24);
        double chordExcess = 0.0;
        for (int n = 0; n < 300; ++n)
        {
            const Shape shape = sampleShape(robot, rng);
            for (std::size_t i = 0; i < robot.size(); ++i)
                ASSERT_TRUE(JonesLimits(robot.section(i)).contains(shape[i]));
            const double tube = tubeClearance(robot, shape, scene.obstacles);
            const double reported = world.clearance(shape.data());
            ASSERT_LE(reported, tube + 1e-9) << "configuration " << n << ": the body reports more clearance "
                                             << "than the arm's tube has";
            // The grown body gives away at most twice its largest sagitta (docs/kinematics.md §3).
            double sagitta = 0.0;
            for (const SectionShape &section : shape)
                sagitta = std::max(sagitta, arcChordSagitta(section, 16));
            EXPECT_GE(reported, tube - 2.0 * sagitta - 1e-9) << "configuration " << n;
            chordExcess = std::max(chordExcess, chordClearance(robot, shape, scene.obstacles) - tube);
        }
        // The old chord model was above the tube (by up to the sagitta, ~0.04 cm on OctArm VI).
        EXPECT_GT(chordExcess, 1e-3);
    }
} // namespace crplan
