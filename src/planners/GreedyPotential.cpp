#include "crplan/planners/GreedyPotential.hpp"

namespace crplan
{
    GreedyPotential::GreedyPotential(const ompl::base::SpaceInformationPtr &si)
        : PotentialPlanner(si, "greedy_potential", {})
    {
        addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
        addPlannerProgressProperty("evaluations INTEGER", [this] { return std::to_string(evaluations_); });
    }

    void GreedyPotential::clear()
    {
        PotentialPlanner::clear();
        iterations_ = evaluations_ = 0;
    }

    ompl::base::PlannerStatus GreedyPotential::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        const PotentialProblem problem = potentialProblem(space_, *pdef_, getName());
        const CollisionWorld &obstacles = world();
        const auto obstacle = obstacleTermFor(obstacles, settings_);
        const PotentialField field(space_.robot(), problem.goal, *obstacle, settings_.potential,
                                   obstacles.options().samplesPerSection);
        const EndpointLattice lattice = latticeFor(space_, settings_, Neighbourhood::Full);
        GreedyOptions options;
        options.maxIterations = settings_.maxIterations;
        options.threads = settings_.threads;
        options.motionValid = motionCheck();
        const GreedyResult walk = greedyWalk(field, lattice, problem.start, options, [&ptc] { return bool(ptc); });
        lastStop_ = walk.stop;
        stopReason_ = toString(walk.stop);
        iterations_ = walk.path.size();
        evaluations_ = walk.evaluations;
        std::vector<const Candidate *> configurations;
        for (const Candidate &c : walk.path)
            configurations.push_back(&c);
        OMPL_INFORM("%s: %zu configurations, stopped by %s", getName().c_str(), walk.path.size(), toString(walk.stop));
        return report(configurations, field, problem);
    }
} // namespace crplan
