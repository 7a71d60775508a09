"""Whole-body balance of a walk: the multibody ZMP, its support polygon, contact forces and torques.

For every sample of a :class:`~qpgait.dynamics.trajectory.WholeBodyMotion` (free-flyer model,
pinocchio):

* **ZMP** from the centroidal dynamics: with the CoM ``c``, the rate of linear momentum
  ``ṗ = m c̈`` and the rate of angular momentum about the CoM ``k̇``, the ground reaction is
  ``f = ṗ - m g`` and its moment about the ZMP ``z`` (on the sole plane z = 0) has no horizontal
  part, so ``z_x = c_x - (c_z f_x + k̇_y) / f_z`` and ``z_y = c_y - (c_z f_y - k̇_x) / f_z``.
  Without the ``k̇`` terms this is the cart-table (point-mass) ZMP; the difference is what the
  cart-table model ignores (swinging legs and arms, the turning body).
* **Support polygon**: the convex hull of the sole rectangles in contact (a sole is in contact when
  it is within :data:`CONTACT_HEIGHT` of the ground); **margin**: the signed distance of the ZMP to
  the polygon's boundary (negative = outside: the robot tips).
* **Contact wrench and torques**: inverse dynamics (RNEA) of the floating robot; the contact wrenches
  at the soles balance the base's six equations (exact in single support). In double support the
  split is the weighted least-norm one whose weights load each sole in proportion to how close
  the ZMP is to it (the ZMP at a sole's centre puts all the weight there, as the plan intends at
  lift-off and touch-down), then the joint torques. The friction needed is ``|f_xy| / f_z`` of the
  total ground reaction.
* **Joint velocities / accelerations / torques** against the URDF's limits.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from qpgait.dynamics.trajectory import WholeBodyMotion
from qpgait.robot import Robot
from qpgait.robot.frames import frame_id

log = logging.getLogger(__name__)

__all__ = [
    "CONTACT_HEIGHT",
    "BalanceReport",
    "analyse_balance",
    "load_shares",
    "polygon_margin",
    "support_polygon",
]

CONTACT_HEIGHT = 1e-3
"""A sole within this height [m] of the ground (and level within 0.05 rad) is in contact."""


def _hull(points: np.ndarray) -> np.ndarray:
    """Convex hull of 2-D points, counter-clockwise (Andrew's monotone chain), shape (m, 2)."""
    pts = np.unique(np.round(points, 12), axis=0)
    if len(pts) < 3:
        return pts

    def cross(o, a, b) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[np.ndarray] = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list[np.ndarray] = []
    for p in pts[::-1]:
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def load_shares(p: np.ndarray, centres: list[np.ndarray]) -> np.ndarray:
    """Share of the weight on each of two soles: linear in the ZMP's position along their axis."""
    a, b = centres
    d = b - a
    L2 = float(d @ d)
    s = 0.5 if L2 < 1e-12 else float(np.clip((p - a) @ d / L2, 0.0, 1.0))
    return np.array([1.0 - s, s])


def support_polygon(sole_corners: list[np.ndarray]) -> np.ndarray:
    """Support polygon (counter-clockwise) of the soles in contact, given their world corners."""
    return _hull(np.vstack(sole_corners))


def _edges(polygon: np.ndarray) -> tuple | None:
    """Edge data of a convex CCW polygon for :func:`_margin`: starts, directions, lengths², inward normals."""
    if len(polygon) < 3:
        return None
    a = polygon
    e = np.roll(polygon, -1, axis=0) - a
    L2 = np.einsum("ij,ij->i", e, e)
    inward = np.c_[-e[:, 1], e[:, 0]] / np.sqrt(L2)[:, None]
    return a, e, L2, inward


def _margin(polygon: np.ndarray, edges: tuple | None, p: np.ndarray) -> float:
    """:func:`polygon_margin` with the polygon's edge data precomputed."""
    if edges is None:  # a point or a segment (or nothing): minus the distance to it
        return -float(np.min(np.linalg.norm(polygon - p, axis=1))) if len(polygon) else -np.inf
    a, e, L2, inward = edges
    d = p - a
    signed = inward[:, 0] * d[:, 0] + inward[:, 1] * d[:, 1]
    if signed.min() >= 0:
        return float(signed.min())
    s = np.clip((e[:, 0] * d[:, 0] + e[:, 1] * d[:, 1]) / L2, 0.0, 1.0)
    gap = d - s[:, None] * e
    return -float(np.sqrt(np.einsum("ij,ij->i", gap, gap).min()))


def polygon_margin(polygon: np.ndarray, p: np.ndarray) -> float:
    """Signed distance [m] of point ``p`` to a convex CCW polygon's boundary: > 0 inside."""
    return _margin(polygon, _edges(polygon), np.asarray(p, dtype=float))


#: a ground reaction under this fraction of the weight: the motion would leave the floor
UNSUPPORTED_RATIO = 0.1


@dataclass
class BalanceReport:
    """Whole-body balance of a walk, per sample and in summary.

    Attributes:
        t: sample times [s], shape (N,).
        zmp: multibody ZMP [m], (N, 2).
        zmp_point_mass: the ZMP without the angular-momentum terms [m], (N, 2).
        zmp_ref: the plan's ZMP reference [m], (N, 2) (NaN when not given).
        com: CoM [m], (N, 3); com_velocity [m/s], (N, 3).
        margin: signed distance of the ZMP to the support polygon [m], (N,).
        contacts: number of soles in contact per sample (0, 1 or 2), (N,).
        polygons: the support polygon per sample (list of (m, 2) arrays).
        friction: ``|f_xy| / f_z`` of the ground reaction, (N,).
        velocity_ratio: max over joints of ``|q̇| / limit``, (N,); torque_ratio likewise, (N,).
        worst_velocity_joint, worst_torque_joint: joint names of the largest ratios.
        step_of_sample: step index per sample (-1 before the first step), (N,).
        tau: joint torques of the inverse dynamics [N·m or N], (N, nq), or None (not computed).
        support_ratio: the ground's vertical reaction over the robot's weight, (N,); under
            :data:`UNSUPPORTED_RATIO` the floor would have to pull (the motion leaves it) and the
            ZMP there means nothing.
    """

    t: np.ndarray
    zmp: np.ndarray
    zmp_point_mass: np.ndarray
    zmp_ref: np.ndarray
    com: np.ndarray
    com_velocity: np.ndarray
    margin: np.ndarray
    contacts: np.ndarray
    polygons: list[np.ndarray]
    friction: np.ndarray
    velocity_ratio: np.ndarray
    torque_ratio: np.ndarray
    acceleration_max: float
    worst_velocity_joint: str
    worst_torque_joint: str
    step_of_sample: np.ndarray
    tau: np.ndarray | None = None
    support_ratio: np.ndarray | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def zmp_error(self) -> np.ndarray:
        """|multibody ZMP − reference| per sample [m]."""
        return np.linalg.norm(self.zmp - self.zmp_ref, axis=1)

    def tipping_steps(self, margin_m: float = 0.0) -> list[int]:
        """Steps (indices) during which the margin falls below ``margin_m`` [m]; -1 stands for the
        standing phases (before the first and after the last step)."""
        bad = self.margin < margin_m
        return sorted({int(s) for s in self.step_of_sample[bad]})

    def _support_summary(self) -> dict[str, Any]:
        r = self.support_ratio
        if r is None or not len(r):
            return {}
        low = np.flatnonzero(r < UNSUPPORTED_RATIO)
        return {
            "support_ratio_min": float(np.min(r)),
            "unsupported_samples": int(low.size),
            "unsupported_first_time_s": float(self.t[low[0]]) if low.size else None,
        }

    def summary(self) -> dict[str, Any]:
        """The balance figures of ``summary.json`` (SI units).

        The ZMP figures leave out the samples where the floor would have to pull (vertical
        reaction below :data:`UNSUPPORTED_RATIO` of the weight): there is no ZMP there, and its
        formula gives metre-scale numbers. They are None when no sample is left, and
        ``zmp_note`` says why.
        """
        ss = self.contacts == 1
        err = self.zmp_error
        r = self.support_ratio
        held = np.ones(len(err), dtype=bool) if r is None or not len(r) else r >= UNSUPPORTED_RATIO
        finite = np.isfinite(err) & held
        margin = np.where(held, self.margin, np.inf)
        i_min = int(np.argmin(margin)) if held.any() else None
        angular = np.linalg.norm(self.zmp - self.zmp_point_mass, axis=1)
        ss_held = ss & held
        note = {}
        if not held.all():
            note["zmp_note"] = (
                f"no ZMP at {int(np.sum(~held))} of {len(held)} samples (the floor would have to pull): "
                "the ZMP figures leave them out"
            )
        return {
            "zmp_error_max_m": float(err[finite].max()) if finite.any() else None,
            "zmp_error_rms_m": float(np.sqrt(np.mean(err[finite] ** 2))) if finite.any() else None,
            "zmp_angular_momentum_max_m": float(angular[held].max()) if held.any() else None,
            "zmp_margin_min_m": float(self.margin[i_min]) if i_min is not None else None,
            "zmp_margin_min_time_s": float(self.t[i_min]) if i_min is not None else None,
            "zmp_margin_single_support_min_m": float(self.margin[ss_held].min()) if ss_held.any() else None,
            **note,
            "tipping_steps": self.tipping_steps(),
            "friction_required_max": float(self.friction.max()),
            "velocity_limit_ratio_max": float(self.velocity_ratio.max()),
            "velocity_limit_joint": self.worst_velocity_joint,
            "torque_limit_ratio_max": float(self.torque_ratio.max()),
            "torque_limit_joint": self.worst_torque_joint,
            "joint_acceleration_max_rad_s2": self.acceleration_max,
            "com_speed_first_m_s": float(np.linalg.norm(self.com_velocity[0])),
            "com_speed_last_m_s": float(np.linalg.norm(self.com_velocity[-1])),
            "airborne_samples": int(np.sum(self.contacts == 0)),
            **self._support_summary(),
            **self.extra,
        }


def analyse_balance(
    robot: Robot,
    motion: WholeBodyMotion,
    *,
    zmp_reference=None,
    step_times: list[tuple[float, float]] | None = None,
    model: pin.Model | None = None,
    torques: bool = True,
) -> BalanceReport:
    """Multibody ZMP, support polygon, contacts, friction and limits along ``motion``.

    Args:
        robot: the robot.
        motion: the walk in time (:func:`~qpgait.dynamics.trajectory.whole_body_motion`).
        zmp_reference: callable ``t -> (N, 2)`` giving the plan's ZMP reference [m], optional.
        step_times: ``(t_start, t_end)`` of each step [s] (to name the steps where it tips).
        model: the robot's free-flyer model, if already built (it must be ``motion``'s).
        torques: also compute the contact wrenches and joint torques (else their ratios are 0).
    """
    model = model or robot.floating_model()
    data = model.createData()
    mass = float(sum(I.mass for I in model.inertias))
    g = -model.gravity.linear  # (0, 0, 9.81)
    sole_ids = {s: frame_id(model, robot.frames[f"{s}_foot"]) for s in ("left", "right")}
    corners = {s: robot.soles[s].corners() for s in ("left", "right")} if robot.soles else None
    v_lim = np.asarray(model.velocityLimit[6:], dtype=float)
    tau_lim = np.asarray(model.effortLimit[6:], dtype=float)
    v_lim = np.where(v_lim > 0, v_lim, np.inf)
    tau_lim = np.where(tau_lim > 0, tau_lim, np.inf)
    N = len(motion.t)
    zmp = np.empty((N, 2))
    zmp_pm = np.empty((N, 2))
    com = np.empty((N, 3))
    com_v = np.empty((N, 3))
    margin = np.empty(N)
    contacts = np.zeros(N, dtype=int)
    friction = np.zeros(N)
    support = np.ones(N)  # the ground's vertical force / the weight
    tau_ratio = np.zeros(N)
    polygons: list[np.ndarray] = []
    worst_tau = np.zeros(robot.nq)
    hulls: dict[tuple, tuple[np.ndarray, tuple | None]] = {}
    tau_all = np.zeros((N, robot.nq)) if torques else None
    for i in range(N):
        q, v, a = motion.q[i], motion.v[i], motion.a[i]
        pin.computeCentroidalMomentumTimeVariation(model, data, q, v, a)
        pin.updateFramePlacements(model, data)
        c = data.com[0].copy()
        dh = data.dhg
        f = dh.linear + mass * g
        dk = dh.angular
        fz = f[2] if abs(f[2]) > 1e-9 else 1e-9
        support[i] = f[2] / (mass * g[2]) if g[2] else 1.0
        zmp_pm[i] = c[0] - c[2] * f[0] / fz, c[1] - c[2] * f[1] / fz
        zmp[i] = c[0] - (c[2] * f[0] + dk[1]) / fz, c[1] - (c[2] * f[1] - dk[0]) / fz
        com[i] = c
        com_v[i] = data.hg.linear / mass
        friction[i] = float(np.hypot(f[0], f[1]) / fz) if f[2] > 0 else np.inf
        # contacts and support polygon
        in_contact, key = [], []
        for side, fid in sole_ids.items():
            M = data.oMf[fid]
            if M.translation[2] < CONTACT_HEIGHT and M.rotation[2, 2] > np.cos(0.05):
                in_contact.append(side)
                key.append((side, *np.round([*M.translation[:2], M.rotation[0, 0], M.rotation[1, 0]], 5)))
        contacts[i] = len(in_contact)
        # the polygon changes only when the contacts do (a sole in contact stays put, to 10 µm)
        cached = hulls.get(tuple(key))
        if cached is None:
            world_corners = []
            for side in in_contact if corners is not None else ():
                M = data.oMf[sole_ids[side]]
                world_corners.append(corners[side] @ M.rotation[:2, :2].T + M.translation[:2])
            poly = support_polygon(world_corners) if world_corners else np.zeros((0, 2))
            cached = hulls[tuple(key)] = (poly, _edges(poly))
        poly, edges = cached
        polygons.append(poly)
        margin[i] = _margin(poly, edges, zmp[i])
        if not torques:
            continue
        # inverse dynamics: least-norm contact wrenches balancing the base, then joint torques
        tau = pin.rnea(model, data, q, v, a)
        if in_contact:
            pin.computeJointJacobians(model, data, q)
            Jc = np.vstack(
                [pin.getFrameJacobian(model, data, sole_ids[s], pin.LOCAL_WORLD_ALIGNED) for s in in_contact]
            )
            A = Jc[:, :6].T  # (6, 6 n_contacts): the base rows of Jcᵀ
            if len(in_contact) == 2:
                share = load_shares(zmp[i], [data.oMf[sole_ids[s]].translation[:2] for s in in_contact])
                w = np.repeat(np.maximum(share, 1e-3), 6)  # weight of each contact's wrench
                AW = A * w  # = A W, W = diag(w): λ = W Aᵀ (A W Aᵀ)⁻¹ b minimises Σ |λ_k|² / w_k
                lam = w * (A.T @ np.linalg.lstsq(AW @ A.T, tau[:6], rcond=None)[0])
            else:
                lam = np.linalg.lstsq(A, tau[:6], rcond=None)[0]
            tau_j = tau[6:] - Jc[:, 6:].T @ lam
        else:
            tau_j = tau[6:]
        tau_all[i] = tau_j
        r = np.abs(tau_j) / tau_lim
        tau_ratio[i] = r.max()
        worst_tau = np.maximum(worst_tau, r)
    vel_r = np.abs(motion.qd_joints) / v_lim
    ref = (
        np.full((N, 2), np.nan) if zmp_reference is None else np.asarray(zmp_reference(motion.t), dtype=float)
    )
    step_of = np.full(N, -1, dtype=int)
    for k, (t0, t1) in enumerate(step_times or []):
        step_of[(motion.t >= t0) & (motion.t <= t1)] = k
    names = robot.joint_names
    report = BalanceReport(
        t=motion.t,
        zmp=zmp,
        zmp_point_mass=zmp_pm,
        zmp_ref=ref,
        com=com,
        com_velocity=com_v,
        margin=margin,
        contacts=contacts,
        polygons=polygons,
        friction=friction,
        velocity_ratio=vel_r.max(axis=1),
        torque_ratio=tau_ratio,
        acceleration_max=float(np.abs(motion.qdd_joints).max()),
        worst_velocity_joint=names[int(np.argmax(vel_r.max(axis=0)))],
        worst_torque_joint=names[int(np.argmax(worst_tau))],
        step_of_sample=step_of,
        tau=tau_all,
        support_ratio=support,
    )
    log.info(
        "balance: ZMP error max %.1f mm, margin min %.1f mm, velocity ratio %.2f, torque ratio %.2f",
        1e3 * np.nanmax(report.zmp_error) if zmp_reference is not None else float("nan"),
        1e3 * margin.min(),
        report.velocity_ratio.max(),
        tau_ratio.max(),
    )
    return report
