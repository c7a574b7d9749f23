#include "crplan/render/SceneRenderer.hpp"

#include "crplan/core/BackboneSampler.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/io/OutputFile.hpp"
#include "crplan/render/ImageCanvas.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"
#include "crplan/render/detail/ObstacleOutline.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

namespace crplan
{
    namespace
    {
        using namespace drawing;

        constexpr Colour outlineColour{0.15, 0.15, 0.15};
        constexpr Colour obstacleEdgeColour{0.35, 0.35, 0.35};
        constexpr double targetAlpha = 0.35, ghostAlpha = 0.2;

        double fontSizeFor(const RenderOptions &o) { return std::clamp(std::min(o.width, o.height) / 55.0, 7.0, 15.0); }

        /// The plot rectangle: room for tick labels left and below, the title above, the legend right.
        Rect plotRect(const RenderOptions &o)
        {
            const double f = fontSizeFor(o);
            const double left = 6.5 * f, right = 18.0 * f, top = 3.0 * f, bottom = 4.0 * f;
            return {left, top, std::max(1.0, o.width - left - right), std::max(1.0, o.height - top - bottom)};
        }

        void validatePath(const Robot &robot, const std::vector<Shape> &path)
        {
            for (std::size_t i = 0; i < path.size(); ++i)
            {
                const std::string state = "path state " + std::to_string(i);
                robot.expectOnePerSection(path[i].size(), state);
                for (std::size_t j = 0; j < path[i].size(); ++j)
                {
                    const SectionShape &s = path[i][j];
                    if (!std::isfinite(s.s) || !std::isfinite(s.kappa) || !std::isfinite(s.phi))
                        throw InputError(state + ", section " + std::to_string(j + 1) +
                                         ": (s, kappa, phi) must be finite");
                }
            }
        }

        /// The configurations drawn besides the path: start, waypoints, goal.
        std::vector<const Shape *> sceneConfigurations(const Scene &scene)
        {
            std::vector<const Shape *> out{&scene.start.shape};
            for (const auto &w : scene.waypoints)
                out.push_back(&w.shape);
            out.push_back(&scene.goal.shape);
            return out;
        }

        /// Each section's stretch of the backbone (starting where the previous one ended).
        std::vector<Points> sectionPolylines(const Backbone &backbone, std::size_t sections)
        {
            std::vector<Points> lines(sections);
            for (std::size_t k = 1; k < backbone.points.size(); ++k)
            {
                Points &line = lines[backbone.section[k]];
                if (line.empty())
                    line.push_back(backbone.points[k - 1]);
                line.push_back(backbone.points[k]);
            }
            return lines;
        }

        /// Draws configurations of the arm on the picture.
        struct ArmPainter
        {
            cairo_t *cr;
            const Robot &robot;
            const SceneProjection &projection;
            double fontSize;
            BackboneSampler sampler{};

            void tracePolyline(const Points &points) const
            {
                for (std::size_t i = 0; i < points.size(); ++i)
                {
                    const Eigen::Vector2d p = projection.toPixel(points[i]);
                    i == 0 ? cairo_move_to(cr, p.x(), p.y()) : cairo_line_to(cr, p.x(), p.y());
                }
            }

            /// The body as round-capped strokes of each section's diameter, outlined, at `alpha`.
            void drawBody(const Shape &shape, double alpha) const
            {
                const auto lines = sectionPolylines(sampler.sample(robot, shape), robot.size());
                const double outline = std::max(1.0, fontSize / 8);
                cairo_push_group(cr);
                cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
                cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
                for (bool fill : {false, true})
                    for (std::size_t j = 0; j < lines.size(); ++j)
                    {
                        const double diameter = 2.0 * robot.section(j).radius * projection.pixelsPerCm();
                        cairo_set_line_width(cr, fill ? diameter : diameter + 2.0 * outline);
                        setColour(cr, fill ? sectionColour(j) : outlineColour);
                        tracePolyline(lines[j]);
                        cairo_stroke(cr);
                    }
                cairo_pop_group_to_source(cr);
                cairo_paint_with_alpha(cr, alpha);
            }

            void drawDashedBackbone(const Shape &shape) const
            {
                cairo_save(cr);
                const double dash[] = {0.6 * fontSize, 0.4 * fontSize};
                cairo_set_dash(cr, dash, 2, 0);
                cairo_set_line_width(cr, std::max(1.0, fontSize / 7));
                setColour(cr, outlineColour);
                tracePolyline(sampler.sample(robot, shape).points);
                cairo_stroke(cr);
                cairo_restore(cr);
            }

            /// Crosses at the section end-points and `label` beside the tip.
            void markEndpoints(const Shape &shape, const std::string &label) const
            {
                const Points ends = forwardKinematics(robot, shape);
                const double arm = 0.35 * fontSize;
                setColour(cr, black);
                cairo_set_line_width(cr, std::max(1.0, fontSize / 8));
                for (const auto &end : ends)
                {
                    const Eigen::Vector2d p = projection.toPixel(end);
                    cairo_move_to(cr, p.x() - arm, p.y() - arm);
                    cairo_line_to(cr, p.x() + arm, p.y() + arm);
                    cairo_move_to(cr, p.x() - arm, p.y() + arm);
                    cairo_line_to(cr, p.x() + arm, p.y() - arm);
                }
                cairo_stroke(cr);
                const Eigen::Vector2d tip = projection.toPixel(ends.back());
                drawText(cr, tip.x() + 0.6 * fontSize, tip.y() - 0.6 * fontSize, label, fontSize);
            }
        };

        void traceOutline(cairo_t *cr, const detail::Outline &outline)
        {
            cairo_new_sub_path(cr);
            for (const auto &p : outline)
                cairo_line_to(cr, p.x(), p.y());
            cairo_close_path(cr);
        }

        /// Filled one by one (a closed mesh's front and back faces would cancel under any fill
        /// rule), then edged.
        void paintOutlines(cairo_t *cr, const std::vector<detail::Outline> &outlines, double edgeWidth)
        {
            setColour(cr, obstacleColour);
            for (const auto &o : outlines)
            {
                traceOutline(cr, o);
                cairo_fill(cr);
            }
            for (const auto &o : outlines)
                traceOutline(cr, o);
            setColour(cr, obstacleEdgeColour);
            cairo_set_line_width(cr, edgeWidth);
            cairo_stroke(cr);
        }

        /// Occupied voxels as a shadow, darker where more of them lie behind one pixel.
        void paintVoxels(cairo_t *cr, const Obstacle &o, const SceneProjection &projection, int width, int height)
        {
            const auto counts = detail::voxelCoverage(o, projection, width, height);
            const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> shadow(
                cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), cairo_surface_destroy);
            cairo_surface_flush(shadow.get());
            unsigned char *data = cairo_image_surface_get_data(shadow.get());
            if (!data)
                throw InputError(describeObstacle(o) + ": cannot allocate the voxel picture");
            const int stride = cairo_image_surface_get_stride(shadow.get());
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x)
                {
                    const std::uint32_t n = counts[std::size_t(y) * std::size_t(width) + std::size_t(x)];
                    const double alpha = n == 0 ? 0.0 : 0.45 + 0.55 * (1.0 - std::exp(-double(n) / 8.0));
                    const auto channel = [&](double c) { return std::uint32_t(std::lround(255.0 * c * alpha)); };
                    // ARGB32 is premultiplied, one native-endian word per pixel.
                    *reinterpret_cast<std::uint32_t *>(data + y * stride + 4 * x) =
                        channel(1.0) << 24 | channel(obstacleColour.r) << 16 | channel(obstacleColour.g) << 8 |
                        channel(obstacleColour.b);
                }
            cairo_surface_mark_dirty(shadow.get());
            cairo_set_source_surface(cr, shadow.get(), 0, 0);
            cairo_paint(cr);
        }

        void drawObstacles(cairo_t *cr, const Scene &scene, const SceneProjection &projection, const RenderOptions &o)
        {
            const Eigen::AlignedBox3d clip = scene.bounds();
            std::vector<detail::Outline> primitives;
            for (const Obstacle &obstacle : scene.obstacles)
                switch (obstacle.type)
                {
                case Obstacle::Type::Mesh:
                    paintOutlines(cr, detail::meshTriangles(obstacle, projection), 0.5);
                    break;
                case Obstacle::Type::Octomap:
                    paintVoxels(cr, obstacle, projection, o.width, o.height);
                    break;
                default:
                    if (auto outline = detail::primitiveOutline(obstacle, projection, clip); !outline.empty())
                        primitives.push_back(std::move(outline));
                }
            paintOutlines(cr, primitives, 1.5);
        }

        /// Iso view: a scale bar of a round length and the directions of the world axes.
        void drawScaleAndTriad(cairo_t *cr, const SceneProjection &projection, double f)
        {
            const Rect &plot = projection.area().pixels();
            const auto lengths = niceTicks(0.0, 0.3 * plot.width / projection.pixelsPerCm(), 2);
            const double cm = lengths.size() > 1 ? lengths[1] : lengths.back();
            const double x0 = plot.x + plot.width - 1.0 * f - cm * projection.pixelsPerCm(), y0 = plot.y + plot.height - f;
            setColour(cr, black);
            cairo_set_line_width(cr, 2.0);
            cairo_move_to(cr, x0, y0);
            cairo_line_to(cr, x0 + cm * projection.pixelsPerCm(), y0);
            cairo_stroke(cr);
            drawText(cr, x0 + 0.5 * cm * projection.pixelsPerCm(), y0 - 0.5 * f, formatTick(cm, lengths) + " cm", f,
                     Align::Centre);
            const Eigen::Vector2d origin(plot.x + 3.0 * f, plot.y + plot.height - 3.0 * f);
            const char *names[] = {"x", "y", "z"};
            cairo_set_line_width(cr, 1.5);
            for (int i = 0; i < 3; ++i)
            {
                const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
                const Eigen::Vector2d d(projection.right().dot(e), -projection.up().dot(e));
                const Eigen::Vector2d end = origin + 2.0 * f * d;
                cairo_move_to(cr, origin.x(), origin.y());
                cairo_line_to(cr, end.x(), end.y());
                cairo_stroke(cr);
                const Eigen::Vector2d label = origin + 2.7 * f * d;
                drawText(cr, label.x(), label.y() + 0.35 * f, names[i], f, Align::Centre);
            }
        }

        void drawAxes(cairo_t *cr, const SceneProjection &projection, double f)
        {
            static const char *const names[] = {"x (cm)", "y (cm)", "z (cm)"};
            if (projection.view() == View::Iso)
            {
                projection.area().drawAxes(cr, "", "", f);
                drawScaleAndTriad(cr, projection, f);
                return;
            }
            int right = 0, up = 0;
            projection.right().cwiseAbs().maxCoeff(&right);
            projection.up().cwiseAbs().maxCoeff(&up);
            projection.area().drawAxes(cr, names[right], names[up], f);
        }

        void drawSceneLegend(cairo_t *cr, const Scene &scene, const std::vector<Shape> &path,
                             const std::vector<std::size_t> &frames, const SceneProjection &projection, double f)
        {
            using Mark = LegendEntry::Mark;
            std::vector<LegendEntry> entries;
            for (std::size_t j = 0; j < scene.robot.size(); ++j)
            {
                std::ostringstream label;
                label << "section " << j + 1 << " (r = " << scene.robot.section(j).radius << " cm)";
                entries.push_back({label.str(), sectionColour(j), Mark::FilledBox});
            }
            entries.push_back({"obstacle", obstacleColour, Mark::FilledBox});
            entries.push_back({"S: start", outlineColour, Mark::FilledBox});
            entries.push_back({"W1…, G: waypoints, goal", outlineColour, Mark::DashedLine});
            if (!path.empty())
            {
                entries.push_back({"path: " + std::to_string(frames.size()) + " of " + std::to_string(path.size()) +
                                       " states",
                                   outlineColour, Mark::FilledBox, ghostAlpha});
                entries.push_back({"E: path end", outlineColour, Mark::FilledBox});
            }
            const Rect &plot = projection.area().pixels();
            drawLegend(cr, plot.x + plot.width + f, plot.y, entries, f);
        }

        std::string defaultTitle(const Scene &scene, const std::vector<Shape> &path, const RenderOptions &o)
        {
            std::string title = std::filesystem::path(scene.path).filename().string() + ", view " + toString(o.view);
            if (!path.empty())
                title += ", path of " + std::to_string(path.size()) + " states";
            return title;
        }
    } // namespace

    std::vector<std::size_t> frameIndices(std::size_t states, std::size_t frames)
    {
        std::vector<std::size_t> out;
        if (states == 0 || frames == 0)
            return out;
        if (frames >= states)
        {
            for (std::size_t i = 0; i < states; ++i)
                out.push_back(i);
            return out;
        }
        if (frames == 1)
            return {states - 1};
        for (std::size_t k = 0; k < frames; ++k)
            out.push_back((k * (states - 1) + (frames - 1) / 2) / (frames - 1)); // round(k (n-1) / (K-1))
        return out;
    }

    Framing parseFraming(const std::string &text, const std::string &option)
    {
        if (text == "scene")
            return Framing::Scene;
        if (text == "reach")
            return Framing::Reach;
        if (text == "auto")
            return Framing::Auto;
        throw InputError(option + " '" + text + "': expected scene, reach or auto");
    }

    SceneProjection sceneProjection(const Scene &scene, const std::vector<Shape> &path, const RenderOptions &options)
    {
        validatePath(scene.robot, path);
        const Eigen::Vector3d reach = Eigen::Vector3d::Constant(scene.robot.reach());
        const Eigen::Vector3d base = scene.robot.base().translation();
        const Eigen::AlignedBox3d around(base - reach, base + reach);
        const bool wide = scene.bounds().sizes().maxCoeff() > 2.0 * around.sizes().maxCoeff();
        const bool fitReach = options.framing == Framing::Reach || (options.framing == Framing::Auto && wide);
        Eigen::AlignedBox3d region = fitReach ? around : scene.bounds();
        const BackboneSampler sampler;
        auto include = [&](const Shape &shape) {
            const Backbone b = sampler.sample(scene.robot, shape);
            for (std::size_t k = 0; k < b.points.size(); ++k)
            {
                const double r = scene.robot.section(b.section[k]).radius;
                region.extend(b.points[k] + Eigen::Vector3d::Constant(r));
                region.extend(b.points[k] - Eigen::Vector3d::Constant(r));
            }
        };
        for (const Shape *shape : sceneConfigurations(scene))
            include(*shape);
        for (const Shape &shape : path)
            include(shape);
        return SceneProjection(options.view, region, plotRect(options));
    }

    void renderScene(const Scene &scene, const std::vector<Shape> &path, const RenderOptions &options,
                     const std::string &outPath)
    {
        io::OutputFile out(outPath);
        renderScene(scene, path, options, out);
        out.commit();
    }

    void renderScene(const Scene &scene, const std::vector<Shape> &path, const RenderOptions &options,
                     io::OutputFile &out)
    {
        const SceneProjection projection = sceneProjection(scene, path, options);
        ImageCanvas canvas(out, options.width, options.height);
        drawScene(canvas.context(), scene, path, options, projection);
        canvas.save();
    }

    void drawScene(cairo_t *cr, const Scene &scene, const std::vector<Shape> &path, const RenderOptions &options,
                   const SceneProjection &projection)
    {
        const double f = fontSizeFor(options);
        drawPage(cr, options.width, options.title.empty() ? defaultTitle(scene, path, options) : options.title,
                 1.2 * f);

        cairo_save(cr);
        projection.area().clip(cr);
        drawObstacles(cr, scene, projection, options);
        const ArmPainter arm{cr, scene.robot, projection, f};
        const auto targets = sceneConfigurations(scene);
        for (std::size_t i = 1; i < targets.size(); ++i)
        {
            arm.drawBody(*targets[i], targetAlpha);
            arm.drawDashedBackbone(*targets[i]);
        }
        const auto frames = frameIndices(path.size(), options.frames);
        for (std::size_t k = 0; k + 1 < frames.size(); ++k)
            arm.drawBody(path[frames[k]], ghostAlpha);
        arm.drawBody(scene.start.shape, 1.0);
        if (!path.empty())
            arm.drawBody(path.back(), 1.0);
        arm.markEndpoints(scene.start.shape, "S");
        for (std::size_t i = 1; i + 1 < targets.size(); ++i)
            arm.markEndpoints(*targets[i], "W" + std::to_string(i));
        arm.markEndpoints(scene.goal.shape, "G");
        if (!path.empty())
            arm.markEndpoints(path.back(), "E");
        cairo_restore(cr);

        drawAxes(cr, projection, f);
        drawSceneLegend(cr, scene, path, frames, projection, f);
    }
} // namespace crplan
