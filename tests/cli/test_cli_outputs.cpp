// Every output of `crplan` is written whole or not at all (issue #18, rows 11-15): a failed write
// of stdout is an error; a folder, device or symlink to one is refused and left as it was; a full
// disk leaves no file and no temporary; a command with several outputs checks them all before its
// work and leaves none of them new when one fails.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using crplan::bundledFile;
using crplan::test::CliResult;
using crplan::test::entries;
using crplan::test::runCrplan;
using crplan::test::runInShell;
using crplan::test::TempDir;
using crplan::test::temporaryFilesIn;

namespace
{
    const std::string planarPipe = bundledFile("octarm6_pipe_planar.yaml");

    /// Exit 2 with an error that names `path`.
    void expectRefused(const CliResult &r, const std::string &path)
    {
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_NE(r.err.find(path), std::string::npos) << r.describe();
        EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.describe();
    }

    std::string cheapBenchmark(const TempDir &dir)
    {
        return dir.write("cheap.yaml", "name: cli\nscene: " + bundledFile("octarm6_pipe.yaml") +
                                           "\nplanners: [{planner: RRTConnect}]\nruns: 1\ntime_limit: 0.2\n");
    }
} // namespace

// Row 11.
TEST(CliOutputs, AStandardOutputThatCannotBeWrittenIsAnError)
{
    const std::vector<std::vector<std::string>> commands{
        {"planners", "--json"},
        {"fk", "--robot", bundledFile("robots/octarm6.yaml"), "--skp", "30 0 0; 30 0 0; 35 0 0"},
        {"check", planarPipe, "--xyz", "0 0 30; 0 0 66; 0 0 107"},
        {"plan", planarPipe, "--planner", "greedy_potential"},
        {"--help"}};
    for (const auto &command : commands)
    {
        const CliResult r = runInShell("true", command, "/dev/full");
        EXPECT_EQ(r.exitCode, 2) << command[0] << ": " << r.describe();
        EXPECT_NE(r.err.find("cannot write standard output: No space left on device"), std::string::npos)
            << command[0] << ": " << r.describe();
        EXPECT_EQ(runInShell("true", command, "/dev/null").exitCode, 0) << command[0];
    }
}

// Row 12.
TEST(CliOutputs, AnOutputThatIsAFolderIsRefusedBeforeAnyWork)
{
    const TempDir dir;
    fs::create_directory(dir.file("p.json"));
    expectRefused(runCrplan({"plan", planarPipe, "--planner", "greedy_potential", "--out", dir.file("p.json")}),
                  dir.file("p.json") + ": is a directory");
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"p.json"});
    const CliResult field = runCrplan({"distance-field", bundledFile("octarm6_pipe_octomap.yaml"), "--no-cache", "-o",
                                       dir.file("p.json")});
    expectRefused(field, "-o " + dir.file("p.json") + ": is a directory");
    EXPECT_EQ(field.err.find("built in"), std::string::npos) << "no field built before the check";
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"p.json"});

    const std::string config = cheapBenchmark(dir);
    for (const std::string extension : {".log", ".db", ".png", ".html"})
    {
        const fs::path out = dir.path() / ("bench" + extension);
        fs::create_directories(out / ("cli" + extension));
        const CliResult r = runCrplan({"benchmark", config, "--out", out.string()});
        expectRefused(r, (out / ("cli" + extension)).string() + ": is a directory");
        EXPECT_EQ(r.err.find("solved"), std::string::npos) << "no run before the check: " << r.err;
        EXPECT_EQ(entries(out), std::vector<std::string>{"cli" + extension}) << extension;
    }

    for (const std::string name : {"runs.csv", "summary.json", "weights.png"})
    {
        const fs::path out = dir.path() / ("sweep-" + name);
        fs::create_directories(out / name);
        const CliResult r = runCrplan({"thesis-sweep", "--experiment", "planar", "--thesis-compat", "--weights", "0",
                                       "--out", out.string()});
        expectRefused(r, (out / name).string() + ": is a directory");
        EXPECT_EQ(r.err.find("[1/1]"), std::string::npos) << "no run before the check: " << r.err;
        EXPECT_EQ(entries(out), std::vector<std::string>{name});
    }
}

// Row 13.
TEST(CliOutputs, ADeviceOrASymlinkToOneIsNeverReplaced)
{
    const TempDir dir;
    fs::create_symlink("/dev/null", dir.file("null.json"));
    fs::create_symlink("/dev/null", dir.file("null.png"));
    expectRefused(runCrplan({"plan", planarPipe, "--planner", "greedy_potential", "--out", "/dev/null"}),
                  "--out /dev/null: is a character device");
    expectRefused(runCrplan({"plan", planarPipe, "--planner", "greedy_potential", "--out", dir.file("null.json")}),
                  dir.file("null.json") + ": links to /dev/null, which is a character device");
    expectRefused(runCrplan({"render", planarPipe, "-o", dir.file("null.png")}),
                  "-o " + dir.file("null.png") + ": links to /dev/null");
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/null")));
    EXPECT_TRUE(fs::is_symlink(dir.file("null.json")));
    EXPECT_TRUE(fs::is_symlink(dir.file("null.png")));
    EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"null.json", "null.png"}));

    // A symlink to a regular file is written through: the link stays a link.
    const std::string real = dir.write("real.png", "old");
    fs::create_symlink(real, dir.file("link.png"));
    const CliResult r = runCrplan({"render", planarPipe, "-o", dir.file("link.png")});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_TRUE(fs::is_symlink(dir.file("link.png")));
    EXPECT_EQ(crplan::test::readFile(real).substr(1, 3), "PNG");
    EXPECT_TRUE(temporaryFilesIn(dir.path()).empty());
}

// Row 14: a file-size limit makes the writer's write() fail with EFBIG, as a full disk does with ENOSPC.
TEST(CliOutputs, AFullDiskLeavesNoMapAndNoTemporary)
{
    for (const std::string name : {"map.ot", "map.bt"})
    {
        const TempDir dir;
        const CliResult r = runInShell("trap '' XFSZ; ulimit -f 4", {"voxelize", bundledFile("octarm6_pipe.yaml"),
                                                                       "--resolution", "1", "-o", dir.file(name)});
        expectRefused(r, "-o " + dir.file(name) + ": cannot write (File too large)");
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_TRUE(fs::is_empty(dir.path())) << name;

        const CliResult unlimited = runCrplan({"voxelize", bundledFile("octarm6_pipe.yaml"), "--resolution", "1",
                                               "-o", dir.file(name)});
        ASSERT_EQ(unlimited.exitCode, 0) << unlimited.describe();
        EXPECT_GT(fs::file_size(dir.file(name)), 4u * 1024u) << "the limit must cut the map short";
        EXPECT_EQ(entries(dir.path()), std::vector<std::string>{name});
    }
}

// Row 15.
TEST(CliOutputs, ACommandWithSeveralOutputsLeavesNoneOfThemNewOnFailure)
{
    const TempDir dir;
    const CliResult plan = runCrplan({"plan", planarPipe, "--planner", "greedy_potential", "--out", dir.file("p.json"),
                                      "--render", dir.file("nodir/x.png")});
    expectRefused(plan, "--render " + dir.file("nodir/x.png") + ": no such folder");
    EXPECT_TRUE(plan.out.empty()) << "refused before planning: " << plan.out;
    EXPECT_TRUE(fs::is_empty(dir.path()));

    // The database tool fails (as on a full disk): no log, database, chart or report; the journal
    // keeps the runs for --resume, which then writes the outputs without running them again.
    const std::string config = cheapBenchmark(dir);
    fs::create_directory(dir.file("tools"));
    const std::string failing = dir.write("tools/ompl_benchmark_statistics", "#!/bin/sh\necho 'disk full' >&2\nexit 1\n");
    fs::permissions(failing, fs::perms::owner_all);
    const std::string out = dir.file("bench");
    const CliResult failed = runInShell("PATH=" + dir.file("tools") + ":$PATH", {"benchmark", config, "--out", out});
    EXPECT_EQ(failed.exitCode, 2) << failed.describe();
    EXPECT_NE(failed.err.find("ompl_benchmark_statistics failed"), std::string::npos) << failed.describe();
    EXPECT_NE(failed.err.find("disk full"), std::string::npos) << failed.describe();
    EXPECT_EQ(entries(out), std::vector<std::string>{"cli.journal"});
    const CliResult resumed = runCrplan({"benchmark", config, "--out", out, "--resume"});
    ASSERT_EQ(resumed.exitCode, 0) << resumed.describe();
    EXPECT_EQ(resumed.err.find("run 0:"), std::string::npos) << "no run again: " << resumed.err;
    for (const char *file : {"cli.log", "cli.png", "cli.html"})
        EXPECT_TRUE(fs::is_regular_file(fs::path(out) / file)) << file;
    EXPECT_TRUE(temporaryFilesIn(out).empty());

    // Nothing of the command is left when the configuration is wrong, not even its --out folder.
    const std::string unknown = dir.write("unknown.yaml", "name: u\nscene: " + bundledFile("octarm6_pipe.yaml") +
                                                              "\nplanners: [{planner: RTT}]\n");
    const std::string noScene = dir.write("noscene.yaml", "name: s\nscene: " + dir.file("missing.yaml") +
                                                              "\nplanners: [{planner: RRT}]\n");
    for (const std::vector<std::string> &args :
         {std::vector<std::string>{"benchmark", unknown, "--out", dir.file("new1")},
          {"benchmark", noScene, "--out", dir.file("new2")},
          {"benchmark", config, "--out", dir.file("new3"), "--shard", "3/2"},
          {"benchmark", config, "--out", dir.file("new4"), "--merge", "2"},
          {"thesis-sweep", "--experiment", "planar", "--weights", "64", "--out", dir.file("new5")}})
    {
        const CliResult r = runCrplan(args);
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_FALSE(fs::exists(args[3] == "--out" ? args[4] : args.back())) << r.describe();
    }
    for (const char *folder : {"new1", "new2", "new3", "new4", "new5"})
        EXPECT_FALSE(fs::exists(dir.file(folder))) << folder;
}
