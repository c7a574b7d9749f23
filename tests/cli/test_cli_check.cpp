// `crplan check` and `crplan perf --kind validity`, run as a subprocess on the bundled scenes:
// the thesis' known clearance (docs/experiment.md), limit and collision verdicts, and clean failures.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "Meshes.hpp"

#include "crplan/core/JonesLimits.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace crplan
{
    namespace
    {
        using nlohmann::json;

        const std::string pipeScene = bundledFile("octarm6_pipe.yaml");

        json checkJson(const std::vector<std::string> &arguments)
        {
            std::vector<std::string> all{"check"};
            all.insert(all.end(), arguments.begin(), arguments.end());
            all.push_back("--json");
            const test::CliResult r = test::runCrplan(all);
            EXPECT_EQ(r.exitCode, 0) << r.describe();
            return json::parse(r.out);
        }
    } // namespace

    TEST(CliCheck, ThesisStartClearsThePipeBy17)
    {
        // Straight start, pipe axis 30 from the backbone in YZ: 30 − 8.5 − 4.5 (docs/experiment.md).
        for (const std::vector<std::string> &configuration :
             {std::vector<std::string>{"--xyz", "0 0 30; 0 0 66; 0 0 107"}, {"--skp", "30 0 0; 30 0 0; 35 0 0"}})
        {
            std::vector<std::string> arguments{pipeScene};
            arguments.insert(arguments.end(), configuration.begin(), configuration.end());
            const json out = checkJson(arguments);
            EXPECT_TRUE(out.at("valid").get<bool>());
            EXPECT_TRUE(out.at("within_limits").get<bool>());
            EXPECT_FALSE(out.at("collision").get<bool>());
            EXPECT_NEAR(out.at("clearance").get<double>(), 17.0, 1e-9);
            const Robot robot = loadRobot(bundledFile("robots/octarm6.yaml"));
            ASSERT_EQ(out.at("sections").size(), robot.size());
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                EXPECT_TRUE(out["sections"][i].at("within_limits").get<bool>());
                EXPECT_DOUBLE_EQ(out["sections"][i].at("kappa_max").get<double>(),
                                 JonesLimits(robot.section(i)).kappaMax(i == 2 ? 35 : 30, 0));
            }
        }
    }

    TEST(CliCheck, CollisionAndLimitVerdicts)
    {
        // The tip's end-point 6.3 cm from the pipe's axis: inside the pipe.
        const json into = checkJson({pipeScene, "--xyz", "0 -3 35; 0 -30 60; 0 -36 82"});
        EXPECT_FALSE(into.at("valid").get<bool>());
        EXPECT_TRUE(into.at("within_limits").get<bool>());
        EXPECT_TRUE(into.at("collision").get<bool>());
        EXPECT_EQ(into.at("clearance").get<double>(), 0.0);
        // A base section shorter than l_min = 28: free of the pipe but outside the limits.
        const json shortBase = checkJson({pipeScene, "--skp", "25 0 0; 30 0 0; 35 0 0"});
        EXPECT_FALSE(shortBase.at("valid").get<bool>());
        EXPECT_FALSE(shortBase.at("within_limits").get<bool>());
        EXPECT_FALSE(shortBase.at("collision").get<bool>());
        EXPECT_FALSE(shortBase["sections"][0].at("within_limits").get<bool>());
        EXPECT_TRUE(shortBase["sections"][1].at("within_limits").get<bool>());
    }

    TEST(CliCheck, SafetyMarginMakesACloserConfigurationInvalid)
    {
        // The thesis' pipe scene with a margin above and below the straight start's clearance of 17.
        const test::TempDir dir;
        const auto sceneWithMargin = [&](const std::string &margin)
        {
            return dir.write("margin" + margin + ".yaml",
                             "robot: " + bundledFile("robots/octarm6.yaml") +
                                 "\nobstacles:\n  - {type: cylinder, center: [0, -30, 80], axis: [1, 0, 0], "
                                 "radius: 8.5, length: .inf}\nsafety_margin: " +
                                 margin +
                                 "\nstart: {skp: [[30, 0, 0], [30, 0, 0], [35, 0, 0]]}\n"
                                 "goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]]}\n");
        };
        const std::vector<std::string> start{"--skp", "30 0 0; 30 0 0; 35 0 0"};
        for (const std::string margin : {"16.9", "17.1"})
        {
            std::vector<std::string> arguments{sceneWithMargin(margin)};
            arguments.insert(arguments.end(), start.begin(), start.end());
            const json out = checkJson(arguments);
            const bool clear = margin == "16.9";
            EXPECT_EQ(out.at("valid").get<bool>(), clear) << margin;
            EXPECT_EQ(out.at("collision").get<bool>(), !clear) << margin;
            EXPECT_TRUE(out.at("within_limits").get<bool>());
            EXPECT_NEAR(out.at("clearance").get<double>(), 17.0, 1e-9);
            EXPECT_EQ(out.at("safety_margin").get<double>(), std::stod(margin));
        }
        const test::CliResult text = test::runCrplan({"check", sceneWithMargin("17.1"), start[0], start[1]});
        EXPECT_EQ(text.exitCode, 0) << text.describe();
        EXPECT_EQ(text.out.rfind("invalid\n", 0), 0u) << text.out;
        EXPECT_NE(text.out.find("safety margin: 17.1000"), std::string::npos) << text.out;
        // Planning from a start within the margin is bad input naming it.
        const test::CliResult plan = test::runCrplan({"plan", sceneWithMargin("17.1"), "--planner", "RRTConnect"});
        EXPECT_EQ(plan.exitCode, 2) << plan.describe();
        EXPECT_NE(plan.err.find("start"), std::string::npos) << plan.err;
        EXPECT_NE(plan.err.find("safety_margin 17.1 cm"), std::string::npos) << plan.err;
    }

    TEST(CliCheck, ArmInsideAClosedMeshIsInContactAsInsideABox)
    {
        // A cube of edge 300 around the straight start (z = −100 … 200): as a box, as a closed mesh
        // (a solid by default), as the same mesh declared a surface and as the mesh without its top.
        const test::TempDir dir;
        dir.write("cube.stl", test::asciiStl(test::unitCube()));
        dir.write("open.stl", test::asciiStl(test::openBox()));
        const auto scene = [&](const std::string &name, const std::string &obstacle)
        {
            return dir.write(name + ".yaml", "robot: " + bundledFile("robots/octarm6.yaml") +
                                                 "\nobstacles:\n  - " + obstacle +
                                                 "\nstart: {skp: [[30, 0, 0], [30, 0, 0], [35, 0, 0]]}\n"
                                                 "goal: {skp: [[30, 0, 0], [30, 0, 0], [35, 0, 0]]}\n");
        };
        const std::string placed = "position: [0, 0, 50], scale: 300";
        const std::vector<std::string> start{"--skp", "30 0 0; 30 0 0; 35 0 0"};
        struct Case
        {
            std::string name, obstacle;
            double clearance; ///< 0: contact
        };
        // A surface's nearest wall: the lid, 89 above the tip, or without it the floor, 100 below the
        // base; less the radius 4.5.
        for (const Case &c : {Case{"box", "{type: box, center: [0, 0, 50], size: [300, 300, 300]}", 0.0},
                              Case{"solid", "{type: mesh, file: cube.stl, " + placed + "}", 0.0},
                              Case{"surface", "{type: mesh, file: cube.stl, " + placed + ", solid: false}", 84.5},
                              Case{"open", "{type: mesh, file: open.stl, " + placed + "}", 95.5}})
        {
            const json out = checkJson({scene(c.name, c.obstacle), start[0], start[1]});
            EXPECT_EQ(out.at("collision").get<bool>(), c.clearance == 0.0) << c.name;
            EXPECT_EQ(out.at("valid").get<bool>(), c.clearance > 0.0) << c.name;
            EXPECT_NEAR(out.at("clearance").get<double>(), c.clearance, 1e-4) << c.name;
        }
        const test::CliResult openSolid = test::runCrplan(
            {"check", scene("open_solid", "{name: tray, type: mesh, file: open.stl, " + placed + ", solid: true}"),
             start[0], start[1]});
        EXPECT_EQ(openSolid.exitCode, 2) << openSolid.describe();
        for (const std::string part : {"open_solid.yaml", "obstacles[0].solid", "'tray'", "open.stl", "not closed"})
            EXPECT_NE(openSolid.err.find(part), std::string::npos) << part << " missing: " << openSolid.err;
    }

    TEST(CliCheck, BadInputFailsCleanly)
    {
        const std::vector<std::vector<std::string>> bad = {
            {"check", pipeScene},                                       // no configuration
            {"check", pipeScene, "--skp", "30 0 0", "--xyz", "0 0 30"}, // both
            {"check", pipeScene, "--skp", "30 0 0; 30 0 0"},            // too few rows
            {"check", pipeScene, "--skp", "30 -0.1 0; 30 0 0; 35 0 0"}, // negative kappa
            {"check", pipeScene, "--xyz", "0 0 0; 0 0 66; 0 0 107"},    // IK: at the base
            {"check", pipeScene + ".missing", "--skp", "30 0 0; 30 0 0; 35 0 0"},
            {"perf", "--kind", "validity"},      // no scene
            {"perf", "--kind", "fk", pipeScene}, // scene where none is used
        };
        for (const auto &arguments : bad)
        {
            const test::CliResult r = test::runCrplan(arguments);
            EXPECT_NE(r.exitCode, 0) << r.describe();
            EXPECT_EQ(r.out, "") << r.describe();
            EXPECT_NE(r.err, "") << r.describe();
        }
    }

    TEST(CliCheckBench, ValidityReportsARateAndTheValidFraction)
    {
        const test::CliResult r = test::runCrplan(
            {"perf", "--kind", "validity", pipeScene, "--batch", "200", "--repeats", "3", "--threads", "2", "--json"});
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        const json out = json::parse(r.out);
        EXPECT_EQ(out.at("kind"), "validity");
        EXPECT_EQ(out.at("threads"), 2);
        EXPECT_EQ(out.at("checks_per_repeat"), 400);
        EXPECT_GT(out.at("checks_per_second").get<double>(), 0.0);
        EXPECT_GT(out.at("checks_per_cpu_second").get<double>(), 0.0);
        // Limit-valid random states: some hit the pipe, most do not.
        const double valid = out.at("valid_fraction").get<double>();
        EXPECT_GT(valid, 0.5);
        EXPECT_LT(valid, 1.0);
    }
} // namespace crplan
