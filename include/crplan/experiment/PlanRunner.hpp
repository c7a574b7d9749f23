#pragma once
// Planning a scene leg by leg (start → each waypoint → goal) with any registered planner, then
// re-validating the whole path state by state and motion by motion.
#include "crplan/base/PlanningContext.hpp"

#include <map>
#include <string>
#include <vector>

namespace crplan
{
    enum class PlanStatus
    {
        Exact,       ///< the last configuration is within the goal tolerance and the path re-validates
        Approximate, ///< a valid path that ends outside the goal tolerance
        Failed       ///< no path, or a path that does not re-validate
    };

    const char *toString(PlanStatus status);

    struct PlanRequest
    {
        std::string planner;
        std::map<std::string, std::string> parameters;
        double timePerLeg{5.0}; ///< seconds, at most maxTimeLimit (crplan/base/TimeLimit.hpp)
        bool waypoints{true};   ///< plan through the scene's waypoints
        bool simplify{true};    ///< shortcut sampling planners' paths (deterministic: simplifyMax)
        PathObjective objective{PathObjective::PathLength}; ///< what optimising planners minimise
    };

    struct LegResult
    {
        std::string target; ///< "waypoints[0]", "goal"
        PlanStatus status{PlanStatus::Failed};
        std::size_t states{0};
        double time{0.0};
        double goalDistance{0.0}; ///< to this leg's target
        std::size_t iterations{0};
        std::string stop; ///< the potential planners' stop rule (PotentialPlanner::stopReason); empty for others
    };

    struct PlanResult
    {
        std::string planner;
        PlanStatus status{PlanStatus::Failed};
        std::vector<Shape> path; ///< every configuration, start first
        std::vector<LegResult> legs;
        double time{0.0};      ///< seconds, set-up and every leg
        double setupTime{0.0}; ///< seconds in the planner's set-up (the distance fields: PotentialPlanner::setup)
        double goalDistance{0.0}; ///< last configuration to the scene's goal
        std::size_t iterations{0};
        bool valid{false}; ///< every state and motion of `path` re-validated
        std::string invalidReason;
    };

    /// The stages of planScene, in the order a leg passes them; Other is the glue between them.
    enum class PlanStage
    {
        Setup,      ///< making the planner, each leg's problem and the planner's set-up
        Solve,      ///< the planner's solve()
        Simplify,   ///< shortcutting a sampling planner's path
        Revalidate, ///< re-validating the whole path
        Other
    };

    /// Told by planScene what it is doing, on the thread that plans (experiment/PlanProfile's
    /// phase clock). A stage lasts from its enter() to the next.
    class PlanObserver
    {
    public:
        virtual ~PlanObserver() = default;
        virtual void enter(PlanStage stage) = 0;
        /// Each leg's problem, before the planner sees it (the observer may replace its goal).
        virtual void problemMade(ompl::base::ProblemDefinition &problem) = 0;
    };

    /// Plans `context`'s scene. Legs: greedy-style planners start each leg wherever the previous one
    /// stopped; a leg without any path ends the plan (status Failed).
    PlanResult planScene(const PlanningContextPtr &context, const PlanRequest &request,
                         PlanObserver *observer = nullptr);

    /// Re-validates a path: every state valid, every consecutive motion valid. Returns an empty
    /// string when valid, else what failed.
    std::string revalidate(const PlanningContext &context, const std::vector<Shape> &path);
} // namespace crplan
