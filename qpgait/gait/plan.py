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
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from qpgait.errors import ParameterError, check_finite
from qpgait.gait.footsteps import FootstepPlan, Step, yaw_matrix, zmp_at, zmp_reference
from qpgait.gait.preview import PreviewController, PreviewResult
from qpgait.gait.spline import TensionSpline, _check_tension_value, normalised_tension

__all__ = ["Knot", "GaitPlan", "SwingPlan", "build_gait_plan"]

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


class SwingPlan:
    """Swing-foot offset of one step in its stance frame (relative input).

    Args:
        step: the step.
        lift: apex height [m].
        tension: normalised tension σh per segment and axis.

    Attributes:
        spline: clamped :class:`TensionSpline` of ``(x, y, z, yaw)`` in the stance sole frame
            [m, m, m, rad] over ``[t_liftoff, t_touchdown]``.
    """

    def __init__(self, step: Step, lift: float, tension: float) -> None:
        self.step = step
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
        self._from, self._to = via[0], via[-1]

    def relative(self, t: float | np.ndarray) -> np.ndarray:
        """``(x, y, z, yaw)`` of the swing sole in the stance frame at time(s) t, held outside SS.

        Returns:
            Array of shape ``np.shape(t) + (4,)``.
        """
        tq = np.asarray(t, dtype=float)
        tc = np.clip(tq, self.step.t_liftoff, self.step.t_touchdown)
        out = self.spline(tc)
        out[..., 2] = np.maximum(out[..., 2], 0.0)  # round-off guard: never below the stance sole
        return out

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
        com_offset: CoM offset in the walking frame [m], shape (2,).
    """

    def __init__(
        self,
        footsteps: FootstepPlan,
        preview_result: PreviewResult,
        knots: list[Knot],
        swing_plans: list[SwingPlan],
        com_offset: np.ndarray,
        z_c: float,
    ) -> None:
        self.footsteps = footsteps
        self.preview_result = preview_result
        self.knots = knots
        self.swing_plans = swing_plans
        self.com_offset = com_offset
        self.z_c = z_c
        self.times = np.array([k.time for k in knots])
        self.p_world_com = np.array([k.p_world_com for k in knots]).reshape(-1, 3)
        self.p_world_swing = np.array([k.T_world_swing[:3, 3] for k in knots]).reshape(-1, 3)
        self.moving_mask = np.array([not k.stationary for k in knots], dtype=bool)
        self.steps = np.array([k.step for k in knots], dtype=int)

    def __len__(self) -> int:
        return len(self.knots)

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

    def __repr__(self) -> str:
        return (
            f"GaitPlan({len(self.footsteps.steps)} steps, {len(self)} knots, "
            f"{self.n_moving} moving, t = {self.times[0]:.3f}..{self.times[-1]:.3f} s)"
        )


def build_gait_plan(
    footsteps: FootstepPlan,
    preview: PreviewController,
    *,
    tension: float = 2.0,
    com_offset: Sequence[float] | np.ndarray = (0.0, 0.0),
) -> GaitPlan:
    """Sample a walk into IK knots.

    Args:
        footsteps: footholds and timing (:func:`~qpgait.gait.footsteps.plan_footsteps`).
        preview: preview controller; its ``dt`` samples the ZMP reference, its ``z_c`` is the CoM
            height above the sole plane.
        tension: normalised tension σh of the swing spline (per segment and axis), > 0.
        com_offset: ``(x, y)`` [m] added to the preview CoM, given in the walking frame at the start
            (x forward, y left of the feet midpoint) and rotated with the feet's mean heading
            during a turning walk — for robots whose home CoM does not sit over the feet midpoint.

    Returns:
        The :class:`GaitPlan`.

    Raises:
        ParameterError: bad tension or offset.
    """
    if not isinstance(footsteps, FootstepPlan):
        raise ParameterError(f"got {type(footsteps).__name__}; must be a FootstepPlan", field="footsteps")
    if not hasattr(preview, "track") or not hasattr(preview, "z_c"):
        raise ParameterError(f"got {type(preview).__name__}; must be a PreviewController", field="preview")
    tension_arr = _check_tension_value("tension", tension)
    if tension_arr.ndim != 0:
        raise ParameterError(f"got {tension!r}; must be a single number > 0", field="tension")
    offset = np.asarray(com_offset, dtype=float)
    if offset.shape != (2,):
        raise ParameterError(f"got {com_offset!r}; must be (x, y) in metres", field="com_offset")
    check_finite("com_offset", offset)

    params = footsteps.params
    _, p_ref = zmp_reference(footsteps, preview.dt)
    result = preview.track(p_ref)
    K, hold = params.knots_per_step, params.hold_knots
    spacing = params.knot_spacing
    if hold * spacing > params.double_support / 2 + 1e-9:
        log.warning(
            "hold_knots=%d at %.4f s spacing reach past the lift-off (half DS %.4f s): the swing "
            "foot jumps at the first moving knot",
            hold,
            spacing,
            params.double_support / 2,
        )
    swing_plans = [SwingPlan(s, params.lift, float(tension)) for s in footsteps.steps]

    times = np.array([s.t_start + (k + 1) * spacing for s in footsteps.steps for k in range(K)])
    com_xy = result.sample(times)
    zmp = zmp_at(footsteps, times)
    knots: list[Knot] = []
    for step, sp in zip(footsteps.steps, swing_plans, strict=True):
        base = step.index * K
        rel = sp.relative(times[base : base + K])  # (K, 4): x, y, z, yaw in the stance frame
        rel[:hold] = sp.hold_state(end=False)
        rel[K - hold :] = sp.hold_state(end=True)
        T_ws = step.stance_foot.T
        T_ss = np.zeros((K, 4, 4))
        c, s = np.cos(rel[:, 3]), np.sin(rel[:, 3])
        T_ss[:, 0, 0], T_ss[:, 0, 1], T_ss[:, 1, 0], T_ss[:, 1, 1] = c, -s, s, c
        T_ss[:, 2, 2] = T_ss[:, 3, 3] = 1.0
        T_ss[:, :3, 3] = rel[:, :3]
        T_wsw = T_ws @ T_ss
        # base yaw: mean heading of the two feet (relative yaw wrapped to (-π, π])
        heading = step.stance_foot.yaw + 0.5 * np.arctan2(s, c)
        ch, sh = np.cos(heading), np.sin(heading)
        R_base = np.zeros((K, 3, 3))
        R_base[:, 0, 0], R_base[:, 0, 1], R_base[:, 1, 0], R_base[:, 1, 1] = ch, -sh, sh, ch
        R_base[:, 2, 2] = 1.0
        p_com = np.empty((K, 3))
        p_com[:, :2] = com_xy[base : base + K] + R_base[:, :2, :2] @ offset
        p_com[:, 2] = preview.z_c
        zmp_step = zmp[base : base + K].copy()
        for arr in (T_ws, T_ss, T_wsw, R_base, p_com, zmp_step):
            arr.setflags(write=False)  # knots are immutable records; their arrays are shared views
        for k in range(K):
            knots.append(
                Knot(
                    index=base + k,
                    time=float(times[base + k]),
                    step=step.index,
                    knot_in_step=k,
                    stance=step.stance,
                    swing=step.swing,
                    stationary=k < hold or k >= K - hold,
                    T_world_stance=T_ws,
                    T_world_swing=T_wsw[k],
                    T_stance_swing=T_ss[k],
                    p_world_com=p_com[k],
                    R_world_base=R_base[k],
                    p_world_zmp=zmp_step[k],
                )
            )
    plan = GaitPlan(footsteps, result, knots, swing_plans, offset, preview.z_c)
    log.info("built %r", plan)
    return plan
