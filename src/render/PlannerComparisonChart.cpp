// drawPlannerComparison (Charts.hpp): a row per planner, laid out by detail/PlannerComparisonLayout.hpp,
// so that all 28 registered planners read as well as three. Planner Arena is the interactive view of
// the same runs (benchmarks/README.md).
#include "crplan/render/CairoDrawing.hpp"
#include "crplan/render/Charts.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/io/OutputFile.hpp"
#include "crplan/render/ImageCanvas.hpp"
#include "crplan/render/detail/PlannerComparisonLayout.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

namespace crplan
{
    namespace
    {
        using namespace drawing;

        constexpr double f = detail::PlannerComparisonLayout::fontSize;
        constexpr Colour stripeColour{0.95, 0.95, 0.95}, gridColour{0.82, 0.82, 0.82}, noteColour{0.45, 0.45, 0.45};

        void requireFinite(const std::vector<double> &values, const std::string &what)
        {
            for (double v : values)
                if (!std::isfinite(v))
                    throw InputError(what + ": value " + std::to_string(v) + " is not finite");
        }

        void validate(const std::vector<PlannerOutcome> &outcomes)
        {
            if (outcomes.empty())
                throw InputError("planner comparison: no planners given");
            if (const int height = plannerComparisonHeight(outcomes.size()); height > ImageCanvas::maxSide)
                throw InputError("planner comparison: " + std::to_string(outcomes.size()) + " planners need " +
                                 std::to_string(height) + " px, more than " + std::to_string(ImageCanvas::maxSide));
            if (const std::size_t measures = detail::measureNames(outcomes).size();
                measures > detail::PlannerComparisonLayout::maxMeasures)
                throw InputError("planner comparison: " + std::to_string(measures) + " path measures, at most " +
                                 std::to_string(detail::PlannerComparisonLayout::maxMeasures) + " fit");
            for (const auto &o : outcomes)
            {
                const std::string name = "planner " + o.planner;
                if (o.runs == 0 || o.solved + o.crashed > o.runs)
                    throw InputError(name + ": " + std::to_string(o.solved) + " solved and " +
                                     std::to_string(o.crashed) + " crashed of " + std::to_string(o.runs) +
                                     " runs (need solved + crashed <= runs, runs > 0)");
                requireFinite(o.solveTimes, name + " solve time");
                for (double t : o.solveTimes)
                    if (t < 0.0)
                        throw InputError(name + ": solve time " + std::to_string(t) + " is negative");
                for (const auto &[measure, values] : o.measures)
                    requireFinite(values, name + " " + measure);
            }
        }

        /// Linear-interpolated quantile q ∈ [0, 1] of sorted values.
        double quantile(const std::vector<double> &sorted, double q)
        {
            const double at = q * double(sorted.size() - 1);
            const auto below = std::size_t(std::floor(at));
            const std::size_t above = std::min(below + 1, sorted.size() - 1);
            return sorted[below] + (at - double(below)) * (sorted[above] - sorted[below]);
        }

        std::vector<double> measureValues(const PlannerOutcome &o, const std::string &name)
        {
            for (const auto &m : o.measures)
                if (m.first == name)
                    return m.second;
            return {};
        }

        /// Value range of a measure column: from 0 (or below, for negative values) to the largest value.
        Range valueRange(const std::vector<PlannerOutcome> &outcomes, const std::string &measure)
        {
            Range r{0.0, 0.0};
            for (const auto &o : outcomes)
                for (double v : measureValues(o, measure))
                {
                    r.min = std::min(r.min, v);
                    r.max = std::max(r.max, v);
                }
            const double pad = 0.08 * (r.max - r.min);
            return {r.min < 0.0 ? r.min - pad : 0.0, r.max + (pad > 0.0 ? pad : 1.0)};
        }

        struct Tick
        {
            double x;
            std::string label; ///< empty: a grid line only
        };

        /// Every decade of the time axis, labelled as densely as the labels fit.
        std::vector<Tick> decadeTicks(cairo_t *cr, const detail::PlannerComparisonLayout &layout)
        {
            const int first = layout.firstDecade(), last = layout.lastDecade();
            double widest = 0.0;
            for (int d = first; d <= last; ++d)
                widest = std::max(widest, textWidth(cr, detail::decadeLabel(d), f));
            const double decadeWidth = layout.timeX(std::pow(10.0, first + 1)) - layout.timeX(std::pow(10.0, first));
            const int every = std::max(1, int(std::ceil((widest + f) / decadeWidth)));
            std::vector<Tick> ticks;
            for (int d = first; d <= last; ++d)
                ticks.push_back({layout.timeX(std::pow(10.0, d)), (d - first) % every == 0 ? detail::decadeLabel(d) : ""});
            return ticks;
        }

        double valueX(const detail::Column &column, const Range &range, double value)
        {
            return column.at((value - range.min) / (range.max - range.min));
        }

        std::vector<Tick> valueTicks(const detail::Column &column, const Range &range)
        {
            const std::vector<double> values =
                niceTicks(range.min, range.max, std::max(3, int(column.width / (5 * f))));
            std::vector<Tick> ticks;
            for (double v : values)
                ticks.push_back({valueX(column, range, v), formatTick(v, values)});
            return ticks;
        }

        /// A numeric column: its heading, a frame around the rows, grid lines at the ticks and their
        /// labels above and below the rows.
        void drawScale(cairo_t *cr, const detail::PlannerComparisonLayout &layout, std::size_t planners, const detail::Column &column,
                       const std::vector<Tick> &ticks, const std::string &heading)
        {
            const double top = layout.rowTop(0), bottom = layout.rowTop(planners);
            cairo_set_line_width(cr, 1.0);
            setColour(cr, gridColour);
            for (const Tick &t : ticks)
            {
                cairo_move_to(cr, t.x, top);
                cairo_line_to(cr, t.x, bottom);
            }
            cairo_stroke(cr);
            setColour(cr, black);
            cairo_rectangle(cr, column.left, top, column.width, bottom - top);
            cairo_stroke(cr);
            for (const Tick &t : ticks)
            {
                drawText(cr, t.x, top - 0.5 * f, t.label, 0.9 * f, Align::Centre);
                drawText(cr, t.x, bottom + 1.3 * f, t.label, 0.9 * f, Align::Centre);
            }
            drawText(cr, column.at(0.5), layout.headingBaseline(), heading, f, Align::Centre);
        }

        void drawStripes(cairo_t *cr, const detail::PlannerComparisonLayout &layout, std::size_t planners)
        {
            setColour(cr, stripeColour);
            for (std::size_t row = 1; row < planners; row += 2)
                cairo_rectangle(cr, 0.5 * f, layout.rowTop(row), layout.width() - f, layout.rowHeight());
            cairo_fill(cr);
        }

        /// The name at full size when it fits its column, smaller when not.
        void drawName(cairo_t *cr, const detail::PlannerComparisonLayout &layout, std::size_t row, const std::string &name)
        {
            const double room = layout.names().width - f;
            const double size = f * std::min(1.0, room / std::max(1.0, textWidth(cr, name, f)));
            setColour(cr, black);
            drawText(cr, layout.names().left, layout.rowCentre(row) + 0.35 * size, name, size);
        }

        /// The bar (solved, then crashed, the rest grey) and its count.
        void drawRuns(cairo_t *cr, const detail::PlannerComparisonLayout &layout, std::size_t row, const PlannerOutcome &o)
        {
            const detail::Column &bar = layout.bar();
            const double height = 0.6 * layout.rowHeight(), top = layout.rowCentre(row) - 0.5 * height;
            const double solvedEnd = bar.at(double(o.solved) / double(o.runs));
            const double crashedEnd = bar.at(double(o.solved + o.crashed) / double(o.runs));
            setColour(cr, detail::unsolvedRunColour);
            cairo_rectangle(cr, bar.left, top, bar.width, height);
            cairo_fill(cr);
            setColour(cr, detail::solvedRunColour);
            cairo_rectangle(cr, bar.left, top, solvedEnd - bar.left, height);
            cairo_fill(cr);
            setColour(cr, detail::crashedRunColour);
            cairo_rectangle(cr, solvedEnd, top, crashedEnd - solvedEnd, height);
            cairo_fill(cr);

            const double baseline = layout.rowCentre(row) + 0.35 * f;
            const std::string solved = detail::solvedCountText(o);
            setColour(cr, black);
            drawText(cr, layout.counts().left, baseline, solved, f);
            setColour(cr, detail::crashedRunColour);
            drawText(cr, layout.counts().left + textWidth(cr, solved, f), baseline, detail::crashedCountText(o), f);
        }

        void drawNothing(cairo_t *cr, const detail::Column &column, double centre, const std::string &note)
        {
            setColour(cr, noteColour);
            drawText(cr, column.at(0.5), centre + 0.3 * f, note, 0.85 * f, Align::Centre);
        }

        /// A dot per solved run, the median as a bar across them.
        void drawTimes(cairo_t *cr, const detail::PlannerComparisonLayout &layout, std::size_t row, std::vector<double> times)
        {
            const double centre = layout.rowCentre(row), h = layout.rowHeight();
            if (times.empty())
            {
                drawNothing(cr, layout.times(), centre, "no solved run");
                return;
            }
            setColour(cr, detail::solveTimeColour, 0.55);
            for (double t : times)
            {
                cairo_arc(cr, layout.timeX(t), centre, 0.2 * h, 0.0, 2.0 * M_PI);
                cairo_fill(cr);
            }
            std::sort(times.begin(), times.end());
            const double median = layout.timeX(quantile(times, 0.5));
            setColour(cr, black);
            cairo_set_line_width(cr, 2.0);
            cairo_move_to(cr, median, centre - 0.35 * h);
            cairo_line_to(cr, median, centre + 0.35 * h);
            cairo_stroke(cr);
        }

        /// Whiskers from min to max, a box over the quartiles, the median across it.
        void drawDistribution(cairo_t *cr, const detail::Column &column, const Range &range, double centre, double rowHeight,
                              std::vector<double> values)
        {
            if (values.empty())
            {
                drawNothing(cr, column, centre, "–");
                return;
            }
            std::sort(values.begin(), values.end());
            const auto x = [&](double q) { return valueX(column, range, quantile(values, q)); };
            const double half = 0.25 * rowHeight;
            setColour(cr, detail::measureColour);
            cairo_set_line_width(cr, 1.2);
            cairo_move_to(cr, x(0.0), centre);
            cairo_line_to(cr, x(1.0), centre);
            for (double q : {0.0, 1.0})
            {
                cairo_move_to(cr, x(q), centre - 0.6 * half);
                cairo_line_to(cr, x(q), centre + 0.6 * half);
            }
            cairo_stroke(cr);
            cairo_rectangle(cr, x(0.25), centre - half, std::max(1.0, x(0.75) - x(0.25)), 2.0 * half);
            setColour(cr, detail::measureColour, 0.35);
            cairo_fill_preserve(cr);
            setColour(cr, detail::measureColour);
            cairo_stroke(cr);
            setColour(cr, black);
            cairo_set_line_width(cr, 2.5);
            cairo_move_to(cr, x(0.5), centre - half);
            cairo_line_to(cr, x(0.5), centre + half);
            cairo_stroke(cr);
        }

        void drawKey(cairo_t *cr, const detail::PlannerComparisonLayout &layout)
        {
            using Mark = LegendEntry::Mark;
            const double end =
                drawLegendLine(cr, layout.names().left, layout.keyBaseline(),
                               {{"solved", detail::solvedRunColour, Mark::FilledBox},
                                {"crashed (the run's process died, or OMPL cancelled it)", detail::crashedRunColour, Mark::FilledBox},
                                {"not solved", detail::unsolvedRunColour, Mark::FilledBox},
                                {"a solved run's time", detail::solveTimeColour, Mark::FilledCircle, 0.55}},
                               0.9 * f);
            setColour(cr, black);
            const std::string distributions = "black bar: median; box: quartiles; whiskers: min … max";
            drawText(cr, end, layout.keyBaseline(), distributions, 0.9 * f);
        }
    } // namespace

    void drawPlannerComparison(const std::vector<PlannerOutcome> &outcomes, const std::string &title,
                               const std::string &outPath)
    {
        io::OutputFile out(outPath);
        drawPlannerComparison(outcomes, title, out);
        out.commit();
    }

    void drawPlannerComparison(const std::vector<PlannerOutcome> &outcomes, const std::string &title,
                               io::OutputFile &out)
    {
        validate(outcomes);
        const detail::PlannerComparisonLayout layout = detail::plannerComparisonLayout(outcomes);
        ImageCanvas canvas(out, layout.width(), layout.height());
        cairo_t *cr = canvas.context();
        drawPage(cr, canvas.width(), title, 1.4 * f);
        const std::size_t planners = outcomes.size();
        drawStripes(cr, layout, planners);

        setColour(cr, black);
        drawText(cr, layout.names().left, layout.headingBaseline(), detail::plannerHeading, f);
        drawText(cr, layout.bar().left, layout.headingBaseline(), "runs solved / crashed", f);
        drawScale(cr, layout, planners, layout.times(), decadeTicks(cr, layout), "solve time, solved runs (log scale)");
        const std::vector<std::string> measures = detail::measureNames(outcomes);
        std::vector<Range> ranges;
        for (std::size_t m = 0; m < measures.size(); ++m)
        {
            ranges.push_back(valueRange(outcomes, measures[m]));
            const detail::Column &column = layout.measures()[m];
            drawScale(cr, layout, planners, column, valueTicks(column, ranges[m]), measures[m]);
        }

        for (std::size_t row = 0; row < planners; ++row)
        {
            const PlannerOutcome &o = outcomes[row];
            drawName(cr, layout, row, o.planner);
            drawRuns(cr, layout, row, o);
            drawTimes(cr, layout, row, o.solveTimes);
            for (std::size_t m = 0; m < measures.size(); ++m)
                drawDistribution(cr, layout.measures()[m], ranges[m], layout.rowCentre(row), layout.rowHeight(),
                                 measureValues(o, measures[m]));
        }
        drawKey(cr, layout);
        canvas.save();
    }
} // namespace crplan
