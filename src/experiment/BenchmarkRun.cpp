#include "crplan/experiment/BenchmarkRun.hpp"

#include "crplan/experiment/detail/ChildProcess.hpp"
#include "crplan/experiment/detail/CountingValidityChecker.hpp"
#include "crplan/experiment/detail/RecordedBenchmark.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/io/ExactDecimal.hpp"
#include "crplan/experiment/PathMeasures.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/base/PlanningContext.hpp"
#include "crplan/potential/Potentials.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <nlohmann/json.hpp>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <regex>
#include <set>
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

        std::shared_ptr<detail::CheckCountingPlanner> makeConfiguredPlanner(const BenchmarkPlanner &spec,
                                                                    const ompl::base::SpaceInformationPtr &si,
                                                                    const std::shared_ptr<detail::CountingValidityChecker> &counter,
                                                                    const PlannerFactory &factory)
        {
            try
            {
                ompl::base::PlannerPtr planner = factory ? factory(spec.planner, si) : makePlanner(spec.planner, si);
                setPlannerParameters(*planner, spec.parameters);
                return std::make_shared<detail::CheckCountingPlanner>(planner, counter, spec.label);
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
                run["eta" + std::to_string(k + 1) + " REAL"] = io::exactDecimal(values[k]);
        }

        /// What the log's experiment properties record beyond OMPL's own (columns of Planner Arena's
        /// experiments table).
        void describeExperiment(ompl::tools::Benchmark &benchmark, const BenchmarkConfig &config, Shard shard,
                                RunRange range, unsigned mergedShards)
        {
            benchmark.addExperimentParameter("scene", "TEXT", config.scene);
            std::string sets;
            for (const std::string &set : config.problemSets)
                sets += (sets.empty() ? "" : " ") + set;
            if (!sets.empty())
                benchmark.addExperimentParameter("problem sets", "TEXT", sets);
            benchmark.addExperimentParameter("leg", "TEXT", config.leg);
            benchmark.addExperimentParameter("objective", "TEXT", toString(config.objective));
            benchmark.addExperimentParameter("first_run", "INTEGER", std::to_string(range.first));
            benchmark.addExperimentParameter("shard", "TEXT",
                                             std::to_string(shard.index) + "/" + std::to_string(shard.count));
            benchmark.addExperimentParameter("shards", "INTEGER", std::to_string(mergedShards));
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

    namespace
    {
        /// The child's limits: OMPL's own allowance of 25 % over the time limit (its benchmark's
        /// watchdog), 2 s for set-up and the path measures, the time limit again for simplification.
        detail::ChildLimits childLimits(const BenchmarkConfig &config)
        {
            const double seconds = 1.25 * config.timeLimit + 2.0 + (config.simplify ? config.timeLimit : 0.0);
            return {seconds, 1.25 * config.memoryLimit};
        }

        /// One benchmark's problem and planners, made once in the parent process. The parent's
        /// planners check the configuration and describe the planners; they never solve: each run
        /// makes its own in its child.
        class BenchmarkSession
        {
        public:
            /// The session of problem `problem` (BenchmarkConfig::problems; 0 for a one-scene benchmark).
            BenchmarkSession(const BenchmarkConfig &config, std::size_t problem, PlannerFactory factory)
                : config_(config)
                , factory_(std::move(factory))
                , context_(loadContext(config, problem))
                , counter_(std::make_shared<detail::CountingValidityChecker>(
                      requireArmValidityChecker(*context_->spaceInformation(), "benchmark")))
                , setup_(context_->spaceInformation())
                , obstacle_(makeClearancePotential(context_->world(), ObstacleVariant::Obs1))
            {
                const ompl::base::SpaceInformationPtr &si = context_->spaceInformation();
                si->setStateValidityChecker(counter_);
                si->setup();
                makeProblem();
                for (const BenchmarkPlanner &spec : config.planners)
                    planners_.push_back(makeConfiguredPlanner(spec, si, counter_, factory_));
            }

            /// Run `run` of planner `p` in this process (a child), as one run of ompl::tools::Benchmark;
            /// the record as a line of JSON.
            std::string runHere(std::size_t p, unsigned run)
            {
                reseedOmpl(runSeed(config_.seed, run));
                makeProblem(); // the goal's sampler too draws from the run's seed
                // The parent made this planner already and showed what OMPL warned about its parameters;
                // OMPL's benchmark then runs it without output. This process ends with the run.
                ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
                const auto planner =
                    makeConfiguredPlanner(config_.planners[p], context_->spaceInformation(), counter_, factory_);
                ompl::tools::Benchmark benchmark(setup_, config_.name);
                benchmark.addPlanner(planner);
                benchmark.setPostRunEvent(
                    [&](const ompl::base::PlannerPtr &, ompl::tools::Benchmark::RunProperties &properties)
                    { addRunMeasures(*planner, properties); });
                benchmark.benchmark(ompl::tools::Benchmark::Request(
                    config_.timeLimit, config_.memoryLimit, 1, 0.05 /* s between progress samples: none are taken */,
                    false /* no progress bar */, false /* no console-output file */, config_.simplify));
                const auto &experiment = benchmark.getRecordedExperimentData().planners.at(0);
                return toJsonLine({config_.planners[p].label, run, 0.0, experiment.runs.at(0), experiment.common});
            }

            /// The record of a run whose child did not finish: OMPL's status for how it ended, the
            /// wall time and memory seen.
            RunRecord unfinishedRecord(std::size_t p, unsigned run, const detail::ChildOutcome &outcome) const
            {
                using Ending = detail::ChildOutcome::Ending;
                const bool killed = outcome.ending == Ending::OverTime || outcome.ending == Ending::OverMemory;
                const auto status = outcome.ending == Ending::OverTime     ? ompl::base::PlannerStatus::TIMEOUT
                                    : outcome.ending == Ending::OverMemory ? ompl::base::PlannerStatus::ABORT
                                                                           : ompl::base::PlannerStatus::CRASH;
                RunRecord record{config_.planners[p].label, run, outcome.wallTime, {}, describe(*planners_[p])};
                record.properties = {{"time REAL", io::exactDecimal(outcome.wallTime)},
                                     {"memory REAL", io::exactDecimal(outcome.peakMemoryMB)},
                                     {"status ENUM", std::to_string(int(status))},
                                     {"solved BOOLEAN", "0"},
                                     {"signal INTEGER", std::to_string(killed ? SIGKILL : outcome.signal)}};
                if (killed)
                    record.properties["killed BOOLEAN"] = "1";
                else if (outcome.signal == 0) // exited without a result (e.g. a sanitizer's report)
                    record.properties["exit status INTEGER"] = std::to_string(outcome.exitStatus);
                return record;
            }

            /// OMPL's log of `records` (runs `range` of every planner, in the config's planner order).
            BenchmarkResult log(const std::vector<RunRecord> &records, Shard shard, RunRange range,
                                unsigned mergedShards, std::chrono::system_clock::time_point started)
            {
                detail::RecordedBenchmark benchmark(setup_, config_.name);
                describeExperiment(benchmark, config_, shard, range, mergedShards);
                ompl::tools::Benchmark::CompleteExperiment experiment;
                experiment.name = config_.name;
                experiment.host = ompl::machine::getHostname();
                experiment.cpuInfo = ompl::machine::getCPUInfo();
                experiment.startTime = started;
                experiment.maxTime = config_.timeLimit;
                experiment.maxMem = config_.memoryLimit;
                experiment.runCount = range.count;
                experiment.seed = config_.seed;
                experiment.setupInfo = setupInfo();
                for (const RunRecord &record : records)
                    experiment.totalDuration += record.wallTime;
                for (std::size_t p = 0; p < planners_.size(); ++p)
                    experiment.planners.push_back(plannerExperiment(p, records));
                benchmark.setExperiment(std::move(experiment));
                std::ostringstream log;
                benchmark.saveResultsToStream(log);
                return {withOmplVersion(log.str()), benchmark.getRecordedExperimentData()};
            }

        private:
            static std::shared_ptr<const PlanningContext> loadContext(const BenchmarkConfig &config, std::size_t problem)
            {
                reseedOmpl(config.seed);
                Scene scene = loadScene(config.problems.empty() ? config.scene : config.problems.at(problem).scene);
                if (config.interpolation)
                    scene.interpolation = *config.interpolation;
                return std::make_shared<const PlanningContext>(std::move(scene));
            }

            /// The benchmarked problem, start → the config's leg, anew (with a goal seeded now).
            void makeProblem()
            {
                setup_.getProblemDefinition() = context_->problem(
                    context_->scene().start.shape, targetOf(config_, context_->scene()).xyz, config_.objective);
            }

            /// A problem-set run's properties with its problem's name and family (the log's and
            /// database's, not the journal's: they follow from the run's index).
            ompl::tools::Benchmark::RunProperties withProblem(ompl::tools::Benchmark::RunProperties properties,
                                                              unsigned run) const
            {
                if (!config_.problems.empty())
                {
                    const BenchmarkProblem &problem = config_.problems.at(run / config_.runs);
                    properties["problem TEXT"] = problem.name;
                    properties["family TEXT"] = problem.family;
                }
                return properties;
            }

            /// OMPL's "common" properties: the planner's and the space information's parameters.
            std::map<std::string, std::string> describe(const ompl::base::Planner &planner) const
            {
                std::map<std::string, std::string> common;
                planner.params().getParams(common);
                context_->spaceInformation()->params().getParams(common);
                return common;
            }

            void addRunMeasures(const detail::CheckCountingPlanner &planner, ompl::tools::Benchmark::RunProperties &run)
            {
                run["collision checks INTEGER"] = std::to_string(planner.checksInLastSolve());
                for (const auto &[name, value] : planner.finalProgressProperties())
                    run.emplace(name, value());
                if (setup_.haveSolutionPath())
                    addPathMeasures(run, *context_, setup_.getSolutionPath(), *obstacle_);
            }

            /// What OMPL's benchmark records as the set-up: the problem, then every planner's properties.
            std::string setupInfo()
            {
                std::ostringstream info;
                setup_.print(info);
                info << "\nProperties of benchmarked planners:\n";
                for (const auto &planner : planners_)
                    planner->printProperties(info);
                return info.str();
            }

            /// Planner p's runs in run order; its parameters as its first finished run reported them.
            ompl::tools::Benchmark::PlannerExperiment plannerExperiment(std::size_t p,
                                                                        const std::vector<RunRecord> &records) const
            {
                const std::string &label = config_.planners[p].label;
                std::vector<const RunRecord *> runs;
                for (const RunRecord &record : records)
                    if (record.planner == label)
                        runs.push_back(&record);
                std::sort(runs.begin(), runs.end(), [](const RunRecord *a, const RunRecord *b) { return a->run < b->run; });
                ompl::tools::Benchmark::PlannerExperiment experiment;
                experiment.name = "geometric_" + label;
                experiment.common = describe(*planners_[p]);
                const auto finished = std::find_if(runs.begin(), runs.end(), [](const RunRecord *r)
                                                   { return r->properties.count("signal INTEGER") == 0; });
                if (finished != runs.end())
                    experiment.common = (*finished)->plannerParameters;
                // No progress series: the planners declare no progress properties (CheckCountingPlanner).
                for (const RunRecord *record : runs)
                    experiment.runs.push_back(withProblem(record->properties, record->run));
                return experiment;
            }

            const BenchmarkConfig &config_;
            PlannerFactory factory_;
            std::shared_ptr<const PlanningContext> context_;
            std::shared_ptr<detail::CountingValidityChecker> counter_;
            ompl::geometric::SimpleSetup setup_;
            std::shared_ptr<const ObstaclePotential> obstacle_;
            std::vector<std::shared_ptr<detail::CheckCountingPlanner>> planners_;
        };

        /// Runs finished in this session and their pace, for the ETA.
        class Pace
        {
        public:
            void add(double wallTime)
            {
                seconds_ += wallTime;
                ++runs_;
            }
            double eta(std::size_t remaining) const { return runs_ == 0 ? -1.0 : seconds_ / runs_ * remaining; }

        private:
            double seconds_{0.0};
            std::size_t runs_{0};
        };

        std::string describeInterruption(const std::string &journal, std::size_t kept, int signal)
        {
            return std::string("interrupted by ") + strsignal(signal) + ": " + std::to_string(kept) +
                   " finished run(s) kept in " + journal + "; run the same command with --resume to continue";
        }
    } // namespace

    namespace
    {
        /// A problem set's problems in order (empty for one scene), in the journal's identity.
        nlohmann::ordered_json problemNames(const BenchmarkConfig &config)
        {
            nlohmann::ordered_json names = nlohmann::ordered_json::array();
            for (const BenchmarkProblem &p : config.problems)
                names.push_back(p.family + "/" + p.name + " " + p.scene);
            return names;
        }

    } // namespace

    std::string journalIdentity(const BenchmarkConfig &config, Shard shard)
    {
        nlohmann::ordered_json planners = nlohmann::ordered_json::array();
        for (const BenchmarkPlanner &p : config.planners)
            planners.push_back({{"planner", p.planner}, {"label", p.label}, {"parameters", p.parameters}});
        nlohmann::ordered_json identity{{"name", config.name},
                                      {"scene", config.scene},
                                      {"leg", config.leg},
                                      {"objective", toString(config.objective)},
                                      {"runs", config.runs},
                                      {"time_limit", config.timeLimit},
                                      {"memory_limit", config.memoryLimit},
                                      {"seed", config.seed},
                                      {"simplify", config.simplify},
                                      {"planners", planners},
                                      {"shard", std::to_string(shard.index) + "/" + std::to_string(shard.count)}};
        if (!config.problems.empty()) // one-scene journals keep the identity they had
            identity["problems"] = problemNames(config);
        return identity.dump();
    }

    JournalPlan journalPlan(const BenchmarkConfig &config, Shard shard)
    {
        const RunRange range = shardRuns(totalRuns(config), shard);
        JournalPlan plan{journalIdentity(config, shard), {}, range.first, range.count};
        for (const BenchmarkPlanner &p : config.planners)
            plan.planners.push_back(p.label);
        return plan;
    }

    BenchmarkResult runBenchmark(const BenchmarkConfig &config, Shard shard, const std::string &journalPath,
                                 RunJournal::Mode mode, const ProgressReport &progress, const PlannerFactory &factory)
    {
        const RunRange range = shardRuns(totalRuns(config), shard);
        // The first problem's session checks the planners before anything runs; each problem of a
        // problem set gets its own when its runs come (runs are problem-major: run / runs).
        const std::size_t firstProblem = range.first / config.runs;
        auto session = std::make_unique<BenchmarkSession>(config, firstProblem, factory);
        std::size_t sessionProblem = firstProblem;
        // From here a signal stops the benchmark between runs, with the journal whole.
        const io::DeferredInterruption deferred;
        RunJournal journal(journalPath, journalPlan(config, shard), mode);
        const auto stopIfInterrupted = [&]
        {
            if (const int signal = io::pendingInterruption())
                throw BenchmarkInterrupted(describeInterruption(journal.path(), journal.records().size(), signal),
                                           signal);
        };
        std::set<std::pair<std::string, unsigned>> recorded;
        std::size_t crashes = 0;
        for (const RunRecord &record : journal.records())
        {
            recorded.emplace(record.planner, record.run);
            crashes += record.status() == ompl::base::PlannerStatus::CRASH;
        }
        const std::size_t total = config.planners.size() * range.count;
        Pace pace;
        const unsigned end = range.first + range.count;
        for (unsigned first = range.first; first < end;)
        {
            // One problem's runs in this shard, every planner's.
            const unsigned last = std::min(end, (first / config.runs + 1) * config.runs);
            for (std::size_t p = 0; p < config.planners.size(); ++p)
            for (unsigned run = first; run < last; ++run)
            {
                if (recorded.count({config.planners[p].label, run}) != 0)
                    continue;
                if (run / config.runs != sessionProblem)
                {
                    sessionProblem = run / config.runs;
                    session = std::make_unique<BenchmarkSession>(config, sessionProblem, factory);
                }
                stopIfInterrupted();
                const detail::ChildOutcome outcome = detail::runInChild([&] { return session->runHere(p, run); }, childLimits(config));
                if (outcome.ending == detail::ChildOutcome::Ending::Interrupted)
                    throw BenchmarkInterrupted(
                        describeInterruption(journal.path(), journal.records().size(), outcome.signal), outcome.signal);
                RunRecord record = outcome.ending == detail::ChildOutcome::Ending::Finished
                                       ? parseRunRecord(outcome.result, "the child of run " + std::to_string(run))
                                       : session->unfinishedRecord(p, run, outcome);
                record.wallTime = outcome.wallTime;
                journal.append(record);
                pace.add(outcome.wallTime);
                crashes += record.status() == ompl::base::PlannerStatus::CRASH;
                if (progress)
                    progress({record.planner, run, journal.records().size(), total, record.status(),
                              record.properties["solved BOOLEAN"] == "1", record.properties.count("killed BOOLEAN") != 0,
                              std::stod(record.properties["time REAL"]), crashes,
                              pace.eta(total - journal.records().size())});
            }
            first = last;
        }
        stopIfInterrupted();
        return session->log(journal.records(), shard, range, 1, journal.started());
    }

    BenchmarkResult mergeBenchmark(const BenchmarkConfig &config, unsigned shards,
                                   const std::function<std::string(Shard)> &journalOf, const PlannerFactory &factory)
    {
        if (shards == 0)
            throw InputError("--merge 0: expected the number of shards, at least 1");
        BenchmarkSession session(config, 0, factory);
        std::vector<RunRecord> records;
        auto started = std::chrono::system_clock::time_point::max();
        for (unsigned k = 1; k <= shards; ++k)
        {
            const Shard shard{k, shards};
            const std::string path = journalOf(shard);
            JournalContents contents = readJournal(path, journalPlan(config, shard));
            const std::size_t expected = config.planners.size() * shardRuns(totalRuns(config), shard).count;
            if (contents.records.size() != expected)
                throw InputError(path + ": shard " + std::to_string(k) + "/" + std::to_string(shards) + " has " +
                                 std::to_string(contents.records.size()) + " of its " + std::to_string(expected) +
                                 " runs (still running, failed or stopped: resume it with --shard " +
                                 std::to_string(k) + "/" + std::to_string(shards) + " --resume)");
            started = std::min(started, contents.started);
            records.insert(records.end(), contents.records.begin(), contents.records.end());
        }
        return session.log(records, {1, 1}, {0, totalRuns(config)}, shards, started);
    }
} // namespace crplan
