#pragma once
// The parts of the crplan Python module, one per concept, each adding its names to the module.
#include <pybind11/pybind11.h>

namespace crplan::python
{
    namespace py = pybind11;

    void bindErrors(py::module_ &module);     ///< InputError → ValueError, the rest → RuntimeError
    void bindKinematics(py::module_ &module); ///< Robot, Section, fk, ik, actuator lengths, limits
    void bindScene(py::module_ &module);      ///< Scene: loading, check, batch clearance
    void bindPlanning(py::module_ &module);   ///< plan, PlanResult, planners
    void bindPotentials(py::module_ &module); ///< potentials (the field's terms at configurations)
    void bindSweep(py::module_ &module);      ///< thesis_weights, thesis_sweep
    void bindBenchmark(py::module_ &module);  ///< _benchmark (crplan.benchmark's compiled half)
    void bindRender(py::module_ &module);     ///< render (pictures of a scene and a path)
    void bindView(py::module_ &module);       ///< _view_page (crplan.view's compiled half)
    void bindFiles(py::module_ &module);      ///< _write_file (files written whole or not at all)
    void bindPathFiles(py::module_ &module);  ///< read_path, write_path (crplan plan --out's files)
    void bindProblems(py::module_ &module);   ///< _generate_problems, _load_problems (crplan.problems' compiled half)
} // namespace crplan::python
