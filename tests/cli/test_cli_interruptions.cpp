// SIGINT, SIGTERM and SIGHUP at any moment leave no temporary, staging folder, lock or helper
// program behind (issue #26, row 20); a benchmark stops after the run in flight with the resume
// message and exit status 128 + signal, also when the signal goes to its whole process group
// (row 21); and a second writer of a benchmark's outputs is refused naming the first (row 13).
#include "CliRunner.hpp"
#include "Files.hpp"
#include "Randomized.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using crplan::bundledFile;
using crplan::test::CliResult;
using crplan::test::readFile;
using crplan::test::runCommand;
using crplan::test::TempDir;

namespace
{
    const std::string pipeScene = bundledFile("octarm6_pipe.yaml");

    /// `sh -c script crplan args…`: the script runs crplan as "$0" "$@" (or "$0" … with its own
    /// arguments) and prints what the test checks.
    CliResult shell(const std::string &script, const std::vector<std::string> &arguments)
    {
        std::vector<std::string> argv{"sh", "-c", script, CRPLAN_CLI};
        argv.insert(argv.end(), arguments.begin(), arguments.end());
        return runCommand(argv);
    }

    /// crplan `arguments`, sent `signal` after `delay` seconds; its exit status as the shell saw it.
    int interrupted(const std::vector<std::string> &arguments, int signal, double delay)
    {
        const CliResult r = shell("\"$0\" \"$@\" >/dev/null 2>&1 & pid=$!\nsleep " + std::to_string(delay) +
                                      "\nkill -" + std::to_string(signal) + " $pid 2>/dev/null\nwait $pid\necho $?",
                                  arguments);
        return std::stoi(r.out);
    }
} // namespace

// Each command that writes files, signalled at random moments: afterwards its outputs are whole or
// absent, and nothing else of it is left (no temporary, no scratch folder, no lock, no folder it made).
TEST(CliInterruptions, ASignalAtAnyMomentLeavesNoTemporary)
{
    const TempDir dir;
    std::mt19937 random(std::random_device{}());
    const int signals[] = {SIGINT, SIGTERM, SIGHUP};
    const std::size_t rounds = crplan::test::sanitized() ? 1 : 3;
    for (std::size_t round = 0; round < rounds; ++round)
        for (const std::string command : {"plan", "voxelize", "thesis-sweep"})
        {
            const fs::path out = dir.path() / ("out-" + command);
            std::vector<std::string> arguments;
            if (command == "plan")
                arguments = {"plan", pipeScene, "--planner", "RRTConnect", "--out", (out / "p.json").string(),
                             "--render", (out / "p.png").string(), "--view", (out / "p.html").string()};
            else if (command == "voxelize")
                arguments = {"voxelize", pipeScene, "--resolution", "1", "-o", (out / "v.bt").string()};
            else
                arguments = {"thesis-sweep", "--experiment", "planar", "--thesis-compat", "--weights", "0", "--out",
                             (out / "sweep").string()};
            if (command != "thesis-sweep")
                fs::create_directories(out);
            const int signal = signals[random() % 3];
            const double delay = std::uniform_real_distribution<double>(0.0, 0.6)(random);
            SCOPED_TRACE(command + " signal " + std::to_string(signal) + " after " + std::to_string(delay) + " s");
            const int status = interrupted(arguments, signal, delay);
            const std::vector<std::string> left = crplan::test::allEntries(out);
            if (status == 0) // done before the signal: every output whole
                EXPECT_FALSE(left.empty());
            else
            {
                EXPECT_EQ(status, 128 + signal);
                for (const std::string &name : left)
                {
                    EXPECT_EQ(name.find(".crplan-"), std::string::npos) << name;
                    EXPECT_EQ(name.find(".lock"), std::string::npos) << name;
                }
                // Outputs committed together are there all or none: the plan's three, the sweep's
                // folder and its three files.
                const std::size_t whole = command == "plan" ? 3u : command == "thesis-sweep" ? 4u : 1u;
                EXPECT_TRUE(left.empty() || left.size() == whole) << left.size();
            }
            fs::remove_all(out);
        }
}

// The benchmark's output phase, with a stand-in database tool that writes half its database into the
// scratch folder and then hangs: SIGTERM or SIGHUP then leaves no scratch folder, temporary or lock,
// and the tool is ended with crplan, not orphaned. The runs stay in the journal.
TEST(CliInterruptions, ABenchmarkSignalledInItsOutputPhaseEndsTheToolAndLeavesOnlyTheJournal)
{
    for (const int signal : {SIGTERM, SIGHUP})
    {
        const TempDir dir;
        fs::create_directory(dir.file("tools"));
        const std::string tool = dir.write("tools/ompl_benchmark_statistics",
                                           "#!/bin/sh\necho $$ > " + dir.file("tool.pid") +
                                               "\necho half > \"$2\"\nexec sleep 30\n");
        fs::permissions(tool, fs::perms::owner_all);
        const std::string config = dir.write("b.yaml", "name: b\nscene: " + pipeScene +
                                                           "\nplanners: [{planner: RRTConnect}]\nruns: 1\ntime_limit: 0.2\n");
        const std::string out = dir.file("out");
        const CliResult r = shell("PATH=\"$1:$PATH\" \"$0\" benchmark \"$2\" --out \"$3\" 2>/dev/null & pid=$!\n"
                                  "while [ ! -s \"$4\" ]; do sleep 0.02; done\n"
                                  "kill -" + std::to_string(signal) + " $pid; wait $pid; echo $?\n"
                                  "sleep 0.1; kill -0 $(cat \"$4\") 2>/dev/null && echo orphan || echo ended",
                                  {dir.file("tools"), config, out, dir.file("tool.pid")});
        EXPECT_EQ(r.out, std::to_string(128 + signal) + "\nended\n") << r.describe();
        EXPECT_EQ(crplan::test::allEntries(out), std::vector<std::string>{"b.journal"});
    }
}

// Two writers of one benchmark's outputs, then Ctrl-C to the first's whole process group (the
// parent and the child of the run in flight): the second is refused naming the first, the first
// ends with the documented message and exit status 130, and what it kept resumes.
TEST(CliInterruptions, ASecondWriterIsRefusedAndCtrlCKeepsTheFinishedRuns)
{
    const TempDir dir;
    // RRTstar uses all its time: each run takes 0.3 s or more.
    const std::string config = dir.write("b.yaml", "name: b\nscene: " + pipeScene +
                                                       "\nplanners: [{planner: RRTstar}]\nruns: 20\ntime_limit: 0.3\n");
    const std::string out = dir.file("out"), journal = out + "/b.journal";
    const CliResult r = shell(
        // A shell starts background jobs with SIGINT ignored; env gives it back its default.
        "setsid env --default-signal=INT \"$0\" benchmark \"$1\" --out \"$2\" 2>\"$4\" & pid=$!\n"
        "while [ \"$(cat \"$3\" 2>/dev/null | wc -l)\" -lt 2 ]; do sleep 0.02; done\n"
        "\"$0\" benchmark \"$1\" --out \"$2\" --resume 2>\"$5\"; echo second $?\n"
        "echo first pid $pid\n"
        "/bin/kill -s INT -- -$pid; wait $pid; echo first $?\n"
        "sleep 0.1; ps -eo pgid=,stat= | awk -v g=$pid '$1 == g && $2 !~ /^Z/' | grep -q . && echo group left "
        "|| echo group gone",
        {config, out, journal, dir.file("first.err"), dir.file("second.err")});
    const std::string pid = r.out.substr(r.out.find("first pid ") + 10, r.out.find('\n', r.out.find("first pid ")) -
                                                                           r.out.find("first pid ") - 10);
    EXPECT_NE(r.out.find("second 2\n"), std::string::npos) << r.describe();
    EXPECT_NE(r.out.find("first 130\n"), std::string::npos) << r.describe() << readFile(dir.file("first.err"));
    EXPECT_NE(r.out.find("group gone"), std::string::npos) << r.describe();
    const std::string second = readFile(dir.file("second.err"));
    EXPECT_NE(second.find("--out " + out + ": already being written by pid " + pid + ": "), std::string::npos)
        << second;
    EXPECT_NE(second.find(" benchmark " + config + " --out " + out), std::string::npos) << second;

    // The message counts the runs the journal holds (the one in flight ended with the signal).
    const std::string first = readFile(dir.file("first.err"));
    const std::string text = readFile(journal);
    const std::size_t kept = std::size_t(std::count(text.begin(), text.end(), '\n')) - 1;
    EXPECT_GE(kept, 1u);
    EXPECT_NE(first.find("crplan: interrupted by Interrupt: " + std::to_string(kept) + " finished run(s) kept in " +
                         journal + "; run the same command with --resume to continue"),
              std::string::npos)
        << first;
    EXPECT_EQ(crplan::test::allEntries(out), std::vector<std::string>{"b.journal"});
}
