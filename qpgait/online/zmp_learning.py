"""The online walker's second preview stage: a ZMP reference corrected step by step from the
multibody ZMP of the knots it has solved.

Offline, Kajita's second stage (:mod:`qpgait.dynamics.second_stage`) measures the multibody ZMP
of the whole solved walk and feeds its error back through the preview controller. Online the
future is not solved yet, but a walk repeats itself: the error a step's swing leg and upper body
cause depends on the gait phase far more than on the command. So the walker learns it:

* after each solved knot, the multibody ZMP ``p_mb`` at the knot before it (central differences of
  three knots' floating-base configurations, pinocchio's centroidal dynamics) is compared with
  the ZMP reference ``r`` there; the error, in the stance foot's frame, goes into a profile over
  the step's phase ``τ = (t − t_start) / (t_end − t_start)``, one per swing side (each step
  also teaches the other side's profile its mirror image, at a lower gain);
* the profile is an iterative-learning correction ``c ← c + γ e`` (the error measured with the
  correction in force), and the preview tracks ``r − c`` on the steps to come: its cart-table ZMP
  then sits where the multibody ZMP of the robot lands on ``r``.

A step already under way keeps the reference it was planned with until the next refresh (the
preview's state never jumps); the first steps of a walk walk uncorrected.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from qpgait.robot import Robot

__all__ = ["ZmpLearner"]


class ZmpLearner:
    """Per-side profiles of the multibody ZMP error over a step's phase, learned from solved knots.

    Args:
        robot: the robot (its free-flyer model gives the centroidal dynamics).
        spacing: time between two observed knots [s].
        gain: learning gain γ of ``c ← c + γ e`` (0 < γ <= 1).
        bins: samples of each profile over the step's phase.
        limit: largest correction [m] (a profile never shifts the reference further).
        mirror: weight of what a step teaches the other side's profile, as its mirror image (y
            flipped): a humanoid's left and right steps are nearly mirror images when it walks
            straight (1: one shared profile; 0: each side learns alone, as a turn needs).

    Attributes:
        profiles: side → (bins, 2) correction in the stance foot's frame [m].
        observations: knots whose error was measured.
        last_error_m: the last error measured [m] (2,), world frame.
    """

    def __init__(
        self, robot: Robot, spacing: float, *, gain: float = 0.8, bins: int = 20, limit: float = 0.05,
        mirror: float = 0.5,
    ) -> None:
        self.model = robot.floating_model()
        self.data = self.model.createData()
        self.mass = float(sum(I.mass for I in self.model.inertias))
        self.g = -np.asarray(self.model.gravity.linear)
        self.mg = self.mass * self.g
        self.h = float(spacing)
        self.gain, self.limit = float(gain), float(limit)
        self.bins = int(bins)
        self.mirror = float(mirror)
        self.profiles = {s: np.zeros((self.bins, 2)) for s in ("left", "right")}
        self.seen = {"left": 0, "right": 0}  # observations of each side's own steps
        self.observations = 0
        self.last_error_m = np.zeros(2)
        self.pending: tuple[float, tuple[float, float]] | None = None  # (t, p_mb) of observe()
        self._window: list[tuple[float, np.ndarray]] = []  # (t, free-flyer q) of the last 3 knots
        self._phase = np.linspace(0.0, 1.0, self.bins)

    def reset_window(self) -> None:
        """Forget the last knots (after a jump of the walker's state)."""
        self._window.clear()

    def observe(self, t: float, R_world_base: np.ndarray, p_world_base: np.ndarray, q: np.ndarray) -> bool:
        """Add a solved knot (time [s], base pose, joints [rad]); True once the knot before it
        has a multibody ZMP (:attr:`pending`: ``(t, p_mb)``)."""
        x = np.empty(self.model.nq)
        x[:3] = p_world_base
        x[3:7] = pin.Quaternion(np.asarray(R_world_base)).coeffs()
        x[7:] = q
        w = self._window
        if w and x[3:7] @ w[-1][1][3:7] < 0:
            x[3:7] *= -1.0
        w.append((float(t), x))
        if len(w) > 3:
            del w[0]
        if len(w) < 3 or abs(w[2][0] - w[0][0] - 2 * self.h) > 1e-6:
            return False
        (_, x0), (t1, x1), (_, x2) = w
        d0 = pin.difference(self.model, x0, x1)
        d1 = pin.difference(self.model, x1, x2)
        v = (d0 + d1) * (0.5 / self.h)
        a = (d1 - d0) * (1.0 / (self.h * self.h))
        pin.computeCentroidalMomentumTimeVariation(self.model, self.data, x1, v, a)
        cx, cy, cz = self.data.com[0].tolist()
        dh = self.data.dhg
        fx, fy, fz = (dh.linear + self.mg).tolist()
        kx, ky, _ = dh.angular.tolist()
        fz = fz if abs(fz) > 1e-9 else 1e-9
        self.pending = (t1, (cx - (cz * fx + ky) / fz, cy - (cz * fy - kx) / fz))
        return True

    def learn(self, p_mb: np.ndarray, r: np.ndarray, side: str, tau: float, yaw: float) -> None:
        """``c ← c + γ e`` at phase ``tau`` of a step swinging ``side`` (stance yaw [rad]), with
        ``e = p_mb − r`` [m] (world)."""
        ex, ey = float(p_mb[0]) - float(r[0]), float(p_mb[1]) - float(r[1])
        self.last_error_m = np.array([ex, ey])
        self.observations += 1
        cth, sth = math.cos(yaw), math.sin(yaw)
        lx, ly = cth * ex + sth * ey, -sth * ex + cth * ey  # in the stance foot's frame
        # spread over the two bins around tau (linear interpolation's weights)
        x = min(max(tau, 0.0), 1.0) * (self.bins - 1)
        i = min(int(x), self.bins - 2)
        f = x - i
        other = "right" if side == "left" else "left"
        self.seen[side] += 1
        # the other side learns the mirror image only until it has walked a step of its own
        mirror = self.mirror if self.seen[other] < self.bins else 0.0
        lim = self.limit
        for name, gain, my in ((side, self.gain, 1.0), (other, self.gain * mirror, -1.0)):  # (y flipped)
            if gain:
                row = self.profiles[name]
                for k, wk in ((i, gain * (1.0 - f)), (i + 1, gain * f)):
                    row[k, 0] = min(max(row[k, 0] + wk * lx, -lim), lim)
                    row[k, 1] = min(max(row[k, 1] + wk * my * ly, -lim), lim)

    def correction(self, t: np.ndarray, steps) -> np.ndarray:
        """The learned correction ``c`` at times ``t`` [s] (world, (len(t), 2) [m]); 0 outside
        the ``steps`` (:class:`~qpgait.gait.Step` s, in time order)."""
        t = np.asarray(t, dtype=float)
        out = np.zeros(t.shape + (2,))
        if not steps or not self.observations:
            return out
        starts = np.array([s.t_start for s in steps])
        ends = np.array([s.t_end for s in steps])
        k = np.searchsorted(starts, t, side="right") - 1
        inside = (k >= 0) & (t <= ends[np.maximum(k, 0)])
        if not inside.any():
            return out
        for j in np.unique(k[inside]):
            s = steps[int(j)]
            sel = inside & (k == j)
            tau = (t[sel] - s.t_start) / max(s.t_end - s.t_start, 1e-9)
            prof = self.profiles[s.swing]
            local = np.stack([np.interp(tau, self._phase, prof[:, i]) for i in (0, 1)], -1)
            yaw = s.stance_foot.yaw
            cth, sth = math.cos(yaw), math.sin(yaw)
            out[sel, 0] = cth * local[:, 0] - sth * local[:, 1]
            out[sel, 1] = sth * local[:, 0] + cth * local[:, 1]
        return out
