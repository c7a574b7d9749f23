// The threads a greedy walk keeps: every worker index runs once per call, the caller being worker
// 0, off the caller's thread otherwise, and a failure in any worker reaches the caller after all
// have finished.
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
