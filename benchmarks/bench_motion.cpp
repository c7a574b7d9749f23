// Motion checks per second through the SpaceInformation's motion validator (docs/motion-model.md §4:
// certified motions) on every bundled scene, in both motion models: RRT-like motions from a random
// valid state toward a random state, at most 20% of the space's extent long (RRTConnect's default
// range). The same draws in any build with the same API, so a landed build can be compared in one run.
#include "crplan/base/PlanningContext.hpp"
#include "crplan/experiment/detail/CountingValidityChecker.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <map>
#include <memory>
#include <vector>

namespace
{
    using namespace crplan;

    const char *const scenes[] = {"octarm6_pipe.yaml", "octarm6_pipe_planar.yaml", "octarm6_pipe_octomap.yaml",
                                  "octarm6_geb079.yaml", "octarm6_rubble.yaml"};

    /// A scene's planning context and 512 motions (pairs of states) drawn once.
    struct Motions
    {
        Motions(const char *file, ShapeInterpolation interpolation)
        {
            Scene scene = loadScene(bundledFile(file));
            scene.interpolation = interpolation;
            // Certification itself: the memo would answer the cycle's repeats (the same 512 motions).
            PlanningOptions options;
            options.rememberMotions = false;
            context = std::make_shared<PlanningContext>(std::move(scene), options);
            const auto &si = context->spaceInformation();
            const auto sampler = si->allocStateSampler();
            const double range = 0.2 * si->getMaximumExtent();
            ompl::base::ScopedState<> target(si);
            while (from.size() < 512)
            {
                ompl::base::ScopedState<> a(si), b(si);
                sampler->sampleUniform(a.get());
                if (!si->isValid(a.get()))
                    continue;
                sampler->sampleUniform(target.get());
                const double d = si->distance(a.get(), target.get());
                si->getStateSpace()->interpolate(a.get(), target.get(), d > range ? range / d : 1.0, b.get());
                from.push_back(a);
                to.push_back(b);
            }
        }

        std::shared_ptr<PlanningContext> context;
        std::vector<ompl::base::ScopedState<>> from, to;
    };

    const Motions &motions(int scene, ShapeInterpolation interpolation)
    {
        static std::map<std::pair<int, int>, std::unique_ptr<Motions>> built;
        auto &slot = built[{scene, int(interpolation)}];
        if (!slot)
        {
            ompl::RNG::setSeed(1); // the same draws in every build (a warning after the first)
            slot = std::make_unique<Motions>(scenes[scene], interpolation);
        }
        return *slot;
    }

    void MotionChecks(benchmark::State &state)
    {
        const auto interpolation = static_cast<ShapeInterpolation>(state.range(1));
        const Motions &m = motions(int(state.range(0)), interpolation);
        const auto &si = m.context->spaceInformation();
        auto counter = std::make_shared<detail::CountingValidityChecker>(requireArmValidityChecker(*si, "bench"));
        si->setStateValidityChecker(counter);
        std::size_t i = 0, valid = 0, checked = 0;
        for (auto _ : state)
        {
            valid += si->checkMotion(m.from[i].get(), m.to[i].get());
            ++checked;
            i = (i + 1) % m.from.size();
        }
        state.SetItemsProcessed(std::int64_t(checked));
        state.counters["valid"] = double(valid) / double(checked);
        state.counters["evals"] = double(counter->count()) / double(checked);
        state.SetLabel(std::string(scenes[state.range(0)]) + (interpolation == ShapeInterpolation::BendingVector
                                                                   ? " bending"
                                                                   : " actuator"));
    }
    BENCHMARK(MotionChecks)
        ->ArgsProduct({{0, 1, 2, 3, 4},
                       {int(ShapeInterpolation::BendingVector), int(ShapeInterpolation::ActuatorLengths)}})
        ->Unit(benchmark::kMicrosecond);
} // namespace
