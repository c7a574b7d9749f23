"""crplan.problems: a generated set's Scenes load and are certified; the same call gives the same
files; the benchmark binding takes a problem set and reports each run's problem and family."""
import pathlib

import pytest

import crplan


def test_generate_returns_certified_scenes_and_is_deterministic(tmp_path):
    scenes = crplan.problems.generate("opening", tmp_path / "a", count=2, seed=5, feasibility=False)
    again = crplan.problems.generate("opening", tmp_path / "b", count=2, seed=5, feasibility=False)
    assert len(scenes) == 2
    for name in ("opening_000.yaml", "opening_001.yaml", "manifest.yaml"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    manifest = crplan.problems.load(tmp_path / "a")
    assert manifest["family"] == "opening"
    assert [p["name"] for p in manifest["problems"]] == ["opening_000", "opening_001"]
    for scene in scenes + again:
        assert scene.check(scene.start)["valid"] and scene.check(scene.goal)["valid"]


def test_bad_parameters_raise_value_error(tmp_path):
    with pytest.raises(ValueError, match="family pipes has no such parameter"):
        crplan.problems.generate("pipes", tmp_path / "x", params={"holes": 2})


def test_benchmark_over_a_problem_set(tmp_path):
    crplan.problems.generate("pipes", tmp_path / "set", count=2, params={"pipes_max": 1}, feasibility=False)
    config = tmp_path / "b.yaml"
    config.write_text("name: b\nproblems: set\nruns: 1\ntime_limit: 0.5\nplanners: [{planner: RRTConnect}]\n")
    result = crplan.benchmark(config, tmp_path / "out")
    assert sorted(r["problem"] for r in result["runs"]) == ["pipes_000", "pipes_001"]
    assert {r["family"] for r in result["runs"]} == {"pipes"}
