// The end-point goal (EndpointGoal.hpp, docs/planners.md §8): every goal sample is a goal state (within
// the bounds, planar φ exactly ±π/2, inside the region, valid), and a goal without any goal state
// offers no samples; the same seed gives the same samples within one process.
#include "Planning.hpp"

#include "crplan/base/EndpointGoal.hpp"
#include "crplan/base/ShapeSampling.hpp"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

using namespace crplan;

TEST(EndpointGoal, EverySampleIsAGoalStateInBothModes)
{
    for (const char *file : {"octarm6_pipe.yaml", "octarm6_pipe_planar.yaml"})
    {
        SCOPED_TRACE(file);
        const auto context = test::contextFor(file);
        const auto &si = context->spaceInformation();
        const Scene &scene = context->scene();
        const auto pdef = context->problem(scene.start.shape, scene.goal.xyz);
        const auto &goal = *pdef->getGoal()->as<EndpointGoal>();
        ASSERT_EQ(goal.maxSampleCount(), EndpointGoal::kGoalSamples);
        ompl::base::ScopedState<> state(si);
        for (int k = 0; k < 200; ++k)
        {
            goal.sampleGoal(state.get());
            ASSERT_TRUE(si->satisfiesBounds(state.get())) << k;
            ASSERT_TRUE(goal.isSatisfied(state.get())) << k;
            ASSERT_TRUE(si->isValid(state.get())) << k;
            if (scene.motionMode == MotionMode::PlanarYZ)
                for (const SectionShape &section : context->space()->toShape(state.get()))
                    ASSERT_EQ(std::abs(section.phi), M_PI / 2.0) << k;
        }
    }
}

TEST(EndpointGoal, AGoalWithoutAnyGoalStateOffersNoSamples)
{
    // End-points of a shape whose body is inside the pipe, with a tolerance that leaves no way out.
    const auto context = test::contextFor("octarm6_pipe.yaml");
    const Robot &robot = context->scene().robot;
    ompl::RNG rng(3);
    Shape inside = sampleShape(robot, rng);
    while (!context->world().inCollision(inside.data()))
        inside = sampleShape(robot, rng);
    const auto tight = std::make_shared<EndpointGoal>(context->spaceInformation(),
                                                      forwardKinematics(robot, inside), 1e-9);
    EXPECT_EQ(tight->maxSampleCount(), 0u);
    EXPECT_FALSE(tight->canSample());
}

namespace crplan
{
    namespace
    {
        /// The first goal state a fresh goal of the pipe scene samples after OMPL is seeded with `seed`.
        Shape firstSampleAfterSeeding(const PlanningContext &context, std::uint_fast32_t seed)
        {
            // Seeding after the first generator was made logs an error; it still reseeds the
            // generator that seeds every generator made later, which is what this relies on.
            const auto level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            ompl::msg::setLogLevel(level);
            const auto &si = context.spaceInformation();
            const EndpointGoal goal(si, context.scene().goal.xyz, context.scene().goalTolerance);
            ompl::base::ScopedState<> state(si);
            goal.sampleGoal(state.get());
            return context.space()->toShape(state.get());
        }

        bool sameShape(const Shape &a, const Shape &b)
        {
            for (std::size_t i = 0; i < a.size(); ++i)
                if (a[i].s != b[i].s || a[i].kappa != b[i].kappa || a[i].phi != b[i].phi)
                    return false;
            return a.size() == b.size();
        }
    } // namespace

    // A process that plans twice with the same seed (the Python module, a library user) must get the
    // same goal samples twice: the goal's generator may not carry on from an earlier goal's.
    TEST(EndpointGoalSeeding, SameSeedSameSamplesWithinOneProcess)
    {
        const auto context = test::contextFor("octarm6_pipe.yaml");
        const Shape first = firstSampleAfterSeeding(*context, 42);
        const Shape again = firstSampleAfterSeeding(*context, 42);
        const Shape other = firstSampleAfterSeeding(*context, 43);
        EXPECT_TRUE(sameShape(first, again));
        EXPECT_FALSE(sameShape(first, other));
    }
} // namespace crplan
