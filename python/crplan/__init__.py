"""crplan: motion planning of multi-section continuum manipulators.

Configurations are NumPy float64 arrays with one row of three numbers per section: ``skp``
(arc length s [cm], curvature kappa [1/cm], bending-plane angle phi [rad]) or ``xyz`` (the
section's arc end-point in the world [cm]); a batch of N configurations has shape (N, n, 3),
one configuration (n, 3). Batch calls release the GIL. Bad input raises ValueError with crplan's
message; other failures RuntimeError.
"""
from ._crplan import (Leg, PlanResult, Robot, Scene, Section, actuator_lengths, fk, ik, kappa_max, plan,
                      planners, potentials, render, thesis_sweep, thesis_weights, within_limits)
from ._benchmark import benchmark
from ._scene_builder import SceneBuilder
from ._view import view

__all__ = ["Leg", "PlanResult", "Robot", "Scene", "SceneBuilder", "Section", "actuator_lengths", "benchmark", "fk",
           "ik", "kappa_max", "plan", "planners", "potentials", "render", "thesis_sweep", "thesis_weights",
           "view", "within_limits"]
