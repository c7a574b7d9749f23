// `crplan benchmark`, run as a subprocess: the log and the comparison chart it writes, and bad
// configurations and shards rejected with nothing written.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

using namespace crplan;
using crplan::test::TempDir;

namespace
{
    const std::string pipeScene = bundledFile("octarm6_pipe.yaml");
} // namespace

// The database step is covered by tests/unit/experiment/test_benchmark.cpp; here the CLI runs without
// ompl_benchmark_statistics on PATH (its matplotlib import and plots take seconds), which must still
// succeed and say so.
TEST(CliBenchmark, WritesTheLogWithoutTheToolAndRejectsBadInput)
{
    const TempDir dir;
    const std::string config = dir.write("cheap.yaml", "name: cli\nscene: " + pipeScene +
                                                           "\nplanners: [{planner: RRTConnect}]\n"
                                                           "runs: 1\ntime_limit: 0.2\n");
    const auto ok = test::runCommand({"env", "PATH=" + dir.file("nothing"), CRPLAN_CLI, "benchmark", config,
                                      "--out", dir.file("out")});
    ASSERT_EQ(ok.exitCode, 0) << ok.describe();
    std::vector<std::string> written;
    for (const auto &entry : std::filesystem::directory_iterator(dir.file("out")))
        written.push_back(entry.path().filename().string());
    std::sort(written.begin(), written.end());
    EXPECT_EQ(written, (std::vector<std::string>{"cli.log", "cli.png"})); // the log and the comparison chart
    EXPECT_NE(ok.err.find("[1/1] RRTConnect run 0"), std::string::npos) << ok.err; // progress on stderr
    EXPECT_NE(ok.err.find("ompl_benchmark_statistics is not on PATH"), std::string::npos) << ok.err;
    EXPECT_NE(ok.out.find("RRTConnect: "), std::string::npos) << ok.out;
    EXPECT_NE(ok.out.find("/1 solved"), std::string::npos) << ok.out;

    const std::string bad = dir.write("bad.yaml", "name: bad\nscene: " + pipeScene + "\nplanners: [{planner: RRT}]\nruns: -2\n");
    const auto rejected = test::runCrplan({"benchmark", bad, "--out", dir.file("bad")});
    EXPECT_EQ(rejected.exitCode, 2) << rejected.describe();
    EXPECT_NE(rejected.err.find("bad.yaml: runs"), std::string::npos) << rejected.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad")));

    const auto badShard = test::runCrplan({"benchmark", config, "--out", dir.file("shard"), "--shard", "2/1"});
    EXPECT_EQ(badShard.exitCode, 2) << badShard.describe();
    EXPECT_FALSE(std::filesystem::exists(dir.file("shard")));
}
