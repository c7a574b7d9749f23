// `crplan benchmark CONFIG.yaml --out DIR [--shard K/N] [--resume] [--merge N] [--slurm …]`: an OMPL
// benchmark of a scene's planners, each run in a child process and kept in DIR/<stem>.journal as it ends,
// written as OMPL's log and (with ompl_benchmark_statistics installed) a Planner Arena database; --slurm
// runs the shards and their merge as Slurm jobs (BenchmarkOnSlurm.hpp).
#include "CliSupport.hpp"
#include "crplan/io/Duration.hpp"
#include "Commands.hpp"
#include "OptionRanges.hpp"
#include "SlurmOptions.hpp"
#include "crplan/results/PlannerOutcomes.hpp"
#include "crplan/io/Subprocess.hpp"

#include "crplan/cluster/BenchmarkOnSlurm.hpp"
#include "crplan/experiment/BenchmarkRun.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/io/FolderLock.hpp"
#include "crplan/io/OutputDirectory.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/io/ScratchDirectory.hpp"
#include "crplan/view/BenchmarkReport.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <tuple>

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

        constexpr const char *statisticsTool = "ompl_benchmark_statistics";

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

        /// What a failed tool said last: its final lines, at most 2,000 bytes (a Python traceback
        /// ends with the reason).
        std::string lastLines(const std::string &output)
        {
            std::vector<std::string> lines;
            std::istringstream in(output);
            for (std::string line; std::getline(in, line);)
                if (!line.empty())
                    lines.push_back(line);
            std::string tail;
            for (auto line = lines.rbegin(); line != lines.rend() && tail.size() + line->size() < 2000 &&
                                             line - lines.rbegin() < 6;
                 ++line)
                tail = *line + "\n" + tail;
            if (tail.empty())
                return "(it printed nothing)";
            tail.pop_back();
            return tail;
        }

        /// Adds DIR/<stem>.db, which the tool builds from the log, to `files`, and DIR/<stem>.pdf (the
        /// tool's plots) when the tool can plot (it offers --plot only with matplotlib); returns their
        /// names. The tool writes into a scratch folder, so nothing of it stays if it fails.
        std::vector<std::string> addDatabase(const std::string &tool, io::OutputFile &log, io::OutputSet &files,
                                             const fs::path &dir, const std::string &stem)
        {
            log.finish(); // the tool reads it by name
            const io::ScratchDirectory scratch(dir);
            const fs::path db = scratch.path() / (stem + ".db");
            const std::vector<std::string> argv{tool, "-d", db.string(), log.temporary().string()};
            std::vector<std::string> withPlots = argv;
            withPlots.push_back("--plot");
            auto [status, output] = io::runProgramCapturing(withPlots);
            const bool plotted = status == 0;
            if (!plotted && output.find("unrecognized arguments: --plot") != std::string::npos)
            {
                std::cerr << "crplan: " << statisticsTool << " cannot plot (python3-matplotlib missing): no "
                          << stem << ".pdf\n";
                std::tie(status, output) = io::runProgramCapturing(argv);
            }
            if (status != 0)
                throw InputError(std::string(statisticsTool) + " failed (exit status " + std::to_string(status) +
                                 "), so nothing was written (the runs stay in the journal; --resume writes the "
                                 "outputs without running them again):\n" + lastLines(output));
            std::vector<std::string> written{(dir / (stem + ".db")).string()};
            files.add(written.back(), "--out").adopt(db);
            if (plotted)
            {
                written.push_back((dir / (stem + ".pdf")).string());
                files.add(written.back(), "--out").adopt(fs::path(db).replace_extension(".pdf"));
            }
            return written;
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

        /// A problem-set benchmark's results per family: a chart each (PNG and PDF) and the tables of
        /// all of them in markdown.
        void addFamilyResults(const std::vector<FamilyOutcome> &families, const std::string &stem, const fs::path &dir,
                              io::OutputSet &files, std::vector<std::string> &written)
        {
            if (families.empty())
                return;
            for (const FamilyOutcome &f : families)
                for (const char *extension : {".png", ".pdf"})
                {
                    written.push_back((dir / (stem + ".family-" + f.family + extension)).string());
                    drawPlannerComparison(f.planners,
                                          stem + ": family " + f.family + ", " + std::to_string(f.problems) + " problems",
                                          files.add(written.back(), "--out"));
                }
            written.push_back((dir / (stem + ".families.md")).string());
            files.addBytes(written.back(), familySummary(families, stem), "--out");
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
            for (const char *extension : {".log", ".db", ".pdf", ".png", ".html"})
                io::checkOutputTarget(dir / (stem + extension), "--out", true);
            // One command at a time writes these outputs (shards have stems of their own); DIR goes
            // again if the planners or parameters turn out wrong before anything is in it.
            io::OutputDirectory out(dir, "--out");
            out.create();
            const io::FolderLock lock(dir, stem, "--out");

            const BenchmarkResult result = runOrMerge(o, config, shard);
            out.keep();
            io::OutputSet files; // all of them or none
            std::vector<std::string> written{(dir / (stem + ".log")).string()};
            io::OutputFile &log = files.add(written.back(), "--out");
            log.write(result.log);
            if (const std::string tool = io::findOnPath(statisticsTool); !tool.empty())
            {
                const auto more = addDatabase(tool, log, files, dir, stem);
                written.insert(written.end(), more.begin(), more.end());
            }
            else
                std::cerr << "crplan: " << statisticsTool << " is not on PATH (Debian package ompl-demos): no "
                          << stem << ".db\n";

            const std::vector<PlannerOutcome> outcomes = plannerOutcomes(result.experiment);
            const std::string title =
                stem + ": " + (config.problems.empty() ? fs::path(config.scene).filename().string()
                                                       : std::to_string(config.problems.size()) + " problems");
            written.push_back((dir / (stem + ".png")).string());
            drawPlannerComparison(outcomes, title, files.add(written.back(), "--out"));
            written.push_back((dir / (stem + ".html")).string());
            const std::vector<FamilyOutcome> families = familyOutcomes(result.experiment);
            files.addBytes(written.back(), benchmarkReport(outcomes, title, families), "--out");
            addFamilyResults(families, stem, dir, files, written);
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
