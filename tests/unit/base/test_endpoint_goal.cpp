// The end-point goal (EndpointGoal.hpp, docs/planners.md §8): every goal sample is a goal state (within
// the bounds, planar φ exactly ±π/2, inside the region, valid), and a goal without any goal state
// offers no samples.
#include "Planning.hpp"

#include "crplan/base/EndpointGoal.hpp"
#include "crplan/base/ShapeSampling.hpp"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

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
