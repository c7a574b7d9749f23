#include "crplan/problems/ProblemFeasibility.hpp"

#include "crplan/base/PlanningContext.hpp"
#include "crplan/planners/PlannerRegistry.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>

namespace crplan
{
    namespace
    {
        /// OMPL's samplers made after this draw from `seed` (BenchmarkRun's per-run seeding); its
        /// informational messages are silenced for the attempt.
        class QuietSeededOmpl
        {
        public:
            explicit QuietSeededOmpl(std::uint32_t seed)
                : level_(ompl::msg::getLogLevel())
            {
                ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
                ompl::RNG::setSeed(seed == 0 ? 1u : seed);
            }
            ~QuietSeededOmpl() { ompl::msg::setLogLevel(level_); }
            QuietSeededOmpl(const QuietSeededOmpl &) = delete;
            QuietSeededOmpl &operator=(const QuietSeededOmpl &) = delete;

        private:
            ompl::msg::LogLevel level_;
        };
    } // namespace

    Feasibility tryFeasibility(const Scene &scene, const FeasibilitySettings &settings, std::uint32_t seed)
    {
        Feasibility result;
        if (!settings.enabled)
            return result;
        result.planner = settings.planner;
        const QuietSeededOmpl quiet(seed);
        const PlanningContext context(scene);
        const ompl::base::PlannerPtr planner = makePlanner(settings.planner, context.spaceInformation());
        planner->setProblemDefinition(context.problem(scene.start.shape, scene.goal.xyz));
        planner->setup();
        using Clock = std::chrono::steady_clock;
        const Clock::time_point started = Clock::now();
        const auto deadline = started + std::chrono::duration<double>(settings.seconds);
        // Counted in the planner's own thread: the same problem stops after the same iterations.
        unsigned calls = 0;
        const ompl::base::PlannerTerminationCondition stop(
            [&] { return ++calls > settings.iterations || Clock::now() > deadline; });
        const ompl::base::PlannerStatus status = planner->solve(stop);
        result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
        result.iterations = std::min(calls, settings.iterations);
        result.feasible = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        return result;
    }
} // namespace crplan
