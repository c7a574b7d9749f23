// `crplan render SCENE [--path PATH.json] [--view yz|xz|xy|iso] [--frame scene|reach|auto] [--frames K] [--size WxH] -o OUT`:
// a picture of a scene and, optionally, a planned path.
#include "Commands.hpp"
#include "crplan/experiment/PathFile.hpp"

#include "crplan/io/OutputSet.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/render/ImageCanvas.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/render/SceneRenderer.hpp"

#include <memory>
#include <regex>
#include <tuple>

namespace crplan::cli
{
    namespace
    {
        struct RenderCliOptions
        {
            std::string scene;
            std::string path;
            std::string view{"yz"};
            std::string framing{"auto"};
            std::string frames{"8"};
            std::string size{"1200x900"};
            std::string output;
        };

        /// "WxH", each side 1 … ImageCanvas::maxSide.
        std::pair<int, int> parseSize(const std::string &text)
        {
            std::smatch m;
            const std::string limit = std::to_string(ImageCanvas::maxSide);
            if (std::regex_match(text, m, std::regex("([0-9]{1,6})x([0-9]{1,6})")))
            {
                const int w = std::stoi(m[1]), h = std::stoi(m[2]);
                if (w >= 1 && h >= 1 && w <= ImageCanvas::maxSide && h <= ImageCanvas::maxSide)
                    return {w, h};
            }
            throw InputError("--size '" + text + "': expected WxH with 1 <= W, H <= " + limit);
        }

        std::size_t parseFrames(const std::string &text)
        {
            if (std::regex_match(text, std::regex("[0-9]{1,4}")))
                if (const int k = std::stoi(text); k >= 1 && std::size_t(k) <= RenderOptions::maxFrames)
                    return std::size_t(k);
            throw InputError("--frames '" + text + "': expected a whole number 1 … " +
                             std::to_string(RenderOptions::maxFrames));
        }

        void run(const RenderCliOptions &o)
        {
            // Everything given on the command line is checked before the scene is read.
            imageFormatOf(o.output);
            io::checkOutputTarget(o.output, "-o");
            RenderOptions options;
            options.view = parseView(o.view);
            options.framing = parseFraming(o.framing, "--frame");
            std::tie(options.width, options.height) = parseSize(o.size);
            options.frames = parseFrames(o.frames);
            const Scene scene = loadScene(o.scene);
            const std::vector<Shape> path = o.path.empty() ? std::vector<Shape>{} : readPathFile(scene.robot, o.path);
            io::OutputSet files; // committed only if stdout has lost nothing
            renderScene(scene, path, options, files.add(o.output, "-o"));
            files.commit();
        }
    } // namespace

    void addRenderCommand(CLI::App &app)
    {
        auto o = std::make_shared<RenderCliOptions>();
        CLI::App *cmd = app.add_subcommand("render", "draw a scene and a path as PNG, SVG or PDF");
        cmd->add_option("scene", o->scene, "scene YAML")->required();
        cmd->add_option("--path", o->path, "path JSON (as `crplan plan --out` writes it)");
        cmd->add_option("--view", o->view, "yz, xz, xy (world axes, cm) or iso (default yz)");
        cmd->add_option("--frame", o->framing,
                        "fit the picture to the scene, the arm's reach or auto (the reach when the scene is over twice "
                        "as wide; default)");
        cmd->add_option("--frames", o->frames, "configurations of the path shown, equidistant by index (default 8)");
        cmd->add_option("--size", o->size, "WxH pixels (PNG) or points (SVG, PDF), default 1200x900");
        cmd->add_option("-o,--out", o->output, "output picture: .png, .svg or .pdf")->required();
        cmd->callback([o] { run(*o); });
    }
} // namespace crplan::cli
