// Path files (as `crplan plan --out` writes them and `render`, `view` and `trajectory` read them),
// through the command line's own reader and writer (src/cli/PathFile.hpp).
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "FilePath.hpp"

#include "crplan/experiment/PathFile.hpp"
#include "crplan/io/OutputFile.hpp"

#include <pybind11/stl.h>

namespace crplan::python
{
    namespace
    {
        py::tuple readPath(const FilePath &file, const Robot &robot)
        {
            PathFileContents contents;
            {
                py::gil_scoped_release release;
                contents = readPathFileContents(robot, file.value, file.value);
            }
            const py::object interpolation =
                contents.interpolation ? py::object(py::str(toString(*contents.interpolation))) : py::none();
            return py::make_tuple(shapesArray(contents.states, robot.size()), interpolation);
        }

        void writePath(const FilePath &file, const Robot &robot, const py::object &states,
                       const std::string &interpolation)
        {
            const ShapeInterpolation model = parseShapeInterpolation(interpolation, "interpolation");
            const ConfigurationArray in(states, robot.size(), "states");
            if (in.single())
                throw InputError("states: a path is a batch (M, " + std::to_string(robot.size()) +
                                 ", 3) of configurations, got one (" + std::to_string(robot.size()) + ", 3)");
            std::vector<Shape> path(in.count());
            Points ends(robot.size());
            forEachShape(in,
                         [&](std::size_t i, const Shape &shape)
                         {
                             finiteEndpoints(in, i, robot, shape, ends.data());
                             path[i] = shape;
                         });
            py::gil_scoped_release release;
            io::writeWholeFile(file.value, pathFileText(robot, path, model));
        }
    } // namespace

    void bindPathFiles(py::module_ &m)
    {
        m.def("read_path", &readPath, py::arg("file"), py::arg("robot"),
              "Reads a path file (as `crplan plan --out` writes it) for `robot`: (states, interpolation), the "
              "states (M, n, 3) s kappa phi and the motion model their motions were certified in (\"actuator\" or "
              "\"bending\", None when the file names none). ValueError naming the file and entry "
              "(states[i].skp[j]) on any problem: not JSON, another section count, s <= 0, kappa < 0, a "
              "non-finite value, or xyz that are not where forward kinematics puts skp on this robot.");
        m.def("write_path", &writePath, py::arg("file"), py::arg("robot"), py::arg("states"),
              py::arg("interpolation") = "actuator",
              "Writes states (M, n, 3) s kappa phi (array-like, e.g. PlanResult.path) as the path file "
              "`crplan plan --out` writes (their end-points included, every number exactly; whole or not at "
              "all), their motions certified in `interpolation` (e.g. PlanResult.interpolation). ValueError "
              "on states read_path would refuse, or an unwritable file.");
    }
} // namespace crplan::python
