// `crplan benchmark CONFIG.yaml --out DIR [--shard K/N] [--resume] [--merge N] [--slurm …]`: an OMPL
// benchmark of a scene's planners, each run in a child process and kept in DIR/<stem>.journal as it ends,
// written as OMPL's log and (with ompl_benchmark_statistics installed) a Planner Arena database; --slurm
// runs the shards and their merge as Slurm jobs (BenchmarkOnSlurm.hpp).
#include "CliSupport.hpp"
#include "crplan/io/Duration.hpp"
#include "Commands.hpp"
#include "OptionRanges.hpp"
#include "SlurmOptions.hpp"
#include "crplan/results/BenchmarkOutputs.hpp"
#include "crplan/results/PlannerOutcomes.hpp"

#include "crplan/cluster/BenchmarkOnSlurm.hpp"
#include "crplan/experiment/BenchmarkRun.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/io/FolderLock.hpp"
#include "crplan/io/OutputDirectory.hpp"
#include "crplan/io/OutputSet.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        namespace fs = std::filesystem;

        struct BenchmarkOptions
        {
            std::string config;
            std::string out;
            std::string shard{"1/1"};
            bool resume{false};
            unsigned merge{0};
            SlurmOptions slurm;
            bool json{false};
        };

        /// "[12/260] FMT run 3: solved in 0.21 s · 1 crashed so far · ETA 3m12s"
        void reportRun(const RunReport &r)
        {
            std::ostringstream line;
            line.precision(3);
            line << "[" << r.done << "/" << r.total << "] " << r.planner << " run " << r.run << ": ";
            if (r.status == ompl::base::PlannerStatus::CRASH)
                line << "CRASHED after " << r.time << " s";
            else if (r.killed)
                line << "killed after " << r.time << " s (" << ompl::base::PlannerStatus(r.status).asString() << ")";
            else
                line << (r.solved ? "solved" : "not solved") << " in " << r.time << " s";
            line << " · " << r.crashes << " crashed so far";
            if (r.eta >= 0.0)
                line << " · ETA " << io::compactDuration(r.eta);
            std::cerr << line.str() << "\n" << std::flush;
        }

        fs::path journalPath(const fs::path &dir, const BenchmarkConfig &config, Shard shard)
        {
            return dir / (outputStem(config, shard) + ".journal");
        }

        /// Runs the benchmark or shard into its journal, or merges the shards' journals.
        BenchmarkResult runOrMerge(const BenchmarkOptions &o, const BenchmarkConfig &config, Shard shard)
        {
            const fs::path dir = o.out;
            if (o.merge > 0)
                return mergeBenchmark(config, o.merge,
                                      [&](Shard k) { return journalPath(dir, config, k).string(); });
            const fs::path journal = journalPath(dir, config, shard);
            if (o.resume && fs::exists(journal))
                std::cerr << "crplan: resuming the runs recorded in " << journal.string() << "\n";
            // A signal ends it with BenchmarkInterrupted, which main() reports with its exit status.
            return runBenchmark(config, shard, journal.string(),
                                o.resume ? RunJournal::Mode::Resume : RunJournal::Mode::Create, reportRun);
        }

        /// --json: per planner its runs, solved and crashed runs and the solved runs' times; the files written.
        nlohmann::ordered_json benchmarkJson(const std::vector<PlannerOutcome> &outcomes,
                                             const std::vector<std::string> &written)
        {
            nlohmann::ordered_json planners = nlohmann::ordered_json::array();
            for (const PlannerOutcome &o : outcomes)
                planners.push_back({{"planner", o.planner},
                                    {"runs", o.runs},
                                    {"solved", o.solved},
                                    {"crashed", o.crashed},
                                    {"solve_times_s", o.solveTimes}});
            return {{"planners", planners}, {"written", written}};
        }

        void runBenchmarkCommand(const BenchmarkOptions &o)
        {
            if (o.slurm.slurm)
            {
                if (!runBenchmarkOnSlurm(o.config, o.out, o.slurm))
                    throw ExitCode{1};
                return;
            }
            const Shard shard = parseShard(o.shard);
            if (o.merge > 0 && shard.count != 1)
                throw InputError("--merge and --shard: a merge combines all shards; give --merge N alone");
            const BenchmarkConfig config = loadBenchmarkConfig(o.config);
            const fs::path dir = o.out;
            const std::string stem = outputStem(config, shard);
            // Every output is checked before the first run; the journal makes DIR once the scene, leg,
            // planners and parameters are checked too.
            checkBenchmarkOutputTargets(dir, stem, "--out");
            // One command at a time writes these outputs (shards have stems of their own); DIR goes
            // again if the planners or parameters turn out wrong before anything is in it.
            io::OutputDirectory out(dir, "--out");
            out.create();
            const io::FolderLock lock(dir, stem, "--out");

            const BenchmarkResult result = runOrMerge(o, config, shard);
            out.keep();
            io::OutputSet files; // all of them or none
            const BenchmarkOutputs outputs = addBenchmarkOutputs(config, result, dir, stem, files);
            const std::vector<PlannerOutcome> &outcomes = outputs.outcomes;
            const std::vector<std::string> &written = outputs.written;
            std::ostringstream text;
            text << outcomeSummary(outcomes);
            for (const std::string &file : written)
                text << "wrote " << file << "\n";
            files.commit(report(o.json, benchmarkJson(outcomes, written), text.str()));
        }
    } // namespace

    void addBenchmarkCommand(CLI::App &app)
    {
        auto o = std::make_shared<BenchmarkOptions>();
        CLI::App *cmd = app.add_subcommand("benchmark", "OMPL benchmark of planners on a scene (Planner Arena)");
        cmd->add_option("config", o->config, "benchmark YAML (see benchmarks/README.md)")->required();
        cmd->add_option("-o,--out", o->out, "output directory")->required();
        cmd->add_flag("--json", o->json, "print the per-planner summary as JSON");
        CLI::Option *slurm = addSlurmOptions(*cmd, o->slurm);
        cmd->add_option("--shard", o->shard, "run only the K-th of N slices of the runs: K/N")->excludes(slurm);
        cmd->add_flag("--resume", o->resume, "continue the benchmark recorded in DIR's journal")->excludes(slurm);
        cmd->add_option("--merge", o->merge, "combine the journals of shards 1/N … N/N into one log")
            ->check(atLeast(1))
            ->excludes(slurm);
        cmd->callback([o] { runBenchmarkCommand(*o); });
    }
} // namespace crplan::cli
