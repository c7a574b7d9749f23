// `crplan … --slurm` without a cluster: the generated job scripts (run through bash with a stand-in
// for crplan, so that the quoting is proven, not just looked at), the journal progress count, and
// the errors for a missing or refusing sbatch. tests/slurm/ runs the jobs on a real cluster.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "JournalProgress.hpp"
#include "SlurmJobs.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/experiment/RunRecord.hpp"
#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <sys/stat.h>

using namespace crplan;
using crplan::test::TempDir;

namespace
{
    /// Work whose "crplan" is printf, so that running a script prints the words it passes.
    cli::SlurmWork printingWork(const std::string &dir)
    {
        cli::SlurmWork work;
        work.name = "demo";
        work.dir = dir;
        work.command = {"/usr/bin/printf", "[%s]", "it's", "a b", "$HOME", "--out", dir};
        return work;
    }

    cli::SlurmOptions threeShards(std::vector<std::string> sbatchArgs = {})
    {
        cli::SlurmOptions options;
        options.slurm = true;
        options.shards = 3;
        options.sbatchArgs = std::move(sbatchArgs);
        return options;
    }

    /// Runs `script` with bash, with `environment` ("NAME=value" words) added.
    test::CliResult runScript(const TempDir &dir, const std::string &script,
                              const std::vector<std::string> &environment)
    {
        std::vector<std::string> argv{"env"};
        argv.insert(argv.end(), environment.begin(), environment.end());
        argv.insert(argv.end(), {"bash", dir.write("job.sbatch", script)});
        return test::runCommand(argv);
    }

    std::string cheapConfig(const TempDir &dir)
    {
        return dir.write("cheap.yaml", "name: cheap\nscene: " + bundledFile("octarm6_pipe.yaml") +
                                           "\nplanners: [{planner: RRTConnect}]\nruns: 2\ntime_limit: 0.1\n");
    }

    /// An executable `name` in dir/bin that prints `stderr` there and exits with `status`.
    std::string fakeTool(const TempDir &dir, const std::string &name, const std::string &stderrText, int status)
    {
        std::filesystem::create_directories(dir.file("bin"));
        const std::string path =
            dir.write("bin/" + name, "#!/bin/sh\necho '" + stderrText + "' >&2\nexit " + std::to_string(status) + "\n");
        ::chmod(path.c_str(), 0755);
        return dir.file("bin");
    }
} // namespace

TEST(CliSlurmScripts, TaskKRunsTheCommandWordForWordWithShardKOfN)
{
    const TempDir dir;
    cli::SlurmWork work = printingWork(dir.path().string());
    work.shardOptions = {"--resume", "x y"};
    const cli::SlurmScripts scripts = cli::slurmScripts(work, threeShards());
    const auto r = runScript(dir, scripts.shards, {"SLURM_ARRAY_TASK_ID=2"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(r.out, "[it's][a b][$HOME][--out][" + dir.path().string() + "][--shard][2/3][--resume][x y]");
    const auto merge = runScript(dir, scripts.merge, {});
    EXPECT_EQ(merge.out.find("--resume"), std::string::npos) << merge.out; // the merge runs nothing
}

TEST(CliSlurmScripts, TheMergeRunsTheCommandWithMergeN)
{
    const TempDir dir;
    const cli::SlurmScripts scripts = cli::slurmScripts(printingWork(dir.path().string()), threeShards());
    const auto r = runScript(dir, scripts.merge, {});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(r.out, "[it's][a b][$HOME][--out][" + dir.path().string() + "][--merge][3]");
}

TEST(CliSlurmScripts, TheShardScriptOutsideAJobArrayFailsSayingHowToSubmitIt)
{
    const TempDir dir;
    const cli::SlurmScripts scripts = cli::slurmScripts(printingWork(dir.path().string()), threeShards());
    const auto r = runScript(dir, scripts.shards, {"-u", "SLURM_ARRAY_TASK_ID"});
    EXPECT_NE(r.exitCode, 0) << r.describe();
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("sbatch --array=1-3"), std::string::npos) << r.err;
}

TEST(CliSlurmScripts, DirectivesNameTheJobsAndOutputsAndEndWithTheUsersOptions)
{
    const cli::SlurmScripts scripts =
        cli::slurmScripts(printingWork("/data/out"), threeShards({"--partition=short", "--time=00:10:00"}));
    const std::string shardLines = "#SBATCH --job-name=crplan-demo\n"
                                   "#SBATCH --output=/data/out/slurm/shard-%a.out\n"
                                   "#SBATCH --error=/data/out/slurm/shard-%a.err\n"
                                   "#SBATCH --partition=short\n"
                                   "#SBATCH --time=00:10:00\n"
                                   "set -eu\n"; // sbatch reads directives up to the first command only
    EXPECT_NE(scripts.shards.find(shardLines), std::string::npos) << scripts.shards;
    const std::string mergeLines = "#SBATCH --job-name=crplan-demo-merge\n"
                                   "#SBATCH --output=/data/out/slurm/merge.out\n"
                                   "#SBATCH --error=/data/out/slurm/merge.err\n"
                                   "#SBATCH --partition=short\n"
                                   "#SBATCH --time=00:10:00\n"
                                   "set -eu\n";
    EXPECT_NE(scripts.merge.find(mergeLines), std::string::npos) << scripts.merge;
    EXPECT_EQ(cli::shardErrors("/data/out", 2), "/data/out/slurm/shard-2.err");
}

TEST(CliSlurmScripts, SbatchArgumentsThatNoDirectiveCanHoldAreRejected)
{
    const cli::SlurmWork work = printingWork("/data/out");
    EXPECT_THROW(cli::slurmScripts(work, threeShards({"partition=short"})), InputError);
    EXPECT_THROW(cli::slurmScripts(work, threeShards({"--comment=two words"})), InputError);
    EXPECT_THROW(cli::slurmScripts(printingWork("/data/my out"), threeShards()), InputError);
    cli::SlurmOptions none = threeShards();
    none.shards = 0;
    EXPECT_THROW(cli::slurmScripts(work, none), InputError);
}

TEST(CliSlurmProgress, CountsCompleteRunLinesAndTheCrashedOnes)
{
    const TempDir dir;
    EXPECT_EQ(cli::journalProgress(dir.file("none.journal")).done, 0u);
    std::string journal = "{\"crplan_run_journal\": 1, \"identity\": \"cheap\"}\n";
    for (const char *status : {"6", "7", "4"})
    {
        RunRecord record;
        record.planner = "RRT";
        record.properties = {{"status ENUM", status}, {"time REAL", "0.5"}, {"solved BOOLEAN", "0"}}; // as every run has
        journal += toJsonLine(record) + "\n";
    }
    journal += toJsonLine(RunRecord{}).substr(0, 20); // a line still being written
    const cli::ShardProgress p = cli::journalProgress(dir.write("cheap.shard1-of-2.journal", journal));
    EXPECT_EQ(p.done, 3u);
    EXPECT_EQ(p.crashes, 1u);
}

TEST(CliSlurm, MissingSbatchIsAnInputErrorAndSubmitsNothing)
{
    const TempDir dir;
    const auto r = test::runCommand({"env", "PATH=" + dir.file("nothing"), CRPLAN_CLI, "benchmark", cheapConfig(dir),
                                     "--out", dir.file("out"), "--slurm", "--shards", "2"});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("sbatch is not on PATH"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out/slurm")));
}

TEST(CliSlurm, ARefusedSubmissionQuotesSbatch)
{
    const TempDir dir;
    const std::string bin = fakeTool(dir, "sbatch", "sbatch: error: invalid partition specified: nowhere", 1);
    const auto r = test::runCommand({"env", "PATH=" + bin, CRPLAN_CLI, "benchmark", cheapConfig(dir), "--out",
                                     dir.file("out"), "--slurm", "--shards", "2", "--sbatch-arg=--partition=nowhere"});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("sbatch refused the shards job (exit status 1): sbatch: error: invalid partition"),
              std::string::npos)
        << r.err;
    // The scripts stay for inspection.
    EXPECT_NE(test::readFile(dir.file("out/slurm/shards.sbatch")).find("#SBATCH --partition=nowhere\n"),
              std::string::npos);
}

TEST(CliSlurm, MoreShardsThanRunsOrSlurmOptionsWithoutSlurmAreRejected)
{
    const TempDir dir;
    const std::string config = cheapConfig(dir);
    const auto tooMany = test::runCrplan({"benchmark", config, "--out", dir.file("a"), "--slurm", "--shards", "3"});
    EXPECT_EQ(tooMany.exitCode, 2) << tooMany.describe();
    EXPECT_NE(tooMany.err.find("--shards 3: "), std::string::npos) << tooMany.err;
    const auto sweep = test::runCrplan({"thesis-sweep", "--experiment", "planar", "--weights", "0,9", "--out",
                                        dir.file("b"), "--slurm", "--shards", "3"});
    EXPECT_EQ(sweep.exitCode, 2) << sweep.describe();
    EXPECT_NE(sweep.err.find("--shards 3: the sweep has only 2 weight vector(s)"), std::string::npos) << sweep.err;
    const auto noSlurm = test::runCrplan({"benchmark", config, "--out", dir.file("c"), "--shards", "2"});
    EXPECT_EQ(noSlurm.exitCode, 2) << noSlurm.describe();
    EXPECT_FALSE(std::filesystem::exists(dir.file("a")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("c")));
}
