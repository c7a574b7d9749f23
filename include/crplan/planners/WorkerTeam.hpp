#pragma once
// Threads kept for a whole greedy walk: every neighbourhood's evaluation is shared out among them
// without starting threads for it, which costs about as much as evaluating a planar neighbourhood.
#include <functional>
#include <memory>

namespace boost::asio
{
    class thread_pool;
}

namespace crplan
{
    class WorkerTeam
    {
    public:
        /// `size` workers, the calling thread being one of them (at least 1).
        explicit WorkerTeam(unsigned size);
        ~WorkerTeam();
        WorkerTeam(const WorkerTeam &) = delete;
        WorkerTeam &operator=(const WorkerTeam &) = delete;

        unsigned size() const { return size_; }

        /// Calls work(w) for w = 0 … size() − 1, w = 0 on the calling thread, and returns when
        /// every call has; an exception from any call is rethrown here.
        void run(const std::function<void(unsigned)> &work);

    private:
        unsigned size_;
        std::unique_ptr<boost::asio::thread_pool> pool_; ///< size − 1 threads; none for one worker
    };
} // namespace crplan
