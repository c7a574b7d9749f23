// Per-call cost of the two state spaces' hot operations on the thesis robot (OctArm VI, docs/kinematics.md §1):
// what planners pay per nearest-neighbour distance, per interpolated motion-check point and per sample.
#include "crplan/base/EndpointStateSpace.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/base/ShapeStateSpace.hpp"

#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>

#include <memory>

namespace
{
    using namespace crplan;

    template <class Space> std::shared_ptr<Space> octarmSpace()
    {
        auto space = std::make_shared<Space>(loadRobot(bundledFile("robots/octarm6.yaml")));
        space->setup();
        return space;
    }

    template <class Space> void Distance(benchmark::State &loop)
    {
        const auto space = octarmSpace<Space>();
        const auto sampler = space->allocDefaultStateSampler();
        ompl::base::ScopedState<Space> a(space), b(space);
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        for (auto _ : loop)
            benchmark::DoNotOptimize(space->distance(a.get(), b.get()));
    }

    template <class Space> void Interpolate(benchmark::State &loop)
    {
        const auto space = octarmSpace<Space>();
        const auto sampler = space->allocDefaultStateSampler();
        ompl::base::ScopedState<Space> a(space), b(space), m(space);
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        for (auto _ : loop)
        {
            space->interpolate(a.get(), b.get(), 0.37, m.get());
            benchmark::ClobberMemory();
        }
    }

    template <class Space> void SampleUniform(benchmark::State &loop)
    {
        const auto space = octarmSpace<Space>();
        const auto sampler = space->allocDefaultStateSampler();
        ompl::base::ScopedState<Space> s(space);
        for (auto _ : loop)
        {
            sampler->sampleUniform(s.get());
            benchmark::ClobberMemory();
        }
    }

    template <class Space> void SampleUniformNear(benchmark::State &loop)
    {
        const auto space = octarmSpace<Space>();
        const auto sampler = space->allocDefaultStateSampler();
        ompl::base::ScopedState<Space> centre(space), s(space);
        sampler->sampleUniform(centre.get());
        for (auto _ : loop)
        {
            sampler->sampleUniformNear(s.get(), centre.get(), 5.0);
            benchmark::ClobberMemory();
        }
    }

    void ShapeTipProjection(benchmark::State &loop)
    {
        const auto space = octarmSpace<ShapeStateSpace>();
        const auto projection = space->getDefaultProjection();
        ompl::base::ScopedState<ShapeStateSpace> s(space);
        space->allocDefaultStateSampler()->sampleUniform(s.get());
        Eigen::VectorXd out(projection->getDimension());
        for (auto _ : loop)
        {
            projection->project(s.get(), out);
            benchmark::DoNotOptimize(out.data());
        }
    }
} // namespace

BENCHMARK_TEMPLATE(Distance, crplan::ShapeStateSpace);
BENCHMARK_TEMPLATE(Distance, crplan::EndpointStateSpace);
BENCHMARK_TEMPLATE(Interpolate, crplan::ShapeStateSpace);
BENCHMARK_TEMPLATE(Interpolate, crplan::EndpointStateSpace);
BENCHMARK_TEMPLATE(SampleUniform, crplan::ShapeStateSpace);
BENCHMARK_TEMPLATE(SampleUniform, crplan::EndpointStateSpace);
BENCHMARK_TEMPLATE(SampleUniformNear, crplan::ShapeStateSpace);
BENCHMARK_TEMPLATE(SampleUniformNear, crplan::EndpointStateSpace);
BENCHMARK(ShapeTipProjection);
