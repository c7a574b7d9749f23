// Scenes: loading, their configurations, and validity and clearance of configurations in them
// (as `crplan check` reports them; docs/jones-limits.md, docs/kinematics.md §3).
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "FilePath.hpp"
#include "SceneHandle.hpp"

#include "crplan/core/JonesLimits.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>

namespace crplan::python
{
    namespace
    {
        SceneHandle handleOf(Scene loaded)
        {
            auto scene = std::make_shared<const Scene>(std::move(loaded));
            auto world = std::make_shared<const CollisionWorld>(*scene);
            return {std::move(scene), std::move(world)};
        }

        SceneHandle load(const FilePath &path)
        {
            return handleOf(loadScene(path.value));
        }

        SceneHandle parse(const std::string &text, const std::string &name, const std::optional<FilePath> &baseDir)
        {
            return handleOf(parseScene(text, name, baseDir ? baseDir->value : environmentsDir()));
        }

        py::dict check(const SceneHandle &h, const py::object &skp)
        {
            const ConfigurationArray in(skp, h.scene->robot.size(), "skp");
            if (!in.single())
                throw InputError("skp: check takes one configuration (n, 3); use clearance() or "
                                 "within_limits() for batches");
            std::vector<SectionLimitReport> limits;
            bool collision = false;
            double clearance = 0.0;
            forEachShape(in,
                         [&](std::size_t, const Shape &shape)
                         {
                             limits = limitReport(h.scene->robot, shape);
                             collision = h.world->inCollision(shape.data());
                             clearance = h.world->clearance(shape.data());
                         });
            const bool within = std::all_of(limits.begin(), limits.end(), [](const auto &r) { return r.within; });
            py::list sections;
            for (const auto &r : limits)
                sections.append(py::dict(py::arg("within_limits") = r.within, py::arg("kappa_max") = r.kappaMax,
                                         py::arg("report") = r.describe()));
            return py::dict(py::arg("valid") = within && !collision, py::arg("within_limits") = within,
                            py::arg("collision") = collision, py::arg("clearance") = clearance,
                            py::arg("safety_margin") = h.world->safetyMargin(), py::arg("sections") = sections);
        }

        /// f(world, shape) for every configuration, as a float64 or bool array (a scalar for one).
        template <class T, class PerShape>
        py::object perConfiguration(const SceneHandle &h, const py::object &skp, PerShape f)
        {
            const ConfigurationArray in(skp, h.scene->robot.size(), "skp");
            auto out = in.newArray<T>({});
            T *values = out.mutable_data();
            forEachShape(in, [&](std::size_t i, const Shape &shape) { values[i] = f(*h.world, shape); });
            return in.perConfiguration(out);
        }

        py::array_t<double> configurationShapes(const SceneConfiguration &c, std::size_t sections)
        {
            return shapesArray({c.shape}, sections)[py::int_(0)].cast<py::array_t<double>>();
        }

        py::array_t<double> configurationPoints(const SceneConfiguration &c, std::size_t sections)
        {
            return pointsArray({c.xyz}, sections)[py::int_(0)].cast<py::array_t<double>>();
        }

        py::list obstacles(const SceneHandle &h)
        {
            py::list out;
            for (const Obstacle &o : h.scene->obstacles)
            {
                const auto box = o.bounds();
                py::dict d(py::arg("name") = o.name, py::arg("type") = toString(o.type));
                if (o.type == Obstacle::Type::Mesh)
                    d["solid"] = o.solid;
                if (!box.isEmpty())
                {
                    d["bounds_min"] = Eigen::Vector3d(box.min());
                    d["bounds_max"] = Eigen::Vector3d(box.max());
                }
                out.append(d);
            }
            return out;
        }
    } // namespace

    void bindScene(py::module_ &m)
    {
        const char *skpDoc = "skp: array-like (N, n, 3) or (n, 3) of per-section s, kappa, phi";
        py::class_<SceneHandle>(m, "Scene", "A planning problem: robot, obstacles, start, waypoints and goal.")
            .def_static("load", &load, py::arg("path"),
                        "Reads and validates a scene file (environments/README.md); ValueError naming the file, "
                        "key and value on any problem.")
            .def_static("parse", &parse, py::arg("text"), py::arg("name") = "<scene>", py::arg("base_dir") = py::none(),
                        "A scene from its description as text (YAML, or JSON), validated as a file is: errors name "
                        "`name` for the file. Relative robot, mesh and map files resolve against base_dir (default: "
                        "the bundled environments/ directory, so robots/octarm6.yaml works). SceneBuilder writes "
                        "such text.")
            .def_property_readonly("path", [](const SceneHandle &h) { return h.scene->path; }, "the scene file")
            .def_property_readonly("robot", [](const SceneHandle &h) { return h.scene->robot; }, "the robot on its base")
            .def_property_readonly("motion_mode",
                                   [](const SceneHandle &h)
                                   { return h.scene->motionMode == MotionMode::Spatial ? "spatial" : "planar_yz"; },
                                   "\"spatial\" or \"planar_yz\" (bending only in the base's YZ plane)")
            .def_property_readonly("goal_tolerance", [](const SceneHandle &h) { return h.scene->goalTolerance; },
                                   "largest sum over sections of end-point distances to the goal [cm]")
            .def_property_readonly("safety_margin", [](const SceneHandle &h) { return h.scene->safetyMargin; },
                                   "least clearance a valid configuration exceeds [cm] (the scene's safety_margin)")
            .def_property_readonly("obstacles", &obstacles,
                                   "one dict per obstacle: name, type, for meshes solid (environments/README.md \"Meshes\") and "
                                   "(when finite) world bounds_min/bounds_max")
            .def_property_readonly(
                "start", [](const SceneHandle &h) { return configurationShapes(h.scene->start, h.scene->robot.size()); },
                "the start's shape, (n, 3) s kappa phi")
            .def_property_readonly(
                "start_xyz",
                [](const SceneHandle &h) { return configurationPoints(h.scene->start, h.scene->robot.size()); },
                "the start's section end-points, (n, 3)")
            .def_property_readonly(
                "goal", [](const SceneHandle &h) { return configurationShapes(h.scene->goal, h.scene->robot.size()); },
                "the goal's shape, (n, 3) s kappa phi")
            .def_property_readonly(
                "goal_xyz",
                [](const SceneHandle &h) { return configurationPoints(h.scene->goal, h.scene->robot.size()); },
                "the goal's section end-points, (n, 3)")
            .def_property_readonly(
                "waypoints",
                [](const SceneHandle &h)
                {
                    std::vector<Shape> shapes;
                    for (const auto &w : h.scene->waypoints)
                        shapes.push_back(w.shape);
                    return shapesArray(shapes, h.scene->robot.size());
                },
                "the waypoints' shapes in order, (W, n, 3)")
            .def_property_readonly(
                "waypoints_xyz",
                [](const SceneHandle &h)
                {
                    std::vector<Points> points;
                    for (const auto &w : h.scene->waypoints)
                        points.push_back(w.xyz);
                    return pointsArray(points, h.scene->robot.size());
                },
                "the waypoints' section end-points in order, (W, n, 3)")
            .def_property_readonly(
                "bounds",
                [](const SceneHandle &h)
                {
                    const auto box = h.scene->bounds();
                    return py::make_tuple(Eigen::Vector3d(box.min()), Eigen::Vector3d(box.max()));
                },
                "(min, max) corners of the box holding the robot's reach and the finite obstacles")
            .def("check", &check, py::arg("skp"),
                 "One configuration (n, 3) as `crplan check` reports it: dict of valid, within_limits, collision, "
                 "clearance [cm] (inf without obstacles), safety_margin [cm] and per-section within_limits, "
                 "kappa_max, report.")
            .def(
                "clearance",
                [](const SceneHandle &h, const py::object &skp)
                {
                    return perConfiguration<double>(h, skp, [](const CollisionWorld &w, const Shape &s)
                                                    { return w.clearance(s.data()); });
                },
                py::arg("skp"),
                (std::string("Distance from the arm's body to the nearest obstacle [cm], 0 in contact, inf with nothing to meet.\n\n") +
                 skpDoc + ".\nReturns (N,) or a float.")
                    .c_str())
            .def(
                "in_collision",
                [](const SceneHandle &h, const py::object &skp)
                {
                    return perConfiguration<bool>(h, skp, [](const CollisionWorld &w, const Shape &s)
                                                  { return w.inCollision(s.data()); });
                },
                py::arg("skp"),
                (std::string("Whether the arm's body touches an obstacle or comes within the safety margin.\n\n") +
                 skpDoc +
                 ".\nReturns a bool array (N,) or a bool.")
                    .c_str())
            .def("__repr__", [](const SceneHandle &h) { return "Scene('" + h.scene->path + "')"; });
    }
} // namespace crplan::python
