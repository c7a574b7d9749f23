// The thesis experiment (docs/experiment.md): the 64 weight vectors and the sweep over them.
#include "Bindings.hpp"

#include "crplan/experiment/ThesisExperiment.hpp"
#include "crplan/results/SweepFiles.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

namespace crplan::python
{
    namespace
    {
        py::array_t<double> weightsArray()
        {
            const auto weights = thesisWeights();
            py::array_t<double> out({py::ssize_t(weights.size()), py::ssize_t(3)});
            double *p = out.mutable_data();
            for (const PotentialWeights &w : weights)
            {
                *p++ = w.alpha;
                *p++ = w.beta;
                *p++ = w.lambda;
            }
            return out;
        }

        /// runs.csv's row (sweepRow, the files' own schema), valid as a bool, and what summary.json
        /// says of the run besides.
        py::dict row(const SweepRun &r)
        {
            py::dict out;
            for (const SweepCell &cell : sweepRow(r))
                out[cell.column] =
                    cell.whole ? py::object(py::int_(std::size_t(cell.value))) : py::object(py::float_(cell.value));
            out["valid"] = r.valid();
            out["reached_goal"] = r.reachedGoal;
            out["revalidated"] = r.revalidated;
            out["invalid_reason"] = r.invalidReason;
            out["capsule_invalid_reason"] = r.capsuleInvalidReason;
            out["grazing"] = r.grazing();
            return out;
        }

        py::list sweep(const std::string &experiment, const std::string &attractive, const std::string &obstacle,
                       double step, bool thesisCompat, bool waypoint, std::size_t maxIterations, unsigned threads,
                       const std::optional<std::vector<std::size_t>> &weights, std::optional<double> safetyMargin)
        {
            SweepSettings settings;
            settings.experiment = parseThesisExperiment(experiment);
            settings.attractive = attractive;
            settings.obstacle = obstacle;
            settings.step = step;
            settings.thesisCompat = thesisCompat;
            settings.waypoint = waypoint;
            settings.maxIterations = maxIterations;
            settings.threads = threads;
            settings.weights = weights.value_or(std::vector<std::size_t>{});
            settings.safetyMargin = safetyMargin;
            SweepResult result;
            {
                py::gil_scoped_release release;
                result = runThesisSweep(settings);
            }
            py::list out;
            for (const SweepRun &run : result.runs)
                out.append(row(run));
            return out;
        }
    } // namespace

    void bindSweep(py::module_ &m)
    {
        m.def("thesis_weights", &weightsArray,
              "The 64 weight vectors (alpha, beta, lambda) of the thesis experiment, (64, 3), in its order "
              "(docs/experiment.md); row 0 is the reference vector.");
        m.def("thesis_sweep", &sweep, py::arg("experiment") = "planar", py::arg("attractive") = "eq49",
              py::arg("obstacle") = "obs1", py::arg("step") = 1.0, py::arg("thesis_compat") = false,
              py::arg("waypoint") = true, py::arg("max_iterations") = 1000, py::arg("threads") = 0,
              py::arg("weights") = py::none(), py::arg("safety_margin") = py::none(),
              "The thesis experiment (as `crplan thesis-sweep`), without the GIL: the greedy potential planner on "
              "the pipe scene (experiment planar or spatial) for each weight vector (weights: indices into "
              "thesis_weights(), default all 64), runs in parallel on `threads` (0: all cores); safety_margin "
              "[cm] overrides the scene's (default: the scene's, 0).\n\n"
              "Returns one dict per run in index order: index, alpha, beta, lambda, states_leg1, states_leg2, "
              "goal_distance, reached_goal, revalidated, valid, invalid_reason, capsule_invalid_reason, "
              "eta1..eta6, min_clearance (cm, of the capsule body over the path), grazing (valid with "
              "min_clearance < 1e-6) and time_s: runs.csv's columns by the same names, and more. ValueError on bad "
              "settings or indices.");
    }
} // namespace crplan::python
