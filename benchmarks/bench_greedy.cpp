// One greedy potential-planner iteration (docs/planners.md: evaluate and score every lattice candidate,
// choose) on the thesis pipe scene, over the first iterations of the walk from its start toward
// its waypoint: spatial (19,683 candidates) and planar (729), the prefix-tree evaluation and the
// straightforward per-candidate one, 1 and 2 threads. Targets: ≤ 2 ms spatial, ≤ 0.1 ms planar.
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/base/PlanningContext.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/planners/GreedyWalk.hpp"
#include "crplan/planners/PotentialPlannerSettings.hpp"

#include <benchmark/benchmark.h>

namespace
{
    using namespace crplan;

    constexpr std::size_t kIterations = 20;

    /// Args: 0 spatial / 1 planar, threads, 0 prefix tree / 1 per candidate.
    void GreedyStep(benchmark::State &state)
    {
        const auto context = std::make_shared<PlanningContext>(loadScene(bundledFile("octarm6_pipe.yaml")));
        const Scene &scene = context->scene();
        PotentialPlannerSettings settings; // the planner's defaults
        settings.neighbourhood = state.range(0) == 0 ? "full" : "planar_yz";
        const EndpointLattice lattice = latticeFor(*context->space(), settings, Neighbourhood::Full);
        const auto obstacle = obstacleTermFor(context->world(), settings);
        const PotentialField field(scene.robot, scene.waypoints.front().xyz, *obstacle, settings.potential);
        const Candidate start{scene.start.xyz, scene.start.shape, true};
        GreedyOptions options;
        options.maxIterations = kIterations;
        options.threads = unsigned(state.range(1));
        options.evaluation =
            state.range(2) == 0 ? NeighbourhoodEvaluation::PrefixTree : NeighbourhoodEvaluation::PerCandidate;
        const std::size_t iterations = greedyWalk(field, lattice, start, options).path.size();
        for (auto _ : state)
            benchmark::DoNotOptimize(greedyWalk(field, lattice, start, options).path.data());
        state.counters["per_iteration"] = benchmark::Counter(
            double(iterations), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
        state.counters["candidates"] = double(lattice.size());
    }
    BENCHMARK(GreedyStep)
        ->ArgNames({"planar", "threads", "per_candidate"})
        ->ArgsProduct({{0, 1}, {1, 2}, {0, 1}})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
} // namespace
