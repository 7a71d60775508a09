"""The balance analysis as it was before it was vectorised (one Python pass per sample, a hull per
contact set): the reference the fast :func:`qpgait.dynamics.analyse_balance` must agree with to
round-off (tests/test_balance_speed.py). Kept verbatim; not used by the library."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from qpgait.dynamics.balance import BalanceReport
from qpgait.dynamics.trajectory import WholeBodyMotion
from qpgait.robot import Robot
from qpgait.robot.frames import frame_id

CONTACT_HEIGHT = 1e-3


def _log(*args) -> None:
    pass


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


def _polygon_margin(polygon: np.ndarray, p: np.ndarray) -> float:
    """Signed distance [m] of point ``p`` to a convex CCW polygon's boundary: > 0 inside."""
    return _margin(polygon, _edges(polygon), np.asarray(p, dtype=float))



def reference_analyse_balance(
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
    _log(
        "balance: ZMP error max %.1f mm, margin min %.1f mm, velocity ratio %.2f, torque ratio %.2f",
        1e3 * np.nanmax(report.zmp_error) if zmp_reference is not None else float("nan"),
        1e3 * margin.min(),
        report.velocity_ratio.max(),
        tau_ratio.max(),
    )
    return report
