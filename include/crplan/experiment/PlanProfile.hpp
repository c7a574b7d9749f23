#pragma once
// Repeated plans of one scene in one process after one set-up, and where their time goes
// (`crplan perf --kind plan`, Python's crplan.perf_plan; issue #27, docs/planners.md §7): each run
// is one planScene call, as `crplan plan` makes after loading the scene, with its time split into
// disjoint phases measured on the planning thread.
#include "crplan/experiment/PlanRunner.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace crplan
{
    struct PlanProfileSettings
    {
        /// What each run plans; by default start → goal, without the waypoints (the figure of one
        /// query). OMPL's seed is the caller's: the runs draw one after the other from it.
        PlanRequest request{withoutWaypoints()};
        unsigned runs{20};

        static PlanRequest withoutWaypoints()
        {
            PlanRequest request;
            request.waypoints = false;
            return request;
        }
    };

    /// One plan's wall-clock time in disjoint phases (seconds) that add up to its total. The checks
    /// are those of the solve (goal sampling includes the checks of its samples, motion checks the
    /// states they evaluate); search is the rest of the solve. Checks a planner makes on threads of
    /// its own are search.
    struct PlanPhases
    {
        double setup{0.0};          ///< the planner made, each leg's problem, the planner's set-up
        double goalSampling{0.0};   ///< EndpointGoal::sampleGoal and its reference search
        double stateChecks{0.0};    ///< the planner's own state validity checks
        double motionChecks{0.0};   ///< certified motion checks (ArmMotionValidator)
        double search{0.0};         ///< the rest of solve()
        double simplification{0.0}; ///< PathSimplifier::simplifyMax, its motion checks included
        double revalidation{0.0};   ///< every state and motion of the path checked again
        double other{0.0};          ///< between those: goal distances, copying the path
    };

    /// The checks made in one stage of a plan, on the planning thread.
    struct CheckCounts
    {
        std::size_t goalSamples{0};  ///< sampleGoal and maxSampleCount calls
        std::size_t stateChecks{0};  ///< state checks outside goal sampling and motion checks
        std::size_t motionChecks{0};
        std::size_t evaluations{0};  ///< every state check and margin evaluation, nested ones included
    };

    struct ProfiledPlan
    {
        PlanStatus status{PlanStatus::Failed};
        bool valid{false};
        std::size_t states{0};
        std::size_t iterations{0};
        double total{0.0}; ///< seconds, wall clock: the whole planScene call
        double cpu{0.0};   ///< seconds of the planning thread's CPU time
        PlanPhases phases;
        CheckCounts solve, simplification, revalidation;
    };

    struct PlanProfile
    {
        std::string planner;
        double contextSetup{0.0}; ///< seconds, once: the scene's collision world and distance fields
        std::vector<ProfiledPlan> runs;

        /// The share of runs that ended exact (within the tolerance, re-validated).
        double successRate() const;
    };

    /// Nearest-rank quantile q ∈ (0, 1] of `values` (not empty): the smallest value with at least
    /// q·n of them at or below it (the median of 3 is the middle one, the p95 of 20 the 19th).
    double nearestRank(std::vector<double> values, double q);

    /// `settings.runs` plans of `scene` after one PlanningContext is made (InputError for runs 0 or
    /// an unknown planner before it is, for bad parameters at the first run).
    PlanProfile profilePlan(Scene scene, const PlanProfileSettings &settings, PlanningOptions options = {});

    /// The profile as JSON text (perf --kind plan --json; Python's perf_plan reads it): medians, p95
    /// and means in milliseconds of the total and of each phase, the mean checks per stage, and
    /// every run.
    std::string planProfileJson(const PlanProfile &profile);
} // namespace crplan
