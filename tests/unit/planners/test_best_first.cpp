// The best-first potential planner (docs/planners.md "next step"): it leaves the greedy walk's local minimum
// on the pipe scenes without the waypoint (docs/experiment.md), reports exactly what it reached, honours its
// termination condition and expansion cap, and is deterministic.
#include "crplan/core/ConfigurationDistances.hpp"
#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/potential/Potentials.hpp"
#include "crplan/planners/BestFirstPotential.hpp"

#include "Planning.hpp"
#include "Randomized.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace crplan;

namespace
{
    PlanningContextPtr pipeContext(const std::string &scene)
    {
        return test::contextFor(scene);
    }

    /// The thesis' reference weights (cos π/16, 0, sin π/16), shared by both planners under test.
    std::map<std::string, std::string> thesisWeights()
    {
        return {{"alpha", std::to_string(std::cos(M_PI / 16))},
                {"beta", "0"},
                {"lambda", std::to_string(std::sin(M_PI / 16))}};
    }

    PlanRequest withoutWaypoint(const std::string &planner, std::map<std::string, std::string> parameters = {})
    {
        PlanRequest r;
        r.planner = planner;
        r.waypoints = false;
        r.timePerLeg = 120.0; // a safety net only; the searches end by themselves
        r.parameters = thesisWeights();
        r.parameters.insert(parameters.begin(), parameters.end());
        return r;
    }

    /// A best-first planner with the thesis weights set up on the scene's start → goal problem.
    std::shared_ptr<BestFirstPotential> bestFirstOn(const PlanningContextPtr &context,
                                                    const std::map<std::string, std::string> &parameters = {})
    {
        auto planner = std::dynamic_pointer_cast<BestFirstPotential>(
            makePlanner("best_first_potential", context->spaceInformation()));
        setPlannerParameters(*planner, thesisWeights());
        setPlannerParameters(*planner, parameters);
        planner->setProblemDefinition(context->problem(context->scene().start.shape, context->scene().goal.xyz));
        planner->setup();
        return planner;
    }

    double goalDistanceOfLastState(const PlanningContext &context, const ompl::base::ProblemDefinition &pdef)
    {
        const auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef.getSolutionPath());
        const Shape last = context.space()->toShape(path->getState(path->getStateCount() - 1));
        const Points xyz = forwardKinematics(context.scene().robot, last);
        return endpointDistanceSum(xyz.data(), context.scene().goal.xyz.data(), xyz.size());
    }

    void expectSolvedAndRevalidated(const PlanningContext &context, const PlanResult &result)
    {
        EXPECT_EQ(result.status, PlanStatus::Exact);
        EXPECT_LE(result.goalDistance, context.scene().goalTolerance);
        EXPECT_TRUE(result.valid) << result.invalidReason;
        EXPECT_EQ(revalidate(context, result.path), ""); // every state and every motion
        EXPECT_GT(result.path.size(), 2u);
    }
} // namespace

TEST(BestFirst, SolvesThePlanarPipeWithoutWaypointWhereGreedyIsStuck)
{
    const auto context = pipeContext("octarm6_pipe_planar.yaml");
    const PlanResult greedy = planScene(context, withoutWaypoint("greedy_potential"));
    EXPECT_EQ(greedy.status, PlanStatus::Approximate);
    EXPECT_GT(greedy.goalDistance, context->scene().goalTolerance);

    const PlanResult bestFirst = planScene(context, withoutWaypoint("best_first_potential"));
    expectSolvedAndRevalidated(*context, bestFirst);
    EXPECT_GT(bestFirst.iterations, 0u); // the expansions, as `crplan plan` prints them
}

TEST(BestFirst, SolvesTheSpatialPipeWithoutWaypoint)
{
    // About 1 s of Release CPU time (21,000 expansions), ten times that under the sanitizers.
    if (test::sanitized())
        GTEST_SKIP() << "spatial search skipped under the sanitizers; the planar one covers the code";
    const auto context = pipeContext("octarm6_pipe.yaml");
    expectSolvedAndRevalidated(*context, planScene(context, withoutWaypoint("best_first_potential")));
}

TEST(BestFirst, SameParametersGiveTheSamePath)
{
    const auto context = pipeContext("octarm6_pipe_planar.yaml");
    const PlanRequest request = withoutWaypoint("best_first_potential");
    const PlanResult first = planScene(context, request), second = planScene(context, request);
    ASSERT_EQ(first.path.size(), second.path.size());
    for (std::size_t i = 0; i < first.path.size(); ++i)
        for (std::size_t j = 0; j < first.path[i].size(); ++j)
        {
            EXPECT_EQ(first.path[i][j].s, second.path[i][j].s);
            EXPECT_EQ(first.path[i][j].kappa, second.path[i][j].kappa);
            EXPECT_EQ(first.path[i][j].phi, second.path[i][j].phi);
        }
    EXPECT_EQ(first.iterations, second.iterations);
}

TEST(BestFirst, ReportsItsExpansionsThroughEveryChannel)
{
    const auto context = pipeContext("octarm6_pipe_planar.yaml");
    const auto planner = bestFirstOn(context);
    ASSERT_EQ(planner->solve(ompl::base::plannerNonTerminatingCondition()),
              ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(planner->expansions(), 0u);
    EXPECT_GE(planner->evaluations(), planner->expansions());
    EXPECT_EQ(planner->getPlannerProgressProperties().at("expansions INTEGER")(),
              std::to_string(planner->expansions()));
    // PlanRunner reads the same count for an identical, independent run.
    EXPECT_EQ(planScene(context, withoutWaypoint("best_first_potential")).iterations, planner->expansions());
}

TEST(BestFirst, StopsAtItsExpansionCapWithAnHonestApproximatePath)
{
    const auto context = pipeContext("octarm6_pipe_planar.yaml");
    const auto planner = bestFirstOn(context, {{"max_iterations", "100"}});
    EXPECT_EQ(planner->solve(ompl::base::plannerNonTerminatingCondition()),
              ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_EQ(planner->expansions(), 100u);
    const auto &pdef = *planner->getProblemDefinition();
    const double reached = goalDistanceOfLastState(*context, pdef);
    EXPECT_GT(reached, context->scene().goalTolerance);
    EXPECT_DOUBLE_EQ(pdef.getSolutionDifference(), reached);
}

TEST(BestFirst, HonoursTheTerminationConditionNeverClaimingTheGoal)
{
    const auto context = pipeContext("octarm6_pipe.yaml");
    const auto stopped = bestFirstOn(context);
    EXPECT_EQ(stopped->solve(ompl::base::plannerAlwaysTerminatingCondition()),
              ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_EQ(stopped->expansions(), 0u);

    // A budget far below the ~1 s the spatial search needs: whatever was reached, it is not exact.
    const auto rushed = bestFirstOn(context);
    const ompl::base::PlannerStatus status = rushed->solve(ompl::base::timedPlannerTerminationCondition(0.005));
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LT(rushed->expansions(), 200000u);
    if (status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION)
        EXPECT_GT(goalDistanceOfLastState(*context, *rushed->getProblemDefinition()), context->scene().goalTolerance);
}

TEST(BestFirst, PlanarSceneMovesStayInThePlaneWithTheAxisNeighbourhood)
{
    // The axis lattice also offers x moves; a planar_yz scene must not take them.
    const auto context = pipeContext("octarm6_pipe_planar.yaml");
    const PlanResult result =
        planScene(context, withoutWaypoint("best_first_potential", {{"neighbourhood", "axis"}, {"max_iterations", "300"}}));
    ASSERT_GT(result.path.size(), 1u);
    EXPECT_TRUE(result.valid) << result.invalidReason;
    for (const Shape &shape : result.path)
        for (const Eigen::Vector3d &p : forwardKinematics(context->scene().robot, shape))
            EXPECT_NEAR(p.x(), 0.0, 1e-9);
}

TEST(BestFirst, ReachesTheWaypointLegExactly)
{
    const auto context = pipeContext("octarm6_pipe_planar.yaml");
    PlanRequest r = withoutWaypoint("best_first_potential");
    r.waypoints = true;
    const PlanResult result = planScene(context, r);
    ASSERT_EQ(result.legs.size(), 2u);
    EXPECT_EQ(result.legs[0].status, PlanStatus::Exact);
    EXPECT_TRUE(result.valid) << result.invalidReason;
}

TEST(BestFirst, RejectsABadHeuristicWeight)
{
    const auto context = pipeContext("octarm6_pipe_planar.yaml");
    const auto planner = makePlanner("best_first_potential", context->spaceInformation());
    EXPECT_EQ(std::stod(plannerParameters(*planner).at("heuristic_weight")), 16.0);
    for (const char *bad : {"0", "-1", "nan", "inf"})
        EXPECT_THROW(setPlannerParameters(*planner, {{"heuristic_weight", bad}}), InputError) << bad;
}

TEST(BestFirst, SolvesTheRealMapAndTheRubbleWithoutWaypointsAtItsDefaults)
{
    // geb079 (a building's octomap) and the rubble (primitives and a mesh) with the planner's own
    // defaults, as `crplan plan --planner best_first_potential --no-waypoints` runs them.
    if (test::sanitized())
        GTEST_SKIP() << "real maps skipped under the sanitizers; the pipe searches cover the code";
    for (const std::string scene : {"octarm6_geb079.yaml", "octarm6_rubble.yaml"})
    {
        SCOPED_TRACE(scene);
        const auto context = pipeContext(scene);
        PlanRequest request;
        request.planner = "best_first_potential";
        request.waypoints = false;
        request.timePerLeg = 120.0;
        expectSolvedAndRevalidated(*context, planScene(context, request));
    }
}

TEST(BestFirst, GreedyOnTheRealMapStopsTruthfullyWhereBestFirstReachesTheGoal)
{
    // geb079's goal is behind the wall: the greedy walk ends in a local minimum in front of it
    // and says so (approximate, its stop rule, a valid path); best-first reports "goal reached".
    if (test::sanitized())
        GTEST_SKIP() << "real maps skipped under the sanitizers; the pipe searches cover the code";
    const auto context = pipeContext("octarm6_geb079.yaml");
    PlanRequest request;
    request.planner = "greedy_potential";
    request.waypoints = false;
    request.timePerLeg = 120.0;
    const PlanResult greedy = planScene(context, request);
    EXPECT_EQ(greedy.status, PlanStatus::Approximate);
    EXPECT_GT(greedy.goalDistance, context->scene().goalTolerance);
    EXPECT_TRUE(greedy.valid) << greedy.invalidReason;
    ASSERT_EQ(greedy.legs.size(), 1u);
    EXPECT_TRUE(greedy.legs[0].stop == "no move" || greedy.legs[0].stop == "repeated configuration")
        << greedy.legs[0].stop;
    request.planner = "best_first_potential";
    EXPECT_EQ(planScene(context, request).legs.at(0).stop, "goal reached");
}

TEST(BestFirst, ReachesAToleranceFinerThanItsLatticeByMovingToTheGoalItself)
{
    // With a tolerance of 1e-3 cm no lattice point but the goal's own end-points can count as the
    // goal: the search reaches it through the straight move to them.
    Scene scene = loadScene(bundledFile("octarm6_pipe_planar.yaml"));
    scene.goalTolerance = 1e-3;
    const auto context = std::make_shared<const PlanningContext>(scene);
    const PlanResult result = planScene(context, withoutWaypoint("best_first_potential"));
    expectSolvedAndRevalidated(*context, result);
    EXPECT_LT(result.goalDistance, 1e-9);
}
