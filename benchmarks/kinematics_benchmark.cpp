// Forward and inverse kinematics (docs/kinematics.md §2-5) per call and per section, for the OctArm VI's
// sections repeated to 1, 3 and 6. Targets: FK <= 100 ns/section, IK <= 150 ns/section.
#include "crplan/core/Kinematics.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/base/ShapeSampling.hpp"

#include <benchmark/benchmark.h>

namespace
{
    using namespace crplan;

    /// Limit-valid configurations and their end-points, cycled through so that neither the branch
    /// predictor nor the cache sees one configuration over and over (1024 fit in L2).
    struct Workload
    {
        static constexpr std::size_t configurations = 1024;

        Robot robot;
        std::vector<Shape> shapes;
        std::vector<Points> endpoints;

        explicit Workload(std::size_t sections)
            : robot(withSectionsRepeated(loadRobot(bundledFile("robots/octarm6.yaml")), sections))
        {
            ompl::RNG rng(1);
            for (std::size_t i = 0; i < configurations; ++i)
            {
                shapes.push_back(sampleShape(robot, rng));
                endpoints.push_back(forwardKinematics(robot, shapes.back()));
            }
        }
    };

    /// Reports time per section next to time per call.
    void countSections(benchmark::State &state, std::size_t sections)
    {
        state.counters["per_section"] = benchmark::Counter(
            double(sections), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    }

    void forwardKinematicsBenchmark(benchmark::State &state)
    {
        const Workload w(std::size_t(state.range(0)));
        Points out(w.robot.size());
        std::size_t i = 0;
        for (auto _ : state)
        {
            forwardKinematics(w.robot, w.shapes[i].data(), out.data());
            benchmark::DoNotOptimize(out.data());
            benchmark::ClobberMemory();
            i = (i + 1) % Workload::configurations;
        }
        countSections(state, w.robot.size());
    }

    void inverseKinematicsBenchmark(benchmark::State &state)
    {
        const Workload w(std::size_t(state.range(0)));
        Shape out(w.robot.size());
        std::size_t i = 0;
        for (auto _ : state)
        {
            const IkFailure failure = inverseKinematics(w.robot, w.endpoints[i].data(), out.data());
            benchmark::DoNotOptimize(failure);
            benchmark::DoNotOptimize(out.data());
            benchmark::ClobberMemory();
            i = (i + 1) % Workload::configurations;
        }
        countSections(state, w.robot.size());
    }
} // namespace

BENCHMARK(forwardKinematicsBenchmark)->Name("ForwardKinematics")->ArgName("sections")->Arg(1)->Arg(3)->Arg(6);
BENCHMARK(inverseKinematicsBenchmark)->Name("InverseKinematics")->ArgName("sections")->Arg(1)->Arg(3)->Arg(6);
