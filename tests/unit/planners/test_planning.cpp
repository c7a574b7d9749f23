// Planners on scenes: potential planners' documented behaviour, OMPL planners' success rate,
// re-validation of every reported path, determinism.
#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/experiment/ThesisExperiment.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/planners/PotentialPlanner.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include "Planning.hpp"
#include "Randomized.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

using namespace crplan;

namespace
{
    using test::contextFor;
    using test::sanitized;

    PlanRequest greedyRequest(bool waypoints)
    {
        PlanRequest r;
        r.planner = "greedy_potential";
        r.waypoints = waypoints;
        r.timePerLeg = 60.0;
        // The thesis' reference weights (cos π/16, 0, sin π/16).
        r.parameters = {{"alpha", std::to_string(std::cos(M_PI / 16))},
                        {"beta", "0"},
                        {"lambda", std::to_string(std::sin(M_PI / 16))}};
        return r;
    }

    /// Every state and motion valid, consecutive states distinct enough to be a path.
    void expectRevalidates(const PlanningContext &context, const PlanResult &r)
    {
        EXPECT_TRUE(r.valid) << r.invalidReason;
        EXPECT_EQ(revalidate(context, r.path), "");
    }

    /// The bundled scene `file` with `margin` as its safety_margin.
    PlanningContextPtr contextWithMargin(const std::string &file, double margin)
    {
        Scene scene = loadScene(bundledFile(file));
        scene.safetyMargin = margin;
        return std::make_shared<const PlanningContext>(scene);
    }

    double leastClearance(const PlanningContext &context, const std::vector<Shape> &path)
    {
        double least = std::numeric_limits<double>::infinity();
        for (const Shape &shape : path)
            least = std::min(least, context.world().clearance(shape.data()));
        return least;
    }
} // namespace

TEST(Planning, EveryRegisteredPlannerCanBeMadeAndKnowsItsName)
{
    const auto context = contextFor("octarm6_pipe.yaml");
    for (const auto &entry : plannerCatalogue())
        EXPECT_EQ(makePlanner(entry.name, context->spaceInformation())->getName().empty(), false) << entry.name;
    EXPECT_THROW(makePlanner("NoSuchPlanner", context->spaceInformation()), InputError);
    const auto greedy = makePlanner("greedy_potential", context->spaceInformation());
    EXPECT_THROW(setPlannerParameters(*greedy, {{"no_such_param", "1"}}), InputError);
    EXPECT_THROW(setPlannerParameters(*greedy, {{"k", "3"}}), InputError);
    EXPECT_THROW(setPlannerParameters(*greedy, {{"neighbourhood", "diagonal"}}), InputError);
    setPlannerParameters(*greedy, {{"step", "2.5"}, {"thesis_compat", "true"}});
    const auto params = plannerParameters(*greedy);
    EXPECT_EQ(std::stod(params.at("step")), 2.5);
    EXPECT_EQ(params.at("thesis_compat"), "1");
}

TEST(Planning, RegistryKindsFollowThePlannerClass)
{
    const auto context = contextFor("octarm6_pipe.yaml");
    std::size_t potential = 0;
    for (const auto &entry : plannerCatalogue())
    {
        const bool isPotential =
            dynamic_cast<PotentialPlanner *>(makePlanner(entry.name, context->spaceInformation()).get()) != nullptr;
        EXPECT_EQ(entry.kind == PlannerKind::Potential, isPotential) << entry.name;
        EXPECT_EQ(plannerEntry(entry.name).kind, entry.kind) << entry.name;
        potential += isPotential;
    }
    EXPECT_EQ(potential, 2u);
    EXPECT_EQ(plannerEntry("RRTConnect").kind, PlannerKind::Sampling);
    EXPECT_THROW(plannerEntry("NoSuchPlanner"), InputError);
}

TEST(Planning, GreedyWithWaypointReachesTheGoalPlanar)
{
    const auto context = contextFor("octarm6_pipe_planar.yaml");
    const PlanResult r = planScene(context, greedyRequest(true));
    EXPECT_EQ(r.status, PlanStatus::Exact);
    EXPECT_LE(r.goalDistance, context->scene().goalTolerance);
    ASSERT_EQ(r.legs.size(), 2u);
    expectRevalidates(*context, r);
}

TEST(Planning, GreedyOnThePipeOctomapWalksAsOnTheAnalyticPipe)
{
    // The octomap's potentials read its distance field (docs/potentials.md §4.4); the walk still
    // reaches the waypoint and the goal, exactly, in about as many steps, and its path is valid
    // against the voxels themselves.
    const auto analytic = contextFor("octarm6_pipe.yaml");
    const auto voxels = contextFor("octarm6_pipe_octomap.yaml");
    const PlanResult a = planScene(analytic, greedyRequest(true));
    const PlanResult v = planScene(voxels, greedyRequest(true));
    ASSERT_EQ(a.status, PlanStatus::Exact);
    EXPECT_EQ(v.status, PlanStatus::Exact);
    ASSERT_EQ(v.legs.size(), 2u);
    for (const LegResult &leg : v.legs)
        EXPECT_EQ(leg.status, PlanStatus::Exact);
    EXPECT_NEAR(double(v.path.size()), double(a.path.size()), 0.1 * double(a.path.size()));
    expectRevalidates(*voxels, v);
}

TEST(Planning, GreedyWithoutWaypointIsStuckOutsideThePipe)
{
    // The thesis (docs/experiment.md): without the waypoint the greedy walk goes round the outside of the
    // pipe and stops in a local minimum; it must say so (approximate), never claim success.
    const auto context = contextFor("octarm6_pipe_planar.yaml");
    const PlanResult r = planScene(context, greedyRequest(false));
    EXPECT_EQ(r.status, PlanStatus::Approximate);
    EXPECT_GT(r.goalDistance, context->scene().goalTolerance);
    expectRevalidates(*context, r);
}

TEST(Planning, RRTConnectSolvesThePipeSceneForNineteenOfTwentySeeds)
{
    const auto context = contextFor("octarm6_pipe.yaml");
    PlanRequest r;
    r.planner = "RRTConnect";
    r.waypoints = false;
    r.timePerLeg = sanitized() ? 5.0 : 1.0;
    int solved = 0;
    for (int seed = 0; seed < 20; ++seed)
    {
        const PlanResult result = planScene(context, r);
        if (result.status == PlanStatus::Exact)
            ++solved;
        if (result.path.size() > 1)
            expectRevalidates(*context, result);
    }
    EXPECT_GE(solved, 19);
}

TEST(Planning, SamplingPlannerPathsRevalidate)
{
    const auto context = contextFor("octarm6_pipe.yaml");
    for (const char *name : {"RRT", "KPIECE1", "SBL", "BITstar", "InformedRRTstar", "PRM", "LazyPRM", "EST", "BiTRRT"})
    {
        PlanRequest r;
        r.planner = name;
        r.waypoints = false;
        r.timePerLeg = 0.5;
        const PlanResult result = planScene(context, r);
        EXPECT_NE(result.status, PlanStatus::Failed) << name;
        if (result.path.size() > 1)
            expectRevalidates(*context, result);
    }
}

TEST(Planning, PathsOnASceneWithAMarginKeepItAtEveryState)
{
    // The thesis sweep's planar weight 3 (default mode) slides along the pipe at a clearance of a
    // few hundredths of a millimetre without a margin (benchmarks/thesis/RESULTS.md; numerically zero
    // before the arc chords' capsules were grown by their sagitta, docs/kinematics.md §3); with one,
    // neither it nor a sampling planner comes that close, and the margin-free path fails
    // re-validation under the margin.
    const PotentialWeights w = thesisWeights()[3];
    const auto exact = [](double v)
    {
        std::ostringstream out;
        out.precision(17);
        out << v;
        return out.str();
    };
    PlanRequest grazing = greedyRequest(true);
    grazing.parameters = {{"alpha", exact(w.alpha)},
                          {"beta", exact(w.beta)},
                          {"lambda", exact(w.lambda)},
                          {"neighbourhood", "planar_yz"}};
    const auto free = contextWithMargin("octarm6_pipe_planar.yaml", 0.0);
    const auto careful = contextWithMargin("octarm6_pipe_planar.yaml", 0.5);
    const PlanResult slides = planScene(free, grazing);
    expectRevalidates(*free, slides);
    ASSERT_LT(leastClearance(*free, slides.path), 0.01);
    EXPECT_NE(revalidate(*careful, slides.path), "");

    const PlanResult keeps = planScene(careful, grazing);
    expectRevalidates(*careful, keeps);
    EXPECT_GT(leastClearance(*careful, keeps.path), 0.5);

    PlanRequest sampling;
    sampling.planner = "RRTConnect";
    sampling.waypoints = false;
    sampling.timePerLeg = sanitized() ? 5.0 : 1.0;
    const PlanResult sampled = planScene(careful, sampling);
    ASSERT_GT(sampled.path.size(), 1u);
    expectRevalidates(*careful, sampled);
    EXPECT_GT(leastClearance(*careful, sampled.path), 0.5);
}
