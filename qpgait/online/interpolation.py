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

import numpy as np

__all__ = ["Quintic", "evaluate", "quintic_segment"]

#: the segment's coefficients: q(s) = q0 + s (v0 + s (c2 + s (c3 + s (c4 + s c5)))) [rad]
Quintic = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def quintic_segment(Q: list[np.ndarray]) -> Quintic:
    """The interval's quintic from the six knots ``Q = [q(j−2), ..., q(j+3)]`` (arrays of one
    shape); coefficients in the interval's normalised time ``s``."""
    q0, q1 = Q[2], Q[3]
    v0 = (Q[0] - Q[4]) / 12.0 + (Q[3] - Q[1]) * (2.0 / 3.0)  # h q̇ at knot j
    v1 = (Q[1] - Q[5]) / 12.0 + (Q[4] - Q[2]) * (2.0 / 3.0)  # ... at j + 1
    a0 = (16.0 * (Q[1] + Q[3]) - (Q[0] + Q[4]) - 30.0 * Q[2]) / 12.0  # h² q̈ at knot j
    a1 = (16.0 * (Q[2] + Q[4]) - (Q[1] + Q[5]) - 30.0 * Q[3]) / 12.0
    d = q1 - q0
    c3 = 10.0 * d - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1
    c4 = -15.0 * d + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1
    c5 = 6.0 * d - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1
    return q0, v0, 0.5 * a0, c3, c4, c5


def evaluate(seg: Quintic, s: float, h: float) -> tuple[np.ndarray, np.ndarray]:
    """``(q, q̇)`` of a segment at normalised time ``s`` (knot spacing ``h`` [s]); fresh arrays."""
    q0, v0, c2, c3, c4, c5 = seg
    q = q0 + s * (v0 + s * (c2 + s * (c3 + s * (c4 + s * c5))))
    qd = (v0 + s * (2.0 * c2 + s * (3.0 * c3 + s * (4.0 * c4 + s * (5.0 * c5))))) / h
    return q, qd
