#pragma once
// One finished benchmark run as a benchmark's journal keeps it (benchmarks/README.md, "Crashes,
// hangs and resuming"): which planner and run, OMPL's run properties, the progress samples and the
// planner's parameters, on one line of JSON.
#include <ompl/tools/benchmark/Benchmark.h>

#include <string>

namespace crplan
{
    struct RunRecord
    {
        std::string planner; ///< the planner's label in the benchmark file
        unsigned run{0};     ///< global run index
        double wallTime{0.0}; ///< seconds from the child's start to its end, set-up and measures included
        ompl::tools::Benchmark::RunProperties properties;       ///< as OMPL's log has them, "name TYPE" → value
        ompl::tools::Benchmark::RunProgressData progress;       ///< OMPL's progress samples of the run
        std::map<std::string, std::string> plannerParameters; ///< OMPL's "common" properties of the planner

        /// The run's "status ENUM" as OMPL's status type (UNKNOWN when missing or malformed).
        ompl::base::PlannerStatus::StatusType status() const;
    };

    /// The record as one line of JSON without the line break.
    std::string toJsonLine(const RunRecord &record);

    /// Reads a line toJsonLine wrote; throws InputError naming `where` when it is not one.
    RunRecord parseRunRecord(const std::string &line, const std::string &where);
} // namespace crplan
