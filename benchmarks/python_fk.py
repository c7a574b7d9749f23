#!/usr/bin/env python3
"""Batch forward kinematics from Python: thread CPU time per configuration of crplan.fk over 10^6
limit-valid OctArm VI configurations (median of --repeats calls), as JSON, beside what
`crplan perf --kind fk --json` reports for the C++ calls (benchmarks/README.md "Python bindings")."""
import argparse
import json
import pathlib
import statistics
import time

import numpy as np

import crplan

ROBOT = pathlib.Path(__file__).resolve().parents[1] / "environments" / "robots" / "octarm6.yaml"


def valid_configurations(robot, count, rng):
    """`count` configurations within the Jones limits, bent up to each section's bound."""
    chunks, found = [], 0
    while found < count:
        skp = np.empty((count, len(robot), 3))
        for k, section in enumerate(robot.sections):
            skp[:, k, 0] = rng.uniform(section.l_min, section.l_max, count)
            skp[:, k, 1] = rng.uniform(0.0, section.kappa_bound, count)
            skp[:, k, 2] = rng.uniform(-np.pi, np.pi, count)
        skp = skp[crplan.within_limits(robot, skp)]
        chunks.append(skp)
        found += len(skp)
    return np.ascontiguousarray(np.concatenate(chunks)[:count])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--configurations", type=int, default=1000000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    robot = crplan.Robot.load(str(ROBOT))
    skp = valid_configurations(robot, args.configurations, np.random.default_rng(args.seed))
    seconds = []
    for _ in range(args.repeats):
        started = time.thread_time()
        xyz = crplan.fk(robot, skp)
        seconds.append(time.thread_time() - started)
    per_call = statistics.median(seconds) / args.configurations * 1e9
    print(json.dumps({"kind": "python fk", "robot": robot.name, "sections": len(robot),
                      "configurations": args.configurations, "repeats": args.repeats, "clock": "thread CPU time",
                      "median_ns_per_call": per_call, "median_ns_per_section": per_call / len(robot),
                      "checksum": float(xyz.sum())}, indent=2))


if __name__ == "__main__":
    main()
