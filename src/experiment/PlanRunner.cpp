#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/core/ConfigurationDistances.hpp"

#include "crplan/base/EndpointGoal.hpp"
#include "crplan/base/TimeLimit.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/planners/PotentialPlanner.hpp"
#include "crplan/potential/Potentials.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Time.h>

namespace crplan
{
    const char *toString(PlanStatus status)
    {
        switch (status)
        {
        case PlanStatus::Exact:
            return "exact";
        case PlanStatus::Approximate:
            return "approximate";
        case PlanStatus::Failed:
            return "failed";
        }
        return "unknown";
    }

    namespace
    {
        struct Target
        {
            std::string name;
            const SceneConfiguration *config;
        };

        std::vector<Target> targetsOf(const Scene &scene, bool waypoints)
        {
            std::vector<Target> targets;
            if (waypoints)
                for (std::size_t i = 0; i < scene.waypoints.size(); ++i)
                    targets.push_back({"waypoints[" + std::to_string(i) + "]", &scene.waypoints[i]});
            targets.push_back({"goal", &scene.goal});
            return targets;
        }

        /// The planner's own iteration count when it reports one, else the size of its graph.
        std::size_t iterationsOf(const ompl::base::Planner &planner)
        {
            const auto &properties = planner.getPlannerProgressProperties();
            for (const char *key : {"iterations INTEGER", "expansions INTEGER"})
                if (auto it = properties.find(key); it != properties.end())
                    return std::stoul(it->second());
            ompl::base::PlannerData data(planner.getSpaceInformation());
            planner.getPlannerData(data);
            return data.numVertices();
        }

        double goalDistanceOf(const Scene &scene, const Shape &shape, const Points &goal)
        {
            const Points xyz = forwardKinematics(scene.robot, shape);
            return endpointDistanceSum(xyz.data(), goal.data(), goal.size());
        }
    } // namespace

    std::string revalidate(const PlanningContext &context, const std::vector<Shape> &path)
    {
        const auto &si = context.spaceInformation();
        ompl::base::ScopedState<> a(si), b(si);
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            context.space()->fromShape(path[i], b.get());
            if (!si->isValid(b.get()))
                return "state " + std::to_string(i) + " is invalid";
            if (i > 0 && !si->checkMotion(a.get(), b.get()))
                return "motion " + std::to_string(i - 1) + " -> " + std::to_string(i) + " is invalid";
            a = b;
        }
        return {};
    }

    PlanResult planScene(const PlanningContextPtr &context, const PlanRequest &request, PlanObserver *observer)
    {
        const auto enter = [observer](PlanStage stage)
        {
            if (observer != nullptr)
                observer->enter(stage);
        };
        enter(PlanStage::Setup);
        checkTimeLimit(request.timePerLeg, "time per leg");
        const Scene &scene = context->scene();
        const auto &si = context->spaceInformation();
        const ompl::base::PlannerPtr planner = makePlanner(request.planner, si);
        setPlannerParameters(*planner, request.parameters);

        PlanResult result;
        result.planner = request.planner;
        result.path.push_back(scene.start.shape);
        const ompl::time::point started = ompl::time::now();
        bool setUp = false;
        for (const Target &target : targetsOf(scene, request.waypoints))
        {
            enter(PlanStage::Setup);
            LegResult leg;
            leg.target = target.name;
            const ompl::base::ProblemDefinitionPtr pdef = context->problem(result.path.back(), target.config->xyz, request.objective);
            if (observer != nullptr)
                observer->problemMade(*pdef);
            planner->clear();
            planner->setProblemDefinition(pdef);
            if (!setUp)
            {
                // Before the leg's timer: what set-up costs (building distance fields) is no leg's time.
                const ompl::time::point setupStart = ompl::time::now();
                planner->setup();
                result.setupTime = ompl::time::seconds(ompl::time::now() - setupStart);
                setUp = true;
            }
            enter(PlanStage::Solve);
            const ompl::time::point legStart = ompl::time::now();
            // Not solve(seconds): from 1 s on, OMPL polls the clock on a thread of its own, which is
            // started for every leg and joined only when its 1 ms sleep ends (up to 1 ms of wall clock
            // per leg, issue #27). Reading the clock at each check costs tens of nanoseconds.
            const ompl::base::PlannerStatus status =
                planner->solve(ompl::base::timedPlannerTerminationCondition(request.timePerLeg));
            leg.time = ompl::time::seconds(ompl::time::now() - legStart);
            enter(PlanStage::Other);
            leg.iterations = iterationsOf(*planner);
            if (const auto *potential = dynamic_cast<const PotentialPlanner *>(planner.get()))
                leg.stop = potential->stopReason();
            result.iterations += leg.iterations;
            const auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
            if (!status || !path || path->getStateCount() == 0)
            {
                result.legs.push_back(leg);
                result.status = PlanStatus::Failed;
                break;
            }
            if (request.simplify && plannerEntry(request.planner).kind == PlannerKind::Sampling)
            {
                enter(PlanStage::Simplify);
                ompl::geometric::PathSimplifier(si, pdef->getGoal()).simplifyMax(*path);
                enter(PlanStage::Other);
            }
            leg.states = path->getStateCount();
            for (std::size_t i = 1; i < path->getStateCount(); ++i)
                result.path.push_back(context->space()->toShape(path->getState(i)));
            leg.goalDistance = goalDistanceOf(scene, result.path.back(), target.config->xyz);
            leg.status = leg.goalDistance <= scene.goalTolerance ? PlanStatus::Exact : PlanStatus::Approximate;
            result.legs.push_back(leg);
        }
        result.time = ompl::time::seconds(ompl::time::now() - started);
        result.goalDistance = goalDistanceOf(scene, result.path.back(), scene.goal.xyz);
        enter(PlanStage::Revalidate);
        result.invalidReason = revalidate(*context, result.path);
        enter(PlanStage::Other);
        result.valid = result.invalidReason.empty();
        const bool finished = result.legs.size() == targetsOf(scene, request.waypoints).size() &&
                              result.legs.back().status != PlanStatus::Failed;
        if (!finished || !result.valid)
            result.status = PlanStatus::Failed;
        else
            result.status = result.goalDistance <= scene.goalTolerance ? PlanStatus::Exact : PlanStatus::Approximate;
        return result;
    }
} // namespace crplan
