// One teleoperation control tick (docs/teleoperation.md): the coupled-velocity mode on all three
// OctArm VI sections, the Jones-limit clamp, and with the pipe scene of docs/experiment.md the
// certified collision guard (and the clearance `crplan teleop` reports per tick). Target: well under 1 ms.
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/teleop/CertifiedStepGuard.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace
{
    using namespace crplan;

    Scene pipeScene()
    {
        Scene s{"benchmark", loadRobot(bundledFile("robots/octarm6.yaml"))};
        Obstacle pipe;
        pipe.type = Obstacle::Type::Cylinder;
        pipe.center = {0, -30, 80};
        pipe.axis = Eigen::Vector3d::UnitX();
        pipe.radius = 8.5;
        s.obstacles.push_back(pipe);
        return s;
    }

    enum class Check
    {
        None,
        Guard,
        GuardAndClearance
    };

    void TeleopTick(benchmark::State &state)
    {
        const auto check = static_cast<Check>(state.range(0));
        const Scene scene = pipeScene();
        const CollisionWorld world(scene);
        const CertifiedStepGuard guard(sceneCertifier(scene, world, scene.interpolation));
        const Shape start{{30.0, 0.0, 0.0}, {30.0, 0.0, 0.0}, {35.0, 0.0, 0.0}};
        TeleopController controller(scene.robot, MotionMode::Spatial, start, {},
                                    check == Check::None ? nullptr : &guard);
        ControlInput grow;
        grow.selection[static_cast<std::size_t>(SelectionButton::Grow)] = true;
        controller.step(grow);
        controller.step({});
        controller.step(grow);
        ControlInput input;
        input.throttle = 0.5;
        double angle = 0.0, clearance = 0.0;
        for (auto _ : state)
        {
            // The stick circles slowly: the sections bend, meet the limits and the pipe.
            angle += 1e-3;
            input.stick = {0.8 * std::cos(angle), 0.8 * std::sin(angle)};
            const TickResult result = controller.step(input);
            if (check == Check::GuardAndClearance)
                clearance += world.clearance(result.shape.data());
            benchmark::DoNotOptimize(result.shape.data());
        }
        benchmark::DoNotOptimize(clearance);
    }
    BENCHMARK(TeleopTick)->Arg(int(Check::None))->Arg(int(Check::Guard))->Arg(int(Check::GuardAndClearance));
} // namespace
