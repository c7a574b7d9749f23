#pragma once
// A benchmark's outcomes as one self-contained HTML page (docs/viewer.md "Benchmark report"): per
// planner the runs solved, failed and crashed, each solved run's time and the path measures'
// spread, drawn in the browser with Chart.js (inlined).
#include "crplan/render/Charts.hpp"

#include <string>
#include <vector>

namespace crplan
{
    /// The page, titled "<title>: <planners> planners, <runs> runs" (what the browser tests read).
    /// With `families` (a problem-set benchmark), a section per family follows: a table of each
    /// planner's runs solved, success rate, median time and median η, and its success-rate chart.
    std::string benchmarkReport(const std::vector<PlannerOutcome> &outcomes, const std::string &title,
                                const std::vector<FamilyOutcome> &families = {});
} // namespace crplan
