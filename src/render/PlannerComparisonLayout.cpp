#include "crplan/render/detail/PlannerComparisonLayout.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace crplan
{
    namespace
    {
        constexpr double f = detail::PlannerComparisonLayout::fontSize;
        constexpr double headingBaselineAt = 3.4 * f, rowsTop = 5.2 * f, rowHeightOf = 2.0 * f;
        constexpr double belowRows = 4.2 * f;   // bottom tick labels and the key
        constexpr double timeAxisPad = 0.6 * f; // keeps dots at the first and last decade inside the frame
        /// Times are clamped to it before their logarithm (a run of 0 s is possible on a coarse clock).
        constexpr double shortestTime = 1e-6;

        /// A scratch cairo context for measuring text.
        std::unique_ptr<cairo_t, void (*)(cairo_t *)> measuringContext()
        {
            cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
            cairo_t *cr = cairo_create(surface);
            cairo_surface_destroy(surface); // the context keeps its own reference
            return {cr, cairo_destroy};
        }

        double logTime(double seconds)
        {
            return std::log10(std::max(seconds, shortestTime));
        }
    } // namespace

    int plannerComparisonHeight(std::size_t planners)
    {
        const double height = std::ceil(rowsTop + rowHeightOf * double(planners) + belowRows);
        return int(std::min(height, double(std::numeric_limits<int>::max())));
    }

    detail::PlannerComparisonLayout::PlannerComparisonLayout(std::size_t planners, std::size_t measures, double nameWidth,
                                                     double countWidth, int firstDecade, int lastDecade)
        : planners_(planners)
        , firstDecade_(firstDecade)
        , lastDecade_(lastDecade)
    {
        const double margin = f, gap = 1.5 * f;
        names_ = {margin, std::min(nameWidth, 0.2 * width()) + f};
        bar_ = {names_.right(), 10.0 * f};
        counts_ = {bar_.right() + 0.6 * f, countWidth + f};
        // The time axis gets 2.5 shares of the rest, each measure one.
        const double left = counts_.right() + 0.5 * f;
        const double share = (width() - margin - left - gap * double(measures)) / (2.5 + double(measures));
        times_ = {left, 2.5 * share};
        for (std::size_t m = 0; m < measures; ++m)
            measures_.push_back({times_.right() + gap + (share + gap) * double(m), share});
    }

    double detail::PlannerComparisonLayout::headingBaseline() const
    {
        return headingBaselineAt;
    }

    double detail::PlannerComparisonLayout::rowHeight() const
    {
        return rowHeightOf;
    }

    double detail::PlannerComparisonLayout::rowTop(std::size_t row) const
    {
        return rowsTop + rowHeightOf * double(row);
    }

    double detail::PlannerComparisonLayout::keyBaseline() const
    {
        return rowTop(planners_) + 3.1 * f;
    }

    double detail::PlannerComparisonLayout::timeX(double seconds) const
    {
        const double decade = std::clamp(logTime(seconds), double(firstDecade_), double(lastDecade_));
        const double fraction = (decade - firstDecade_) / double(lastDecade_ - firstDecade_);
        return times_.left + timeAxisPad + fraction * (times_.width - 2.0 * timeAxisPad);
    }

    detail::PlannerComparisonLayout detail::plannerComparisonLayout(const std::vector<PlannerOutcome> &outcomes)
    {
        const auto cr = measuringContext();
        double nameWidth = drawing::textWidth(cr.get(), detail::plannerHeading, f), countWidth = 0.0;
        double fastest = INFINITY, slowest = -INFINITY;
        for (const PlannerOutcome &o : outcomes)
        {
            nameWidth = std::max(nameWidth, drawing::textWidth(cr.get(), o.planner, f));
            countWidth =
                std::max(countWidth, drawing::textWidth(cr.get(), detail::solvedCountText(o) + detail::crashedCountText(o), f));
            for (double t : o.solveTimes)
            {
                fastest = std::min(fastest, logTime(t));
                slowest = std::max(slowest, logTime(t));
            }
        }
        int first = -2, last = 0;
        if (fastest <= slowest)
        {
            first = int(std::floor(fastest));
            last = std::max(first + 1, int(std::ceil(slowest)));
        }
        return {outcomes.size(), detail::measureNames(outcomes).size(), nameWidth, countWidth, first, last};
    }

    std::vector<std::string> detail::measureNames(const std::vector<PlannerOutcome> &outcomes)
    {
        std::vector<std::string> names;
        for (const auto &o : outcomes)
            for (const auto &m : o.measures)
                if (std::find(names.begin(), names.end(), m.first) == names.end())
                    names.push_back(m.first);
        return names;
    }

    std::string detail::solvedCountText(const PlannerOutcome &outcome)
    {
        return std::to_string(outcome.solved) + "/" + std::to_string(outcome.runs);
    }

    std::string detail::crashedCountText(const PlannerOutcome &outcome)
    {
        return outcome.crashed == 0 ? "" : ", " + std::to_string(outcome.crashed) + " crashed";
    }

    std::string detail::decadeLabel(int decade)
    {
        const auto power = [](int exponent) { return "1" + std::string(std::size_t(std::max(0, exponent)), '0'); };
        if (decade >= 0)
            return power(decade) + " s";
        return decade >= -3 ? power(decade + 3) + " ms" : power(decade + 6) + " µs";
    }
} // namespace crplan
