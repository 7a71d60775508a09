"""The knot loop: walk a gait plan with any :class:`~qpgait.ik.WalkingIK` solver.

For each knot: measure the task errors; while a checked error exceeds the acceptable error (the
chapter's 0.2 mm by default; angles against acceptable error / leg length), do one IK update and
count it; stop at ``max_updates_per_knot`` and mark the knot failed. The stance foot is the root:
at a support switch the landed swing foot becomes the new root at its *actual* pose, and the next
step's targets are re-expressed from it (relative input, eq. 15), so errors never accumulate.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from math import isfinite

import numpy as np
import pinocchio as pin

from qpgait.errors import ParameterError, SolverError
from qpgait.ik.base import ERROR_RECORD, MOTION_BOUNDS, POSTURE_PULL, WARM_START, WalkingIK, capabilities_of
from qpgait.ik.convergence import ConvergenceCheck
from qpgait.ik.stack import TaskStack
from qpgait.ik.targets import Targets
from qpgait.kinematics import world_state
from qpgait.robot import Robot
from qpgait.walk.records import KnotRecord, WalkResult

log = logging.getLogger(__name__)
_clock = time.perf_counter


@dataclass(frozen=True)
class WalkSettings:
    """Settings of the knot loop.

    Attributes:
        tolerance_m: acceptable position error [m] (0.2 mm in the chapter), > 0.
        max_updates_per_knot: give up on a knot after this many updates (>= 1).
        strict: stop the walk at the first failed knot (results so far are still returned).
        angular_tolerance_rad: acceptable orientation error [rad]; None = tolerance / leg length.
        min_updates_per_knot: update every knot at least this often (0 or 1), even when it starts
            under the tolerance. The chapter counts 0 for such knots; but then the solved motion
            moves in steps of up to the tolerance (a target that moves less than the tolerance
            per knot is followed in jumps), which time-interpolated becomes accelerations of
            several m/s² and a multibody ZMP off by decimetres. One update makes the solution a
            smooth function of time (its residual is second order in the knot's motion).
        posture_weight: weight of a pull of every joint towards the starting posture, in every
            update, at the regularisation level (the tasks' null space: it cannot bias them;
            solvers with :meth:`~qpgait.ik.StanceIK.set_posture_pull`); 0 = none, the chapter's.
        predict: start each knot from the posture extrapolated (linearly in time) from the two
            previous converged knots, instead of the previous knot's (solvers with
            :meth:`~qpgait.ik.StanceIK.warm_start`); most knots then start within the tolerance.
            Off in the chapter's mode, whose update counts start every knot from the last one.
        joint_velocity_limits: per joint [rad/s] (shape (nq,)), or None: hard bounds
            ``|q_knot - q_previous_knot| <= limit × knot period`` in every update of the knot
            (solvers with :meth:`~qpgait.ik.WalkingIK.set_motion_bounds`).
    """

    tolerance_m: float = 2e-4
    max_updates_per_knot: int = 50
    strict: bool = False
    angular_tolerance_rad: float | None = None
    min_updates_per_knot: int = 0
    joint_velocity_limits: np.ndarray | None = None
    predict: bool = False
    posture_weight: float = 0.0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.tolerance_m) and self.tolerance_m > 0):
            raise ParameterError(
                f"got {self.tolerance_m!r}; must be a finite number > 0", field="tolerance_m"
            )
        if int(self.max_updates_per_knot) < 1:
            raise ParameterError(
                f"got {self.max_updates_per_knot!r}; must be >= 1", field="max_updates_per_knot"
            )
        if self.min_updates_per_knot not in (0, 1):
            raise ParameterError(
                f"got {self.min_updates_per_knot!r}; must be 0 or 1", field="min_updates_per_knot"
            )
        if self.joint_velocity_limits is not None:
            v = np.asarray(self.joint_velocity_limits, dtype=float)
            if v.ndim != 1 or not np.all(v > 0) or np.any(np.isnan(v)):
                raise ParameterError("must be one limit > 0 [rad/s] per joint", field="joint_velocity_limits")


class HomeReference:
    """Base, hand and head targets relative to the home posture's own pose.

    The plan gives the base a heading (the feet's mean yaw); the robot's base frame need not be
    level or face forward in its home posture (a root link turned about the vertical, a pelvis
    pitched by a bent-knee home), so the base target is the heading times the home base's
    orientation in the feet's heading frame, ``R_base* = R_heading R_home``. The chapter gives no
    arm or head motion; qpgait keeps each point where it is at home relative to the CoM, in the
    base frame: ``p* = p_com* + R_base* r_home``.
    """

    def __init__(self, robot: Robot, q_home: np.ndarray):
        ws = world_state(robot, q_home, "left")  # left sole at the origin, level
        R = ws.R_world_base
        yaw_right = float(np.arctan2(ws.T_world_swing[1, 0], ws.T_world_swing[0, 0]))
        heading = 0.5 * yaw_right  # the feet's mean heading (left yaw 0)
        c, s = np.cos(heading), np.sin(heading)
        R_heading = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        self.R_heading_base = R_heading.T @ R
        self.offsets = {k: R.T @ (p - ws.p_world_com) for k, p in ws.points.items()}

    def points(self, p_world_com: np.ndarray, R_world_base: np.ndarray) -> dict[str, np.ndarray]:
        return {k: p_world_com + R_world_base @ r for k, r in self.offsets.items()}


def knot_targets(
    knot, T_correction: np.ndarray, home: HomeReference, q_posture: np.ndarray | None
) -> Targets:
    """Targets of a gait knot, re-expressed from the actual stance foot (relative input).

    Args:
        knot: a :class:`qpgait.gait.Knot`.
        T_correction: actual stance pose × planned stance pose⁻¹ (identity when they agree).
        home: hand/head references.
        q_posture: posture target, or None.
    """
    R_c, p_c = T_correction[:3, :3], T_correction[:3, 3]
    T_swing = T_correction @ knot.T_world_swing  # = T_world_stance_actual @ T_stance_swing
    p_com = R_c @ knot.p_world_com + p_c
    R_base = R_c @ knot.R_world_base @ home.R_heading_base
    return Targets._owned(
        R_base, T_swing, p_com, home.points(p_com, R_base), None if q_posture is None else q_posture.copy()
    )


#: the knot loop's check is the one convergence check (kept under its old name)
_Checker = ConvergenceCheck


def walk(
    plan,
    ik: WalkingIK,
    robot: Robot,
    *,
    stack: TaskStack | None = None,
    settings: WalkSettings | None = None,
    q0: np.ndarray | None = None,
    posture: bool = False,
    progress: Callable[[KnotRecord, int], None] | None = None,
) -> WalkResult:
    """Solve every knot of ``plan`` with ``ik``; always returns what was computed.

    Args:
        plan: a :class:`qpgait.gait.GaitPlan`.
        ik: the solver (qpgait's :class:`~qpgait.ik.StanceIK`, placo, pink).
        robot: the robot.
        stack: the task stack (decides which errors are checked); None = all tasks.
        settings: tolerance, update budget, strictness.
        q0: starting posture [rad]; default the robot's home.
        posture: give the posture task a target (``q0``).
        progress: called after each knot with (record, number of planned knots).

    Returns:
        The :class:`WalkResult`; ``stopped`` says why it ended early (Ctrl-C, strict failure).
    """
    settings = settings or WalkSettings()
    q0 = robot.q_home.copy() if q0 is None else np.asarray(q0, dtype=float)
    ang_tol = settings.angular_tolerance_rad or settings.tolerance_m / robot.leg_length
    # user tasks (qpgait.ik.contract) are checked as the stack's are
    checker = ConvergenceCheck.for_solver(ik, stack, settings.tolerance_m, ang_tol)
    home = HomeReference(robot, q0)
    knots = list(plan)
    result = WalkResult(
        robot=robot.name,
        dof=robot.nq,
        solver=getattr(ik, "name", "?"),
        jacobian=getattr(ik, "jacobian", "?"),
        tolerance_m=settings.tolerance_m,
        knots=[],
        n_planned=len(knots),
        steps=int(max((k.step for k in knots), default=-1)) + 1,
        q0=q0.copy(),
        leg_length=robot.leg_length,
        max_updates_per_knot=settings.max_updates_per_knot,
        joint_names=tuple(robot.joint_names),
    )
    if not knots:
        return result
    first = knots[0]
    ik.set_tolerance(settings.tolerance_m)
    ik.start(q0, first.stance, first.T_world_stance)
    caps = capabilities_of(ik)  # the optional parts of WalkingIK the solver declares
    pull = ik.set_posture_pull if settings.posture_weight and POSTURE_PULL in caps else None
    if pull is not None:
        pull(settings.posture_weight, q0)
    T_corr = np.eye(4)
    T_root = np.array(first.T_world_stance, dtype=float)
    stance = first.stance
    q_posture = q0 if posture else None
    bounds = (
        ik.set_motion_bounds if settings.joint_velocity_limits is not None and MOTION_BOUNDS in caps else None
    )
    if settings.joint_velocity_limits is not None and bounds is None:
        log.warning("%s has no set_motion_bounds: joint velocity limits are not enforced", result.solver)
    v_max = None if bounds is None else np.asarray(settings.joint_velocity_limits, dtype=float)
    q_prev, t_prev = q0.copy(), None
    warm = ik.warm_start if settings.predict and WARM_START in caps else None
    solved: list[tuple[float, np.ndarray]] = []  # (time, q) of the last two converged knots
    try:
        for knot in knots:
            if bounds is not None and t_prev is not None:  # the first knot moves from q0 freely
                dq_max = v_max * max(knot.time - t_prev, 0.0)
                bounds(np.maximum(robot.q_min, q_prev - dq_max), np.minimum(robot.q_max, q_prev + dq_max))
            if knot.stance != stance:
                ik.set_stance(knot.stance)
                stance = knot.stance
                T_root = ik.pose().T_world_stance
                T_corr = T_root @ np.linalg.inv(knot.T_world_stance)
            targets = knot_targets(knot, T_corr, home, q_posture)
            if warm is not None and len(solved) == 2:
                warm(_extrapolate(solved, knot.time, robot, q_prev, v_max, t_prev))
            rec = KnotRecord(
                index=knot.index,
                step=knot.step,
                knot_in_step=knot.knot_in_step,
                time=knot.time,
                stance=knot.stance,
                stationary=knot.stationary,
                p_world_swing_target=targets.T_world_swing[:3, 3].copy(),
                p_world_com_target=targets.p_world_com.copy(),
            )
            try:
                _solve_knot(ik, targets, checker, settings, rec)
            finally:
                pose = ik.pose()
                if rec.failure and np.all(np.isfinite(pose.q)):  # (a diverged knot has no detail)
                    dq_max = None if bounds is None or t_prev is None else v_max * (knot.time - t_prev)
                    rec.failure += _failure_detail(robot, checker, rec.errors, pose.q, q_prev, dq_max)
                rec.q = pose.q
                rec.limit_violation_rad = float(
                    max(0.0, np.max(robot.q_min - pose.q), np.max(pose.q - robot.q_max))
                )
                rec.p_world_swing = pose.T_world_swing[:3, 3].copy()
                rec.p_world_com = pose.p_world_com.copy()
                rec.stance_drift_m = float(np.linalg.norm(pose.T_world_stance[:3, 3] - T_root[:3, 3]))
                result.knots.append(rec)
                q_prev, t_prev = pose.q, knot.time
                # no extrapolation from a failed knot
                solved = [*solved[-1:], (knot.time, pose.q)] if rec.converged else []
            if progress is not None:
                progress(rec, len(knots))
            if rec.failure and settings.strict:
                result.stopped = f"strict: knot {rec.index} failed ({rec.failure})"
                break
    except KeyboardInterrupt:
        result.stopped = "interrupted"
        log.warning("walk interrupted after %d of %d knots", len(result.knots), len(knots))
    finally:
        if bounds is not None:
            bounds(None, None)
        if pull is not None:
            pull(0.0)
    return result


#: ``predict``'s extrapolation: this fraction of the last two knots' change per unit time. The
#: whole change would also carry on whatever the redundant joints do in the tasks' null space
#: (an update does not pull it back); 0.9 lets that die out and costs 10 % of the prediction.
PREDICT_FRACTION = 0.9


def _extrapolate(
    solved: list[tuple[float, np.ndarray]],
    t: float,
    robot: Robot,
    q_prev: np.ndarray,
    v_max: np.ndarray | None,
    t_prev: float | None,
) -> np.ndarray:
    """The posture at time ``t`` extrapolated from the last two converged knots, inside the joint
    limits and the velocity bounds of the knot."""
    (t0, q0), (t1, q1) = solved
    q = q1 + PREDICT_FRACTION * (q1 - q0) * ((t - t1) / (t1 - t0)) if t1 > t0 else q1.copy()
    lo, hi = robot.q_min, robot.q_max
    if v_max is not None and t_prev is not None:
        dq = v_max * max(t - t_prev, 0.0)
        lo, hi = np.maximum(lo, q_prev - dq), np.minimum(hi, q_prev + dq)
    return np.clip(q, lo, hi)


def _failure_detail(
    robot: Robot,
    checker: ConvergenceCheck,
    errors: dict[str, float],
    q: np.ndarray,
    q_prev: np.ndarray,
    dq_max: np.ndarray | None,
) -> str:
    """Why a knot failed: which checked tasks are off by how much, and which joints sit on a
    position limit or on their velocity bound (``; off: swing_foot 0.35 mm; ...``)."""
    off = checker.off(errors)  # (3 digits: a 0.02 mm tolerance, 0.0236 mm off)
    parts = [f"off: {', '.join(off[:4])}"] if off else []
    span = robot.q_max - robot.q_min
    at_lo = np.flatnonzero(q <= robot.q_min + 1e-6 * span)
    at_hi = np.flatnonzero(q >= robot.q_max - 1e-6 * span)
    limited = [f"{robot.joint_names[i]} (lower, {robot.q_min[i]:+.3f} rad)" for i in at_lo]
    limited += [f"{robot.joint_names[i]} (upper, {robot.q_max[i]:+.3f} rad)" for i in at_hi]
    if limited:
        parts.append(f"on a position limit: {', '.join(limited[:4])}" + (" …" if len(limited) > 4 else ""))
    if dq_max is not None:
        inside = (q > robot.q_min + 1e-6 * span) & (q < robot.q_max - 1e-6 * span)
        on_bound = np.flatnonzero(inside & (np.abs(q - q_prev) >= dq_max * (1 - 1e-6)) & np.isfinite(dq_max))
        if on_bound.size:
            names = ", ".join(robot.joint_names[i] for i in on_bound[:4]) + (
                " …" if on_bound.size > 4 else ""
            )
            parts.append(f"joint velocity limit reached: {names}")
    return "".join(f"; {p}" for p in parts)


#: a knot whose checked error has been the same (to this relative change) for this many updates
#: in a row is stalled: a fixed point of the update above the tolerance, further updates repeat it
STALL_UPDATES, STALL_RELATIVE = 3, 1e-6


def _stalled(history: list[float]) -> bool:
    """Whether the last :data:`STALL_UPDATES` errors after updates are equal to
    :data:`STALL_RELATIVE` (``history[0]`` is the error before the first update)."""
    if len(history) < STALL_UPDATES + 2:
        return False
    last = history[-STALL_UPDATES - 1 :]
    top = max(last)
    return top > 0.0 and top - min(last) <= STALL_RELATIVE * top


def _solve_knot(
    ik: WalkingIK, targets: Targets, checker: ConvergenceCheck, settings: WalkSettings, rec: KnotRecord
) -> None:
    t0 = _clock()
    ok, worst = checker.evaluate(ik, targets)
    rec.measure_time_s += _clock() - t0
    rec.error_history.append(worst)
    if ok and settings.min_updates_per_knot and isfinite(worst):
        ok = False  # one update even so: a smooth solution in time (see WalkSettings)
    while not ok:
        if rec.updates >= settings.max_updates_per_knot:
            rec.failure = f"max updates ({settings.max_updates_per_knot}) reached"
            break
        try:
            info = ik.update(targets)
        except SolverError as exc:
            rec.failure = f"solver error: {exc}"
            log.warning("knot %d: %s", rec.index, exc)
            break
        rec.updates += 1
        if info.status == "reused":
            rec.reused_updates += 1
        rec.build_time_s += info.build_time_s
        rec.solve_time_s += info.solve_time_s
        rec.update_times_s.append(info.build_time_s + info.solve_time_s)
        t0 = _clock()
        ok, worst = checker.evaluate(ik, targets)
        rec.measure_time_s += _clock() - t0
        if not isfinite(worst):
            rec.failure = "non-finite error (diverged)"
            ok = False
            break
        rec.error_history.append(worst)
        if _stalled(rec.error_history):
            # (not the posture pull: it acts in the tasks' null space, qpgait.ik.priorities)
            rec.failure = (
                f"stalled at {worst * 1e3:.3g} mm after {rec.updates} updates (the same error update after "
                "update: a residual these tasks cannot remove)"
            )
            break
    rec.converged = ok
    # the per-task record, outside the timed path: the last check's norms when the solver keeps
    # them (qpgait's own), else measured again
    errors = ik.error_record(targets) if ERROR_RECORD in capabilities_of(ik) else None
    rec.errors = errors if errors is not None else checker.norms(ik.measure(targets))


def initial_footholds(robot: Robot, q0: np.ndarray):
    """Foot placements of posture ``q0`` on the ground, feet midpoint at the origin.

    Returns:
        ``(left0, right0)`` :class:`qpgait.gait.Foothold` s (yaw from the feet's headings).
    """
    from qpgait.gait import Foothold

    ws = world_state(robot, q0, "left")
    T_lr = ws.T_world_swing  # right foot in the left foot's frame
    yaw_r = float(pin.rpy.matrixToRpy(T_lr[:3, :3])[2])
    mid = 0.5 * T_lr[:2, 3]
    left0 = Foothold("left", float(-mid[0]), float(-mid[1]), 0.0)
    right0 = Foothold("right", float(T_lr[0, 3] - mid[0]), float(T_lr[1, 3] - mid[1]), yaw_r)
    return left0, right0


def home_com_offset(robot: Robot, q0: np.ndarray) -> tuple[np.ndarray, float]:
    """CoM of posture ``q0`` relative to the feet midpoint: ((x, y) [m], height z_c [m])."""
    ws = world_state(robot, q0, "left")
    mid = 0.5 * ws.T_world_swing[:3, 3]
    rel = ws.p_world_com - mid
    return rel[:2].copy(), float(ws.p_world_com[2])
