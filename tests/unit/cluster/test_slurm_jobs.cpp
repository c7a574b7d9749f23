// The Slurm job scripts (SlurmJobs.hpp) without a cluster: run through bash with a stand-in for crplan,
// so that the quoting is proven, not just looked at; their directives; the sbatch options refused.
// tests/cli has the command's errors and tests/slurm/ runs the jobs on a real cluster.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/cluster/SlurmJobs.hpp"
#include "crplan/core/Error.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace crplan;
using crplan::test::TempDir;

namespace
{
    /// Work whose "crplan" is printf, so that running a script prints the words it passes.
    SlurmWork printingWork(const std::string &dir)
    {
        SlurmWork work;
        work.name = "demo";
        work.dir = dir;
        work.command = {"/usr/bin/printf", "[%s]", "it's", "a b", "$HOME", "--out", dir};
        return work;
    }

    SlurmOptions threeShards(std::vector<std::string> sbatchArgs = {})
    {
        SlurmOptions options;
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
} // namespace

TEST(SlurmJobs, TaskKRunsTheCommandWordForWordWithShardKOfN)
{
    const TempDir dir;
    SlurmWork work = printingWork(dir.path().string());
    work.shardOptions = {"--resume", "x y"};
    const SlurmScripts scripts = slurmScripts(work, threeShards());
    const auto r = runScript(dir, scripts.shards, {"SLURM_ARRAY_TASK_ID=2"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(r.out, "[it's][a b][$HOME][--out][" + dir.path().string() + "][--shard][2/3][--resume][x y]");
    const auto merge = runScript(dir, scripts.merge, {});
    EXPECT_EQ(merge.out.find("--resume"), std::string::npos) << merge.out; // the merge runs nothing
}

TEST(SlurmJobs, TheMergeRunsTheCommandWithMergeN)
{
    const TempDir dir;
    const SlurmScripts scripts = slurmScripts(printingWork(dir.path().string()), threeShards());
    const auto r = runScript(dir, scripts.merge, {});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(r.out, "[it's][a b][$HOME][--out][" + dir.path().string() + "][--merge][3]");
}

TEST(SlurmJobs, TheShardScriptOutsideAJobArrayFailsSayingHowToSubmitIt)
{
    const TempDir dir;
    const SlurmScripts scripts = slurmScripts(printingWork(dir.path().string()), threeShards());
    const auto r = runScript(dir, scripts.shards, {"-u", "SLURM_ARRAY_TASK_ID"});
    EXPECT_NE(r.exitCode, 0) << r.describe();
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("sbatch --array=1-3"), std::string::npos) << r.err;
}

TEST(SlurmJobs, DirectivesNameTheJobsAndOutputsAndEndWithTheUsersOptions)
{
    const SlurmScripts scripts =
        slurmScripts(printingWork("/data/out"), threeShards({"--partition=short", "--time=00:10:00"}));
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
    EXPECT_EQ(shardErrors("/data/out", 2), "/data/out/slurm/shard-2.err");
}

TEST(SlurmJobs, SbatchArgumentsThatNoDirectiveCanHoldAreRejected)
{
    const SlurmWork work = printingWork("/data/out");
    EXPECT_THROW(slurmScripts(work, threeShards({"partition=short"})), InputError);
    EXPECT_THROW(slurmScripts(work, threeShards({"--comment=two words"})), InputError);
    EXPECT_THROW(slurmScripts(printingWork("/data/my out"), threeShards()), InputError);
    SlurmOptions none = threeShards();
    none.shards = 0;
    EXPECT_THROW(slurmScripts(work, none), InputError);
}
