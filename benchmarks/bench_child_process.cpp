// The price of running each benchmark run in a child process (experiment/detail/ChildProcess.hpp):
// fork, a trivial child, reaping it, with a scene's planning context resident in the parent (a larger
// heap makes fork copy more page tables).
#include "crplan/base/PlanningContext.hpp"
#include "crplan/experiment/detail/ChildProcess.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <benchmark/benchmark.h>

namespace
{
    using namespace crplan;

    void ChildRoundTrip(benchmark::State &loop, const char *file)
    {
        const PlanningContext context(loadScene(bundledFile(file)));
        for (auto _ : loop)
            benchmark::DoNotOptimize(detail::runInChild([] { return std::string("done"); }, {10.0, 1024.0}));
    }
    BENCHMARK_CAPTURE(ChildRoundTrip, pipe, "octarm6_pipe.yaml")->Unit(benchmark::kMillisecond);
    BENCHMARK_CAPTURE(ChildRoundTrip, geb079, "octarm6_geb079.yaml")->Unit(benchmark::kMillisecond);
} // namespace
