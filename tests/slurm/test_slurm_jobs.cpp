// `crplan benchmark --slurm` and `crplan thesis-sweep --slurm` on a real single-node Slurm cluster (the CTest
// fixture slurm-cluster.sh starts it, SLURM_CONF names it): the job array's shards and the merge job give
// what a local run gives, and the follower reports progress and the job ids.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace crplan;
using crplan::test::readFile;
using crplan::test::runCrplan;
using crplan::test::TempDir;

namespace
{
    /// Three planners × 3 runs on the planar pipe, start → goal: RRTConnect and two deterministic ones, greedy
    /// stopped after 3 iterations (not solved) and best-first (solved in about a second, well within a time
    /// limit that keeps their outcome independent of the machine's load; ten times longer under the sanitizers).
    std::string tinyConfig(const TempDir &dir)
    {
        const std::string timeLimit = std::getenv("CRPLAN_SANITIZED") != nullptr ? "50" : "5";
        return dir.write("tiny.yaml", "name: tiny\nscene: " + bundledFile("octarm6_pipe_planar.yaml") +
                                          "\nplanners:\n"
                                          "  - {planner: RRTConnect}\n"
                                          "  - {planner: greedy_potential, label: greedy3, "
                                          "parameters: {max_iterations: 3}}\n"
                                          "  - {planner: best_first_potential, label: best_first}\n"
                                          "runs: 3\ntime_limit: " +
                                          timeLimit + "\nseed: 3\n");
    }

    /// What `script` prints, run by python3 with `c` a sqlite3 connection to the database `db`.
    std::string queried(const std::string &db, const std::string &script)
    {
        const auto r = test::runCommand({"python3", "-c", "import sqlite3, sys\nc = sqlite3.connect(sys.argv[1])\n" + script, db});
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        return r.out;
    }

    /// Per planner (by name), its runs' solved flags in run order ("1001"), read from a Planner Arena
    /// database.
    std::string solvedFlags(const std::string &db)
    {
        return queried(db, "for name, in c.execute('SELECT name FROM plannerConfigs ORDER BY name').fetchall():\n"
                           "    flags = c.execute('SELECT r.solved FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id '\n"
                           "                      'WHERE p.name = ? ORDER BY r.id', (name,)).fetchall()\n"
                           "    print(name, ''.join(str(f) for f, in flags))\n");
    }

    /// "name flags" lines, keeping the flags of the planners in `deterministic` and only the run count of the others.
    std::string comparable(const std::string &flags, const std::vector<std::string> &deterministic)
    {
        std::istringstream lines(flags);
        std::ostringstream kept;
        std::string name, runs;
        while (lines >> name >> runs)
        {
            const bool exact = std::find(deterministic.begin(), deterministic.end(), name) != deterministic.end();
            kept << name << " " << (exact ? runs : std::to_string(runs.size()) + " runs") << "\n";
        }
        return kept.str();
    }

    /// Waits until the job `id` has left the queue (squeue prints nothing for it then), at most 5 minutes.
    void waitForJob(const std::string &id)
    {
        for (int second = 0; second < 300 && !test::runCommand({"squeue", "-h", "-j", id}).out.empty(); ++second)
            test::runCommand({"sleep", "1"});
    }

    /// sbatch's job id for `arguments`.
    std::string submit(const std::vector<std::string> &arguments)
    {
        std::vector<std::string> argv{"sbatch", "--parsable"};
        argv.insert(argv.end(), arguments.begin(), arguments.end());
        const auto r = test::runCommand(argv);
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        return r.out.substr(0, r.out.find_first_of(";\n"));
    }

    /// runs.csv without its last column (the run time, which alone may differ between runs).
    std::string withoutTimes(const std::string &csv)
    {
        std::istringstream lines(csv);
        std::ostringstream kept;
        for (std::string line; std::getline(lines, line);)
            kept << line.substr(0, line.rfind(',')) << "\n";
        return kept.str();
    }

    nlohmann::json withoutTime(nlohmann::json summary)
    {
        summary.erase("time_s");
        return summary;
    }
} // namespace

TEST(SlurmBenchmark, TwoShardsGiveTheRunsOfALocalRun)
{
    ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run through ctest, whose fixture starts the cluster";
    const TempDir dir;
    const std::string config = tinyConfig(dir);
    const auto local = runCrplan({"benchmark", config, "--out", dir.file("local")});
    ASSERT_EQ(local.exitCode, 0) << local.describe();
    const auto slurm = runCrplan({"benchmark", config, "--out", dir.file("slurm"), "--slurm", "--shards", "2"});

    // Progress from the shards' journals, and the scripts left for inspection.
    EXPECT_NE(slurm.err.find("[Slurm] submitted the shards as job array "), std::string::npos) << slurm.err;
    EXPECT_NE(slurm.err.find("runs done, "), std::string::npos) << slurm.err;
    EXPECT_TRUE(std::filesystem::exists(dir.file("slurm/slurm/shards.sbatch")));
    EXPECT_TRUE(std::filesystem::exists(dir.file("slurm/slurm/merge.sbatch")));

    const std::vector<std::string> deterministic{"geometric_best_first", "geometric_greedy3"};
    const std::string expected = comparable(solvedFlags(dir.file("local/tiny.db")), deterministic);
    EXPECT_EQ(expected, "geometric_RRTConnect 3 runs\ngeometric_best_first 111\ngeometric_greedy3 000\n");
    for (unsigned k = 1; k <= 2; ++k)
        EXPECT_TRUE(std::filesystem::exists(dir.file("slurm/tiny.shard" + std::to_string(k) + "-of-2.log"))) << k;

    // The merge job wrote what a local run writes, with the same runs.
    ASSERT_EQ(slurm.exitCode, 0) << slurm.describe();
    for (const char *file : {"tiny.log", "tiny.db", "tiny.png"})
        EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("slurm/") + file))) << file;
    EXPECT_EQ(comparable(solvedFlags(dir.file("slurm/tiny.db")), deterministic), expected);
    EXPECT_NE(slurm.out.find("wrote " + dir.file("slurm/tiny.log")), std::string::npos) << slurm.out;
    EXPECT_NE(slurm.out.find("best_first: 3/3 solved"), std::string::npos) << slurm.out;
}

TEST(SlurmBenchmark, AProblemSetShardsByProblemAndKeepsEachRunsProblemAndFamily)
{
    ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run through ctest, whose fixture starts the cluster";
    const TempDir dir;
    // Two families of the bundled suite (benchmarks/problems/), one RRTConnect run per problem.
    const std::string config = dir.write("suite.yaml", "name: suite\nproblems: [" CRPLAN_SOURCE_DIR
                                                       "/benchmarks/problems/pipes, " CRPLAN_SOURCE_DIR
                                                       "/benchmarks/problems/opening]\nruns: 1\ntime_limit: 1\n"
                                                       "planners:\n  - {planner: RRTConnect}\n");
    const auto local = runCrplan({"benchmark", config, "--out", dir.file("local")});
    ASSERT_EQ(local.exitCode, 0) << local.describe();
    const auto slurm = runCrplan({"benchmark", config, "--out", dir.file("slurm"), "--slurm", "--shards", "3"});
    ASSERT_EQ(slurm.exitCode, 0) << slurm.describe();
    EXPECT_NE(slurm.err.find("[Slurm] submitted the shards as job array "), std::string::npos) << slurm.err;
    for (unsigned k = 1; k <= 3; ++k)
        EXPECT_TRUE(std::filesystem::exists(dir.file("slurm/suite.shard" + std::to_string(k) + "-of-3.log"))) << k;

    // Every run in order with its problem and family, as the local run has them.
    const auto problems = [](const std::string &db)
    { return queried(db, "for family, problem in c.execute('SELECT family, problem FROM runs ORDER BY id'):\n"
                         "    print(family, problem)\n"); };
    const std::string expected = problems(dir.file("local/suite.db"));
    EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 20) << expected;
    EXPECT_NE(expected.find("pipes pipes_000\n"), std::string::npos) << expected;
    EXPECT_NE(expected.find("opening opening_009\n"), std::string::npos) << expected;
    EXPECT_EQ(problems(dir.file("slurm/suite.db")), expected);
    const std::string md = readFile(dir.file("slurm/suite.families.md"));
    EXPECT_NE(md.find("## pipes (10 problems)"), std::string::npos) << md;
    EXPECT_NE(md.find("## opening (10 problems)"), std::string::npos) << md;
}

TEST(SlurmBenchmark, AFailedShardFailsTheMergeAndIsNamed)
{
    ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run through ctest, whose fixture starts the cluster";
    const TempDir dir;
    // A stale journal in the way of shard 2 (a shard never overwrites one): shard 2 fails at once.
    std::filesystem::create_directories(dir.file("out"));
    dir.write("out/tiny.shard2-of-2.journal", "left over\n");
    const auto r = runCrplan({"benchmark", tinyConfig(dir), "--out", dir.file("out"), "--slurm", "--shards", "2"});
    EXPECT_EQ(r.exitCode, 1) << r.describe();
    EXPECT_NE(r.err.find("ended FAILED"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("shard 2 of 2 (job "), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("shard 1 of 2 (job "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("see " + dir.file("out/slurm/shard-2.err")), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("tiny.shard2-of-2.journal"), std::string::npos) << r.err; // the merge's own message
    EXPECT_FALSE(std::filesystem::exists(dir.file("out/tiny.log")));

    // Out of the way, the shard resubmitted by hand and then the merge (benchmarks/README.md) finish the job.
    std::filesystem::remove(dir.file("out/tiny.shard2-of-2.journal"));
    const std::string shard = submit({"--array=2", dir.file("out/slurm/shards.sbatch")});
    const std::string merge = submit({"--dependency=afterany:" + shard, dir.file("out/slurm/merge.sbatch")});
    waitForJob(merge);
    EXPECT_NE(readFile(dir.file("out/slurm/merge.out")).find("best_first: 3/3 solved"), std::string::npos)
        << readFile(dir.file("out/slurm/merge.err"));
    EXPECT_TRUE(std::filesystem::exists(dir.file("out/tiny.log")));
}

TEST(SlurmThesisSweep, TwoShardsGiveTheFilesOfALocalSweep)
{
    ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run through ctest, whose fixture starts the cluster";
    const TempDir dir;
    // Cheap planar weights (tests/cli/test_cli_thesis_sweep.cpp): two reach the goal, 55 does not.
    const std::vector<std::string> sweep{
        "thesis-sweep", "--experiment", "planar", "--thesis-compat", "--weights", "55,0,9", "--threads", "1", "--out"};
    auto localArgs = sweep, slurmArgs = sweep;
    localArgs.push_back(dir.file("local"));
    slurmArgs.insert(slurmArgs.end(), {dir.file("slurm"), "--slurm", "--shards", "2"});
    const auto local = runCrplan(localArgs);
    ASSERT_EQ(local.exitCode, 0) << local.describe();
    const auto slurm = runCrplan(slurmArgs);
    ASSERT_EQ(slurm.exitCode, 0) << slurm.describe();

    EXPECT_NE(slurm.err.find("[Slurm] 3/3 runs done, 0 crashed"), std::string::npos) << slurm.err;
    EXPECT_EQ(withoutTimes(readFile(dir.file("slurm/runs.csv"))), withoutTimes(readFile(dir.file("local/runs.csv"))));
    EXPECT_EQ(withoutTime(nlohmann::json::parse(readFile(dir.file("slurm/summary.json")))),
              withoutTime(nlohmann::json::parse(readFile(dir.file("local/summary.json")))));
    EXPECT_EQ(readFile(dir.file("slurm/weights.png")), readFile(dir.file("local/weights.png")));
    // Shard 1 had weights 0 and 9, shard 2 weight 55 (contiguous slices of the ascending indices).
    EXPECT_EQ(nlohmann::json::parse(readFile(dir.file("slurm/shard2-of-2/summary.json")))["runs_count"], 1);
}

TEST(SlurmThesisSweep, DetachedSubmissionPrintsTheJobIdsAndTheJobsStillMerge)
{
    ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run through ctest, whose fixture starts the cluster";
    const TempDir dir;
    const auto r = runCrplan({"thesis-sweep", "--experiment", "planar", "--thesis-compat", "--weights", "0",
                              "--threads", "1", "--out", dir.file("out"), "--slurm", "--shards", "1", "--detach"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    std::istringstream ids(r.out);
    std::string shards, shardsWord, merge, mergeWord, job;
    ids >> shardsWord >> job >> shards >> mergeWord >> job >> merge;
    ASSERT_EQ(shardsWord + mergeWord, "shardsmerge") << r.out;
    waitForJob(merge);
    EXPECT_EQ(nlohmann::json::parse(readFile(dir.file("out/summary.json")))["runs_count"], 1);
}
