"""benchmark(): the runs of a benchmark file, as `crplan benchmark` makes them."""
import glob
import os
import re
import shutil
import sqlite3

import pytest

import crplan
from conftest import ENVIRONMENTS


def config(tmp_path, planners=("RRTConnect", "greedy_potential"), runs=2):
    path = tmp_path / "small.yaml"
    lines = [f"name: small", f"scene: {ENVIRONMENTS / 'octarm6_pipe_planar.yaml'}", "leg: goal", f"runs: {runs}",
             "time_limit: 0.5", "memory_limit: 2048", "seed: 3", "planners:"]
    lines += [f"  - {{planner: {p}}}" for p in planners]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def test_runs_are_rows_with_typed_properties_and_the_log_is_written(tmp_path):
    seen = []
    result = crplan.benchmark(config(tmp_path), str(tmp_path), progress=seen.append)
    assert result["name"] == "small"
    assert [(r["planner"], r["run"]) for r in result["runs"]] == [
        ("RRTConnect", 0), ("RRTConnect", 1), ("greedy_potential", 0), ("greedy_potential", 1)]
    for run in result["runs"]:
        assert isinstance(run["time"], float) and 0 < run["time"] < 5
        assert isinstance(run["solved"], bool) and isinstance(run["collision checks"], int)
    rrt = result["runs"][0]
    assert rrt["solved"] and rrt["eta1"] > 0  # RRTConnect solves the planar pipe start -> goal
    assert rrt["status"] is crplan.PlannerStatus.EXACT_SOLUTION and rrt["status"] == 6
    assert all(isinstance(run["status"], crplan.PlannerStatus) for run in result["runs"])
    assert [s["done"] for s in seen] == [1, 2, 3, 4] and all(s["total"] == 4 for s in seen)
    log = (tmp_path / "small.log").read_text()
    assert log.startswith("OMPL version") and "RRTConnect" in log
    assert (tmp_path / "small.journal").exists()
    # The command's outputs: the chart as a PNG and PDF, the report page, the database when
    # ompl_benchmark_statistics is there.
    names = [os.path.basename(f) for f in result["files"]]
    assert names[0] == "small.log" and {"small.png", "small.pdf", "small.html"} <= set(names)
    assert (tmp_path / "small.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "small.pdf").read_bytes()[:5] == b"%PDF-"
    assert "RRTConnect" in (tmp_path / "small.html").read_text()
    if shutil.which("ompl_benchmark_statistics"):
        runs = sqlite3.connect(str(tmp_path / "small.db")).execute("SELECT COUNT(*) FROM runs").fetchone()[0]
        assert runs == 4
    assert not list(tmp_path.glob(".*.crplan-*"))  # no temporary left


def test_resume_runs_nothing_twice_and_shards_split_the_runs(tmp_path):
    path = config(tmp_path, planners=("RRTConnect",), runs=3)
    first = crplan.benchmark(path, str(tmp_path))
    seen = []
    again = crplan.benchmark(path, str(tmp_path), resume=True, progress=seen.append)
    assert seen == [] and again["runs"] == first["runs"]  # every run was in the journal
    shard = crplan.benchmark(path, str(tmp_path / "shards"), shard="2/2")
    assert [r["run"] for r in shard["runs"]] == [0]  # the 3 runs split 2 + 1, indexed within the shard's log
    assert shard["journal"].endswith("small.shard2-of-2.journal")


def test_planner_statuses_are_the_installed_ompls():
    # The header's enumerators in order from 0, as OMPL writes them into benchmark logs (CRASH is 7).
    headers = glob.glob("/usr/include/ompl-*/ompl/base/PlannerStatus.h")
    if not headers:
        pytest.skip("OMPL's headers not found")
    body = re.search(r"enum StatusType\s*\{(.*?)\};", open(headers[0]).read(), re.S).group(1)
    body = re.sub(r"//[^\n]*|/\*.*?\*/", "", body, flags=re.S)
    names = [entry.split("=")[0].strip() for entry in body.split(",") if entry.strip()]
    assert names[-1] == "TYPE_COUNT"
    assert {s.name: s.value for s in crplan.PlannerStatus} == {name: i for i, name in enumerate(names[:-1])}
    assert crplan.PlannerStatus.CRASH == 7 and crplan.PlannerStatus.EXACT_SOLUTION == 6


def test_bad_configs_raise_value_errors_naming_them(tmp_path):
    with pytest.raises(ValueError, match="frobnicate"):
        crplan.benchmark(config(tmp_path, planners=("frobnicate",)), str(tmp_path))
    with pytest.raises(ValueError, match="shard"):
        crplan.benchmark(config(tmp_path), str(tmp_path), shard="3/2")
    with pytest.raises(ValueError):
        crplan.benchmark(str(tmp_path / "missing.yaml"), str(tmp_path))
