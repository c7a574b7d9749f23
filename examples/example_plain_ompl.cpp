// A potential planner from plain OMPL (docs/planners.md §5, docs/architecture.md §4): no scene file,
// no PlanningContext, no crplan command-line code. It builds the thesis' pipe problem itself
// (docs/experiment.md: OctArm VI, the pipe along x through (0, −30, 80), the goal without the
// waypoint), solves it with BestFirstPotential through ompl::geometric::SimpleSetup, re-checks the
// path, and runs a tiny ompl::tools::Benchmark of GreedyPotential against RRTConnect.
//
//   example_plain_ompl <robot.yaml> [benchmark.log]
//
// Exits 0 when everything worked, 1 when something failed, 2 on bad arguments.
#include "crplan/base/ArmMotionValidator.hpp"
#include "crplan/base/ArmValidityChecker.hpp"
#include "crplan/base/EndpointGoal.hpp"
#include "crplan/base/ShapeStateSpace.hpp"
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/planners/BestFirstPotential.hpp"
#include "crplan/planners/GreedyPotential.hpp"
#include "crplan/scene/RobotLoader.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    /// The thesis' pipe: a 6-inch PVC pipe lying across the arm's way, without end (docs/experiment.md).
    crplan::Obstacle thesisPipe()
    {
        crplan::Obstacle pipe;
        pipe.type = crplan::Obstacle::Type::Cylinder;
        pipe.name = "pipe";
        pipe.center = {0.0, -30.0, 80.0};
        pipe.axis = Eigen::Vector3d::UnitX();
        pipe.radius = 8.5;
        pipe.length = std::numeric_limits<double>::infinity();
        return pipe;
    }

    /// A CollisionWorld is built from a Scene, of which it reads the robot and the obstacles only.
    std::shared_ptr<const crplan::CollisionWorld> pipeWorld(const crplan::Robot &robot)
    {
        const crplan::Scene scene{"", robot, crplan::MotionMode::Spatial, {thesisPipe()}, {}, {}, {}, {}};
        return std::make_shared<const crplan::CollisionWorld>(scene);
    }

    /// The whole problem in OMPL terms: ShapeStateSpace, ArmValidityChecker, ArmMotionValidator
    /// (certified motions, as crplan plans), the straight start and the thesis' goal end-points within 15.
    og::SimpleSetupPtr pipeProblem(const crplan::Robot &robot)
    {
        const auto space = std::make_shared<crplan::ShapeStateSpace>(robot);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        const ob::SpaceInformationPtr &si = ss->getSpaceInformation();
        si->setStateValidityChecker(std::make_shared<crplan::ArmValidityChecker>(si, pipeWorld(robot)));
        si->setMotionValidator(std::make_shared<crplan::ArmMotionValidator>(si));

        // Straight sections s = 30, 30, 35: end-points (0, 0, 30), (0, 0, 66), (0, 0, 107).
        ob::ScopedState<> start(space);
        space->fromShape(crplan::Shape{{30.0, 0.0, 0.0}, {30.0, 0.0, 0.0}, {35.0, 0.0, 0.0}}, start.get());
        ss->setStartState(start);
        const crplan::Points goal{{0.0, -3.0, 35.0}, {0.0, -29.0, 58.0}, {0.0, -65.0, 81.0}};
        ss->setGoal(std::make_shared<crplan::EndpointGoal>(si, goal, 15.0));
        return ss;
    }

    /// Every state valid, and PathGeometric::check() (states and the motions between them).
    bool recheck(const og::SimpleSetup &ss)
    {
        const og::PathGeometric &path = ss.getSolutionPath();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            if (!ss.getSpaceInformation()->isValid(path.getState(i)))
            {
                std::cout << "  state " << i << " is invalid\n";
                return false;
            }
        const bool checked = path.check();
        std::cout << "  re-checked: " << path.getStateCount() << " states valid, PathGeometric::check() "
                  << (checked ? "passed" : "FAILED") << "\n";
        return checked;
    }

    bool planWithBestFirst(og::SimpleSetup &ss)
    {
        ss.setPlanner(std::make_shared<crplan::BestFirstPotential>(ss.getSpaceInformation()));
        const ob::PlannerStatus status = ss.solve(60.0); // the search ends by itself in about a second
        if (!ss.haveSolutionPath())
        {
            std::cout << "best_first_potential: " << status.asString() << ", no path\n";
            return false;
        }
        const og::PathGeometric &path = ss.getSolutionPath();
        double distance = 0.0; // Σ_i ‖e_i − g_i‖ of the last state (EndpointGoal)
        ss.getGoal()->isSatisfied(path.getState(path.getStateCount() - 1), &distance);
        std::cout << "best_first_potential: " << status.asString() << ", " << path.getStateCount()
                  << " states, end-point distance sum to the goal " << distance << "\n";
        return status == ob::PlannerStatus::EXACT_SOLUTION && recheck(ss);
    }

    /// "exact", "approximate" (an honest best effort, docs/planners.md §2) or "no path". OMPL's
    /// benchmark log calls only exact solutions "solved".
    std::string outcomeOf(const ompl::tools::Benchmark::RunProperties &run)
    {
        if (run.at("solved BOOLEAN") == "1")
            return "exact";
        return run.at("approximate solution BOOLEAN") == "1" ? "approximate" : "no path";
    }

    /// One run each: a run that ended without any path (not even an approximate one) fails.
    bool benchmark(og::SimpleSetup &ss, const std::string &log)
    {
        ompl::tools::Benchmark benchmark(ss, "plain_ompl");
        benchmark.addPlannerAllocator([](const ob::SpaceInformationPtr &si)
                                      { return std::make_shared<crplan::GreedyPotential>(si); });
        benchmark.addPlannerAllocator([](const ob::SpaceInformationPtr &si)
                                      { return std::make_shared<og::RRTConnect>(si); });
        // No shortcutting: a potential planner's lattice path is its result (docs/planners.md §5).
        benchmark.benchmark(ompl::tools::Benchmark::Request(2.0 /* s */, 1024.0 /* MB */, 1 /* run */, 0.5,
                                                            false /* progress */, false /* console file */,
                                                            false /* simplify */));
        bool ok = benchmark.saveResultsToFile(log.c_str());
        std::cout << "benchmark log: " << log << (ok ? "" : " (NOT written)") << "\n";
        const auto &planners = benchmark.getRecordedExperimentData().planners;
        ok = ok && planners.size() == 2;
        for (const auto &planner : planners)
        {
            if (planner.runs.size() != 1)
            {
                std::cout << "  " << planner.name << ": " << planner.runs.size() << " runs recorded\n";
                ok = false;
                continue;
            }
            const std::string outcome = outcomeOf(planner.runs[0]);
            std::cout << "  " << planner.name << ": " << outcome << ", " << planner.runs[0].at("time REAL") << " s\n";
            ok = ok && outcome != "no path";
        }
        return ok;
    }
} // namespace

int main(int argc, char **argv)
{
    if (argc < 2 || argc > 3)
    {
        std::cerr << "usage: " << argv[0] << " <robot.yaml> [benchmark.log]\n";
        return 2;
    }
    const std::string log =
        argc == 3 ? argv[2] : (std::filesystem::temp_directory_path() / "example_plain_ompl.log").string();
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1); // RRTConnect's draws, before any RNG exists
    try
    {
        const crplan::Robot robot = crplan::loadRobot(argv[1]);
        std::cout << "robot '" << robot.name() << "', " << robot.size() << " sections; the thesis' pipe\n";
        const og::SimpleSetupPtr ss = pipeProblem(robot);
        const bool planned = planWithBestFirst(*ss);
        const bool benchmarked = benchmark(*ss, log);
        std::cout << (planned && benchmarked ? "all checks passed" : "FAILED") << "\n";
        return planned && benchmarked ? 0 : 1;
    }
    catch (const std::exception &e)
    {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
