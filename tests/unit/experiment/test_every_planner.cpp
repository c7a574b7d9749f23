// Every registered planner on every bundled scene, start → goal: it does not crash, its solve()
// returns within the time limit (plus an allowance for a loaded machine), and what it reports is
// true: an exact solution ends in the goal region, and every state and motion of a returned path
// is valid (docs/planners.md §8 lists what OMPL's planners need of the goal, sampler and objective).
#include "Randomized.hpp"

#include "crplan/core/ConfigurationDistances.hpp"
#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <thread>

using namespace crplan;

namespace
{
    /// Every scene file directly in environments/ (robots and maps live in sub-directories).
    std::vector<std::string> bundledScenes()
    {
        std::vector<std::string> scenes;
        for (const auto &entry : std::filesystem::directory_iterator(environmentsDir()))
            if (entry.is_regular_file() && entry.path().extension() == ".yaml")
                scenes.push_back(entry.path().filename().string());
        std::sort(scenes.begin(), scenes.end());
        return scenes;
    }

    /// Seconds a solve may run past its limit: a planner stops at its next termination check, and the
    /// machine may be busy (load per core) or sanitized. Generous: it catches hangs, not slowness
    /// (FMT's first batch of certified motions on the rubble takes over 2 s on a busy machine).
    double overrunAllowance()
    {
        double load = 1.0;
        getloadavg(&load, 1);
        const double perCore = load / std::max(1u, std::thread::hardware_concurrency());
        return 3.0 * std::max(1.0, perCore) * (test::sanitized() ? 10.0 : 1.0);
    }

    /// OMPL's seed for the RNGs made from now on (the planner's, its samplers'), without OMPL's
    /// complaint that RNGs made earlier keep their streams; and quiet planners.
    class QuietSeededOmpl
    {
    public:
        explicit QuietSeededOmpl(std::uint32_t seed)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
        }
        ~QuietSeededOmpl() { ompl::msg::setLogLevel(level_); }
        QuietSeededOmpl(const QuietSeededOmpl &) = delete;
        QuietSeededOmpl &operator=(const QuietSeededOmpl &) = delete;

    private:
        ompl::msg::LogLevel level_{ompl::msg::getLogLevel()};
    };

    struct Solve
    {
        std::string planner;
        std::uint32_t seed{1};
        double timeLimit{0.2}; ///< seconds
        std::map<std::string, std::string> parameters;
    };

    /// The potential planners check the time between lattice iterations (docs/planners.md §2), and one
    /// iteration over the greedy planner's full neighbourhood can take seconds among meshes: they walk
    /// the neighbourhood best-first search uses by default, so that an iteration is short.
    std::map<std::string, std::string> parametersFor(const PlannerEntry &entry, const Scene &scene)
    {
        if (entry.kind != PlannerKind::Potential)
            return {};
        return {{"neighbourhood", scene.motionMode == MotionMode::PlanarYZ ? "planar_yz" : "axis"}};
    }

    std::vector<Shape> shapesOf(const PlanningContext &context, const ompl::geometric::PathGeometric &path)
    {
        std::vector<Shape> shapes;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            shapes.push_back(context.space()->toShape(path.getState(i)));
        return shapes;
    }

    /// Plans the scene's start → goal with a fresh planner and problem, and checks the outcome.
    void expectTruthfulSolve(const PlanningContext &context, const Solve &solve)
    {
        SCOPED_TRACE(solve.planner + ", seed " + std::to_string(solve.seed));
        const Scene &scene = context.scene();
        const QuietSeededOmpl seeded(solve.seed);
        const ompl::base::PlannerPtr planner = makePlanner(solve.planner, context.spaceInformation());
        setPlannerParameters(*planner, solve.parameters);
        const ompl::base::ProblemDefinitionPtr pdef = context.problem(scene.start.shape, scene.goal.xyz);
        planner->setProblemDefinition(pdef);
        planner->setup();

        const auto started = std::chrono::steady_clock::now();
        const ompl::base::PlannerStatus status = planner->solve(solve.timeLimit);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - started;
        EXPECT_LE(took.count(), solve.timeLimit + overrunAllowance()) << status.asString();

        const bool exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        if (!exact && status != ompl::base::PlannerStatus::APPROXIMATE_SOLUTION)
            return;
        const auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
        ASSERT_TRUE(path && path->getStateCount() > 0) << status.asString() << " without a path";
        const std::vector<Shape> shapes = shapesOf(context, *path);
        EXPECT_TRUE(context.spaceInformation()->equalStates(path->getState(0), pdef->getStartState(0)));
        // PDST returns unchecked points of validated motions as states (docs/planners.md §8).
        if (solve.planner != "PDST")
            EXPECT_EQ(revalidate(context, shapes), "") << status.asString();
        if (exact)
        {
            const Points xyz = forwardKinematics(scene.robot, shapes.back());
            EXPECT_LE(endpointDistanceSum(xyz.data(), scene.goal.xyz.data(), xyz.size()), scene.goalTolerance)
                << "an exact solution outside the goal region";
        }
    }
} // namespace

TEST(EveryPlanner, SolvesEveryBundledSceneTruthfullyWithinItsTimeLimit)
{
    const std::vector<std::uint32_t> seeds = test::sanitized() ? std::vector<std::uint32_t>{1}
                                                                : std::vector<std::uint32_t>{1, 2};
    const std::vector<std::string> scenes = bundledScenes();
    ASSERT_GE(scenes.size(), 5u);
    for (const std::string &file : scenes)
    {
        SCOPED_TRACE(file);
        const auto context = std::make_shared<const PlanningContext>(loadScene(bundledFile(file)));
        for (const PlannerEntry &entry : plannerCatalogue())
            for (std::uint32_t seed : seeds)
                expectTruthfulSolve(*context, {entry.name, seed, 0.2, parametersFor(entry, context->scene())});
    }
}

// The seeds of a user's report (issue #14) where FMT* got no goal state on the planar pipe: half the
// planar IK goal samples were a rounding error off φ = ±π/2, outside the bounds, and FMT* then
// expanded its tree with a null goal state. Long enough for FMT* to sample its states and expand.
TEST(EveryPlanner, FmtGetsAGoalStateOnThePlanarPipe)
{
    const auto context = std::make_shared<const PlanningContext>(loadScene(bundledFile("octarm6_pipe_planar.yaml")));
    for (std::uint32_t seed : {6u, 7u, 10u, 12u})
        expectTruthfulSolve(*context, {"FMT", seed, 2.0});
}
