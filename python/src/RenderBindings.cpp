// Pictures of a scene and a path (as `crplan render` draws them).
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "FilePath.hpp"
#include "SceneHandle.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/render/SceneRenderer.hpp"

namespace crplan::python
{
    namespace
    {
        void render(const SceneHandle &h, const FilePath &out, const py::object &path, const std::string &view,
                    long long frames, int width, int height, const std::string &title)
        {
            if (frames < 1 || frames > (long long)RenderOptions::maxFrames)
                throw InputError("frames " + std::to_string(frames) + ": expected a whole number 1 … " +
                                 std::to_string(RenderOptions::maxFrames));
            RenderOptions options;
            options.view = parseView(view);
            options.frames = std::size_t(frames);
            options.width = width;
            options.height = height;
            options.title = title;
            const std::vector<Shape> shapes =
                path.is_none() ? std::vector<Shape>{}
                               : shapesOf(ConfigurationArray(path, h.scene->robot.size(), "path"));
            py::gil_scoped_release release;
            renderScene(*h.scene, shapes, options, out.value);
        }
    } // namespace

    void bindRender(py::module_ &m)
    {
        m.def("render", &render, py::arg("scene"), py::arg("out"), py::arg("path") = py::none(),
              py::arg("view") = "yz", py::arg("frames") = 8, py::arg("width") = 1200, py::arg("height") = 900,
              py::arg("title") = "",
              "Draws the scene and a path to `out` (.png, .svg or .pdf), as `crplan render` does, without the GIL.\n\n"
              "path: None or the path's configurations (M, n, 3) s kappa phi (e.g. PlanResult.path); view: yz, "
              "xz, xy or iso; frames: configurations of the path drawn, equidistant by index, 1 … 1000 (as the "
              "command's --frames); width, height: "
              "pixels (PNG) or points; title: empty for the scene file's name, the view and the path length. "
              "ValueError on a bad view, frame count, size, extension or path, or an unwritable file.");
    }
} // namespace crplan::python
