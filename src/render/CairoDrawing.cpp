#include "crplan/render/CairoDrawing.hpp"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace crplan::drawing
{
    Colour categoryColour(std::size_t i)
    {
        static constexpr std::array<Colour, 8> palette{{{0.12, 0.47, 0.71},
                                                        {1.00, 0.50, 0.05},
                                                        {0.17, 0.63, 0.17},
                                                        {0.84, 0.15, 0.16},
                                                        {0.58, 0.40, 0.74},
                                                        {0.55, 0.34, 0.29},
                                                        {0.89, 0.47, 0.76},
                                                        {0.09, 0.75, 0.81}}};
        return palette[i % palette.size()];
    }

    void setColour(cairo_t *cr, const Colour &colour, double alpha)
    {
        cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, alpha);
    }

    void drawText(cairo_t *cr, double x, double y, const std::string &text, double size, Align align, double angle)
    {
        cairo_save(cr);
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, size);
        cairo_text_extents_t extents;
        cairo_text_extents(cr, text.c_str(), &extents);
        const double shift = align == Align::Left ? 0.0 : align == Align::Centre ? 0.5 : 1.0;
        cairo_translate(cr, x, y);
        cairo_rotate(cr, -angle);
        cairo_move_to(cr, -shift * extents.x_advance, 0.0);
        cairo_show_text(cr, text.c_str());
        cairo_new_path(cr); // show_text leaves a current point that the next arc would join
        cairo_restore(cr);
    }

    double textWidth(cairo_t *cr, const std::string &text, double size)
    {
        cairo_save(cr);
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, size);
        cairo_text_extents_t extents;
        cairo_text_extents(cr, text.c_str(), &extents);
        cairo_restore(cr);
        return extents.x_advance;
    }

    std::vector<double> niceTicks(double min, double max, int count)
    {
        std::vector<double> ticks;
        if (!(max > min) || !std::isfinite(max - min) || count < 1)
            return ticks;
        const double raw = (max - min) / count;
        const double decade = std::pow(10.0, std::floor(std::log10(raw)));
        double step = decade;
        for (double factor : {1.0, 2.0, 5.0, 10.0})
            if (factor * decade >= raw)
            {
                step = factor * decade;
                break;
            }
        for (double t = std::ceil(min / step) * step; t <= max + 1e-9 * step; t += step)
            ticks.push_back(std::abs(t) < 1e-9 * step ? 0.0 : t);
        return ticks;
    }

    std::string formatTick(double value, const std::vector<double> &ticks)
    {
        const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
        const int decimals = std::max(0, int(std::ceil(-std::log10(step) - 1e-9)));
        std::ostringstream out;
        out << std::fixed << std::setprecision(decimals) << value;
        return out.str();
    }

    PlotArea::PlotArea(const Rect &pixels, const Range &x, const Range &y) : pixels_(pixels), x_(x), y_(y)
    {
        // A degenerate range (one value) is widened so the mapping stays finite.
        for (Range *r : {&x_, &y_})
            if (!(r->max > r->min))
            {
                const double pad = std::max(1.0, std::abs(r->min) * 0.1);
                r->min -= pad;
                r->max += pad;
            }
    }

    Eigen::Vector2d PlotArea::toPixel(double x, double y) const
    {
        return {pixels_.x + (x - x_.min) * xScale(), pixels_.y + pixels_.height - (y - y_.min) * yScale()};
    }

    void PlotArea::clip(cairo_t *cr) const
    {
        cairo_rectangle(cr, pixels_.x, pixels_.y, pixels_.width, pixels_.height);
        cairo_clip(cr);
    }

    void PlotArea::drawAxes(cairo_t *cr, const std::string &xLabel, const std::string &yLabel, double fontSize) const
    {
        const Rect &p = pixels_;
        const double tick = 0.4 * fontSize;
        setColour(cr, black);
        cairo_set_line_width(cr, 1.0);
        cairo_rectangle(cr, p.x, p.y, p.width, p.height);
        cairo_stroke(cr);
        if (!xLabel.empty())
        {
            const auto ticks = niceTicks(x_.min, x_.max, std::max(2, int(p.width / (6 * fontSize))));
            for (double t : ticks)
            {
                const double px = toPixel(t, y_.min).x();
                cairo_move_to(cr, px, p.y + p.height);
                cairo_line_to(cr, px, p.y + p.height + tick);
                drawText(cr, px, p.y + p.height + tick + fontSize, formatTick(t, ticks), fontSize, Align::Centre);
            }
            cairo_stroke(cr);
            drawText(cr, p.x + 0.5 * p.width, p.y + p.height + tick + 2.3 * fontSize, xLabel, fontSize, Align::Centre);
        }
        if (!yLabel.empty())
        {
            const auto ticks = niceTicks(y_.min, y_.max, std::max(2, int(p.height / (3 * fontSize))));
            double widest = 0.0;
            for (double t : ticks)
            {
                const double py = toPixel(x_.min, t).y();
                cairo_move_to(cr, p.x - tick, py);
                cairo_line_to(cr, p.x, py);
                const std::string text = formatTick(t, ticks);
                widest = std::max(widest, 0.6 * fontSize * double(text.size()));
                drawText(cr, p.x - 1.5 * tick, py + 0.35 * fontSize, text, fontSize, Align::Right);
            }
            cairo_stroke(cr);
            drawText(cr, p.x - 1.5 * tick - widest - 0.6 * fontSize, p.y + 0.5 * p.height, yLabel, fontSize,
                     Align::Centre, M_PI / 2);
        }
    }

    namespace
    {
        void drawMark(cairo_t *cr, const LegendEntry &e, double x, double y, double size)
        {
            setColour(cr, e.colour, e.alpha);
            switch (e.mark)
            {
            case LegendEntry::Mark::FilledBox:
                cairo_rectangle(cr, x, y - 0.5 * size, size, size);
                cairo_fill(cr);
                break;
            case LegendEntry::Mark::FilledCircle:
                cairo_arc(cr, x + 0.5 * size, y, 0.4 * size, 0, 2 * M_PI);
                cairo_fill(cr);
                break;
            case LegendEntry::Mark::HollowCircle:
                cairo_set_line_width(cr, 2.0);
                cairo_arc(cr, x + 0.5 * size, y, 0.35 * size, 0, 2 * M_PI);
                cairo_stroke(cr);
                break;
            case LegendEntry::Mark::DashedLine:
                cairo_save(cr);
                cairo_set_line_width(cr, 2.0);
                const double dash[] = {4.0, 3.0};
                cairo_set_dash(cr, dash, 2, 0);
                cairo_move_to(cr, x, y);
                cairo_line_to(cr, x + size, y);
                cairo_stroke(cr);
                cairo_restore(cr);
                break;
            }
        }
    } // namespace

    double drawLegend(cairo_t *cr, double x, double y, const std::vector<LegendEntry> &entries, double fontSize)
    {
        const double row = 1.6 * fontSize, mark = fontSize, pad = 0.6 * fontSize;
        double width = 0.0;
        for (const auto &e : entries)
            width = std::max(width, textWidth(cr, e.label, fontSize));
        const double height = 2 * pad + row * double(entries.size());
        setColour(cr, white, 0.9);
        cairo_rectangle(cr, x, y, 3 * pad + mark + width, height);
        cairo_fill_preserve(cr);
        setColour(cr, black);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
        for (std::size_t i = 0; i < entries.size(); ++i)
        {
            const double centre = y + pad + row * (double(i) + 0.5);
            drawMark(cr, entries[i], x + pad, centre, mark);
            setColour(cr, black);
            drawText(cr, x + 2 * pad + mark, centre + 0.35 * fontSize, entries[i].label, fontSize);
        }
        return height;
    }

    double drawLegendLine(cairo_t *cr, double x, double y, const std::vector<LegendEntry> &entries, double fontSize)
    {
        const double mark = fontSize, gap = 0.5 * fontSize;
        for (const auto &e : entries)
        {
            drawMark(cr, e, x, y - 0.35 * fontSize, mark);
            setColour(cr, black);
            drawText(cr, x + mark + gap, y, e.label, fontSize);
            x += mark + 2.0 * gap + textWidth(cr, e.label, fontSize) + fontSize;
        }
        return x;
    }

    void drawPage(cairo_t *cr, double width, const std::string &title, double fontSize)
    {
        setColour(cr, white);
        cairo_paint(cr);
        setColour(cr, black);
        drawText(cr, 0.5 * width, 1.6 * fontSize, title, fontSize, Align::Centre);
    }
} // namespace crplan::drawing
