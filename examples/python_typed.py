#!/usr/bin/env python3
"""Every function of the crplan Python module once, with type annotations that `mypy --strict`
checks against the module's stub (python/crplan/__init__.pyi): a tour of the API, small enough to
run in seconds.

    PYTHONPATH=build/release/python python3 examples/python_typed.py out/typed
"""
import pathlib
import sys
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

import crplan

ENVIRONMENTS = pathlib.Path(__file__).resolve().parents[1] / "environments"


def kinematics(robot: crplan.Robot) -> None:
    sections: List[crplan.Section] = robot.sections
    straight = [[s.mid_length, 0, 0] for s in sections]  # a list of ints and floats converts
    xyz: npt.NDArray[np.float64] = crplan.fk(robot, straight)
    back = crplan.ik(robot, xyz)
    lengths = crplan.actuator_lengths(robot, back)
    bound = crplan.kappa_max(robot, np.asfortranarray(back))
    one = crplan.within_limits(robot, back)  # one configuration: a bool
    batch = crplan.within_limits(robot, np.stack([back, back]))  # a batch: an array (2,)
    print(f"{robot.name}: tip at {xyz[-1].round(3)}, actuators {lengths[0].round(2)}, "
          f"kappa_max {bound.round(4)}, within the limits: {one} {np.all(batch)}")
    copy = crplan.Robot("copy", [crplan.Section(s.l_min, s.l_max, s.d, s.dead_length, s.radius) for s in sections])
    assert len(copy) == len(robot)


def scene_and_plan(out: pathlib.Path) -> Tuple[crplan.Scene, crplan.PlanResult]:
    scene = crplan.Scene.load(ENVIRONMENTS / "octarm6_pipe.yaml")
    report: Dict[str, Any] = scene.check(scene.start)
    clearance = scene.clearance(scene.waypoints)
    print(f"start valid: {report['valid']}, waypoint clearance {np.round(clearance, 2)} cm, "
          f"start in contact: {scene.in_collision(scene.start)}")
    names = [p["name"] for p in crplan.planners()]
    result = crplan.plan(scene, "greedy_potential" if "greedy_potential" in names else names[0], seed=3)
    again = crplan.plan(scene, result.planner, seed=result.seed, interpolation=result.interpolation)
    legs: List[crplan.Leg] = result.legs
    print(f"{result.planner}: {result.status}, {len(result.path)} states over {[leg.target for leg in legs]}, "
          f"repeated: {np.array_equal(again.path, result.path)}, measures {result.measures}")
    profile: Dict[str, Any] = crplan.perf_plan(scene, "RRTConnect", runs=2, seed=1)
    print(f"RRTConnect start to goal: median {profile['median_ms']:.2f} ms over {profile['runs']} runs, "
          f"success {profile['success_rate']}")
    file = out / "pipe.json"
    crplan.write_path(file, scene.robot, result.path, result.interpolation)
    states, interpolation = crplan.read_path(file, scene.robot)
    assert interpolation == result.interpolation and np.array_equal(states, result.path)
    return scene, result


def pictures(scene: crplan.Scene, result: crplan.PlanResult, out: pathlib.Path) -> None:
    crplan.render(scene, out / "pipe.png", path=result.path, view="iso", frames=5, width=400, height=300)
    crplan.view(scene, out / "pipe.html", paths={result.planner: result.path})
    terms = crplan.potentials(scene, result.path_xyz)
    print(f"potential along the path: {np.round(terms['total'], 3)}")


def built_scene() -> crplan.Scene:
    builder = (crplan.SceneBuilder("robots/octarm6.yaml", name="shelf")
               .add_box([0, -62, 72], [70, 45, 3], rpy=[0.12, 0, 0.1])
               .start(xyz=[[0, 0, 30], [0, 0, 66], [0, 0, 107]])
               .goal(skp=[[30, 0, 0], [30, 0, 0], [35, 0, 0]]))
    return crplan.Scene.parse(builder.description(), "shelf")


def experiments(out: pathlib.Path) -> None:
    weights = crplan.thesis_weights()
    runs = crplan.thesis_sweep("planar", weights=[0], threads=1)
    print(f"weights {weights.shape}, reference run valid: {runs[0]['valid']}, {runs[0]['time_s']:.2f} s")
    config = out / "tiny.yaml"
    config.write_text(f"name: tiny\nscene: {ENVIRONMENTS / 'octarm6_pipe_planar.yaml'}\nleg: goal\nruns: 1\n"
                      "time_limit: 0.5\nmemory_limit: 2048\nseed: 3\nplanners:\n  - {planner: RRTConnect}\n")
    done: List[int] = []
    bench = crplan.benchmark(config, out / "bench", progress=lambda p: done.append(p["done"]))
    status: Optional[crplan.PlannerStatus] = bench["runs"][0]["status"]
    print(f"benchmark {bench['name']}: {len(done)} run, status {status!r}, log {bench['log']}")


def main(out: pathlib.Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    kinematics(crplan.Robot.load(ENVIRONMENTS / "robots" / "octarm6.yaml"))
    scene, result = scene_and_plan(out)
    pictures(scene, result, out)
    print(f"built: {built_scene().obstacles[0]['type']}")
    experiments(out)


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/typed"))
