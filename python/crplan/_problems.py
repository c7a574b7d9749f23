"""crplan.problems: generated benchmark problem sets (docs/problems.md)."""
from ._crplan import Scene, _generate_problems, _load_problems


def generate(family, out, robot="octarm6", count=10, seed=1, params=None, feasibility=True):
    """Generates `count` problems of `family` (pipes, shelf, clutter, opening, scan) for `robot`
    (a bundled robot's name: octarm6, two_section, four_section, or a robot file) into the folder
    `out`, as `crplan problems generate` does: scene files with certified start and goal,
    deterministic from family, params, robot and seed, each tried by RRTConnect unless
    feasibility=False, and out/manifest.yaml. params: {name: number} overriding the family's
    defaults. Returns the problems' Scenes, in order. ValueError naming the bad input."""
    given = {str(k): repr(float(v)) if not isinstance(v, str) else v for k, v in (params or {}).items()}
    manifest = _generate_problems(family, out, robot, count, seed, given, feasibility)
    return [Scene.load(p["scene"]) for p in manifest["problems"]]


def load(path):
    """A problem set's manifest (its folder or manifest.yaml) as a dict: family, robot, seed,
    parameters, directory and problems, each with name, scene (absolute path), seed, feasible,
    planner, iterations and time (s)."""
    return _load_problems(path)
