#pragma once
// A benchmark's recorded runs as the planner comparison chart and the stdout summary take them.
#include "crplan/render/Charts.hpp"

#include <ompl/tools/benchmark/Benchmark.h>

#include <string>
#include <vector>

namespace crplan
{
    /// Per planner (named without OMPL's "geometric_" prefix): runs, crashed runs ("status ENUM" CRASH),
    /// solved runs ("solved BOOLEAN" 1 and not crashed: a path found by a planner that then overran
    /// and was cancelled does not count), the solved runs' times and their finite η1…η6, for
    /// drawPlannerComparison.
    std::vector<PlannerOutcome> plannerOutcomes(const ompl::tools::Benchmark::CompleteExperiment &experiment);

    /// A problem-set benchmark's outcomes per family (the runs' "family TEXT"), families in the order
    /// their first runs come; the problems counted by distinct "problem TEXT". Empty when no run
    /// names a family (a one-scene benchmark).
    std::vector<FamilyOutcome> familyOutcomes(const ompl::tools::Benchmark::CompleteExperiment &experiment);

    /// The per-family results as markdown: per family a table of each planner's runs solved, success
    /// rate, median time and median η1 and η4 (docs/path-measures.md) of the solved runs.
    std::string familySummary(const std::vector<FamilyOutcome> &families, const std::string &title);

    /// One line per planner, as `crplan benchmark` prints them:
    /// "<planner>: k/n solved[, c crashed][, median time t s]".
    std::string outcomeSummary(const std::vector<PlannerOutcome> &outcomes);
} // namespace crplan
