"""The least-squares search of a drafted robot's bent-knee home posture (``qpgait robot init``).

Starting from straight legs with flat feet, :class:`HomeSearch` finds joint angles, inside the
joint limits, that lower the pelvis by the crouch, keep the soles flat and where they were, the CoM
above the feet and the arms alongside (:func:`qpgait.robot.draft.draft_spec` uses it).
"""

from __future__ import annotations

import logging
import math
from typing import Any

import numpy as np
import pinocchio as pin

from qpgait.robot.spec import RobotSpec

__all__ = ["HomeSearch", "inner_limits"]

log = logging.getLogger(__name__)


def inner_limits(lo: float, hi: float, margin: float = 0.05) -> tuple[float, float]:
    """The strict interior kept for home: ``margin`` [rad] or 3 % of the range (whichever is larger,
    at most 10 % of it) from each limit."""
    m = min(max(margin, 0.03 * (hi - lo)), 0.1 * (hi - lo))
    return lo + m, hi - m


class HomeSearch:
    """Least squares for the bent-knee home posture, inside the joint limits."""

    def __init__(self, model, frame_ids, doc, q0, q_zero, crouch, R_world, knees):
        self.model = model
        self.data = model.createData()
        self.ids = frame_ids
        self.q0 = q0
        self.q_zero = q_zero
        self.knees = {s: model.idx_qs[model.getJointId(n)] for s, n in knees.items()}
        self.crouch = crouch
        self.R_world = R_world
        self.up = R_world[:, 2]
        self.fwd = R_world[:, 0]
        self.left = R_world[:, 1]
        self.legs = {
            s: np.array([model.idx_qs[model.getJointId(n)] for n in doc["limbs"][f"{s}_leg"]], dtype=int)
            for s in ("left", "right")
        }
        self.leg_joints = {
            s: [model.getJointId(n) for n in doc["limbs"][f"{s}_leg"]] for s in ("left", "right")
        }
        self.arms = {s: [model.getJointId(n) for n in doc["limbs"][f"{s}_arm"]] for s in ("left", "right")}
        root = model.inertias[0]
        self.m_root, self.c_root = float(root.mass), np.array(root.lever, dtype=float)
        self.soles = self._sole_offsets(doc)

    def _sole_offsets(self, doc) -> dict[str, np.ndarray]:
        """Sole centres in the foot frames [m]: the spec's ``feet``, else qpgait's own search."""
        from qpgait.robot.model import build_robot

        feet = doc.get("feet")
        if feet and feet.get("sole_offset"):
            x, y, z = feet["sole_offset"]
            return {"left": np.array([x, y, z]), "right": np.array([x, -y, z])}
        try:
            spec = dict(doc)
            spec["home"] = {
                self.model.names[j]: float(self.q0[self.model.idx_qs[j]])
                for j in range(1, self.model.njoints)
            }
            robot = build_robot(RobotSpec.model_validate(spec))
            return {s: np.asarray(robot.soles[s].p_foot_sole, dtype=float) for s in ("left", "right")}
        except Exception as exc:  # noqa: BLE001 - the draft still works with the foot frames
            log.info("sole search failed (%s); using the foot frames", exc)
            return {s: np.zeros(3) for s in ("left", "right")}

    def com(self, q: np.ndarray) -> np.ndarray:
        c = pin.centerOfMass(self.model, self.data, q, False)
        m = float(self.data.mass[0])
        if m <= 0.0:  # every moving link massless (pinocchio's CoM is then 0/0): the root's
            return self.c_root.copy()
        return (m * c + self.m_root * self.c_root) / (m + self.m_root)

    def _feet(self, q: np.ndarray):
        pin.framesForwardKinematics(self.model, self.data, q)
        out = {}
        for s in ("left", "right"):
            T = self.data.oMf[self.ids[f"{s}_foot"]]
            out[s] = (T.rotation.copy(), T.act(self.soles[s]).copy())
        return out

    def solve(self) -> tuple[np.ndarray, dict[str, Any]]:
        from scipy.optimize import least_squares

        model = self.model
        q = self.q0.copy()
        lo = np.array(model.lowerPositionLimit, dtype=float)
        hi = np.array(model.upperPositionLimit, dtype=float)
        inner_lo, inner_hi = np.empty_like(lo), np.empty_like(hi)
        for i in range(model.nq):
            inner_lo[i], inner_hi[i] = inner_limits(lo[i], hi[i])
        # arms: elbows bent a little (away from the straight-arm singularity)
        for s in ("left", "right"):
            e = self._elbow(s)
            if e is not None:
                i = model.idx_qs[e]
                sign = 1.0 if inner_hi[i] - q[i] >= q[i] - inner_lo[i] else -1.0
                q[i] = float(np.clip(q[i] + sign * 0.3, inner_lo[i], inner_hi[i]))
        q = np.clip(q, inner_lo, inner_hi)
        start = self._feet(self.q_zero)  # feet flat, legs straight
        # leg length: hip (first leg joint) to foot frame, legs straight
        pin.framesForwardKinematics(model, self.data, self.q_zero)
        legs = []
        for s in ("left", "right"):
            hip = self.data.oMi[self.leg_joints[s][0]].translation
            foot = self.data.oMf[self.ids[f"{s}_foot"]].translation
            legs.append(float(abs((hip - foot) @ self.up)))
        L = float(np.mean(legs))
        drop = self.crouch * L
        cols = np.concatenate([self.legs["left"], self.legs["right"]])
        cols = cols[inner_hi[cols] - inner_lo[cols] > 1e-9]  # a leg joint with no range stays where it is
        # knees: start bent so that the two-segment leg is shorter by `drop`
        theta = 2.0 * math.acos(max(0.0, 1.0 - self.crouch))
        x_start = q.copy()
        for s in ("left", "right"):
            k = self.knees[s]
            sign = 1.0 if inner_hi[k] - q[k] >= q[k] - inner_lo[k] else -1.0
            x_start[k] = float(np.clip(q[k] + sign * theta, inner_lo[k], inner_hi[k]))

        def unpack(x):
            qq = q.copy()
            qq[cols] = x[:-2]
            return qq, x[-2], x[-1]

        def residual(x):
            qq, dx, dy = unpack(x)
            feet = self._feet(qq)
            r = []
            for s in ("left", "right"):
                R0, p0 = start[s]
                R, p = feet[s]
                r.append(L * pin.log3(R0.T @ R))
                target = p0 + dx * self.fwd + dy * self.left + drop * self.up
                r.append(10.0 * (p - target))
            c = self.com(qq)
            mid = 0.5 * (feet["left"][1] + feet["right"][1])
            d = c - mid
            r.append(10.0 * np.array([d @ self.fwd, d @ self.left]))
            r.append(1e-3 * L * (x[:-2] - x_start[cols]))
            return np.concatenate(r)

        x0 = np.concatenate([x_start[cols], [0.0, 0.0]])
        b_lo = np.concatenate([inner_lo[cols], [-L, -L]])
        b_hi = np.concatenate([inner_hi[cols], [L, L]])
        x0 = np.clip(x0, b_lo + 1e-9, b_hi - 1e-9)
        sol = least_squares(
            residual, x0, bounds=(b_lo, b_hi), xtol=1e-12, ftol=1e-12, gtol=1e-12, max_nfev=400
        )
        qh, dx, dy = unpack(sol.x)
        feet = self._feet(qh)
        tilt = max(float(np.linalg.norm(pin.log3(start[s][0].T @ feet[s][0]))) for s in ("left", "right"))
        pos_err = max(
            float(
                np.linalg.norm(feet[s][1] - (start[s][1] + dx * self.fwd + dy * self.left + drop * self.up))
            )
            for s in ("left", "right")
        )
        c = self.com(qh)
        mid = 0.5 * (feet["left"][1] + feet["right"][1])
        d = c - mid
        shorter = float(np.mean([(feet[s][1] - start[s][1]) @ self.up for s in ("left", "right")]))
        info = {
            "leg": L,
            "crouch": shorter,
            "tilt": tilt,
            "com": (float(d @ self.fwd), float(d @ self.left)),
            "residual": max(tilt, pos_err),
        }
        return qh, info

    def _elbow(self, side: str) -> int | None:
        """The arm's elbow: the joint that most changes the distance from the shoulder's centre
        (the point nearest, in least squares, to the axes of the arm's first three joints, about
        which the shoulder joints turn the arm without changing it) to the hand."""
        from qpgait.robot.model import hip_centre

        arm = self.arms[side]
        hand = self.ids.get(f"{side}_hand")
        if len(arm) < 3 or hand is None:
            return None
        pin.framesForwardKinematics(self.model, self.data, self.q_zero)
        centre = hip_centre(self.model, self.data, tuple(self.model.names[j] for j in arm))
        best, best_d = None, 1e-3
        for j in arm[1:]:
            i = self.model.idx_qs[j]
            dist = []
            for v in (self.q_zero[i], self.q_zero[i] + 0.5):
                q = self.q_zero.copy()
                q[i] = v
                pin.framesForwardKinematics(self.model, self.data, q)
                dist.append(np.linalg.norm(self.data.oMf[hand].translation - centre))
            if abs(dist[1] - dist[0]) > best_d:
                best, best_d = j, abs(dist[1] - dist[0])
        return best
