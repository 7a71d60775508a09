"""Per-tick inverse dynamics of a walking reference: the torques a MuJoCo loop feeds forward, and
what its balance stabilizer compares the physics with.

:class:`TickFeedforward` takes the reference one control period at a time (joint postures and
stance sides): it places the base from the stance foot (held where it landed, switched at each
support change, as :func:`qpgait.dynamics.knot_base_poses` does), differentiates the free-flyer
configuration on its manifold over three ticks, runs pinocchio's RNEA, and balances the base's six
equations with the contact wrenches of the soles on the floor (in double support loaded by the
multibody ZMP's position between them, the rule of :mod:`qpgait.dynamics.balance`). The online
loop (:mod:`qpgait.online.sim`) feeds it the walker's ticks; the offline replay
(:mod:`qpgait.sim.replay`) the plan resampled at the control period, for its stabilizer.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pinocchio as pin

from qpgait.dynamics.balance import CONTACT_HEIGHT, load_shares
from qpgait.robot.frames import frame_id
from qpgait.sim.model import SIDES
from qpgait.sim.stabilizer import BalanceReference, Contact

__all__ = ["TickFeedforward"]

_clock = time.perf_counter


class TickFeedforward:
    """Per-tick inverse dynamics of the walker's reference: joint torques to feed forward.

    Call :meth:`push` with every tick's joint posture and stance side (in tick order, one control
    period ``dt`` apart); it returns the reference of the tick *before* it (the central
    differences need the tick after): ``(T_world_base, q_dot, tau)`` of that tick.

    Args:
        robot: the robot.
        dt: control period [s].
        T_world_stance0: world pose of the first tick's stance sole (4×4); the floor is z = 0.
        model: the robot's free-flyer model (:meth:`~qpgait.robot.Robot.floating_model`), if built.
        jump_acceleration: a tick whose base acceleration exceeds this [m/s²] is a jump of the
            reference, not a motion (the walker's start, when the CoM target starts at its
            pre-roll offset): its velocity and acceleration are taken as zero (:attr:`jumps`
            counts them).
        balance: also keep each tick's :attr:`last_balance` (the stabilizer's reference: CoM,
            CoM velocity, the soles in contact with their Jacobians); off, no such work per tick.
    """

    def __init__(
        self,
        robot,
        dt: float,
        T_world_stance0: np.ndarray,
        model: pin.Model | None = None,
        *,
        jump_acceleration: float = 9.81,
        balance: bool = True,
    ):
        self.robot = robot
        self.balance = bool(balance)
        self.dt = float(dt)
        self.jump_acceleration = float(jump_acceleration)
        self.jumps = 0
        self.model = model or robot.floating_model()
        self.data = self.model.createData()
        self.mass = float(sum(I.mass for I in self.model.inertias))
        self.g = -np.asarray(self.model.gravity.linear)  # (0, 0, 9.81)
        self.foot = {s: frame_id(self.model, robot.frames[f"{s}_foot"]) for s in SIDES}
        self._T_stance = np.asarray(T_world_stance0, dtype=float).copy()
        self._stance: str | None = None
        self._window: list[tuple[np.ndarray, np.ndarray]] = []  # (free-flyer q, T_world_base)
        self._q_ff = pin.neutral(self.model)
        self.times_s: list[float] = []
        self.contacts: list[int] = []
        self.last_balance: BalanceReference | None = None  # of the tick push() last returned

    def _fk_foot(self, q_joints: np.ndarray, side: str) -> np.ndarray:
        """Pose of ``side``'s foot frame in the base frame at posture ``q_joints`` (4×4)."""
        q = self._q_ff
        q[:7] = (0, 0, 0, 0, 0, 0, 1)
        q[7:] = q_joints
        pin.forwardKinematics(self.model, self.data, q)
        return pin.updateFramePlacement(self.model, self.data, self.foot[side]).homogeneous

    def base_pose(self, q_joints: np.ndarray, stance: str) -> np.ndarray:
        """World pose of the base (4×4) with ``stance`` held where it is (switched at landing)."""
        if self._stance is not None and stance != self._stance:
            # the swing foot landed at the previous tick: it becomes the root where it is
            q_prev, T_base_prev = self._window[-1][0][7:], self._window[-1][1]
            self._T_stance = T_base_prev @ self._fk_foot(q_prev, stance)
        self._stance = stance
        return self._T_stance @ np.linalg.inv(self._fk_foot(q_joints, stance))

    def push(self, q_joints: np.ndarray, stance: str):
        """Add a tick's posture [rad] (nq,) and stance side; return the previous tick's
        ``(T_world_base (4×4), q̇ [rad/s] (nq,), τ_ff [N·m] (nq,))``; for the first tick, that
        tick's own at rest (static torques: the robot stands there before it)."""
        c0 = _clock()
        T = self.base_pose(np.asarray(q_joints, dtype=float), stance)
        qf = np.empty(self.model.nq)
        qf[:3] = T[:3, 3]
        qf[3:7] = pin.Quaternion(T[:3, :3]).coeffs()
        qf[7:] = q_joints
        if self._window and qf[3:7] @ self._window[-1][0][3:7] < 0:
            qf[3:7] *= -1
        if not self._window:  # the first tick: at rest there before it
            self._window = [(qf, T), (qf, T)]
            v, tau = self.inverse_dynamics(qf, qf, qf)
            self.times_s.append(_clock() - c0)
            return T, v, tau
        self._window.append((qf, T))
        del self._window[:-3]
        (q0, _), (q1, T1), (q2, _) = self._window
        out = self.inverse_dynamics(q0, q1, q2)
        self.times_s.append(_clock() - c0)
        return T1, out[0], out[1]

    def at_rest(self, q_joints: np.ndarray, stance: str) -> np.ndarray:
        """Joint torques [N·m] (nq,) holding posture ``q_joints`` [rad] at rest, ``stance`` held
        where it is (switched at landing, as :meth:`push`): gravity balanced by the soles on the
        floor (the quasi-static torques of :func:`qpgait.sim.compliance.static_torques`). Call it
        in tick order; do not mix it with :meth:`push` on one instance."""
        q_joints = np.asarray(q_joints, dtype=float)
        T = self.base_pose(q_joints, stance)
        qf = np.empty(self.model.nq)
        qf[:3] = T[:3, 3]
        qf[3:7] = pin.Quaternion(T[:3, :3]).coeffs()
        qf[7:] = q_joints
        self._window = [(qf, T)]
        return self.inverse_dynamics(qf, qf, qf)[1]

    def inverse_dynamics(self, q0: np.ndarray, q1: np.ndarray, q2: np.ndarray):
        """Joint velocity [rad/s] and feedforward torque [N·m] at the middle of three free-flyer
        configurations ``dt`` apart."""
        model, data, dt = self.model, self.data, self.dt
        d0 = pin.difference(model, q0, q1)
        d1 = pin.difference(model, q1, q2)
        v = (d0 + d1) / (2 * dt)
        a = (d1 - d0) / (dt * dt)
        if float(np.linalg.norm(a[:3])) > self.jump_acceleration:
            # a jump of the reference (not a motion the robot can make): the servos take it as a
            # position step; no velocity reference, no inertial feedforward
            self.jumps += 1
            v[:] = 0.0
            a[:] = 0.0
        tau = pin.rnea(model, data, q1, v, a)
        # (rnea works in local frames: data.oMi is not the placement at q1 until this)
        pin.framesForwardKinematics(model, data, q1)
        in_contact = [
            s
            for s in SIDES
            if data.oMf[self.foot[s]].translation[2] < CONTACT_HEIGHT
            and data.oMf[self.foot[s]].rotation[2, 2] > math.cos(0.05)
        ]
        self.contacts.append(len(in_contact))
        feet = [data.oMf[self.foot[s]].translation.copy() for s in in_contact]
        share = np.ones(len(in_contact))
        if in_contact:
            pin.computeJointJacobians(model, data, q1)
            Jc = np.vstack(
                [pin.getFrameJacobian(model, data, self.foot[s], pin.LOCAL_WORLD_ALIGNED) for s in in_contact]
            )
            A = Jc[:, :6].T
            if len(in_contact) == 2:
                zmp = self._zmp(q1, v, a)
                share = load_shares(zmp, [feet[0][:2], feet[1][:2]])
                w = np.repeat(np.maximum(share, 1e-3), 6)
                lam = w * (A.T @ np.linalg.lstsq((A * w) @ A.T, tau[:6], rcond=None)[0])
            else:
                lam = np.linalg.lstsq(A, tau[:6], rcond=None)[0]
            tau_j = tau[6:] - Jc[:, 6:].T @ lam
        else:
            tau_j = tau[6:]
        if not self.balance:
            return v[6:].copy(), tau_j
        # what the stabilizer compares the physics with (qpgait.sim.stabilizer)
        yaws = [math.atan2(data.oMf[self.foot[s]].rotation[1, 0], data.oMf[self.foot[s]].rotation[0, 0])
                for s in in_contact]  # fmt: skip
        pin.centerOfMass(model, data, q1, v)
        self.last_balance = BalanceReference(
            data.com[0].copy(),
            data.vcom[0].copy(),
            tuple(
                Contact(side, Jc[6 * i : 6 * i + 6, 6:].copy(), float(share[i]), feet[i], yaws[i])
                for i, side in enumerate(in_contact)
            ),
        )
        return v[6:].copy(), tau_j

    def _zmp(self, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        """Multibody ZMP on the floor z = 0 [m] (2,), from the centroidal dynamics."""
        data = self.data
        pin.computeCentroidalMomentumTimeVariation(self.model, data, q, v, a)
        c = data.com[0]
        f = data.dhg.linear + self.mass * self.g
        dk = data.dhg.angular
        fz = f[2] if abs(f[2]) > 1e-9 else 1e-9
        return np.array([c[0] - (c[2] * f[0] + dk[1]) / fz, c[1] - (c[2] * f[1] - dk[0]) / fz])
