"""The potential field's terms (docs/potentials.md) at configurations of the pipe scene."""
import math

import numpy as np
import pytest

import crplan


def configurations(pipe, count=60, seed=2):
    """The start, the goal, and random limit-valid configurations between them (end-points)."""
    rng = np.random.default_rng(seed)
    robot = pipe.robot
    skp = np.empty((count, len(robot), 3))
    for k, section in enumerate(robot.sections):
        skp[:, k, 0] = rng.uniform(section.l_min, section.l_max, count)
        skp[:, k, 1] = rng.uniform(0.0, 0.5 * section.kappa_bound, count)
        skp[:, k, 2] = rng.uniform(-math.pi, math.pi, count)
    return np.concatenate([[pipe.start_xyz, pipe.goal_xyz], crplan.fk(robot, skp)])


def test_terms_have_their_closed_forms(pipe):
    xyz = configurations(pipe)
    terms = crplan.potentials(pipe, xyz, attractive="eq49", k=2)
    assert terms["valid"][:2].all()
    # eq. 49: the norm of the 3n-vector to the goal; 0 at the goal.
    np.testing.assert_allclose(terms["attractive"], np.linalg.norm((xyz - pipe.goal_xyz).reshape(len(xyz), -1),
                                                                   axis=1), rtol=1e-12, atol=1e-12)
    assert terms["attractive"][1] == 0.0
    eq50 = crplan.potentials(pipe, xyz, attractive="eq50")["attractive"]
    np.testing.assert_allclose(eq50, np.linalg.norm(xyz - pipe.goal_xyz, axis=2).sum(axis=1), rtol=1e-12)
    # eq. 55 with k = 2, from the IK's shapes, where within the limits.
    valid = terms["valid"]
    mid = np.array([s.mid_length for s in pipe.robot.sections])
    span = np.array([s.l_max - s.l_min for s in pipe.robot.sections])
    limit = ((2 * (terms["skp"][:, :, 0] - mid) / span) ** 2).sum(axis=1)
    np.testing.assert_allclose(terms["limit"][valid], limit[valid], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(crplan.fk(pipe.robot, terms["skp"][valid]), xyz[valid], atol=1e-9)


def test_total_is_the_weighted_sum_of_terms_normalised_over_the_batch(pipe):
    xyz = configurations(pipe)
    weights = (0.6, 0.3, 0.1)
    terms = crplan.potentials(pipe, xyz, weights=weights)
    valid = terms["valid"]
    assert valid.sum() >= 10 and not valid.all()

    def normalised(values):
        low, high = values[valid].min(), values[valid].max()
        return (values - low) / (high - low) if high > low else np.zeros_like(values)

    expected = sum(w * normalised(terms[name]) for w, name in zip(weights, ("attractive", "limit", "obstacle")))
    np.testing.assert_allclose(terms["total"][valid], expected[valid], rtol=1e-12, atol=1e-12)
    assert np.isinf(terms["total"][~valid]).all() and np.isinf(terms["obstacle"][~valid]).all()


def test_contact_is_invalid(pipe):
    # Bending the last section onto the pipe (as in test_scene's clearance sweep).
    skp = np.stack([pipe.start] * 40)
    skp[:, 2, 1] = np.linspace(0.0, 0.08, 40)
    skp[:, 2, 2] = -np.pi / 2
    terms = crplan.potentials(pipe, crplan.fk(pipe.robot, skp))
    np.testing.assert_array_equal(terms["valid"], ~pipe.in_collision(skp))
    obstacle = terms["obstacle"][terms["valid"]]
    assert (np.diff(obstacle) > 0).all()  # closer to the pipe, larger obstacle potential


def test_one_configuration_and_thesis_mode(pipe):
    one = crplan.potentials(pipe, pipe.start_xyz, thesis_compat=True, obstacle="obs2")
    assert type(one["valid"]) is bool and one["valid"]
    for term in ("attractive", "limit", "obstacle", "total"):
        assert type(one[term]) is float, term
    assert one["skp"].shape == (3, 3)
    batch = crplan.potentials(pipe, np.stack([pipe.start_xyz] * 2), thesis_compat=True, obstacle="obs2")
    assert batch["valid"].shape == batch["total"].shape == (2,) and batch["skp"].shape == (2, 3, 3)
    assert batch["obstacle"][0] == one["obstacle"] and batch["limit"][1] == one["limit"]


def test_bad_settings_are_value_errors(pipe):
    with pytest.raises(ValueError, match="even"):
        crplan.potentials(pipe, pipe.start_xyz, k=3)
    with pytest.raises(ValueError, match="eq51"):
        crplan.potentials(pipe, pipe.start_xyz, attractive="eq51")
    with pytest.raises(ValueError, match="weights"):
        crplan.potentials(pipe, pipe.start_xyz, weights=(1.0, -1.0, 0.0))
    with pytest.raises(ValueError, match="finite"):
        crplan.potentials(pipe, np.full((3, 3), np.nan))
