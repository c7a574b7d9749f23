"""Robot loading, batch forward/inverse kinematics and the Jones limits, against the crplan command."""
import math

import numpy as np
import pytest

import crplan
from conftest import ROBOT, rows, run_cli

STRAIGHT = np.array([[30.0, 0.0, 0.0], [30.0, 0.0, 0.0], [35.0, 0.0, 0.0]])


def random_shapes(robot, count, seed=1):
    """`count` configurations within each section's length range, bent up to its kappa bound."""
    rng = np.random.default_rng(seed)
    out = np.empty((count, len(robot), 3))
    for k, section in enumerate(robot.sections):
        out[:, k, 0] = rng.uniform(section.l_min, section.l_max, count)
        out[:, k, 1] = rng.uniform(0.0, section.kappa_bound, count)
        out[:, k, 2] = rng.uniform(-math.pi, math.pi, count)
    return out


def test_robot_parameters(robot):
    assert robot.name
    assert len(robot) == 3
    assert len(robot.sections) == 3
    for section in robot.sections:
        assert 0 < section.l_min < section.l_max
        assert section.mid_length == pytest.approx((section.l_min + section.l_max) / 2)
        # The closed form of docs/jones-limits.md: 2 (l_max - l_min) / (d (2 l_min + l_max)).
        assert section.kappa_bound == pytest.approx(
            2 * (section.l_max - section.l_min) / (section.d * (2 * section.l_min + section.l_max)))
    assert robot.reach >= sum(s.l_max + s.dead_length for s in robot.sections) - 1e-9


def test_robot_in_code_matches_its_file(robot):
    copy = crplan.Robot("copy", [crplan.Section(s.l_min, s.l_max, s.d, s.dead_length, s.radius)
                                 for s in robot.sections])
    skp = random_shapes(robot, 20)
    np.testing.assert_array_equal(crplan.fk(copy, skp), crplan.fk(robot, skp))


def test_straight_arm_stacks_arcs_and_dead_lengths(robot):
    xyz = crplan.fk(robot, STRAIGHT)
    assert xyz.shape == (3, 3)
    z = 0.0
    for k, section in enumerate(robot.sections):
        z += STRAIGHT[k, 0]
        assert xyz[k] == pytest.approx([0.0, 0.0, z])
        z += section.dead_length


def test_values_match_the_command_line(robot):
    skp = np.array([[30.0, 0.01, 0.3], [33.0, 0.02, -1.2], [36.0, 0.015, 2.0]])
    cli = run_cli("fk", "--robot", str(ROBOT), "--skp", rows(skp))["sections"]
    xyz = crplan.fk(robot, skp)
    lengths = crplan.actuator_lengths(robot, skp)
    kappa_max = crplan.kappa_max(robot, skp)
    for k, section in enumerate(cli):
        np.testing.assert_allclose(xyz[k], section["endpoint"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(lengths[k], section["actuator_lengths"], rtol=0, atol=1e-12)
        assert kappa_max[k] == pytest.approx(section["kappa_max"], abs=1e-15)
    assert crplan.within_limits(robot, skp) == all(s["within_limits"] for s in cli)


def test_ik_matches_the_command_line(robot, pipe):
    cli = run_cli("ik", "--robot", str(ROBOT), "--xyz", rows(pipe.goal_xyz))["sections"]
    skp = crplan.ik(robot, pipe.goal_xyz)
    for k, section in enumerate(cli):
        np.testing.assert_allclose(skp[k], [section["s"], section["kappa"], section["phi"]], rtol=0, atol=1e-12)


def test_batch_equals_one_at_a_time(robot):
    skp = random_shapes(robot, 50)
    xyz = crplan.fk(robot, skp)
    assert xyz.shape == (50, 3, 3)
    for i in (0, 17, 49):
        np.testing.assert_array_equal(xyz[i], crplan.fk(robot, skp[i]))
    assert crplan.actuator_lengths(robot, skp).shape == (50, 3, 3)
    assert crplan.kappa_max(robot, skp).shape == (50, 3)
    within = crplan.within_limits(robot, skp)
    assert within.shape == (50,) and within.dtype == np.bool_
    assert crplan.within_limits(robot, skp[3]) == within[3]


def test_limits_agree_with_kappa_max_and_actuators(robot):
    skp = random_shapes(robot, 200)
    within = crplan.within_limits(robot, skp)
    assert within.any() and not within.all()
    below = (skp[:, :, 1] <= crplan.kappa_max(robot, skp)).all(axis=1)
    np.testing.assert_array_equal(within, below)
    lengths = crplan.actuator_lengths(robot, skp)
    l_min = np.array([s.l_min for s in robot.sections])[None, :, None]
    l_max = np.array([s.l_max for s in robot.sections])[None, :, None]
    inside = ((lengths >= l_min - 1e-9) & (lengths <= l_max + 1e-9)).all(axis=(1, 2))
    np.testing.assert_array_equal(within, inside)


def test_fk_ik_round_trip(robot):
    skp = random_shapes(robot, 1000)
    xyz = crplan.fk(robot, skp)
    back = crplan.ik(robot, xyz)
    np.testing.assert_allclose(crplan.fk(robot, back), xyz, rtol=0, atol=1e-9)
    # Sections bent less than a whole turn solve to the same shape (phi up to 2 pi); those bent
    # further to the shorter arc with the same end frame.
    below_a_turn = skp[:, :, 0] * skp[:, :, 1] < 2 * math.pi - 1e-6
    assert below_a_turn.mean() > 0.5
    np.testing.assert_allclose(back[below_a_turn][:, :2], skp[below_a_turn][:, :2], rtol=0, atol=1e-8)
    np.testing.assert_allclose(np.cos(back[below_a_turn][:, 2] - skp[below_a_turn][:, 2]), 1.0, rtol=0, atol=1e-9)


def test_lists_are_accepted(robot):
    np.testing.assert_array_equal(crplan.fk(robot, STRAIGHT.tolist()), crplan.fk(robot, STRAIGHT))


@pytest.mark.parametrize("bad, message", [
    (np.zeros((3, 2)), r"expected shape \(N, 3, 3\) or \(3, 3\).*got shape \(3, 2\)"),
    (np.zeros((2, 3)), r"got shape \(2, 3\)"),
    (np.zeros(9), r"got shape \(9,\)"),
    (np.zeros((1, 1, 3, 3)), r"got shape \(1, 1, 3, 3\)"),
    (STRAIGHT.astype(np.float32), "expected dtype float64, got float32"),
    (STRAIGHT.astype(np.int64), "expected dtype float64, got int64"),
    (np.asfortranarray(np.stack([STRAIGHT] * 2)), "C-contiguous"),
    (np.stack([STRAIGHT] * 4)[::2], "C-contiguous"),
    ("30 0 0", "expected an array of numbers, got str"),
    ([[1, 2, 3], [4, 5]], "expected an array of numbers, got list"),
])
def test_bad_arrays_are_value_errors(robot, bad, message):
    for function in (crplan.fk, crplan.actuator_lengths, crplan.kappa_max, crplan.within_limits, crplan.ik):
        with pytest.raises(ValueError, match=message):
            function(robot, bad)


def test_nan_and_negative_curvature_name_configuration_and_section(robot):
    skp = np.stack([STRAIGHT] * 3)
    skp[2, 1, 1] = np.nan
    with pytest.raises(ValueError, match=r"skp\[2\], section 2: s, kappa and phi must be finite"):
        crplan.fk(robot, skp)
    skp[2, 1, 1] = -0.01
    with pytest.raises(ValueError, match=r"skp\[2\], section 2: kappa must be >= 0"):
        crplan.within_limits(robot, skp)
    xyz = crplan.fk(robot, STRAIGHT)
    xyz[0, 2] = np.inf
    with pytest.raises(ValueError, match="xyz, section 1: x, y and z must be finite"):
        crplan.ik(robot, xyz)


def test_singular_ik_is_a_value_error_naming_the_section(robot):
    xyz = np.stack([crplan.fk(robot, STRAIGHT)] * 2)
    xyz[1, 1] = xyz[1, 0] - [0.0, 0.0, 5.0]  # section 2 would have to grow backwards (its -z axis)
    with pytest.raises(ValueError, match=r"xyz\[1\]: inverse kinematics, section 2: "):
        crplan.ik(robot, xyz)


def test_robot_file_errors_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match="nonexistent.yaml"):
        crplan.Robot.load(str(tmp_path / "nonexistent.yaml"))
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nsections:\n  - {l_min: 40, l_max: 30, d: 3, dead_length: 1, radius: 2}\n")
    with pytest.raises(ValueError, match="l_m"):
        crplan.Robot.load(str(bad))
    with pytest.raises(ValueError):
        crplan.Robot("bad", [crplan.Section(-1.0, 30.0, 3.0, 1.0, 2.0)])
