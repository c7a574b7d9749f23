#include "crplan/planners/WorkerTeam.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include <algorithm>
#include <future>
#include <vector>

namespace crplan
{
    WorkerTeam::WorkerTeam(unsigned size)
        : size_(std::max(1u, size))
        , pool_(size_ > 1 ? std::make_unique<boost::asio::thread_pool>(size_ - 1) : nullptr)
    {
    }

    WorkerTeam::~WorkerTeam()
    {
        if (pool_)
            pool_->join();
    }

    void WorkerTeam::run(const std::function<void(unsigned)> &work)
    {
        std::vector<std::future<void>> helpers;
        for (unsigned w = 1; w < size_; ++w)
        {
            std::packaged_task<void()> task([&work, w] { work(w); });
            helpers.push_back(task.get_future());
            boost::asio::post(*pool_, std::move(task));
        }
        // Every helper must finish before `work` goes out of scope, even when this call throws.
        std::exception_ptr failure;
        try
        {
            work(0);
        }
        catch (...)
        {
            failure = std::current_exception();
        }
        for (auto &helper : helpers)
        {
            try
            {
                helper.get();
            }
            catch (...)
            {
                if (!failure)
                    failure = std::current_exception();
            }
        }
        if (failure)
            std::rethrow_exception(failure);
    }
} // namespace crplan
