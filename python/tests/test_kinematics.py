"""Robot loading, batch forward/inverse kinematics and the Jones limits, against the crplan command."""
import math
import os
import subprocess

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


EVERY_FUNCTION = (crplan.fk, crplan.actuator_lengths, crplan.kappa_max, crplan.within_limits, crplan.ik)


def test_any_array_like_of_real_numbers_is_converted(robot):
    whole = np.arange(9).reshape(1, 3, 3) + 30  # int64: s 30, 33, 36, bent by kappa 31, 34, 37
    batch = random_shapes(robot, 6)
    strided = np.repeat(batch, 2, axis=0)[::2]  # a view, every other configuration
    assert not strided.flags.c_contiguous
    fortran = np.asfortranarray(batch)
    transposed = np.ascontiguousarray(batch.transpose(2, 1, 0)).transpose(2, 1, 0)  # C layout reversed
    for function in EVERY_FUNCTION[:-1]:
        np.testing.assert_array_equal(function(robot, whole), function(robot, whole.astype(float)))
        np.testing.assert_array_equal(function(robot, whole.astype(np.int32)), function(robot, whole.astype(float)))
        np.testing.assert_array_equal(function(robot, whole.astype(np.uint8)), function(robot, whole.astype(float)))
        np.testing.assert_array_equal(function(robot, STRAIGHT.tolist()), function(robot, STRAIGHT))
        np.testing.assert_array_equal(function(robot, [[30, 0, 0], [30, 0, 0], [35, 0, 0]]), function(robot, STRAIGHT))
        for view in (strided, fortran, transposed):
            np.testing.assert_array_equal(function(robot, view), function(robot, batch))
        np.testing.assert_array_equal(function(robot, batch.astype(np.float32)),
                                      function(robot, batch.astype(np.float32).astype(float)))
    xyz = crplan.fk(robot, batch)
    np.testing.assert_array_equal(crplan.ik(robot, np.asfortranarray(xyz)), crplan.ik(robot, xyz))
    np.testing.assert_array_equal(crplan.ik(robot, xyz.tolist()), crplan.ik(robot, xyz))


def test_input_is_not_changed(robot):
    strided = np.repeat(random_shapes(robot, 4), 2, axis=0)[::2]
    before = strided.copy()
    crplan.fk(robot, strided)
    np.testing.assert_array_equal(strided, before)


@pytest.mark.parametrize("bad, message", [
    (np.zeros((3, 2)), r"expected shape \(N, 3, 3\) or \(3, 3\).*got shape \(3, 2\)"),
    (np.zeros((2, 3)), r"got shape \(2, 3\)"),
    (np.zeros(9), r"got shape \(9,\)"),
    (np.zeros((1, 1, 3, 3)), r"got shape \(1, 1, 3, 3\)"),
    (30.0, r"got shape \(\)"),
    (STRAIGHT.astype(complex), "expected an array of real numbers, got dtype complex128"),
    (STRAIGHT.tolist() + [[1j, 0, 0]], "expected an array of real numbers, got dtype complex128"),
    (STRAIGHT.astype(object), "expected an array of real numbers, got dtype object"),
    ([[30, 0, 0], [30, 0, 0], [35, 0, None]], "expected an array of real numbers, got dtype object"),
    (STRAIGHT > 0, "expected an array of real numbers, got dtype bool"),
    ("30 0 0", "expected an array of numbers, got str"),
    ([["30", "0", "0"]] * 3, "expected an array of numbers, got list"),
    ([[1, 2, 3], [4, 5]], "expected an array of numbers, got list"),
])
def test_bad_arrays_are_value_errors(robot, bad, message):
    for function in EVERY_FUNCTION:
        with pytest.raises(ValueError, match=message):
            function(robot, bad)


def test_one_configuration_gives_scalars_a_batch_arrays(robot):
    batch = random_shapes(robot, 5)
    one = crplan.within_limits(robot, batch[2])
    assert type(one) is bool and one == crplan.within_limits(robot, batch)[2]
    for function, per_configuration in ((crplan.fk, (3, 3)), (crplan.actuator_lengths, (3, 3)),
                                        (crplan.kappa_max, (3,))):
        assert function(robot, batch[2]).shape == per_configuration
        assert function(robot, batch).shape == (5,) + per_configuration
        np.testing.assert_array_equal(function(robot, batch[2]), function(robot, batch)[2])


def test_shapes_are_refused_as_path_files_refuse_them(robot):
    # s <= 0 is no arc (s = -5 used to give z = -5); path files refuse it too.
    for s in (-5.0, 0.0):
        skp = STRAIGHT.copy()
        skp[1, 0] = s
        for function in EVERY_FUNCTION[:-1]:
            with pytest.raises(ValueError, match=r"skp, section 2: s must be > 0"):
                function(robot, skp)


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


def test_overflowing_end_points_are_refused_naming_the_section(robot, tmp_path):
    # s·kappa beyond double's range (issue #26 row 19: the end-point was NaN).
    bent = np.stack([STRAIGHT] * 2)
    bent[1, 0] = [1e308, 1e308, 0.0]
    for function in EVERY_FUNCTION[:-1]:
        with pytest.raises(ValueError, match=r"skp\[1\], section 1: s times kappa overflows"):
            function(robot, bent)
    # Coordinates beyond it: two sections of 1e308 cm stack to inf.
    long = STRAIGHT.copy()
    long[0, 0] = long[1, 0] = 1e308
    with pytest.raises(ValueError, match=r"skp, section 2: the section's end-point is not finite"):
        crplan.fk(robot, long)
    with pytest.raises(ValueError, match=r"states\[0\], section 2: the section's end-point is not finite"):
        crplan.write_path(tmp_path / "p.json", robot, long[None])
    assert not list(tmp_path.iterdir())


def test_the_command_line_refuses_the_same_overflow():
    exe = os.environ.get("CRPLAN_EXE")
    if not exe:
        pytest.skip("CRPLAN_EXE (the crplan command) not set")
    for skp, row in (("1e308 1e308 0; 30 0 0; 35 0 0", "row 1"), ("1e308 0 0; 1e308 0 0; 35 0 0", "row 2"),
                     ("30 0 0; -5 0 0; 35 0 0", "row 2: s must be > 0")):
        done = subprocess.run([exe, "fk", "--robot", str(ROBOT), "--skp", skp, "--json"], capture_output=True,
                              text=True)
        assert done.returncode == 2 and done.stdout == "", done
        assert "--skp: " + row in done.stderr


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
