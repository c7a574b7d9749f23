#pragma once
// Where a plan's time goes (crplan perf --kind plan, issue #27): planScene's stages, and within
// them the goal sampling, state checks and motion checks, timed on the one thread that plans.
#include "crplan/experiment/PlanRunner.hpp"

#include <array>
#include <chrono>
#include <cstdint>

namespace crplan::detail
{
    /// What the checking decorators (TimedPlanning.hpp) time. Calls nest (a motion check checks
    /// states, goal sampling checks its samples): a call is timed only when no other is running,
    /// so each nanosecond is counted once, in the outermost call.
    enum class CheckPhase
    {
        GoalSampling,
        StateCheck,
        MotionCheck
    };

    constexpr std::size_t kPlanStages = 5; ///< PlanStage's values
    constexpr std::size_t kCheckPhases = 3;

    /// Times one plan on the thread that made it active (Activation); the decorators on other
    /// threads (a planner's own workers) find no active clock and neither time nor count, so their
    /// work is part of the stage the planning thread is in. Integer nanoseconds: the stages
    /// partition [start, stop] exactly.
    class PhaseClock
    {
    public:
        using Clock = std::chrono::steady_clock;

        struct Tally
        {
            std::int64_t nanoseconds{0};
            std::size_t calls{0};       ///< outermost calls
            std::size_t evaluations{0}; ///< state checks and margin evaluations made inside them
        };

        /// Makes `clock` the calling thread's active clock while it lives.
        class Activation
        {
        public:
            explicit Activation(PhaseClock &clock);
            ~Activation();
            Activation(const Activation &) = delete;
            Activation &operator=(const Activation &) = delete;

        private:
            PhaseClock *previous_;
        };

        /// One call of `phase` on the calling thread's active clock, if it has one, timed from
        /// construction to destruction when it is the outermost.
        class Timed
        {
        public:
            explicit Timed(CheckPhase phase);
            ~Timed();
            Timed(const Timed &) = delete;
            Timed &operator=(const Timed &) = delete;

        private:
            PhaseClock *clock_;
            CheckPhase phase_;
            Clock::time_point start_;
        };

        /// Clears every figure and starts the plan in stage Other.
        void start();
        /// Ends the plan: the time since the last enter() goes to its stage.
        void stop();
        void enter(PlanStage stage);

        std::int64_t totalNanoseconds() const { return total_; }
        std::int64_t stageNanoseconds(PlanStage stage) const { return stages_[index(stage)]; }
        const Tally &tally(PlanStage stage, CheckPhase phase) const
        {
            return tallies_[index(stage)][std::size_t(phase)];
        }
        /// The calling thread's CPU time over the plan.
        std::int64_t cpuNanoseconds() const { return cpu_; }

    private:
        static std::size_t index(PlanStage stage) { return std::size_t(stage); }
        void lap(Clock::time_point now);

        PlanStage stage_{PlanStage::Other};
        Clock::time_point started_, since_;
        std::int64_t cpuStarted_{0};
        std::int64_t total_{0}, cpu_{0};
        std::array<std::int64_t, kPlanStages> stages_{};
        std::array<std::array<Tally, kCheckPhases>, kPlanStages> tallies_{};
        int depth_{0};                            ///< Timed calls running on the active thread
        CheckPhase outer_{CheckPhase::StateCheck}; ///< the outermost of them
    };
} // namespace crplan::detail
