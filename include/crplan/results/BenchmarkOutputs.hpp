#pragma once
// A benchmark's outputs (benchmarks/README.md, "OMPL benchmarks"): OMPL's log, with
// ompl_benchmark_statistics on PATH the Planner Arena database (and its plots when it can draw them),
// the planner comparison chart, the report page and, for a problem set, a chart per family and the
// families' tables.
#include "crplan/experiment/BenchmarkConfig.hpp"
#include "crplan/experiment/BenchmarkRun.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/render/Charts.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace crplan
{
    struct BenchmarkOutputs
    {
        std::vector<PlannerOutcome> outcomes; ///< the result's, per planner (PlannerOutcomes.hpp)
        std::vector<std::string> written;     ///< the files added, in order
    };

    /// Checks, before the first run, that DIR/<stem>.log, .db, .pdf, .png and .html can be written
    /// (io::checkOutputTarget, naming `option`), so that a benchmark never runs for nothing.
    void checkBenchmarkOutputTargets(const std::filesystem::path &dir, const std::string &stem,
                                     const std::string &option);

    /// Adds DIR/<stem>.log, .db and .pdf, .png, .html (and the families' .family-<name>.png and .pdf
    /// and .families.md) of `result` to `files`, which the caller commits: all of them or none.
    /// Notes on stderr what ompl_benchmark_statistics cannot make; InputError when it fails.
    BenchmarkOutputs addBenchmarkOutputs(const BenchmarkConfig &config, const BenchmarkResult &result,
                                         const std::filesystem::path &dir, const std::string &stem,
                                         io::OutputSet &files);
} // namespace crplan
