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
    """Convex hull of 2-D points, counter-clockwise (Andrew's monotone chain), shape (m, 2).

    The points are rounded to 1e-12 m and sorted (x, then y); the chain runs on Python floats (the
    few corners of two soles: faster than on numpy scalars, the same arithmetic).
    """
    pts = sorted(set(map(tuple, np.round(np.asarray(points, dtype=float), 12).tolist())))
    if len(pts) < 3:
        return np.array(pts, dtype=float).reshape(-1, 2)

    def chain(seq) -> list:
        out: list = []
        for p in seq:
            while len(out) >= 2:
                (ox, oy), (ax, ay) = out[-2], out[-1]
                if (ax - ox) * (p[1] - oy) - (ay - oy) * (p[0] - ox) > 0:
                    break
                out.pop()
            out.append(p)
        return out

    return np.array(chain(pts)[:-1] + chain(pts[::-1])[:-1], dtype=float)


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
    e = np.concatenate((polygon[1:], polygon[:1])) - a
    L2 = np.einsum("ij,ij->i", e, e)
    inward = np.stack((-e[:, 1], e[:, 0]), axis=1) / np.sqrt(L2)[:, None]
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


def _margins(polygon: np.ndarray, edges: tuple | None, P: np.ndarray) -> np.ndarray:
    """:func:`_margin` of each point of ``P`` (n, 2) at once (the same arithmetic, per point)."""
    if edges is None:
        if not len(polygon):
            return np.full(len(P), -np.inf)
        gap = P[:, None, :] - polygon[None, :, :]
        return -np.sqrt(gap[..., 0] ** 2 + gap[..., 1] ** 2).min(axis=1)
    a, e, L2, inward = edges
    d = P[:, None, :] - a[None, :, :]  # (n, m, 2)
    signed = inward[:, 0] * d[..., 0] + inward[:, 1] * d[..., 1]
    out = signed.min(axis=1)
    outside = out < 0
    if outside.any():
        do = d[outside]
        s = np.clip((e[:, 0] * do[..., 0] + e[:, 1] * do[..., 1]) / L2, 0.0, 1.0)
        gap = do - s[..., None] * e
        out[outside] = -np.sqrt((gap[..., 0] ** 2 + gap[..., 1] ** 2).min(axis=1))
    return out


def _contact_polygons(
    p_sole: dict[str, np.ndarray], R_sole: dict[str, np.ndarray], corners: dict | None
) -> tuple[np.ndarray, np.ndarray, list[tuple[np.ndarray, tuple | None]]]:
    """Soles in contact per sample and the support polygon of each distinct contact set.

    Returns ``(in_contact (N, 2) bool [left, right], group (N,) polygon index, [(polygon, edges)])``;
    a polygon is built once per distinct set of sole placements (a sole in contact stays put, to
    10 µm), from the first sample that has it.
    """
    sides = ("left", "right")
    in_contact = np.stack(
        [(p_sole[s][:, 2] < CONTACT_HEIGHT) & (R_sole[s][:, 2, 2] > np.cos(0.05)) for s in sides], axis=1
    )
    cols = []
    for k, s in enumerate(sides):
        pose = np.round(np.c_[p_sole[s][:, :2], R_sole[s][:, 0, 0], R_sole[s][:, 1, 0]], 5)
        cols.append(np.c_[in_contact[:, k], np.where(in_contact[:, [k]], pose, 0.0)])
    keys = np.hstack(cols)
    _, first, group = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    hulls = []
    for i in first:
        world_corners = []
        for k, s in enumerate(sides if corners is not None else ()):
            if in_contact[i, k]:
                world_corners.append(corners[s] @ R_sole[s][i, :2, :2].T + p_sole[s][i, :2])
        poly = support_polygon(world_corners) if world_corners else np.zeros((0, 2))
        hulls.append((poly, _edges(poly)))
    return in_contact, np.asarray(group).reshape(-1), hulls


def _contact_torques(
    model: pin.Model,
    data: pin.Data,
    motion: WholeBodyMotion,
    sole_ids: dict[str, int],
    in_contact: np.ndarray,
    zmp: np.ndarray,
    p_sole: dict[str, np.ndarray],
) -> np.ndarray:
    """Joint torques of the inverse dynamics with the least-norm contact wrenches, (N, nq).

    Per sample: RNEA and the soles' Jacobians (pinocchio); then, for all samples of one kind at
    once, the contact wrenches balancing the base's six equations (weighted by the load shares in
    double support) and the joint torques ``τ - J_cᵀ λ``.
    """
    sides = ("left", "right")
    N, nv = len(motion.t), model.nv
    tau = np.empty((N, nv))
    J = {s: np.zeros((N, 6, nv)) for s in sides}
    for i in range(N):
        q = motion.q[i]
        tau[i] = pin.rnea(model, data, q, motion.v[i], motion.a[i])
        if in_contact[i, 0] or in_contact[i, 1]:
            pin.computeJointJacobians(model, data, q)
            for k, s in enumerate(sides):
                if in_contact[i, k]:
                    J[s][i] = pin.getFrameJacobian(model, data, sole_ids[s], pin.LOCAL_WORLD_ALIGNED)
    tau_j = tau[:, 6:].copy()
    for k, s in enumerate(sides):  # single support: the six base equations fix the sole's wrench
        one = in_contact[:, k] & ~in_contact[:, 1 - k]
        if one.any():
            Jc = J[s][one]
            lam = np.linalg.solve(np.swapaxes(Jc[:, :, :6], 1, 2), tau[one, :6, None])[..., 0]
            tau_j[one] -= np.einsum("nkj,nk->nj", Jc[:, :, 6:], lam)
    two = in_contact[:, 0] & in_contact[:, 1]
    if two.any():
        Jc = np.concatenate([J["left"][two], J["right"][two]], axis=1)  # (n, 12, nv)
        a, b = p_sole["left"][two, :2], p_sole["right"][two, :2]
        d = b - a
        L2 = np.einsum("ij,ij->i", d, d)
        s_share = np.clip(np.einsum("ij,ij->i", zmp[two] - a, d) / np.where(L2 < 1e-12, 1.0, L2), 0.0, 1.0)
        s_share = np.where(L2 < 1e-12, 0.5, s_share)
        w = np.repeat(np.maximum(np.c_[1.0 - s_share, s_share], 1e-3), 6, axis=1)  # (n, 12)
        A = np.swapaxes(Jc[:, :, :6], 1, 2)  # (n, 6, 12): the base rows of Jcᵀ
        AWAt = np.einsum("nik,nk,njk->nij", A, w, A)  # λ = W Aᵀ (A W Aᵀ)⁻¹ b minimises Σ |λ_k|² / w_k
        y = np.linalg.solve(AWAt, tau[two, :6, None])[..., 0]
        lam = w * np.einsum("nik,ni->nk", A, y)
        tau_j[two] -= np.einsum("nkj,nk->nj", Jc[:, :, 6:], lam)
    return tau_j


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

    One pinocchio pass per sample (centroidal dynamics, the two soles' placements; RNEA and the
    soles' Jacobians when ``torques``); everything else for all samples at once, and one support
    polygon per distinct set of sole placements.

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
    sides = ("left", "right")
    sole_ids = {s: frame_id(model, robot.frames[f"{s}_foot"]) for s in sides}
    corners = {s: robot.soles[s].corners() for s in sides} if robot.soles else None
    v_lim = np.asarray(model.velocityLimit[6:], dtype=float)
    tau_lim = np.asarray(model.effortLimit[6:], dtype=float)
    v_lim = np.where(v_lim > 0, v_lim, np.inf)
    tau_lim = np.where(tau_lim > 0, tau_lim, np.inf)
    N = len(motion.t)
    com = np.empty((N, 3))
    dh = np.empty((N, 6))  # rate of the centroidal momentum: linear, angular
    h_lin = np.empty((N, 3))
    p_sole = {s: np.empty((N, 3)) for s in sides}
    R_sole = {s: np.empty((N, 3, 3)) for s in sides}
    ccmtv, update_frame = pin.computeCentroidalMomentumTimeVariation, pin.updateFramePlacement
    fid_l, fid_r = sole_ids["left"], sole_ids["right"]
    p_l, p_r, R_l, R_r = p_sole["left"], p_sole["right"], R_sole["left"], R_sole["right"]
    for i, (q, v, a) in enumerate(zip(motion.q, motion.v, motion.a)):
        ccmtv(model, data, q, v, a)
        com[i] = data.com[0]
        dh[i] = data.dhg.vector
        h_lin[i] = data.hg.linear
        M = update_frame(model, data, fid_l)
        p_l[i], R_l[i] = M.translation, M.rotation
        M = update_frame(model, data, fid_r)
        p_r[i], R_r[i] = M.translation, M.rotation
    f = dh[:, :3] + mass * g
    dk = dh[:, 3:]
    fz = np.where(np.abs(f[:, 2]) > 1e-9, f[:, 2], 1e-9)
    support = f[:, 2] / (mass * g[2]) if g[2] else np.ones(N)  # the ground's vertical force / the weight
    c = com
    zmp_pm = np.c_[c[:, 0] - c[:, 2] * f[:, 0] / fz, c[:, 1] - c[:, 2] * f[:, 1] / fz]
    zmp = np.c_[c[:, 0] - (c[:, 2] * f[:, 0] + dk[:, 1]) / fz, c[:, 1] - (c[:, 2] * f[:, 1] - dk[:, 0]) / fz]
    com_v = h_lin / mass
    friction = np.where(f[:, 2] > 0, np.hypot(f[:, 0], f[:, 1]) / fz, np.inf)
    in_contact, group, hulls = _contact_polygons(p_sole, R_sole, corners)
    contacts = in_contact.sum(axis=1).astype(int)
    margin = np.empty(N)
    for k, (poly, edges) in enumerate(hulls):
        rows = group == k
        margin[rows] = _margins(poly, edges, zmp[rows])
    polygons = [hulls[k][0] for k in group]
    if torques:
        tau_all = _contact_torques(model, data, motion, sole_ids, in_contact, zmp, p_sole)
        r = np.abs(tau_all) / tau_lim
        tau_ratio = r.max(axis=1)
        worst_tau = r.max(axis=0)
    else:
        tau_all, tau_ratio, worst_tau = None, np.zeros(N), np.zeros(robot.nq)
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
