#!/usr/bin/env python3
"""OctArm VI's workspace and a planned path around the pipe, drawn with Matplotlib.

    python3 examples/python_workspace.py workspace.png [--samples N] [--seed S]

Samples configurations within the Jones limits (batch forward kinematics and limit checks), plans the
thesis' pipe scene with RRTConnect and draws both in the scene's y-z plane: the tip positions the
arm can reach, the pipe's cross-section, and the path's section end-points from start to goal.
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import crplan  # noqa: E402

ENVIRONMENTS = pathlib.Path(__file__).resolve().parents[1] / "environments"


def workspace_samples(robot, count, rng):
    """`count` random configurations, bent up to each section's bound; those within the limits."""
    skp = np.empty((count, len(robot), 3))
    for k, section in enumerate(robot.sections):
        skp[:, k, 0] = rng.uniform(section.l_min, section.l_max, count)
        skp[:, k, 1] = rng.uniform(0.0, section.kappa_bound, count)
        skp[:, k, 2] = rng.uniform(-np.pi, np.pi, count)
    return skp[crplan.within_limits(robot, skp)]


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", help="picture file (.png, .pdf, .svg)")
    parser.add_argument("--samples", type=int, default=200000, help="random configurations to try")
    parser.add_argument("--seed", type=int, default=1, help="seed of the samples and of the planner")
    parser.add_argument("--scene", default=str(ENVIRONMENTS / "octarm6_pipe.yaml"))
    args = parser.parse_args(argv)

    scene = crplan.Scene.load(args.scene)
    skp = workspace_samples(scene.robot, args.samples, np.random.default_rng(args.seed))
    tips = crplan.fk(scene.robot, skp)[:, -1]
    result = crplan.plan(scene, "RRTConnect", time=5.0, seed=args.seed)
    print(f"{len(skp)} of {args.samples} samples within the limits; {result.planner}: {result.status}, "
          f"{len(result.path)} states, eta1 {result.measures['eta1']:.1f} cm")

    figure, axes = plt.subplots(figsize=(7, 7))
    axes.scatter(tips[:, 1], tips[:, 2], s=0.2, color="0.75", rasterized=True, label="reachable tip positions")
    for obstacle in scene.obstacles:
        if obstacle["name"] == "pipe":  # along x through (0, -30, 80), radius 8.5 cm
            axes.add_patch(plt.Circle((-30, 80), 8.5, color="tab:brown", alpha=0.8, label="pipe"))
    xyz = result.path_xyz
    for k in range(xyz.shape[1]):
        axes.plot(xyz[:, k, 1], xyz[:, k, 2], lw=1, label=f"section {k + 1} end-point")
    for name, where, marker in (("start", scene.start_xyz, "o"), ("goal", scene.goal_xyz, "*")):
        chain = np.vstack([[0.0, 0.0, 0.0], where])
        axes.plot(chain[:, 1], chain[:, 2], "k" + marker + "-", lw=2, ms=8, label=name)
    axes.set(xlabel="y [cm]", ylabel="z [cm]", aspect="equal",
             title=f"OctArm VI: workspace and a {result.planner} path ({result.status})")
    axes.legend(loc="lower left", fontsize=8)
    figure.savefig(args.out, dpi=120)
    return 0 if result.exact else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
