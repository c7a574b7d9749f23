#include "crplan/experiment/GreedyStepBench.hpp"

#include "crplan/base/PlanningContext.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/planners/GreedyWalk.hpp"
#include "crplan/planners/PotentialPlannerSettings.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace crplan
{
    namespace
    {
        double processCpuSeconds()
        {
            timespec t{};
            clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
            return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
        }

        double wallSeconds()
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        }

        double medianInterval(const std::vector<double> &stamps)
        {
            std::vector<double> intervals;
            for (std::size_t i = 1; i < stamps.size(); ++i)
                intervals.push_back(stamps[i] - stamps[i - 1]);
            std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
            return intervals[intervals.size() / 2];
        }

        /// Mean share of each iteration's candidates that the previous iteration also evaluated
        /// (what a cache of raw potentials by lattice coordinates could reuse): per coordinate
        /// that moved by one step, 2 of its 3 offsets recur. Product neighbourhoods only.
        double meanOverlap(const EndpointLattice &lattice, const Candidate &start, const std::vector<Candidate> &path)
        {
            const Eigen::Matrix3d &axes = lattice.axes();
            double sum = 0.0;
            const Points *previous = &start.xyz;
            for (const Candidate &c : path)
            {
                double share = 1.0;
                for (std::size_t i = 0; i < c.xyz.size(); ++i)
                {
                    const Eigen::Vector3d steps = axes.transpose() * (c.xyz[i] - (*previous)[i]) / lattice.step();
                    for (int j = 0; j < 3; ++j)
                        share *= (3.0 - std::min(3.0, std::round(std::abs(steps[j])))) / 3.0;
                }
                sum += share;
                previous = &c.xyz;
            }
            return path.empty() ? 0.0 : sum / double(path.size());
        }
    } // namespace

    nlohmann::ordered_json benchGreedyStep(const GreedyStepBenchOptions &o)
    {
        const auto context = std::make_shared<PlanningContext>(loadScene(o.scene));
        const Scene &scene = context->scene();
        // The greedy planner's defaults, walking the scene's first leg.
        PotentialPlannerSettings settings;
        settings.neighbourhood = o.neighbourhood;
        const EndpointLattice lattice = latticeFor(*context->space(), settings, Neighbourhood::Full);
        const auto obstacle = obstacleTermFor(context->world(), settings);
        const Points &target = scene.waypoints.empty() ? scene.goal.xyz : scene.waypoints.front().xyz;
        const PotentialField field(scene.robot, target, *obstacle, settings.potential,
                                   context->options().body.samplesPerSection);
        Candidate start;
        start.xyz = scene.start.xyz;
        start.shape = scene.start.shape;
        start.valid = true;

        GreedyOptions options;
        options.maxIterations = o.iterations;
        options.threads = o.threads;
        options.evaluation =
            o.perCandidate ? NeighbourhoodEvaluation::PerCandidate : NeighbourhoodEvaluation::PrefixTree;
        // The walk asks whether to stop at the start of every iteration: time stamps between
        // those calls (and the walk's end) time one iteration each.
        std::vector<double> wall, cpu;
        const auto stamp = [&]
        {
            wall.push_back(wallSeconds());
            cpu.push_back(processCpuSeconds());
        };
        const GreedyResult walk = greedyWalk(field, lattice, start, options,
                                             [&]
                                             {
                                                 stamp();
                                                 return false;
                                             });
        stamp();
        nlohmann::ordered_json overlap; // null for the axis neighbourhood
        if (lattice.variantsPerSection() > 0)
            overlap = meanOverlap(lattice, start, walk.path);
        return {{"kind", "greedy-step"},
                {"scene", o.scene},
                {"neighbourhood", toString(lattice.neighbourhood())},
                {"candidates", lattice.size()},
                {"evaluation", o.perCandidate ? "per-candidate" : "prefix-tree"},
                {"threads", walk.workers},
                {"iterations", wall.size() - 1},
                {"stop", toString(walk.stop)},
                {"clock", "wall (median_ms); CPU of all threads (median_cpu_ms; a worker that stays awake "
                          "between iterations is accounted at the kernel's ticks, so this can undercount)"},
                {"median_ms", 1e3 * medianInterval(wall)},
                {"median_cpu_ms", 1e3 * medianInterval(cpu)},
                {"mean_overlap_with_previous", overlap}};
    }
} // namespace crplan
