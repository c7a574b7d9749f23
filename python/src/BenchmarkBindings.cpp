// OMPL benchmarks as `crplan benchmark` runs them (benchmarks/README.md, "OMPL benchmarks"): each
// run in a child process and kept in a journal, the outputs the command writes (results'
// BenchmarkOutputs: log, database, chart, report), the runs returned as rows.
#include "Bindings.hpp"
#include "FilePath.hpp"

#include "crplan/experiment/BenchmarkRun.hpp"
#include "crplan/io/FolderLock.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/results/BenchmarkOutputs.hpp"

#include <ompl/base/PlannerStatus.h>

#include <pybind11/stl.h>

#include <filesystem>
#include <iterator>

namespace crplan::python
{
    namespace
    {
        /// An OMPL run property ("time REAL" = "0.5") as a Python value by its type suffix.
        std::pair<std::string, py::object> property(const std::string &key, const std::string &value)
        {
            const auto space = key.rfind(' ');
            const std::string name = key.substr(0, space), type = space == std::string::npos ? "" : key.substr(space + 1);
            if (type == "REAL")
                return {name, py::float_(std::stod(value))};
            if (type == "INTEGER" || type == "ENUM")
                return {name, py::int_(std::stoll(value))};
            if (type == "BOOLEAN")
                return {name, py::bool_(value != "0")};
            if (type == "TEXT") // a problem set's "problem" and "family"
                return {name, py::str(value)};
            return {key, py::str(value)};
        }

        /// OMPL's planner status values by their enumerators' names (crplan.PlannerStatus).
        py::list plannerStatuses()
        {
            using S = ompl::base::PlannerStatus;
            const std::pair<const char *, S::StatusType> statuses[] = {
                {"UNKNOWN", S::UNKNOWN},
                {"INVALID_START", S::INVALID_START},
                {"INVALID_GOAL", S::INVALID_GOAL},
                {"UNRECOGNIZED_GOAL_TYPE", S::UNRECOGNIZED_GOAL_TYPE},
                {"TIMEOUT", S::TIMEOUT},
                {"APPROXIMATE_SOLUTION", S::APPROXIMATE_SOLUTION},
                {"EXACT_SOLUTION", S::EXACT_SOLUTION},
                {"CRASH", S::CRASH},
                {"ABORT", S::ABORT}};
            static_assert(std::size(statuses) == S::TYPE_COUNT, "one entry per OMPL planner status");
            py::list out;
            for (const auto &[name, value] : statuses)
                out.append(py::make_tuple(name, int(value)));
            return out;
        }

        py::list runRows(const ompl::tools::Benchmark::CompleteExperiment &experiment)
        {
            const std::string prefix = "geometric_";
            py::list rows;
            for (const auto &planner : experiment.planners)
            {
                const std::string name =
                    planner.name.rfind(prefix, 0) == 0 ? planner.name.substr(prefix.size()) : planner.name;
                for (std::size_t r = 0; r < planner.runs.size(); ++r)
                {
                    py::dict row(py::arg("planner") = name, py::arg("run") = r);
                    for (const auto &[key, value] : planner.runs[r])
                    {
                        const auto [field, typed] = property(key, value);
                        row[py::str(field)] = typed;
                    }
                    rows.append(row);
                }
            }
            return rows;
        }

        py::dict benchmark(const FilePath &configPath, const FilePath &out, const std::string &shardText,
                           bool resume, const py::object &progress)
        {
            const Shard shard = parseShard(shardText);
            const BenchmarkConfig config = loadBenchmarkConfig(configPath.value);
            const std::string stem = outputStem(config, shard);
            const std::string journal = (std::filesystem::path(out.value) / (stem + ".journal")).string();
            // After each run, with the GIL: the caller's progress callback, and Ctrl-C (Python's own
            // SIGINT handler only sets a flag) stops the benchmark there, its runs kept for resume.
            const ProgressReport report = [&progress](const RunReport &r)
            {
                py::gil_scoped_acquire gil;
                if (!progress.is_none())
                    progress(py::dict(py::arg("planner") = r.planner, py::arg("run") = r.run,
                                      py::arg("done") = r.done, py::arg("total") = r.total,
                                      py::arg("solved") = r.solved, py::arg("killed") = r.killed,
                                      py::arg("time") = r.time, py::arg("crashes") = r.crashes,
                                      py::arg("eta") = r.eta));
                if (PyErr_CheckSignals() != 0)
                    throw py::error_already_set();
            };
            BenchmarkResult result;
            BenchmarkOutputs outputs;
            {
                py::gil_scoped_release release;
                // The outputs checked first and one writer at a time, as for the command (a shard's
                // stem is its own).
                checkBenchmarkOutputTargets(out.value, stem, "out");
                std::filesystem::create_directories(out.value);
                const io::FolderLock lock(out.value, stem, "out");
                result = runBenchmark(config, shard, journal, resume ? RunJournal::Mode::Resume : RunJournal::Mode::Create,
                                      report);
                io::OutputSet files; // all of them or none
                outputs = addBenchmarkOutputs(config, result, out.value, stem, files);
                files.commit();
            }
            return py::dict(py::arg("name") = config.name, py::arg("stem") = stem, py::arg("journal") = journal,
                            py::arg("files") = outputs.written, py::arg("runs") = runRows(result.experiment));
        }
    } // namespace

    void bindBenchmark(py::module_ &m)
    {
        m.def("_planner_statuses", &plannerStatuses,
              "OMPL's ompl::base::PlannerStatus values as (name, value) pairs, for crplan.PlannerStatus.");
        m.def("_benchmark", &benchmark, py::arg("config"), py::arg("out"), py::arg("shard") = "1/1",
              py::arg("resume") = false, py::arg("progress") = py::none(),
              "The compiled half of crplan.benchmark(): runs the config into out/<stem>.journal, writes the "
              "command's outputs and returns name, stem, journal, files (written) and runs.");
    }
} // namespace crplan::python
