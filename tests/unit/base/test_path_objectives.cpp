// OMPL objectives for the path measures: motion costs against hand computations, path costs
// against measurePath, names, and RRT* actually optimising the workspace path length.
#include "InputErrors.hpp"
#include "Planning.hpp"
#include "Randomized.hpp"

#include "crplan/core/JonesLimits.hpp"
#include "crplan/experiment/PathMeasures.hpp"
#include "crplan/base/EndpointGoal.hpp"
#include "crplan/base/PathObjectives.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/base/PlanningContext.hpp"
#include "crplan/base/detail/ShapePathLength.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace crplan;

namespace
{
    PlanningContextPtr pipeContext()
    {
        static const PlanningContextPtr context = test::contextFor("octarm6_pipe.yaml");
        return context;
    }

    /// Three limit-valid OctArm VI configurations, bent differently.
    std::vector<Shape> handMadePath()
    {
        return {{{30, 0, 0}, {30, 0, 0}, {35, 0, 0}},
                {{32, 0.02, 0.5}, {31, 0.01, -1.0}, {36, 0.015, 2.0}},
                {{34, 0.03, 1.5}, {29, 0.02, -2.0}, {38, 0.0, 0.0}}};
    }

    ompl::geometric::PathGeometric asOmplPath(const PlanningContext &context, const std::vector<Shape> &shapes)
    {
        ompl::geometric::PathGeometric path(context.spaceInformation());
        ompl::base::ScopedState<> state(context.spaceInformation());
        for (const Shape &shape : shapes)
        {
            context.space()->fromShape(shape, state.get());
            path.append(state.get());
        }
        return path;
    }

    /// ‖ΔQ^XYZ‖ from forward kinematics, written out (eq. 63).
    double endpointChange(const Robot &robot, const Shape &a, const Shape &b)
    {
        const Points pa = forwardKinematics(robot, a), pb = forwardKinematics(robot, b);
        double squared = 0.0;
        for (std::size_t i = 0; i < pa.size(); ++i)
            squared += (pa[i] - pb[i]).squaredNorm();
        return std::sqrt(squared);
    }

    /// Σ_j |Δl_j| from the Jones actuator lengths (eq. 51-53).
    double actuatorChange(const Robot &robot, const Shape &a, const Shape &b)
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const JonesLimits limits(robot.section(i));
            const auto la = limits.actuatorLengths(a[i]), lb = limits.actuatorLengths(b[i]);
            for (int j = 0; j < 3; ++j)
                sum += std::abs(la[j] - lb[j]);
        }
        return sum;
    }

    double motionCost(PathObjective objective, const PlanningContext &context, const Shape &a, const Shape &b)
    {
        const auto obj = makeObjective(objective, context.spaceInformation());
        ompl::base::ScopedState<> sa(context.spaceInformation()), sb(context.spaceInformation());
        context.space()->fromShape(a, sa.get());
        context.space()->fromShape(b, sb.get());
        return obj->motionCost(sa.get(), sb.get()).value();
    }
} // namespace

TEST(PathObjectives, MotionCostsAreTheHandComputedSteps)
{
    const auto context = pipeContext();
    const Robot &robot = context->scene().robot;
    const auto path = handMadePath();
    for (std::size_t i = 1; i < path.size(); ++i)
    {
        const double workspace = endpointChange(robot, path[i - 1], path[i]);
        const double actuators = actuatorChange(robot, path[i - 1], path[i]);
        ASSERT_GT(workspace, 1.0);
        ASSERT_GT(actuators, 1.0);
        EXPECT_NEAR(motionCost(PathObjective::WorkspaceLength, *context, path[i - 1], path[i]), workspace, 1e-9);
        EXPECT_NEAR(motionCost(PathObjective::ActuatorChange, *context, path[i - 1], path[i]), actuators, 1e-9);
    }
}

TEST(PathObjectives, PathCostsEqualTheMeasures)
{
    const auto context = pipeContext();
    const auto shapes = handMadePath();
    auto path = asOmplPath(*context, shapes);
    const auto obstacle = makeClearancePotential(context->world(), ObstacleVariant::Obs1);
    const PathMeasures m = measurePath(context->scene().robot, shapes, *obstacle);
    const auto &si = context->spaceInformation();
    EXPECT_NEAR(path.cost(makeObjective(PathObjective::WorkspaceLength, si)).value(), m.eta1, 1e-9 * m.eta1);
    EXPECT_NEAR(path.cost(makeObjective(PathObjective::ActuatorChange, si)).value(), m.eta4, 1e-9 * m.eta4);
    EXPECT_NEAR(path.cost(makeObjective(PathObjective::PathLength, si)).value(), path.length(), 1e-9);

    // Clearance: the least body clearance over the path's motions (OMPL's minimax costs count each
    // motion's end and intermediate states, so the start does not count), never above any of theirs.
    const double pathClearance = path.cost(makeObjective(PathObjective::Clearance, si)).value();
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
        EXPECT_LE(pathClearance, si->getStateValidityChecker()->clearance(path.getState(i)) + 1e-9);
    EXPECT_GT(pathClearance, 0.0);
}

TEST(PathObjectives, NamesRoundTripAndUnknownNamesAreRejected)
{
    for (PathObjective objective : allPathObjectives())
        EXPECT_EQ(parsePathObjective(toString(objective)), objective);
    test::expectInputError([] { parsePathObjective("shortest"); }, {"'shortest'", "workspace_length", "clearance"});
}

TEST(PathObjectives, ProblemsCarryTheRequestedObjective)
{
    const auto context = pipeContext();
    const Scene &scene = context->scene();
    const auto pdef = context->problem(scene.start.shape, scene.goal.xyz, PathObjective::ActuatorChange);
    const auto path = asOmplPath(*context, handMadePath());
    EXPECT_NEAR(path.cost(pdef->getOptimizationObjective()).value(),
                path.cost(makeObjective(PathObjective::ActuatorChange, context->spaceInformation())).value(), 1e-12);
}

// RRT* minimising η1 reports the cost of each better solution it finds: those costs never increase,
// and its final path's η1 is the last one reported, no more than the first. A property of the
// algorithm and of the objective being η1, not of a lucky seed.
TEST(PathObjectives, RrtStarImprovesWorkspaceLength)
{
    const auto context = pipeContext();
    const Scene &scene = context->scene();
    const auto pdef = context->problem(scene.start.shape, scene.waypoints.at(0).xyz, PathObjective::WorkspaceLength);
    std::vector<double> reported;
    pdef->setIntermediateSolutionCallback([&](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &,
                                              const ompl::base::Cost cost) { reported.push_back(cost.value()); });
    const auto planner = makePlanner("RRTstar", context->spaceInformation());
    planner->setProblemDefinition(pdef);
    planner->setup();
    // Until a path has been reported and 2,000 iterations have run (at most a minute), not for a
    // time alone: under the sanitizers and load, half a second can end before the first path.
    ompl::base::IterationTerminationCondition iterations(2000);
    const ompl::base::PlannerTerminationCondition exact([&] { return !reported.empty(); });
    ASSERT_TRUE(planner->solve(ompl::base::plannerOrTerminationCondition(
        ompl::base::timedPlannerTerminationCondition(60.0), ompl::base::plannerAndTerminationCondition(iterations, exact))));
    ASSERT_TRUE(pdef->hasExactSolution());
    ASSERT_FALSE(reported.empty());
    for (std::size_t i = 1; i < reported.size(); ++i)
        EXPECT_LE(reported[i], reported[i - 1]) << i;

    const auto &path = static_cast<const ompl::geometric::PathGeometric &>(*pdef->getSolutionPath());
    std::vector<Shape> shapes;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        shapes.push_back(context->space()->toShape(path.getState(i)));
    const auto obstacle = makeClearancePotential(context->world(), ObstacleVariant::Obs1);
    const double eta1 = measurePath(scene.robot, shapes, *obstacle).eta1;
    EXPECT_NEAR(eta1, reported.back(), 1e-9 * eta1);
    EXPECT_LE(eta1, reported.front() * (1.0 + 1e-9));
}

// The bound behind the path length's cost-to-go (ShapePathLength.hpp): the section end-points, summed,
// move at most L per unit of the metric, for random robots and for far and near pairs of states
// anywhere within the bounds (not only within the Jones limits).
TEST(PathObjectives, EndpointSumLipschitzBoundsTheEndpointMotion)
{
    ompl::RNG rng(14);
    for (std::size_t trial = 0; trial < test::trials(300); ++trial)
    {
        const Robot robot = test::randomRobot(rng);
        const MotionMode motion = rng.uniformBool() ? MotionMode::Spatial : MotionMode::PlanarYZ;
        const auto space = std::make_shared<ShapeStateSpace>(robot, motion);
        const double lipschitz = detail::endpointSumLipschitz(*space);
        const auto within = [&](std::size_t i, double s, double kappa, double phi) -> SectionShape
        {
            const SectionParams &p = robot.section(i);
            if (motion == MotionMode::PlanarYZ)
                phi = std::copysign(M_PI / 2.0, phi);
            return {std::clamp(s, p.lMin, p.lMax), std::clamp(kappa, 0.0, space->limits(i).kappaBound()), phi};
        };
        Shape a(robot.size()), far(robot.size()), near(robot.size());
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const SectionParams &p = robot.section(i);
            const double bound = space->limits(i).kappaBound();
            const auto anywhere = [&] { return within(i, rng.uniformReal(p.lMin, p.lMax), rng.uniformReal(0.0, bound),
                                                      rng.uniformReal(-M_PI, M_PI)); };
            a[i] = anywhere();
            far[i] = anywhere();
            near[i] = within(i, a[i].s + rng.uniformReal(-1e-3, 1e-3), a[i].kappa + rng.uniformReal(-1e-5, 1e-5),
                             a[i].phi + rng.uniformReal(-1e-3, 1e-3));
        }
        ompl::base::ScopedState<> sa(space), sb(space);
        space->fromShape(a, sa.get());
        const Points pa = forwardKinematics(robot, a);
        for (const Shape &b : {far, near})
        {
            space->fromShape(b, sb.get());
            const Points pb = forwardKinematics(robot, b);
            double moved = 0.0;
            for (std::size_t i = 0; i < pa.size(); ++i)
                moved += (pa[i] - pb[i]).norm();
            EXPECT_LE(moved, lipschitz * space->distance(sa.get(), sb.get()) * (1.0 + 1e-9) + 1e-9) << trial;
        }
    }
}

// The path length's cost-to-go never exceeds the length of a straight motion to a goal state, so it
// is admissible; OMPL's default (the end-point distance beyond the tolerance) is up to ~8x above it here.
TEST(PathObjectives, PathLengthCostToGoIsAdmissible)
{
    const auto context = pipeContext();
    const auto &si = context->spaceInformation();
    const Scene &scene = context->scene();
    const auto pdef = context->problem(scene.start.shape, scene.goal.xyz);
    const auto &objective = *pdef->getOptimizationObjective();
    ASSERT_TRUE(objective.hasCostToGoHeuristic());
    const auto sampler = si->allocStateSampler();
    ompl::base::ScopedState<> goalState(si), state(si);
    const auto &goal = *pdef->getGoal()->as<EndpointGoal>();
    for (int k = 0; k < 500; ++k)
    {
        goal.sampleGoal(goalState.get());
        if (k % 2 == 0)
            sampler->sampleUniform(state.get());
        else
            sampler->sampleUniformNear(state.get(), goalState.get(), 5.0);
        EXPECT_LE(objective.costToGo(state.get(), pdef->getGoal().get()).value(),
                  si->distance(state.get(), goalState.get()) + 1e-9) << k;
    }
    EXPECT_EQ(objective.costToGo(goalState.get(), pdef->getGoal().get()).value(), 0.0);
}

// BIT* and ABIT* ask for informed samples with unlimited draws; with an empty informed set (no state
// costs less than nothing) the objectives' sampler must give up and say so.
TEST(PathObjectives, InformedSamplersGiveUpOnAnEmptyInformedSet)
{
    const auto context = pipeContext();
    const Scene &scene = context->scene();
    for (PathObjective objective : {PathObjective::PathLength, PathObjective::WorkspaceLength,
                                    PathObjective::ActuatorChange})
    {
        const auto pdef = context->problem(scene.start.shape, scene.goal.xyz, objective);
        const auto sampler = pdef->getOptimizationObjective()->allocInformedStateSampler(
            pdef, std::numeric_limits<unsigned int>::max());
        ompl::base::ScopedState<> state(context->spaceInformation());
        EXPECT_FALSE(sampler->sampleUniform(state.get(), ompl::base::Cost(0.0))) << toString(objective);
        EXPECT_FALSE(sampler->sampleUniform(state.get(), ompl::base::Cost(0.0), ompl::base::Cost(0.0)))
            << toString(objective);
    }
}
