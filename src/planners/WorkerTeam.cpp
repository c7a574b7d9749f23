#include "crplan/planners/WorkerTeam.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <exception>

namespace crplan
{
    namespace
    {
        /// The process that first started an OpenMP team. libgomp is not fork-safe: in a child forked
        /// after a team ran, the next parallel region waits forever for the parent's pool threads
        /// (benchmarks fork a child per run: benchmarks/README.md, "Crashes, hangs and resuming").
        /// Which process owns libgomp's pool is a fact about the whole process, hence this static.
        std::atomic<pid_t> &openMpOwner()
        {
            static std::atomic<pid_t> owner{0};
            return owner;
        }

        /// True when this process may start a team: none was started yet, or this process started it.
        bool mayStartTeam()
        {
            pid_t expected = 0;
            const pid_t self = getpid();
            return openMpOwner().compare_exchange_strong(expected, self) || expected == self;
        }
    } // namespace

    WorkerTeam::WorkerTeam(unsigned size)
        : size_(std::max(1u, size))
    {
    }

    void WorkerTeam::run(const std::function<void(unsigned)> &work)
    {
        if (size_ == 1)
            return work(0);
        if (!mayStartTeam())
        {
            for (unsigned w = 0; w < size_; ++w)
                work(w);
            return;
        }
        // An OpenMP team: its threads outlive the region and wait for the next one spinning for
        // a while before they sleep, so a walk's back-to-back neighbourhoods find them awake.
        // No exception may leave the region: the first is kept and rethrown after it.
        std::exception_ptr failure;
#pragma omp parallel num_threads(size_)
        {
            try
            {
                work(unsigned(omp_get_thread_num()));
            }
            catch (...)
            {
#pragma omp critical(crplan_worker_team_failure)
                if (!failure)
                    failure = std::current_exception();
            }
        }
        if (failure)
            std::rethrow_exception(failure);
    }
} // namespace crplan
