// The planning context (PlanningContext.hpp) takes the scene's own settings to OMPL's objects: here
// its interpolation (docs/trajectories.md §5), which every planner then meets in the state space.
#include "crplan/base/PlanningContext.hpp"
#include "crplan/core/JonesLimits.hpp"

#include "Scenes.hpp"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

namespace crplan
{
    TEST(PlanningContext, TheScenesInterpolationIsTheStateSpaces)
    {
        Scene scene = test::bundledScene("octarm6_pipe.yaml");
        EXPECT_EQ(PlanningContext(scene).space()->interpolation(), ShapeInterpolation::ActuatorLengths);
        scene.interpolation = ShapeInterpolation::BendingVector;
        EXPECT_EQ(PlanningContext(scene).space()->interpolation(), ShapeInterpolation::BendingVector);
        scene.interpolation = ShapeInterpolation::ActuatorLengths;
        const PlanningContext context(scene);
        EXPECT_EQ(context.space()->interpolation(), ShapeInterpolation::ActuatorLengths);
        // Through the SpaceInformation a planner uses: halfway from start to goal, every actuator is
        // at the mean of its two ends.
        const auto &si = context.spaceInformation();
        ompl::base::ScopedState<> from(si), to(si), middle(si);
        context.space()->fromShape(scene.start.shape, from.get());
        context.space()->fromShape(scene.goal.shape, to.get());
        si->getStateSpace()->interpolate(from.get(), to.get(), 0.5, middle.get());
        const Shape half = context.space()->toShape(middle.get());
        for (std::size_t i = 0; i < half.size(); ++i)
        {
            const JonesLimits limits(scene.robot.section(i));
            const auto a = limits.actuatorLengths(scene.start.shape[i]), b = limits.actuatorLengths(scene.goal.shape[i]);
            const auto m = limits.actuatorLengths(half[i]);
            for (int j = 0; j < 3; ++j)
                EXPECT_NEAR(m[j], 0.5 * (a[j] + b[j]), 1e-9) << "section " << i << ", actuator " << j;
        }
    }
} // namespace crplan
