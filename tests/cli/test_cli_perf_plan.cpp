// `crplan perf --kind plan`, run as a subprocess (issue #27): every run reported, its phases within
// its total, and bad input named.
#include "CliRunner.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace crplan
{
    TEST(CliPerfPlan, RRTConnectOnThePipeReportsEveryRunWithItsPhases)
    {
        const test::CliResult r = test::runCrplan({"perf", "--kind", "plan", bundledFile("octarm6_pipe.yaml"),
                                                   "--planner", "RRTConnect", "--runs", "3", "--seed", "3", "--json"});
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        const nlohmann::json out = nlohmann::json::parse(r.out);
        EXPECT_EQ(out.at("kind"), "plan");
        EXPECT_EQ(out.at("planner"), "RRTConnect");
        EXPECT_EQ(out.at("runs"), 3);
        EXPECT_EQ(out.at("success_rate"), 1.0);
        EXPECT_EQ(out.at("waypoints"), false);
        ASSERT_EQ(out.at("per_run").size(), 3u);
        for (const auto &run : out.at("per_run"))
        {
            EXPECT_EQ(run.at("status"), "exact");
            EXPECT_EQ(run.at("valid"), true);
            const double total = run.at("total_ms").get<double>();
            double sum = 0.0;
            for (const auto &[phase, ms] : run.at("phases_ms").items())
            {
                EXPECT_GE(ms.get<double>(), 0.0) << phase;
                sum += ms.get<double>();
            }
            EXPECT_LE(sum, total * (1 + 1e-12)) << run.dump();
            EXPECT_EQ(run.at("checks").at("revalidation").at("motion_checks").get<int>() + 1,
                      run.at("states").get<int>());
        }
        EXPECT_LE(out.at("median_ms").get<double>(), out.at("p95_ms").get<double>());
        EXPECT_EQ(out.at("phases").size(), 8u);
    }

    TEST(CliPerfPlan, PlannerParametersAreSetAsForPlan)
    {
        // A short range (RRTConnect's default is a fifth of the space's extent) takes many more motion
        // checks in the search for the same 3 runs.
        const auto searchChecks = [](const std::vector<std::string> &set)
        {
            std::vector<std::string> arguments{"perf", "--kind", "plan", bundledFile("octarm6_pipe.yaml"), "--planner",
                                               "RRTConnect", "--runs", "3", "--seed", "1", "--json"};
            arguments.insert(arguments.end(), set.begin(), set.end());
            const test::CliResult r = test::runCrplan(arguments);
            EXPECT_EQ(r.exitCode, 0) << r.describe();
            const nlohmann::json out = nlohmann::json::parse(r.out);
            double total = 0.0;
            for (const auto &run : out.at("per_run"))
                total += run.at("checks").at("solve").at("motion_checks").get<double>();
            return total;
        };
        EXPECT_GT(searchChecks({"--set", "range=5"}), 4.0 * searchChecks({}));
    }

    TEST(CliPerfPlan, BadInputExitsWith2NamingTheOption)
    {
        const std::string pipe = bundledFile("octarm6_pipe.yaml");
        const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
            {{"perf", "--kind", "plan", pipe, "--planner", "RRTConnect", "--runs", "0"}, "--runs"},
            {{"perf", "--kind", "plan", pipe, "--planner", "RRTWarp"}, "--planner"},
            {{"perf", "--kind", "plan", pipe}, "--planner"},
            {{"perf", "--kind", "fk", "--planner", "RRTConnect"}, "--planner"},
            {{"perf", "--kind", "plan", pipe, "--planner", "RRTConnect", "--time", "0"}, "--time"},
            {{"perf", "--kind", "plan", "--planner", "RRTConnect"}, "SCENE"},
            {{"perf", "--kind", "plan", pipe, "--planner", "RRTConnect", "--set", "range"}, "--set 'range'"},
            {{"perf", "--kind", "plan", pipe, "--planner", "RRTConnect", "--set", "warp=9"}, "warp"},
            {{"perf", "--kind", "fk", "--set", "range=1"}, "--set"},
        };
        for (const auto &[arguments, option] : bad)
        {
            const test::CliResult r = test::runCrplan(arguments);
            EXPECT_EQ(r.exitCode, 2) << r.describe();
            EXPECT_EQ(r.out, "") << r.describe();
            EXPECT_NE(r.err.find(option), std::string::npos) << r.describe();
        }
    }
} // namespace crplan
