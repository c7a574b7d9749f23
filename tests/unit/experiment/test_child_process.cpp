// Work in a child process (experiment/detail/ChildProcess.hpp): its result comes back, and a child
// that crashes, loops, exhausts memory, throws or is interrupted is reported as such, in time.
#include "Randomized.hpp"

#include "crplan/experiment/detail/ChildProcess.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <stdexcept>
#include <vector>

using namespace crplan;
using Ending = detail::ChildOutcome::Ending;

namespace
{
    const detail::ChildLimits generous{10.0, 1024.0};

    /// Never returns; volatile so that the loop is not removed.
    std::string spinForever()
    {
        for (volatile unsigned long i = 0;; i = i + 1)
        {
        }
    }
} // namespace

TEST(ChildProcess, ReturnsWhatTheWorkReturnsEvenBeyondAPipeBuffer)
{
    const std::string big(300000, 'x'); // more than a pipe holds: the parent must read while it waits
    const detail::ChildOutcome outcome = detail::runInChild([&] { return "result:" + big; }, generous);
    EXPECT_EQ(outcome.ending, Ending::Finished);
    EXPECT_EQ(outcome.result, "result:" + big);
    EXPECT_EQ(outcome.signal, 0);
    EXPECT_GT(outcome.wallTime, 0.0);
    EXPECT_GT(outcome.peakMemoryMB, 0.0);
}

TEST(ChildProcess, ASegfaultIsACrashWithItsSignal)
{
    const detail::ChildOutcome outcome = detail::runInChild(
        []
        {
            std::raise(SIGSEGV);
            return std::string("unreachable");
        },
        generous);
    EXPECT_EQ(outcome.ending, Ending::Crashed);
    if (test::sanitized()) // ASan catches the segfault, reports it and exits 1
        EXPECT_NE(outcome.exitStatus, 0);
    else
        EXPECT_EQ(outcome.signal, SIGSEGV);
    EXPECT_TRUE(outcome.result.empty());
}

TEST(ChildProcess, AnEscapingExceptionIsACrashWithExitStatus3)
{
    const detail::ChildOutcome outcome = detail::runInChild([]() -> std::string { throw std::logic_error("bad"); }, generous);
    EXPECT_EQ(outcome.ending, Ending::Crashed);
    EXPECT_EQ(outcome.signal, 0);
    EXPECT_EQ(outcome.exitStatus, 3);
}

TEST(ChildProcess, ALoopIsKilledAtTheTimeLimit)
{
    const detail::ChildOutcome outcome = detail::runInChild(spinForever, {0.3, 1024.0});
    EXPECT_EQ(outcome.ending, Ending::OverTime);
    EXPECT_GE(outcome.wallTime, 0.3);
    EXPECT_LT(outcome.wallTime, 5.0); // killed, not left running (generous for a loaded machine)
}

TEST(ChildProcess, GrowingMemoryIsKilledAtTheMemoryLimit)
{
    const detail::ChildOutcome outcome = detail::runInChild(
        []
        {
            std::vector<std::vector<char>> blocks;
            for (;;)
            {
                blocks.emplace_back(16 << 20);
                std::memset(blocks.back().data(), 1, blocks.back().size()); // resident, not just reserved
            }
            return std::string();
        },
        {30.0, 64.0});
    EXPECT_EQ(outcome.ending, Ending::OverMemory);
    EXPECT_GT(outcome.peakMemoryMB, 64.0);
    EXPECT_LT(outcome.wallTime, 30.0);
}

TEST(ChildProcess, SigtermIsAnInterruptionNotACrash)
{
    for (const int signal : {SIGTERM, SIGINT, SIGHUP})
    {
        const detail::ChildOutcome outcome = detail::runInChild(
            [signal]
            {
                std::raise(signal);
                return std::string("unreachable");
            },
            generous);
        EXPECT_EQ(outcome.ending, Ending::Interrupted) << strsignal(signal);
        EXPECT_EQ(outcome.signal, signal);
    }
}

TEST(ChildProcess, NoResultIsNoFinish)
{
    EXPECT_EQ(detail::runInChild([] { return std::string(); }, generous).ending, Ending::Crashed);
}
