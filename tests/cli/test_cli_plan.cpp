// `crplan plan` and `crplan planners` as a user runs them: summary JSON, path file, exit codes,
// determinism for a fixed seed, bad input.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "crplan/experiment/PathFile.hpp"

#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

using crplan::test::readFile;
using crplan::test::runCrplan;

namespace
{
    const std::string pipeScene = crplan::bundledFile("octarm6_pipe.yaml");

    /// An environment variable set for the commands this test runs, restored afterwards.
    class ScopedVariable
    {
    public:
        ScopedVariable(const char *name, const std::string &value)
            : name_(name)
        {
            if (const char *old = std::getenv(name))
                old_ = old;
            setenv(name, value.c_str(), 1);
        }
        ~ScopedVariable()
        {
            if (old_)
                setenv(name_, old_->c_str(), 1);
            else
                unsetenv(name_);
        }
        ScopedVariable(const ScopedVariable &) = delete;
        ScopedVariable &operator=(const ScopedVariable &) = delete;

    private:
        const char *name_;
        std::optional<std::string> old_;
    };
} // namespace

TEST(CliPlan, SummaryAndPathFileHaveTheDocumentedShape)
{
    crplan::test::TempDir dir;
    const std::string out = dir.file("path.json");
    const auto r = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "5", "--out", out, "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const auto summary = nlohmann::json::parse(r.out);
    for (const char *key : {"planner", "status", "states", "time_s", "goal_distance", "iterations"})
        EXPECT_TRUE(summary.contains(key)) << key;
    EXPECT_EQ(summary["status"], "exact");
    EXPECT_EQ(summary["valid"], true);
    EXPECT_LE(summary["goal_distance"].get<double>(), 15.0);
    for (const auto &leg : summary["legs"])
        EXPECT_FALSE(leg.contains("stop")) << leg; // a sampling planner has no stop rule to report
    const auto path = nlohmann::json::parse(readFile(out));
    ASSERT_EQ(path["states"].size(), summary["states"].get<std::size_t>());
    for (const auto &state : path["states"])
    {
        ASSERT_EQ(state["skp"].size(), 3u);
        ASSERT_EQ(state["xyz"].size(), 3u);
    }
    // The path starts at the scene's start end-points.
    EXPECT_NEAR(path["states"][0]["xyz"][2][2].get<double>(), 107.0, 1e-9);
}

TEST(CliPlan, SameSeedSamePath)
{
    crplan::test::TempDir dir;
    const std::string a = dir.file("a.json"), b = dir.file("b.json");
    for (const auto &out : {a, b})
        ASSERT_EQ(runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "11", "--out", out}).exitCode, 0);
    EXPECT_EQ(readFile(a), readFile(b));
    EXPECT_FALSE(readFile(a).empty());
}

TEST(CliPlan, ApproximateResultsExitThreeAndSaySo)
{
    // Greedy without the waypoint stops outside the pipe (docs/experiment.md), at a local minimum
    // of the potential: its leg says which stop rule fired.
    const auto r = runCrplan({"plan", crplan::bundledFile("octarm6_pipe_planar.yaml"), "--planner", "greedy_potential",
                              "--no-waypoints", "--json"});
    EXPECT_EQ(r.exitCode, 3) << r.describe();
    const auto summary = nlohmann::json::parse(r.out);
    EXPECT_EQ(summary["status"], "approximate");
    ASSERT_EQ(summary["legs"].size(), 1u);
    EXPECT_TRUE(summary["legs"][0]["stop"] == "no move" || summary["legs"][0]["stop"] == "repeated configuration")
        << summary["legs"][0];
}

TEST(CliPlan, BadInputFailsCleanly)
{
    crplan::test::TempDir dir;
    const std::string out = dir.file("never.json");
    const std::vector<std::vector<std::string>> cases = {
        {"plan", pipeScene, "--planner", "NoSuchPlanner", "--out", out},
        {"plan", pipeScene, "--planner", "RRT", "--set", "range", "--out", out},
        {"plan", pipeScene, "--planner", "RRT", "--set", "no_such=1", "--out", out},
        {"plan", pipeScene, "--planner", "greedy_potential", "--set", "k=3", "--out", out},
        {"plan", pipeScene, "--planner", "RRT", "--time", "-1", "--out", out},
        {"plan", pipeScene, "--planner", "RRT", "--time", "abc", "--out", out},
        {"plan", pipeScene, "--planner", "RRT", "--seed", "x", "--out", out},
        {"plan", pipeScene, "--planner", "RRT", "--no-such-option", "--out", out},
        {"plan", dir.file("missing.yaml"), "--planner", "RRT", "--out", out},
    };
    for (const auto &args : cases)
    {
        const auto r = runCrplan(args);
        EXPECT_EQ(r.exitCode, 2) << r.describe(); // bad input, usage errors included
        EXPECT_TRUE(r.out.empty()) << r.describe();
        EXPECT_FALSE(r.err.empty()) << r.describe();
        EXPECT_FALSE(std::ifstream(out).good()) << "half-written " << out;
    }
}

// Issue #18 rows 1-4, 16 and 20: parameters OMPL crashes, throws or overruns on, booleans that are
// none, deadlines that overflow, a parameter given twice: exit 2 naming what is wrong, before planning.
TEST(CliPlan, BadParametersAndTimeLimitsExitTwoNamingThem)
{
    const std::string planar = crplan::bundledFile("octarm6_pipe_planar.yaml");
    const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
        {{"RRTstar", "--set", "ordered_sampling=1"}, {"ordered_sampling", "informed_sampling"}},
        {{"STRIDE", "--set", "degree=0"}, {"degree = '0'", "an integer from 2 to 20"}},
        {{"STRIDE", "--set", "min_degree=0"}, {"min_degree = '0'", "an integer from 2 to 20"}},
        {{"STRIDE", "--set", "degree=-1"}, {"degree = '-1'", "an integer from 2 to 20"}},
        {{"BFMT", "--set", "radius_multiplier=0.5"}, {"radius_multiplier = '0.5'", "[1, 50]"}},
        {{"SST", "--set", "range=-1"}, {"range = '-1'", "[0.1, 100]"}},
        {{"FMT", "--set", "num_samples=100000000"}, {"num_samples", "an integer from 10 to 10000"}},
        {{"FMT", "--set", "num_samples=-1"}, {"num_samples = '-1'", "an integer from 10 to 10000"}},
        {{"KPIECE1", "--set", "min_valid_path_fraction=0"}, {"min_valid_path_fraction", "[2.22044604925031e-16, 1]"}},
        {{"BKPIECE1", "--set", "failed_expansion_score_factor=-1"}, {"failed_expansion_score_factor", "[2.22044604925031e-16, 1]"}},
        {{"BITstar", "--set", "samples_per_batch=-1"}, {"samples_per_batch = '-1'", "an integer from 1 to 10000"}},
        {{"RRT", "--set", "intermediate_states=banana"}, {"intermediate_states = 'banana'", "0, 1, true or false"}},
        {{"RRTstar", "--set", "use_k_nearest=2"}, {"use_k_nearest = '2'", "0, 1, true or false"}},
        {{"RRT", "--time", "9e9"}, {"--time", "a year at most"}},
        {{"PRM", "--time", "1e10"}, {"--time", "a year at most"}},
        {{"RRT", "--set", "range=abc", "--set", "range=1"}, {"--set range is given twice", "range=abc", "range=1"}},
    };
    for (const auto &[args, parts] : cases)
    {
        std::vector<std::string> command{"plan", planar, "--planner"};
        command.insert(command.end(), args.begin(), args.end());
        const auto r = runCrplan(command);
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_EQ(r.out, "") << r.describe();
        for (const auto &part : parts)
            EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' missing: " << r.describe();
    }
}

TEST(CliPlan, ACollidingStartIsRejectedNamingIt)
{
    crplan::test::TempDir dir;
    const std::string scene =
        dir.write("colliding.yaml", "robot: " + crplan::bundledFile("robots/octarm6.yaml") +
                                        "\nobstacles:\n  - {type: sphere, center: [0, 0, 50], radius: 3}\n"
                                        "start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}\n"
                                        "goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]]}\n");
    const auto r = runCrplan({"plan", scene, "--planner", "RRT"});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("colliding.yaml"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("start"), std::string::npos) << r.err;
}

TEST(CliPlan, PlannersListsEveryPlannerWithItsParameters)
{
    const auto r = runCrplan({"planners", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const auto list = nlohmann::json::parse(r.out)["planners"];
    std::set<std::string> names;
    for (const auto &p : list)
        names.insert(p["name"].get<std::string>());
    for (const char *required :
         {"greedy_potential", "best_first_potential", "RRT", "RRTConnect", "RRTstar", "InformedRRTstar", "BiTRRT",
          "TRRT", "PRM", "LazyPRM", "KPIECE1", "BKPIECE1", "LBKPIECE1", "EST", "SBL", "BITstar"})
        EXPECT_TRUE(names.count(required)) << required;
    for (const auto &p : list)
    {
        EXPECT_TRUE(p["allowed"].is_object()) << p["name"]; // what each parameter accepts
        EXPECT_EQ(p["allowed"].size(), p["parameters"].size()) << p["name"];
    }
    for (const auto &p : list)
        if (p["name"] == "STRIDE")
            EXPECT_EQ(p["allowed"]["degree"], "an integer from 2 to 20");
    for (const auto &p : list)
        if (p["name"] == "greedy_potential")
            for (const char *param : {"alpha", "beta", "lambda", "step", "neighbourhood", "attractive", "obstacle", "k",
                                      "max_iterations", "thesis_compat"})
                EXPECT_TRUE(p["parameters"].contains(param)) << param;
}

// --objective (the objectives themselves: tests/unit/base/test_path_objectives.cpp).
namespace crplan
{
    TEST(CliPlan, PlanRejectsAnUnknownObjectiveNamingIt)
    {
        const auto r = test::runCrplan({"plan", bundledFile("octarm6_pipe.yaml"), "--planner", "RRTConnect",
                                        "--objective", "shortest", "--time", "0.1"});
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_NE(r.err.find("unknown objective 'shortest'"), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
} // namespace crplan

TEST(CliPlan, PathFileReReadsToTheStatesThatWereChecked)
{
    // Each state's xyz was computed from the in-memory shape: forward kinematics of the re-read skp
    // gives it to the last bit only if skp re-read exactly. The re-read path re-validates.
    crplan::test::TempDir dir;
    const std::string out = dir.file("path.json");
    ASSERT_EQ(runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "3", "--out", out}).exitCode, 0);
    const crplan::Scene scene = crplan::loadScene(pipeScene);
    const std::vector<crplan::Shape> path = crplan::readPathFile(scene.robot, out);
    const auto file = nlohmann::json::parse(readFile(out));
    ASSERT_EQ(path.size(), file["states"].size());
    for (std::size_t k = 0; k < path.size(); ++k)
    {
        const crplan::Points xyz = crplan::forwardKinematics(scene.robot, path[k]);
        for (std::size_t i = 0; i < xyz.size(); ++i)
            for (int c = 0; c < 3; ++c)
            {
                const double written = file["states"][k]["xyz"][i][std::size_t(c)].get<double>();
                ASSERT_EQ(std::memcmp(&written, &xyz[i][c], sizeof written), 0) << "states[" << k << "].xyz[" << i << "]";
            }
    }
    const auto context = std::make_shared<const crplan::PlanningContext>(scene);
    EXPECT_EQ(crplan::revalidate(*context, path), "");
}

TEST(CliPlan, DistanceFieldsAreBuiltBeforeTheTimeLimitSoTheCacheChangesNothing)
{
    // An octomap whose distance field takes seconds to build (a 50 cm box in 0.5 cm voxels), a
    // greedy walk capped at 6 iterations (milliseconds), a 1 s limit. The field is built in the
    // planner's set-up, before the leg's timer: with an empty cache and with the cache it filled,
    // the leg keeps its time, the exit status and the path file are the same. (When the build ran
    // inside the leg, the empty cache left the walk no time: a shorter, different path.)
    crplan::test::TempDir dir;
    const std::string box = dir.write("box.yaml", "robot: " + crplan::bundledFile("robots/octarm6.yaml") +
                                                      "\nmotion: planar_yz\n"
                                                      "obstacles: [{type: box, center: [0, -60, 60], size: [50, 50, 50]}]\n"
                                                      "start: {skp: [[30, 0, 0], [30, 0, 0], [35, 0, 0]]}\n"
                                                      "goal: {skp: [[31, 0.005, 1.5708], [31, 0.005, 1.5708], "
                                                      "[36, 0.005, 1.5708]]}\n");
    const std::string map = dir.file("box.bt");
    ASSERT_EQ(runCrplan({"voxelize", box, "--resolution", "0.5", "-o", map}).exitCode, 0);
    const std::string scene = dir.write("map.yaml", "robot: " + crplan::bundledFile("robots/octarm6.yaml") +
                                                        "\nmotion: planar_yz\n"
                                                        "obstacles: [{type: octomap, file: " + map + "}]\n"
                                                        "start: {skp: [[30, 0, 0], [30, 0, 0], [35, 0, 0]]}\n"
                                                        "goal: {skp: [[31, 0.005, 1.5708], [31, 0.005, 1.5708], "
                                                        "[36, 0.005, 1.5708]]}\n");
    const ScopedVariable cache("CRPLAN_CACHE_DIR", dir.file("cache"));
    const auto plan = [&](const std::string &out)
    {
        return runCrplan({"plan", scene, "--planner", "greedy_potential", "--time", "1", "--seed", "1", "--set",
                          "max_iterations=6", "--json", "--out", out});
    };
    const auto cold = plan(dir.file("cold.json"));
    ASSERT_TRUE(std::filesystem::exists(dir.file("cache"))) << cold.describe();
    const auto warm = plan(dir.file("warm.json"));
    EXPECT_EQ(cold.exitCode, warm.exitCode) << cold.describe() << warm.describe();
    ASSERT_TRUE(cold.exitCode == 0 || cold.exitCode == 3) << cold.describe();
    EXPECT_EQ(readFile(dir.file("cold.json")), readFile(dir.file("warm.json")));
    const auto coldSummary = nlohmann::json::parse(cold.out), warmSummary = nlohmann::json::parse(warm.out);
    // Built with the planning context, before the planner's set-up and any leg's timer.
    EXPECT_FALSE(coldSummary["fields_from_cache"].get<bool>()) << coldSummary;
    EXPECT_TRUE(warmSummary["fields_from_cache"].get<bool>()) << warmSummary;
    EXPECT_GT(coldSummary["fields_s"].get<double>(), 0.0) << coldSummary;
    for (const auto *summary : {&coldSummary, &warmSummary})
    {
        EXPECT_EQ((*summary)["legs"][0]["stop"], "iteration cap") << *summary;
        EXPECT_LT((*summary)["legs"][0]["time_s"].get<double>(), 1.0) << *summary;
    }
}
