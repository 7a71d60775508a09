"""IK knots of a walk: swing ankle by relative input (eq. 15) and CoM by preview control.

For every step the swing ankle is planned *in the stance foot's frame* (the chapter's relative
input, ``r_swing = r_fixed + R_n (r_bl + r_traj,i)``): the offset ``r(s) = r_bl + r_traj(s)`` from
the stance sole to the swing sole is a clamped :class:`~qpgait.gait.spline.TensionSpline` (zero
velocity at both ends) through lift-off → apex (midpoint raised by ``lift``) → touch-down, over the
single-support span; the relative yaw is a fourth spline coordinate through the mean yaw.  The world
target is ``T_world_swing = T_world_stance @ T_stance_swing``; it can never lie below the stance
sole (z >= 0: each half of the z spline is monotone between its zero-velocity ends).

Knots: ``knots_per_step`` per step at a uniform spacing ``T_step / K``, at
``t_start + (k+1) T_step/K`` (the last knot of a step is at its end); the first and last
``hold_knots`` of each step are stationary (swing foot on its old / new foothold).  The CoM at each
knot comes from the preview-control trajectory (exact between its samples), plus ``com_offset``.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

from qpgait.errors import ParameterError, check_finite
from qpgait.gait.footsteps import FootstepPlan, Step, yaw_matrix, zmp_at, zmp_reference
from qpgait.gait.preview import PreviewController, PreviewResult
from qpgait.gait.spline import TensionSpline, _check_tension_value, normalised_tension, rest_to_rest
from qpgait.limits import describe_range, in_range

__all__ = [
    "CHAPTER_PLAN",
    "CLEARANCE_PER_LEG",
    "CLEARANCE_PER_LIFT",
    "CLEARANCE_PHASE",
    "COM_MODES",
    "NEAR_FLOOR_HEIGHT",
    "SWING_TIMINGS",
    "GaitPlan",
    "Knot",
    "SwingPlan",
    "build_gait_plan",
    "clearance_profile",
    "default_clearance",
    "smooth_time",
    "track_from_rest",
]

log = logging.getLogger(__name__)


def _transform(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


@dataclass(frozen=True)
class Knot:
    """One IK target set (all poses in the world frame unless named otherwise).

    Attributes:
        index: knot number in the whole plan.
        time: knot time [s].
        step: step index.
        knot_in_step: 0 .. knots_per_step-1.
        stance: side of the IK root foot (the step's stance foot).
        swing: side of the moving foot.
        stationary: True for the hold knots (swing foot on a foothold).
        T_world_stance: stance sole pose (4×4).
        T_world_swing: swing sole target (4×4), ``T_world_stance @ T_stance_swing``.
        T_stance_swing: the relative input (4×4), swing sole in the stance sole frame.
        p_world_com: CoM target [m], shape (3,), z = preview ``z_c``.
        R_world_base: base orientation target (3×3): yaw = mean heading of the feet.
        p_world_zmp: ZMP reference at ``time`` [m], shape (2,).
        phase: ``step`` (a knot of a step), ``start`` or ``end`` (standing before the first /
            after the last step: both feet down, stationary; ``step`` is the first / last step's
            index, ``knot_in_step`` negative / at least ``knots_per_step``).
    """

    index: int
    time: float
    step: int
    knot_in_step: int
    stance: str
    swing: str
    stationary: bool
    T_world_stance: np.ndarray
    T_world_swing: np.ndarray
    T_stance_swing: np.ndarray
    p_world_com: np.ndarray
    R_world_base: np.ndarray
    p_world_zmp: np.ndarray
    phase: str = "step"


SWING_TIMINGS = ("clearance", "smooth", "linear")
"""How the swing spline is timed along a single support (see :class:`SwingPlan`)."""

CLEARANCE_PER_LIFT = 1.0 / 8.0
"""Default swing clearance ``h`` without a robot: this fraction of the lift, and at least
:data:`NEAR_FLOOR_HEIGHT` (:func:`default_clearance`)."""
CLEARANCE_PHASE = 0.075
"""Default time after lift-off (and before touch-down) from which the sole is at least the
clearance above the floor, as a fraction of the single support."""
NEAR_FLOOR_HEIGHT = 0.005
"""Height [m] below which a swing sole counts as near the floor (:meth:`SwingPlan.near_floor`)."""
_FREE_AT = 0.2  # the free knot's place on the way from the floor to the clearance point [-]
_MAX_APEX_TENSION = 1e3  # the apex segments' tension is raised up to this σh to make z monotone
_CHECK_SAMPLES = 401  # samples per half single support of the monotonicity check


def smooth_time(t: float | np.ndarray, t0: float, t1: float) -> np.ndarray:
    """The smoothstep time warp ``s = t0 + (t1 - t0)(3u² - 2u³)`` with ``u = (t - t0)/(t1 - t0)``.

    ``ds/dt = 0`` at both ends. A clamped spline ``r`` (``r′ = 0`` at its ends) followed as
    ``r(s(t))`` has, at lift-off and touch-down, velocity ``r′ ṡ = 0``, acceleration
    ``r″ ṡ² + r′ s̈ = 0`` and jerk ``r‴ ṡ³ + 3 r″ ṡ s̈ + r′ s⃛ = 0``: the swing sole leaves and
    reaches the ground without a step of acceleration (no ZMP spike, no step of joint torque). The
    path in space is the spline's own (tension, relative input, no dip below the sole plane); only
    its timing changes (peak speed 1.5 times the linear timing's, at mid-swing).
    """
    u = (np.asarray(t, dtype=float) - t0) / (t1 - t0)
    return t0 + (t1 - t0) * u * u * (3.0 - 2.0 * u)


CLEARANCE_PER_LEG = 0.0085
"""Default swing clearance per metre of leg for a robot of known size (:func:`default_clearance`):
the sag and tracking lag of position servos whose stiffness scales with mass × leg length grow
with the leg."""


def default_clearance(lift: float, leg_length: float | None = None) -> float:
    """The default swing clearance [m] for an apex ``lift`` [m]: ``0.0085 × leg_length`` when the
    robot's leg length [m] is given (the scenarios), else ``lift / 8``; at least 5 mm
    (:data:`NEAR_FLOOR_HEIGHT`) and at most half the lift (a tiny lift)."""
    scaled = CLEARANCE_PER_LIFT * lift if leg_length is None else CLEARANCE_PER_LEG * float(leg_length)
    return min(max(scaled, NEAR_FLOOR_HEIGHT), 0.5 * lift)


def _monotone_halves(spline: TensionSpline, t0: float, t1: float) -> bool:
    """Whether the spline rises on ``[t0, mid]`` and falls on ``[mid, t1]`` (sampled)."""
    mid = 0.5 * (t0 + t1)
    rise = spline(np.linspace(t0, mid, _CHECK_SAMPLES))
    fall = spline(np.linspace(mid, t1, _CHECK_SAMPLES))
    tol = 1e-12 * max(1.0, float(np.abs(rise).max()))
    return bool(np.all(np.diff(rise) >= -tol) and np.all(np.diff(fall) <= tol) and rise.min() >= -tol)


def clearance_profile(
    t_liftoff: float, t_touchdown: float, lift: float, clearance: float, phase: float, tension: float
) -> TensionSpline:
    """The swing sole's height over one single support: steep off and onto the floor.

    A scalar tension spline (:func:`~qpgait.gait.spline.rest_to_rest`) in plain time through
    ``0`` at lift-off, ``clearance`` at ``phase · T`` after it, ``lift`` at mid single support,
    ``clearance`` at ``phase · T`` before touch-down and ``0`` at touch-down (``T`` the single
    support; a clearance lower than the height ``lift (3v² − 2v³)``, ``v = 2 phase``, of a plain
    cubic rise at that time is raised to it), with one free knot 0.2 of the way to each
    clearance point whose values make the velocity and the acceleration zero at lift-off and
    touch-down. The end segments have the normalised tension ``tension``; the two segments
    around the apex start at it and are doubled until the height rises monotonically to the
    apex and falls monotonically after it (a stiff clearance point would otherwise carry the
    spline over the apex). Hence ``0 <= z <= lift``, and ``z >= clearance`` from ``phase · T``
    after lift-off to ``phase · T`` before touch-down (docs/derivations.md, *Swing clearance*).

    Args:
        t_liftoff, t_touchdown: the single support [s].
        lift: apex height [m], > 0.
        clearance: height the sole keeps in the middle of the swing [m], ``0 < clearance < lift``.
        phase: time to reach it, as a fraction of the single support, ``0 < phase < 0.25``.
        tension: normalised tension σh of the end segments, > 0.

    Raises:
        ParameterError: values outside those ranges, or no monotone profile up to σh = 1000.
    """
    if not (math.isfinite(lift) and lift > 0):
        raise ParameterError(f"got {lift!r}; must be > 0 m", field="lift")
    if not (math.isfinite(clearance) and 0 < clearance < lift):
        raise ParameterError(
            f"got {clearance!r} m; must be > 0 and below the lift ({lift!r} m)", field="clearance"
        )
    if not (math.isfinite(phase) and 0 < phase < 0.25):
        raise ParameterError(
            f"got {phase!r}; must be a fraction of the single support in (0, 0.25)", field="clearance_phase"
        )
    T = t_touchdown - t_liftoff
    tc = phase * T
    t = t_liftoff + np.array([0.0, _FREE_AT * tc, tc, 0.5 * T, T - tc, T - _FREE_AT * tc, T])
    # a clearance below what a plain cubic rise reaches by then would bend the height down: the
    # clearance point is at least that high
    v = 2.0 * phase
    y_c = max(clearance, lift * v * v * (3.0 - 2.0 * v))
    y = np.array([0.0, 0.0, y_c, lift, y_c, 0.0, 0.0])
    apex = float(tension)
    while True:
        tau = np.array([tension, tension, apex, apex, tension, tension], dtype=float)
        spline = rest_to_rest(t, y, tau / np.diff(t), free=(1, 5))
        if _monotone_halves(spline, t[0], t[-1]):
            return spline
        if apex >= _MAX_APEX_TENSION:
            raise ParameterError(
                f"got clearance {clearance!r} m at phase {phase!r} for a lift of {lift!r} m: no monotone "
                "swing height; lower the clearance or raise clearance_phase",
                field="clearance",
            )
        apex = min(2.0 * apex, _MAX_APEX_TENSION)


class SwingPlan:
    """Swing-foot offset of one step in its stance frame (relative input).

    Args:
        step: the step.
        lift: apex height [m].
        tension: normalised tension σh per segment and axis.
        timing: ``clearance`` (default): ``x, y, yaw`` as ``smooth``, the height from
            :func:`clearance_profile` in plain time (the sole leaves and approaches the floor
            steeply; velocity and acceleration zero at lift-off and touch-down); ``smooth``
            follows the spline in the time of :func:`smooth_time` (velocity and acceleration zero
            at lift-off and touch-down, but the sole lingers near the floor: 19–26 % of the single
            support within 5 mm at each end on the shipped walks); ``linear`` follows it in time
            itself, as the chapter does (zero velocity, a jump of acceleration at both ends).
        clearance: ``clearance`` timing only: height the sole keeps in the middle of the swing
            [m]; None: :func:`default_clearance` (an eighth of the lift, at least 5 mm).
        clearance_phase: ``clearance`` timing only: the time from lift-off (and to touch-down)
            outside which the sole keeps it, as a fraction of the single support.

    Attributes:
        spline: clamped :class:`TensionSpline` of ``(x, y, z, yaw)`` in the stance sole frame
            [m, m, m, rad] over ``[t_liftoff, t_touchdown]``.
        height: the :func:`clearance_profile` spline of ``z`` (``clearance`` timing), or None.
    """

    def __init__(
        self,
        step: Step,
        lift: float,
        tension: float,
        timing: str = "clearance",
        clearance: float | None = None,
        clearance_phase: float = CLEARANCE_PHASE,
    ) -> None:
        if timing not in SWING_TIMINGS:
            raise ParameterError(f"got {timing!r}; allowed: {', '.join(SWING_TIMINGS)}", field="swing_timing")
        self.step = step
        self.timing = timing
        self.clearance = default_clearance(lift) if clearance is None else float(clearance)
        self.clearance_phase = float(clearance_phase)
        x0, y0, yaw0 = step.swing_from.in_frame_of(step.stance_foot)
        x1, y1, yaw1 = step.swing_to.in_frame_of(step.stance_foot)
        t = np.array([step.t_liftoff, 0.5 * (step.t_liftoff + step.t_touchdown), step.t_touchdown])
        via = np.array(
            [
                [x0, y0, 0.0, yaw0],
                [0.5 * (x0 + x1), 0.5 * (y0 + y1), lift, 0.5 * (yaw0 + yaw1)],
                [x1, y1, 0.0, yaw1],
            ]
        )
        self.spline = TensionSpline(t, via, normalised_tension(t, tension), bc="clamped")
        self.height: TensionSpline | None = None
        if timing == "clearance":
            self.height = clearance_profile(
                step.t_liftoff, step.t_touchdown, lift, self.clearance, self.clearance_phase, tension
            )
        self._from, self._to = via[0], via[-1]

    def relative(self, t: float | np.ndarray) -> np.ndarray:
        """``(x, y, z, yaw)`` of the swing sole in the stance frame at time(s) t, held outside SS.

        Returns:
            Array of shape ``np.shape(t) + (4,)``.
        """
        tq = np.asarray(t, dtype=float)
        t0, t1 = self.step.t_liftoff, self.step.t_touchdown
        tc = np.clip(tq, t0, t1)
        out = self.spline(tc if self.timing == "linear" else smooth_time(tc, t0, t1))
        if self.height is not None:
            out[..., 2] = self.height(tc)
        out[..., 2] = np.maximum(out[..., 2], 0.0)  # round-off guard: never below the stance sole
        return out

    def near_floor(self, height: float = NEAR_FLOOR_HEIGHT) -> tuple[float, float]:
        """How long the sole stays within ``height`` [m] of the floor at each end of the swing.

        Returns:
            ``(after_liftoff, before_touchdown)`` [s]: from lift-off to the first time the sole is
            ``height`` above its sole plane, and from the last such time to touch-down (the whole
            single support for both when it never gets that high).
        """
        t0, t1 = self.step.t_liftoff, self.step.t_touchdown
        t = np.linspace(t0, t1, 4001)
        above = np.flatnonzero(self.relative(t)[:, 2] >= height)
        if above.size == 0:
            return t1 - t0, t1 - t0

        def crossing(a: float, b: float) -> float:
            """The time in [a, b] where z crosses ``height`` (z(a), z(b) on either side)."""
            return float(brentq(lambda s: float(self.relative(s)[2]) - height, a, b, xtol=1e-9))

        first, last = int(above[0]), int(above[-1])
        t_up = t0 if first == 0 else crossing(t[first - 1], t[first])
        t_down = t1 if last == t.size - 1 else crossing(t[last], t[last + 1])
        return t_up - t0, t1 - t_down

    def T_stance_swing(self, t: float) -> np.ndarray:
        """Relative input at time t (4×4)."""
        x, y, z, yaw = self.relative(t)
        return _transform(yaw_matrix(yaw), np.array([x, y, z]))

    def hold_state(self, end: bool) -> np.ndarray:
        """Stationary ``(x, y, z, yaw)``: lift-off foothold (end=False) or touch-down (True)."""
        return (self._to if end else self._from).copy()

    def world(self, t: float | np.ndarray) -> np.ndarray:
        """Swing sole position in the world [m], shape ``np.shape(t) + (3,)``."""
        rel = self.relative(t)
        st = self.step.stance_foot
        return st.position + rel[..., :3] @ st.R.T


class GaitPlan:
    """The knots of a walk, with the dense trajectories they were sampled from.

    Attributes:
        footsteps: the footstep plan.
        preview_result: dense CoM trajectory from preview control.
        knots: list of :class:`Knot`.
        swing_plans: one :class:`SwingPlan` per step.
        com_offset: home CoM offset in the walking frame [m], shape (2,).
        com_mode: ``balanced`` or ``shifted`` (see :func:`build_gait_plan`).
        zmp_offset: the standing ZMP offset of the reference (None in ``shifted`` mode).
        com_correction: the CoM correction of the second preview stage added to the knots
            ``(t, dxy)`` on the preview grid ([s], [m] shape (T, 2)), or None.
    """

    def __init__(
        self,
        footsteps: FootstepPlan,
        preview_result: PreviewResult,
        knots: list[Knot],
        swing_plans: list[SwingPlan],
        com_offset: np.ndarray,
        z_c: float,
        *,
        com_mode: str = "balanced",
        zmp_offset: np.ndarray | None = None,
        com_correction: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> None:
        self.footsteps = footsteps
        self.preview_result = preview_result
        self.knots = knots
        self.swing_plans = swing_plans
        self.com_offset = com_offset
        self.z_c = z_c
        self.com_mode = com_mode
        self.zmp_offset = zmp_offset
        self.com_correction = com_correction
        self.times = np.array([k.time for k in knots])
        self.p_world_com = np.array([k.p_world_com for k in knots]).reshape(-1, 3)
        self.p_world_swing = np.array([k.T_world_swing[:3, 3] for k in knots]).reshape(-1, 3)
        self.moving_mask = np.array([not k.stationary for k in knots], dtype=bool)
        self.steps = np.array([k.step for k in knots], dtype=int)

    def __len__(self) -> int:
        return len(self.knots)

    def zmp_reference(self, t: float | np.ndarray) -> np.ndarray:
        """The ZMP reference the CoM was planned for, at time(s) t [m], shape ``np.shape(t) + (2,)``."""
        return zmp_at(self.footsteps, t, self.zmp_offset)

    def com_xy(self, t: float | np.ndarray) -> np.ndarray:
        """The CoM commanded (preview trajectory, plus the second stage's correction), ``(x, y)`` [m].

        In ``shifted`` mode the offset the knots carry is not included.
        """
        out = self.preview_result.sample(t)
        if self.com_correction is not None:
            tc, dxy = self.com_correction
            tq = np.asarray(t, dtype=float)
            out = out + np.stack([np.interp(tq, tc, dxy[:, a]) for a in range(2)], axis=-1)
        return out

    def with_com_correction(self, t: np.ndarray, dxy: np.ndarray) -> GaitPlan:
        """A copy whose CoM knots are moved by ``dxy`` (sampled at ``t``, linear in between) [m].

        Used by the second preview stage; corrections accumulate over calls.
        """
        t = np.asarray(t, dtype=float)
        dxy = np.asarray(dxy, dtype=float).reshape(len(t), 2)
        shift = np.stack([np.interp(self.times, t, dxy[:, a]) for a in range(2)], axis=-1)
        total = dxy
        if self.com_correction is not None:
            t0, d0 = self.com_correction
            total = dxy + np.stack([np.interp(t, t0, d0[:, a]) for a in range(2)], axis=-1)
        knots = []
        for k, d in zip(self.knots, shift):
            p = k.p_world_com.copy()
            p[:2] += d
            p.setflags(write=False)
            knots.append(replace(k, p_world_com=p))
        return GaitPlan(
            self.footsteps,
            self.preview_result,
            knots,
            self.swing_plans,
            self.com_offset,
            self.z_c,
            com_mode=self.com_mode,
            zmp_offset=self.zmp_offset,
            com_correction=(t, total),
        )

    def __getitem__(self, i: int) -> Knot:
        return self.knots[i]

    def __iter__(self) -> Iterator[Knot]:
        return iter(self.knots)

    @property
    def n_moving(self) -> int:
        """Number of moving (non-stationary) knots."""
        return int(self.moving_mask.sum())

    def at_time(self, t: float) -> Knot:
        """The knot at or just before time t [s].

        Raises:
            ParameterError: t before the first knot or not finite.
        """
        check_finite("t", t)
        i = int(np.searchsorted(self.times, t + 1e-12, side="right")) - 1
        if i < 0:
            raise ParameterError(
                f"got {t!r} s; must be >= the first knot time {self.times[0]!r} s", field="t"
            )
        return self.knots[i]

    def swing_trajectory(self, step: int, t: float | np.ndarray) -> np.ndarray:
        """Dense planned swing-sole position of step ``step`` in the world [m] (for plots).

        Args:
            step: step index.
            t: time(s) [s]; held at the footholds outside the single support.

        Returns:
            Array of shape ``np.shape(t) + (3,)``.
        """
        if not 0 <= int(step) < len(self.swing_plans) or int(step) != step:
            raise ParameterError(
                f"got {step!r}; must be a step index in 0..{len(self.swing_plans) - 1}",
                field="step",
            )
        return self.swing_plans[int(step)].world(t)

    @property
    def jerk_jumps(self) -> np.ndarray:
        """Largest |jerk jump| of the swing spline at its interior knots, per step and axis.

        Returns:
            Array (n_steps, 3) [m/s³], x/y/z in the stance frame. Non-zero: the tension spline is
            C², not C³ (the chapter's "smooth jerk" claim does not hold).
        """
        out = [np.abs(np.atleast_2d(sp.spline.jerk_jumps()))[:, :3].max(axis=0) for sp in self.swing_plans]
        return np.array(out)

    def near_floor(self, height: float = NEAR_FLOOR_HEIGHT) -> np.ndarray:
        """Time each swing sole spends within ``height`` [m] of the floor at each end of its swing.

        Returns:
            Array (n_steps, 2) [s]: after lift-off and before touch-down
            (:meth:`SwingPlan.near_floor`).
        """
        return np.array([sp.near_floor(height) for sp in self.swing_plans]).reshape(-1, 2)

    def near_floor_summary(self, height: float = NEAR_FLOOR_HEIGHT) -> dict[str, object]:
        """The near-floor times of :meth:`near_floor` for ``summary.json``: per step [s] and the
        largest as a fraction of the single support, at each end."""
        t = self.near_floor(height)
        ss = np.array([sp.step.t_touchdown - sp.step.t_liftoff for sp in self.swing_plans])
        frac = t / ss[:, None] if len(ss) else np.zeros((0, 2))
        return {
            "height_m": float(height),
            "after_liftoff_s": [float(v) for v in t[:, 0]],
            "before_touchdown_s": [float(v) for v in t[:, 1]],
            "after_liftoff_fraction_max": float(frac[:, 0].max()) if len(ss) else 0.0,
            "before_touchdown_fraction_max": float(frac[:, 1].max()) if len(ss) else 0.0,
        }

    def __repr__(self) -> str:
        return (
            f"GaitPlan({len(self.footsteps.steps)} steps, {len(self)} knots, "
            f"{self.n_moving} moving, t = {self.times[0]:.3f}..{self.times[-1]:.3f} s)"
        )


COM_MODES = ("balanced", "shifted")
"""How the home CoM offset enters the plan (see :func:`build_gait_plan`)."""

CHAPTER_PLAN: dict[str, object] = {"swing_timing": "linear", "standing_knots": False, "com_mode": "shifted"}
"""Keyword arguments of :func:`build_gait_plan` for the chapter's plan: the swing spline in plain
time, no knots while standing, the home CoM offset added to every CoM knot (``**CHAPTER_PLAN``)."""


def _yaw_matrices(yaw: np.ndarray) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    R = np.zeros(yaw.shape + (4, 4))
    R[..., 0, 0], R[..., 0, 1], R[..., 1, 0], R[..., 1, 1] = c, -s, s, c
    R[..., 2, 2] = 1.0
    return R


def track_from_rest(preview: PreviewController, p_ref: np.ndarray) -> PreviewResult:
    """Preview tracking as if the robot had been standing for a whole horizon before t = 0.

    Started at rest at t = 0, a preview controller whose horizon already sees the first weight
    transfer reacts with a burst of jerk (the LQ optimum from that state: ~1 m/s² of CoM
    acceleration over the first 20 ms, a multibody ZMP 70 mm off). Prepending one horizon of the
    standing reference lets the future enter the horizon gradually: the CoM leaves rest smoothly
    (at t = 0 it moves at most by the gains at the far end of the horizon: well under 1 mm/s).
    """
    n = int(getattr(preview, "N", 0))
    if n <= 0:
        return preview.track(p_ref)
    padded = np.concatenate([np.repeat(p_ref[:1], n, axis=0), p_ref])
    full = preview.track(padded)
    cut = slice(n, None)
    return PreviewResult(
        t=full.t[cut] - full.t[n],
        pos=full.pos[cut],
        vel=full.vel[cut],
        acc=full.acc[cut],
        zmp=full.zmp[cut],
        zmp_ref=full.zmp_ref[cut],
        jerk=full.jerk[cut],
    )


def _standing_times(t_from: float, t_to: float, spacing: float) -> np.ndarray:
    """Evenly spaced times covering [t_from, t_to], at most ``spacing`` apart (both ends in)."""
    span = t_to - t_from
    if span <= 1e-9:
        return np.zeros(0)
    n = max(1, int(np.ceil(span / spacing - 1e-9)))
    return t_from + span * np.arange(n + 1) / n


def build_gait_plan(
    footsteps: FootstepPlan,
    preview: PreviewController,
    *,
    tension: float = 2.0,
    com_offset: Sequence[float] | np.ndarray = (0.0, 0.0),
    swing_timing: str = "clearance",
    standing_knots: bool = True,
    com_mode: str = "balanced",
    clearance: float | None = None,
    clearance_phase: float = CLEARANCE_PHASE,
) -> GaitPlan:
    """Sample a walk into IK knots.

    Args:
        footsteps: footholds and timing (:func:`~qpgait.gait.footsteps.plan_footsteps`).
        preview: preview controller; its ``dt`` samples the ZMP reference, its ``z_c`` is the CoM
            height above the sole plane.
        tension: normalised tension σh of the swing spline (per segment and axis), > 0.
        com_offset: ``(x, y)`` [m] of the home CoM from the feet midpoint, in the walking frame
            (x along the feet's mean heading, y to the left).
        swing_timing: ``clearance``, ``smooth`` or ``linear`` (see :class:`SwingPlan`).
        standing_knots: also put knots in the standing phases (``start_standing``,
            ``end_standing``), at most one knot spacing apart, so that the walk starts at t = 0 at
            home and ends at rest; they are stationary knots of ``phase`` ``start`` / ``end``.
        com_mode: ``balanced`` (default): the ZMP reference starts and ends at the home CoM's
            projection (the feet midpoint + ``com_offset``) and the CoM knots are the preview
            control's, so the CoM commanded and the ZMP reference agree (single supports under the
            stance soles). ``shifted``: the chapter-era plan, ZMP reference from the feet midpoint
            and ``com_offset`` added to every CoM knot (which moves the real ZMP by the offset).
        clearance: ``clearance`` timing: height [m] the swing sole keeps in the middle of each
            swing; None: :func:`default_clearance` (an eighth of the lift, at least 5 mm).
        clearance_phase: ``clearance`` timing: from this fraction of the single support after
            lift-off to the same before touch-down (:func:`clearance_profile`).

    Returns:
        The :class:`GaitPlan`.

    Raises:
        ParameterError: bad tension (outside ``qpgait.limits.RANGES['tension']``), offset, timing,
            mode or clearance.
    """
    if not isinstance(footsteps, FootstepPlan):
        raise ParameterError(f"got {type(footsteps).__name__}; must be a FootstepPlan", field="footsteps")
    if not hasattr(preview, "track") or not hasattr(preview, "z_c"):
        raise ParameterError(f"got {type(preview).__name__}; must be a PreviewController", field="preview")
    tension_arr = _check_tension_value("tension", tension)
    if tension_arr.ndim != 0:
        raise ParameterError(f"got {tension!r}; must be a single number > 0", field="tension")
    if not in_range("tension", float(tension_arr)):  # the scenario field's bounds
        raise ParameterError(f"got {tension!r}; must be {describe_range('tension')}", field="tension")
    offset = np.asarray(com_offset, dtype=float)
    if offset.shape != (2,):
        raise ParameterError(f"got {com_offset!r}; must be (x, y) in metres", field="com_offset")
    check_finite("com_offset", offset)
    if com_mode not in COM_MODES:
        raise ParameterError(f"got {com_mode!r}; allowed: {', '.join(COM_MODES)}", field="com_mode")
    if swing_timing not in SWING_TIMINGS:
        raise ParameterError(
            f"got {swing_timing!r}; allowed: {', '.join(SWING_TIMINGS)}", field="swing_timing"
        )

    params = footsteps.params
    balanced = com_mode == "balanced"
    zmp_offset = offset if balanced else None
    _, p_ref = zmp_reference(footsteps, preview.dt, zmp_offset)
    result = track_from_rest(preview, p_ref) if balanced else preview.track(p_ref)
    K, hold = params.knots_per_step, params.hold_knots
    spacing = params.knot_spacing
    if hold * spacing > params.double_support / 2 + 1e-9:
        log.warning(
            "hold_knots=%d at %.4f s spacing reach past the lift-off (half DS %.4f s): the swing "
            "foot jumps at the first moving knot; hold_knots <= %d keeps the holds inside the double support",
            hold,
            spacing,
            params.double_support / 2,
            int(math.floor(params.double_support / 2 / spacing + 1e-9)),
        )
    swing_plans = [
        SwingPlan(s, params.lift, float(tension), swing_timing, clearance, clearance_phase)
        for s in footsteps.steps
    ]
    knots: list[Knot] = []

    def add(step: Step, phase: str, numbers, times: np.ndarray, rel: np.ndarray, stationary) -> None:
        """Knots of one step (or standing phase) at ``times``, relative swing input ``rel`` (n, 4)."""
        n = len(times)
        if n == 0:
            return
        T_ws = step.stance_foot.T
        T_ss = _yaw_matrices(rel[:, 3])
        T_ss[:, 3, 3] = 1.0
        T_ss[:, :3, 3] = rel[:, :3]
        T_wsw = T_ws @ T_ss
        # base yaw: mean heading of the two feet (relative yaw wrapped to (-π, π])
        heading = step.stance_foot.yaw + 0.5 * np.arctan2(np.sin(rel[:, 3]), np.cos(rel[:, 3]))
        R_base = np.ascontiguousarray(_yaw_matrices(heading)[:, :3, :3])
        p_com = np.empty((n, 3))
        p_com[:, :2] = result.sample(times)
        if not balanced:
            p_com[:, :2] += R_base[:, :2, :2] @ offset
        p_com[:, 2] = preview.z_c
        zmp_k = zmp_at(footsteps, times, zmp_offset)
        for arr in (T_ws, T_ss, T_wsw, R_base, p_com, zmp_k):
            arr.setflags(write=False)  # knots are immutable records; their arrays are shared views
        base = len(knots)
        for k in range(n):
            knots.append(
                Knot(
                    index=base + k,
                    time=float(times[k]),
                    step=step.index,
                    knot_in_step=int(numbers[k]),
                    stance=step.stance,
                    swing=step.swing,
                    stationary=bool(stationary[k]),
                    T_world_stance=T_ws,
                    T_world_swing=T_wsw[k],
                    T_stance_swing=T_ss[k],
                    p_world_com=p_com[k],
                    R_world_base=R_base[k],
                    p_world_zmp=zmp_k[k],
                    phase=phase,
                )
            )

    first, last = footsteps.steps[0], footsteps.steps[-1]
    if standing_knots:
        t_pre = _standing_times(0.0, first.t_start, spacing)
        hold0 = np.tile(swing_plans[0].hold_state(end=False), (len(t_pre), 1))
        add(first, "start", range(-len(t_pre), 0), t_pre, hold0, [True] * len(t_pre))
    for step, sp in zip(footsteps.steps, swing_plans, strict=True):
        times = step.t_start + (np.arange(K) + 1) * spacing
        rel = sp.relative(times)  # (K, 4): x, y, z, yaw in the stance frame
        rel[:hold] = sp.hold_state(end=False)
        rel[K - hold :] = sp.hold_state(end=True)
        add(step, "step", range(K), times, rel, [k < hold or k >= K - hold for k in range(K)])
    if standing_knots:
        t_post = _standing_times(last.t_end, footsteps.duration, spacing)[1:]
        hold1 = np.tile(swing_plans[-1].hold_state(end=True), (len(t_post), 1))
        add(last, "end", range(K, K + len(t_post)), t_post, hold1, [True] * len(t_post))
    plan = GaitPlan(
        footsteps, result, knots, swing_plans, offset, preview.z_c, com_mode=com_mode, zmp_offset=zmp_offset
    )
    log.info("built %r", plan)
    return plan
