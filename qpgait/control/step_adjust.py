"""Step adjustment: when the DCM error outgrows what the ankle can take back, move the landing.

The ankle strategy (:mod:`qpgait.control.stabilizer`) moves the ZMP by ``Δp = sat(k e)`` for a
DCM error ``e`` (relative to the support); the error then obeys ``ė = ω (e − Δp)``. Per axis
of the world, with the shift saturated to ``[lo, hi]`` (the support polygon and ``max_shift``
around the support point):

* ``|k e| ≤`` the bound: ``e(t) = e₀ exp(−ω (k − 1) t)`` — it dies out;
* beyond it, at ``d`` (``hi`` or ``lo``): ``e(t) = d + (e₀ − d) exp(ω t)`` — it dies out down to
  ``d / k`` (then as above) if ``|e₀| < |d|``, and grows for ever if ``|e₀| > |d|``: the ankle
  strategy cannot capture it.

:func:`predict_error` gives ``e`` at the next touchdown ``τ`` ahead. When ``|e₀| > |d|`` the
part ``e − d`` is what no ankle torque takes back: :func:`landing_correction` moves the swing
foot's landing by it, ``(e₀ − d) exp(ω τ)`` — after the landing the measured DCM is ``d`` from
where the reference has it relative to the new support, which the new stance ankle holds and
brings back. (Moving it by the whole ``e(τ)`` jumps by ``d`` when the error crosses the bound:
a landing that hops from one period to the next.) The landing is clamped to the robot's reach
(:class:`StepReach`, in the stance sole's frame, never crossing the feet) and handed to the
walker (:meth:`qpgait.online.Walker.retarget_landing`): the step under way if there is time to
blend its swing, else the next one. Called every control period, the landing is corrected by
the residual error the reference still sees (the walker's CoM reacts to the new footholds).

The extrapolation ``exp(ω τ)`` (11× over paper24's 0.4 s swing) turns a few millimetres beyond
the bound into a full-reach step, and the measured error is not always the divergence the model
has: right after a double support the ankle may already have turned it round, and every move of
a landing re-plans the very reference the error is measured against. So a landing moves only
along an axis whose excess **still grows** (:func:`still_diverging`): measured over the last
``growth_window`` against the same reference (no move in between), at least ``growth_fraction``
of the model's divergence rate ``ω``, in the same direction. A landing once moved along an axis is
never moved back past its planned place on that axis (:func:`keep_direction`): the feedback on
a moved reference would otherwise swing it from side to side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from qpgait.errors import ParameterError
from qpgait.gait import Foothold

__all__ = [
    "StepAdjustSettings",
    "StepReach",
    "adjusted_landing",
    "clamp_to_reach",
    "excess",
    "landing_correction",
    "keep_direction",
    "predict_error",
    "still_diverging",
]


@dataclass(frozen=True)
class StepReach:
    """Where a swing foot may land, in the stance sole's frame [m].

    Attributes:
        forward, backward: the largest step ahead and behind the stance foot [m].
        min_width, max_width: the lateral distance of the feet's centres, smallest (the feet
            must not collide or cross) and largest [m].
    """

    forward: float
    backward: float
    min_width: float
    max_width: float

    def __post_init__(self) -> None:
        for name in ("forward", "backward", "min_width", "max_width"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ParameterError(f"got {v!r}; must be a finite number > 0", field=name)
        if self.min_width >= self.max_width:
            raise ParameterError(
                f"got min_width {self.min_width!r} >= max_width {self.max_width!r}", field="min_width"
            )

    #: per metre of leg: the reach forward and backward (alike: the scenarios walk both ways;
    #: paper24's walks backwards), the width added to the step width
    FORWARD_PER_LEG, BACKWARD_PER_LEG, WIDER_PER_LEG = 0.35, 0.35, 0.25
    #: the narrowest stance, as a fraction of the step width
    MIN_WIDTH_FRACTION = 0.75

    @classmethod
    def for_robot(cls, leg_length: float, step_width: float) -> StepReach:
        """The default reach of a robot of leg ``leg_length`` [m] walking ``step_width`` [m] apart:
        0.35 leg ahead or behind, from 0.75 to 1 step width + 0.25 leg sideways (Talos: 0.30 m
        ahead or behind; paper24: 0.10 m)."""
        return cls(
            forward=cls.FORWARD_PER_LEG * leg_length,
            backward=cls.BACKWARD_PER_LEG * leg_length,
            min_width=cls.MIN_WIDTH_FRACTION * step_width,
            max_width=step_width + cls.WIDER_PER_LEG * leg_length,
        )


@dataclass(frozen=True)
class StepAdjustSettings:
    """Settings of the step adjustment (SI units).

    Attributes:
        enabled: adjust the steps (off: the ankle strategy alone).
        threshold: the predicted DCM error at touchdown [m] under which the landing stays as
            planned; None: ``threshold_per_leg`` × the leg.
        min_change: the smallest change of a landing handed to the walker [m]; None:
            ``min_change_per_leg`` × the leg.
        threshold_per_leg, min_change_per_leg: the defaults per metre of leg [-].
        reach: where a foot may land; None: :meth:`StepReach.for_robot`.
        next_step: also move the landing of the next step not yet started when the one under
            way is too close to its touchdown (off: its error is predicted over the whole
            double support and the next swing as if the ankle held on, which overshoots).
        growth_window: how far back [s] the error's growth is measured (:func:`still_diverging`);
            0: act on the error's size alone (the rule before the growth test).
        growth_fraction: the least growth rate of the excess, as a fraction of ``ω`` [-].
    """

    enabled: bool = True
    threshold: float | None = None
    min_change: float | None = None
    threshold_per_leg: float = 0.03
    min_change_per_leg: float = 0.01
    reach: StepReach | None = None
    next_step: bool = False
    growth_window: float = 0.03
    growth_fraction: float = 0.5


def predict_error(
    e0: np.ndarray, omega: float, tau: float, gain: float, lo: np.ndarray, hi: np.ndarray
) -> np.ndarray:
    """The DCM error [m] (2,) ``tau`` [s] ahead, from ``e0`` [m] (2,) under the ankle strategy of
    gain ``gain`` whose ZMP shift is bounded per axis by ``lo <= Δp <= hi`` [m] (see the module's
    text; ``omega`` [1/s])."""
    out = np.empty(2)
    tau = max(float(tau), 0.0)
    for i in range(2):
        e, t = float(e0[i]), tau
        d = hi[i] if gain * e > hi[i] else lo[i] if gain * e < lo[i] else None
        if d is not None:
            if abs(e) >= abs(d) or d == 0.0:  # beyond the ankle's reach: it only grows
                out[i] = d + (e - d) * math.exp(omega * t)
                continue
            t1 = math.log((d - d / gain) / (d - e)) / omega  # back inside the bound at d / k
            if t1 >= t:
                out[i] = d + (e - d) * math.exp(omega * t)
                continue
            e, t = d / gain, t - t1
        out[i] = e * math.exp(-omega * (gain - 1.0) * t)
    return out


def landing_correction(
    e0: np.ndarray, omega: float, tau: float, lo: np.ndarray, hi: np.ndarray
) -> np.ndarray:
    """How far [m] (2,) to move a landing ``tau`` [s] ahead for a DCM error ``e0`` [m] (2,): the
    part of the error beyond what the ankle holds (``lo``, ``hi`` [m] per axis, the ZMP shift's
    bounds), grown as it grows with the ZMP at that bound, ``(e₀ − clip(e₀, lo, hi)) exp(ω τ)``
    (``omega`` [1/s]). Zero while the ankle strategy captures the error, continuous at its edge
    (no jump from one period to the next when the error hovers there)."""
    e0 = np.asarray(e0, dtype=float)
    return (e0 - np.clip(e0, lo, hi)) * math.exp(omega * max(float(tau), 0.0))


def excess(e: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """The part [m] (2,) of the DCM error ``e`` [m] (2,) beyond the ZMP shift's bounds ``lo``,
    ``hi`` [m] (2,): what the ankle cannot take back."""
    e = np.asarray(e, dtype=float)
    return e - np.clip(e, lo, hi)


def still_diverging(
    x_before: np.ndarray, x_now: np.ndarray, dt: float, omega: float, fraction: float
) -> np.ndarray:
    """Per axis (bool (2,)), whether the excess ``x_now`` [m] (2,) (:func:`excess`) still grows
    as the ankle's bound lets it: the same sign as ``dt`` [s] before (``x_before`` [m] (2,)) and
    at least ``fraction`` of the divergence rate ``omega`` [1/s],
    ``|x_now| ≥ |x_before| exp(fraction ω dt)`` (with the ZMP at the bound the excess grows as
    ``exp(ω t)``). An excess that shrinks — the ankle already turning the error round — or that
    changed sign is not the step's to take."""
    x_before, x_now = np.asarray(x_before, dtype=float), np.asarray(x_now, dtype=float)
    same = (x_now * x_before) > 0.0
    grows = np.abs(x_now) >= np.abs(x_before) * math.exp(fraction * omega * max(float(dt), 0.0))
    return same & grows & (np.abs(x_now) > np.abs(x_before))


def keep_direction(offset: np.ndarray, first: np.ndarray | None) -> np.ndarray:
    """A landing's offset from its planned place [m] (2,), with every axis on which the step's
    first move ``first`` [m] (2,) (None: not moved yet) went one way held from crossing back past
    the planned place (set to 0 there)."""
    out = np.asarray(offset, dtype=float).copy()
    if first is not None:
        out[np.asarray(first) * out < 0.0] = 0.0
    return out


def clamp_to_reach(landing: Foothold, stance: Foothold, reach: StepReach) -> Foothold:
    """``landing`` moved (in ``stance``'s sole frame) into ``reach``; its heading kept."""
    x, y, _ = landing.in_frame_of(stance)
    sign = 1.0 if landing.side == "left" else -1.0
    x = min(max(x, -reach.backward), reach.forward)
    y = sign * min(max(sign * y, reach.min_width), reach.max_width)
    c, s = math.cos(stance.yaw), math.sin(stance.yaw)
    return Foothold(landing.side, stance.x + c * x - s * y, stance.y + s * x + c * y, landing.yaw)


def adjusted_landing(landing: Foothold, stance: Foothold, error: np.ndarray, reach: StepReach) -> Foothold:
    """The landing moved by the predicted DCM error ``error`` [m] (2,) (world), within reach."""
    moved = Foothold(landing.side, landing.x + float(error[0]), landing.y + float(error[1]), landing.yaw)
    return clamp_to_reach(moved, stance, reach)
