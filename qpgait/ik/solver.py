"""qpgait's walking IK: stance-rooted kinematics + a task stack + a QP backend or pinv rule."""

from __future__ import annotations

import time

import numpy as np

from qpgait.errors import ParameterError
from qpgait.ik.base import CAPABILITIES, Pose, UpdateInfo, WalkingIK
from qpgait.ik.checks import check_start, check_step
from qpgait.ik.contract import Configuration, Task, constraint_rows
from qpgait.ik.convergence import ConvergenceCheck
from qpgait.ik.fastpath import FusedStep
from qpgait.ik.pinv import PinvStep
from qpgait.ik.priorities import (
    combine_pulls,
    regularisation_step,
)
from qpgait.ik.problem import IKProblem, ProblemBuilder
from qpgait.ik.qp import QPBackend
from qpgait.ik.stack import TaskStack
from qpgait.ik.targets import Targets
from qpgait.kinematics import StanceKinematics, other_side
from qpgait.robot import Robot

_clock = time.perf_counter


class StanceIK(WalkingIK):
    """IK rooted at the stance foot: one QP (or pseudo-inverse step) per update.

    Args:
        robot: the robot.
        stack: the task stack (its ``jacobian`` field picks F-Jacobian or conventional).
        step: a :class:`QPBackend` (QP mode) or a :class:`PinvStep` (validation mode).
        name: solver name for reports (``qp:daqp``, ``rdls``, ...).
        project: clip ``q + Δq`` onto the joint limits after each update (QP mode: always on, so
            limits hold to round-off whatever the backend's tolerance).
        step_limit: optional per-update bound on |Δq_i| [rad].
        tasks, constraints: user :class:`~qpgait.ik.contract.Task` s and
            :class:`~qpgait.ik.contract.Constraint` s of every update (QP mode only): the update
            is then one QP through qpsolvers with them, the stack's rows and the bounds.
        reuse_jacobian: on the fused plain-``qp`` path, let the further updates of one target
            reuse the Jacobian and Cholesky factor of its first update (a simplified-Newton step:
            see :meth:`_fast_update`). Other solvers always rebuild.

    Example::

        ik = StanceIK(robot, load_task_stack("fjacobian"), DaqpBackend(), name="qp:daqp")
        ik.start(robot.q_home, "left", np.eye(4))
        errors = ik.measure(targets)
        ik.update(targets)
    """

    #: every optional part of the protocol (motion bounds, posture pull, warm start, error
    #: record, its stance kinematics ``kin``)
    capabilities = CAPABILITIES

    def __init__(
        self,
        robot: Robot,
        stack: TaskStack,
        step: QPBackend | PinvStep,
        *,
        name: str = "qp",
        project: bool | None = None,
        step_limit: float | np.ndarray | None = None,
        reuse_jacobian: bool = False,
        tasks=(),
        constraints=(),
    ):
        self.robot = robot
        self.stack = stack
        self.step = step
        self.name = name
        self.jacobian = stack.jacobian
        self.kin = StanceKinematics(robot)
        self.builder = ProblemBuilder(self.kin, stack, step_limit=step_limit)
        self.project = isinstance(step, QPBackend) if project is None else project
        self._q_min, self._q_max = robot.q_min, robot.q_max
        self._motion_bounded = False
        self._is_qp = isinstance(step, QPBackend)
        # fused fast path: plain `qp` (box-first) on a dense stack with the projection on
        self._pull: tuple[float, np.ndarray] | None = None  # posture pull (weight, q_ref)
        self.extra_tasks = tuple(tasks)  # user tasks and constraints (qpgait.ik.contract)
        self.constraints = tuple(constraints)
        for i, task in enumerate(self.extra_tasks):
            needed = ("name", "weight", "converge", "compute_error", "compute_jacobian")
            if not all(hasattr(task, a) for a in needed):
                raise ParameterError(
                    f"got {task!r}; must be a task (qpgait.ik.contract.Task: name, weight, converge, "
                    "compute_error, compute_jacobian)",
                    field=f"tasks[{i}]",
                )
        for i, con in enumerate(self.constraints):
            if not hasattr(con, "compute"):
                raise ParameterError(
                    f"got {con!r}; must be a constraint (qpgait.ik.contract.Constraint: compute)",
                    field=f"constraints[{i}]",
                )
            if getattr(con, "takes_dt", False):
                raise ParameterError(
                    f"got {con!r}; a walking solver has no period dt: bound joint velocities with "
                    "set_motion_bounds (the knot loop's joint_velocity_limits), or use solve_ik",
                    field=f"constraints[{i}]",
                )
        names = [t.name for t in self.extra_tasks]
        clash = sorted({n for n in names if names.count(n) > 1 or n in stack.tasks or n in stack.frames})
        if clash:
            raise ParameterError(
                f"got {clash}; task names must be unique, also against the stack's", field="tasks"
            )
        # the checked position blocks of error_norms (the knot loop's check: qpgait.ik.convergence)
        check = ConvergenceCheck(stack, 1.0, 1.0, self.extra_tasks)
        checked = check.position_blocks(self.builder.block_names)
        # the fused fast path (plain qp on a dense stack), one object: qpgait.ik.fastpath
        self._fast: FusedStep | None = None
        if FusedStep.eligible(step, self.builder, project=self.project, step_limit=step_limit,
                              tasks=self.extra_tasks, constraints=self.constraints):  # fmt: skip
            self._fast = FusedStep(self.kin, self.builder, step, jacobian=self.jacobian,
                                   mu=stack.regularization, reuse_jacobian=reuse_jacobian,
                                   checked_positions=checked)  # fmt: skip
        self.reuse_jacobian = bool(reuse_jacobian) and self._fast is not None
        self.tolerance_m: float | None = None  # the knot loop's acceptable error, if it said
        self._seen: tuple[Targets, np.ndarray] | None = None  # last error_norms at this posture
        self._q = robot.q_home.copy()
        self.stance = "left"
        self.T_world_stance = np.eye(4)
        self._fresh = False  # kinematics computed at the current q?
        self._errors: dict[str, np.ndarray] | None = None
        self._errors_for: Targets | None = None  # errors are cached per (posture, targets object)
        self._filled_for: Targets | None = None
        self.last_problem: IKProblem | None = None

    # ------------------------------------------------------------------ state
    @property
    def q(self) -> np.ndarray:
        return self._q

    def _refresh(self) -> None:
        if not self._fresh:
            self.kin.update(self._q, self.stance, self.T_world_stance)
            self._fresh = True
            self._errors = None
            self._filled_for = None
            self._seen = None

    def set_motion_bounds(self, q_lo: np.ndarray | None, q_hi: np.ndarray | None) -> None:
        """Hard bounds on the posture for the next updates, inside the joint limits [rad].

        The knot loop sets ``q_previous_knot ± v_max × knot period`` (joint velocity limits);
        ``(None, None)`` restores the joint limits. Every update (QP, fused path, projection,
        reused steps) keeps ``q`` inside them.
        """
        self._motion_bounded = q_lo is not None and q_hi is not None
        if not self._motion_bounded:
            self._q_min, self._q_max = self.robot.q_min, self.robot.q_max
            self.builder.set_motion_bounds(None, None)
        else:
            lo = np.maximum(np.asarray(q_lo, dtype=float), self.robot.q_min)
            hi = np.minimum(np.asarray(q_hi, dtype=float), self.robot.q_max)
            self._q_min, self._q_max = lo, hi
            self.builder.set_motion_bounds(lo, hi)

    def set_tolerance(self, tolerance_m: float | None) -> None:
        """The acceptable position error [m] the caller checks against (the knot loop tells).

        Only used to decide when a reused-Jacobian step is worth taking (see :meth:`_fast_update`).
        """
        if tolerance_m is not None and not (isinstance(tolerance_m, (int, float)) and tolerance_m > 0):
            raise ParameterError(
                f"got {tolerance_m!r}; must be a number > 0 [m], or None", field="tolerance_m"
            )
        self.tolerance_m = tolerance_m
        if self._fast is not None:
            self._fast.tolerance_m = tolerance_m

    @property
    def reused_updates(self) -> int:
        """Updates that reused an earlier update's Jacobian and factorisation (fused path)."""
        return 0 if self._fast is None else self._fast.reused_updates

    def _forget(self) -> None:
        """The posture, stance or pull changed: the fused path's reusable step is stale."""
        if self._fast is not None:
            self._fast.forget()

    def _seen_norms(self, targets: Targets) -> np.ndarray | None:
        """The block norms of the last :meth:`error_norms` here, if for ``targets`` at this posture."""
        seen = self._seen
        return seen[1] if seen is not None and seen[0] is targets else None

    def start(self, q0: np.ndarray, stance: str, T_world_stance: np.ndarray) -> None:
        q0, stance, T_world_stance = check_start(self.robot.nq, q0, stance, T_world_stance)
        self._forget()
        self._q = q0
        self.stance = stance
        self.T_world_stance = T_world_stance
        self._fresh = False
        if isinstance(self.step, PinvStep):
            self.step.reset()

    def set_posture_pull(self, weight: float, q_ref: np.ndarray | None = None) -> None:
        """A pull of every joint towards ``q_ref`` [rad] (default home), ``w ‖q + Δq − q_ref‖²``, at
        the regularisation level (``weight`` w ≥ 0; 0 removes it): after the tasks' step, a step
        in their null space (:mod:`qpgait.ik.priorities`), so redundant joints keep to the
        reference instead of drifting, and the tasks are not biased by it whatever ``w``. Each
        update moves the null-space part of the distance by ``w / (w + μ)`` (μ the stack's
        regularization). QP mode only."""
        if not (np.isfinite(weight) and weight >= 0):
            raise ParameterError(f"got {weight!r}; must be a finite number >= 0", field="weight")
        ref = self.robot.q_home if q_ref is None else np.asarray(q_ref, dtype=float)
        if ref.shape != self._q.shape or not np.all(np.isfinite(ref)):
            raise ParameterError(f"got shape {ref.shape}; must be ({self._q.size},), finite", field="q_ref")
        self._pull = (float(weight), ref.copy()) if weight > 0 else None
        self._forget()

    def warm_start(self, q: np.ndarray) -> None:
        """Continue from posture ``q`` [rad] (an initial guess for the next target), same stance
        foot pose; the knot loop's ``predict`` passes the extrapolation of the last knots."""
        q = np.asarray(q, dtype=float)
        if q.shape != self._q.shape or not np.all(np.isfinite(q)):
            raise ParameterError(f"got shape {q.shape}; must be ({self._q.size},), finite", field="q")
        self._q = np.minimum(np.maximum(q, self._q_min), self._q_max)
        self._fresh = False
        self._forget()

    def set_stance(self, stance: str) -> None:
        if stance == self.stance:
            return
        self._refresh()
        kin = self.kin
        if stance == kin.swing:  # the swing foot lands: its world pose is the kinematics' already
            T_new = np.eye(4)
            T_new[:3, :3] = kin.R_world_swing
            T_new[:3, 3] = kin.W[0]
        else:
            raise ParameterError(f"got {stance!r}; allowed: left, right", field="stance")
        self.stance = stance
        self.T_world_stance = T_new
        self._fresh = False
        self._forget()

    def T_world_stance_now(self) -> np.ndarray:
        """The stance foot's world pose (4×4): where the last ``start`` or ``set_stance`` rooted it."""
        return self.T_world_stance

    def pose(self) -> Pose:
        self._refresh()
        kin = self.kin  # (the world task points and swing rotation are kin's, computed already)
        T_world_base = kin.T_world_base
        T_world_stance = T_world_base @ kin.data.oMf[self.robot.frame_ids[f"{self.stance}_foot"]].homogeneous
        T_world_swing = np.eye(4)
        T_world_swing[:3, :3] = kin.R_world_swing
        T_world_swing[:3, 3] = kin.W[0]
        return Pose(
            q=self._q.copy(),
            T_world_base=T_world_base,
            T_world_stance=T_world_stance,
            T_world_swing=T_world_swing,
            p_world_com=kin.W[-1].copy(),
        )

    @property
    def swing(self) -> str:
        return other_side(self.stance)

    # ------------------------------------------------------------------ IK
    def measure(self, targets: Targets) -> dict[str, np.ndarray]:
        self._refresh()
        if self._errors is None or self._errors_for is not targets:
            self._errors = self.builder.errors(targets)
            if self.extra_tasks:
                cfg = self.configuration()
                self._errors = {**self._errors, **{t.name: Task.error(t, cfg)
                                                   for t in self.extra_tasks}}  # fmt: skip
            self._errors_for = targets
            self._filled_for = targets
        return self._errors

    def configuration(self):
        """The current posture as tasks and constraints see it (a
        :class:`~qpgait.ik.contract.Configuration`)."""
        self._refresh()
        return Configuration(self.robot, self.kin, self.jacobian)

    def error_norms(self, targets: Targets) -> tuple[tuple[str, ...], np.ndarray] | None:
        """Per-block error norms (masked rows) for the knot loop's check, without building dicts.

        Returns the block names (``swing_foot``, hands/head, ``com``, ``base_orientation``,
        ``swing_foot_rot``) and their norms [m or rad].
        """
        builder = self.builder
        if builder.frame_tasks or self.extra_tasks:
            return None  # frame and user tasks are checked through measure()'s dictionary
        if not self._fresh:  # self._refresh(), inlined (once per update)
            self.kin.update(self._q, self.stance, self.T_world_stance)
            self._fresh = True
            self._errors = None
            self._seen = None
            builder.fill_errors(targets)
            self._filled_for = targets
        elif self._filled_for is not targets:
            builder.fill_errors(targets)
            self._filled_for = targets
        norms = builder.block_norms()
        self._seen = (targets, norms)
        return builder._block_names, norms

    def error_record(self, targets: Targets) -> dict[str, float] | None:
        """The per-task error norms [m or rad] of the last :meth:`error_norms`, if it was for
        ``targets`` at the current posture (else None): the tasks with a target, as the knot
        loop's ``checker.norms(measure(targets))`` gives them, without measuring again."""
        seen = self._seen
        if seen is None or seen[0] is not targets or not self._fresh:
            return None
        has = self.builder._has
        return {
            name: value
            for name, value in zip(self.builder._block_names, seen[1].tolist())
            if has.get("swing_foot" if name == "swing_foot_rot" else name)
        }

    def build(self, targets: Targets) -> IKProblem:
        """The problem of the next update (inspectable; arrays reused by the next build)."""
        self._refresh()
        filled = self._filled_for is targets
        self._filled_for = targets
        return self.builder.build(targets, filled=filled)

    def update(self, targets: Targets) -> UpdateInfo:
        if self._fast is not None:
            return self._fast_update(targets)
        t0 = _clock()
        problem = self.build(targets)
        t1 = _clock()
        pull = self._pull if self._is_qp else None
        problem.pull = None if pull is None else (pull[0], pull[1] - self._q)
        if self.extra_tasks or self.constraints:
            return self._contract_update(problem, t0, t1)
        dq = self.step.solve(problem) if self._is_qp else self.step(problem)
        if problem.pull is not None:  # the regularisation level, in the tasks' null space
            dq = regularisation_step(problem, dq, *problem.pull)
        q = self._q + dq
        if self.project or self._motion_bounded:  # onto the limits (and the motion bounds)
            np.minimum(np.maximum(q, self._q_min, out=q), self._q_max, out=q)
        check_step(q)
        self._q = q
        self._fresh = False
        self.last_problem = problem
        t2 = _clock()
        return UpdateInfo(build_time_s=t1 - t0, solve_time_s=t2 - t1)

    def _contract_update(self, problem: IKProblem, t0: float, t1: float) -> UpdateInfo:
        """One QP with the user's tasks (extra soft rows) and constraints (``G Δq ≤ h``)."""
        cfg = self.configuration()
        nv = self.robot.nv
        J, e, w = [problem.J], [problem.e], [problem.w]
        J_eq, e_eq = [problem.J_eq], [problem.e_eq]
        slices, m, p = dict(problem.slices), problem.J.shape[0], problem.J_eq.shape[0]
        hard = list(problem.hard)
        pulls = [] if problem.pull is None else [problem.pull]  # the regularisation level
        for task in self.extra_tasks:
            Jt, et = Task.rows(task, cfg, nv)  # (the kept rows, checked)
            priority = getattr(task, "priority", "soft")
            if priority == "regularisation":  # a PostureTask (unmasked): q_ref − q
                pulls.append((task.weight, et))
                continue
            if priority == "hard":  # the hard level: J Δq = e
                J_eq.append(Jt)
                e_eq.append(et)
                slices[task.name] = slice(p, p + et.size)
                hard.append(task.name)
                p += et.size
                continue
            J.append(Jt)
            e.append(et)
            w.append(Task.row_weights(task, et.size))
            slices[task.name] = slice(m, m + et.size)
            m += et.size
        G, h = [], []
        lb, ub = problem.lb, problem.ub
        for c in self.constraints:
            bounds = getattr(c, "bounds", None)
            if bounds is not None:  # a box on Δq (ConfigurationLimit): simple bounds
                lo, hi = bounds(cfg)
                lb, ub = np.maximum(lb, lo), np.minimum(ub, hi)
                continue
            Gc, hc = constraint_rows(c, cfg, nv)
            G.append(Gc)
            h.append(hc)
        # the stack's rows, the user's, the same posture pull and the user's inequalities, solved
        # by the backend the solver was built with (qp:proxsuite is proxsuite here too)
        full = IKProblem(
            q=problem.q, J=np.vstack(J), e=np.concatenate(e), w=np.concatenate(w), J_eq=np.vstack(J_eq),
            e_eq=np.concatenate(e_eq), lb=lb, ub=ub, mu=problem.mu, slices=slices,
            hard=tuple(hard), h_block=problem.h_block, pull=combine_pulls(pulls),
            G=np.vstack(G) if G else None, h=np.concatenate(h) if h else None,
        )  # fmt: skip
        dq = np.asarray(self.step.solve(full))
        if full.pull is not None:
            dq = regularisation_step(full, dq, *full.pull)
        q = self._q + dq
        np.minimum(np.maximum(q, self._q_min, out=q), self._q_max, out=q)
        check_step(q)
        self._q = q
        self._fresh = False
        self.last_problem = full
        return UpdateInfo(build_time_s=t1 - t0, solve_time_s=_clock() - t1)

    def _fast_update(self, targets: Targets) -> UpdateInfo:
        """The plain ``qp`` update of a dense stack, fused (:meth:`FusedStep.update`)."""
        t0 = _clock()
        if not self._fresh:
            self._refresh()
        if self._filled_for is not targets:
            self.builder.fill_errors(targets)
            self._filled_for = targets
        q_new, status, problem, t1 = self._fast.update(
            targets, self._q, self._q_min, self._q_max, self._pull, self._seen_norms(targets)
        )
        if problem is None:  # a fused step: no problem object left behind
            return self._accept(q_new, t0, t1, status)
        check_step(q_new)  # (the fused steps never accept NaN: it fails their bound tests)
        self._q = q_new
        self._fresh = False
        self.last_problem = problem
        return UpdateInfo(t1 - t0, _clock() - t1)

    def _accept(self, q_new: np.ndarray, t0: float, t1: float, status: str = "ok") -> UpdateInfo:
        """Take a fused step's posture (no problem object left behind) and time the update."""
        self._q = q_new
        self._fresh = False
        self.last_problem = None
        return UpdateInfo(t1 - t0, _clock() - t1, status)
