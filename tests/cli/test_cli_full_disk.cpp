// A full disk or a failing stdout is bad luck the user can cause, so it is exit 2 with a message
// naming the file and the reason, and it leaves no new file (issue #26, rows 2, 3 and 22). A full
// disk is made with a file-size limit (bash's `ulimit -f`, in KiB, with SIGXFSZ ignored): every
// write past it fails with EFBIG, as one on a full disk fails with ENOSPC, and no root is needed.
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

namespace
{
    const std::string pipeScene = bundledFile("octarm6_pipe.yaml");

    void expectUserError(const CliResult &r, const std::vector<std::string> &parts)
    {
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.describe();
        for (const std::string &part : parts)
            EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' missing:\n" << r.describe();
    }

    /// A one-run benchmark, and with `labels` as many more (unrun) planners: enough to make the
    /// journal's header, which names them all, longer than 1 KiB.
    std::string cheapBenchmark(const TempDir &dir, int labels = 0)
    {
        std::string planners = "{planner: RRTConnect}";
        for (int k = 0; k < labels; ++k)
            planners += ", {planner: RRTConnect, label: RRTConnect_number_" + std::to_string(k) + "}";
        return dir.write("cheap.yaml", "name: b\nscene: " + pipeScene + "\nplanners: [" + planners +
                                           "]\nruns: 1\ntime_limit: 0.2\n");
    }
} // namespace

// Row 2: the journal's header does not fit. Nothing is left: no journal (which --resume would
// refuse as empty), no lock, no folder.
TEST(CliFullDisk, ABenchmarkWhoseJournalCannotBeWrittenLeavesNothing)
{
    const TempDir dir;
    const std::string out = dir.file("out");
    const CliResult r = runInShell("trap '' XFSZ; ulimit -f 1", {"benchmark", cheapBenchmark(dir, 20), "--out", out});
    expectUserError(r, {out + "/b.journal: cannot write the run journal (File too large)"});
    EXPECT_FALSE(fs::exists(out)) << entries(out).size();
}

// Row 3: the database tool fails for lack of space; its reason reaches the message even when its
// own messages would not fit on that disk (they are read through a pipeScene). The stand-in tool prints
// 100 kB before its reason, under a 64 KiB limit.
TEST(CliFullDisk, TheDatabaseToolsReasonReachesTheMessage)
{
    const TempDir dir;
    fs::create_directory(dir.file("tools"));
    const std::string tool = dir.write("tools/ompl_benchmark_statistics",
                                       "#!/bin/sh\nhead -c 100000 /dev/zero | tr '\\0' x\necho\n"
                                       "echo 'sqlite3.OperationalError: database or disk is full' >&2\nexit 1\n");
    fs::permissions(tool, fs::perms::owner_all);
    const std::string out = dir.file("out");
    const CliResult r = runInShell("trap '' XFSZ; ulimit -f 64; PATH=" + dir.file("tools") + ":$PATH",
                                   {"benchmark", cheapBenchmark(dir), "--out", out});
    expectUserError(r, {"ompl_benchmark_statistics failed (exit status 1)", "database or disk is full"});
    EXPECT_LT(r.err.size(), 4000u) << "only the tool's last lines are quoted";
    const std::vector<std::string> left = entries(out);
    ASSERT_EQ(left.size(), 1u);
    EXPECT_NE(left[0].find(".journal"), std::string::npos) << left[0]; // the runs, for --resume
}

// Row 22: stdout fails after the work: exit 2 and none of the command's files.
TEST(CliFullDisk, AFailingStandardOutputLeavesNoNewFile)
{
    const TempDir dir;
    const CliResult planned = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "1", "--out", dir.file("p.json")});
    ASSERT_EQ(planned.exitCode, 0) << planned.describe();
    fs::create_directory(dir.file("out"));
    const std::string out = dir.file("out/");
    const std::vector<std::vector<std::string>> commands{
        {"plan", pipeScene, "--planner", "RRTConnect", "--out", out + "p.json", "--render", out + "p.png"},
        {"trajectory", dir.file("p.json"), "--scene", pipeScene, "--rate", "10", "--max-actuator-speed", "20", "-o",
         out + "t.csv"},
        {"voxelize", pipeScene, "--resolution", "4", "-o", out + "v.bt"},
        {"teleop", pipeScene, "--input", CRPLAN_SOURCE_DIR "/examples/teleop_session.csv", "--headless", "--out",
         out + "o.csv"},
        {"distance-field", bundledFile("octarm6_pipe_octomap.yaml"), "--no-cache", "-o", out + "f.field"},
        {"benchmark", dir.write("b.yaml", "name: b\nscene: " + pipeScene +
                                              "\nplanners: [{planner: RRTConnect}]\nruns: 1\ntime_limit: 0.2\n"),
         "--out", out + "bench"}};
    for (const auto &command : commands)
    {
        SCOPED_TRACE(command[0]);
        expectUserError(runInShell("export PATH=/nothing", command, "/dev/full"),
                        {"cannot write standard output: No space left on device"});
        std::vector<std::string> left = entries(dir.file("out"));
        if (command[0] == "benchmark") // the runs stay for --resume, nothing else
        {
            EXPECT_EQ(left, std::vector<std::string>{"bench"});
            EXPECT_EQ(entries(out + "bench"), std::vector<std::string>{"b.journal"});
            fs::remove_all(out + "bench");
        }
        else
            EXPECT_TRUE(left.empty()) << left.front();
    }
}
