"""The thesis sweep through the bindings: the same runs as `crplan thesis-sweep`."""
import csv
import math
import os
import subprocess

import pytest

import crplan


def test_thesis_weights():
    weights = crplan.thesis_weights()
    assert weights.shape == (64, 3)
    assert weights[0] == pytest.approx([math.cos(math.pi / 16), 0.0, math.sin(math.pi / 16)])
    assert weights[63] == pytest.approx([0.0, 0.0, 1.0])
    assert (abs((weights ** 2).sum(axis=1) - 1) < 1e-12).all()  # on the unit sphere


def test_sweep_matches_the_command_line(tmp_path):
    exe = os.environ.get("CRPLAN_EXE")
    if not exe:
        pytest.skip("CRPLAN_EXE (the crplan command) not set")
    subprocess.run([exe, "thesis-sweep", "--experiment", "planar", "--weights", "5,0,17", "--out", str(tmp_path)],
                   check=True, capture_output=True)
    with open(tmp_path / "runs.csv") as table:
        theirs = list(csv.DictReader(table))
    ours = crplan.thesis_sweep("planar", weights=[5, 0, 17], threads=2)
    assert [run["index"] for run in ours] == [0, 5, 17] == [int(row["index"]) for row in theirs]
    for mine, row in zip(ours, theirs):
        assert set(row) <= set(mine)  # runs.csv's columns, by the same names (time_s)
        assert mine["time_s"] > 0
        assert mine["states_leg1"] == int(row["states_leg1"]) and mine["states_leg2"] == int(row["states_leg2"])
        assert mine["valid"] == (row["valid"] == "1")
        for key in ("alpha", "beta", "lambda", "goal_distance", "eta1", "eta2", "eta3", "eta4", "eta5", "eta6",
                    "min_clearance"):
            assert mine[key] == pytest.approx(float(row[key]), rel=1e-10, abs=1e-12), key


def test_safety_margin_ends_the_grazing():
    # Planar weight 3 slides along the pipe without a margin (benchmarks/thesis/RESULTS.md), within a
    # chord's sagitta of it: the conservative body keeps that much (docs/kinematics.md §3).
    (free,) = crplan.thesis_sweep("planar", weights=[3], threads=1)
    (careful,) = crplan.thesis_sweep("planar", weights=[3], threads=1, safety_margin=0.5)
    assert free["min_clearance"] < 0.01
    assert not careful["grazing"] and careful["min_clearance"] > 0.5
    with pytest.raises(ValueError, match="safety margin"):
        crplan.thesis_sweep(weights=[0], safety_margin=-1.0)


def test_sweep_settings_are_checked():
    with pytest.raises(ValueError, match="64"):
        crplan.thesis_sweep(weights=[64])
    with pytest.raises(ValueError):
        crplan.thesis_sweep(experiment="lunar")
    with pytest.raises(ValueError):
        crplan.thesis_sweep(step=0.0, weights=[0])
