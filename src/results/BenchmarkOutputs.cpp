#include "crplan/results/BenchmarkOutputs.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/io/ScratchDirectory.hpp"
#include "crplan/io/Subprocess.hpp"
#include "crplan/results/PlannerOutcomes.hpp"
#include "crplan/view/BenchmarkReport.hpp"

#include <iostream>
#include <sstream>
#include <tuple>

namespace crplan
{
    namespace
    {
        namespace fs = std::filesystem;

        constexpr const char *statisticsTool = "ompl_benchmark_statistics";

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
    } // namespace

    void checkBenchmarkOutputTargets(const fs::path &dir, const std::string &stem, const std::string &option)
    {
        for (const char *extension : {".log", ".db", ".pdf", ".png", ".html"})
            io::checkOutputTarget(dir / (stem + extension), option, true);
    }

    BenchmarkOutputs addBenchmarkOutputs(const BenchmarkConfig &config, const BenchmarkResult &result,
                                         const fs::path &dir, const std::string &stem, io::OutputSet &files)
    {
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
        return {outcomes, written};
    }
} // namespace crplan
