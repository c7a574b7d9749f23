// Scene files: the bundled scenes against docs/experiment.md and by construction, every class of bad input,
// path resolution, inline robots, base poses, mesh and map formats, the collision hook.
#include "crplan/core/BendingVector.hpp"
#include "crplan/collision/BodyClearance.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/scene/OctomapLoader.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include "Files.hpp"
#include "InputErrors.hpp"
#include "Meshes.hpp"

#include <gtest/gtest.h>

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        using test::expectInputError;
        using test::TempDir;

        const double kReachOctArm6 = 42.0 + 6.0 + 44.0 + 6.0 + 53.5 + 4.0; // docs/kinematics.md §1: Σ l_max + dead_length

        const Points kStart{{0, 0, 30}, {0, 0, 66}, {0, 0, 107}}; // docs/experiment.md
        const Points kWaypoint{{0, 12, 30}, {0, 15, 65}, {0, -25, 65}};
        const Points kGoal{{0, -3, 35}, {0, -29, 58}, {0, -65, 81}};

        void expectPointsNear(const Points &actual, const Points &expected, double tolerance)
        {
            ASSERT_EQ(actual.size(), expected.size());
            for (std::size_t i = 0; i < actual.size(); ++i)
                EXPECT_LE((actual[i] - expected[i]).norm(), tolerance) << "row " << i;
        }

        /// Both forms of a configuration agree (FK of the shape gives the end-points) and the
        /// shape is within the Jones limits.
        void expectConsistent(const Robot &robot, const SceneConfiguration &c)
        {
            expectPointsNear(forwardKinematics(robot, c.shape), c.xyz, 1e-9);
            EXPECT_TRUE(withinLimits(robot, c.shape.data()));
        }

        /// docs/path-measures.md's interpolation: s and the bending vector (κ cos φ, κ sin φ) linear.
        Shape interpolate(const Shape &from, const Shape &to, double t)
        {
            Shape out(from.size());
            for (std::size_t i = 0; i < from.size(); ++i)
            {
                const Eigen::Vector2d bending =
                    (1.0 - t) * bendingVector(from[i], MotionMode::Spatial) + t * bendingVector(to[i], MotionMode::Spatial);
                out[i] = fromBendingVector((1.0 - t) * from[i].s + t * to[i].s, bending, MotionMode::Spatial, 0.0);
            }
            return out;
        }

        bool directInterpolationTouches(const Scene &scene, double margin)
        {
            for (int step = 0; step <= 100; ++step)
                if (findBodyContact(scene.robot, scene.obstacles,
                                    interpolate(scene.start.shape, scene.goal.shape, step / 100.0), margin))
                    return true;
            return false;
        }

        const Obstacle *findType(const Scene &scene, Obstacle::Type type)
        {
            for (const Obstacle &o : scene.obstacles)
                if (o.type == type)
                    return &o;
            return nullptr;
        }

        std::string robotLine()
        {
            return "robot: " + bundledFile("robots/octarm6.yaml") + "\n";
        }
        const std::string kStartLine = "start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}\n";
        const std::string kGoalLine = "goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]]}\n";

        /// A valid scene around one obstacle entry (flow mapping text).
        std::string withObstacle(const std::string &obstacle)
        {
            return robotLine() + "obstacles:\n  - " + obstacle + "\n" + kStartLine + kGoalLine;
        }
    } // namespace

    TEST(SceneLoader, ThesisPipeSceneMatchesSpec)
    {
        const Scene scene = loadScene(bundledFile("octarm6_pipe.yaml"));
        EXPECT_EQ(scene.robot.name(), "OctArm VI");
        ASSERT_EQ(scene.robot.size(), 3u);
        EXPECT_EQ(scene.motionMode, MotionMode::Spatial);
        ASSERT_EQ(scene.obstacles.size(), 1u);
        const Obstacle &pipe = scene.obstacles[0];
        EXPECT_EQ(pipe.type, Obstacle::Type::Cylinder);
        EXPECT_EQ(pipe.name, "pipe");
        EXPECT_EQ(pipe.center, Eigen::Vector3d(0, -30, 80));
        EXPECT_EQ(pipe.axis, Eigen::Vector3d(1, 0, 0));
        EXPECT_EQ(pipe.radius, 8.5);
        EXPECT_TRUE(pipe.isInfinite());

        const double s[] = {30, 30, 35}; // docs/experiment.md: the straight start
        for (int i = 0; i < 3; ++i)
        {
            EXPECT_NEAR(scene.start.shape[i].s, s[i], 1e-12);
            EXPECT_EQ(scene.start.shape[i].kappa, 0.0);
        }
        expectPointsNear(scene.start.xyz, kStart, 0.0);
        ASSERT_EQ(scene.waypoints.size(), 1u);
        expectPointsNear(scene.waypoints[0].xyz, kWaypoint, 0.0);
        expectPointsNear(scene.goal.xyz, kGoal, 0.0);
        for (const SceneConfiguration *c : {&scene.start, &scene.waypoints[0], &scene.goal})
            expectConsistent(scene.robot, *c);
        EXPECT_EQ(scene.goalTolerance, 15.0);

        // The infinite pipe is left out of the bounds: just the reach cube around the base.
        const Eigen::AlignedBox3d bounds = scene.bounds();
        EXPECT_TRUE(bounds.min().isApprox(Eigen::Vector3d::Constant(-kReachOctArm6)));
        EXPECT_TRUE(bounds.max().isApprox(Eigen::Vector3d::Constant(kReachOctArm6)));

        // The thesis' configurations clear the pipe (the waypoint by under a centimetre).
        for (const SceneConfiguration *c : {&scene.start, &scene.waypoints[0], &scene.goal})
            EXPECT_FALSE(findBodyContact(scene.robot, scene.obstacles, c->shape, 0.0));
        EXPECT_TRUE(directInterpolationTouches(scene, 0.0)); // the pipe is in the way
    }

    TEST(SceneLoader, PlanarPipeSceneBendsOnlyInTheYzPlane)
    {
        const Scene planar = loadScene(bundledFile("octarm6_pipe_planar.yaml"));
        const Scene spatial = loadScene(bundledFile("octarm6_pipe.yaml"));
        EXPECT_EQ(planar.motionMode, MotionMode::PlanarYZ);
        const SceneConfiguration *configurations[] = {&planar.start, &planar.waypoints[0], &planar.goal};
        const SceneConfiguration *references[] = {&spatial.start, &spatial.waypoints[0], &spatial.goal};
        for (int c = 0; c < 3; ++c)
        {
            expectConsistent(planar.robot, *configurations[c]);
            expectPointsNear(configurations[c]->xyz, references[c]->xyz, 1e-9);
            for (const SectionShape &section : configurations[c]->shape)
                EXPECT_EQ(std::abs(section.phi), M_PI / 2.0);
        }
    }

    TEST(SceneLoader, OctomapPipeSceneHoldsTheVoxelisedPipe)
    {
        const Scene scene = loadScene(bundledFile("octarm6_pipe_octomap.yaml"));
        ASSERT_EQ(scene.obstacles.size(), 1u);
        const Obstacle &map = scene.obstacles[0];
        ASSERT_EQ(map.type, Obstacle::Type::Octomap);
        ASSERT_TRUE(map.octree);
        EXPECT_EQ(map.octree->getResolution(), 0.5);
        // Clipped to the cylinder scene's bounds in x, the pipe's cross-section in y and z.
        const Eigen::AlignedBox3d box = map.bounds();
        EXPECT_NEAR(box.min().x(), -kReachOctArm6, 0.5);
        EXPECT_NEAR(box.max().x(), kReachOctArm6, 0.5);
        EXPECT_NEAR(box.min().y(), -30 - 8.5, 1.0);
        EXPECT_NEAR(box.max().z(), 80 + 8.5, 1.0);
        for (const SceneConfiguration *c : {&scene.start, &scene.waypoints[0], &scene.goal})
            EXPECT_FALSE(findBodyContact(scene.robot, scene.obstacles, c->shape, 0.0));
    }

    TEST(SceneLoader, RubbleSceneIsClutteredClearAndNotDirect)
    {
        const Scene scene = loadScene(bundledFile("octarm6_rubble.yaml"));
        for (const auto type : {Obstacle::Type::Box, Obstacle::Type::Sphere, Obstacle::Type::Capsule,
                                Obstacle::Type::Cylinder, Obstacle::Type::Mesh})
            EXPECT_TRUE(findType(scene, type)) << toString(type);
        EXPECT_FALSE(findType(scene, Obstacle::Type::Cylinder)->isInfinite());
        EXPECT_FALSE(findType(scene, Obstacle::Type::Box)->pose.rotation().isIdentity(1e-6));
        EXPECT_EQ(findType(scene, Obstacle::Type::Mesh)->mesh->triangles.size(), 20u); // the icosahedral rock

        for (const SceneConfiguration *c : {&scene.start, &scene.goal})
        {
            expectConsistent(scene.robot, *c);
            EXPECT_FALSE(findBodyContact(scene.robot, scene.obstacles, c->shape, 2.0));
        }
        EXPECT_TRUE(directInterpolationTouches(scene, 0.0));
    }

    TEST(SceneLoader, BuildingMapSceneIsRealAndClear)
    {
        const Scene scene = loadScene(bundledFile("octarm6_geb079.yaml"));
        ASSERT_EQ(scene.obstacles.size(), 1u);
        const Obstacle &map = scene.obstacles[0];
        ASSERT_EQ(map.type, Obstacle::Type::Octomap);
        EXPECT_EQ(map.scale, 100.0);
        EXPECT_NEAR(map.octree->getResolution(), 0.08, 1e-9);
        EXPECT_GT(occupiedLeafCount(*map.octree), 100000u);

        // Metres × 100, shifted by the map's position: a building floor, one storey high.
        double x0, y0, z0, x1, y1, z1;
        map.octree->getMetricMin(x0, y0, z0);
        map.octree->getMetricMax(x1, y1, z1);
        const Eigen::AlignedBox3d box = map.bounds();
        EXPECT_TRUE(box.min().isApprox(100.0 * Eigen::Vector3d(x0, y0, z0) + map.pose.translation(), 1e-6));
        EXPECT_TRUE(box.max().isApprox(100.0 * Eigen::Vector3d(x1, y1, z1) + map.pose.translation(), 1e-6));
        const Eigen::Vector3d size = box.sizes();
        EXPECT_GT(size.x(), 3000.0); // tens of metres of corridor
        EXPECT_LT(size.x(), 6000.0);
        EXPECT_GT(size.z(), 250.0); // floor to ceiling
        EXPECT_LT(size.z(), 400.0);
        EXPECT_TRUE(scene.bounds().contains(box));

        for (const SceneConfiguration *c : {&scene.start, &scene.goal})
        {
            expectConsistent(scene.robot, *c);
            EXPECT_FALSE(findBodyContact(scene.robot, scene.obstacles, c->shape, 5.0));
        }
        EXPECT_TRUE(directInterpolationTouches(scene, 0.0)); // the wall beside the doorway
    }

    TEST(SceneLoader, BadInputNamesFileKeyAndValue)
    {
        const TempDir dir;
        dir.write("garbage.stl", "this is not an STL file at all, not even close");
        dir.write("nofacets.stl", "solid empty\nendsolid empty\n");
        dir.write("cube.stl", test::asciiStl(test::unitCube()));
        dir.write("garbage.bt", "# Octomap OcTree binary file\nnonsense\n");
        dir.write("map.xyz", "1 2 3\n");
        {
            octomap::OcTree freeOnly(0.1);
            freeOnly.updateNode(octomap::point3d(0, 0, 0), false);
            freeOnly.writeBinary((dir.path() / "free.bt").string());
            freeOnly.write((dir.path() / "free.ot").string());
            octomap::ColorOcTree colour(0.1);
            colour.updateNode(octomap::point3d(0, 0, 0), true);
            colour.write((dir.path() / "colour.ot").string());
        }
        struct Case
        {
            std::string name, text, key, value;
        };
        const std::string planarGoal = "goal: {xyz: [[2, -4, 33], [6, -26, 58], [10, -62, 46]]}\n";
        const Case cases[] = {
            {"unknown_root_key", robotLine() + kStartLine + kGoalLine + "colour: red\n", "unknown key", "colour"},
            {"overflowing_sphere", withObstacle("{type: sphere, center: [0, 50, 50], radius: 1e308}"), "obstacles[0]",
             "extent overflows"},
            {"overflowing_box", withObstacle("{type: box, center: [0, 50, 50], size: [1, 1e200, 1]}"), "obstacles[0]",
             "extent overflows"},
            {"overflowing_infinite_cylinder",
             withObstacle("{type: cylinder, center: [0, 50, 50], axis: [0, 0, 1], radius: 1e160, length: .inf}"),
             "obstacles[0]", "extent overflows"},
            {"overflowing_mesh_scale", withObstacle("{type: mesh, file: cube.stl, scale: 1e308}"),
             "obstacles[0].scale", "extent overflows"},
            {"far_mesh", withObstacle("{type: mesh, file: cube.stl, position: [1e300, 0, 0]}"), "obstacles[0]",
             "extent overflows"},
            {"far_sphere", withObstacle("{type: sphere, center: [1e200, 50, 50], radius: 3}"), "obstacles[0]",
             "extent overflows"},
            {"overflowing_axis",
             withObstacle("{type: cylinder, center: [0, 50, 50], axis: [1e300, 1e300, 1e300], radius: 1, length: 2}"),
             "obstacles[0].axis", "length overflows"},
            {"unknown_obstacle_key", withObstacle("{type: sphere, center: [0, 50, 50], radius: 3, radus: 3}"),
             "obstacles[0]", "radus"},
            {"wrong_type", withObstacle("{type: sphere, center: [0, 50, 50], radius: big}"), "obstacles[0].radius",
             "'big'"},
            {"nan_radius", withObstacle("{type: sphere, center: [0, 50, 50], radius: .nan}"), "obstacles[0].radius",
             ".nan"},
            {"nan_center", withObstacle("{type: sphere, center: [0, .nan, 50], radius: 3}"), "obstacles[0].center[1]",
             ".nan"},
            {"negative_radius", withObstacle("{type: capsule, a: [0, 50, 0], b: [0, 50, 9], radius: -1}"),
             "obstacles[0].radius", "-1"},
            {"zero_box_edge", withObstacle("{type: box, center: [0, 50, 50], size: [1, 0, 2]}"), "obstacles[0].size[1]",
             "'0'"},
            {"box_without_center", withObstacle("{type: box, size: [1, 1, 1]}"), "obstacles[0].center", "nothing"},
            {"zero_axis", withObstacle("{type: cylinder, center: [0, 50, 50], axis: [0, 0, 0], radius: 1, length: 2}"),
             "obstacles[0].axis", "[0, 0, 0]"},
            {"negative_length",
             withObstacle("{type: cylinder, center: [0, 50, 50], axis: [1, 0, 0], radius: 1, length: -.inf}"),
             "obstacles[0].length", "-.inf"},
            {"unknown_type", withObstacle("{type: cone, center: [0, 50, 50]}"), "obstacles[0].type", "cone"},
            {"box_key_on_sphere", withObstacle("{type: sphere, center: [0, 50, 50], radius: 3, size: [1, 1, 1]}"),
             "obstacles[0]", "size"},
            {"duplicate_name",
             robotLine() +
                 "obstacles:\n  - {name: rock, type: sphere, center: [0, 50, 50], radius: 3}\n"
                 "  - {name: rock, type: sphere, center: [0, 60, 50], radius: 3}\n" +
                 kStartLine + kGoalLine,
             "obstacles[1].name", "rock"},
            {"missing_mesh", withObstacle("{type: mesh, file: nothere.stl}"), "obstacles[0].file", "nothere.stl"},
            {"unreadable_mesh", withObstacle("{type: mesh, file: garbage.stl}"), "obstacles[0].file", "garbage.stl"},
            {"empty_mesh", withObstacle("{type: mesh, file: nofacets.stl}"), "obstacles[0].file", "nofacets.stl"},
            {"zero_mesh_scale", withObstacle("{type: mesh, file: garbage.stl, scale: 0}"), "obstacles[0].scale", "'0'"},
            {"missing_map", withObstacle("{type: octomap, file: nothere.bt}"), "obstacles[0].file", "nothere.bt"},
            {"unreadable_map", withObstacle("{type: octomap, file: garbage.bt}"), "obstacles[0].file", "garbage.bt"},
            {"empty_bt_map", withObstacle("{type: octomap, file: free.bt}"), "obstacles[0].file", "free.bt"},
            {"empty_ot_map", withObstacle("{type: octomap, file: free.ot}"), "obstacles[0].file", "free.ot"},
            {"colour_tree_map", withObstacle("{type: octomap, file: colour.ot}"), "obstacles[0].file", "colour.ot"},
            {"map_extension", withObstacle("{type: octomap, file: map.xyz}"), "obstacles[0].file", "map.xyz"},
            {"missing_robot", "robot: nothere.yaml\n" + kStartLine + kGoalLine, "robot", "nothere.yaml"},
            {"inline_robot_bad",
             "robot: {sections: [{l_min: -1, l_max: 20, d: 1, dead_length: 0, radius: 1}]}\n"
             "start: {skp: [[15, 0, 0]]}\ngoal: {skp: [[15, 0, 0]]}\n",
             "robot.sections[0].l_min", "-1"},
            {"bad_motion", robotLine() + "motion: sideways\n" + kStartLine + kGoalLine, "motion", "sideways"},
            {"bad_base_key", robotLine() + "base: {orientation: [0, 0, 0]}\n" + kStartLine + kGoalLine, "base",
             "orientation"},
            {"nan_base", robotLine() + "base: {position: [0, .nan, 0]}\n" + kStartLine + kGoalLine, "base.position[1]",
             ".nan"},
            {"row_count", robotLine() + "start: {xyz: [[0, 0, 30], [0, 0, 66]]}\n" + kGoalLine, "start.xyz", "2 rows"},
            {"row_width", robotLine() + "start: {xyz: [[0, 0, 30], [0, 0], [0, 0, 107]]}\n" + kGoalLine, "start.xyz[1]",
             "[0, 0]"},
            {"ik_at_origin", robotLine() + kStartLine + "goal: {xyz: [[0, 0, 0], [0, -29, 58], [0, -65, 81]]}\n",
             "goal.xyz[0]", "[0, 0, 0]"},
            {"ik_behind_base", robotLine() + kStartLine + "goal: {xyz: [[0, 0, -30], [0, -29, 58], [0, -65, 81]]}\n",
             "goal.xyz[0]", "negative z axis"},
            {"too_long",
             robotLine() + kStartLine + "waypoints:\n  - {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 130]]}\n" + kGoalLine,
             "waypoints[0].xyz[2]", "section 3"},
            {"too_bent", robotLine() + "start: {skp: [[35, 0.5, 0], [30, 0, 0], [35, 0, 0]]}\n" + kGoalLine,
             "start.skp[0]", "curvature above kappa_max"},
            {"negative_curvature", robotLine() + "start: {skp: [[35, -0.01, 0], [30, 0, 0], [35, 0, 0]]}\n" + kGoalLine,
             "start.skp[0]", "curvature is negative"},
            {"not_planar", robotLine() + "motion: planar_yz\n" + kStartLine + planarGoal, "goal.xyz[0]", "x = 2"},
            {"both_forms",
             robotLine() + "start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]], skp: [[30, 0, 0]]}\n" + kGoalLine,
             "start", "exactly one of xyz"},
            {"no_form", robotLine() + kStartLine + "goal: {tolerance: 5}\n", "goal", "exactly one of xyz"},
            {"zero_tolerance",
             robotLine() + kStartLine +
                 "goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]], "
                 "tolerance: 0}\n",
             "goal.tolerance", "'0'"},
            {"waypoints_not_list", robotLine() + kStartLine + "waypoints: {xyz: [[0, 0, 30]]}\n" + kGoalLine,
             "waypoints", "expected a sequence"},
            {"missing_goal", robotLine() + kStartLine, "goal", "nothing"},
            {"negative_margin", robotLine() + "safety_margin: -0.5\n" + kStartLine + kGoalLine, "safety_margin",
             "-0.5"},
            {"nan_margin", robotLine() + "safety_margin: .nan\n" + kStartLine + kGoalLine, "safety_margin", ".nan"},
            {"infinite_margin", robotLine() + "safety_margin: .inf\n" + kStartLine + kGoalLine, "safety_margin",
             ".inf"},
            {"word_margin", robotLine() + "safety_margin: wide\n" + kStartLine + kGoalLine, "safety_margin", "'wide'"},
            {"unknown_interpolation", robotLine() + "interpolation: spline\n" + kStartLine + kGoalLine,
             "interpolation", "'spline'"},
            {"not_a_mapping", "- just\n- a list\n", "expected a mapping", "[just, a list]"},
        };
        for (const Case &c : cases)
        {
            SCOPED_TRACE(c.name);
            const std::string path = dir.write(c.name + ".yaml", c.text);
            expectInputError([&] { loadScene(path); }, {c.name + ".yaml", c.key, c.value});
        }
        expectInputError([&] { loadScene((dir.path() / "absent.yaml").string()); }, {"absent.yaml", "cannot read"});
        dir.write("syntax.yaml", "robot: [unclosed\n");
        expectInputError([&] { loadScene((dir.path() / "syntax.yaml").string()); }, {"syntax.yaml", "line"});
    }

    TEST(SceneLoader, SafetyMarginIsReadAndDefaultsToZero)
    {
        EXPECT_EQ(loadScene(bundledFile("octarm6_pipe.yaml")).safetyMargin, 0.0);
        const TempDir dir;
        const std::string path =
            dir.write("margin.yaml", robotLine() + "safety_margin: 0.5\n" + kStartLine + kGoalLine);
        EXPECT_EQ(loadScene(path).safetyMargin, 0.5);
    }

    TEST(SceneLoader, InterpolationIsReadAndDefaultsToActuatorLengths)
    {
        // The motion model (docs/motion-model.md §1): what the hardware executes unless a scene says otherwise.
        EXPECT_EQ(loadScene(bundledFile("octarm6_pipe.yaml")).interpolation, ShapeInterpolation::ActuatorLengths);
        const TempDir dir;
        const std::string path =
            dir.write("bending.yaml", robotLine() + "interpolation: bending\n" + kStartLine + kGoalLine);
        EXPECT_EQ(loadScene(path).interpolation, ShapeInterpolation::BendingVector);
    }

    TEST(SceneLoader, RelativePathsResolveAgainstTheSceneFile)
    {
        const TempDir dir;
        for (const char *sub : {"robots", "scenes/meshes"})
            std::filesystem::create_directories(dir.path() / sub);
        std::filesystem::copy_file(bundledFile("robots/octarm6.yaml"), dir.path() / "robots" / "arm.yaml");
        dir.write("scenes/meshes/cube.stl", test::asciiStl(test::unitCube()));
        const std::string path = dir.write("scenes/nested.yaml", "robot: ../robots/arm.yaml\n"
                                                                 "obstacles:\n"
                                                                 "  - {type: mesh, file: meshes/cube.stl, position: "
                                                                 "[0, 60, 40], scale: 10}\n" +
                                                                     kStartLine + kGoalLine);
        const Scene scene = loadScene(path);
        EXPECT_EQ(scene.robot.name(), "OctArm VI");
        const std::filesystem::path file = scene.obstacles.at(0).file;
        EXPECT_TRUE(file.is_absolute());
        EXPECT_TRUE(std::filesystem::equivalent(file, dir.path() / "scenes" / "meshes" / "cube.stl"));
        EXPECT_EQ(scene.obstacles[0].name, "obstacles[0]");
        // The cube of edge 1 scaled by 10 and moved to (0, 60, 40).
        const Eigen::AlignedBox3d box = scene.obstacles[0].bounds();
        EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(-5, 55, 35)));
        EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(5, 65, 45)));
    }

    TEST(SceneLoader, InlineRobot)
    {
        const TempDir dir;
        const std::string path =
            dir.write("inline.yaml", "robot: {name: tiny, sections: [{l_min: 10, l_max: 20, d: 1, dead_length: 0, "
                                     "radius: 1}]}\nstart: {skp: [[15, 0, 0]]}\ngoal: {xyz: [[0, 0, 18]]}\n");
        const Scene scene = loadScene(path);
        EXPECT_EQ(scene.robot.name(), "tiny");
        ASSERT_EQ(scene.robot.size(), 1u);
        EXPECT_EQ(scene.robot.section(0).lMax, 20.0);
        expectPointsNear(scene.start.xyz, {{0, 0, 15}}, 1e-12);
        EXPECT_NEAR(scene.goal.shape[0].s, 18.0, 1e-12);
        EXPECT_EQ(scene.goal.shape[0].kappa, 0.0);
        EXPECT_TRUE(scene.waypoints.empty());
        EXPECT_TRUE(scene.obstacles.empty());
        EXPECT_EQ(scene.goalTolerance, 15.0); // the default
    }

    TEST(SceneLoader, BasePoseIsAppliedToWorldEndPoints)
    {
        // Base at (10, 20, 5) pitched by π/2: the arm's straight axis points along world +x.
        const TempDir dir;
        const std::string base = "base: {position: [10, 20, 5], rpy: [0, 1.5707963267948966, 0]}\n";
        const Scene thesis = loadScene(bundledFile("octarm6_pipe.yaml"));
        Robot moved = thesis.robot;
        moved.setBasePose({{10, 20, 5}, {0, M_PI / 2, 0}});
        const Points goal = forwardKinematics(moved, thesis.goal.shape);
        std::ostringstream goalRows;
        goalRows.precision(17);
        goalRows << "goal: {xyz: [";
        for (std::size_t i = 0; i < goal.size(); ++i)
            goalRows << (i ? ", " : "") << "[" << goal[i].x() << ", " << goal[i].y() << ", " << goal[i].z() << "]";
        goalRows << "]}\n";
        const std::string path =
            dir.write("based.yaml",
                      robotLine() + base + "start: {xyz: [[40, 20, 5], [76, 20, 5], [117, 20, 5]]}\n" + goalRows.str());
        const Scene scene = loadScene(path);
        EXPECT_TRUE(scene.robot.base().isApprox(moved.base()));
        const double s[] = {30, 30, 35};
        for (int i = 0; i < 3; ++i)
        {
            EXPECT_NEAR(scene.start.shape[i].s, s[i], 1e-9);
            EXPECT_NEAR(scene.start.shape[i].kappa, 0.0, 1e-12);
        }
        // World end-points of a bent configuration are solved back to the same shape.
        for (int i = 0; i < 3; ++i)
        {
            EXPECT_NEAR(scene.goal.shape[i].s, thesis.goal.shape[i].s, 1e-9);
            EXPECT_NEAR(scene.goal.shape[i].kappa, thesis.goal.shape[i].kappa, 1e-12);
            EXPECT_NEAR(scene.goal.shape[i].phi, thesis.goal.shape[i].phi, 1e-9);
        }
        // The reach box follows the base.
        EXPECT_TRUE(scene.bounds().center().isApprox(Eigen::Vector3d(10, 20, 5)));
    }

    TEST(SceneLoader, AsciiAndBinaryStlGiveTheSameMesh)
    {
        const TempDir dir;
        const TriangleMesh cube = test::unitCube();
        dir.write("ascii.stl", test::asciiStl(cube));
        dir.write("binary.stl", test::binaryStl(cube));
        const std::string path =
            dir.write("meshes.yaml",
                      robotLine() +
                          "obstacles:\n"
                          "  - {name: a, type: mesh, file: ascii.stl, position: [0, 60, 40], rpy: [0, 0, 0.5]}\n"
                          "  - {name: b, type: mesh, file: binary.stl, position: [0, 60, 40], rpy: [0, 0, 0.5]}\n" +
                          kStartLine + kGoalLine);
        const Scene scene = loadScene(path);
        ASSERT_EQ(scene.obstacles.size(), 2u);
        for (const Obstacle &o : scene.obstacles)
        {
            EXPECT_EQ(o.mesh->triangles.size(), 12u);
            EXPECT_EQ(o.mesh->vertices.size(), 8u); // STL's per-facet vertices are merged
        }
        EXPECT_TRUE(scene.obstacles[0].bounds().min().isApprox(scene.obstacles[1].bounds().min(), 1e-6));
        EXPECT_TRUE(scene.obstacles[0].bounds().max().isApprox(scene.obstacles[1].bounds().max(), 1e-6));
    }

    TEST(SceneLoader, BinaryAndFullOctomapsLoadAlike)
    {
        const TempDir dir;
        octomap::OcTree tree(0.05);
        for (int i = 0; i < 10; ++i)
            tree.updateNode(octomap::point3d(0.1f * i, 0.6f, 0.4f), true);
        tree.updateNode(octomap::point3d(0.0f, 0.0f, 2.0f), false);
        tree.writeBinary((dir.path() / "map.bt").string());
        tree.write((dir.path() / "map.ot").string());
        for (const char *file : {"map.bt", "map.ot"})
        {
            const auto loaded = loadOctomap((dir.path() / file).string());
            EXPECT_EQ(occupiedLeafCount(*loaded), 10u) << file;
            EXPECT_EQ(loaded->getResolution(), 0.05);
        }
    }

    TEST(SceneLoader, CollisionHookNamesTheConfiguration)
    {
        const Scene pipe = loadScene(bundledFile("octarm6_pipe.yaml"));
        const auto touches = [&](const Shape &shape)
        { return bool(findBodyContact(pipe.robot, pipe.obstacles, shape, 0.0)); };
        EXPECT_NO_THROW(requireCollisionFree(pipe, touches));

        // The same problem with a boulder where the goal's tip is.
        const TempDir dir;
        const std::string path =
            dir.write("blocked.yaml", withObstacle("{type: sphere, center: [0, -65, 81], radius: 5}"));
        const Scene blocked = loadScene(path);
        const auto blockedTouches = [&](const Shape &shape)
        { return bool(findBodyContact(blocked.robot, blocked.obstacles, shape, 0.0)); };
        expectInputError([&] { requireCollisionFree(blocked, blockedTouches); }, {"blocked.yaml", "goal", "collision"});
        expectInputError([&] { requireCollisionFree(pipe, [](const Shape &) { return true; }); }, {"start"});

        // With a margin the message says that the configuration may merely be too close.
        Scene careful = pipe;
        careful.safetyMargin = 0.25;
        expectInputError([&] { requireCollisionFree(careful, [](const Shape &) { return true; }); },
                         {"start", "collision", "safety_margin 0.25 cm"});
    }

    TEST(SceneLoader, MeshSolidKeyDefaultsToClosednessAndRefusesOpenSolids)
    {
        const TempDir dir;
        dir.write("cube.stl", test::asciiStl(test::unitCube()));
        dir.write("open.stl", test::asciiStl(test::openBox()));
        const auto solidOf = [&](const std::string &file, const std::string &key)
        {
            const std::string entry = "{name: part, type: mesh, file: " + file + ", position: [0, 60, 40]" + key + "}";
            const Scene scene = loadScene(dir.write("scene.yaml", withObstacle(entry)));
            EXPECT_EQ(scene.obstacles.at(0).mesh->closed, file == "cube.stl");
            return scene.obstacles.at(0).solid;
        };
        EXPECT_TRUE(solidOf("cube.stl", ""));
        EXPECT_TRUE(solidOf("cube.stl", ", solid: auto"));
        EXPECT_TRUE(solidOf("cube.stl", ", solid: true"));
        EXPECT_FALSE(solidOf("cube.stl", ", solid: false"));
        EXPECT_FALSE(solidOf("open.stl", ""));
        EXPECT_FALSE(solidOf("open.stl", ", solid: auto"));
        EXPECT_FALSE(solidOf("open.stl", ", solid: false"));
        EXPECT_TRUE(findType(loadScene(bundledFile("octarm6_rubble.yaml")), Obstacle::Type::Mesh)->solid);

        const std::string open = dir.write(
            "open_solid.yaml", withObstacle("{name: tray, type: mesh, file: open.stl, position: [0, 60, 40], solid: true}"));
        expectInputError([&] { loadScene(open); },
                         {"open_solid.yaml", "obstacles[0].solid", "'tray'", "open.stl", "not closed",
                          "borders only one triangle", "solid: false"});
        const std::string typo = dir.write(
            "typo.yaml", withObstacle("{type: mesh, file: cube.stl, position: [0, 60, 40], solid: sometimes}"));
        expectInputError([&] { loadScene(typo); }, {"typo.yaml", "obstacles[0].solid", "true, false or auto", "sometimes"});
        const std::string octomapSolid =
            dir.write("map.yaml", withObstacle("{type: octomap, file: " + bundledFile("maps/octarm6_pipe.bt") +
                                               ", position: [0, 60, 40], solid: true}"));
        expectInputError([&] { loadScene(octomapSolid); }, {"map.yaml", "solid"});
    }
} // namespace crplan
