// The greedy potential-field walk (docs/planners.md) against hand computations and the thesis' reference run.
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/planners/GreedyWalk.hpp"

#include "Obstacles.hpp"
#include "Robots.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crplan;

namespace
{
    using test::oneSection;

    /// No obstacles: U_obs = 0 everywhere.
    class NoObstacles final : public ObstaclePotential
    {
    public:
        double evaluate(const SectionShape *, const Backbone &) const override { return 0.0; }
    };

    Candidate startAt(const Robot &robot, const Points &xyz)
    {
        Candidate c;
        c.xyz = xyz;
        c.shape = inverseKinematics(robot, xyz);
        return c;
    }

    Obstacle thesisPipe()
    {
        return test::pipe();
    }
} // namespace

TEST(GreedyWalk, HandComputedAxisWalk)
{
    // One straight section ending at z = 30, goal 2 cm higher, attractive only. Axis candidates: z+1 has distance 1,
    // x/y ±1 have √5, z−1 has 3, staying has 2; so the walk climbs twice and then stays (no move).
    const Robot robot = oneSection();
    const NoObstacles none;
    PotentialSettings settings;
    settings.weights = {1.0, 0.0, 0.0};
    const PotentialField field(robot, {{0, 0, 32}}, none, settings);
    const EndpointLattice lattice(1, 1.0, Neighbourhood::Axis);
    const GreedyResult r = greedyWalk(field, lattice, startAt(robot, {{0, 0, 30}}), {});
    ASSERT_EQ(r.path.size(), 3u);
    EXPECT_EQ(r.stop, GreedyStop::NoMove);
    EXPECT_DOUBLE_EQ(r.path[0].xyz[0].z(), 31.0);
    EXPECT_DOUBLE_EQ(r.path[1].xyz[0].z(), 32.0);
    EXPECT_DOUBLE_EQ(r.path[2].xyz[0].z(), 32.0);
    EXPECT_EQ(r.evaluations, 3u * lattice.size());
}

TEST(GreedyWalk, LaterCandidateWinsTies)
{
    // With only the obstacle weight and U_obs = 0 everywhere every valid candidate ties at 0,
    // so the last valid candidate in scan order must be chosen.
    const Robot robot = oneSection();
    const NoObstacles none;
    PotentialSettings settings;
    settings.weights = {0.0, 0.0, 1.0}; // U_obs = 0 everywhere: every valid candidate ties at 0
    const PotentialField field(robot, {{0, 0, 35}}, none, settings);
    const EndpointLattice lattice(1, 1.0, Neighbourhood::Axis);
    GreedyOptions options;
    options.maxIterations = 1;
    const GreedyResult r = greedyWalk(field, lattice, startAt(robot, {{0, 0, 35}}), options);
    ASSERT_EQ(r.path.size(), 1u);
    // The last axis candidate is section 1, z + δ.
    EXPECT_DOUBLE_EQ(r.path[0].xyz[0].z(), 36.0);
    EXPECT_EQ(r.stop, GreedyStop::IterationCap);
}

TEST(GreedyWalk, ThesisReferenceRunPlanarReachesTheGoalExactly)
{
    // docs/planners.md "Reference outcome": planar, δ = 1, OBS1, eq. 49, weights (cos π/16, 0, sin π/16),
    // thesis-compatible obstacle term; both legs end by "no move" and the path reaches the goal.
    const Robot robot = loadRobot(bundledFile("robots/octarm6.yaml"));
    const Points start{{0, 0, 30}, {0, 0, 66}, {0, 0, 107}};
    const Points waypoint{{0, 12, 30}, {0, 15, 65}, {0, -25, 65}};
    const Points goal{{0, -3, 35}, {0, -29, 58}, {0, -65, 81}};
    Scene scene{"thesis", robot, MotionMode::PlanarYZ, {thesisPipe()}, {}, {}, {}, 15.0};
    const auto obstacle = makeThesisPotential(CollisionWorld(scene), ObstacleVariant::Obs1);
    PotentialSettings settings;
    settings.weights = {std::cos(M_PI / 16), 0.0, std::sin(M_PI / 16)};
    const EndpointLattice lattice(3, 1.0, Neighbourhood::PlanarYZ);

    const PotentialField toWaypoint(robot, waypoint, *obstacle, settings);
    const GreedyResult leg1 = greedyWalk(toWaypoint, lattice, startAt(robot, start), {});
    EXPECT_EQ(leg1.stop, GreedyStop::NoMove);
    ASSERT_FALSE(leg1.path.empty());

    const PotentialField toGoal(robot, goal, *obstacle, settings);
    const GreedyResult leg2 = greedyWalk(toGoal, lattice, leg1.path.back(), {});
    EXPECT_EQ(leg2.stop, GreedyStop::NoMove);
    RecordProperty("leg1_states", int(leg1.path.size()));
    RecordProperty("leg2_states", int(leg2.path.size()));
    ASSERT_FALSE(leg2.path.empty());
    EXPECT_LT(toGoal.goalDistance(leg2.path.back().xyz), 1e-9);
    for (const auto *leg : {&leg1, &leg2})
        for (const Candidate &c : leg->path)
        {
            EXPECT_TRUE(c.valid);
            for (const auto &p : c.xyz)
                EXPECT_NEAR(p.x(), 0.0, 1e-12); // planar stays in the YZ plane
        }
}
