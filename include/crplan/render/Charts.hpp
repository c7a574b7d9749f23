#pragma once
// Result pictures drawn with cairo; the extension of outPath picks PNG / SVG / PDF; throws
// crplan::InputError on an unknown extension, an unwritable file or values that cannot be drawn
// (non-finite, negative weights or times, more solved and crashed runs than runs, more planners or
// path measures than fit into ImageCanvas::maxSide or the width). Each is written whole or not at
// all: by name, or into an io::OutputFile that the caller commits.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace crplan::io
{
    class OutputFile;
}

namespace crplan
{
    /// Picture sizes (pixels for PNG, points for SVG/PDF).
    inline constexpr int weightOctantWidth = 1000, weightOctantHeight = 800;
    inline constexpr int plannerComparisonWidth = 1600;
    /// One row per planner under the headings, the key below.
    int plannerComparisonHeight(std::size_t planners);

    struct WeightOutcome
    {
        double alpha, beta, lambda;
        bool valid;
    };

    /// The thesis' Figs 4.5–4.10: weight vectors on the first octant of the unit sphere, valid vs not.
    void drawWeightOctant(const std::vector<WeightOutcome> &outcomes, const std::string &title,
                          const std::string &outPath);
    void drawWeightOctant(const std::vector<WeightOutcome> &outcomes, const std::string &title, io::OutputFile &out);

    struct PlannerOutcome
    {
        std::string planner;
        std::size_t runs{0}, solved{0};
        /// Runs recorded as CRASH: the run's process died on a signal (crplan's benchmark,
        /// benchmarks/README.md), or OMPL's own benchmark cancelled a planner that had not returned
        /// 25 % past its time limit. Not among the solved ones.
        std::size_t crashed{0};
        std::vector<double> solveTimes;                                    ///< seconds, solved runs
        std::vector<std::pair<std::string, std::vector<double>>> measures; ///< e.g. {"eta1", {...}}
    };

    /// One family of a problem-set benchmark (docs/problems.md): its problems and, per planner, the
    /// outcomes of its runs on them alone.
    struct FamilyOutcome
    {
        std::string family;
        std::size_t problems{0};
        std::vector<PlannerOutcome> planners;
    };

    /// Comparison of planners, a row each (any number stays readable: the picture grows): the runs
    /// solved and crashed as a bar with "k/n, c crashed", each solved run's time on a log axis with
    /// the median, and per path measure min / quartiles / median / max.
    void drawPlannerComparison(const std::vector<PlannerOutcome> &outcomes, const std::string &title,
                               const std::string &outPath);
    void drawPlannerComparison(const std::vector<PlannerOutcome> &outcomes, const std::string &title,
                               io::OutputFile &out);
} // namespace crplan
