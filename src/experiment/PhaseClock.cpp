#include "crplan/experiment/detail/PhaseClock.hpp"

#include <time.h>

namespace crplan
{
    namespace
    {
        thread_local detail::PhaseClock *activeClock = nullptr;

        std::int64_t threadCpuNanoseconds()
        {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return std::int64_t(t.tv_sec) * 1000000000 + t.tv_nsec;
        }

        std::int64_t nanoseconds(detail::PhaseClock::Clock::duration d)
        {
            return std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
        }
    } // namespace

    detail::PhaseClock::Activation::Activation(detail::PhaseClock &clock)
        : previous_(activeClock)
    {
        activeClock = &clock;
    }

    detail::PhaseClock::Activation::~Activation() { activeClock = previous_; }

    detail::PhaseClock::Timed::Timed(detail::CheckPhase phase)
        : clock_(activeClock)
        , phase_(phase)
    {
        if (clock_ == nullptr)
            return;
        auto &tallies = clock_->tallies_[index(clock_->stage_)];
        if (clock_->depth_++ == 0)
        {
            clock_->outer_ = phase;
            ++tallies[std::size_t(phase)].calls;
            start_ = Clock::now();
        }
        // A state check (or margin evaluation) is one of the outermost call it is part of.
        if (phase == detail::CheckPhase::StateCheck)
            ++tallies[std::size_t(clock_->outer_)].evaluations;
    }

    detail::PhaseClock::Timed::~Timed()
    {
        if (clock_ == nullptr || --clock_->depth_ > 0)
            return;
        clock_->tallies_[index(clock_->stage_)][std::size_t(phase_)].nanoseconds += nanoseconds(Clock::now() - start_);
    }

    void detail::PhaseClock::start()
    {
        *this = PhaseClock();
        started_ = since_ = Clock::now();
        cpuStarted_ = threadCpuNanoseconds();
    }

    void detail::PhaseClock::lap(Clock::time_point now)
    {
        stages_[index(stage_)] += nanoseconds(now - since_);
        since_ = now;
    }

    void detail::PhaseClock::enter(PlanStage stage)
    {
        lap(Clock::now());
        stage_ = stage;
    }

    void detail::PhaseClock::stop()
    {
        const Clock::time_point now = Clock::now();
        lap(now);
        total_ = nanoseconds(now - started_);
        cpu_ = threadCpuNanoseconds() - cpuStarted_;
        stage_ = PlanStage::Other;
    }
} // namespace crplan
