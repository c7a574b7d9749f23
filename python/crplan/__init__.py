"""crplan: motion planning of multi-section continuum manipulators.

Configurations have one row of three numbers per section: ``skp`` (arc length s [cm], curvature
kappa [1/cm], bending-plane angle phi [rad]) or ``xyz`` (the section's arc end-point in the world
[cm]); a batch of N configurations has shape (N, n, 3), one configuration (n, 3). They are taken as
NumPy functions take arrays: any array-like of real numbers (lists, integer arrays, strided or
Fortran-order views), converted once; results are float64 (or bool) arrays. Every function of
configurations returns, per configuration, what it returns for a batch without the leading N: for
one configuration (n, 3) a function with one number per configuration (within_limits,
Scene.clearance, Scene.in_collision, potentials' terms) returns a Python bool or float, for a batch
an array (N,). Files are str or os.PathLike. Batch calls release the GIL. Bad input raises
ValueError with crplan's message; other failures RuntimeError.
"""
from ._crplan import (Leg, PlanResult, Robot, Scene, Section, actuator_lengths, fk, ik, kappa_max, perf_plan,
                      plan, planners, potentials, read_path, render, thesis_sweep, thesis_weights, within_limits,
                      write_path)
from ._benchmark import benchmark
from ._scene_builder import SceneBuilder
from ._status import PlannerStatus
from ._view import view
from . import _problems as problems  # crplan.problems.generate, crplan.problems.load (docs/problems.md)

__all__ = ["Leg", "PlanResult", "PlannerStatus", "Robot", "Scene", "SceneBuilder", "Section", "actuator_lengths",
           "benchmark", "fk", "ik", "kappa_max", "perf_plan", "plan", "planners", "potentials", "read_path", "render",
           "thesis_sweep", "thesis_weights", "view", "within_limits", "write_path"]
