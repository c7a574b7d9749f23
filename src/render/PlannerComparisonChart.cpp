// drawPlannerComparison (Charts.hpp): one panel each for success rate, solve time and every path
// measure, planners side by side (distributions as min / quartiles / median / max boxes).
#include "crplan/render/CairoDrawing.hpp"
#include "crplan/render/Charts.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/render/ImageCanvas.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace crplan
{
    namespace
    {
        using namespace drawing;

        constexpr double fontSize = 13.0;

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
            for (const auto &o : outcomes)
            {
                const std::string name = "planner " + o.planner;
                if (o.runs == 0 || o.solved > o.runs)
                    throw InputError(name + ": " + std::to_string(o.solved) + " solved of " + std::to_string(o.runs) +
                                     " runs (need 0 <= solved <= runs, runs > 0)");
                requireFinite(o.solveTimes, name + " solve time");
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

        /// Measure names in order of first appearance.
        std::vector<std::string> measureNames(const std::vector<PlannerOutcome> &outcomes)
        {
            std::vector<std::string> names;
            for (const auto &o : outcomes)
                for (const auto &m : o.measures)
                    if (std::find(names.begin(), names.end(), m.first) == names.end())
                        names.push_back(m.first);
            return names;
        }

        const std::vector<double> *measureValues(const PlannerOutcome &o, const std::string &name)
        {
            for (const auto &m : o.measures)
                if (m.first == name)
                    return &m.second;
            return nullptr;
        }

        /// Value range of a panel: from 0 (or below, for negative values) to the largest value.
        Range valueRange(const std::vector<const std::vector<double> *> &series)
        {
            Range r{0.0, 0.0};
            for (const auto *values : series)
                if (values)
                    for (double v : *values)
                    {
                        r.min = std::min(r.min, v);
                        r.max = std::max(r.max, v);
                    }
            const double pad = 0.08 * (r.max - r.min);
            return {r.min < 0.0 ? r.min - pad : 0.0, r.max + (pad > 0.0 ? pad : 1.0)};
        }

        /// Planner names under a categorical x axis, slanted so long names fit.
        void labelPlanners(cairo_t *cr, const PlotArea &plot, const std::vector<PlannerOutcome> &outcomes)
        {
            setColour(cr, black);
            const double y = plot.pixels().y + plot.pixels().height + 1.2 * fontSize;
            for (std::size_t i = 0; i < outcomes.size(); ++i)
                drawText(cr, plot.toPixel(double(i), 0.0).x() + 0.3 * fontSize, y, outcomes[i].planner, 0.9 * fontSize,
                         Align::Right, M_PI / 6);
        }

        void drawBox(cairo_t *cr, const PlotArea &plot, double x, const std::vector<double> &values, const Colour &colour)
        {
            if (values.empty())
            {
                const Eigen::Vector2d p = plot.toPixel(x, 0.0);
                setColour(cr, black);
                drawText(cr, p.x(), p.y() - 0.5 * fontSize, "none", 0.85 * fontSize, Align::Centre);
                return;
            }
            std::vector<double> sorted = values;
            std::sort(sorted.begin(), sorted.end());
            const double half = 0.25;
            const auto at = [&](double dx, double v) { return plot.toPixel(x + dx, v); };
            const Eigen::Vector2d low = at(0, sorted.front()), high = at(0, sorted.back());
            const Eigen::Vector2d q1 = at(-half, quantile(sorted, 0.25)), q3 = at(half, quantile(sorted, 0.75));
            cairo_set_line_width(cr, 1.5);
            setColour(cr, colour, 0.35);
            cairo_rectangle(cr, q1.x(), q3.y(), q3.x() - q1.x(), std::max(1.0, q1.y() - q3.y()));
            cairo_fill_preserve(cr);
            setColour(cr, colour);
            cairo_stroke(cr);
            cairo_move_to(cr, low.x(), low.y());
            cairo_line_to(cr, low.x(), q1.y());
            cairo_move_to(cr, high.x(), high.y());
            cairo_line_to(cr, high.x(), q3.y());
            for (const Eigen::Vector2d &end : {low, high})
            {
                cairo_move_to(cr, end.x() - 0.4 * (q3.x() - q1.x()), end.y());
                cairo_line_to(cr, end.x() + 0.4 * (q3.x() - q1.x()), end.y());
            }
            cairo_stroke(cr);
            const double median = at(0, quantile(sorted, 0.5)).y();
            cairo_set_line_width(cr, 3.0);
            cairo_move_to(cr, q1.x(), median);
            cairo_line_to(cr, q3.x(), median);
            cairo_stroke(cr);
        }

        void drawSuccessBars(cairo_t *cr, const PlotArea &plot, const std::vector<PlannerOutcome> &outcomes)
        {
            for (std::size_t i = 0; i < outcomes.size(); ++i)
            {
                const auto &o = outcomes[i];
                const double rate = 100.0 * double(o.solved) / double(o.runs);
                const Eigen::Vector2d top = plot.toPixel(double(i) - 0.3, rate), base = plot.toPixel(double(i) + 0.3, 0.0);
                setColour(cr, categoryColour(i));
                cairo_rectangle(cr, top.x(), top.y(), base.x() - top.x(), base.y() - top.y());
                cairo_fill(cr);
                setColour(cr, black);
                drawText(cr, 0.5 * (top.x() + base.x()), top.y() - 0.4 * fontSize,
                         std::to_string(o.solved) + "/" + std::to_string(o.runs), 0.85 * fontSize, Align::Centre);
            }
        }

        /// The grid cell of panel `index` out of `count`, with room for axes and slanted names.
        PlotArea panelArea(std::size_t index, std::size_t count, double width, double height, const Range &y,
                           std::size_t planners)
        {
            const std::size_t columns = std::min<std::size_t>(count, 3), rows = (count + columns - 1) / columns;
            const double top = 3.5 * fontSize, cellWidth = width / double(columns);
            const double cellHeight = (height - top) / double(rows);
            const double x = cellWidth * double(index % columns), yTop = top + cellHeight * double(index / columns);
            const Rect inner{x + 6.5 * fontSize, yTop + 2.2 * fontSize, cellWidth - 8.0 * fontSize,
                             cellHeight - 10.0 * fontSize};
            return PlotArea(inner, {-0.5, double(planners) - 0.5}, y);
        }

        using PanelBody = std::function<void(const PlotArea &)>;
    } // namespace

    void drawPlannerComparison(const std::vector<PlannerOutcome> &outcomes, const std::string &title,
                               const std::string &outPath)
    {
        validate(outcomes);
        ImageCanvas canvas(outPath, plannerComparisonWidth, plannerComparisonHeight);
        cairo_t *cr = canvas.context();
        drawPage(cr, canvas.width(), title, 1.4 * fontSize);

        struct Panel
        {
            std::string title, yLabel;
            Range y;
            PanelBody body;
        };
        std::vector<Panel> panels;
        panels.push_back({"success rate", "solved (%)", {0.0, 110.0},
                          [&](const PlotArea &plot) { drawSuccessBars(cr, plot, outcomes); }});
        std::vector<const std::vector<double> *> times;
        for (const auto &o : outcomes)
            times.push_back(&o.solveTimes);
        panels.push_back({"solve time (solved runs)", "time (s)", valueRange(times), [&](const PlotArea &plot) {
                              for (std::size_t i = 0; i < outcomes.size(); ++i)
                                  drawBox(cr, plot, double(i), outcomes[i].solveTimes, categoryColour(i));
                          }});
        for (const std::string &name : measureNames(outcomes))
        {
            std::vector<const std::vector<double> *> series;
            for (const auto &o : outcomes)
                series.push_back(measureValues(o, name));
            panels.push_back({name, name, valueRange(series), [&, series](const PlotArea &plot) {
                                  for (std::size_t i = 0; i < series.size(); ++i)
                                      drawBox(cr, plot, double(i), series[i] ? *series[i] : std::vector<double>{},
                                              categoryColour(i));
                              }});
        }

        for (std::size_t i = 0; i < panels.size(); ++i)
        {
            const PlotArea plot = panelArea(i, panels.size(), canvas.width(), canvas.height(), panels[i].y, outcomes.size());
            panels[i].body(plot);
            plot.drawAxes(cr, "", panels[i].yLabel, fontSize);
            labelPlanners(cr, plot, outcomes);
            drawText(cr, plot.pixels().x + 0.5 * plot.pixels().width, plot.pixels().y - 0.7 * fontSize, panels[i].title,
                     1.1 * fontSize, Align::Centre);
        }
        canvas.save();
    }
} // namespace crplan
