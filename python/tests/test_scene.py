"""Scenes: loading, their configurations, check() and batch clearance against `crplan check`."""
import numpy as np
import pytest

import crplan
from conftest import ENVIRONMENTS, PIPE, rows, run_cli


def test_scene_contents(pipe, robot):
    assert pipe.motion_mode == "spatial"
    assert len(pipe.robot) == len(robot)
    assert pipe.goal_tolerance == 15.0
    assert pipe.safety_margin == 0.0
    assert [o["type"] for o in pipe.obstacles] == ["cylinder"]
    assert pipe.obstacles[0]["name"] == "pipe"
    assert "bounds_min" not in pipe.obstacles[0]  # an infinite cylinder has no bounds
    np.testing.assert_allclose(pipe.start_xyz, [[0, 0, 30], [0, 0, 66], [0, 0, 107]], atol=1e-9)
    np.testing.assert_allclose(crplan.fk(pipe.robot, pipe.goal), pipe.goal_xyz, atol=1e-9)
    assert pipe.waypoints.shape == (1, 3, 3)
    np.testing.assert_allclose(crplan.fk(pipe.robot, pipe.waypoints), pipe.waypoints_xyz, atol=1e-9)
    low, high = pipe.bounds
    assert (low < high).all()


@pytest.mark.parametrize("which", ["start", "goal"])
def test_check_matches_the_command_line(pipe, which):
    skp = getattr(pipe, which)
    cli = run_cli("check", str(PIPE), "--skp", rows(skp))
    ours = pipe.check(skp)
    for key in ("valid", "within_limits", "collision", "safety_margin"):
        assert ours[key] == cli[key]
    assert ours["clearance"] == pytest.approx(cli["clearance"], abs=1e-9)
    for mine, theirs in zip(ours["sections"], cli["sections"]):
        assert mine["within_limits"] == theirs["within_limits"]
        assert mine["kappa_max"] == pytest.approx(theirs["kappa_max"], abs=1e-15)


def test_batch_clearance_and_collision(pipe):
    # From the start towards the pipe: bending section 3 towards -y brings the tip onto it.
    skp = np.stack([pipe.start] * 40)
    skp[:, 2, 1] = np.linspace(0.0, 0.08, 40)
    skp[:, 2, 2] = -np.pi / 2
    clearance = pipe.clearance(skp)
    collision = pipe.in_collision(skp)
    assert clearance.shape == (40,) and collision.shape == (40,)
    np.testing.assert_array_equal(collision, clearance == 0.0)
    assert not collision[0] and collision.any()
    for i in (0, 20, 39):
        assert clearance[i] == pytest.approx(pipe.check(skp[i])["clearance"], abs=0)
    assert pipe.clearance(skp[5]) == clearance[5]


def test_obstacle_free_scene_has_infinite_clearance(tmp_path, pipe):
    free = tmp_path / "free.yaml"
    free.write_text("robot: %s\nmotion: spatial\nobstacles: []\nstart: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}\n"
                    "goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]], tolerance: 15}\n"
                    % (ENVIRONMENTS / "robots" / "octarm6.yaml"))
    scene = crplan.Scene.load(str(free))
    assert scene.check(scene.start)["clearance"] == float("inf")
    assert scene.waypoints.shape == (0, 3, 3)


def test_safety_margin_turns_close_configurations_into_collisions(tmp_path, pipe):
    # The straight start clears the pipe by 17 cm.
    careful = tmp_path / "careful.yaml"
    careful.write_text(PIPE.read_text().replace("robot: robots/", "robot: %s/robots/" % ENVIRONMENTS) +
                       "safety_margin: 17.1\n")
    scene = crplan.Scene.load(str(careful))
    assert scene.safety_margin == 17.1
    report = scene.check(scene.start)
    assert not report["valid"] and report["collision"] and report["safety_margin"] == 17.1
    assert report["clearance"] == pytest.approx(17.0, abs=1e-9)
    assert scene.in_collision(scene.start) and not pipe.in_collision(pipe.start)


def test_scene_errors_are_value_errors_with_crplan_message(tmp_path, pipe):
    bad = tmp_path / "bad.yaml"
    text = PIPE.read_text().replace("robots/octarm6.yaml", str(ENVIRONMENTS / "robots" / "octarm6.yaml"))
    bad.write_text(text.replace("radius: 8.5", "radius: -8.5"))
    with pytest.raises(ValueError, match=r"bad.yaml.*radius"):
        crplan.Scene.load(str(bad))
    with pytest.raises(ValueError, match="check takes one configuration"):
        pipe.check(np.stack([pipe.start] * 2))
    with pytest.raises(ValueError, match=r"expected shape \(N, 3, 3\)"):
        pipe.clearance(np.zeros((4, 2, 3)))


@pytest.mark.parametrize("path", sorted(ENVIRONMENTS.glob("*.yaml")), ids=lambda p: p.name)
def test_every_bundled_scene_loads_and_checks_as_the_command_line(path):
    scene = crplan.Scene.load(str(path))
    ours = scene.check(scene.start)
    cli = run_cli("check", str(path), "--skp", rows(scene.start))
    assert ours["valid"] and cli["valid"]
    expected = float("inf") if cli["clearance"] is None else cli["clearance"]
    assert ours["clearance"] == pytest.approx(expected, abs=1e-9)
    assert len(scene.obstacles) > 0
