// Robots and their kinematics over batches of configurations (docs/kinematics.md, docs/jones-limits.md).
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "FilePath.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/scene/RobotLoader.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace crplan::python
{
    namespace
    {
        const char *const skpShape = "skp: array-like (N, n, 3) or (n, 3) of per-section s [cm], kappa [1/cm], "
                                     "phi [rad]";

        py::array_t<double> fk(const Robot &robot, const py::object &skp)
        {
            const ConfigurationArray in(skp, robot.size(), "skp");
            auto out = in.newArray<double>({py::ssize_t(robot.size()), 3});
            double *xyz = out.mutable_data();
            Points points(robot.size());
            forEachShape(in,
                         [&](std::size_t i, const Shape &shape)
                         {
                             finiteEndpoints(in, i, robot, shape, points.data());
                             for (std::size_t k = 0; k < points.size(); ++k)
                                 for (int c = 0; c < 3; ++c)
                                     xyz[3 * (i * robot.size() + k) + c] = points[k][c];
                         });
            return out;
        }

        py::array_t<double> ik(const Robot &robot, const py::object &xyz)
        {
            const ConfigurationArray in(xyz, robot.size(), "xyz");
            auto out = in.newArray<double>({py::ssize_t(robot.size()), 3});
            double *skp = out.mutable_data();
            Shape shape(robot.size());
            forEachPoints(in,
                          [&](std::size_t i, const Points &points)
                          {
                              std::size_t section = 0;
                              const IkFailure failure =
                                  inverseKinematics(robot, points.data(), shape.data(), &section);
                              if (failure != IkFailure::None)
                                  throw InputError(in.name(i) + ": " + IkError(failure, section).what());
                              for (std::size_t k = 0; k < shape.size(); ++k)
                              {
                                  double *row = skp + 3 * (i * robot.size() + k);
                                  row[0] = shape[k].s;
                                  row[1] = shape[k].kappa;
                                  row[2] = shape[k].phi;
                              }
                          });
            return out;
        }

        py::array_t<double> actuatorLengths(const Robot &robot, const py::object &skp)
        {
            const ConfigurationArray in(skp, robot.size(), "skp");
            auto out = in.newArray<double>({py::ssize_t(robot.size()), 3});
            double *lengths = out.mutable_data();
            forEachShape(in,
                         [&](std::size_t i, const Shape &shape)
                         {
                             for (std::size_t k = 0; k < shape.size(); ++k)
                             {
                                 const auto l = JonesLimits(robot.section(k)).actuatorLengths(shape[k]);
                                 std::copy(l.begin(), l.end(), lengths + 3 * (i * robot.size() + k));
                             }
                         });
            return out;
        }

        py::array_t<double> kappaMax(const Robot &robot, const py::object &skp)
        {
            const ConfigurationArray in(skp, robot.size(), "skp");
            auto out = in.newArray<double>({py::ssize_t(robot.size())});
            double *bound = out.mutable_data();
            forEachShape(in,
                         [&](std::size_t i, const Shape &shape)
                         {
                             for (std::size_t k = 0; k < shape.size(); ++k)
                                 bound[i * robot.size() + k] =
                                     JonesLimits(robot.section(k)).kappaMax(shape[k].s, shape[k].phi);
                         });
            return out;
        }

        py::object withinLimits(const Robot &robot, const py::object &skp)
        {
            const ConfigurationArray in(skp, robot.size(), "skp");
            auto out = in.newArray<bool>({});
            bool *within = out.mutable_data();
            forEachShape(in, [&](std::size_t i, const Shape &shape) { within[i] = crplan::withinLimits(robot, shape.data()); });
            return in.perConfiguration(out);
        }

        Robot makeRobot(const std::string &name, const std::vector<SectionParams> &sections,
                        const Eigen::Vector3d &position, const Eigen::Vector3d &rpy)
        {
            return Robot(name, sections, BasePose{position, rpy}, "Robot(" + name + ")");
        }

        std::string describe(const SectionParams &s)
        {
            return "Section(l_min=" + std::to_string(s.lMin) + ", l_max=" + std::to_string(s.lMax) +
                   ", d=" + std::to_string(s.d) + ", dead_length=" + std::to_string(s.deadLength) +
                   ", radius=" + std::to_string(s.radius) + ")";
        }
    } // namespace

    void bindKinematics(py::module_ &m)
    {
        py::class_<SectionParams>(m, "Section", "One section's constants (lengths in cm; docs/kinematics.md §1).")
            .def(py::init(
                     [](double lMin, double lMax, double d, double deadLength, double radius)
                     { return SectionParams{lMin, lMax, d, deadLength, radius}; }),
                 py::arg("l_min"), py::arg("l_max"), py::arg("d"), py::arg("dead_length"), py::arg("radius"))
            .def_readonly("l_min", &SectionParams::lMin, "shortest actuator length (also the shortest arc) [cm]")
            .def_readonly("l_max", &SectionParams::lMax, "longest actuator length [cm]")
            .def_readonly("d", &SectionParams::d, "actuator distance from the backbone [cm]")
            .def_readonly("dead_length", &SectionParams::deadLength, "rigid distal piece along the end tangent [cm]")
            .def_readonly("radius", &SectionParams::radius, "body radius used for collision [cm]")
            .def_property_readonly("mid_length", &SectionParams::midLength, "(l_min + l_max) / 2 [cm]")
            .def_property_readonly(
                "kappa_bound", [](const SectionParams &s) { return JonesLimits(s).kappaBound(); },
                "largest curvature within the Jones limits over all s and phi [1/cm]")
            .def("__repr__", &describe);

        py::class_<Robot>(m, "Robot", "A serial chain of constant-curvature sections on a base pose.")
            .def(py::init(&makeRobot), py::arg("name"), py::arg("sections"),
                 py::arg("base_position") = Eigen::Vector3d::Zero(), py::arg("base_rpy") = Eigen::Vector3d::Zero(),
                 "A robot from its sections; base_rpy is roll, pitch, yaw [rad] applied as Rz·Ry·Rx. "
                 "ValueError naming the field on a bad parameter.")
            .def_static("load", [](const FilePath &path) { return loadRobot(path.value); }, py::arg("path"),
                        "Reads a robot YAML file; ValueError naming the file and field on any problem.")
            .def_property_readonly("name", &Robot::name, "the robot file's name")
            .def_property_readonly("sections", &Robot::sections, "the sections' constants, base first")
            .def_property_readonly(
                "base_position", [](const Robot &r) { return r.basePose().position; }, "the base's world position [cm]")
            .def_property_readonly(
                "base_rpy", [](const Robot &r) { return r.basePose().rpy; }, "the base's roll, pitch, yaw [rad]")
            .def_property_readonly("reach", &Robot::reach, "upper bound on the distance from the base to the body [cm]")
            .def("__len__", &Robot::size, "the number of sections")
            .def("__repr__", [](const Robot &r)
                 { return "Robot('" + r.name() + "', " + std::to_string(r.size()) + " sections)"; });

        m.def("fk", &fk, py::arg("robot"), py::arg("skp"),
              (std::string("Forward kinematics: each section's arc end-point in the world [cm].\n\n") + skpShape +
               ".\nReturns xyz of the same shape. ValueError on a wrong shape, input that is not real numbers, a "
               "non-finite value, s <= 0, kappa < 0 or an end-point that overflows, naming the configuration and "
               "section.")
                  .c_str());
        m.def("ik", &ik, py::arg("robot"), py::arg("xyz"),
              "Closed-form inverse kinematics of world end-points xyz (N, n, 3) or (n, 3) [cm].\n\n"
              "Returns skp of the same shape. ValueError naming the configuration and section where no unique "
              "solution exists (end-point at the section's base or on its -z axis).");
        m.def("actuator_lengths", &actuatorLengths, py::arg("robot"), py::arg("skp"),
              (std::string("The three actuator lengths of every section [cm].\n\n") + skpShape +
               ".\nReturns (N, n, 3) or (n, 3).")
                  .c_str());
        m.def("kappa_max", &kappaMax, py::arg("robot"), py::arg("skp"),
              (std::string("Every section's largest curvature within the Jones limits at its s and phi [1/cm].\n\n") +
               skpShape + ".\nReturns (N, n) or (n,).")
                  .c_str());
        m.def("within_limits", &withinLimits, py::arg("robot"), py::arg("skp"),
              (std::string("Whether every section is within its Jones limits.\n\n") + skpShape +
               ".\nReturns a bool array (N,), or a bool for one configuration.")
                  .c_str());
    }
} // namespace crplan::python
