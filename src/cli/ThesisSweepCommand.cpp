// `crplan thesis-sweep`: the thesis experiment (docs/experiment.md) over its 64 weight vectors, written as
// DIR/runs.csv, DIR/summary.json and DIR/weights.png; or one shard of it (--shard K/N), the merge of
// the shards (--merge N), or both as Slurm jobs (--slurm, benchmarks/README.md).
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "OptionRanges.hpp"
#include "SlurmOptions.hpp"
#include "crplan/results/SweepFiles.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/InputFile.hpp"
#include "crplan/io/ExactDecimal.hpp"
#include "crplan/io/FolderLock.hpp"
#include "crplan/io/OutputDirectory.hpp"
#include "crplan/experiment/BenchmarkRun.hpp"
#include "crplan/experiment/ThesisExperiment.hpp"

#include <filesystem>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        namespace fs = std::filesystem;

        struct SweepOptions
        {
            std::string experiment;
            std::string attractive{"eq49"};
            std::string obstacle{"obs1"};
            double step{1.0};
            bool thesisCompat{false};
            bool noWaypoint{false};
            std::optional<double> safetyMargin;
            unsigned threads{0};
            std::optional<std::string> weights; ///< unset: all 64
            std::string out;
            std::string shard{"1/1"};
            unsigned merge{0};
            SlurmOptions slurm;
        };

        /// "0,7,63" → {0, 7, 63}; every item between commas must be an index (so "" and "1," are
        /// errors); the range and repeats are checked by runThesisSweep.
        std::vector<std::size_t> parseIndices(const std::string &text)
        {
            std::vector<std::size_t> indices;
            std::string::size_type from = 0;
            for (;;)
            {
                const auto comma = text.find(',', from);
                const std::string item = text.substr(from, comma == std::string::npos ? comma : comma - from);
                const bool digits = !item.empty() && item.find_first_not_of("0123456789") == std::string::npos;
                if (!digits || item.size() > 9)
                    throw InputError("--weights '" + text + "': '" + item +
                                     "' is not a weight index (expected indices 0 … 63 separated by commas)");
                indices.push_back(std::stoul(item));
                if (comma == std::string::npos)
                    return indices;
                from = comma + 1;
            }
        }

        void reportSweepRun(const SweepRun &r, std::size_t done, std::size_t total)
        {
            std::ostringstream line;
            line.precision(4);
            line << "[" << done << "/" << total << "] weight " << r.index << " (" << r.weights.alpha << ", "
                 << r.weights.beta << ", " << r.weights.lambda << "): " << (r.valid() ? "valid" : "not valid")
                 << (r.grazing() ? " (grazing)" : "")
                 << ", states " << r.statesLeg1 << " + " << r.statesLeg2 << ", goal distance " << r.goalDistance
                 << ", " << r.time << " s\n";
            std::cerr << line.str() << std::flush;
        }

        SweepSettings settingsOf(const SweepOptions &o)
        {
            SweepSettings settings;
            settings.experiment = parseThesisExperiment(o.experiment);
            settings.attractive = o.attractive;
            settings.obstacle = o.obstacle;
            settings.step = o.step;
            settings.thesisCompat = o.thesisCompat;
            settings.waypoint = !o.noWaypoint;
            settings.safetyMargin = o.safetyMargin;
            settings.threads = o.threads;
            if (o.weights)
                settings.weights = parseIndices(*o.weights);
            checkSweepSettings(settings);
            if (o.threads > sweepThreads(settings))
                std::cerr << "crplan: --threads " << o.threads << " capped at " << sweepThreads(settings)
                          << ", one thread per run\n";
            return settings;
        }

        void reportTotals(const SweepResult &result)
        {
            std::cerr << result.validCount() << " of " << result.runs.size() << " runs valid ("
                      << result.grazingCount() << " grazing), " << result.time << " s\n";
        }

        /// One sweep, or with --shard K/N its K-th slice of the weights into DIR/shardK-of-N/.
        void runSweep(const SweepOptions &o)
        {
            SweepSettings settings = settingsOf(o);
            const Shard shard = parseShard(o.shard);
            const fs::path dir = shard.count == 1 ? fs::path(o.out) : shardDirectory(o.out, shard);
            if (shard.count > 1)
                settings.weights = shardWeights(settings, shard);
            io::OutputDirectory out(dir, "--out");
            checkSweepFiles(dir);
            out.create(); // for the lock; removed again if the sweep fails
            const io::FolderLock lock(dir, "thesis-sweep", "--out");
            const SweepResult result = runThesisSweep(settings, reportSweepRun);
            writeSweepFiles(settings, result, dir);
            out.keep();
            reportTotals(result);
        }

        /// --merge N: DIR/shard1-of-N … DIR/shardN-of-N into DIR's own files, as one sweep would have
        /// written them; the sweep's time is the sum of the shards'.
        void mergeShards(const SweepOptions &o)
        {
            const SweepSettings settings = settingsOf(o);
            io::OutputDirectory out(o.out, "--out");
            checkSweepFiles(o.out);
            out.create();
            const io::FolderLock lock(o.out, "thesis-sweep", "--out");
            const SweepResult merged = mergeSweepShards(settings, o.out, o.merge);
            writeSweepFiles(settings, merged, o.out);
            out.keep();
            reportTotals(merged);
        }

        /// How many runs shard K has reported in its Slurm error file (reportSweepRun's "[done/total]").
        ShardProgress reportedProgress(const fs::path &errors)
        {
            static const std::regex reported(R"(^\[([0-9]+)/[0-9]+\] weight )");
            std::istringstream lines(io::readWholeFile(errors.string()));
            ShardProgress progress;
            std::smatch m;
            for (std::string line; std::getline(lines, line);)
                if (std::regex_search(line, m, reported))
                    progress.done = std::stoul(m[1]);
            return progress;
        }

        /// --slurm: the shards as a job array, their merge as a dependent job, with this command's options.
        void runSweepOnSlurm(const SweepOptions &o)
        {
            const SweepSettings settings = settingsOf(o);
            const std::size_t runs = sweepIndices(settings).size();
            if (o.slurm.shards > runs)
                throw InputError("--shards " + std::to_string(o.slurm.shards) + ": the sweep has only " +
                                 std::to_string(runs) + " weight vector(s)");
            io::makeOutputDirectory(o.out, "--out");
            SlurmWork work;
            work.name = "thesis-sweep";
            work.dir = fs::canonical(o.out);
            work.command = {runningExecutable(), "thesis-sweep", "--experiment", o.experiment, "--attractive",
                            o.attractive, "--obstacle", o.obstacle, "--step", io::exactDecimal(o.step)};
            if (o.thesisCompat)
                work.command.push_back("--thesis-compat");
            if (o.noWaypoint)
                work.command.push_back("--no-waypoints");
            if (o.safetyMargin)
            {
                work.command.insert(work.command.end(), {"--safety-margin", io::exactDecimal(*o.safetyMargin)});
            }
            if (o.threads > 0)
                work.command.insert(work.command.end(), {"--threads", std::to_string(o.threads)});
            if (o.weights)
                work.command.insert(work.command.end(), {"--weights", *o.weights});
            work.command.insert(work.command.end(), {"--out", work.dir.string()});
            work.runs = runs;
            work.progress = [dir = work.dir](unsigned shard, unsigned)
            { return reportedProgress(shardErrors(dir, shard)); };
            if (!runOnSlurm(work, o.slurm))
                throw ExitCode{1};
        }

        void runSweepCommand(const SweepOptions &o)
        {
            if (o.slurm.slurm)
                runSweepOnSlurm(o);
            else if (o.merge > 0)
                mergeShards(o);
            else
                runSweep(o);
        }
    } // namespace

    void addThesisSweepCommand(CLI::App &app)
    {
        auto o = std::make_shared<SweepOptions>();
        CLI::App *cmd = app.add_subcommand("thesis-sweep", "the thesis experiment: 64 weight vectors on the pipe scene");
        cmd->add_option("--experiment", o->experiment, "planar | spatial")->required();
        cmd->add_option("--attractive", o->attractive, "eq49 | eq50 (default eq49)");
        cmd->add_option("--obstacle", o->obstacle, "obs1 | obs2 (default obs1)");
        cmd->add_option("--step", o->step, "lattice step δ in cm (default 1)");
        cmd->add_flag("--thesis-compat", o->thesisCompat, "the thesis' own body model and obstacle term");
        cmd->add_flag("--no-waypoints", o->noWaypoint, "plan straight from start to goal");
        cmd->add_option("--safety-margin", o->safetyMargin,
                        "least clearance (cm) a valid configuration exceeds, instead of the scene's safety_margin");
        cmd->add_option("--threads", o->threads, "runs in parallel (default: hardware concurrency)");
        cmd->add_option("--weights", o->weights, "only these weight indices, e.g. 0,7,63 (default all 64)");
        cmd->add_option("-o,--out", o->out, "output directory (runs.csv, summary.json, weights.png)")->required();
        CLI::Option *slurm = addSlurmOptions(*cmd, o->slurm);
        CLI::Option *shard =
            cmd->add_option("--shard", o->shard, "only the K-th of N slices of the weights, into DIR/shardK-of-N: K/N")
                ->excludes(slurm);
        cmd->add_option("--merge", o->merge, "merge DIR/shard1-of-N … DIR/shardN-of-N into DIR: N")
            ->check(atLeast(1))
            ->excludes(slurm)
            ->excludes(shard);
        cmd->callback([o] { runSweepCommand(*o); });
    }
} // namespace crplan::cli
