"""Inverse kinematics on a stride.Model: a configuration that puts frames at given placements and the centre
of mass at a given point, within the joint limits (docs/python.md, "Kinematics").

    import numpy as np, stride
    from stride.kinematics import Placement, solve
    m = stride.Model("robots/hrp2/hrp2.robot.xml")
    flat = np.eye(3)
    result = solve(m, [Placement("r_sole", [0, -0.1, 0], flat), Placement("l_sole", [0.3, 0.1, 0], flat),
                       Placement("torso", rotation=flat, axes="xy")], com=[0.15, 0, 0.81])
    result.residual    # m and rad: 0 when the targets are reachable

Damped Gauss-Newton on the stacked task errors; a joint that a step would push past its limit is held at
the limit for that step (its column removed), so the answer respects the limits without a penalty.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_AXES = {"x": 0, "y": 1, "z": 2}


@dataclass(frozen=True)
class Placement:
    """A frame's target: its origin at `position` (m, world; None: free) and its orientation `rotation`
    (3x3, world; None: free), of which only the rotation `axes` count ("xyz"; "xy": the yaw is free)."""

    frame: str
    position: np.ndarray | list | None = None
    rotation: np.ndarray | list | None = None
    axes: str = "xyz"


@dataclass
class Result:
    q: np.ndarray           # the configuration found (nq)
    residual: float         # the largest task error left (m or rad)
    iterations: int


def rotation_error(rotation: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The world-frame rotation vector to first order that takes `rotation` to `target`:
    ½ Σᵢ rᵢ × tᵢ over the columns (zero iff equal, the usual small-angle orientation error)."""
    return 0.5 * sum(np.cross(rotation[:, i], target[:, i]) for i in range(3))


def _errors_and_jacobian(model, q, placements, com):
    errors, rows = [], []
    for p in placements:
        rotation, position = model.frame_placement(q, p.frame)
        jacobian = model.frame_jacobian(q, p.frame)
        if p.position is not None:
            errors.append(np.asarray(p.position, float) - position)
            rows.append(jacobian[:3])
        if p.rotation is not None:
            axes = [_AXES[a] for a in p.axes]
            errors.append(rotation_error(rotation, np.asarray(p.rotation, float))[axes])
            rows.append(jacobian[3:][axes])
    if com is not None:
        errors.append(np.asarray(com, float) - model.com(q))
        rows.append(model.com_jacobian(q))
    return np.concatenate(errors), np.vstack(rows)


def _limited_step(model, q, error, jacobian, damping):
    """The damped least-squares step, with the joints it would push past their limits held."""
    lower, upper = np.asarray(model.lower_limits), np.asarray(model.upper_limits)
    free = np.ones(model.nv, bool)
    while True:
        jf = jacobian[:, free]
        step = np.zeros(model.nv)
        step[free] = jf.T @ np.linalg.solve(jf @ jf.T + damping * np.eye(len(error)), error)
        joints = model.integrate(q, step, 1.0)[7:]
        past = ((joints < lower) & (step[6:] < 0)) | ((joints > upper) & (step[6:] > 0))
        past &= free[6:]
        if not past.any():
            return step
        free[6:][past] = False


def solve(model, placements: list[Placement], com=None, q0=None, tolerance: float = 1e-7,
          max_iterations: int = 300, damping: float = 1e-4) -> Result:
    """A configuration meeting `placements` and the centre of mass target `com` (m, world; None: free),
    started from `q0` (default: the description's first posture, else the neutral one), each joint kept
    within [lower_limits, upper_limits]. Unreachable targets give the least-squares compromise: check
    `residual` against the accuracy you need."""
    if q0 is None:
        q0 = next(iter(model.postures.values())) if model.postures else model.neutral()
    q = np.array(q0, float)
    lower, upper = np.asarray(model.lower_limits), np.asarray(model.upper_limits)
    for iteration in range(max_iterations):
        error, jacobian = _errors_and_jacobian(model, q, placements, com)
        if np.max(np.abs(error)) < tolerance:
            break
        q = model.integrate(q, _limited_step(model, q, error, jacobian, damping), 1.0)
        q[7:] = np.clip(q[7:], lower, upper)
    error, _ = _errors_and_jacobian(model, q, placements, com)
    return Result(q=q, residual=float(np.max(np.abs(error))), iterations=iteration + 1)
