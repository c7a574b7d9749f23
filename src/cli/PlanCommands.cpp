// `crplan planners` and `crplan plan`: list the planners, plan a scene.
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "crplan/experiment/PathFile.hpp"

#include "crplan/base/TimeLimit.hpp"
#include "crplan/collision/FieldClearances.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/render/SceneRenderer.hpp"
#include "crplan/render/ImageCanvas.hpp"
#include "crplan/view/ViewerPage.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        struct PlanOptions
        {
            std::string scene;
            std::string planner;
            std::vector<std::string> set;
            double time{5.0};
            std::optional<std::uint64_t> seed; ///< none: OMPL's own, reported
            std::string objective{"path_length"};
            std::string interpolation; ///< empty: the scene's
            bool noWaypoints{false};
            bool noSimplify{false};
            std::string out;
            std::string render;
            std::string view;
            bool json{false};
        };

        nlohmann::ordered_json summaryJson(const PlanResult &r, std::uint64_t seed)
        {
            nlohmann::ordered_json legs = nlohmann::ordered_json::array();
            for (const auto &leg : r.legs)
            {
                legs.push_back({{"target", leg.target},
                                {"status", toString(leg.status)},
                                {"states", leg.states},
                                {"time_s", leg.time},
                                {"goal_distance", leg.goalDistance},
                                {"iterations", leg.iterations}});
                if (!leg.stop.empty())
                    legs.back()["stop"] = leg.stop;
            }
            nlohmann::ordered_json out = {{"planner", r.planner},
                                          {"status", toString(r.status)},
                                          {"states", r.path.size()},
                                          {"time_s", r.time},
                                          {"setup_s", r.setupTime},
                                          {"goal_distance", r.goalDistance},
                                          {"iterations", r.iterations},
                                          {"valid", r.valid},
                                          {"seed", seed},
                                          {"legs", legs}};
            if (!r.valid)
                out["invalid_reason"] = r.invalidReason;
            return out;
        }

        /// The distance fields the planning context built with its world, before any timer
        /// (docs/motion-model.md §4): how long they took and whether the cache held them all.
        nlohmann::ordered_json fieldsJson(const CollisionWorld &world)
        {
            double seconds = 0.0;
            bool cached = true;
            if (const auto fields = world.distanceFields())
                for (std::size_t o = 0; o < fields->obstacleCount(); ++o)
                    if (fields->field(o) != nullptr)
                    {
                        seconds += fields->builds()[o].seconds;
                        cached = cached && fields->builds()[o].fromCache;
                    }
            return {{"fields_s", seconds}, {"fields_from_cache", cached}};
        }

        std::string summaryText(const PlanResult &r, std::uint64_t seed)
        {
            std::ostringstream out;
            out << r.planner << ": " << toString(r.status) << ", " << r.path.size() << " states, " << r.time
                << " s (set-up " << r.setupTime << " s), goal distance " << r.goalDistance << ", iterations " << r.iterations << ", seed " << seed
                << (r.valid ? ", path re-validated" : ", INVALID: " + r.invalidReason) << "\n";
            for (const auto &leg : r.legs)
                out << "  leg to " << leg.target << ": " << toString(leg.status) << ", " << leg.states << " states, "
                    << leg.time << " s, distance " << leg.goalDistance
                    << (leg.stop.empty() ? "" : ", stopped by " + leg.stop) << "\n";
            return out.str();
        }

        int exitCodeOf(PlanStatus status)
        {
            return status == PlanStatus::Exact ? 0 : status == PlanStatus::Approximate ? 3 : 4;
        }

        void runPlan(const PlanOptions &o)
        {
            // OMPL seeds every RNG from this; it must happen before the first RNG is created. Reported
            // is the seed OMPL uses (its own when none is given; 1 for 0), so it repeats the plan.
            if (o.seed)
                ompl::RNG::setSeed(*o.seed);
            const std::uint64_t seed = ompl::RNG::getSeed();
            checkTimeLimit(o.time, "--time");
            if (!o.render.empty())
                imageFormatOf(o.render); // a bad extension fails before planning
            if (!o.view.empty())
                checkViewerOutput(o.view, "--view");
            const std::pair<const std::string &, const char *> outputs[] = {
                {o.out, "--out"}, {o.render, "--render"}, {o.view, "--view"}};
            for (const auto &[file, option] : outputs)
                if (!file.empty())
                    io::checkOutputTarget(file, option);
            const std::optional<ShapeInterpolation> interpolation =
                o.interpolation.empty() ? std::nullopt
                                        : std::optional(parseShapeInterpolation(o.interpolation, "--interpolation"));
            Scene scene = loadScene(o.scene);
            if (interpolation)
                scene.interpolation = *interpolation;
            auto context = std::make_shared<const PlanningContext>(std::move(scene));
            PlanRequest request;
            request.planner = o.planner;
            request.parameters = parseSettings(o.set);
            request.timePerLeg = o.time;
            request.waypoints = !o.noWaypoints;
            request.simplify = !o.noSimplify;
            request.objective = parsePathObjective(o.objective);
            const PlanResult result = planScene(context, request);
            io::OutputSet files; // all of them or none
            if (!o.out.empty() && result.path.size() > 1)
                files.addBytes(o.out, pathFileText(context->scene().robot, result.path, context->scene().interpolation), "--out");
            if (!o.render.empty())
            {
                RenderOptions picture;
                picture.title = std::filesystem::path(o.scene).filename().string() + ": " + result.planner + ", " + toString(result.status) + ", " +
                                std::to_string(result.path.size()) + " states";
                renderScene(context->scene(), result.path, picture, files.add(o.render, "--render"));
            }
            if (!o.view.empty() && !result.path.empty())
                files.addBytes(o.view, viewerPage(context->scene(), {{result.planner, result.path}}), "--view");
            nlohmann::ordered_json summary = summaryJson(result, seed);
            summary.update(fieldsJson(context->world()));
            files.commit(report(o.json, summary, summaryText(result, seed)));
            if (result.status != PlanStatus::Exact)
                throw ExitCode{exitCodeOf(result.status)};
        }

        /// --seed's value: OMPL's seeds are std::uint_fast32_t, 64 bits here, and every one of them
        /// (such as those OMPL draws itself) is accepted. Decimal digits only: no sign, no 0x.
        std::uint64_t parseSeed(const std::string &text)
        {
            static_assert(std::numeric_limits<std::uint_fast32_t>::max() == std::numeric_limits<std::uint64_t>::max(),
                          "OMPL's seed type is 64 bits");
            std::uint64_t seed = 0;
            const char *end = text.data() + text.size();
            const auto [stop, error] = std::from_chars(text.data(), end, seed);
            if (text.empty() || text.front() == '+' || error != std::errc() || stop != end)
                throw InputError("--seed: must be a whole number from 0 to " +
                                 std::to_string(std::numeric_limits<std::uint64_t>::max()) + " (got '" + text + "')");
            return seed;
        }

        /// A parameter's default as JSON of its kind: a number, true or false, else the text (so also
        /// OMPL's "inf": JSON has no infinity).
        nlohmann::ordered_json defaultJson(const std::string &value, const ParameterDomain &domain)
        {
            const char *end = value.data() + value.size();
            double number = 0.0;
            const bool isNumber =
                !value.empty() && std::from_chars(value.data(), end, number).ptr == end && std::isfinite(number);
            switch (domain.kind)
            {
            case ParameterDomain::Kind::Boolean:
                return value == "1" || value == "true";
            case ParameterDomain::Kind::Integer:
                return isNumber ? nlohmann::ordered_json(static_cast<long long>(number)) : nlohmann::ordered_json(value);
            case ParameterDomain::Kind::Real:
                return isNumber ? nlohmann::ordered_json(number) : nlohmann::ordered_json(value);
            default:
                return value;
            }
        }

        void runPlanners(bool json)
        {
            nlohmann::ordered_json list = nlohmann::ordered_json::array();
            std::ostringstream text;
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); // reading some defaults warns of no-op options
            for (const auto &entry : plannerCatalogue())
            {
                const auto params = plannerDefaults(entry.name);
                nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
                nlohmann::ordered_json allowed = nlohmann::ordered_json::object();
                text << entry.name << " (" << toString(entry.kind) << ") — " << entry.description << "\n";
                for (const auto &[key, domain] : plannerDomains(entry.name))
                {
                    parameters[key] = defaultJson(params.at(key), domain);
                    allowed[key] = domain.describe();
                    text << "    " << key << " = " << params.at(key) << "  (" << domain.describe() << ")\n";
                }
                list.push_back({{"name", entry.name},
                                {"kind", toString(entry.kind)},
                                {"description", entry.description},
                                {"parameters", parameters},
                                {"allowed", allowed}});
            }
            emit(json, {{"planners", list}}, text.str());
        }
    } // namespace

    void addPlanCommands(CLI::App &app)
    {
        auto o = std::make_shared<PlanOptions>();
        CLI::App *plan = app.add_subcommand("plan", "plan a scene: start, waypoints, goal");
        plan->add_option("scene", o->scene, "scene YAML")->required();
        plan->add_option("--planner", o->planner, "planner name (see `crplan planners`)")->required();
        plan->add_option("--set", o->set, "planner parameter key=value (repeatable)");
        plan->add_option("--time", o->time, "time limit per leg, seconds (default 5)");
        plan->add_option_function<std::string>(
            "--seed", [o](const std::string &text) { o->seed = parseSeed(text); },
            "random seed, 0 to 2^64-1 (the same seed gives the same path; a plan reports its seed)");
        plan->add_option("--objective", o->objective,
                         "what optimising planners minimise: path_length (default), workspace_length, "
                         "actuator_change, clearance");
        plan->add_option("--interpolation", o->interpolation,
                         "the motion model: actuator or bending (docs/motion-model.md); default: the scene's "
                         "interpolation key, else actuator");
        plan->add_flag("--no-waypoints", o->noWaypoints, "plan straight from start to goal");
        plan->add_flag("--no-simplify", o->noSimplify, "keep sampling planners' raw paths");
        plan->add_option("-o,--out", o->out, "write the path as JSON");
        plan->add_option("--render", o->render, "draw the scene and the path (.png, .svg or .pdf; yz view)");
        plan->add_option("--view", o->view, "write the 3-D viewer page of the scene and the path (.html)");
        plan->add_flag("--json", o->json, "print the summary as JSON");
        plan->callback([o] { runPlan(*o); });

        auto json = std::make_shared<bool>(false);
        CLI::App *planners = app.add_subcommand("planners", "list the planners and their parameters");
        planners->add_flag("--json", *json, "print JSON");
        planners->callback([json] { runPlanners(*json); });
    }
} // namespace crplan::cli
