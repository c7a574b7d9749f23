// The 3-D viewer page of a scene and paths (as `crplan view` writes it; docs/viewer.md).
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "SceneHandle.hpp"

#include "crplan/view/ViewerPage.hpp"

namespace crplan::python
{
    namespace
    {
        /// paths: label -> states (M, n, 3), in the dict's order.
        std::string page(const SceneHandle &h, const py::dict &paths)
        {
            std::vector<ViewerPath> shown;
            for (const auto &[label, states] : paths)
            {
                const std::string name = py::str(label);
                shown.push_back({name, shapesOf(ConfigurationArray(py::reinterpret_borrow<py::object>(states),
                                                                   h.scene->robot.size(), name))});
            }
            py::gil_scoped_release release;
            return viewerPage(*h.scene, shown);
        }
    } // namespace

    void bindView(py::module_ &m)
    {
        m.def("_view_page", &page, py::arg("scene"), py::arg("paths"),
              "The compiled half of crplan.view(): the page's HTML for the scene and paths (label -> (M, n, 3)).");
    }
} // namespace crplan::python
