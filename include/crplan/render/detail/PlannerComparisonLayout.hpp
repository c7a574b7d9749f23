#pragma once
// How the planner comparison (Charts.hpp, drawPlannerComparison) is laid out: headings, then one row
// per planner, then the key. Left to right: the planner's name, its runs as a bar (solved, crashed,
// neither) and their count, the solve times on a log axis of whole decades, one column per path
// measure. The colours of the marks.
#include "crplan/render/CairoDrawing.hpp"
#include "crplan/render/Charts.hpp"

#include <string>
#include <vector>

namespace crplan::detail
{
    inline constexpr drawing::Colour solvedRunColour{0.17, 0.63, 0.17};   ///< bar segment
    inline constexpr drawing::Colour crashedRunColour{0.84, 0.15, 0.16};  ///< bar segment and count
    inline constexpr drawing::Colour unsolvedRunColour{0.82, 0.82, 0.82}; ///< rest of the bar
    inline constexpr drawing::Colour solveTimeColour{0.12, 0.47, 0.71};   ///< a solved run's dot
    inline constexpr drawing::Colour measureColour{0.58, 0.40, 0.74};     ///< quartile boxes

    /// The name column's heading: the column is at least as wide.
    inline constexpr const char *plannerHeading = "planner";

    /// Horizontal extent of a column.
    struct Column
    {
        double left{0}, width{0};
        double right() const { return left + width; }
        /// x at `fraction` (0 left, 1 right) of the width.
        double at(double fraction) const { return left + fraction * width; }
    };

    class PlannerComparisonLayout
    {
    public:
        static constexpr double fontSize = 13.0;
        /// Most measure columns that keep room for their tick labels.
        static constexpr std::size_t maxMeasures = 12;

        /// `nameWidth` and `countWidth`: the widest planner name and count text at fontSize; names wider
        /// than a fifth of the picture get that fifth (drawn smaller). Solve times span the decades
        /// 10^firstDecade … 10^lastDecade s (firstDecade < lastDecade).
        PlannerComparisonLayout(std::size_t planners, std::size_t measures, double nameWidth, double countWidth,
                                int firstDecade, int lastDecade);

        int width() const { return plannerComparisonWidth; }
        int height() const { return plannerComparisonHeight(planners_); }

        double headingBaseline() const;
        double rowHeight() const;
        /// Top of row `row`; rowTop(planners) is the bottom of the last row.
        double rowTop(std::size_t row) const;
        double rowCentre(std::size_t row) const { return rowTop(row) + 0.5 * rowHeight(); }
        double keyBaseline() const;

        const Column &names() const { return names_; }
        const Column &bar() const { return bar_; }
        const Column &counts() const { return counts_; }
        const Column &times() const { return times_; }
        const std::vector<Column> &measures() const { return measures_; }

        int firstDecade() const { return firstDecade_; }
        int lastDecade() const { return lastDecade_; }
        /// x of a solve time on the log axis (clamped to its decades and to at least 1 µs).
        double timeX(double seconds) const;

    private:
        std::size_t planners_;
        Column names_, bar_, counts_, times_;
        std::vector<Column> measures_;
        int firstDecade_, lastDecade_;
    };

    /// The layout for these outcomes: text measured in drawText's font, the fewest whole decades
    /// holding every solve time (10 ms … 1 s when there is none).
    PlannerComparisonLayout plannerComparisonLayout(const std::vector<PlannerOutcome> &outcomes);

    /// Measure names in order of first appearance.
    std::vector<std::string> measureNames(const std::vector<PlannerOutcome> &outcomes);

    /// "k/n" solved of runs, then ", c crashed" when runs crashed.
    std::string solvedCountText(const PlannerOutcome &outcome);
    std::string crashedCountText(const PlannerOutcome &outcome);

    /// 10^decade seconds (decade >= -6: times are clamped to 1 µs) as an integer in µs, ms or s, below
    /// 1000 except for seconds: "10 µs", "1 ms", "100 ms", "1 s", "10 s".
    std::string decadeLabel(int decade);
} // namespace crplan::detail
