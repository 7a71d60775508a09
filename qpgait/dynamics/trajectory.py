"""A solved walk as a whole-body motion in time: free-flyer configurations, velocities, accelerations.

The IK gives one joint configuration per knot, with the robot rooted at its stance foot. To judge
the walk's dynamics the knots become a motion of the floating robot:

* the base pose of each knot is placed from its stance sole, held where it landed (the knot loop's
  own rule: at a support switch the landed foot becomes the root at its *actual* pose);
* joints and base are interpolated in time by cubic splines through the knots (not-a-knot end
  conditions: nothing is imposed at the ends), the base orientation through its quaternion;
* velocities and accelerations on the sampling grid are central differences of the interpolated
  configuration on the configuration manifold (``pinocchio.difference``), with the joints' own
  spline derivatives reported for the joint-limit checks.

Interpolating the base pose (rather than placing it from the stance foot at every sample) keeps
the motion smooth across support switches, where the two feet agree only to the IK tolerance.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from scipy.interpolate import CubicSpline

from qpgait.errors import ParameterError
from qpgait.kinematics import base_and_swing_poses
from qpgait.robot import Robot

__all__ = ["WholeBodyMotion", "knot_base_poses", "whole_body_motion"]


@dataclass(frozen=True)
class WholeBodyMotion:
    """A floating-base motion sampled every ``dt``.

    Attributes:
        t: sample times [s], shape (N,).
        q: free-flyer configurations ``[p_world_base, quat_xyzw, joints]``, shape (N, 7 + nq).
        v: generalised velocities (base twist in the base frame, joint rates), shape (N, 6 + nv).
        a: generalised accelerations, shape (N, 6 + nv).
        qd_joints: joint velocities from the joint splines [rad/s], shape (N, nq).
        qdd_joints: joint accelerations from the joint splines [rad/s²], shape (N, nq).
        T_world_base_knots: base pose at each knot (4×4), shape (K, 4, 4).
        knot_times: the knots' times [s], shape (K,).
    """

    t: np.ndarray
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    qd_joints: np.ndarray
    qdd_joints: np.ndarray
    T_world_base_knots: np.ndarray
    knot_times: np.ndarray

    @property
    def dt(self) -> float:
        """Sample period [s]."""
        return float(self.t[1] - self.t[0]) if len(self.t) > 1 else 0.0


def knot_base_poses(
    robot: Robot, q_knots: np.ndarray, stances: Sequence[str], T_world_stance0: np.ndarray
) -> np.ndarray:
    """Base pose of every knot, its stance sole held where it landed.

    Args:
        robot: the robot.
        q_knots: joint configuration per knot [rad], shape (K, nq).
        stances: stance side per knot.
        T_world_stance0: world pose of the first knot's stance sole (4×4).

    Returns:
        ``T_world_base`` per knot, shape (K, 4, 4).
    """
    T_root = np.asarray(T_world_stance0, dtype=float)
    out = np.empty((len(q_knots), 4, 4))
    stance = stances[0]
    for k, (q, side) in enumerate(zip(q_knots, stances, strict=True)):
        if side != stance:  # the swing foot landed at knot k-1: it becomes the root where it is
            T_root = base_and_swing_poses(robot, q_knots[k - 1], stance, T_root)[1]
            stance = side
        out[k] = base_and_swing_poses(robot, q, side, T_root)[0]
    return out


def _quaternions(T: np.ndarray) -> np.ndarray:
    """Unit quaternions (x, y, z, w) of the rotations, signs made continuous, shape (K, 4)."""
    quats = np.array([pin.Quaternion(R).coeffs() for R in T[:, :3, :3]])
    for k in range(1, len(quats)):
        if quats[k] @ quats[k - 1] < 0:
            quats[k] = -quats[k]
    return quats


def whole_body_motion(
    robot: Robot,
    knot_times: np.ndarray,
    q_knots: np.ndarray,
    stances: Sequence[str],
    T_world_stance0: np.ndarray,
    *,
    dt: float = 0.005,
    model: pin.Model | None = None,
) -> WholeBodyMotion:
    """Interpolate a solved walk in time (see the module docstring).

    Args:
        robot: the robot.
        knot_times: knot times [s], strictly increasing, shape (K,), K >= 2.
        q_knots: joint configuration per knot [rad], shape (K, nq).
        stances: stance side per knot.
        T_world_stance0: world pose of the first knot's stance sole (4×4).
        dt: sample period [s] of the result.
        model: the robot's free-flyer model (:meth:`Robot.floating_model`), if already built.

    Returns:
        The :class:`WholeBodyMotion` from the first to the last knot time.
    """
    times = np.asarray(knot_times, dtype=float)
    Q = np.asarray(q_knots, dtype=float)
    if times.ndim != 1 or len(times) < 2 or np.any(np.diff(times) <= 0) or not np.all(np.isfinite(times)):
        raise ParameterError("must be at least 2 finite, strictly increasing times [s]", field="knot_times")
    if Q.shape != (len(times), robot.nq) or not np.all(np.isfinite(Q)):
        raise ParameterError(
            f"got shape {Q.shape}; must be ({len(times)}, {robot.nq}), finite", field="q_knots"
        )
    if not (np.isfinite(dt) and dt > 0):
        raise ParameterError(f"got {dt!r}; must be > 0 [s]", field="dt")
    model = model or robot.floating_model()
    T_base = knot_base_poses(robot, Q, stances, T_world_stance0)
    t = np.arange(times[0], times[-1] + 1e-9, dt)
    joints = CubicSpline(times, Q, bc_type="not-a-knot")
    pos = CubicSpline(times, T_base[:, :3, 3], bc_type="not-a-knot")
    quat = CubicSpline(times, _quaternions(T_base), bc_type="not-a-knot")
    qt = quat(t)
    qt /= np.linalg.norm(qt, axis=1, keepdims=True)
    q = np.hstack([pos(t), qt, joints(t)])
    N, nv = len(t), model.nv
    # central differences on the manifold, one-sided at the two ends
    d = np.empty((N - 1, nv))
    for i in range(N - 1):
        d[i] = pin.difference(model, q[i], q[i + 1])
    v = np.empty((N, nv))
    v[1:-1] = (d[:-1] + d[1:]) / (2 * dt)
    v[0], v[-1] = d[0] / dt, d[-1] / dt
    a = np.empty((N, nv))
    a[1:-1] = (d[1:] - d[:-1]) / dt**2
    a[0], a[-1] = a[1], a[-2]
    return WholeBodyMotion(
        t=t,
        q=q,
        v=v,
        a=a,
        qd_joints=joints(t, 1),
        qdd_joints=joints(t, 2),
        T_world_base_knots=T_base,
        knot_times=times,
    )
