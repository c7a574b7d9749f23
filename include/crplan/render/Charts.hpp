#pragma once
// Result pictures drawn with cairo; the extension of outPath picks PNG / SVG / PDF; throws
// crplan::InputError on an unknown extension, an unwritable file or values that cannot be drawn
// (non-finite, negative weights, more solved runs than runs). Written through a temporary file.
#include <string>
#include <utility>
#include <vector>

namespace crplan
{
    /// Picture sizes (pixels for PNG, points for SVG/PDF).
    inline constexpr int weightOctantWidth = 1000, weightOctantHeight = 800;
    inline constexpr int plannerComparisonWidth = 1200, plannerComparisonHeight = 900;

    struct WeightOutcome
    {
        double alpha, beta, lambda;
        bool valid;
    };

    /// The thesis' Figs 4.5–4.10: weight vectors on the first octant of the unit sphere, valid vs not.
    void drawWeightOctant(const std::vector<WeightOutcome> &outcomes, const std::string &title,
                          const std::string &outPath);

    struct PlannerOutcome
    {
        std::string planner;
        std::size_t runs{0}, solved{0};
        std::vector<double> solveTimes;                                    ///< seconds, solved runs
        std::vector<std::pair<std::string, std::vector<double>>> measures; ///< e.g. {"eta1", {...}}
    };

    /// Side-by-side comparison of planners: success rate, solve time, path measures.
    void drawPlannerComparison(const std::vector<PlannerOutcome> &outcomes, const std::string &title,
                               const std::string &outPath);
} // namespace crplan
