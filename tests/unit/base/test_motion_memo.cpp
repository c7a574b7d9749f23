// The motion validator's memo of its last verdicts (detail/MotionMemo.hpp, issue #27): a motion
// asked about again is answered without a check and as before, a new checker or motion model
// empties it, and plans are the same with and without it.
#include "crplan/base/ArmMotionValidator.hpp"
#include "crplan/base/ShapeSampling.hpp"
#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/experiment/detail/CountingValidityChecker.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

using namespace crplan;

namespace
{
    /// The pipe's context with a counting checker in place of its own.
    struct CountedPipe
    {
        explicit CountedPipe(bool remember)
        {
            PlanningOptions options;
            options.rememberMotions = remember;
            context = std::make_shared<PlanningContext>(loadScene(bundledFile("octarm6_pipe.yaml")), options);
            count();
        }

        void count()
        {
            const auto &si = context->spaceInformation();
            counter = std::make_shared<detail::CountingValidityChecker>(requireArmValidityChecker(*si, "test"));
            si->setStateValidityChecker(counter);
            si->setup();
        }

        std::shared_ptr<PlanningContext> context;
        std::shared_ptr<detail::CountingValidityChecker> counter;
    };
} // namespace

TEST(MotionMemo, AMotionAskedAgainIsAnsweredAsBeforeWithoutAnyCheck)
{
    CountedPipe pipe(true);
    const auto &si = pipe.context->spaceInformation();
    ompl::RNG rng(3);
    ompl::base::ScopedState<> a(si), b(si), last(si);
    std::size_t valid = 0, invalid = 0;
    for (int i = 0; i < 40; ++i)
    {
        pipe.context->space()->fromShape(sampleShape(pipe.context->scene().robot, rng), b.get());
        pipe.context->space()->fromShape(pipe.context->scene().start.shape, a.get());
        pipe.counter->reset();
        const bool first = si->checkMotion(a.get(), b.get());
        std::pair<ompl::base::State *, double> lastValid{last.get(), -1.0};
        const bool firstPrefix = si->checkMotion(a.get(), b.get(), lastValid);
        const double fraction = lastValid.second;
        ASSERT_GT(pipe.counter->count(), 0u);
        pipe.counter->reset();
        EXPECT_EQ(si->checkMotion(a.get(), b.get()), first);
        std::pair<ompl::base::State *, double> again{last.get(), -1.0};
        EXPECT_EQ(si->checkMotion(a.get(), b.get(), again), firstPrefix);
        if (!firstPrefix)
            EXPECT_EQ(again.second, fraction);
        EXPECT_EQ(pipe.counter->count(), 0u) << "answered from the memo";
        // The reverse motion is another question.
        si->checkMotion(b.get(), a.get());
        EXPECT_GT(pipe.counter->count(), 0u);
        (first ? valid : invalid)++;
    }
    EXPECT_GT(valid, 0u);
    EXPECT_GT(invalid, 0u);
}

TEST(MotionMemo, ANewCheckerOrNoMemoChecksAgain)
{
    CountedPipe pipe(true);
    const auto &si = pipe.context->spaceInformation();
    ompl::base::ScopedState<> a(si), b(si);
    pipe.context->space()->fromShape(pipe.context->scene().start.shape, a.get());
    pipe.context->space()->fromShape(pipe.context->scene().waypoints.at(0).shape, b.get());
    si->checkMotion(a.get(), b.get());
    pipe.count(); // another checker: the verdicts of the last one are not its own
    si->checkMotion(a.get(), b.get());
    EXPECT_GT(pipe.counter->count(), 0u);
    // Another motion model: the same two states are another motion.
    const ShapeInterpolation model = pipe.context->space()->interpolation();
    pipe.context->space()->setInterpolation(model == ShapeInterpolation::BendingVector
                                                ? ShapeInterpolation::ActuatorLengths
                                                : ShapeInterpolation::BendingVector);
    pipe.counter->reset();
    si->checkMotion(a.get(), b.get());
    EXPECT_GT(pipe.counter->count(), 0u);

    CountedPipe forgetful(false);
    const auto &other = forgetful.context->spaceInformation();
    other->checkMotion(a.get(), b.get());
    forgetful.counter->reset();
    other->checkMotion(a.get(), b.get());
    EXPECT_GT(forgetful.counter->count(), 0u);
}

TEST(MotionMemo, PlansAreTheSameWithAndWithoutIt)
{
    for (const char *scene : {"octarm6_pipe.yaml", "octarm6_pipe_octomap.yaml"})
        for (std::uint64_t seed : {1, 2, 3})
        {
            std::vector<Shape> paths[2];
            for (bool remember : {false, true})
            {
                PlanningOptions options;
                options.rememberMotions = remember;
                const auto context = std::make_shared<const PlanningContext>(loadScene(bundledFile(scene)), options);
                ompl::RNG::setSeed(seed);
                PlanRequest request;
                request.planner = "RRTConnect";
                request.waypoints = false;
                const PlanResult result = planScene(context, request);
                EXPECT_EQ(result.status, PlanStatus::Exact) << scene << " seed " << seed;
                paths[remember] = result.path;
            }
            ASSERT_EQ(paths[0].size(), paths[1].size()) << scene << " seed " << seed;
            for (std::size_t i = 0; i < paths[0].size(); ++i)
                for (std::size_t j = 0; j < paths[0][i].size(); ++j)
                {
                    EXPECT_EQ(paths[0][i][j].s, paths[1][i][j].s);
                    EXPECT_EQ(paths[0][i][j].kappa, paths[1][i][j].kappa);
                    EXPECT_EQ(paths[0][i][j].phi, paths[1][i][j].phi);
                }
        }
}
