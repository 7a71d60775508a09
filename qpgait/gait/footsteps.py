"""Footstep and timing model, and the ZMP reference it implies.

Units are SI (m, s, rad). Footholds are poses of the sole frame on the ground plane z = 0.

Timing: every step lasts ``single_support + double_support``: half a double support (weight
transfer onto the stance foot), the single support (the swing foot moves), and another half double
support (weight transfer towards the next stance foot).  ``start_standing`` seconds of standing
precede the first step and ``end_standing`` follow the last one.

Placement (``steps = n``, signed ``step_length = L``, ``yaw_per_step = ψ``): the feet start at
``left0``/``right0`` (default ``(0, ±w/2, 0)``) around the midline point ``m_0`` with heading
``θ_0``.  For k = 1..n-1 the midline advances by a chord of length L in the direction
``θ_{k-1} + ψ/2`` and turns by ψ (``θ_k = θ_0 + kψ``); step k lands its foot at ``m_k ± (w/2)``
sideways with yaw ``θ_k``.  The last step brings the trailing foot alongside (``m_{n-1}`` with
the opposite offset, yaw ``θ_{n-1}``).  So the first and last steps are half steps (travel L), the
others travel 2L, and the walk covers ``(n-1) L`` and turns ``(n-1) ψ`` — the chapter's walk
(n = 9, L = -0.05 m) ends with both feet at x = -0.400 m.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from qpgait.errors import ParameterError, check_finite, check_positive
from qpgait.limits import SIZES, describe_range, in_range

__all__ = [
    "Foothold",
    "Step",
    "GaitParameters",
    "FootstepPlan",
    "plan_footsteps",
    "advance_midline",
    "make_step",
    "midline_of",
    "step_times",
    "zmp_reference",
    "zmp_breakpoints",
    "wrap_angle",
    "yaw_matrix",
]

Side = Literal["left", "right"]
_SIDES = ("left", "right")


def wrap_angle(a: float) -> float:
    """Angle wrapped to (-π, π] [rad]."""
    return float(math.atan2(math.sin(a), math.cos(a)))


def yaw_matrix(yaw: float) -> np.ndarray:
    """Rotation matrix (3×3) about the world z axis by ``yaw`` [rad]."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _other(side: str) -> str:
    return "right" if side == "left" else "left"


@dataclass(frozen=True)
class Foothold:
    """Pose of a foot (sole frame) on the ground plane z = 0.

    Attributes:
        side: ``"left"`` or ``"right"``.
        x: position [m].
        y: position [m].
        yaw: heading about the world z axis [rad].
    """

    side: Side
    x: float
    y: float
    yaw: float = 0.0

    def __post_init__(self) -> None:
        if self.side not in _SIDES:
            raise ParameterError(f"got {self.side!r}; must be 'left' or 'right'", field="side")
        for name in ("x", "y", "yaw"):
            check_finite(name, getattr(self, name))
            object.__setattr__(self, name, float(getattr(self, name)))

    @property
    def position(self) -> np.ndarray:
        """``[x, y, 0]`` [m]."""
        return np.array([self.x, self.y, 0.0])

    @property
    def R(self) -> np.ndarray:
        """Orientation (3×3, yaw only)."""
        return yaw_matrix(self.yaw)

    @property
    def T(self) -> np.ndarray:
        """Homogeneous transform world → sole frame (4×4)."""
        T = np.eye(4)
        T[:3, :3] = self.R
        T[:3, 3] = self.position
        return T

    @property
    def T_inverse(self) -> np.ndarray:
        """Homogeneous transform sole frame → world (4×4): the inverse of :attr:`T`."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        x, y = self.x, self.y
        return np.array(
            [
                [c, s, 0.0, -(c * x + s * y)],
                [-s, c, 0.0, s * x - c * y],
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, 0.0, 1.0],
            ]
        )

    def in_frame_of(self, other: Foothold) -> tuple[float, float, float]:
        """This foothold expressed in ``other``'s sole frame: ``(x, y, yaw)`` [m, m, rad]."""
        c, s = math.cos(other.yaw), math.sin(other.yaw)
        dx, dy = self.x - other.x, self.y - other.y
        return c * dx + s * dy, -s * dx + c * dy, wrap_angle(self.yaw - other.yaw)


@dataclass(frozen=True)
class GaitParameters:
    """Parameters of a straight or turning walk (validated on construction).

    Attributes:
        steps: number of steps (>= 1); the first and the last are half steps.
        step_length: signed regular advance per step L [m] (negative walks backwards in x; the
            chapter walks to x = -0.400 m with -0.05 m).
        step_width: lateral distance between the foot centres [m], > 0.
        lift: swing apex height above the sole plane [m], > 0.
        single_support: single-support duration [s], > 0.
        double_support: double-support duration [s], > 0 (split in two halves per step).
        knots_per_step: IK knots per step (>= 3).
        hold_knots: stationary knots at the start and at the end of each step, >= 0 and
            ``2 * hold_knots < knots_per_step``.
        yaw_per_step: heading change per step ψ [rad], |ψ| < π/2.
        first_swing: side that swings first.
        start_standing: standing time before the first step [s], >= 0.
        end_standing: standing time after the last step [s], >= 0.
        footholds: optional per-step landing footholds (len == steps); their sides must alternate
            starting with ``first_swing``.
    """

    steps: int = 9
    step_length: float = -0.05
    step_width: float = 0.08
    lift: float = 0.02
    single_support: float = 0.42
    double_support: float = 0.12
    knots_per_step: int = 27
    hold_knots: int = 3
    yaw_per_step: float = 0.0
    first_swing: Side = "right"
    start_standing: float = 1.0
    end_standing: float = 1.0
    footholds: tuple[Foothold, ...] | None = field(default=None)

    def __post_init__(self) -> None:
        for name in ("steps", "knots_per_step", "hold_knots"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
                raise ParameterError(f"got {v!r}; must be an integer", field=name)
        if self.steps < 1:
            raise ParameterError(f"got {self.steps!r}; must be >= 1", field="steps")
        if self.knots_per_step < 3:
            raise ParameterError(f"got {self.knots_per_step!r}; must be >= 3", field="knots_per_step")
        if self.hold_knots < 0 or 2 * self.hold_knots >= self.knots_per_step:
            raise ParameterError(
                f"got {self.hold_knots!r} with knots_per_step = {self.knots_per_step}; must be "
                f">= 0 and 2 * hold_knots < knots_per_step (at least one moving knot)",
                field="hold_knots",
            )
        check_finite("step_length", self.step_length)
        check_positive("step_width", self.step_width)
        check_positive("lift", self.lift)
        check_positive("single_support", self.single_support)
        check_positive("double_support", self.double_support)
        check_positive("start_standing", self.start_standing, allow_zero=True)
        check_positive("end_standing", self.end_standing, allow_zero=True)
        check_finite("yaw_per_step", self.yaw_per_step)
        if abs(self.yaw_per_step) >= math.pi / 2:
            raise ParameterError(
                f"got {self.yaw_per_step!r} rad; must satisfy |yaw_per_step| < pi/2",
                field="yaw_per_step",
            )
        if self.first_swing not in _SIDES:
            raise ParameterError(f"got {self.first_swing!r}; must be 'left' or 'right'", field="first_swing")
        for name in ("steps", "knots_per_step"):  # sizes and ranges of qpgait.limits
            bound, why = SIZES[name]
            if getattr(self, name) > bound:
                raise ParameterError(f"got {getattr(self, name)!r}; at most {bound} ({why})", field=name)
        for name, key in (("step_length", "step_length"), ("step_width", "step_width"), ("lift", "lift"),
                          ("single_support", "single_support"), ("double_support", "double_support"),
                          ("start_standing", "standing"), ("end_standing", "standing")):
            value = getattr(self, name)
            if not in_range(key, value):
                raise ParameterError(f"got {value!r}; must be {describe_range(key)}", field=name)
        if self.footholds is not None:
            fh = tuple(self.footholds)
            object.__setattr__(self, "footholds", fh)
            if len(fh) != self.steps:
                raise ParameterError(
                    f"got {len(fh)} footholds for {self.steps} steps; must be one per step",
                    field="footholds",
                )
            side = self.first_swing
            for k, f in enumerate(fh):
                if not isinstance(f, Foothold):
                    raise ParameterError(f"got {f!r}; must be a Foothold", field=f"footholds[{k}]")
                if f.side != side:
                    raise ParameterError(
                        f"got side {f.side!r}; step {k} swings the {side} foot (sides alternate "
                        f"starting with first_swing = {self.first_swing!r})",
                        field=f"footholds[{k}]",
                    )
                side = _other(side)

    @property
    def step_period(self) -> float:
        """Duration of one step, ``single_support + double_support`` [s]."""
        return self.single_support + self.double_support

    @property
    def knot_spacing(self) -> float:
        """Time between consecutive knots, ``step_period / knots_per_step`` [s]."""
        return self.step_period / self.knots_per_step


@dataclass(frozen=True)
class Step:
    """One step: the swing foot moves from ``swing_from`` to ``swing_to`` over the stance foot.

    Attributes:
        index: 0-based step number.
        swing: side of the moving foot.
        stance: side of the supporting foot.
        stance_foot: stance foothold.
        swing_from: lift-off foothold of the swing foot.
        swing_to: touch-down foothold of the swing foot.
        t_start: start of the step (incl. its first half double support) [s].
        t_end: end of the step (incl. its last half double support) [s].
        t_liftoff: start of the single support [s].
        t_touchdown: end of the single support [s].
    """

    index: int
    swing: Side
    stance: Side
    stance_foot: Foothold
    swing_from: Foothold
    swing_to: Foothold
    t_start: float
    t_end: float
    t_liftoff: float
    t_touchdown: float


@dataclass(frozen=True)
class FootstepPlan:
    """Footholds and timing of a walk (see :func:`plan_footsteps`).

    Attributes:
        params: the gait parameters.
        left0: initial left foothold.
        right0: initial right foothold.
        steps: the steps in order.
        duration: total time incl. standing at both ends [s].
        t_first_step: start of the first step (= ``params.start_standing``) [s].
        final_left: left foothold after the last step.
        final_right: right foothold after the last step.
    """

    params: GaitParameters
    left0: Foothold
    right0: Foothold
    steps: list[Step]
    duration: float
    t_first_step: float
    final_left: Foothold
    final_right: Foothold

    @property
    def initial_midpoint(self) -> np.ndarray:
        """Midpoint of the initial feet ``(x, y)`` [m]."""
        return 0.5 * np.array([self.left0.x + self.right0.x, self.left0.y + self.right0.y])

    @property
    def final_midpoint(self) -> np.ndarray:
        """Midpoint of the final feet ``(x, y)`` [m]."""
        return 0.5 * np.array(
            [self.final_left.x + self.final_right.x, self.final_left.y + self.final_right.y]
        )

    @property
    def initial_heading(self) -> float:
        """Mean yaw of the initial feet [rad]."""
        return mean_heading(self.left0.yaw, self.right0.yaw)


def mean_heading(a: float, b: float) -> float:
    """Mean of two yaw angles along the shorter arc [rad]."""
    return wrap_angle(a + 0.5 * wrap_angle(b - a))


def _check_lateral(stance: Foothold, swing: Foothold, name: str) -> None:
    """The left foot must stay on the left of the right foot (feet never cross)."""
    _, y_rel, _ = swing.in_frame_of(stance)
    ok = y_rel > 0 if swing.side == "left" else y_rel < 0
    if not ok:
        raise ParameterError(
            f"got {swing!r}, which lies {y_rel:+.4f} m sideways of the {stance.side} foot "
            f"{stance!r}; the left foot must stay on the left of the right foot",
            field=name,
        )


def plan_footsteps(
    params: GaitParameters,
    left0: Foothold | None = None,
    right0: Foothold | None = None,
) -> FootstepPlan:
    """Footholds and timing of a walk.

    Args:
        params: gait parameters.
        left0: initial left foothold; default ``(0, +step_width/2, 0)``.
        right0: initial right foothold; default ``(0, -step_width/2, 0)``.

    Returns:
        The :class:`FootstepPlan`.

    Raises:
        ParameterError: wrong sides, feet crossing, or a bad foothold override.
    """
    if not isinstance(params, GaitParameters):
        raise ParameterError(f"got {type(params).__name__}; must be GaitParameters", field="params")
    w = params.step_width
    left0 = Foothold("left", 0.0, w / 2) if left0 is None else left0
    right0 = Foothold("right", 0.0, -w / 2) if right0 is None else right0
    for name, f, side in (("left0", left0, "left"), ("right0", right0, "right")):
        if not isinstance(f, Foothold) or f.side != side:
            raise ParameterError(f"got {f!r}; must be a Foothold with side={side!r}", field=name)
    _check_lateral(right0, left0, "left0")

    n, L, psi = params.steps, params.step_length, params.yaw_per_step
    mid0, theta0 = mid, theta = midline_of(left0, right0)
    feet = {"left": left0, "right": right0}
    swing = params.first_swing
    steps: list[Step] = []
    for k in range(n):
        stance = _other(swing)
        if params.footholds is not None:
            target = params.footholds[k]
        elif k < n - 1:
            mid, theta = _midline(mid0, theta0, L, psi, k + 1)
            target = offset_foothold(swing, mid, theta, w)
        else:  # closing half step: alongside the last foothold
            target = offset_foothold(swing, mid, theta, w)
        _check_lateral(feet[stance], target, f"footholds[{k}]" if params.footholds else "steps")
        steps.append(make_step(params, k, swing, feet, target))
        feet[swing] = target
        swing = stance
    duration = params.start_standing + n * params.step_period + params.end_standing
    return FootstepPlan(
        params=params,
        left0=left0,
        right0=right0,
        steps=steps,
        duration=duration,
        t_first_step=params.start_standing,
        final_left=feet["left"],
        final_right=feet["right"],
    )


def _midline(mid0: np.ndarray, theta0: float, L: float, psi: float, k: int) -> tuple[np.ndarray, float]:
    """Midline point and heading after k chords of length L turning by ψ each (closed form).

    ``m_k = m_0 + L Σ_{i=1..k} u(θ_0 + (i - 1/2) ψ)`` with ``u(a) = (cos a, sin a)``, summed as
    ``L sin(kψ/2)/sin(ψ/2) u(θ_0 + kψ/2)`` (``k L u(θ_0)`` for ψ = 0) to avoid accumulating round-off.
    """
    if psi == 0.0:
        length, direction = k * L, theta0
    else:
        length, direction = L * math.sin(k * psi / 2) / math.sin(psi / 2), theta0 + k * psi / 2
    mid = mid0 + length * np.array([math.cos(direction), math.sin(direction)])
    return mid, theta0 + k * psi


def offset_foothold(side: str, mid: np.ndarray, theta: float, width: float) -> Foothold:
    """The ``side`` foot's foothold beside a midline point ``mid`` [m] heading ``theta`` [rad],
    half the step ``width`` [m] to its side."""
    sign = 1.0 if side == "left" else -1.0
    lateral = np.array([-math.sin(theta), math.cos(theta)]) * (sign * width / 2)
    p = mid + lateral
    return Foothold(side, float(p[0]), float(p[1]), wrap_angle(theta))


def midline_of(a: Foothold, b: Foothold) -> tuple[np.ndarray, float]:
    """The midline point [m] (2,) and heading [rad] of two feet: their midpoint and mean yaw."""
    return np.array([a.x + b.x, a.y + b.y]) / 2, mean_heading(a.yaw, b.yaw)


def advance_midline(
    mid: np.ndarray, theta: float, dx: float, dy: float, psi: float
) -> tuple[np.ndarray, float]:
    """One step of the placement rule from midline point ``mid`` [m] heading ``theta`` [rad]:
    ``m + R(θ + ψ/2) (dx, dy)`` and ``θ + ψ`` (the online walker's, step by step from its
    command; :func:`plan_footsteps` sums the same chords in closed form, see :func:`_midline`)."""
    a = theta + psi / 2
    c, s = math.cos(a), math.sin(a)
    return mid + np.array([c * dx - s * dy, s * dx + c * dy]), theta + psi


def step_times(params: GaitParameters, k: int, t_walk0: float = 0.0) -> tuple[float, float, float, float]:
    """``(t_start, t_end, t_liftoff, t_touchdown)`` [s] of step ``k`` of a walk whose t = 0 is
    ``t_walk0``: after ``start_standing``, one step period each, lift-off half the double
    support after the start, touch-down one single support later."""
    t0 = t_walk0 + params.start_standing + k * params.step_period
    t_lo = t0 + params.double_support / 2
    return t0, t0 + params.step_period, t_lo, t_lo + params.single_support


def make_step(
    params: GaitParameters,
    k: int,
    swing: str,
    feet: dict[str, Foothold],
    target: Foothold,
    t_walk0: float = 0.0,
) -> Step:
    """Step ``k`` (timing :func:`step_times`) that swings ``swing`` from ``feet[swing]`` to
    ``target`` over the other foot of ``feet``."""
    stance = _other(swing)
    t0, t1, t_lo, t_td = step_times(params, k, t_walk0)
    return Step(
        index=k,
        swing=swing,
        stance=stance,
        stance_foot=feet[stance],
        swing_from=feet[swing],
        swing_to=target,
        t_start=t0,
        t_end=t1,
        t_liftoff=t_lo,
        t_touchdown=t_td,
    )


def _rotated(offset: Sequence[float] | np.ndarray | None, heading: float) -> np.ndarray:
    if offset is None:
        return np.zeros(2)
    o = np.asarray(offset, dtype=float).reshape(2)
    c, s = math.cos(heading), math.sin(heading)
    return np.array([c * o[0] - s * o[1], s * o[0] + c * o[1]])


def zmp_breakpoints(
    plan: FootstepPlan, offset: Sequence[float] | np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Breakpoints of the piecewise-linear ZMP reference.

    Args:
        plan: the footstep plan.
        offset: ``(x, y)`` [m] of the standing ZMP from the feet midpoint, in the feet's walking
            frame (x along their mean heading): where the robot's CoM projects when it stands at
            home. The reference starts and ends there, so that a walk starts and ends at rest in
            the home posture; the single supports are under the stance soles whatever it is.

    Returns:
        ``(t, p)``: times [s] (non-decreasing, from 0 to ``plan.duration``) and ZMP points [m]
        (shape (m, 2)); the reference is the linear interpolation of these.
    """
    first, last = plan.steps[0], plan.steps[-1]
    start = plan.initial_midpoint + _rotated(offset, plan.initial_heading)
    final_heading = mean_heading(plan.final_left.yaw, plan.final_right.yaw)
    end = plan.final_midpoint + _rotated(offset, final_heading)
    times = [0.0, first.t_start]
    pts = [start, start]
    for step in plan.steps:
        # DS before the lift-off: linear from the previous point (the standing point or the
        # previous stance foot at its touch-down) to this stance foot; then SS under it
        p_st = np.array([step.stance_foot.x, step.stance_foot.y])
        times += [step.t_liftoff, step.t_touchdown]
        pts += [p_st, p_st]
    times += [last.t_end, plan.duration]
    pts += [end, end]
    return np.asarray(times), np.asarray(pts)


def zmp_reference(
    plan: FootstepPlan, dt: float, offset: Sequence[float] | np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """ZMP reference sampled every ``dt`` from t = 0 to ``plan.duration``.

    Midpoint of the feet while standing at the start, the stance foot during single support,
    linear between the previous and the next stance foot across each double support (the first
    one from the initial midpoint, the last one to the final midpoint), final midpoint at the end.

    Args:
        plan: the footstep plan.
        dt: sample period [s], > 0.
        offset: standing ZMP offset from the feet midpoint [m] (see :func:`zmp_breakpoints`).

    Returns:
        ``(t, p_ref)``: times [s] shape (T,), ZMP reference [m] shape (T, 2).
    """
    check_positive("dt", dt)
    T = int(math.floor(plan.duration / dt + 1e-9)) + 1
    t = np.arange(T) * dt
    return t, zmp_at(plan, t, offset)


def zmp_at(
    plan: FootstepPlan,
    t: float | Sequence[float] | np.ndarray,
    offset: Sequence[float] | np.ndarray | None = None,
) -> np.ndarray:
    """ZMP reference at arbitrary times [m], shape ``np.shape(t) + (2,)`` (see :func:`zmp_breakpoints`)."""
    tb, pb = zmp_breakpoints(plan, offset)
    tq = np.asarray(t, dtype=float)
    out = np.stack([np.interp(tq, tb, pb[:, 0]), np.interp(tq, tb, pb[:, 1])], axis=-1)
    return out
