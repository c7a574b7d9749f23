#pragma once
// Pictures of a scene drawn with cairo (PNG / SVG / PDF by the output's extension, written through
// a temporary file): obstacles as their projected outlines, the arm's body with its real radius in
// one colour per section — the start solid, waypoints and goal translucent with a dashed
// backbone — and optionally a path: `frames` configurations equidistant by state index, ghosted,
// the last one solid (as the thesis' Fig. 4.11). Axes in cm (a scale bar in the iso view), a
// legend and a title.
#include "crplan/render/CairoDrawing.hpp"
#include "crplan/scene/Scene.hpp"
#include "crplan/render/SceneProjection.hpp"
#include "crplan/io/OutputFile.hpp"

#include <string>
#include <vector>

namespace crplan
{
    inline constexpr drawing::Colour obstacleColour{0.62, 0.62, 0.62};
    inline constexpr drawing::Colour backgroundColour = drawing::white;
    /// Colour of section `section` (0 = base) of the arm.
    inline drawing::Colour sectionColour(std::size_t section) { return drawing::categoryColour(section); }

    /// What the picture is fitted to, besides every drawn configuration of the arm.
    enum class Framing
    {
        Scene, ///< the scene's bounds
        Reach, ///< the cube of the arm's reach around its base
        Auto   ///< the reach when the scene is over twice as wide as it (a building's map), else the scene
    };

    struct RenderOptions
    {
        View view{View::YZ};
        Framing framing{Framing::Auto};
        int width{1200}, height{900}; ///< pixels (PNG) or points (SVG, PDF)
        std::size_t frames{8};        ///< configurations of the path shown, the last included
        /// The most frames a picture is asked for (the CLI's --frames, Python's frames): more are
        /// no longer told apart.
        static constexpr std::size_t maxFrames = 1000;
        std::string title;            ///< empty: the scene file's name, the view and the path length
    };

    /// Indices of `frames` states of a path of `states`, equidistant by index, first and last
    /// included (every state when there are fewer; none for frames = 0).
    std::vector<std::size_t> frameIndices(std::size_t states, std::size_t frames);

    /// "scene", "reach" or "auto"; InputError naming `option` otherwise.
    Framing parseFraming(const std::string &text, const std::string &option);

    /// Where world points land on the picture `renderScene` draws: the view fitted to the
    /// options' framing and every drawn configuration of the arm.
    SceneProjection sceneProjection(const Scene &scene, const std::vector<Shape> &path, const RenderOptions &options);

    /// Draws the scene and `path` (may be empty). InputError on a path state with the wrong
    /// section count or non-finite values, a bad size or extension, an unwritable file.
    void renderScene(const Scene &scene, const std::vector<Shape> &path, const RenderOptions &options,
                     const std::string &outPath);
    /// The same into `out` (its target's extension picks the format), which the caller commits,
    /// e.g. with a command's other outputs (io::OutputSet).
    void renderScene(const Scene &scene, const std::vector<Shape> &path, const RenderOptions &options,
                     io::OutputFile &out);

    /// The same picture drawn on `cr` (options.width × options.height from its origin) with a
    /// projection made by sceneProjection, e.g. one kept fixed while the arm moves in a live view.
    /// The path is validated by sceneProjection.
    void drawScene(cairo_t *cr, const Scene &scene, const std::vector<Shape> &path, const RenderOptions &options,
                   const SceneProjection &projection);
} // namespace crplan
