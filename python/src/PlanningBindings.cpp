// Planning a scene with any registered planner (docs/planners.md) and the planners' catalogue.
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "SceneHandle.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/experiment/PathMeasures.hpp"
#include "crplan/experiment/PlanProfile.hpp"
#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/planners/PlannerRegistry.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <random>
#include <tuple>

namespace crplan::python
{
    namespace
    {
        /// A plan with what Python reads of it.
        struct PlanOutcome
        {
            PlanResult result;
            Robot robot;
            std::uint64_t seed{0};
            ShapeInterpolation interpolation{ShapeInterpolation::ActuatorLengths}; ///< the path's motion model
            std::optional<PathMeasures> measures; ///< none without a path
        };

        /// OMPL parameters are strings; Python's True/False become OMPL's 1/0.
        std::map<std::string, std::string> parameterStrings(const py::dict &params)
        {
            std::map<std::string, std::string> out;
            for (const auto &[key, value] : params)
            {
                const std::string name = py::str(key);
                out[name] = py::isinstance<py::bool_>(value) ? (value.cast<bool>() ? "1" : "0")
                                                              : std::string(py::str(value));
            }
            return out;
        }

        /// OMPL derives every planner's random numbers from this seed, so the same seed gives the same
        /// path. After the first plan OMPL logs an error that seeding comes late; it still reseeds the
        /// generator of the seeds of RNGs made later, which is all planning needs.
        void seedOmpl(std::uint64_t seed)
        {
            const auto level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(std::uint_fast32_t(seed));
            ompl::msg::setLogLevel(level);
        }

        /// OMPL's seeds are std::uint_fast32_t, 64 bits here: every whole number in [0, 2^64) is one,
        /// as those freshSeed draws, so every reported seed (PlanResult.seed) is accepted back.
        static_assert(sizeof(std::uint_fast32_t) == sizeof(std::uint64_t), "OMPL's seed type is 64 bits");

        std::uint64_t freshSeed()
        {
            std::random_device device;
            return std::uint64_t(device()) << 32 | std::uint64_t(device());
        }

        std::optional<std::uint64_t> seedOf(const py::object &seed)
        {
            if (seed.is_none())
                return std::nullopt;
            const std::string range = "seed must be a whole number in [0, 18446744073709551615]";
            if (py::isinstance<py::bool_>(seed) || !PyIndex_Check(seed.ptr()))
                throw InputError(range + ", got " + std::string(py::repr(seed)));
            const auto whole = py::reinterpret_steal<py::object>(PyNumber_Index(seed.ptr()));
            const unsigned long long value = whole ? PyLong_AsUnsignedLongLong(whole.ptr()) : 0;
            if (!whole || PyErr_Occurred())
            {
                PyErr_Clear();
                throw InputError(range + ", got " + std::string(py::repr(seed)));
            }
            return std::uint64_t(value);
        }

        PlanOutcome plan(const SceneHandle &h, const std::string &planner, const py::dict &params, double time,
                         const py::object &seedGiven, bool waypoints, bool simplify, const std::string &objective,
                         const std::optional<std::string> &interpolation)
        {
            if (!(time > 0.0) || !std::isfinite(time))
                throw InputError("time must be a finite number of seconds > 0");
            const std::optional<std::uint64_t> seed = seedOf(seedGiven);
            PlanRequest request;
            request.planner = planner;
            request.parameters = parameterStrings(params);
            request.timePerLeg = time;
            request.waypoints = waypoints;
            request.simplify = simplify;
            request.objective = parsePathObjective(objective);
            Scene scene = *h.scene;
            if (interpolation)
                scene.interpolation = parseShapeInterpolation(*interpolation, "interpolation");
            PlanOutcome outcome{{}, h.scene->robot, 0, scene.interpolation, std::nullopt};
            py::gil_scoped_release release;
            // Without a seed, a fresh one: OMPL's own (RNG::getSeed) is the process's first, which
            // repeats no plan after the first.
            outcome.seed = seed ? *seed : freshSeed();
            seedOmpl(outcome.seed);
            // A context per plan: nothing is shared between plans in concurrent threads.
            const auto context = std::make_shared<const PlanningContext>(std::move(scene));
            outcome.result = planScene(context, request);
            if (!outcome.result.path.empty())
                outcome.measures = measurePath(h.scene->robot, outcome.result.path,
                                               *makeClearancePotential(context->world(), ObstacleVariant::Obs1));
            return outcome;
        }

        /// The library's plan profile as the dict of `crplan perf --kind plan --json`, with the seed.
        py::dict perfPlan(const SceneHandle &h, const std::string &planner, long long runs, const py::dict &params,
                          double time, const py::object &seedGiven, bool waypoints, bool simplify,
                          const std::string &objective)
        {
            if (!(time > 0.0) || !std::isfinite(time))
                throw InputError("time must be a finite number of seconds > 0");
            if (runs < 1 || runs > 100000)
                throw InputError("runs must be between 1 and 100000 (got " + std::to_string(runs) + ")");
            const std::optional<std::uint64_t> seed = seedOf(seedGiven);
            PlanProfileSettings settings;
            settings.request.planner = planner;
            settings.request.parameters = parameterStrings(params);
            settings.request.timePerLeg = time;
            settings.request.waypoints = waypoints;
            settings.request.simplify = simplify;
            settings.request.objective = parsePathObjective(objective);
            settings.runs = unsigned(runs);
            std::string json;
            std::uint64_t used = 0;
            {
                py::gil_scoped_release release;
                used = seed ? *seed : freshSeed();
                seedOmpl(used);
                json = planProfileJson(profilePlan(*h.scene, settings));
            }
            py::dict out = py::module_::import("json").attr("loads")(json);
            out["seed"] = used;
            return out;
        }

        py::object measures(const PlanOutcome &o)
        {
            if (!o.measures)
                return py::none();
            const PathMeasures &m = *o.measures;
            return py::dict(py::arg("eta1") = m.eta1, py::arg("eta2") = m.eta2, py::arg("eta3") = m.eta3,
                            py::arg("eta4") = m.eta4, py::arg("eta5") = m.eta5, py::arg("eta6") = m.eta6);
        }

        py::array_t<double> pathXyz(const PlanOutcome &o)
        {
            std::vector<Points> points;
            for (const Shape &shape : o.result.path)
                points.push_back(forwardKinematics(o.robot, shape));
            return pointsArray(points, o.robot.size());
        }

        /// A parameter's default as a value of its kind: bool, int or float (OMPL's "inf" as
        /// math.inf), else the text.
        py::object typedDefault(const std::string &value, const ParameterDomain &domain)
        {
            char *end = nullptr;
            const double number = value.empty() ? 0.0 : std::strtod(value.c_str(), &end);
            const bool isNumber = end == value.c_str() + value.size() && !value.empty();
            switch (domain.kind)
            {
            case ParameterDomain::Kind::Boolean:
                return py::bool_(value == "1" || value == "true");
            case ParameterDomain::Kind::Integer:
                return isNumber && std::isfinite(number) ? py::object(py::int_((long long)number)) : py::str(value);
            case ParameterDomain::Kind::Real:
                return isNumber ? py::object(py::float_(number)) : py::str(value);
            default:
                return py::str(value);
            }
        }

        py::list planners()
        {
            py::list out;
            std::vector<std::tuple<PlannerEntry, std::map<std::string, std::string>,
                                   std::map<std::string, ParameterDomain>>> entries;
            {
                py::gil_scoped_release release;
                const auto level = ompl::msg::getLogLevel();
                ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); // reading some defaults warns of no-op options
                for (const auto &entry : plannerCatalogue())
                    entries.emplace_back(entry, plannerDefaults(entry.name), plannerDomains(entry.name));
                ompl::msg::setLogLevel(level);
            }
            for (const auto &[entry, defaults, domains] : entries)
            {
                py::dict parameters;
                for (const auto &[key, domain] : domains)
                    parameters[py::str(key)] = typedDefault(defaults.at(key), domain);
                out.append(py::dict(py::arg("name") = entry.name, py::arg("kind") = toString(entry.kind),
                                    py::arg("description") = entry.description,
                                    py::arg("parameters") = parameters));
            }
            return out;
        }
    } // namespace

    void bindPlanning(py::module_ &m)
    {
        py::class_<LegResult>(m, "Leg", "One leg of a plan: from the previous target to `target`.")
            .def_readonly("target", &LegResult::target, "\"waypoints[i]\" or \"goal\"")
            .def_property_readonly("status", [](const LegResult &l) { return toString(l.status); },
                                   "\"exact\", \"approximate\" or \"failed\"")
            .def_readonly("states", &LegResult::states, "configurations of this leg, its start included")
            .def_readonly("time", &LegResult::time, "seconds")
            .def_readonly("goal_distance", &LegResult::goalDistance, "to this leg's target [cm]")
            .def_readonly("iterations", &LegResult::iterations, "the planner's iterations on this leg");

        py::class_<PlanOutcome>(m, "PlanResult", "What plan() returns.")
            .def_property_readonly("planner", [](const PlanOutcome &o) { return o.result.planner; }, "the planner's name")
            .def_property_readonly("status", [](const PlanOutcome &o) { return toString(o.result.status); },
                                   "\"exact\", \"approximate\" or \"failed\"")
            .def_property_readonly("exact", [](const PlanOutcome &o) { return o.result.status == PlanStatus::Exact; },
                                   "the path ends within the goal tolerance and re-validates")
            .def_property_readonly("valid", [](const PlanOutcome &o) { return o.result.valid; },
                                   "every state and motion of the path re-validated")
            .def_property_readonly("invalid_reason", [](const PlanOutcome &o) { return o.result.invalidReason; },
                                   "what failed re-validation (empty when valid)")
            .def_property_readonly("time", [](const PlanOutcome &o) { return o.result.time; },
                                   "seconds, set-up and every leg")
            .def_property_readonly("setup_time", [](const PlanOutcome &o) { return o.result.setupTime; },
                                   "seconds in the planner's set-up (distance fields), before any leg's time limit")
            .def_property_readonly("goal_distance", [](const PlanOutcome &o) { return o.result.goalDistance; },
                                   "last configuration to the scene's goal [cm]")
            .def_property_readonly("iterations", [](const PlanOutcome &o) { return o.result.iterations; },
                                   "the planner's iterations over all legs")
            .def_readonly("seed", &PlanOutcome::seed,
                          "OMPL's seed for this plan, 0 … 2^64 - 1 (give it to plan() to repeat the plan)")
            .def_property_readonly(
                "interpolation", [](const PlanOutcome &o) { return toString(o.interpolation); },
                "the motion model the path's motions were planned and certified in: \"actuator\" or \"bending\"")
            .def_property_readonly(
                "path", [](const PlanOutcome &o) { return shapesArray(o.result.path, o.robot.size()); },
                "every configuration, start first: (M, n, 3) s kappa phi")
            .def_property_readonly("path_xyz", &pathXyz, "the path's section end-points, (M, n, 3) [cm]")
            .def_property_readonly("legs", [](const PlanOutcome &o) { return o.result.legs; },
                                   "one Leg per target: the waypoints in order, then the goal")
            .def_property_readonly("measures", &measures,
                                   "path measures eta1..eta6 (docs/path-measures.md) as a dict, None without a path")
            .def("__repr__",
                 [](const PlanOutcome &o)
                 {
                     return "PlanResult(" + o.result.planner + ", " + toString(o.result.status) + ", " +
                            std::to_string(o.result.path.size()) + " states)";
                 });

        m.def("plan", &plan, py::arg("scene"), py::arg("planner") = "RRTConnect", py::arg("params") = py::dict(),
              py::arg("time") = 5.0, py::arg("seed") = py::none(), py::arg("waypoints") = true,
              py::arg("simplify") = true, py::arg("objective") = "path_length", py::arg("interpolation") = py::none(),
              "Plans the scene start -> waypoints -> goal (as `crplan plan`), without the GIL.\n\n"
              "planner: a name from planners(); params: planner parameters by name (values as str(value), "
              "bools as 1/0); time: seconds per leg; seed: OMPL's seed, a whole number 0 … 2^64 - 1 such as a PlanResult.seed (same seed, same path); waypoints: plan "
              "through the scene's waypoints; simplify: shortcut sampling planners' paths; objective: "
              "path_length, workspace_length, actuator_change or clearance; interpolation: the motion model, actuator or "
              "bending (default: the scene's, docs/motion-model.md). ValueError on an unknown planner, "
              "parameter or value, or a start, waypoint or goal in contact.\n\n"
              "OMPL's seed is process-wide: seeded plans repeat when run one after the other, not when "
              "several threads plan at once.");
        m.def("perf_plan", &perfPlan, py::arg("scene"), py::arg("planner") = "RRTConnect", py::arg("runs") = 20,
              py::arg("params") = py::dict(), py::arg("time") = 5.0, py::arg("seed") = py::none(),
              py::arg("waypoints") = false, py::arg("simplify") = true, py::arg("objective") = "path_length",
              "Plans the scene `runs` times in this process after one set-up (as `crplan perf --kind plan`), "
              "without the GIL, and says where the time goes: a dict of the median, p95 and mean total "
              "(milliseconds), success_rate, the same of each phase (setup, goal_sampling, state_checks, "
              "motion_checks, search, simplification, revalidation, other), the mean checks per stage, "
              "per_run (every run) and seed. Start to goal unless waypoints; the other arguments as plan()'s. "
              "ValueError on runs outside 1 … 100000, an unknown planner or bad parameters.");
        m.def("planners", &planners,
              "Every planner: list of dicts with name, kind (\"potential\" or \"sampling\"), description and "
              "parameters (name -> default, as its kind: bool, int, float (OMPL's inf as math.inf) or str).");
    }
} // namespace crplan::python
