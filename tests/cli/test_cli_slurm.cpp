// `crplan … --slurm` without a cluster: the errors for a missing or refusing sbatch and for options that
// cannot be run (tests/unit/cluster has the job scripts and the progress count; tests/slurm/ runs the
// jobs on a real cluster).
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <sys/stat.h>

using namespace crplan;
using crplan::test::TempDir;

namespace
{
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
