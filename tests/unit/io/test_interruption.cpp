// Interruption.hpp: a signal that ends a command removes every temporary, scratch folder, lock and
// folder it made and kills the program it started; a deferred one is noted and stops the command
// at its next safe point. Each case runs in a forked child that installs the handlers and signals
// itself, so this test binary keeps its own signal handling.
#include "Files.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/FolderLock.hpp"
#include "crplan/io/Interruption.hpp"
#include "crplan/io/OutputDirectory.hpp"
#include "crplan/io/OutputFile.hpp"
#include "crplan/io/ScratchDirectory.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>

namespace fs = std::filesystem;
using crplan::test::TempDir;
using namespace crplan::io;

namespace
{
    /// How `work`, run in a forked child with the handlers installed, ended: the signal that ended
    /// it, or 1000 + its exit status.
    int inChild(const std::function<int()> &work)
    {
        const pid_t pid = ::fork();
        if (pid == 0)
        {
            handleInterruptions();
            int status = 99;
            try
            {
                status = work();
            }
            catch (...)
            {
                status = 98;
            }
            ::_exit(status);
        }
        int status = 0;
        ::waitpid(pid, &status, 0);
        return WIFSIGNALED(status) ? WTERMSIG(status) : 1000 + WEXITSTATUS(status);
    }
} // namespace

TEST(Interruption, ASignalLeavesNothingTheCommandMadeAndEndsItsHelpers)
{
    for (const int signal : {SIGINT, SIGTERM, SIGHUP})
    {
        SCOPED_TRACE(signal);
        const TempDir dir;
        dir.write("mine.txt", "the user's");
        const fs::path pidFile = dir.path() / "helper.pid";
        const int ended = inChild(
            [&]
            {
                OutputDirectory out(dir.path() / "new" / "deeper", "--out");
                out.create();
                const FolderLock lock(dir.path() / "new" / "deeper", "b", "--out");
                OutputFile file(dir.path() / "new" / "deeper" / "b.log");
                file.write("half a log");
                const ScratchDirectory scratch(dir.path() / "new" / "deeper");
                std::ofstream(scratch.path() / "b.db") << "half a database";
                fs::create_directory(scratch.path() / "plots");
                std::ofstream(scratch.path() / "plots" / "p.pdf") << "a plot";
                const pid_t helper = ::fork();
                if (helper == 0)
                {
                    ::execlp("sleep", "sleep", "30", nullptr);
                    ::_exit(127);
                }
                const CleanupOnSignal child(helper);
                std::ofstream(pidFile) << helper;
                ::raise(signal);
                return 0; // not reached
            });
        EXPECT_EQ(ended, signal); // ends by the signal, as without the handlers
        EXPECT_EQ(crplan::test::allEntries(dir.path()), (std::vector<std::string>{"helper.pid", "mine.txt"}));
        pid_t helper = 0;
        std::ifstream(pidFile) >> helper;
        ASSERT_GT(helper, 0);
        EXPECT_NE(::kill(helper, 0), 0); // killed and reaped by the handler, so gone
    }
}

TEST(Interruption, ADeferredSignalStopsAtTheNextSafePointAndASecondOneAtOnce)
{
    const TempDir dir;
    const int stopped = inChild(
        [&]
        {
            const DeferredInterruption deferred;
            OutputFile file(dir.path() / "out.txt");
            ::raise(SIGTERM);
            if (pendingInterruption() != SIGTERM)
                return 1;
            file.write("the work goes on to its safe point");
            try
            {
                stopIfInterrupted("3 run(s) kept");
            }
            catch (const Interrupted &e)
            {
                return e.signal() == SIGTERM && std::string(e.what()) == "interrupted by Terminated: 3 run(s) kept"
                           ? 42
                           : 2;
            }
            return 3;
        });
    EXPECT_EQ(stopped, 1042);
    EXPECT_TRUE(crplan::test::allEntries(dir.path()).empty()); // the temporary went with the unwinding

    const int twice = inChild(
        [&]
        {
            const DeferredInterruption deferred;
            OutputFile file(dir.path() / "out.txt");
            ::raise(SIGINT);
            ::raise(SIGINT);
            return 0;
        });
    EXPECT_EQ(twice, SIGINT);
    EXPECT_TRUE(crplan::test::allEntries(dir.path()).empty());
}

TEST(Interruption, ASignalWaitsForAnUninterruptedStep)
{
    const TempDir dir;
    const int ended = inChild(
        [&]
        {
            {
                const UninterruptedStep step;
                ::raise(SIGTERM);
                std::ofstream(dir.path() / "whole") << "the step went on";
            }
            std::ofstream(dir.path() / "after") << "not reached";
            return 0;
        });
    EXPECT_EQ(ended, SIGTERM);
    EXPECT_EQ(crplan::test::allEntries(dir.path()), std::vector<std::string>{"whole"});
}

TEST(FolderLock, ASecondWriterIsRefusedNamingTheFirst)
{
    const TempDir dir;
    {
        const FolderLock first(dir.path(), "bench", "--out");
        const fs::path lockFile = dir.path() / ".bench.lock";
        ASSERT_TRUE(fs::exists(lockFile));
        try
        {
            const FolderLock second(dir.path(), "bench", "--out");
            ADD_FAILURE() << "a second lock was granted";
        }
        catch (const crplan::InputError &e)
        {
            const std::string message = e.what();
            EXPECT_NE(message.find("--out " + dir.path().string()), std::string::npos) << message;
            EXPECT_NE(message.find("already being written by pid " + std::to_string(::getpid()) + ": "),
                      std::string::npos)
                << message;
            EXPECT_NE(message.find("crplan_test_io"), std::string::npos) << message; // the holder's command
        }
        const FolderLock other(dir.path(), "other", "--out"); // other outputs in the same folder
    }
    EXPECT_TRUE(crplan::test::allEntries(dir.path()).empty()); // the lock files go with the locks

    // A lock file left by a killed holder is no lock.
    dir.write(".bench.lock", "pid 1: long gone\n");
    {
        const FolderLock taken(dir.path(), "bench", "--out");
    }
    EXPECT_TRUE(crplan::test::allEntries(dir.path()).empty());
}
