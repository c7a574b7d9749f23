// Validity checks per second through the OMPL checker (Jones limits, docs/jones-limits.md, plus the body's
// collision, docs/kinematics.md §3, docs/potentials.md §4) on random limit-valid states of OctArm VI, and the clearance query:
// in the thesis pipe scene (docs/experiment.md) and in the building map geb079 placed as the bundled
// octarm6_geb079 scene places it (base in a corridor before a doorway). Both the analytic path
// (the default) and FCL for everything.
#include "crplan/base/ArmValidityChecker.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>
#include <ompl/base/ScopedState.h>

#include <memory>
#include <vector>

namespace
{
    using namespace crplan;

    enum class Place
    {
        Pipe,
        Building
    };

    Scene scene(Place place)
    {
        Scene s{"benchmark", loadRobot(bundledFile("robots/octarm6.yaml"))};
        Obstacle o;
        if (place == Place::Pipe)
        {
            o.type = Obstacle::Type::Cylinder;
            o.center = {0, -30, 80};
            o.axis = Eigen::Vector3d::UnitX();
            o.radius = 8.5;
        }
        else
        {
            o.type = Obstacle::Type::Octomap;
            o.octree = std::make_shared<octomap::OcTree>(bundledFile("maps/geb079.bt"));
            o.scale = 100; // metres → cm; map point (15.56, −0.70, 0.20) m at the base
            o.pose.translation() = Eigen::Vector3d(-1556, 70, -20);
        }
        s.obstacles.push_back(o);
        return s;
    }

    /// One checker and a pool of random limit-valid states.
    struct Fixture
    {
        Fixture(Place place, bool analytic)
        {
            const Scene problem = scene(place);
            space = std::make_shared<ShapeStateSpace>(problem.robot);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            checker = std::make_shared<ArmValidityChecker>(
                si, std::make_shared<CollisionWorld>(problem, BodyOptions{16, false, analytic}));
            const auto sampler = space->allocDefaultStateSampler();
            for (int i = 0; i < 4096; ++i)
            {
                states.emplace_back(space);
                sampler->sampleUniform(states.back().get());
            }
        }

        std::shared_ptr<ShapeStateSpace> space;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<ArmValidityChecker> checker;
        std::vector<ompl::base::ScopedState<>> states;
    };

    const Fixture &fixture(Place place, bool analytic)
    {
        // Built once, on first use, and kept for the repetitions.
        static const Fixture pipe(Place::Pipe, true), pipeFcl(Place::Pipe, false);
        if (place == Place::Pipe)
            return analytic ? pipe : pipeFcl;
        static const Fixture building(Place::Building, true), buildingFcl(Place::Building, false);
        return analytic ? building : buildingFcl;
    }

    template <typename Query> void run(benchmark::State &loop, Place place, bool analytic, Query query)
    {
        const Fixture &f = fixture(place, analytic);
        std::size_t i = 0;
        for (auto _ : loop)
            benchmark::DoNotOptimize(query(*f.checker, f.states[i++ % f.states.size()].get()));
        loop.SetItemsProcessed(loop.iterations());
    }

    void Validity(benchmark::State &loop, Place place, bool analytic)
    {
        run(loop, place, analytic,
            [](const ArmValidityChecker &c, const ompl::base::State *s) { return c.isValid(s); });
    }

    void Clearance(benchmark::State &loop, Place place, bool analytic)
    {
        run(loop, place, analytic,
            [](const ArmValidityChecker &c, const ompl::base::State *s) { return c.clearance(s); });
    }
} // namespace

// CPU time per call on one thread (benchmarks/README.md); `crplan perf --kind validity
// --threads N` measures several threads sharing one checker.
BENCHMARK_CAPTURE(Validity, pipe_analytic, Place::Pipe, true);
BENCHMARK_CAPTURE(Validity, pipe_fcl, Place::Pipe, false);
BENCHMARK_CAPTURE(Validity, geb079_analytic, Place::Building, true);
BENCHMARK_CAPTURE(Validity, geb079_fcl, Place::Building, false);
BENCHMARK_CAPTURE(Clearance, pipe_analytic, Place::Pipe, true);
BENCHMARK_CAPTURE(Clearance, pipe_fcl, Place::Pipe, false);
BENCHMARK_CAPTURE(Clearance, geb079_analytic, Place::Building, true);
BENCHMARK_CAPTURE(Clearance, geb079_fcl, Place::Building, false);
