"""SceneBuilder: a scene assembled in code, then validated exactly as a scene file is."""
import json
import math
import os

from ._crplan import Scene


def _yaml(value):
    """`value` as a YAML flow scalar, sequence or mapping (NumPy arrays as lists; inf and NaN as
    YAML's .inf and .nan, which JSON cannot write)."""
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, os.PathLike):
        value = os.fspath(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        number = float(value)
        if math.isnan(number):
            return ".nan"
        if math.isinf(number):
            return ".inf" if number > 0 else "-.inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)  # a double-quoted JSON string is a YAML string
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(str(k))}: {_yaml(v)}" for k, v in value.items()) + "}"
    return "[" + ", ".join(_yaml(v) for v in value) + "]"


class SceneBuilder:
    """A scene built step by step (environments/README.md's keys): robot, base, motion, obstacles,
    start, waypoints, goal and safety margin. Every method but build() returns the builder.

    build() validates everything as Scene.load does for a file (ValueError naming `name`, the key
    and the value). Relative robot, mesh and map files resolve against `base_dir` (default: the
    bundled environments/ directory)."""

    def __init__(self, robot="robots/octarm6.yaml", motion="spatial", name="<scene built in code>", base_dir=None):
        self._scene = {"robot": robot, "motion": motion, "obstacles": []}
        self._name = name
        self._base_dir = base_dir

    def _obstacle(self, kind, name, **fields):
        entry = {"type": kind, **{k: v for k, v in fields.items() if v is not None}}
        if name is not None:
            entry["name"] = name
        self._scene["obstacles"].append(entry)
        return self

    @staticmethod
    def _configuration(xyz, skp):
        if (xyz is None) == (skp is None):
            raise ValueError("give exactly one of xyz (end-points) and skp (shapes), one row per section")
        return {"xyz": xyz} if xyz is not None else {"skp": skp}

    def base(self, position=(0, 0, 0), rpy=(0, 0, 0)):
        """The robot's base pose: position [cm] and roll, pitch, yaw [rad]."""
        self._scene["base"] = {"position": position, "rpy": rpy}
        return self

    def add_cylinder(self, center, axis, radius, length=math.inf, name=None):
        """A solid cylinder about `axis` through `center`; infinite unless `length` is given."""
        return self._obstacle("cylinder", name, center=center, axis=axis, radius=radius, length=length)

    def add_box(self, center, size, rpy=None, name=None):
        """A box of `size` (edge lengths) centred at `center`, turned by `rpy`."""
        return self._obstacle("box", name, center=center, size=size, rpy=rpy)

    def add_sphere(self, center, radius, name=None):
        """A solid sphere."""
        return self._obstacle("sphere", name, center=center, radius=radius)

    def add_capsule(self, a, b, radius, name=None):
        """The points within `radius` of segment [a, b]."""
        return self._obstacle("capsule", name, a=a, b=b, radius=radius)

    def add_mesh(self, file, position=None, rpy=None, scale=None, name=None, solid=None):
        """A mesh file (STL, ...): a file point q is at pose · (scale · q) in the world. `solid`: True,
        False or "auto" (the default: a closed mesh is a solid, an open one a surface;
        environments/README.md "Meshes")."""
        return self._obstacle("mesh", name, file=file, position=position, rpy=rpy, scale=scale, solid=solid)

    def add_octomap(self, file, position=None, rpy=None, scale=None, name=None):
        """An octomap (.bt or .ot), placed as a mesh is."""
        return self._obstacle("octomap", name, file=file, position=position, rpy=rpy, scale=scale)

    def start(self, xyz=None, skp=None):
        """The start: section end-points xyz or shapes skp, one row per section."""
        self._scene["start"] = self._configuration(xyz, skp)
        return self

    def waypoint(self, xyz=None, skp=None):
        """One more waypoint, after those given before."""
        self._scene.setdefault("waypoints", []).append(self._configuration(xyz, skp))
        return self

    def goal(self, xyz=None, skp=None, tolerance=None):
        """The goal, and the largest sum of end-point distances [cm] that counts as reaching it."""
        self._scene["goal"] = self._configuration(xyz, skp)
        if tolerance is not None:
            self._scene["goal"]["tolerance"] = tolerance
        return self

    def safety_margin(self, cm):
        """The clearance [cm] a valid configuration must exceed (default 0)."""
        self._scene["safety_margin"] = cm
        return self

    def description(self):
        """The scene as environments/README.md's YAML (flow style)."""
        return _yaml(self._scene)

    def build(self):
        """The validated Scene (ValueError on any problem, as for a file)."""
        return Scene.parse(self.description(), self._name, self._base_dir)
