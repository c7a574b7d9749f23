"""Planning through the bindings: results against the command line, errors, and the GIL released."""
import threading
import time

import numpy as np
import pytest

import crplan
from conftest import ENVIRONMENTS, PIPE, run_cli


def test_planners_list_matches_the_command_line():
    ours = crplan.planners()
    cli = run_cli("planners")["planners"]
    assert [p["name"] for p in ours] == [p["name"] for p in cli]
    for mine, theirs in zip(ours, cli):
        assert mine["kind"] == theirs["kind"]
        assert mine["parameters"].keys() == theirs["parameters"].keys()
        for key, value in mine["parameters"].items():
            # Numbers as numbers (JSON writes OMPL's inf as "inf"); bools are 1 and 0 to OMPL.
            other = theirs["parameters"][key]
            assert (value == other) if isinstance(value, str) else (float(value) == float(other)), key
    rrt = next(p for p in ours if p["name"] == "RRTConnect")
    assert rrt["kind"] == "sampling" and type(rrt["parameters"]["range"]) is float
    greedy = next(p for p in ours if p["name"] == "greedy_potential")["parameters"]
    assert {type(v) for v in greedy.values()} >= {bool, int, float}


def test_plan_pipe_scene(pipe):
    result = crplan.plan(pipe, "RRTConnect", time=5.0, seed=7)
    assert result.status == "exact" and result.exact and result.valid
    n = len(pipe.robot)
    assert result.path.shape[1:] == (n, 3) and result.path.shape[0] >= 2
    np.testing.assert_allclose(result.path[0], pipe.start, atol=1e-9)
    np.testing.assert_allclose(result.path_xyz, crplan.fk(pipe.robot, result.path), atol=1e-12)
    assert crplan.within_limits(pipe.robot, result.path).all()
    assert not pipe.in_collision(result.path).any()
    end_distance = np.linalg.norm(result.path_xyz[-1] - pipe.goal_xyz, axis=1).sum()
    assert end_distance == pytest.approx(result.goal_distance, abs=1e-9)
    assert end_distance <= pipe.goal_tolerance
    assert [leg.target for leg in result.legs] == ["waypoints[0]", "goal"]
    m = result.measures
    steps = np.diff(result.path_xyz, axis=0).reshape(len(result.path) - 1, -1)
    assert m["eta1"] == pytest.approx(np.linalg.norm(steps, axis=1).sum(), rel=1e-12)  # eq. 63
    assert 0 < m["eta6"] <= 1 + 1e-9 and m["eta5"] >= m["eta6"]
    assert result.seed == 7


def test_same_seed_same_path(pipe):
    first = crplan.plan(pipe, "RRTConnect", time=5.0, seed=11, waypoints=False)
    again = crplan.plan(pipe, "RRTConnect", time=5.0, seed=11, waypoints=False)
    np.testing.assert_array_equal(first.path, again.path)


def test_a_reported_seed_repeats_the_plan(pipe):
    # Issue #25: a seed plan() reported (64 bits) was refused ("not in range 0 to 4294967295").
    first = crplan.plan(pipe, "RRTConnect", time=5.0, waypoints=False)
    assert isinstance(first.seed, int) and 0 <= first.seed < 2 ** 64
    again = crplan.plan(pipe, "RRTConnect", time=5.0, waypoints=False, seed=first.seed)
    assert again.seed == first.seed
    np.testing.assert_array_equal(again.path, first.path)
    other = crplan.plan(pipe, "RRTConnect", time=5.0, waypoints=False)
    assert other.seed != first.seed  # each plan its own seed, not the process's first


@pytest.mark.parametrize("seed", [0, 2 ** 32, 2 ** 64 - 1, np.uint64(2 ** 63 + 5), np.int16(9)])
def test_every_64_bit_seed_is_accepted(pipe, seed):
    result = crplan.plan(pipe, "RRTConnect", time=5.0, waypoints=False, seed=seed)
    assert result.seed == int(seed) and result.path.shape[0] >= 2


@pytest.mark.parametrize("seed", [-1, 2 ** 64, 1.5, "7", True])
def test_seeds_outside_64_bits_are_value_errors(pipe, seed):
    with pytest.raises(ValueError, match=r"seed must be a whole number in \[0, 18446744073709551615\]"):
        crplan.plan(pipe, "RRTConnect", time=1.0, seed=seed)


def test_interpolation_picks_the_motion_model(pipe):
    assert crplan.plan(pipe, "greedy_potential", seed=3).interpolation == "actuator"
    bending = crplan.plan(pipe, "greedy_potential", seed=3, interpolation="bending")
    assert bending.interpolation == "bending" and bending.valid
    with pytest.raises(ValueError, match="interpolation"):
        crplan.plan(pipe, "greedy_potential", interpolation="linear")


def test_plan_matches_the_command_line_summary(pipe):
    cli = run_cli("plan", str(PIPE), "--planner", "greedy_potential", "--seed", "3")
    ours = crplan.plan(pipe, "greedy_potential", seed=3)
    assert ours.status == cli["status"]
    assert ours.path.shape[0] == cli["states"]
    assert ours.goal_distance == pytest.approx(cli["goal_distance"], abs=1e-9)
    assert [leg.states for leg in ours.legs] == [leg["states"] for leg in cli["legs"]]
    assert 0 <= ours.setup_time <= ours.time and 0 <= cli["setup_s"] <= cli["time_s"]


def test_set_up_is_timed_apart_from_the_legs(pipe):
    # The planner's set-up (where the potential planners build their distance fields) comes before
    # the first leg's time limit: the legs' times and the set-up's add up to at most the whole.
    result = crplan.plan(pipe, "greedy_potential", seed=3)
    assert result.setup_time >= 0
    assert result.setup_time + sum(leg.time for leg in result.legs) <= result.time


def test_planner_parameters(pipe):
    result = crplan.plan(pipe, "RRTConnect", params={"range": 2.5}, time=5.0, seed=1, waypoints=False)
    assert result.exact
    with pytest.raises(ValueError, match="no_such_parameter"):
        crplan.plan(pipe, "RRTConnect", params={"no_such_parameter": 1})
    with pytest.raises(ValueError, match="NoSuchPlanner"):
        crplan.plan(pipe, "NoSuchPlanner")
    with pytest.raises(ValueError, match="time must be"):
        crplan.plan(pipe, time=0.0)
    with pytest.raises(ValueError, match="objective"):
        crplan.plan(pipe, objective="shortest")


def longest_pause_while(work):
    """Runs work() in a thread while this thread keeps counting; the longest gap between counts (s)."""
    thread = threading.Thread(target=work)
    thread.start()
    longest, last = 0.0, time.monotonic()
    while thread.is_alive():
        now = time.monotonic()
        longest, last = max(longest, now - last), now
    thread.join()
    return longest


def test_planning_releases_the_gil(pipe):
    # RRTstar keeps optimising for its whole time limit; holding the GIL would stop the counting for it.
    results = []
    started = time.monotonic()
    pause = longest_pause_while(lambda: results.append(crplan.plan(pipe, "RRTstar", time=1.5, seed=5,
                                                                   waypoints=False)))
    assert time.monotonic() - started >= 1.5
    assert pause < 0.5
    assert results[0].path.shape[0] >= 2


def test_batch_calls_release_the_gil(robot):
    skp = np.tile(np.array([[30.0, 0.01, 0.0], [30.0, 0.01, 0.0], [35.0, 0.01, 0.0]]), (1000000, 1, 1))
    started = time.monotonic()
    crplan.fk(robot, skp)
    one_call = time.monotonic() - started
    assert longest_pause_while(lambda: crplan.fk(robot, skp)) < one_call / 2


def test_start_in_contact_is_a_value_error(tmp_path):
    scene_file = tmp_path / "blocked.yaml"
    scene_file.write_text(PIPE.read_text().replace("robots/octarm6.yaml", str(ENVIRONMENTS / "robots" / "octarm6.yaml"))
                          .replace("obstacles:\n", "obstacles:\n  - {name: ball, type: sphere, center: [0, 0, 107], "
                                                   "radius: 3}\n"))
    scene = crplan.Scene.load(str(scene_file))
    assert scene.check(scene.start)["collision"]
    with pytest.raises(ValueError, match="start"):
        crplan.plan(scene, "RRTConnect", time=1.0)


def test_perf_plan_reports_every_run_as_the_command_line(pipe):
    ours = crplan.perf_plan(pipe, "RRTConnect", runs=3, seed=4)
    cli = run_cli("perf", "--kind", "plan", str(ENVIRONMENTS / "octarm6_pipe.yaml"), "--planner", "RRTConnect",
                  "--runs", "3", "--seed", "4")
    # The command line adds what it was asked (kind, scene, seed, waypoints, time limit).
    assert set(ours) <= set(cli) and ours["seed"] == 4
    assert ours["runs"] == 3 and len(ours["per_run"]) == 3 and ours["success_rate"] == 1.0
    assert list(ours["phases"]) == list(cli["phases"])
    for run in ours["per_run"]:
        assert run["status"] == "exact" and run["valid"]
        assert all(ms >= 0 for ms in run["phases_ms"].values())
        assert sum(run["phases_ms"].values()) <= run["total_ms"] * (1 + 1e-12)
        assert run["checks"]["revalidation"]["motion_checks"] == run["states"] - 1
    # Same seed, same plans: the clock changes nothing of what is planned.
    again = crplan.perf_plan(pipe, "RRTConnect", runs=3, seed=4)
    assert [r["states"] for r in again["per_run"]] == [r["states"] for r in ours["per_run"]]


@pytest.mark.parametrize("arguments, message", [({"runs": 0}, "runs"), ({"planner": "RRTWarp"}, "RRTWarp"),
                                                 ({"time": 0.0}, "time")])
def test_perf_plan_bad_input_is_a_value_error(pipe, arguments, message):
    with pytest.raises(ValueError, match=message):
        crplan.perf_plan(pipe, **arguments)
