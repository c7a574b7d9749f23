#include "crplan/experiment/PlanProfile.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/experiment/detail/PhaseClock.hpp"
#include "crplan/experiment/detail/TimedPlanning.hpp"
#include "crplan/planners/PlannerRegistry.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace crplan
{
    namespace
    {
        /// planScene's observer: stages to the clock, each problem's goal replaced by a timed one.
        class ProfileObserver : public PlanObserver
        {
        public:
            explicit ProfileObserver(detail::PhaseClock &clock) : clock_(clock) {}

            void enter(PlanStage stage) override { clock_.enter(stage); }

            void problemMade(ompl::base::ProblemDefinition &problem) override
            {
                const auto &goal = dynamic_cast<const EndpointGoal &>(*problem.getGoal());
                problem.setGoal(std::make_shared<detail::TimedEndpointGoal>(problem.getSpaceInformation(),
                                                                            goal.endpoints(), goal.getThreshold()));
            }

        private:
            detail::PhaseClock &clock_;
        };

        double seconds(std::int64_t nanoseconds) { return double(nanoseconds) * 1e-9; }

        CheckCounts countsOf(const detail::PhaseClock &clock, PlanStage stage)
        {
            const auto &goal = clock.tally(stage, detail::CheckPhase::GoalSampling);
            const auto &state = clock.tally(stage, detail::CheckPhase::StateCheck);
            const auto &motion = clock.tally(stage, detail::CheckPhase::MotionCheck);
            return {goal.calls, state.calls, motion.calls, goal.evaluations + state.evaluations + motion.evaluations};
        }

        ProfiledPlan profiledPlan(const PlanResult &result, const detail::PhaseClock &clock)
        {
            ProfiledPlan run;
            run.status = result.status;
            run.valid = result.valid;
            run.states = result.path.size();
            run.iterations = result.iterations;
            run.total = seconds(clock.totalNanoseconds());
            run.cpu = seconds(clock.cpuNanoseconds());
            const std::int64_t goal = clock.tally(PlanStage::Solve, detail::CheckPhase::GoalSampling).nanoseconds;
            const std::int64_t state = clock.tally(PlanStage::Solve, detail::CheckPhase::StateCheck).nanoseconds;
            const std::int64_t motion = clock.tally(PlanStage::Solve, detail::CheckPhase::MotionCheck).nanoseconds;
            PlanPhases &p = run.phases;
            p.setup = seconds(clock.stageNanoseconds(PlanStage::Setup));
            p.goalSampling = seconds(goal);
            p.stateChecks = seconds(state);
            p.motionChecks = seconds(motion);
            // Outermost calls only, all within the solve: never more than it.
            p.search = seconds(clock.stageNanoseconds(PlanStage::Solve) - goal - state - motion);
            p.simplification = seconds(clock.stageNanoseconds(PlanStage::Simplify));
            p.revalidation = seconds(clock.stageNanoseconds(PlanStage::Revalidate));
            p.other = seconds(clock.stageNanoseconds(PlanStage::Other));
            run.solve = countsOf(clock, PlanStage::Solve);
            run.simplification = countsOf(clock, PlanStage::Simplify);
            run.revalidation = countsOf(clock, PlanStage::Revalidate);
            return run;
        }

        /// The phases by their JSON names, in PlanPhases' order.
        const std::pair<const char *, double PlanPhases::*> kPhases[] = {
            {"setup", &PlanPhases::setup},
            {"goal_sampling", &PlanPhases::goalSampling},
            {"state_checks", &PlanPhases::stateChecks},
            {"motion_checks", &PlanPhases::motionChecks},
            {"search", &PlanPhases::search},
            {"simplification", &PlanPhases::simplification},
            {"revalidation", &PlanPhases::revalidation},
            {"other", &PlanPhases::other}};

        nlohmann::ordered_json countsJson(const CheckCounts &c)
        {
            return {{"goal_samples", c.goalSamples},
                    {"state_checks", c.stateChecks},
                    {"motion_checks", c.motionChecks},
                    {"evaluations", c.evaluations}};
        }

        /// Median, p95 and mean in milliseconds of `seconds`.
        nlohmann::ordered_json statisticsJson(const std::vector<double> &seconds)
        {
            const double mean = std::accumulate(seconds.begin(), seconds.end(), 0.0) / double(seconds.size());
            return {{"median_ms", 1e3 * nearestRank(seconds, 0.5)},
                    {"p95_ms", 1e3 * nearestRank(seconds, 0.95)},
                    {"mean_ms", 1e3 * mean}};
        }

        /// The mean of each count over the runs, for one stage.
        nlohmann::ordered_json meanCountsJson(const std::vector<ProfiledPlan> &runs, CheckCounts ProfiledPlan::*stage)
        {
            const std::pair<const char *, std::size_t CheckCounts::*> counts[] = {
                {"goal_samples", &CheckCounts::goalSamples},
                {"state_checks", &CheckCounts::stateChecks},
                {"motion_checks", &CheckCounts::motionChecks},
                {"evaluations", &CheckCounts::evaluations}};
            nlohmann::ordered_json out;
            for (const auto &[name, count] : counts)
            {
                double sum = 0.0;
                for (const ProfiledPlan &run : runs)
                    sum += double(run.*stage.*count);
                out[name] = sum / double(runs.size());
            }
            return out;
        }
    } // namespace

    double PlanProfile::successRate() const
    {
        const auto exact = std::count_if(runs.begin(), runs.end(),
                                         [](const ProfiledPlan &run) { return run.status == PlanStatus::Exact; });
        return runs.empty() ? 0.0 : double(exact) / double(runs.size());
    }

    double nearestRank(std::vector<double> values, double q)
    {
        if (values.empty() || !(q > 0.0 && q <= 1.0))
            throw InputError("nearestRank: needs values and a quantile in (0, 1]");
        const auto rank = std::size_t(std::ceil(q * double(values.size())));
        const auto nth = values.begin() + std::ptrdiff_t(std::max<std::size_t>(rank, 1) - 1);
        std::nth_element(values.begin(), nth, values.end());
        return *nth;
    }

    PlanProfile profilePlan(Scene scene, const PlanProfileSettings &settings, PlanningOptions options)
    {
        if (settings.runs == 0)
            throw InputError("plan profile: runs must be at least 1");
        PlanProfile profile;
        profile.planner = plannerEntry(settings.request.planner).name;
        const detail::PhaseClock::Clock::time_point started = detail::PhaseClock::Clock::now();
        const auto context = std::make_shared<const PlanningContext>(std::move(scene), options);
        const ompl::base::SpaceInformationPtr &si = context->spaceInformation();
        si->setStateValidityChecker(
            std::make_shared<detail::TimedValidityChecker>(requireArmValidityChecker(*si, "plan profile")));
        si->setMotionValidator(std::make_shared<detail::TimedMotionValidator>(si, si->getMotionValidator()));
        si->setup();
        profile.contextSetup = std::chrono::duration<double>(detail::PhaseClock::Clock::now() - started).count();

        detail::PhaseClock clock;
        ProfileObserver observer(clock);
        const detail::PhaseClock::Activation active(clock);
        for (unsigned run = 0; run < settings.runs; ++run)
        {
            clock.start();
            const PlanResult result = planScene(context, settings.request, &observer);
            clock.stop();
            profile.runs.push_back(profiledPlan(result, clock));
        }
        return profile;
    }

    std::string planProfileJson(const PlanProfile &profile)
    {
        std::vector<double> totals, cpus;
        for (const ProfiledPlan &run : profile.runs)
        {
            totals.push_back(run.total);
            cpus.push_back(run.cpu);
        }
        nlohmann::ordered_json phases, perRun = nlohmann::ordered_json::array();
        for (const auto &[name, phase] : kPhases)
        {
            std::vector<double> values;
            for (const ProfiledPlan &run : profile.runs)
                values.push_back(run.phases.*phase);
            phases[name] = statisticsJson(values);
        }
        for (const ProfiledPlan &run : profile.runs)
        {
            nlohmann::ordered_json runPhases;
            for (const auto &[name, phase] : kPhases)
                runPhases[name] = 1e3 * (run.phases.*phase);
            perRun.push_back({{"status", toString(run.status)},
                              {"valid", run.valid},
                              {"states", run.states},
                              {"iterations", run.iterations},
                              {"total_ms", 1e3 * run.total},
                              {"cpu_ms", 1e3 * run.cpu},
                              {"phases_ms", runPhases},
                              {"checks",
                               {{"solve", countsJson(run.solve)},
                                {"simplification", countsJson(run.simplification)},
                                {"revalidation", countsJson(run.revalidation)}}}});
        }
        nlohmann::ordered_json out = {{"planner", profile.planner},
                                      {"runs", profile.runs.size()},
                                      {"success_rate", profile.successRate()},
                                      {"context_setup_ms", 1e3 * profile.contextSetup}};
        out.update(statisticsJson(totals));
        out["median_cpu_ms"] = 1e3 * nearestRank(cpus, 0.5);
        out["phases"] = phases;
        out["mean_checks"] = {{"solve", meanCountsJson(profile.runs, &ProfiledPlan::solve)},
                              {"simplification", meanCountsJson(profile.runs, &ProfiledPlan::simplification)},
                              {"revalidation", meanCountsJson(profile.runs, &ProfiledPlan::revalidation)}};
        out["per_run"] = perRun;
        return out.dump();
    }
} // namespace crplan
