#!/usr/bin/python3
"""Re-reads a trajectory CSV of `crplan trajectory` or `crplan teleop --out` and prints how many of
its samples fail the scene's checks as re-read: outside the Jones limits, or within the safety
margin of an obstacle (docs/motion-model.md §6). Usage: recheck-trajectory.py CRPLAN SCENE TRAJ.csv,
where CRPLAN is the crplan executable of a build whose Python module sits in <build>/python."""
import csv
import os
import sys

build = os.path.dirname(os.path.abspath(sys.argv[1]))
sys.path.insert(0, os.path.join(build, "python"))
import crplan  # noqa: E402
import numpy  # noqa: E402

scene = crplan.Scene.load(sys.argv[2])
sections = len(scene.robot)
with open(sys.argv[3], newline="") as f:
    rows = list(csv.DictReader(f))
skp = numpy.array([[[float(row[f"{key}{i + 1}"]) for key in ("s", "kappa", "phi")] for i in range(sections)]
                   for row in rows])
within = numpy.atleast_1d(crplan.within_limits(scene.robot, skp))
contact = numpy.atleast_1d(scene.in_collision(skp))
print(int(numpy.count_nonzero(~within | contact)))
