"""The measured state of the robot, as a controller sees it, and what it gives: CoM, CoM
velocity, the feet, the DCM.

A robot measures its base orientation and angular velocity (the IMU), its joint positions and
velocities (the encoders) and the vertical force under each foot (force sensors); not where its
base is. :class:`StateEstimator` takes the foot carrying the larger load as fixed on the ground
(*leg odometry*): the free-flyer model (pinocchio) placed by the measured orientation and
joints, then shifted so that this foot stays where it was when it took the load. The CoM
velocity is the one that keeps that foot still: with the base's linear velocity set to zero the
model gives the foot a velocity ``v_f`` and the CoM ``v_c``; the base really moves at ``−v_f``,
so ``ċ = v_c − v_f``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from qpgait.robot.frames import frame_id

__all__ = ["Estimate", "MeasuredState", "StateEstimator"]

SIDES = ("left", "right")


class MeasuredState(NamedTuple):
    """One control period's measurements.

    Attributes:
        t: time [s].
        quat_world_base: base orientation ``(w, x, y, z)`` (the IMU's).
        omega_base: base angular velocity in the base frame [rad/s] (3,) (the gyro's).
        q: joint positions [rad] (nq,), the robot's joint order.
        qd: joint velocities [rad/s] (nq,).
        force_z: side → vertical ground force under that foot [N].
    """

    t: float
    quat_world_base: np.ndarray
    omega_base: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    force_z: dict[str, float]


class Estimate(NamedTuple):
    """What :meth:`StateEstimator.estimate` gives: the CoM [m] and CoM velocity [m/s] (world),
    the foot frames' world positions [m] (side → (3,)) and headings [rad], the stance side (the
    foot taken as fixed), the load shares per side [-]."""

    p_world_com: np.ndarray
    v_world_com: np.ndarray
    p_world_feet: dict[str, np.ndarray]
    yaw_world_feet: dict[str, float]
    stance: str
    shares: dict[str, float]

    def dcm(self, omega: float) -> np.ndarray:
        """The DCM ``ξ = c + ċ / ω`` [m] (3,) for the LIPM's ``ω`` [1/s]."""
        return self.p_world_com + self.v_world_com / omega


class StateEstimator:
    """Leg odometry on the free-flyer model (see the module's text).

    Args:
        robot: the robot (its :meth:`~qpgait.robot.Robot.floating_model` and foot frames).
        p_world_stance: where the first stance foot's frame is [m] (3,), with ``stance``.
        stance: its side.
        model: the free-flyer model, if already built.
    """

    def __init__(self, robot, p_world_stance: np.ndarray, stance: str, model: pin.Model | None = None):
        self.model = model or robot.floating_model()
        self.data = self.model.createData()
        self.foot = {s: frame_id(self.model, robot.frames[f"{s}_foot"]) for s in SIDES}
        self.stance = stance
        self.anchor = np.asarray(p_world_stance, dtype=float).copy()
        self._q = pin.neutral(self.model)
        self._v = np.zeros(self.model.nv)
        self._last: Estimate | None = None

    def estimate(self, state: MeasuredState) -> Estimate:
        """The estimate for one period's measurements (the stance switches to the other foot
        when it carries more load; the new stance foot is fixed where the last estimate had it)."""
        f = {s: max(float(state.force_z.get(s, 0.0)), 0.0) for s in SIDES}
        total = f["left"] + f["right"]
        shares = {s: f[s] / total for s in SIDES} if total > 1e-6 else {s: 0.5 for s in SIDES}
        other = "right" if self.stance == "left" else "left"
        if f[other] > f[self.stance] and self._last is not None:
            self.anchor = self._last.p_world_feet[other].copy()
            self.stance = other
        model, data, q, v = self.model, self.data, self._q, self._v
        w, x, y, z = (float(c) for c in state.quat_world_base)
        q[:3] = 0.0
        q[3:7] = (x, y, z, w)
        q[7:] = state.q
        v[:3] = 0.0
        v[3:6] = state.omega_base
        v[6:] = state.qd
        pin.forwardKinematics(model, data, q, v)
        pin.updateFramePlacements(model, data)
        p_st = data.oMf[self.foot[self.stance]].translation
        v_st = pin.getFrameVelocity(model, data, self.foot[self.stance], pin.LOCAL_WORLD_ALIGNED).linear
        shift = self.anchor - p_st
        c = pin.centerOfMass(model, data, q, v)
        feet, yaws = {}, {}
        for s in SIDES:
            M = data.oMf[self.foot[s]]
            feet[s] = M.translation + shift
            yaws[s] = math.atan2(M.rotation[1, 0], M.rotation[0, 0])
        est = Estimate(c + shift, data.vcom[0] - v_st, feet, yaws, self.stance, shares)
        self._last = est
        return est
