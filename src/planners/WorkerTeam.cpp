#include "crplan/planners/WorkerTeam.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>

namespace crplan
{
    WorkerTeam::WorkerTeam(unsigned size)
        : size_(std::max(1u, size))
    {
    }

    void WorkerTeam::run(const std::function<void(unsigned)> &work)
    {
        if (size_ == 1)
            return work(0);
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
