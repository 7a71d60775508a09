"""The capture-point bounds of a push: the largest constant horizontal force on the CoM, for a
given duration, that the ankle strategy alone and the ankle with one adjusted step can capture,
on the linear inverted pendulum (LIPM). ``docs/control.md`` has the derivation.

With a force ``F`` the LIPM's DCM obeys ``ξ̇ = ω (ξ − p) + F / (m ω)``; its error to the
reference, the ZMP held at the ankle's bound ``d`` (the best the ankle can do), grows over the
push of ``Δt`` to ``e = (F / (m ω²) − d) (exp(ω Δt) − 1)``. The ankle captures it if ``e ≤ d``;
a step ``τ`` after the push that can land up to ``ΔL`` further than planned captures it if
``e ≤ d + ΔL exp(−ω τ)`` (the error grows as ``d + (e − d) exp(ω τ)`` until the landing, which
takes ``ΔL`` off, and the new stance ankle holds ``d`` again).
"""

from __future__ import annotations

import math
from typing import NamedTuple

__all__ = ["PushBounds", "push_bounds"]


class PushBounds(NamedTuple):
    """The largest capturable push forces [N]: the ankle strategy alone, with one step; and
    their ratio [-]."""

    ankle: float
    one_step: float

    @property
    def ratio(self) -> float:
        return self.one_step / self.ankle


def push_bounds(
    mass: float, omega: float, d: float, extra_reach: float, tau: float, duration: float
) -> PushBounds:
    """The LIPM's push bounds (see the module's text).

    Args:
        mass: the robot's mass [kg].
        omega: ``√(g / z_c)`` [1/s].
        d: the ankle's ZMP margin in the push's direction (sole edge to the reference ZMP) [m].
        extra_reach: how much further than planned the swing foot can land in that direction [m].
        tau: from the push's end to the swing foot's touchdown [s].
        duration: the push's duration ``Δt`` [s].
    """
    k = mass * omega * omega
    grow = math.expm1(omega * duration)
    ankle = k * (d + d / grow)
    step = k * (d + (d + extra_reach * math.exp(-omega * tau)) / grow)
    return PushBounds(ankle, step)
