"""The online walker: joint targets every control period, footsteps replanned on command.

Per :meth:`Walker.tick` (control period ``dt``, 5 ms by default):

1. the rolling plan commits the steps that have started and, if the command, the queue or a
   stop request changed (or a step started), replans the steps not yet started
   (:class:`~qpgait.online.planner.RollingPlan`) and refreshes the ZMP reference samples;
2. the preview servo (:class:`~qpgait.online.preview.OnlinePreview`) advances by the samples that
   have elapsed — its state persists, only the future reference changes;
3. the targets at the tick's time are those of the offline knots (relative swing input in the
   stance frame, base heading, CoM of the preview, hands/head by
   :class:`~qpgait.walk.HomeReference`, re-expressed from the actual stance foot by
   :func:`~qpgait.walk.knot_targets`);
4. ``mode="knots"`` (the default): IK knots on a grid of spacing ``h`` (9 control periods),
   four knots ahead of the output (:attr:`Walker.lead_s`), each solved in eight time slices on
   eight periods (:meth:`Walker._knot_work`) — the plan to its time; its targets; the ZMP
   learner's look at the last knots (:class:`~qpgait.online.zmp_learning.ZmpLearner`: the
   online second preview stage) and what it learns; the motion bounds and the initial guess
   (the last knot plus 0.9 of the last change); the errors there; one update of the IK (any
   :class:`~qpgait.ik.WalkingIK`, qpgait's ``qp`` by default) inside the joint limits and
   ``q_prev ± v_max h``; the tolerance check (more updates while over it) and the quintic the
   knot completes. The output is the knots' quintic Hermite interpolation (C²). No period
   carries more than one slice, so the cost per period stays small and even. ``mode="tick"``:
   one update every period (more while a checked error is over the tolerance), inside
   ``q_prev ± v_max dt``: every period's targets met, at several times the cost.

The step being walked is never changed by a replan, so the swing foot, the stance foot and the CoM
(whose state is continuous) never jump: joint velocity and acceleration stay continuous across
command changes.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from qpgait.errors import InputError, ParameterError, SolverError
from qpgait.gait import Foothold, GaitParameters, PreviewController
from qpgait.gait.footsteps import yaw_matrix
from qpgait.gait.plan import CLEARANCE_PHASE, SwingPlan
from qpgait.ik import make_solver
from qpgait.ik.base import MOTION_BOUNDS, POSTURE_PULL, STANCE_KINEMATICS, WARM_START, capabilities_of
from qpgait.ik.convergence import ConvergenceCheck
from qpgait.ik.stack import TaskStack
from qpgait.ik.targets import Targets
from qpgait.online.interpolation import KnotInterpolator
from qpgait.online.planner import Command, CommandLimits, RollingPlan
from qpgait.online.preview import OnlinePreview
from qpgait.online.zmp_learning import ZmpLearner
from qpgait.robot import Robot
from qpgait.timing import TimeRecord, latency_stats
from qpgait.walk import HomeReference, initial_footholds

__all__ = ["MODES", "TickOutput", "Walker", "WalkerSettings", "latency_stats"]

log = logging.getLogger(__name__)
_clock = time.perf_counter
MODES = ("knots", "tick")
#: ``knots`` mode's initial guess: the last knot plus this fraction of the last knot-to-knot
#: change. The whole change (1.0) would also carry on, for ever, whatever the redundant joints
#: did in the tasks' null space (the update does not pull it back): at rest after a walk the
#: arms of paper24 kept swinging at the velocity limit. 0.9 lets that motion die out
#: geometrically and costs 10 % of the prediction (measured: 1.00 update per knot on Talos).
#: Standing knots (idle, or after a walk's last step) are not extrapolated at all.
_EXTRAPOLATION = 0.9


@dataclass(frozen=True)
class WalkerSettings:
    """Settings of the online walker.

    Attributes:
        dt: control period [s]; must divide the preview controller's ``dt`` (5 ms by default).
        mode: ``knots`` (IK knots ``knot_spacing`` apart, each solved in eight slices on eight
            control periods, four knots ahead of the output; a C² quintic Hermite in between) or
            ``tick`` (IK updates every control period until under the tolerance).
        knot_spacing: knot spacing of ``knots`` mode [s], a multiple of ``dt``; default
            :attr:`KNOT_TICKS` control periods (45 ms at 200 Hz).
        tolerance_m: acceptable position error [m]; angles: this / leg length [rad].
        max_updates: IK updates at most per tick (``tick``) or per knot (``knots``), >= 1.
        velocity_limits: per-joint speed bounds [rad/s] (shape (nq,)), or None.
        limits: per-step clamps of the command; default :meth:`CommandLimits.for_robot` (a quarter
            of the leg per step, 0.3 step widths sideways).
        zmp_learning: ``knots`` mode with qpgait's solvers: the online second preview stage —
            the multibody ZMP error of the solved knots, learned per swing side over the step's
            phase, corrects the ZMP reference of the steps to come
            (:class:`~qpgait.online.zmp_learning.ZmpLearner`).
    """

    #: default control periods per knot of ``knots`` mode: a knot's work takes eight periods
    #: (one spare for a knot that takes a second update)
    KNOT_TICKS = 9

    dt: float = 0.005
    mode: str = "knots"
    knot_spacing: float | None = None
    tolerance_m: float = 2e-4
    max_updates: int = 4
    velocity_limits: np.ndarray | None = field(default=None, compare=False)
    limits: CommandLimits | None = None
    zmp_learning: bool = True

    def __post_init__(self) -> None:
        if not (isinstance(self.dt, (int, float)) and math.isfinite(self.dt) and 1e-4 <= self.dt <= 0.1):
            raise ParameterError(f"got {self.dt!r}; must be in [1e-4, 0.1] s", field="dt")
        if self.mode not in MODES:
            raise ParameterError(f"got {self.mode!r}; allowed: {', '.join(MODES)}", field="mode")
        if self.knot_spacing is not None:
            ratio = self.knot_spacing / self.dt if math.isfinite(self.knot_spacing) else math.nan
            if not (ratio >= 1 - 1e-9 and abs(ratio - round(ratio)) < 1e-6):
                raise ParameterError(
                    f"got {self.knot_spacing!r} s; must be a multiple of dt = {self.dt!r} s",
                    field="knot_spacing",
                )
        if not (math.isfinite(self.tolerance_m) and self.tolerance_m > 0):
            raise ParameterError(f"got {self.tolerance_m!r}; must be > 0 [m]", field="tolerance_m")
        if int(self.max_updates) != self.max_updates or self.max_updates < 1:
            raise ParameterError(f"got {self.max_updates!r}; must be an integer >= 1", field="max_updates")


#: the slices of a knot's work in ``knots`` mode, in order (see :meth:`Walker._knot_work`)
_PLAN, _TARGETS, _OBSERVE, _LEARN, _GUESS, _MEASURE, _UPDATE, _CHECK = range(8)


@dataclass
class _KnotJob:
    """A knot of ``knots`` mode under way: its time [s], targets and updates so far."""

    t: float
    targets: Targets | None = None
    updates: int = 0
    moving: bool = True  # a walk's knot before its end: predicted (else from the last knot)
    stage: int = _TARGETS  # the next stage of its work
    learn: bool = False  # the ZMP learner observed a knot: learn from it in the next slice


class KnotStage(NamedTuple):
    """One stage of a knot's work in ``knots`` mode: its name and what it does with the knot's
    job (returns 0: nothing to do, 1: worked, 2: worked and the period's slice ends)."""

    name: str
    run: Callable[[_KnotJob], int]


class TickOutput(NamedTuple):
    """What one control period produced.

    Attributes:
        t: time of the posture [s] (walker time: 0 at construction).
        q: joint configuration [rad] (nq,).
        qd: joint velocities [rad/s] (nq,).
        phase: ``stand``, ``start`` (standing before the first step), ``step`` or ``end``.
        step: index of the step in its walk (-1 when standing idle).
        stance: the IK root foot.
        error_m: largest checked position error after the solve [m] (``tick`` mode; in ``knots``
            mode that of the last knot solved).
        updates: IK updates this tick.
        replanned: a replan happened this tick.
        elapsed_s: wall time of the tick [s].
    """

    t: float
    q: np.ndarray
    qd: np.ndarray
    phase: str
    step: int
    stance: str
    error_m: float
    updates: int
    replanned: bool
    elapsed_s: float


class Walker:
    """Online biped walker: ``command`` / ``queue`` / ``start`` / ``stop``, then ``tick`` every ``dt``.

    Args:
        robot: the robot.
        stack: the task stack.
        params: gait parameters: timing, step width, lift, knots per step, first swing, standing
            times (``steps``, ``step_length``, ``yaw_per_step`` come from the command instead).
        preview: the preview controller (its ``dt`` is the ZMP sample period, its ``z_c`` the
            CoM height above the soles).
        com_offset: home CoM ``(x, y)`` from the feet midpoint in the walking frame [m] (the
            standing ZMP, ``balanced`` plan).
        tension: swing spline tension (normalised σh).
        swing_timing: ``clearance``, ``smooth`` or ``linear`` (see :class:`~qpgait.gait.SwingPlan`).
        clearance, clearance_phase: the swing clearance of ``clearance`` timing [m] (None: an eighth
            of the lift, at least 5 mm) and its phase (fraction of the single support; see
            :class:`~qpgait.gait.SwingPlan`).
        solver: solver name for :func:`~qpgait.ik.make_solver` (or a ready ``WalkingIK``).
        solver_options: its options.
        settings: :class:`WalkerSettings`.
        q0: standing posture [rad]; default home. The feet stand as they are in it.
        posture_weight: a light pull of every joint towards ``q0`` in every QP update (as the
            knot loop's ``posture_weight``: redundant joints keep to home); 0 = none.

    Raises:
        ParameterError: bad settings, a control period that does not divide the preview's.
    """

    def __init__(
        self,
        robot: Robot,
        stack: TaskStack,
        params: GaitParameters,
        preview: PreviewController,
        *,
        com_offset: np.ndarray | tuple[float, float] = (0.0, 0.0),
        tension: float = 2.0,
        swing_timing: str = "smooth",
        clearance: float | None = None,
        clearance_phase: float = CLEARANCE_PHASE,
        solver="qp",
        solver_options: dict | None = None,
        settings: WalkerSettings | None = None,
        q0: np.ndarray | None = None,
        posture_weight: float = 0.0,
    ) -> None:
        self.settings = settings = settings or WalkerSettings()
        if not isinstance(params, GaitParameters):
            raise ParameterError(f"got {type(params).__name__}; must be GaitParameters", field="params")
        ratio = preview.dt / settings.dt
        if abs(ratio - round(ratio)) > 1e-6 or round(ratio) < 1:
            raise ParameterError(
                f"got dt = {settings.dt!r} s with a preview dt of {preview.dt!r} s; the control period "
                "must divide the preview period",
                field="dt",
            )
        self.robot, self.stack, self.params, self.preview_controller = robot, stack, params, preview
        self.tension, self.swing_timing = float(tension), swing_timing
        self.clearance, self.clearance_phase = clearance, float(clearance_phase)
        self.dt = settings.dt
        self.dt_p = float(preview.dt)
        self.z_c = float(preview.z_c)
        self.q0 = robot.q_home.copy() if q0 is None else np.asarray(q0, dtype=float).copy()
        left0, right0 = initial_footholds(robot, self.q0)
        offset = np.asarray(com_offset, dtype=float).reshape(2)
        limits = settings.limits or CommandLimits.for_robot(robot.leg_length, params.step_width)
        self.plan = RollingPlan(params, left0, right0, offset, limits)
        self.home = HomeReference(robot, self.q0)
        self._home_keys = tuple(self.home.offsets)
        self._home_offsets = (
            np.array([self.home.offsets[k] for k in self._home_keys]) if self._home_keys else np.zeros((0, 3))
        )
        self._frame_cache: tuple | None = None
        self.ik = (
            make_solver(solver, robot, stack, solver_options or {}) if isinstance(solver, str) else solver
        )
        self.ik.set_tolerance(settings.tolerance_m)
        caps = capabilities_of(self.ik)  # the optional parts of WalkingIK it declares
        self._bounds = self.ik.set_motion_bounds if MOTION_BOUNDS in caps else None
        self._v_max = (
            None if settings.velocity_limits is None else np.asarray(settings.velocity_limits, float)
        )
        self._ang_tol = settings.tolerance_m / robot.leg_length
        self._checker = ConvergenceCheck.for_solver(self.ik, stack, settings.tolerance_m, self._ang_tol)
        # preview: at rest over the standing point
        self.pv = OnlinePreview(preview, self.plan.standing_point())
        self._N = self.pv.N
        self._k = 0  # next preview sample to step
        self._last = (0, self.pv.state(), np.zeros(2))  # (sample, world state, jerk) of the CoM now
        self._ref_k0 = 0
        self._ref = np.zeros((0, 2))
        self._horizon = self._N * self.dt_p + params.step_period + 2 * self.dt_p
        self._refresh_reference(0)
        # command state
        self._command = Command()
        self._dirty = False
        self._output_until = -math.inf  # plan time at which the last walk ended
        self._fade: tuple | None = None  # the start's CoM fade-in (see _fade_in)
        self._idle_stance = "left" if params.first_swing == "right" else "right"
        self._swing_plans: dict[tuple, SwingPlan] = {}
        # step adjustment (retarget_landing): step index → (old swing plan, t0, t1, offset at t0,
        # offset at t1)
        self._landing_fix: dict[int, tuple] = {}
        self._rel_cache: dict[int, tuple] = {}
        # IK state
        self.i = 0
        self.t = 0.0
        self._stance = self._idle_stance
        self.ik.start(self.q0, self._stance, self.plan.feet[self._stance].T)
        if POSTURE_PULL in caps and posture_weight > 0:
            self.ik.set_posture_pull(float(posture_weight), self.q0)
        self._T_corr = np.eye(4)
        self._settle()
        self._q = self.q0.copy()
        self.last_targets: Targets | None = None
        self.last_error_m = 0.0
        # knots mode
        ticks = int(round((settings.knot_spacing or settings.KNOT_TICKS * settings.dt) / settings.dt))
        self._h = ticks * settings.dt
        #: spacing of the IK knots [s] (``knots`` mode; ``tick`` mode solves every period)
        self.knot_spacing = self._h if settings.mode == "knots" else settings.dt
        #: how far the plan runs ahead of the output [s]: a command reaches the footsteps not yet
        #: started this much later (``knots`` mode: four knots; ``tick`` mode: 0)
        self.lead_s = 4 * self._h if settings.mode == "knots" else 0.0
        #: the knots and the output between them (``knots`` mode)
        self.interpolator = KnotInterpolator(self._h, robot.q_min, robot.q_max, self._v_max)
        self._next_knot = 1
        self._job: _KnotJob | None = None
        #: the stages of a knot's work in order (see :meth:`_knot_work`), indexed by a job's
        #: ``stage``; (1) takes no job and makes one
        self.stages: tuple[KnotStage, ...] = (
            KnotStage("plan", self._plan_stage),
            KnotStage("targets", self._targets_stage),
            KnotStage("observe", self._observe_stage),
            KnotStage("learn", self._learn_stage),
            KnotStage("guess", self._guess_stage),
            KnotStage("measure", self._measure_stage),
            KnotStage("update", self._update_stage),
            KnotStage("check", self._check_stage),
        )
        self._warm = self.ik.warm_start if WARM_START in caps else None
        self.zmp_learner: ZmpLearner | None = None
        self._to_learn: tuple | None = None
        if settings.mode == "knots" and settings.zmp_learning and STANCE_KINEMATICS in caps:
            self.zmp_learner = ZmpLearner(robot, self._h)
        if settings.mode == "knots":
            # the preview's batch matrices for every batch a knot's plan can step (up to a knot
            # spacing of samples): built now, not in the first ticks that need them
            for n in range(2, int(math.ceil(self._h / self.dt_p)) + 2):
                self.pv._batch(n)
            self.interpolator.add(-self._h, self.q0.copy())
            self.interpolator.add(0.0, self.q0.copy())
        # timing records: constant memory however long the walker runs
        #: wall time of every tick [s] (:class:`~qpgait.timing.TimeRecord`: count, sum,
        #: max, quantiles to 0.5 %, the last TIMES_WINDOW times)
        self.tick_times_s = TimeRecord(self.TIMES_WINDOW)
        #: wall time of every replan [s] (as ``tick_times_s``)
        self.replan_times_s = TimeRecord(self.TIMES_WINDOW)
        self._replanned = False
        self.log_steps: list = []  # (t_commit, Step) of every committed step, for tests/plots

    #: how many of the latest tick and replan times the records keep as they are
    TIMES_WINDOW = 4096

    #: updates at most, and the step [rad] under which the standing posture counts as settled
    SETTLE_UPDATES, SETTLE_STEP = 30, 1e-9

    def _settle(self) -> None:
        """Make ``q0`` the IK's own solution of the standing targets.

        The given posture is rarely the exact minimiser of the weighted tasks at their standing
        targets (a knee off by 2 mrad on Talos); without this the first control period would
        step by that residual — an acceleration of metres per second squared to the physics."""
        targets = self.targets_at(0.0)[0]
        q = self.ik.q.copy()
        for _ in range(self.SETTLE_UPDATES):
            try:
                self.ik.update(targets)
            except SolverError as exc:
                log.warning("the standing posture does not settle: %s", exc)
                break
            q_new = self.ik.q.copy()
            step, q = float(np.abs(q_new - q).max()), q_new
            if step < self.SETTLE_STEP:
                break
        self.q0 = q

    # ------------------------------------------------------------------ construction helpers
    @classmethod
    def from_scenario(cls, scenario, *, settings: WalkerSettings | None = None, solver: str | None = None):
        """A walker for a scenario: :func:`qpgait.online.factory.walker_from_scenario` (the
        factory that reads the scenario; this name is kept for existing callers).

        Returns:
            ``(walker, setup)``: the walker and the scenario's :class:`~qpgait.scenario.RunSetup`.
        """
        from qpgait.online.factory import walker_from_scenario

        return walker_from_scenario(scenario, settings=settings, solver=solver, cls=cls)

    # ------------------------------------------------------------------ commands
    @property
    def walking(self) -> bool:
        """A walk is under way (from :meth:`start` until its output has come to rest after
        :meth:`stop`; in ``knots`` mode the plan ends its look-ahead earlier)."""
        return self.plan.walking or self.t < self._output_until - 1e-9

    def command(self, vx: float, vy: float = 0.0, yaw_rate: float = 0.0) -> None:
        """Set the velocity command [m/s, m/s, rad/s] (walking frame); takes effect on the steps
        not yet started (replanned at the next tick)."""
        cmd = Command(vx, vy, yaw_rate)
        if cmd != self._command:
            self._command = cmd
            self._dirty = True

    def queue(self, footholds) -> None:
        """Queue landing footholds (:class:`~qpgait.gait.Foothold`), used by the next steps of
        their side before the command."""
        for f in footholds:
            if not isinstance(f, Foothold):
                raise InputError(f"got {f!r}; must be a Foothold", field="footholds")
            self.plan.queue.append(f)
        self._dirty = True

    #: the shortest time left to a touchdown for the step under way to be retargeted [s]
    RETARGET_MIN_S = 0.08

    def adjustable_step(self) -> tuple | None:
        """The step :meth:`retarget_landing` would change, ``(step, "current" | "next", t0)``
        with ``t0`` the plan time [s] from which the step under way's swing can still change
        (None: no walk)."""
        plan = self.plan
        if not plan.walking or not plan.planned:
            return None
        t0 = (self._next_knot + 1) * self._h if self.settings.mode == "knots" else self.t + self.dt
        n = plan.n_committed
        if n > 0:
            step = plan.planned[n - 1].step
            t0 = max(t0, step.t_liftoff)  # (the foot moves in the air only)
            if t0 <= step.t_touchdown - self.RETARGET_MIN_S:
                return step, "current", t0
        if n < len(plan.planned):
            return plan.planned[n].step, "next", t0
        return None

    def retarget_landing(self, foothold: Foothold) -> str | None:
        """Step adjustment: land the next swing of ``foothold``'s side there instead.

        The step under way (:meth:`adjustable_step`), if that foot swings in it and its
        touchdown is at least :attr:`RETARGET_MIN_S` after the first plan time not yet given
        targets and its lift-off (in ``knots`` mode the plan runs :attr:`lead_s` ahead): its
        swing sole's path is the old one plus an offset blended from what it was to the new
        landing's by a quintic smoothstep from that time to the touchdown (C²; the knots
        already solved are kept), the ZMP reference and the steps after it re-planned.
        Otherwise the next step not yet started, if that foot swings in it (as a queued
        foothold; a footstep queue given before is replaced). Returns ``"current"``, ``"next"``
        or None (nothing changed: that foot does not swing next)."""
        if not isinstance(foothold, Foothold):
            raise InputError(f"got {foothold!r}; must be a Foothold", field="foothold")
        which = self.adjustable_step()
        if which is None or which[0].swing != foothold.side:
            return None
        step, kind, t0 = which
        if kind == "current":
            old = self._landing_fix.get(step.index)
            sp = old[0] if old is not None else self._swing_plan(step)
            x0, y0, a0 = sp.step.swing_to.in_frame_of(step.stance_foot)
            x1, y1, a1 = foothold.in_frame_of(step.stance_foot)
            c_now = self._landing_offset(step.index, t0)
            self._landing_fix = {
                step.index: (sp, t0, step.t_touchdown, c_now, np.array([x1 - x0, y1 - y0, a1 - a0]))
            }
            new = self.plan.retarget(foothold)
            self.log_steps = [(t, new if s.index == new.index else s) for t, s in self.log_steps]
        else:
            self.plan.queue.clear()
            self.plan.queue.append(foothold)
        self._dirty = True
        return kind

    def _landing_offset(self, index: int, t: float) -> np.ndarray:
        """The step adjustment's offset of the swing sole at plan time t [s]: (x, y, yaw) in the
        stance frame [m, m, rad] (zero for a step never retargeted)."""
        fix = self._landing_fix.get(index)
        if fix is None:
            return np.zeros(3)
        _, t0, t1, c0, c1 = fix
        s = min(max((t - t0) / (t1 - t0), 0.0), 1.0)
        return c0 + (c1 - c0) * (s * s * s * (10.0 + s * (-15.0 + 6.0 * s)))

    def start(self) -> None:
        """Walk off (the first step after the gait's ``start_standing``); no-op while walking."""
        if self.plan.walking:
            return
        t0 = self._k * self.dt_p  # the walk's t = 0 on the preview grid (the next sample)
        rest_err = np.abs(self.pv.state() - np.vstack([self.plan.standing_point(), np.zeros((2, 2))]))
        at_rest = rest_err[0].max() < 5e-4 and rest_err[1].max() < 1e-3 and rest_err[2].max() < 1e-2
        self.plan.start(t0)
        if self.zmp_learner is not None:
            self.zmp_learner.reset_window()
        c0 = _clock()
        self.plan.replan(t0, self._command, self._horizon)
        if at_rest:
            # as the offline plan (track_from_rest): as if standing for one horizon before t = 0
            rest = self.pv.state()
            self.pv.preroll(self.plan.zmp((self._k - self._N + np.arange(2 * self._N + 1)) * self.dt_p))
            self._fade_in(t0, rest, self.pv.state())
        else:
            self.pv.rebase(self.plan.standing_point())
            log.info("start while the CoM still moves: no pre-roll")
        self._refresh_reference(self._k)
        self._plan_next_swing()
        self.replan_times_s.append(_clock() - c0)
        self._replanned = True
        self._dirty = False

    def stop(self, after_steps: int | None = None) -> None:
        """Come to rest: the next step not yet started (or step ``after_steps - 1`` of the walk,
        if later) brings the trailing foot alongside; then the gait's ``end_standing``."""
        self.plan.request_stop(after_steps, self._plan_time)
        self._dirty = True

    # ------------------------------------------------------------------ internals
    @property
    def _plan_time(self) -> float:
        return self.t + self.lead_s

    def _refresh_reference(self, k0: int, n: int = 1) -> None:
        M = self._N + 2 + max(int(math.ceil(self.params.step_period / self.dt_p)), n) + 4
        self._ref_k0 = k0
        times = (k0 + np.arange(M)) * self.dt_p
        self._ref = self._ref_raw = self.plan.zmp(times)
        learner = getattr(self, "zmp_learner", None)
        if learner is not None and self.plan.walking and learner.observations:
            # every step gets the correction of its swing side's profile, the closing step too
            # (it is not learned from — feet alongside — but its swing leg and upper body err as
            # a regular step's do: on the G1, with it the last step no longer tips the robot)
            steps = [p.step for p in self.plan.planned]
            self._ref = self._ref_raw - learner.correction(times, steps)

    def _replan(self, t_plan: float) -> None:
        c0 = _clock()
        self.plan.consume_queue()
        self.plan.replan(t_plan, self._command, self._horizon)
        self._refresh_reference(self._k)
        self._plan_next_swing()
        self.replan_times_s.append(_clock() - c0)
        self._replanned = True

    def _plan_next_swing(self) -> None:
        """The swing trajectory of the next step to start, and its samples: part of the plan
        (a replan's cost), not of the targets of the knot that first needs them."""
        plan = self.plan
        if plan.walking and plan.n_committed < len(plan.planned):
            step = plan.planned[plan.n_committed].step
            self._swing_samples(step, self._swing_plan(step))

    def _advance_plan(self, t_plan: float) -> None:
        """Commit/replan the footsteps and step the preview up to plan time ``t_plan`` [s].

        The footstep events (a step starts, the walk ends, a command) are looked at sample by
        sample; the preview samples between two events are stepped at once
        (:meth:`~qpgait.online.preview.OnlinePreview.step_many`, the same law)."""
        plan = self.plan
        k, pending = self._k, 0
        k_end = int(math.floor((t_plan + 1e-9) / self.dt_p))
        while k <= k_end:
            if not self._dirty:  # no event before the next sample that can have one: one batch
                skip = min(self._next_event_sample(), k_end + 1) - k
                if skip > 0:
                    pending += skip
                    k += skip
                    continue
            t_k = k * self.dt_p
            if plan.walking:
                n = plan.n_committed
                if plan.commit(t_k):
                    for p in plan.planned[n : plan.n_committed]:
                        self.log_steps.append((t_k, p.step))
                    self._dirty = True
                if plan.finished(t_k):
                    self._idle_stance = plan.planned[-1].step.stance
                    plan.end_walk()
                    self._output_until = t_k
                    self._dirty = True
            if self._dirty:
                self._flush(pending)  # the replan's reference starts at sample k
                pending = 0
                self._dirty = False
                self._replan(t_k)
            pending += 1
            k += 1
        self._flush(pending)

    def _next_event_sample(self) -> int | float:
        """The first preview sample at which a step can start (be committed) or the walk end
        (inf: none); the tests of :meth:`RollingPlan.commit` and :meth:`RollingPlan.finished`."""
        plan = self.plan
        if not plan.walking or not plan.planned:
            return math.inf
        if plan.n_committed < len(plan.planned):
            t = plan.planned[plan.n_committed].step.t_start - 1e-9
        elif plan.planned[-1].closing:
            t = plan.planned[-1].step.t_end + self.params.end_standing - 1e-9
        else:
            return math.inf
        return max(int(math.ceil(t / self.dt_p - 1e-9)), self._k)

    def _flush(self, n: int) -> None:
        """Step the preview ``n`` samples from sample ``self._k``."""
        if n <= 0:
            return
        k = self._k
        a = k - self._ref_k0
        if a < 0 or a + n + self._N > len(self._ref):
            self._refresh_reference(k, n)
            a = 0
        X, u = self.pv.step_many(self._ref[a : a + n + self._N], n)
        self._last = (k + n - 1, X, u)
        self._k = k + n

    def _swing_plan(self, step) -> SwingPlan:
        key = (step.index, step.t_start, step.swing_to)
        sp = self._swing_plans.get(key)
        if sp is None:
            if len(self._swing_plans) >= 8:  # the oldest goes (never the steps under way)
                del self._swing_plans[next(iter(self._swing_plans))]
            sp = self._swing_plans[key] = SwingPlan(
                step, self.params.lift, self.tension, self.swing_timing, self.clearance, self.clearance_phase
            )
        return sp

    def _swing_samples(self, step, sp: SwingPlan) -> tuple:
        """``(sp, i0, offsets)``: the swing offsets of ``sp`` on the grid of the solves from grid
        index ``i0`` (cached for the last few swing plans)."""
        cache = self._rel_cache.get(id(sp))
        if cache is None or cache[0] is not sp:
            h = self._h if self.settings.mode == "knots" else self.dt
            i0 = int(math.floor(step.t_start / h)) - 1
            i1 = int(math.ceil(step.t_end / h)) + 2
            if len(self._rel_cache) >= 8:
                del self._rel_cache[next(iter(self._rel_cache))]
            cache = self._rel_cache[id(sp)] = (sp, i0, sp.relative(np.arange(i0, i1) * h))
        return cache

    def _relative(self, step, sp: SwingPlan, t: float) -> np.ndarray:
        """Swing offset in the stance frame at t, sampled once per step on the grid of the
        solves (ticks, or knots in ``knots`` mode): one vectorised spline evaluation instead of
        one per solve."""
        h = self._h if self.settings.mode == "knots" else self.dt
        cache = self._swing_samples(step, sp)
        j = int(round(t / h)) - cache[1]
        if abs(t - (j + cache[1]) * h) > 1e-9 or not 0 <= j < len(cache[2]):
            return sp.relative(t)
        return cache[2][j]

    #: duration of the start's fade-in [s], at most half the standing time before the first step
    FADE_IN_S = 0.5

    def _fade_in(self, t0: float, rest: np.ndarray, pre: np.ndarray) -> None:
        """Blend the CoM target from the robot at rest into the pre-rolled preview.

        The pre-roll leaves the preview's CoM at t0 a little off the standing CoM and already
        moving (on Talos 1.1 mm, 4.6 mm/s, 14 mm/s²: it anticipates the first weight shift), a
        step the robot at rest cannot take. The target is the preview's CoM plus
        ``c(s) = (1 − s)³ (A + B s + C s²)``, ``s = (t − t0) / T``: ``c`` cancels the offset,
        velocity and acceleration at t0 and vanishes with its first two derivatives at
        ``t0 + T`` (C², so no acceleration step either side)."""
        T = min(self.FADE_IN_S, max(0.5 * self.params.start_standing, 10 * self.dt_p))
        c0, c1, c2 = rest[0] - pre[0], (rest[1] - pre[1]) * T, (rest[2] - pre[2]) * T * T
        A = c0
        B = c1 + 3.0 * A
        C = 0.5 * (c2 - 6.0 * A + 6.0 * B)
        self._fade = (t0, T, A, B, C)

    def com_xy(self, t: float) -> np.ndarray:
        """The CoM commanded at plan time t [s] (within the current preview sample) [m] (2,)."""
        k, X, u = self._last
        p = self.pv.com_at(t - k * self.dt_p, X, u)
        fade = self._fade
        if fade is not None:
            t0, T, A, B, C = fade
            s = (t - t0) / T
            if s >= 1.0:
                self._fade = None
            elif s >= 0.0:
                p = p + (1.0 - s) ** 3 * (A + s * (B + s * C))
        return p

    def _stance_at(self, t: float) -> tuple:
        """(step, phase, stance side, stance foothold) at plan time t [s]."""
        step, phase = self.plan.current(t)
        if phase == "stand":
            stance = self._idle_stance
            return step, phase, stance, self.plan.feet[stance]
        return step, phase, step.stance, step.stance_foot

    def _switch_stance(self, stance: str, foot: Foothold) -> None:
        """Re-root the IK at ``stance`` (planned sole ``foot``), keeping the actual foot pose."""
        self.ik.set_stance(stance)
        self._stance = stance
        T_root = self.ik.T_world_stance_now()
        self._T_corr = T_root @ foot.T_inverse

    def targets_at(self, t: float) -> tuple[Targets, str, str, int]:
        """Targets at plan time t [s] (after :meth:`_advance_plan` to t): (targets, stance, phase,
        step index)."""
        step, phase, stance, foot = self._stance_at(t)
        if phase == "stand":
            other = self.plan.feet["right" if stance == "left" else "left"]
            x, y, yaw = other.in_frame_of(foot)
            rel = (x, y, 0.0, yaw)
            index = -1
        else:
            index = step.index
            fix = self._landing_fix.get(index)
            if fix is not None and phase == "step":  # a retargeted landing: the old path + offset
                rel = np.array(self._relative(fix[0].step, fix[0], t), dtype=float)
                d = self._landing_offset(index, t)
                rel[0] += d[0]
                rel[1] += d[1]
                rel[3] += d[2]
            else:
                sp = self._swing_plan(step)
                rel = self._relative(step, sp, t) if phase == "step" else sp.hold_state(phase == "end")
        if stance != self._stance:
            self._switch_stance(stance, foot)
        # as knot_targets (walk.loop) on the knot (T_ws T_ss, CoM, heading): the products that
        # stay the same for a stance foot computed once for it
        cache = self._frame_cache
        if cache is None or cache[0] is not foot or cache[1] is not self._T_corr:
            T_c = self._T_corr
            cache = self._frame_cache = (
                foot,
                T_c,
                T_c @ foot.T,  # actual world ← planned stance sole
                T_c[:3, :3] @ yaw_matrix(foot.yaw),  # … and the feet's heading from it
                T_c[:3, :3].copy(),
                T_c[:3, 3].copy(),
            )
        _, _, A, B, R_c, p_c = cache
        c, s = math.cos(rel[3]), math.sin(rel[3])
        T_ss = np.array(
            [[c, -s, 0.0, rel[0]], [s, c, 0.0, rel[1]], [0.0, 0.0, 1.0, rel[2]], [0.0, 0.0, 0.0, 1.0]]
        )
        half = 0.5 * math.atan2(s, c)  # the base heads along the feet's mean yaw
        ch, sh = math.cos(half), math.sin(half)
        R_base = B @ np.array([[ch, -sh, 0.0], [sh, ch, 0.0], [0.0, 0.0, 1.0]]) @ self.home.R_heading_base
        xy = self.com_xy(t)
        p_com = R_c @ np.array([xy[0], xy[1], self.z_c]) + p_c
        P = self._home_offsets @ R_base.T + p_com  # hands and head: home offsets from the CoM
        points = {k: P[i] for i, k in enumerate(self._home_keys)}
        return Targets._owned(R_base, A @ T_ss, p_com, points), stance, phase, index

    def _check(self, targets: Targets) -> tuple[bool, float]:
        """(converged, largest checked position error [m]) at ``targets``: the one convergence
        check (:class:`~qpgait.ik.convergence.ConvergenceCheck`, as the knot loop's: masks,
        frame tasks and user tasks honoured, on the vectorised and the ``measure()`` path)."""
        return self._checker.evaluate(self.ik, targets)

    def _solve(self, targets: Targets, period: float) -> tuple[int, float]:
        """IK updates towards ``targets`` (>= 1, until under the tolerance); (updates, error [m])."""
        ik = self.ik
        if self._bounds is not None and self._v_max is not None:
            dq = self._v_max * period
            self._bounds(
                np.maximum(self.robot.q_min, self._q - dq), np.minimum(self.robot.q_max, self._q + dq)
            )
        n, worst = 0, math.nan
        for count in range(1, self.settings.max_updates + 1):
            n = count
            try:
                ik.update(targets)
            except SolverError as exc:
                log.warning("t = %.3f s: %s", self.t, exc)
                break
            ok, worst = self._check(targets)
            if ok:
                break
        return n, worst

    # ------------------------------------------------------------------ the control period
    def tick(self) -> TickOutput:
        """Advance one control period and return the posture for its end time ``t``."""
        c0 = _clock()
        self._replanned = False
        self.i += 1
        self.t = t = self.i * self.dt
        if self.settings.mode == "tick":
            self._advance_plan(t)
            targets, stance, phase, index = self.targets_at(t)
            updates, err = self._solve(targets, self.dt)
            self.last_targets, self.last_error_m = targets, err
            q = self.ik.q.copy()
            qd = (q - self._q) / self.dt
        else:
            j = int(math.floor(t / self._h + 1e-9))
            need = j + 3  # the newest knot the interpolation at t uses
            updates = max(self._knot_work(need + 1), 0)  # one slice of work on the knot after it
            while self._next_knot <= need:  # (late: finish the needed knot now)
                updates += max(self._knot_work(need), 0)
            step, phase = self.plan.current(t)
            stance, index = (self._stance, -1) if step is None else (step.stance, step.index)
            q, qd = self.interpolator.at(t, j)
        self._q = q
        elapsed = _clock() - c0
        self.tick_times_s.append(elapsed)
        return TickOutput(
            t, q, qd, phase, index, stance, self.last_error_m, updates, self._replanned, elapsed
        )

    def _knot_work(self, upto: int) -> int:
        """One slice of ``knots`` mode's work on knot ``self._next_knot`` if it is <= ``upto``;
        returns the IK updates taken (or -1 if there was nothing to do).

        A knot's work is cut into slices, one per control period (time slicing: no period
        carries a whole solve): (1) the plan (footsteps, preview) to the knot's time; (2) its
        targets (a change of stance foot, re-rooting the IK, takes a slice of its own first);
        (3) the ZMP learner's multibody ZMP of the last knots; (4) what it learns from them; (5)
        the motion bounds and the initial guess (extrapolated from the last two knots); (6) the
        kinematics and errors there; (7) one IK update; (8) the tolerance check — while a
        checked error is over the tolerance, (7) and (8) again, up to ``max_updates`` — and the
        interpolating quintic that the knot completes. A slice with nothing to do (no learner,
        nothing observed) passes its period to the next one. Eight slices for a knot of one
        update, on nine periods by default; a knot that is late (more updates) finishes in the
        period that needs it."""
        if self._next_knot > upto:
            return -1
        updates = 0
        while True:
            job = self._job
            stage = _PLAN if job is None else job.stage
            code = self._stage(job, stage)
            if stage == _UPDATE:
                updates += 1
            if self._job is None or code == 2 or (code == 1 and stage in self.SLICE_ENDS):
                return updates

    #: the stages after which a period's slice of knot work ends (a stage with nothing to do
    #: passes on to the next at once): every stage — eight slices on the nine periods of a knot
    #: of one update. Measured on Talos (docs/online.md): the longest slice sets the tick's p99.
    SLICE_ENDS = frozenset({_PLAN, _TARGETS, _OBSERVE, _LEARN, _GUESS, _MEASURE, _UPDATE, _CHECK})

    def _stage(self, job: _KnotJob | None, stage: int) -> int:
        """One stage of a knot's work (see :meth:`_knot_work`, :attr:`stages`): 0 if it had
        nothing to do, 1 if it worked, 2 if it worked and the period's slice must end (a change
        of stance foot)."""
        if job is None:
            return self._plan_stage()
        return self.stages[stage].run(job)

    def _plan_stage(self, job: _KnotJob | None = None) -> int:  # (1): makes the job
        tk = self._next_knot * self._h
        self._advance_plan(tk)
        self._job = _KnotJob(tk)
        return 1

    def _targets_stage(self, job: _KnotJob) -> int:  # (2)
        _step, _phase, stance, foot = self._stance_at(job.t)
        if stance != self._stance:  # a new stance foot: re-rooting the IK takes a slice
            self._switch_stance(stance, foot)
            return 2
        targets, _stance, phase, _index = self.targets_at(job.t)
        job.targets, job.moving, job.stage = targets, phase in ("start", "step"), _OBSERVE
        return 1

    def _observe_stage(self, job: _KnotJob) -> int:  # (3)
        job.stage = _LEARN
        seen, self._to_learn = self._to_learn, None
        if seen is None:
            return 0
        job.learn = self.zmp_learner.observe(*seen)
        return 1

    def _learn_stage(self, job: _KnotJob) -> int:  # (4)
        job.stage = _GUESS
        return 1 if job.learn and self._learn() else 0

    def _guess_stage(self, job: _KnotJob) -> int:  # (5)
        q_a, q_b = self.interpolator.last_two()
        lo, hi = self.robot.q_min, self.robot.q_max
        if self._v_max is not None:
            dq = self._v_max * self._h
            lo, hi = np.maximum(lo, q_b - dq), np.minimum(hi, q_b + dq)
            if self._bounds is not None:
                self._bounds(lo, hi)
        if self._warm is not None and job.moving:
            self._warm(np.clip(q_b + _EXTRAPOLATION * (q_b - q_a), lo, hi))
        job.stage = _MEASURE
        return 1

    def _measure_stage(self, job: _KnotJob) -> int:  # (6)
        self._check(job.targets)  # the kinematics and errors at the guess, for the update
        job.stage = _UPDATE
        return 1

    def _update_stage(self, job: _KnotJob) -> int:  # (7)
        job.stage = _CHECK
        try:
            self.ik.update(job.targets)
        except SolverError as exc:
            log.warning("t = %.3f s: %s", job.t, exc)
            job.updates = self.settings.max_updates
        else:
            job.updates += 1
        return 1

    def _check_stage(self, job: _KnotJob) -> int:  # (8)
        ok, worst = self._check(job.targets)
        if ok or job.updates >= self.settings.max_updates:
            self.last_targets, self.last_error_m = job.targets, worst
            q = self.ik.q.copy()
            self.interpolator.add(job.t, q)
            if self.zmp_learner is not None:  # (its base pose: the check's fresh kinematics)
                kin = self.ik.kin
                self._to_learn = (job.t, kin.R_world_base.copy(), kin.p_world_base.copy(), q)
            self.interpolator.segment(self._next_knot - 3)  # the quintic whose last knot this is
            self._next_knot += 1
            self._job = None
        else:
            job.stage = _UPDATE
        return 1

    def _learn(self) -> bool:
        """Learn from the knot whose multibody ZMP the ZMP learner has just measured
        (``learner.pending``), if it lies in a regular step; whether it did."""
        learner = self.zmp_learner
        t1, p_mb = learner.pending
        a = int(round(t1 / self.dt_p)) - self._ref_k0
        step, phase = self.plan.current(t1)
        if phase != "step" or not 0 <= a < len(self._ref_raw):
            return False
        if any(p.closing and p.step is step for p in self.plan.planned):
            return False  # the closing step (feet alongside) is a step of its own kind
        tau = (t1 - step.t_start) / max(step.t_end - step.t_start, 1e-9)
        learner.learn(p_mb, self._ref_raw[a], step.swing, tau, step.stance_foot.yaw)
        return True

    # ------------------------------------------------------------------ reports
    def latency(self) -> dict:
        """Per-tick and per-replan wall times [s]: :func:`latency_stats` of each (of every tick
        and replan since construction; quantiles to
        :data:`~qpgait.timing.QUANTILE_REL_ERROR`)."""
        return {"tick": latency_stats(self.tick_times_s), "replan": latency_stats(self.replan_times_s)}
