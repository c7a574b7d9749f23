// The compiled part of the `crplan` Python package (python/crplan/__init__.py re-exports it).
#include "Bindings.hpp"

#include <ompl/util/Console.h>

PYBIND11_MODULE(_crplan, module)
{
    module.doc() = "crplan: motion planning of multi-section continuum manipulators (kinematics, scenes, planning, potentials, the thesis sweep, pictures)";
    // As the command line does: OMPL's progress messages are not for library users.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    crplan::python::bindErrors(module);
    crplan::python::bindKinematics(module);
    crplan::python::bindScene(module);
    crplan::python::bindPlanning(module);
    crplan::python::bindPotentials(module);
    crplan::python::bindSweep(module);
    crplan::python::bindBenchmark(module);
    crplan::python::bindRender(module);
    crplan::python::bindView(module);
    crplan::python::bindFiles(module);
    crplan::python::bindPathFiles(module);
    crplan::python::bindProblems(module);
}
