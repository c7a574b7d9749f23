// `crplan benchmark`, run as a subprocess: the log, journal and comparison chart it writes, bad
// configurations and shards rejected with nothing written, and a benchmark killed mid-way resumed to
// the runs of an uninterrupted one.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace crplan;
using crplan::test::TempDir;

namespace
{
    const std::string pipeScene = bundledFile("octarm6_pipe.yaml");

    using LogRuns = std::vector<std::vector<std::map<std::string, std::string>>>; // planner → run → property

    /// The per-run properties of every planner in an OMPL benchmark log, read as its format lays them
    /// out ("N properties for each run", the names, "M runs", M rows of "value; ").
    LogRuns readLogRuns(const std::string &log)
    {
        LogRuns planners;
        std::istringstream in(log);
        for (std::string line; std::getline(in, line);)
        {
            const bool runProperties = line.find(" properties for each run") != std::string::npos &&
                                       line.find(" progress properties") == std::string::npos;
            if (!runProperties)
                continue;
            std::vector<std::string> names(std::stoul(line));
            for (std::string &name : names)
                std::getline(in, name);
            std::getline(in, line);
            auto &runs = planners.emplace_back(std::stoul(line));
            for (auto &run : runs)
            {
                std::getline(in, line);
                for (std::size_t k = 0, begin = 0; k < names.size(); ++k)
                {
                    const std::size_t end = line.find("; ", begin);
                    run[names[k]] = line.substr(begin, end - begin);
                    begin = end + 2;
                }
            }
        }
        return planners;
    }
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
    // the journal of the runs, the log, the comparison chart and its page
    EXPECT_EQ(written, (std::vector<std::string>{"cli.html", "cli.journal", "cli.log", "cli.png"}));
    EXPECT_NE(ok.err.find("[1/1] RRTConnect run 0: solved in "), std::string::npos) << ok.err; // progress
    EXPECT_NE(ok.err.find(" · 0 crashed so far · ETA 0s"), std::string::npos) << ok.err;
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

    // Planners are checked when they are made, after the file is read: still before --out exists.
    const std::string unknown = dir.write("unknown.yaml", "name: u\nscene: " + pipeScene + "\nplanners: [{planner: RTT}]\n");
    const auto rejectedPlanner = test::runCrplan({"benchmark", unknown, "--out", dir.file("unknown")});
    EXPECT_EQ(rejectedPlanner.exitCode, 2) << rejectedPlanner.describe();
    EXPECT_NE(rejectedPlanner.err.find("unknown.yaml: planners[0]"), std::string::npos) << rejectedPlanner.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("unknown")));
}

// SIGKILL of the whole benchmark (as a node that dies) mid-way, then --resume: the runs already in
// the journal are not repeated and the log has the runs an uninterrupted benchmark has.
TEST(CliBenchmark, AKilledBenchmarkResumesToTheRunsOfAnUninterruptedOne)
{
    const TempDir dir;
    const std::string config = dir.write("k.yaml", "name: k\nscene: " + pipeScene +
                                                       "\nplanners: [{planner: RRTConnect}, {planner: greedy_potential, "
                                                       "parameters: {max_iterations: 3}}]\nruns: 4\ntime_limit: 0.2\n");
    const std::string killed = dir.file("killed"), journal = killed + "/k.journal";
    // Started in the background; killed once the header and three runs are in the journal.
    const auto kill = test::runCommand(
        {"sh", "-c",
         "\"$0\" benchmark \"$1\" --out \"$2\" 2>/dev/null & pid=$!\n"
         "while [ \"$(cat \"$3\" 2>/dev/null | wc -l)\" -lt 4 ]; do sleep 0.01; done\n"
         "kill -KILL $pid; wait $pid; echo $?",
         CRPLAN_CLI, config, killed, journal});
    ASSERT_EQ(kill.out, "137\n") << kill.describe();
    EXPECT_FALSE(std::filesystem::exists(killed + "/k.log"));

    const auto resumed = test::runCrplan({"benchmark", config, "--out", killed, "--resume"});
    ASSERT_EQ(resumed.exitCode, 0) << resumed.describe();
    EXPECT_NE(resumed.err.find("resuming the runs recorded in"), std::string::npos) << resumed.err;
    EXPECT_EQ(resumed.err.find("[1/8]"), std::string::npos) << resumed.err; // finished runs are not repeated
    EXPECT_NE(resumed.err.find("[8/8]"), std::string::npos) << resumed.err;

    const auto whole = test::runCrplan({"benchmark", config, "--out", dir.file("whole")});
    ASSERT_EQ(whole.exitCode, 0) << whole.describe();
    const LogRuns a = readLogRuns(test::readFile(killed + "/k.log"));
    const LogRuns b = readLogRuns(test::readFile(dir.file("whole/k.log")));
    ASSERT_EQ(a.size(), 2u);
    ASSERT_EQ(b.size(), 2u);
    for (std::size_t p = 0; p < a.size(); ++p)
    {
        ASSERT_EQ(a[p].size(), 4u);
        ASSERT_EQ(b[p].size(), 4u);
        for (std::size_t r = 0; r < a[p].size(); ++r)
            for (const char *key : {"solved BOOLEAN", "status ENUM", "solution length REAL", "collision checks INTEGER"})
                EXPECT_EQ(a[p][r].at(key), b[p][r].at(key)) << "planner " << p << " run " << r << " " << key;
    }

    // Without --resume an existing journal is refused, and left alone.
    const std::string before = test::readFile(journal);
    const auto again = test::runCrplan({"benchmark", config, "--out", killed});
    EXPECT_EQ(again.exitCode, 2) << again.describe();
    EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
    EXPECT_EQ(test::readFile(journal), before);
}

// Issue #26, rows 12 and 14: a journal line repeated, or one with a field OMPL's log cannot carry,
// is refused by --resume and --merge naming the file and line, instead of a log of runs that never ran.
TEST(CliBenchmark, ARepeatedOrMalformedJournalLineIsRefusedNamingIt)
{
    const TempDir dir;
    const std::string config = dir.write("j.yaml", "name: j\nscene: " + pipeScene +
                                                       "\nplanners: [{planner: RRTConnect}]\nruns: 2\ntime_limit: 0.2\n");
    const std::string out = dir.file("out"), journal = out + "/j.journal";
    const auto first = test::runCommand({"env", "PATH=" + dir.file("nothing"), CRPLAN_CLI, "benchmark", config, "--shard",
                                         "1/1", "--out", out});
    ASSERT_EQ(first.exitCode, 0) << first.describe();
    const std::string text = test::readFile(journal);
    const std::string header = text.substr(0, text.find('\n') + 1);
    const std::string run0 = text.substr(header.size(), text.find('\n', header.size()) + 1 - header.size());

    dir.write("out/j.journal", header + run0 + run0); // run 0 twice, run 1 missing
    const auto twice = test::runCrplan({"benchmark", config, "--out", out, "--resume"});
    EXPECT_EQ(twice.exitCode, 2) << twice.describe();
    EXPECT_NE(twice.err.find(journal + ":3: run 0 of \"RRTConnect\" again (first on line 2)"), std::string::npos)
        << twice.err;

    std::string semicolon = run0;
    semicolon.replace(semicolon.find("\"time REAL\":\"") + 13, 0, "1; ");
    dir.write("out/j.journal", header + semicolon);
    const auto broken = test::runCrplan({"benchmark", config, "--out", out, "--resume"});
    EXPECT_EQ(broken.exitCode, 2) << broken.describe();
    EXPECT_NE(broken.err.find(journal + ":2: properties[\"time REAL\"]"), std::string::npos) << broken.err;
    EXPECT_EQ(broken.err.find("internal error"), std::string::npos) << broken.err;
}
