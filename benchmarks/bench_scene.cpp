// Cost of reading the bundled scenes and of the exact geometry behind `crplan voxelize` and the
// by-construction scene checks.
#include "crplan/collision/BodyClearance.hpp"
#include "crplan/collision/PointObstacleDistance.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/collision/Voxelizer.hpp"

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

namespace
{
    using namespace crplan;

    void LoadScene(benchmark::State &loop, const char *file)
    {
        const std::string path = bundledFile(file);
        for (auto _ : loop)
            benchmark::DoNotOptimize(loadScene(path));
    }
    BENCHMARK_CAPTURE(LoadScene, pipe, "octarm6_pipe.yaml")->Unit(benchmark::kMicrosecond);
    BENCHMARK_CAPTURE(LoadScene, rubble, "octarm6_rubble.yaml")->Unit(benchmark::kMicrosecond);
    BENCHMARK_CAPTURE(LoadScene, geb079, "octarm6_geb079.yaml")->Unit(benchmark::kMillisecond);

    /// One signed distance per obstacle of the rubble scene, from points around the arm.
    void RubbleSignedDistance(benchmark::State &loop)
    {
        const Scene scene = loadScene(bundledFile("octarm6_rubble.yaml"));
        const Eigen::Vector3d point(5, -30, 60);
        for (auto _ : loop)
            for (const Obstacle &o : scene.obstacles)
                benchmark::DoNotOptimize(signedDistance(o, point));
        loop.SetItemsProcessed(loop.iterations() * std::int64_t(scene.obstacles.size()));
    }
    BENCHMARK(RubbleSignedDistance);

    /// The full by-construction check of one configuration (55 samples × every obstacle).
    void BodyContact(benchmark::State &loop, const char *file)
    {
        const Scene scene = loadScene(bundledFile(file));
        for (auto _ : loop)
            benchmark::DoNotOptimize(findBodyContact(scene.robot, scene.obstacles, scene.goal.shape, 0.0));
    }
    BENCHMARK_CAPTURE(BodyContact, rubble, "octarm6_rubble.yaml")->Unit(benchmark::kMicrosecond);
    BENCHMARK_CAPTURE(BodyContact, geb079, "octarm6_geb079.yaml")->Unit(benchmark::kMicrosecond);

    void VoxelizePipe(benchmark::State &loop)
    {
        const Scene scene = loadScene(bundledFile("octarm6_pipe.yaml"));
        const double resolution = double(loop.range(0)) / 10.0;
        for (auto _ : loop)
            benchmark::DoNotOptimize(voxelize(scene.obstacles, scene.bounds(), resolution));
    }
    BENCHMARK(VoxelizePipe)->Arg(20)->Arg(10)->Arg(5)->Unit(benchmark::kMillisecond);
} // namespace
