#pragma once
// The threads a greedy walk shares every neighbourhood's evaluation among (an OpenMP team):
// kept from one neighbourhood to the next, and awake when it comes, since starting or waking
// threads costs about as much as evaluating a planar neighbourhood.
#include <functional>

namespace crplan
{
    class WorkerTeam
    {
    public:
        /// `size` workers, the calling thread being one of them (at least 1).
        explicit WorkerTeam(unsigned size);

        unsigned size() const { return size_; }

        /// Calls work(w) for w = 0 … size() − 1, w = 0 on the calling thread, and returns when
        /// every call has; an exception from any call is rethrown here. In a process forked from one
        /// that already ran a team, the calls run one after another on the calling thread.
        void run(const std::function<void(unsigned)> &work);

    private:
        unsigned size_;
    };
} // namespace crplan
