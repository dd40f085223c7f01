"""stride.kinematics against configurations whose placements are known (the model's own forward
kinematics), a closed-form reach limit, and the landing box of the wide-steps hierarchy against the legs
(plugins/walking/tools/landing_reach.py)."""

import numpy as np
import pytest

import stride
from conftest import CONFIGS, ROBOT, load_tool
from stride.kinematics import Placement, rotation_error, solve

FLAT = np.eye(3)


@pytest.fixture(scope="module")
def model():
    return stride.Model(str(ROBOT))


@pytest.fixture(scope="module")
def reach():
    return load_tool("plugins/walking/tools/landing_reach.py")


def targets_of(model, q):
    """Both soles' placements and the CoM of q: targets that q itself meets exactly."""
    soles = [Placement(f, *reversed(model.frame_placement(q, f))) for f in ("r_sole", "l_sole")]
    return soles, model.com(q)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_reaches_the_placements_of_a_configuration_within_the_limits(model, seed):
    half_sitting = model.postures["half_sitting"]
    rng = np.random.default_rng(seed)
    goal = model.integrate(half_sitting, np.concatenate([rng.normal(0, 0.05, 6), rng.normal(0, 0.15, model.nj)]), 1.0)
    goal[7:] = np.clip(goal[7:], model.lower_limits, model.upper_limits)
    soles, com = targets_of(model, goal)
    result = solve(model, soles, com=com)
    assert result.residual < 1e-6
    for p in soles:  # checked with the model directly, not with the solver's own error
        rotation, position = model.frame_placement(result.q, p.frame)
        assert np.allclose(position, p.position, atol=1e-6)
        assert np.allclose(rotation_error(rotation, p.rotation), 0, atol=1e-6)
    assert np.allclose(model.com(result.q), com, atol=1e-6)


def test_feet_farther_apart_than_the_legs_reach_leave_a_residual_and_respect_the_limits(model):
    # Each leg spans at most thigh + shank (0.3 + 0.3 m) plus the hip offsets from the pelvis: 2 m apart is
    # beyond any configuration, whatever the solver does.
    result = solve(model, [Placement("r_sole", [0, -1.0, 0], FLAT), Placement("l_sole", [0, 1.0, 0], FLAT)])
    assert result.residual > 0.3
    assert np.all(result.q[7:] >= np.asarray(model.lower_limits) - 1e-12)
    assert np.all(result.q[7:] <= np.asarray(model.upper_limits) + 1e-12)


def test_rotation_error_is_the_rotation_vector_for_small_angles():
    angle = 1e-4
    rz = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])
    assert np.allclose(rotation_error(FLAT, rz), [0, 0, angle], atol=1e-10)
    assert np.allclose(rotation_error(rz, rz), 0)


def test_the_wide_landing_box_is_reachable_and_as_wide_as_the_legs_allow(model, reach):
    loaded_model, box, height = reach.load(CONFIGS / "hrp2_walking_wide_steps.xml")
    assert box == (-0.3, 0.3, 0.19, 0.35) and height == pytest.approx(0.8145, abs=1e-3)
    for x, lateral in reach.box_points(*box):
        assert reach.landing_residual(model, x, lateral, 0.15, height) < reach.REACHED, (x, lateral)
    # 0.1 m further forward at the outer lateral edge the legs fall short: the box is at the reach, not inside it.
    assert reach.landing_residual(model, 0.4, 0.35, 0.15, height) > 10 * reach.REACHED


def test_the_tool_fails_on_a_box_beyond_the_reach(reach, tmp_path):
    wider = tmp_path / "too_wide.xml"
    wider.write_text(f"""<?xml version="1.0"?>
<stride version="1">
  <include file="{CONFIGS / 'hrp2_walking.xml'}"/>
  <override name="preview" step_x_min="-0.5" step_x_max="0.5"/>
</stride>
""")
    assert reach.main([str(wider), "--fractions", "0.15"]) == 1
    assert reach.main([str(CONFIGS / "hrp2_walking_wide_steps.xml"), "--fractions", "0.15"]) == 0
