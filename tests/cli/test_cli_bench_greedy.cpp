// `crplan perf --kind greedy-step`, run as a subprocess: its JSON and its clean failures.
#include "CliRunner.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <thread>

namespace crplan
{
    namespace
    {
        using nlohmann::json;

        json benchJson(std::vector<std::string> arguments)
        {
            arguments.insert(arguments.begin(), {"perf", "--kind", "greedy-step", "--json"});
            const test::CliResult r = test::runCrplan(arguments);
            EXPECT_EQ(r.exitCode, 0) << r.describe();
            return json::parse(r.out);
        }
    } // namespace

    TEST(CliBenchGreedy, PlanarStepsReportTheirMedian)
    {
        const json out = benchJson(
            {bundledFile("octarm6_pipe.yaml"), "--neighbourhood", "planar_yz", "--iterations", "5", "--threads", "2"});
        EXPECT_EQ(out.at("kind"), "greedy-step");
        EXPECT_EQ(out.at("neighbourhood"), "planar_yz");
        EXPECT_EQ(out.at("candidates"), 729);
        EXPECT_EQ(out.at("threads"), 2);
        EXPECT_EQ(out.at("evaluation"), "prefix-tree");
        const int iterations = out.at("iterations").get<int>();
        EXPECT_GE(iterations, 1);
        EXPECT_LE(iterations, 5);
        EXPECT_GT(out.at("median_ms").get<double>(), 0.0);
        EXPECT_GT(out.at("median_cpu_ms").get<double>(), 0.0);
    }

    TEST(CliBenchGreedy, SpatialByDefaultInASpatialScene)
    {
        const json out = benchJson({bundledFile("octarm6_pipe.yaml"), "--iterations", "1", "--per-candidate"});
        EXPECT_EQ(out.at("neighbourhood"), "full");
        EXPECT_EQ(out.at("candidates"), 19683);
        EXPECT_EQ(out.at("evaluation"), "per-candidate");
        EXPECT_EQ(out.at("iterations"), 1);
        // All cores by default, as the planner.
        EXPECT_EQ(out.at("threads"), std::max(1u, std::thread::hardware_concurrency()));
    }

    TEST(CliBenchGreedy, BadInputExitsWith2)
    {
        const std::string pipe = bundledFile("octarm6_pipe.yaml");
        const std::vector<std::vector<std::string>> bad = {
            {"perf", "--kind", "greedy-step", pipe + ".missing"},
            {"perf", "--kind", "greedy-step", pipe, "--neighbourhood", "diagonal"},
            {"perf", "--kind", "greedy-step", bundledFile("octarm6_pipe_planar.yaml"), "--neighbourhood", "full"},
            {"perf", "--kind", "greedy-step"},
        };
        for (const auto &arguments : bad)
        {
            const test::CliResult r = test::runCrplan(arguments);
            EXPECT_EQ(r.exitCode, 2) << r.describe();
            EXPECT_EQ(r.out, "") << r.describe();
            EXPECT_NE(r.err, "") << r.describe();
        }
    }
} // namespace crplan
