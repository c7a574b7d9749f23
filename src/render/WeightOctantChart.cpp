// drawWeightOctant (Charts.hpp): the thesis' Figs 4.5–4.10, weight vectors (α, β, λ) of eq. 48 on
// the first octant of the unit sphere, valid ones filled, invalid ones hollow.
#include "crplan/render/CairoDrawing.hpp"
#include "crplan/render/Charts.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/io/OutputFile.hpp"
#include "crplan/render/ImageCanvas.hpp"
#include "crplan/render/detail/WeightOctantLayout.hpp"

#include <cairo.h>

#include <cmath>
#include <sstream>

namespace crplan
{
    namespace
    {
        using namespace drawing;

        constexpr Colour gridColour{0.75, 0.75, 0.75};
        constexpr double degree = M_PI / 180.0;

        /// Point of the unit sphere at polar angle θ from the λ axis and azimuth φ from α toward β.
        Eigen::Vector3d spherePoint(double theta, double phi)
        {
            return {std::cos(phi) * std::sin(theta), std::sin(phi) * std::sin(theta), std::cos(theta)};
        }

        Eigen::Vector3d unitWeights(const WeightOutcome &o, std::size_t index)
        {
            const Eigen::Vector3d w(o.alpha, o.beta, o.lambda);
            if (!w.allFinite() || (w.array() < 0.0).any() || w.isZero(0.0))
            {
                std::ostringstream why;
                why << "weight vector " << index << " (" << o.alpha << ", " << o.beta << ", " << o.lambda
                    << ") is not a finite, non-negative, non-zero vector";
                throw InputError(why.str());
            }
            return w.normalized();
        }

        /// A curve on the sphere, θ and φ linear in t ∈ [0, 1].
        void strokeSphereCurve(cairo_t *cr, const detail::OctantProjection &view, double theta0, double theta1, double phi0,
                               double phi1)
        {
            constexpr int steps = 48;
            for (int i = 0; i <= steps; ++i)
            {
                const double t = double(i) / steps;
                const Eigen::Vector2d p = view.toPixel(spherePoint(theta0 + t * (theta1 - theta0), phi0 + t * (phi1 - phi0)));
                i == 0 ? cairo_move_to(cr, p.x(), p.y()) : cairo_line_to(cr, p.x(), p.y());
            }
            cairo_stroke(cr);
        }

        void drawOctantGrid(cairo_t *cr, const detail::OctantProjection &view)
        {
            cairo_set_line_width(cr, 1.0);
            setColour(cr, gridColour);
            for (int deg = 15; deg < 90; deg += 15)
            {
                strokeSphereCurve(cr, view, 0.0, M_PI / 2, deg * degree, deg * degree); // meridian
                strokeSphereCurve(cr, view, deg * degree, deg * degree, 0.0, M_PI / 2); // parallel
            }
            cairo_set_line_width(cr, 1.5);
            setColour(cr, black);
            strokeSphereCurve(cr, view, 0.0, M_PI / 2, 0.0, 0.0);
            strokeSphereCurve(cr, view, 0.0, M_PI / 2, M_PI / 2, M_PI / 2);
            strokeSphereCurve(cr, view, M_PI / 2, M_PI / 2, 0.0, M_PI / 2);
        }

        void drawOctantAxes(cairo_t *cr, const detail::OctantProjection &view, double fontSize)
        {
            const Eigen::Vector2d origin = view.toPixel(Eigen::Vector3d::Zero());
            const char *names[] = {"α", "β", "λ"};
            cairo_set_line_width(cr, 1.5);
            setColour(cr, black);
            for (int i = 0; i < 3; ++i)
            {
                const Eigen::Vector2d end = view.toPixel(1.2 * Eigen::Vector3d::Unit(i));
                cairo_move_to(cr, origin.x(), origin.y());
                cairo_line_to(cr, end.x(), end.y());
                cairo_stroke(cr);
                const Eigen::Vector2d unitTick = view.toPixel(Eigen::Vector3d::Unit(i));
                cairo_arc(cr, unitTick.x(), unitTick.y(), 2.5, 0, 2 * M_PI);
                cairo_fill(cr);
                const Eigen::Vector2d label = view.toPixel(1.27 * Eigen::Vector3d::Unit(i));
                drawText(cr, label.x(), label.y() + 0.4 * fontSize, names[i], 1.3 * fontSize, Align::Centre);
            }
        }

        void drawMarkers(cairo_t *cr, const detail::OctantProjection &view, const std::vector<WeightOutcome> &outcomes,
                         double radius)
        {
            // Invalid ones first, so a valid marker is never hidden under a ring.
            for (bool valid : {false, true})
                for (std::size_t i = 0; i < outcomes.size(); ++i)
                {
                    if (outcomes[i].valid != valid)
                        continue;
                    const Eigen::Vector2d p = view.toPixel(unitWeights(outcomes[i], i));
                    cairo_new_sub_path(cr);
                    cairo_arc(cr, p.x(), p.y(), valid ? radius : radius - 1.0, 0, 2 * M_PI);
                    setColour(cr, valid ? detail::validWeightColour : detail::invalidWeightColour);
                    if (valid)
                        cairo_fill(cr);
                    else
                    {
                        cairo_set_line_width(cr, 2.0);
                        cairo_stroke(cr);
                    }
                }
        }
    } // namespace

    void drawWeightOctant(const std::vector<WeightOutcome> &outcomes, const std::string &title,
                          const std::string &outPath)
    {
        io::OutputFile out(outPath);
        drawWeightOctant(outcomes, title, out);
        out.commit();
    }

    void drawWeightOctant(const std::vector<WeightOutcome> &outcomes, const std::string &title, io::OutputFile &out)
    {
        for (std::size_t i = 0; i < outcomes.size(); ++i)
            unitWeights(outcomes[i], i); // reject bad input before anything is drawn
        ImageCanvas canvas(out, weightOctantWidth, weightOctantHeight);
        cairo_t *cr = canvas.context();
        const double fontSize = 16.0;
        drawPage(cr, canvas.width(), title, 1.3 * fontSize);
        const detail::OctantProjection view(canvas.width(), canvas.height());
        drawOctantGrid(cr, view);
        drawOctantAxes(cr, view, fontSize);
        drawMarkers(cr, view, outcomes, 6.0);

        std::size_t valid = 0;
        for (const auto &o : outcomes)
            valid += o.valid ? 1 : 0;
        drawLegend(cr, 20.0, 0.1 * canvas.height(),
                   {{"valid (" + std::to_string(valid) + ")", detail::validWeightColour, LegendEntry::Mark::FilledCircle},
                    {"invalid (" + std::to_string(outcomes.size() - valid) + ")", detail::invalidWeightColour,
                     LegendEntry::Mark::HollowCircle},
                    {"meridians, parallels: 15°", gridColour, LegendEntry::Mark::FilledBox}},
                   fontSize);
        canvas.save();
    }
} // namespace crplan
