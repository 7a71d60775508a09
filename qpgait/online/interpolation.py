"""The online walker's output between IK knots: a C² quintic Hermite through equally spaced knots.

Between knots ``j`` and ``j + 1`` (spacing ``h``, ``s = t / h − j`` in [0, 1]) the posture is the
quintic with the knots' positions, and at each end the velocity and acceleration of the
fourth-order central differences of the five knots around it:

    h q̇(k) ≈ (q(k−2) − q(k+2)) / 12 + 2 (q(k+1) − q(k−1)) / 3
    h² q̈(k) ≈ (16 (q(k−1) + q(k+1)) − (q(k−2) + q(k+2)) − 30 q(k)) / 12

Both ends of every interval use the same estimates, so position, velocity and acceleration are
continuous from one interval to the next (C²), and a quartic is reproduced exactly (the error is
O(h⁵) in position for a smooth motion). The interval needs the knots ``j − 2 .. j + 3``.
"""

from __future__ import annotations

from collections import deque

import numpy as np

__all__ = ["KnotInterpolator", "Quintic", "evaluate", "quintic_segment"]

#: the segment's coefficients, one row per power of ``s``:
#: q(s) = C[0] + s (C[1] + s (C[2] + s (C[3] + s (C[4] + s C[5])))) [rad], shape (6, n)
Quintic = np.ndarray


def _coefficients(Q: list[np.ndarray]) -> Quintic:
    """The quintic's coefficients from the six knots, term by term (see the module's formulas)."""
    q0, q1 = Q[2], Q[3]
    v0 = (Q[0] - Q[4]) / 12.0 + (Q[3] - Q[1]) * (2.0 / 3.0)  # h q̇ at knot j
    v1 = (Q[1] - Q[5]) / 12.0 + (Q[4] - Q[2]) * (2.0 / 3.0)  # ... at j + 1
    a0 = (16.0 * (Q[1] + Q[3]) - (Q[0] + Q[4]) - 30.0 * Q[2]) / 12.0  # h² q̈ at knot j
    a1 = (16.0 * (Q[2] + Q[4]) - (Q[1] + Q[5]) - 30.0 * Q[3]) / 12.0
    d = q1 - q0
    c3 = 10.0 * d - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1
    c4 = -15.0 * d + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1
    c5 = 6.0 * d - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1
    return np.array([q0, v0, 0.5 * a0, c3, c4, c5], dtype=float)


#: the coefficients are linear in the knots: C = _KNOTS_TO_COEFFICIENTS @ [q(j−2); ...; q(j+3)]
_KNOTS_TO_COEFFICIENTS = _coefficients(list(np.eye(6)))


def quintic_segment(Q: list[np.ndarray]) -> Quintic:
    """The interval's quintic from the six knots ``Q = [q(j−2), ..., q(j+3)]`` (arrays of one
    shape); coefficients in the interval's normalised time ``s``, as a (6, n) array (one
    product of a constant 6 × 6 matrix with the knots)."""
    return np.dot(_KNOTS_TO_COEFFICIENTS, np.array(Q, dtype=float))


def evaluate(seg: Quintic, s: float, h: float) -> tuple[np.ndarray, np.ndarray]:
    """``(q, q̇)`` of a segment at normalised time ``s`` (knot spacing ``h`` [s]); fresh arrays.

    One (2 × 6) · (6 × n) product (the online walker evaluates a segment every control period)."""
    s2 = s * s
    s3 = s2 * s
    s4 = s3 * s
    r = 1.0 / h
    P = np.array(
        [[1.0, s, s2, s3, s4, s4 * s], [0.0, r, 2.0 * s * r, 3.0 * s2 * r, 4.0 * s3 * r, 5.0 * s4 * r]]
    )
    out = np.dot(P, seg)
    return out[0], out[1]


class KnotInterpolator:
    """The online walker's output between its IK knots: the last knots (``h`` apart, the first
    at ``t0``), the quintic of each interval computed once, and the posture between knots
    clamped to the joint limits and the speed bounds the knots were solved with.

    Args:
        h: knot spacing [s].
        q_min, q_max: joint limits [rad] (nq,).
        v_max: joint speed bounds [rad/s] (nq,), or None.
        keep: knots kept (the interval ``j`` needs ``j − 2 .. j + 3``; knots before the first
            kept or after the last repeat them).
    """

    def __init__(
        self, h: float, q_min: np.ndarray, q_max: np.ndarray, v_max: np.ndarray | None = None, keep: int = 8
    ) -> None:
        self.h = float(h)
        self.q_min, self.q_max = q_min, q_max
        self.v_max = v_max
        self._v_min = None if v_max is None else -v_max
        #: ``(t [s], q [rad])`` of the last knots, oldest first
        self.knots: deque[tuple[float, np.ndarray]] = deque(maxlen=keep)
        self._segments: dict[int, Quintic] = {}

    def add(self, t: float, q: np.ndarray) -> None:
        """Append the knot at time ``t`` [s] (the next on the grid) with posture ``q`` [rad]."""
        self.knots.append((t, q))

    def last_two(self) -> tuple[np.ndarray, np.ndarray]:
        """The postures of the last two knots (older first)."""
        return self.knots[-2][1], self.knots[-1][1]

    def segment(self, j: int) -> Quintic:
        """The quintic of the interval between knots j and j + 1, computed once; kept for the
        interval before, the one and the one after."""
        seg = self._segments.get(j)
        if seg is not None:
            return seg
        ks = self.knots
        base = j - int(round(ks[0][0] / self.h))
        seg = quintic_segment([ks[min(max(base + d, 0), len(ks) - 1)][1] for d in range(-2, 4)])
        self._segments = {k: v for k, v in self._segments.items() if k >= j - 1}
        self._segments[j] = seg
        return seg

    def at(self, t: float, j: int) -> tuple[np.ndarray, np.ndarray]:
        """``(q, q̇)`` at time ``t`` [s] between knots j and j + 1 (C²: no acceleration steps for
        a torque feedforward)."""
        q, qd = evaluate(self.segment(j), t / self.h - j, self.h)
        # the polynomial may overshoot a knot that sits on a limit (a straight knee): clamp, and
        # hold the velocity inside the speed bounds the knots were solved with
        np.minimum(np.maximum(q, self.q_min, out=q), self.q_max, out=q)
        if self.v_max is not None:
            np.minimum(np.maximum(qd, self._v_min, out=qd), self.v_max, out=qd)
        return q, qd
