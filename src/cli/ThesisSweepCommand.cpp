// `crplan thesis-sweep`: the thesis experiment (docs/experiment.md) over its 64 weight vectors, written as
// DIR/runs.csv, DIR/summary.json and DIR/weights.png.
#include "CliSupport.hpp"
#include "Commands.hpp"

#include "crplan/render/Charts.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/experiment/ThesisExperiment.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        struct SweepOptions
        {
            std::string experiment;
            std::string attractive{"eq49"};
            std::string obstacle{"obs1"};
            double step{1.0};
            bool thesisCompat{false};
            bool noWaypoint{false};
            unsigned threads{0};
            std::string weights;
            std::string out;
        };

        /// "0,7,63" → {0, 7, 63}; the range and repeats are checked by runThesisSweep.
        std::vector<std::size_t> parseIndices(const std::string &text)
        {
            std::vector<std::size_t> indices;
            std::stringstream all(text);
            std::string item;
            while (std::getline(all, item, ','))
            {
                const bool digits = !item.empty() && item.find_first_not_of("0123456789") == std::string::npos;
                if (!digits || item.size() > 9)
                    throw InputError("--weights '" + text + "': '" + item +
                                     "' is not a weight index (expected indices 0 … 63 separated by commas)");
                indices.push_back(std::stoul(item));
            }
            if (indices.empty())
                throw InputError("--weights: no index given");
            return indices;
        }

        std::string runsCsv(const SweepResult &result)
        {
            std::ostringstream csv;
            csv.precision(12);
            csv << "index,alpha,beta,lambda,states_leg1,states_leg2,goal_distance,valid,eta1,eta2,eta3,eta4,eta5,eta6,"
                   "time_s\n";
            for (const SweepRun &r : result.runs)
            {
                const PathMeasures &m = r.measures;
                csv << r.index << ',' << r.weights.alpha << ',' << r.weights.beta << ',' << r.weights.lambda << ','
                    << r.statesLeg1 << ',' << r.statesLeg2 << ',' << r.goalDistance << ',' << (r.valid() ? 1 : 0)
                    << ',' << m.eta1 << ',' << m.eta2 << ',' << m.eta3 << ',' << m.eta4 << ',' << m.eta5 << ','
                    << m.eta6 << ',' << r.time << '\n';
            }
            return csv.str();
        }

        std::string validDefinition(bool thesisCompat)
        {
            return std::string("goal distance sum <= 15 (the scene's tolerance, docs/planners.md) and the path re-validates: ") +
                   (thesisCompat ? "every configuration within the Jones limits and clear of the pipe by the thesis' "
                                   "point-sample body (capsule_check: the capsule body and motions)"
                                 : "every state and motion against the capsule body");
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
            return {{"experiment", toString(settings.experiment)},
                    {"attractive", settings.attractive},
                    {"obstacle", settings.obstacle},
                    {"step", settings.step},
                    {"thesis_compat", settings.thesisCompat},
                    {"waypoint", settings.waypoint},
                    {"max_iterations", settings.maxIterations},
                    {"valid_definition", validDefinition(settings.thesisCompat)},
                    {"runs_count", result.runs.size()},
                    {"valid_count", result.validCount()},
                    {"time_s", result.time},
                    {"runs", runs}};
        }

        /// The thesis' Figs 4.5–4.10 for this sweep.
        void drawOutcomes(const SweepSettings &settings, const SweepResult &result, const std::string &path)
        {
            std::vector<WeightOutcome> outcomes;
            for (const SweepRun &r : result.runs)
                outcomes.push_back({r.weights.alpha, r.weights.beta, r.weights.lambda, r.valid()});
            std::ostringstream title;
            title << toString(settings.experiment) << ", " << settings.attractive << ", " << settings.obstacle
                  << ", step " << settings.step << (settings.thesisCompat ? ", thesis-compat" : "")
                  << (settings.waypoint ? "" : ", no waypoint") << ": " << result.validCount() << " of "
                  << result.runs.size() << " valid";
            drawWeightOctant(outcomes, title.str(), path);
        }

        void reportProgress(const SweepRun &r, std::size_t done, std::size_t total)
        {
            std::ostringstream line;
            line.precision(4);
            line << "[" << done << "/" << total << "] weight " << r.index << " (" << r.weights.alpha << ", "
                 << r.weights.beta << ", " << r.weights.lambda << "): " << (r.valid() ? "valid" : "not valid")
                 << ", states " << r.statesLeg1 << " + " << r.statesLeg2 << ", goal distance " << r.goalDistance
                 << ", " << r.time << " s\n";
            std::cerr << line.str() << std::flush;
        }

        void runSweep(const SweepOptions &o)
        {
            SweepSettings settings;
            settings.experiment = parseThesisExperiment(o.experiment);
            settings.attractive = o.attractive;
            settings.obstacle = o.obstacle;
            settings.step = o.step;
            settings.thesisCompat = o.thesisCompat;
            settings.waypoint = !o.noWaypoint;
            settings.threads = o.threads;
            if (!o.weights.empty())
                settings.weights = parseIndices(o.weights);
            checkSweepSettings(settings);
            prepareOutputDirectory(o.out);
            const SweepResult result = runThesisSweep(settings, reportProgress);
            const std::filesystem::path dir(o.out);
            writeAtomically((dir / "runs.csv").string(), runsCsv(result));
            writeAtomically((dir / "summary.json").string(), summaryJson(settings, result).dump(2) + "\n");
            drawOutcomes(settings, result, (dir / "weights.png").string());
            std::cerr << result.validCount() << " of " << result.runs.size() << " runs valid, " << result.time
                      << " s\n";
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
        cmd->add_flag("--no-waypoint", o->noWaypoint, "plan straight from start to goal");
        cmd->add_option("--threads", o->threads, "runs in parallel (default: hardware concurrency)");
        cmd->add_option("--weights", o->weights, "only these weight indices, e.g. 0,7,63 (default all 64)");
        cmd->add_option("--out", o->out, "output directory (runs.csv, summary.json, weights.png)")->required();
        cmd->callback([o] { runSweep(*o); });
    }
} // namespace crplan::cli
