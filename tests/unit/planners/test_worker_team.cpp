// The threads a greedy walk keeps: every worker index runs once per call, the caller being worker
// 0, off the caller's thread otherwise, and a failure in any worker reaches the caller after all
// have finished; in a forked child the calls still all run.
#include "crplan/experiment/detail/ChildProcess.hpp"
#include "crplan/planners/WorkerTeam.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace crplan;

TEST(WorkerTeam, RunsEveryWorkerOnceCallAfterCall)
{
    for (const unsigned size : {0u, 1u, 2u, 5u})
    {
        WorkerTeam team(size);
        ASSERT_EQ(team.size(), std::max(1u, size));
        const std::thread::id caller = std::this_thread::get_id();
        for (int call = 0; call < 50; ++call)
        {
            std::mutex m;
            std::vector<unsigned> ran;
            std::thread::id first;
            bool helperOnCaller = false;
            team.run(
                [&](unsigned w)
                {
                    const std::lock_guard<std::mutex> lock(m);
                    ran.push_back(w);
                    if (w == 0)
                        first = std::this_thread::get_id();
                    else
                        helperOnCaller = helperOnCaller || std::this_thread::get_id() == caller;
                });
            std::sort(ran.begin(), ran.end());
            std::vector<unsigned> expected(team.size());
            for (unsigned w = 0; w < team.size(); ++w)
                expected[w] = w;
            ASSERT_EQ(ran, expected);
            EXPECT_EQ(first, caller);
            EXPECT_FALSE(helperOnCaller);
        }
    }
}

TEST(WorkerTeam, RethrowsAWorkersFailureAfterEveryWorkerHasFinished)
{
    WorkerTeam team(3);
    for (const unsigned failing : {0u, 2u})
    {
        std::atomic<unsigned> finished{0};
        EXPECT_THROW(team.run(
                         [&](unsigned w)
                         {
                             if (w == failing)
                                 throw std::runtime_error("worker failed");
                             std::this_thread::sleep_for(std::chrono::milliseconds(20));
                             ++finished;
                         }),
                     std::runtime_error);
        EXPECT_EQ(finished.load(), 2u);
    }
    // The team still works afterwards.
    std::atomic<unsigned> count{0};
    team.run([&](unsigned) { ++count; });
    EXPECT_EQ(count.load(), 3u);
}

// libgomp deadlocks in a child forked after a team ran (benchmarks run each planner run in such a
// child): there the team's calls run one after another, and all of them still run.
TEST(WorkerTeam, RunsEveryCallInAChildForkedAfterATeamRan)
{
    WorkerTeam team(2);
    std::atomic<unsigned> parentCalls{0};
    team.run([&](unsigned) { ++parentCalls; });
    ASSERT_EQ(parentCalls.load(), 2u);
    const detail::ChildOutcome outcome = detail::runInChild(
        []
        {
            WorkerTeam child(3);
            std::atomic<unsigned> sum{0};
            child.run([&](unsigned w) { sum += w + 1; });
            return std::to_string(sum.load());
        },
        {20.0, 1024.0});
    EXPECT_EQ(outcome.ending, detail::ChildOutcome::Ending::Finished); // not OverTime: no deadlock
    EXPECT_EQ(outcome.result, "6");
}
