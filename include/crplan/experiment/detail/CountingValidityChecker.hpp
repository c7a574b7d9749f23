#pragma once
// Counting the state validity checks a planner makes while it solves: an arm validity checker
// that counts, and a planner that forwards to another and keeps the count of its last
// solve(). ompl::tools::Benchmark checks each solution itself after solve(), on the same thread,
// so the count has to be taken at the end of solve() to exclude those checks.
#include "crplan/base/ArmValidityChecker.hpp"

#include <ompl/base/Planner.h>

#include <atomic>
#include <memory>

namespace crplan::detail
{
    /// An ArmValidityChecker itself, not a wrapper around one: the potential planners take their
    /// obstacles from the SpaceInformation's ArmValidityChecker (docs/planners.md §5), so the
    /// counting one must still be one.
    class CountingValidityChecker : public ArmValidityChecker
    {
    public:
        /// Checks as `counted` does (same space information and collision world).
        explicit CountingValidityChecker(const ArmValidityChecker &counted);

        bool isValid(const ompl::base::State *state) const override;
        bool isValid(const ompl::base::State *state, double &dist) const override;
        /// Counted too: the motion validator's certificates check states through it.
        double marginExcess(const ompl::base::State *state, double enough) const override;

        /// The validity checks since the last reset (plain clearance queries are not counted).
        std::size_t count() const { return count_.load(std::memory_order_relaxed); }
        void reset() { count_.store(0, std::memory_order_relaxed); }

    private:
        mutable std::atomic<std::size_t> count_{0};
    };

    /// Behaves as `inner` (same space information, specs and parameters) under the name `name`, but
    /// declares no progress properties: ompl::tools::Benchmark would read them from another thread
    /// while the planner solves, and BIT*'s walk the graph it is changing (a crash, docs/planners.md
    /// §8). Their final values are read after solve(), from finalProgressProperties().
    class CheckCountingPlanner : public ompl::base::Planner
    {
    public:
        CheckCountingPlanner(ompl::base::PlannerPtr inner, std::shared_ptr<CountingValidityChecker> counter,
                             const std::string &name);

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef) override;
        void setup() override;
        void clear() override;
        void checkValidity() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /// The inner planner's progress properties, to be read only while it is not solving.
        const PlannerProgressProperties &finalProgressProperties() const
        {
            return inner_->getPlannerProgressProperties();
        }

        /// Validity checks made during the last solve().
        std::size_t checksInLastSolve() const { return checks_; }

    private:
        ompl::base::PlannerPtr inner_;
        std::shared_ptr<CountingValidityChecker> counter_;
        std::size_t checks_{0};
    };
} // namespace crplan::detail
