#include "crplan/results/SweepFiles.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/ExactDecimal.hpp"
#include "crplan/io/InputFile.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/render/Charts.hpp"

#include <nlohmann/json.hpp>

#include <sstream>

namespace crplan
{
    namespace
    {
        namespace fs = std::filesystem;

        std::string csvHeader()
        {
            std::string header;
            for (const SweepCell &cell : sweepRow(SweepRun{}))
                header += (header.empty() ? "" : ",") + std::string(cell.column);
            return header;
        }

        /// Every number exactly (io::exactDecimal): a merged or resumed sweep re-reads the values
        /// that were measured, and a weight vector reads back as the one that was run.
        std::string runsCsv(const SweepResult &result)
        {
            std::ostringstream csv;
            csv << csvHeader() << '\n';
            for (const SweepRun &r : result.runs)
            {
                const char *separator = "";
                for (const SweepCell &cell : sweepRow(r))
                {
                    csv << separator;
                    if (cell.whole)
                        csv << std::size_t(cell.value);
                    else
                        csv << io::exactDecimal(cell.value);
                    separator = ",";
                }
                csv << '\n';
            }
            return csv.str();
        }

        std::string validDefinition(bool thesisCompat)
        {
            return std::string("goal distance sum <= 15 (the scene's tolerance, docs/planners.md) and the path "
                               "re-validates: ") +
                   (thesisCompat ? "every configuration within the Jones limits and clear of the pipe by the thesis' "
                                   "point-sample body (capsule_check: the capsule body and motions)"
                                 : "every state and motion against the capsule body") +
                   ", clear by more than safety_margin";
        }

        /// The summary's leading fields: what the sweep was run with.
        nlohmann::ordered_json settingsJson(const SweepSettings &settings)
        {
            return {{"experiment", toString(settings.experiment)},
                    {"attractive", settings.attractive},
                    {"obstacle", settings.obstacle},
                    {"step", settings.step},
                    {"thesis_compat", settings.thesisCompat},
                    {"waypoint", settings.waypoint},
                    {"max_iterations", settings.maxIterations},
                    {"safety_margin", sweepSafetyMargin(settings)},
                    {"valid_definition", validDefinition(settings.thesisCompat)}};
        }

        nlohmann::ordered_json summaryJson(const SweepSettings &settings, const SweepResult &result)
        {
            nlohmann::ordered_json runs = nlohmann::ordered_json::array();
            for (const SweepRun &r : result.runs)
            {
                nlohmann::ordered_json run = {{"index", r.index},
                                              {"alpha", r.weights.alpha},
                                              {"beta", r.weights.beta},
                                              {"lambda", r.weights.lambda},
                                              {"valid", r.valid()},
                                              {"reached_goal", r.reachedGoal},
                                              {"revalidated", r.revalidated}};
                if (!r.revalidated)
                    run["invalid_reason"] = r.invalidReason;
                if (settings.thesisCompat)
                    run["capsule_check"] = r.capsuleInvalidReason.empty() ? "valid" : r.capsuleInvalidReason;
                runs.push_back(run);
            }
            nlohmann::ordered_json summary = settingsJson(settings);
            summary["runs_count"] = result.runs.size();
            summary["valid_count"] = result.validCount();
            summary["grazing_count"] = result.grazingCount();
            summary["time_s"] = result.time;
            summary["runs"] = runs;
            return summary;
        }

        /// The thesis' Figs 4.5–4.10 for this sweep.
        void drawOutcomes(const SweepSettings &settings, const SweepResult &result, io::OutputFile &file)
        {
            std::vector<WeightOutcome> outcomes;
            for (const SweepRun &r : result.runs)
                outcomes.push_back({r.weights.alpha, r.weights.beta, r.weights.lambda, r.valid()});
            std::ostringstream title, margin;
            if (const double m = sweepSafetyMargin(settings); m > 0.0)
                margin << ", margin " << m << " cm";
            title << toString(settings.experiment) << ", " << settings.attractive << ", " << settings.obstacle
                  << ", step " << settings.step << (settings.thesisCompat ? ", thesis-compat" : "") << margin.str()
                  << (settings.waypoint ? "" : ", no waypoint") << ": " << result.validCount() << " of "
                  << result.runs.size() << " valid";
            drawWeightOctant(outcomes, title.str(), file);
        }

        nlohmann::ordered_json readSummary(const SweepSettings &settings, const fs::path &file)
        {
            if (!fs::exists(file))
                throw InputError(file.string() + ": missing");
            const nlohmann::ordered_json summary =
                nlohmann::ordered_json::parse(io::readWholeFile(file.string()), nullptr, false);
            if (!summary.is_object() || !summary.contains("runs") || !summary["runs"].is_array() ||
                !summary.contains("time_s") || !summary["time_s"].is_number())
                throw InputError(file.string() + ": not a thesis-sweep summary");
            const nlohmann::ordered_json expected = settingsJson(settings);
            for (const auto &[key, value] : expected.items())
                if (!summary.contains(key) || summary[key] != value)
                    throw InputError(file.string() + ": " + key + " is " +
                                     (summary.contains(key) ? summary[key].dump() : "missing") +
                                     ", but this sweep has " + value.dump());
            return summary;
        }

        std::vector<std::string> csvCells(const std::string &line)
        {
            std::vector<std::string> cells;
            std::istringstream row(line);
            for (std::string cell; std::getline(row, cell, ',');)
                cells.push_back(cell);
            return cells;
        }

        /// Fills the run's numbers from its runs.csv row (the columns of sweepRow).
        void readCsvRow(const std::string &line, const std::string &where, SweepRun &run)
        {
            const std::vector<std::string> c = csvCells(line);
            try
            {
                if (c.size() != sweepRow(run).size() || std::stoul(c[0]) != run.index)
                    throw std::invalid_argument("columns");
                run.statesLeg1 = std::stoul(c[4]);
                run.statesLeg2 = std::stoul(c[5]);
                run.goalDistance = std::stod(c[6]);
                run.measures = {std::stod(c[8]),  std::stod(c[9]),  std::stod(c[10]),
                                std::stod(c[11]), std::stod(c[12]), std::stod(c[13])};
                run.minClearance = std::stod(c[14]);
                run.time = std::stod(c[15]);
            }
            catch (const std::logic_error &)
            {
                throw InputError(where + ": '" + line + "' is not the row of weight " + std::to_string(run.index));
            }
        }

        SweepRun runFromSummary(const nlohmann::ordered_json &entry, const std::string &where)
        {
            const std::vector<PotentialWeights> weights = thesisWeights();
            const auto isBoolean = [&](const char *key) { return entry.contains(key) && entry[key].is_boolean(); };
            if (!entry.is_object() || !entry.contains("index") || !entry["index"].is_number_unsigned() ||
                entry["index"].get<std::size_t>() >= weights.size() || !isBoolean("reached_goal") ||
                !isBoolean("revalidated"))
                throw InputError(where + ": run " + entry.dump() + " lacks a valid index, reached_goal or revalidated");
            SweepRun run;
            run.index = entry["index"].get<std::size_t>();
            run.weights = weights[run.index];
            run.reachedGoal = entry["reached_goal"].get<bool>();
            run.revalidated = entry["revalidated"].get<bool>();
            run.invalidReason = entry.value("invalid_reason", "");
            const std::string capsule = entry.value("capsule_check", "valid");
            run.capsuleInvalidReason = capsule == "valid" ? "" : capsule;
            return run;
        }
    } // namespace

    std::vector<SweepCell> sweepRow(const SweepRun &r)
    {
        const PathMeasures &m = r.measures;
        return {{"index", double(r.index), true},
                {"alpha", r.weights.alpha, false},
                {"beta", r.weights.beta, false},
                {"lambda", r.weights.lambda, false},
                {"states_leg1", double(r.statesLeg1), true},
                {"states_leg2", double(r.statesLeg2), true},
                {"goal_distance", r.goalDistance, false},
                {"valid", r.valid() ? 1.0 : 0.0, true},
                {"eta1", m.eta1, false},
                {"eta2", m.eta2, false},
                {"eta3", m.eta3, false},
                {"eta4", m.eta4, false},
                {"eta5", m.eta5, false},
                {"eta6", m.eta6, false},
                {"min_clearance", r.minClearance, false},
                {"time_s", r.time, false}};
    }

    void checkSweepFiles(const fs::path &dir)
    {
        for (const char *name : {"runs.csv", "summary.json", "weights.png"})
            io::checkOutputTarget(dir / name, "--out", true);
    }

    void writeSweepFiles(const SweepSettings &settings, const SweepResult &result, const fs::path &dir)
    {
        io::OutputSet files;
        files.addBytes(dir / "runs.csv", runsCsv(result), "--out");
        files.addBytes(dir / "summary.json", summaryJson(settings, result).dump(2) + "\n", "--out");
        drawOutcomes(settings, result, files.add(dir / "weights.png", "--out"));
        files.commit();
    }

    SweepResult readSweepFiles(const SweepSettings &settings, const fs::path &dir)
    {
        const fs::path summaryFile = dir / "summary.json", csvFile = dir / "runs.csv";
        const nlohmann::ordered_json summary = readSummary(settings, summaryFile);
        std::istringstream csv(io::readWholeFile(csvFile.string()));
        std::string line;
        if (!std::getline(csv, line) || line != csvHeader())
            throw InputError(csvFile.string() + ": missing, or not a thesis-sweep runs.csv");
        SweepResult result;
        result.time = summary["time_s"].get<double>();
        for (const auto &entry : summary["runs"])
        {
            result.runs.push_back(runFromSummary(entry, summaryFile.string()));
            if (!std::getline(csv, line))
                throw InputError(csvFile.string() + ": no row for weight " + std::to_string(result.runs.back().index));
            readCsvRow(line, csvFile.string(), result.runs.back());
        }
        if (std::getline(csv, line))
            throw InputError(csvFile.string() + ": more rows than " + summaryFile.string() + " has runs");
        return result;
    }

    std::vector<std::size_t> shardWeights(const SweepSettings &settings, Shard shard)
    {
        const std::vector<std::size_t> all = sweepIndices(settings);
        if (shard.count > all.size())
            throw InputError("--shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                             ": the sweep has only " + std::to_string(all.size()) + " weight vector(s)");
        const RunRange range = shardRuns(unsigned(all.size()), shard);
        return {all.begin() + range.first, all.begin() + range.first + range.count};
    }

    fs::path shardDirectory(const fs::path &out, Shard shard)
    {
        return out / ("shard" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count));
    }

    SweepResult mergeSweepShards(const SweepSettings &settings, const fs::path &dir, unsigned count)
    {
        SweepResult merged;
        for (unsigned k = 1; k <= count; ++k)
        {
            const Shard shard{k, count};
            const fs::path shardDir = shardDirectory(dir, shard);
            SweepResult part;
            try
            {
                part = readSweepFiles(settings, shardDir);
            }
            catch (const InputError &e)
            {
                throw InputError("--merge " + std::to_string(count) + ": shard " + std::to_string(k) +
                                 " did not finish, or not with these settings: " + e.what());
            }
            std::vector<std::size_t> indices;
            for (const SweepRun &run : part.runs)
                indices.push_back(run.index);
            if (indices != shardWeights(settings, shard))
                throw InputError("--merge " + std::to_string(count) + ": " + shardDir.string() +
                                 " holds other weights than shard " + std::to_string(k) + " of this sweep");
            merged.runs.insert(merged.runs.end(), part.runs.begin(), part.runs.end());
            merged.time += part.time;
        }
        return merged;
    }
} // namespace crplan
