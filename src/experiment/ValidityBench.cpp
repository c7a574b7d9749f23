#include "crplan/experiment/ValidityBench.hpp"

#include "crplan/base/ArmValidityChecker.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <ompl/base/ScopedState.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <thread>

namespace crplan
{
    namespace
    {
        using States = std::vector<ompl::base::ScopedState<>>;

        double threadCpuSeconds()
        {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
        }

        double median(std::vector<double> values)
        {
            std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
            return values[values.size() / 2];
        }

        /// One timed repeat: every thread checks its own states; returns the wall-clock seconds
        /// and adds each thread's CPU seconds to `cpu`, its valid count to `valid`.
        double timeRepeat(const ArmValidityChecker &checker, const std::vector<States> &states,
                          std::vector<double> &cpu, std::vector<std::size_t> &valid)
        {
            const auto start = std::chrono::steady_clock::now();
            std::vector<std::thread> pool;
            for (std::size_t t = 0; t < states.size(); ++t)
                pool.emplace_back(
                    [&, t]
                    {
                        const double t0 = threadCpuSeconds();
                        std::size_t count = 0;
                        for (const auto &state : states[t])
                            count += checker.isValid(state.get());
                        cpu[t] += threadCpuSeconds() - t0;
                        valid[t] += count;
                    });
            for (auto &thread : pool)
                thread.join();
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
    } // namespace

    nlohmann::ordered_json benchValidity(const ValidityBenchOptions &o)
    {
        const Scene scene = loadScene(o.scene);
        const auto space = std::make_shared<ShapeStateSpace>(scene.robot, scene.motionMode);
        const auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        const ArmValidityChecker checker(si, std::make_shared<CollisionWorld>(scene, BodyOptions{16, false, !o.fcl}));

        ompl::RNG rng(o.seed);
        std::vector<States> states(o.threads);
        for (auto &mine : states)
            for (unsigned i = 0; i < o.batch; ++i)
            {
                mine.emplace_back(space);
                space->fromShape(sampleShape(scene.robot, rng, scene.motionMode), mine.back().get());
            }

        std::vector<double> wall, cpu(o.threads, 0.0);
        std::vector<std::size_t> valid(o.threads, 0);
        for (unsigned r = 0; r < o.repeats; ++r)
            wall.push_back(timeRepeat(checker, states, cpu, valid));

        const double checks = double(o.batch) * o.threads;
        double cpuTotal = 0.0;
        std::size_t validTotal = 0;
        for (unsigned t = 0; t < o.threads; ++t)
        {
            cpuTotal += cpu[t];
            validTotal += valid[t];
        }
        return {{"kind", "validity"},
                {"scene", o.scene},
                {"robot", scene.robot.name()},
                {"sections", scene.robot.size()},
                {"obstacles", scene.obstacles.size()},
                {"collision", o.fcl ? "FCL" : "analytic (FCL for meshes)"},
                {"threads", o.threads},
                {"checks_per_repeat", checks},
                {"repeats", o.repeats},
                {"checks_per_second", checks / median(wall)},
                {"checks_per_cpu_second", checks * o.repeats / cpuTotal},
                {"valid_fraction", double(validTotal) / (checks * o.repeats)}};
    }
} // namespace crplan
