"""stride.Model against framework/model's own results (the C++ helper model_values.cpp at the same state),
finite differences and the identities of rigid-body dynamics."""
import json
import subprocess

import numpy as np
import pytest

import stride
from conftest import ROBOT, URDF


@pytest.fixture(scope="module")
def model():
    return stride.Model(str(ROBOT))


@pytest.fixture(scope="module")
def cpp(model_values_program):
    out = subprocess.run([model_values_program, str(URDF), "r_hand", "7"], check=True, capture_output=True, text=True)
    values = json.loads(out.stdout)
    return {k: np.array(v) for k, v in values.items()}


def state(model, seed):
    rng = np.random.default_rng(seed)
    return model.random_configuration(seed), rng.normal(size=model.nv), rng.normal(size=model.nv)


def test_loads_a_description_with_its_postures_and_a_bare_urdf(model):
    assert model.nq == 7 + model.nj and model.nv == 6 + model.nj
    assert "half_sitting" in model.postures and model.postures["half_sitting"].shape == (model.nq,)
    bare = stride.Model(str(URDF))
    assert bare.nj == model.nj and bare.postures == {}
    assert "r_sole" in model.frame_names and len(model.joint_names) == model.nj
    assert model.mass == pytest.approx(sum(b["mass"] for b in model.bodies))


def test_same_values_as_the_cpp_functions(model, cpp):
    q, v, a = cpp["q"][0], cpp["v"][0], cpp["a"][0]
    R, p = model.frame_placement(q, "r_hand")
    np.testing.assert_allclose(R, cpp["frame_rotation"], atol=1e-12)
    np.testing.assert_allclose(p, cpp["frame_translation"][0], atol=1e-12)
    np.testing.assert_allclose(model.frame_jacobian(q, "r_hand"), cpp["frame_jacobian"], atol=1e-12)
    np.testing.assert_allclose(model.com(q), cpp["com"][0], atol=1e-12)
    np.testing.assert_allclose(model.com_jacobian(q), cpp["com_jacobian"], atol=1e-12)
    np.testing.assert_allclose(model.mass_matrix(q), cpp["mass_matrix"], atol=1e-10)
    np.testing.assert_allclose(model.nonlinear_effects(q, v), cpp["nonlinear_effects"][0], atol=1e-9)
    np.testing.assert_allclose(model.inverse_dynamics(q, v, a), cpp["inverse_dynamics"][0], atol=1e-9)


@pytest.mark.parametrize("frame", ["r_hand", "l_sole", "torso"])
def test_jacobian_is_the_derivative_of_the_frame_placement(model, frame):
    q, v, _ = state(model, 3)
    J = model.frame_jacobian(q, frame)
    h = 1e-6
    R0, p0 = model.frame_placement(q, frame)
    R1, p1 = model.frame_placement(model.integrate(q, v, h), frame)
    Rm, pm = model.frame_placement(model.integrate(q, v, -h), frame)
    np.testing.assert_allclose((p1 - pm) / (2 * h), J[:3] @ v, atol=1e-6)
    # angular velocity from the rotation's derivative: [w]x = dR/dt R^T
    W = (R1 - Rm) / (2 * h) @ R0.T
    np.testing.assert_allclose([W[2, 1], W[0, 2], W[1, 0]], J[3:] @ v, atol=1e-6)
    np.testing.assert_allclose(model.frame_velocity(q, v, frame), J @ v, atol=1e-12)


def test_com_is_the_mass_weighted_mean_of_the_body_centres(model):
    q = model.random_configuration(11)
    placements = model.body_placements(q)
    weighted = sum(b["mass"] * (R @ b["com"] + p) for b, (R, p) in zip(model.bodies, placements))
    np.testing.assert_allclose(model.com(q), weighted / model.mass, atol=1e-12)
    v = np.random.default_rng(2).normal(size=model.nv)
    h = 1e-6
    dc = (model.com(model.integrate(q, v, h)) - model.com(model.integrate(q, v, -h))) / (2 * h)
    np.testing.assert_allclose(model.com_jacobian(q) @ v, dc, atol=1e-6)


def test_mass_matrix_is_symmetric_positive_definite_and_consistent_with_rnea(model):
    q, v, a = state(model, 5)
    H = model.mass_matrix(q)
    np.testing.assert_allclose(H, H.T, atol=1e-12)
    assert np.linalg.eigvalsh(H).min() > 0
    h = model.nonlinear_effects(q, v)
    np.testing.assert_allclose(model.inverse_dynamics(q, v, a), H @ a + h, atol=1e-8)
    np.testing.assert_allclose(model.inverse_dynamics(q, np.zeros(model.nv), np.zeros(model.nv)),
                               model.nonlinear_effects(q, np.zeros(model.nv)), atol=1e-10)
    tau = model.inverse_dynamics(q, v, a)
    np.testing.assert_allclose(model.forward_dynamics(q, v, tau), a, atol=1e-8)
    # gravity alone: the base's vertical force is the weight
    assert model.nonlinear_effects(q, np.zeros(model.nv))[2] == pytest.approx(9.81 * model.mass)


def test_clear_errors(model):
    with pytest.raises(ValueError, match="q has 3 elements; expected nq"):
        model.com(np.zeros(3))
    with pytest.raises(ValueError, match="r_hnad"):
        model.frame_jacobian(model.neutral(), "r_hnad")
    with pytest.raises(ValueError, match="no file"):
        stride.Model("/nonexistent.urdf")
