// Generated problem sets (docs/problems.md): crplan.problems' compiled half, the generator and the
// manifest reader as `crplan problems generate` and `crplan problems list` use them.
#include "Bindings.hpp"
#include "FilePath.hpp"

#include "crplan/problems/ProblemGenerator.hpp"

#include <pybind11/stl.h>

namespace crplan::python
{
    namespace
    {
        py::dict manifestDict(const ProblemManifest &m)
        {
            py::list problems;
            for (std::size_t i = 0; i < m.problems.size(); ++i)
            {
                const ProblemRecord &p = m.problems[i];
                problems.append(py::dict(py::arg("name") = p.name, py::arg("scene") = m.scenePath(i),
                                         py::arg("seed") = p.seed, py::arg("feasible") = p.feasibility.feasible,
                                         py::arg("planner") = p.feasibility.planner,
                                         py::arg("iterations") = p.feasibility.iterations,
                                         py::arg("time") = p.feasibility.seconds));
            }
            return py::dict(py::arg("family") = m.family, py::arg("robot") = m.robot, py::arg("seed") = m.seed,
                            py::arg("parameters") = m.parameters, py::arg("directory") = m.directory,
                            py::arg("problems") = problems);
        }
    } // namespace

    void bindProblems(py::module_ &m)
    {
        m.def(
            "_generate_problems",
            [](const std::string &family, const FilePath &out, const std::string &robot, unsigned count,
               std::uint32_t seed, const std::map<std::string, std::string> &parameters, bool feasibility)
            {
                GenerationRequest request;
                request.family = family;
                request.robot = robot;
                request.count = count;
                request.seed = seed;
                request.parameters = parameters;
                request.feasibility.enabled = feasibility;
                ProblemManifest manifest;
                {
                    const py::gil_scoped_release unlocked;
                    manifest = generateProblemSet(request, out.value);
                }
                return manifestDict(manifest);
            },
            py::arg("family"), py::arg("out"), py::arg("robot"), py::arg("count"), py::arg("seed"),
            py::arg("parameters"), py::arg("feasibility"));
        m.def(
            "_load_problems", [](const FilePath &path) { return manifestDict(loadProblemManifest(path.value)); },
            py::arg("path"));
    }
} // namespace crplan::python
