#include "crplan/experiment/BenchmarkRun.hpp"

#include "crplan/experiment/detail/CountingValidityChecker.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/experiment/PathMeasures.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/base/PlanningContext.hpp"
#include "crplan/potential/Potentials.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

namespace crplan
{
    namespace
    {
        /// OMPL seeds every RNG it creates from one seed generator. Re-seeding it after the first RNG
        /// exists draws an error message ("will not lead to deterministic sampling") because RNGs made
        /// earlier keep their streams, but it does reseed the generator: the samplers a planner makes
        /// after clear() then draw from `seed`. That is the per-run determinism OMPL permits.
        void reseedOmpl(std::uint32_t seed)
        {
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            ompl::msg::setLogLevel(level);
        }

        const SceneConfiguration &targetOf(const BenchmarkConfig &config, const Scene &scene)
        {
            if (config.leg == "goal")
                return scene.goal;
            const std::size_t index = std::stoul(config.leg.substr(config.leg.find('[') + 1));
            if (index >= scene.waypoints.size())
                throw InputError(config.file + ": leg: '" + config.leg + "' but the scene has " +
                                 std::to_string(scene.waypoints.size()) + " waypoint(s)");
            return scene.waypoints[index];
        }

        std::shared_ptr<CheckCountingPlanner> makeConfiguredPlanner(const BenchmarkPlanner &spec,
                                                                    const ompl::base::SpaceInformationPtr &si,
                                                                    const std::shared_ptr<CountingValidityChecker> &counter)
        {
            try
            {
                ompl::base::PlannerPtr planner = makePlanner(spec.planner, si);
                setPlannerParameters(*planner, spec.parameters);
                return std::make_shared<CheckCountingPlanner>(planner, counter, spec.label);
            }
            catch (const InputError &e)
            {
                throw InputError(spec.where + ": " + e.what());
            }
        }

        /// η1…η6 (docs/path-measures.md) of the run's solution path as "etaK REAL" properties.
        void addPathMeasures(ompl::tools::Benchmark::RunProperties &run, const PlanningContext &context,
                             const ompl::geometric::PathGeometric &path, const ObstaclePotential &obstacle)
        {
            std::vector<Shape> shapes;
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                shapes.push_back(context.space()->toShape(path.getState(i)));
            const PathMeasures m = measurePath(context.scene().robot, shapes, obstacle);
            const double values[] = {m.eta1, m.eta2, m.eta3, m.eta4, m.eta5, m.eta6};
            for (int k = 0; k < 6; ++k)
            {
                std::ostringstream text;
                text.precision(17);
                text << values[k];
                run["eta" + std::to_string(k + 1) + " REAL"] = text.str();
            }
        }

        /// What the log's experiment properties record beyond OMPL's own (columns of Planner Arena's
        /// experiments table).
        void describeExperiment(ompl::tools::Benchmark &benchmark, const BenchmarkConfig &config, Shard shard,
                                RunRange range)
        {
            benchmark.addExperimentParameter("scene", "TEXT", config.scene);
            benchmark.addExperimentParameter("leg", "TEXT", config.leg);
            benchmark.addExperimentParameter("objective", "TEXT", toString(config.objective));
            benchmark.addExperimentParameter("first_run", "INTEGER", std::to_string(range.first));
            benchmark.addExperimentParameter("shard", "TEXT",
                                             std::to_string(shard.index) + "/" + std::to_string(shard.count));
        }

        /// Debian's OMPL build leaves OMPL_VERSION empty, so the log's first line lacks the version
        /// that ompl_benchmark_statistics and Planner Arena read from it.
        std::string withOmplVersion(const std::string &log)
        {
            const std::string line = std::string("OMPL version ") + CRPLAN_OMPL_VERSION;
            if (log.rfind("OMPL version", 0) != 0)
                return line + "\n" + log;
            return line + log.substr(log.find('\n'));
        }
    } // namespace

    Shard parseShard(const std::string &text)
    {
        std::smatch m;
        if (std::regex_match(text, m, std::regex(R"(([0-9]{1,9})/([0-9]{1,9}))")))
        {
            const Shard shard{unsigned(std::stoul(m[1])), unsigned(std::stoul(m[2]))};
            if (shard.index >= 1 && shard.index <= shard.count)
                return shard;
        }
        throw InputError("--shard '" + text + "': expected K/N with 1 <= K <= N");
    }

    RunRange shardRuns(unsigned runs, Shard shard)
    {
        const unsigned base = runs / shard.count, longer = runs % shard.count, k = shard.index - 1;
        const RunRange range{k * base + std::min(k, longer), base + (k < longer ? 1u : 0u)};
        if (range.count == 0)
            throw InputError("--shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                             ": the benchmark has only " + std::to_string(runs) + " run(s) per planner");
        return range;
    }

    std::string outputStem(const BenchmarkConfig &config, Shard shard)
    {
        if (shard.count == 1)
            return config.name;
        return config.name + ".shard" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
    }

    std::uint32_t runSeed(std::uint32_t seed, unsigned run)
    {
        const auto sum = std::uint32_t(seed + run); // wraps modulo 2^32
        return sum == 0 ? 1u : sum;                 // OMPL refuses 0
    }

    BenchmarkResult runBenchmark(const BenchmarkConfig &config, Shard shard, const ProgressReport &progress)
    {
        const RunRange range = shardRuns(config.runs, shard);
        reseedOmpl(config.seed);
        const auto context = std::make_shared<const PlanningContext>(loadScene(config.scene));
        const SceneConfiguration &target = targetOf(config, context->scene());

        const ompl::base::SpaceInformationPtr &si = context->spaceInformation();
        const auto counter = std::make_shared<CountingValidityChecker>(requireArmValidityChecker(*si, "benchmark"));
        si->setStateValidityChecker(counter);
        si->setup();

        ompl::geometric::SimpleSetup setup(si);
        setup.getProblemDefinition() = context->problem(context->scene().start.shape, target.xyz, config.objective);
        ompl::tools::Benchmark benchmark(setup, config.name);
        for (const BenchmarkPlanner &spec : config.planners)
            benchmark.addPlanner(makeConfiguredPlanner(spec, si, counter));
        describeExperiment(benchmark, config, shard, range);

        const auto obstacle = makeClearancePotential(context->world(), ObstacleVariant::Obs1);
        const std::size_t total = config.planners.size() * range.count;
        std::size_t done = 0;
        benchmark.setPreRunEvent(
            [&](const ompl::base::PlannerPtr &)
            {
                reseedOmpl(runSeed(config.seed, range.first + benchmark.getStatus().activeRun));
            });
        benchmark.setPostRunEvent(
            [&](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
            {
                // Every benchmarked planner is a CheckCountingPlanner (makeConfiguredPlanner).
                const auto &counted = static_cast<const CheckCountingPlanner &>(*planner);
                run["collision checks INTEGER"] = std::to_string(counted.checksInLastSolve());
                for (const auto &[name, value] : counted.finalProgressProperties())
                    run.emplace(name, value());
                if (setup.haveSolutionPath())
                    addPathMeasures(run, *context, setup.getSolutionPath(), *obstacle);
                if (progress)
                    progress({planner->getName(), range.first + benchmark.getStatus().activeRun, ++done, total,
                              run["solved BOOLEAN"] == "1", std::stod(run["time REAL"])});
            });

        const ompl::tools::Benchmark::Request request(config.timeLimit, config.memoryLimit, range.count,
                                                      0.05 /* s between progress samples: none are taken */,
                                                      false /* our own progress report */,
                                                      false /* no console-output file */, config.simplify);
        benchmark.benchmark(request);

        std::ostringstream log;
        benchmark.saveResultsToStream(log);
        return {withOmplVersion(log.str()), benchmark.getRecordedExperimentData()};
    }
} // namespace crplan
