"""Path files from Python: the command line's own reader and writer, so that each reads the other's files."""
import json
import os
import subprocess

import numpy as np
import pytest

import crplan
from conftest import PIPE


def cli_plan(tmp_path, *args):
    exe = os.environ.get("CRPLAN_EXE")
    if not exe:
        pytest.skip("CRPLAN_EXE (the crplan command) not set")
    out = tmp_path / "cli.json"
    subprocess.run([exe, "plan", str(PIPE), "--planner", "greedy_potential", "--seed", "3", *args, "--out", str(out)],
                   check=True, capture_output=True)
    return out


def test_a_plan_written_from_python_is_the_command_line_file(tmp_path, pipe):
    theirs = cli_plan(tmp_path)
    result = crplan.plan(pipe, "greedy_potential", seed=3)
    ours = tmp_path / "python.json"
    crplan.write_path(ours, pipe.robot, result.path, result.interpolation)
    assert ours.read_bytes() == theirs.read_bytes()


def test_read_path_reads_what_the_file_holds(tmp_path, pipe):
    file = cli_plan(tmp_path, "--interpolation", "bending")
    states, interpolation = crplan.read_path(file, pipe.robot)
    stored = json.loads(file.read_text())
    assert interpolation == stored["interpolation"] == "bending"
    np.testing.assert_array_equal(states, [state["skp"] for state in stored["states"]])
    np.testing.assert_array_equal(crplan.fk(pipe.robot, states), [state["xyz"] for state in stored["states"]])


def test_round_trip_of_any_path(tmp_path, pipe):
    rng = np.random.default_rng(2)
    states = np.stack([pipe.start] * 30)
    states[:, :, 1] = rng.uniform(0, 0.03, (30, 3))
    states[:, :, 2] = rng.uniform(-np.pi, np.pi, (30, 3))
    file = tmp_path / "p.json"
    crplan.write_path(str(file), pipe.robot, states.tolist(), "bending")
    back, interpolation = crplan.read_path(str(file), pipe.robot)
    np.testing.assert_array_equal(back, states)  # every double exactly
    assert interpolation == "bending"
    file.write_text(json.dumps({"states": [{"skp": s.tolist()} for s in states]}))  # no model, no xyz
    back, interpolation = crplan.read_path(file, pipe.robot)
    np.testing.assert_array_equal(back, states)
    assert interpolation is None


def test_bad_path_files_are_value_errors_naming_file_and_entry(tmp_path, pipe):
    file = tmp_path / "p.json"
    crplan.write_path(file, pipe.robot, np.stack([pipe.start, pipe.goal]))
    stored = json.loads(file.read_text())
    stored["states"][1]["skp"][2][0] = -1.0
    file.write_text(json.dumps(stored))
    with pytest.raises(ValueError, match=r"p.json: states\[1\]\.skp\[2\]: need s > 0"):
        crplan.read_path(file, pipe.robot)
    stored["states"][1]["skp"][2][0] = 35.0  # now not where its xyz says
    file.write_text(json.dumps(stored))
    with pytest.raises(ValueError, match=r"states\[1\]\.xyz\[2\]: not where forward kinematics"):
        crplan.read_path(file, pipe.robot)
    file.write_text("{")
    with pytest.raises(ValueError, match="p.json: not valid JSON"):
        crplan.read_path(file, pipe.robot)
    with pytest.raises(ValueError, match="missing.json: cannot read"):
        crplan.read_path(tmp_path / "missing.json", pipe.robot)


def test_write_path_refuses_what_read_path_refuses(tmp_path, pipe):
    file = tmp_path / "p.json"
    with pytest.raises(ValueError, match=r"a path is a batch \(M, 3, 3\)"):
        crplan.write_path(file, pipe.robot, pipe.start)
    with pytest.raises(ValueError, match=r"states\[1\], section 1: s must be > 0"):
        crplan.write_path(file, pipe.robot, np.stack([pipe.start, np.zeros((3, 3))]))
    with pytest.raises(ValueError, match="interpolation"):
        crplan.write_path(file, pipe.robot, pipe.waypoints, "linear")
    with pytest.raises(ValueError, match=r"expected shape \(N, 3, 3\)"):
        crplan.write_path(file, pipe.robot, np.zeros((2, 2, 3)))
    assert not file.exists()
