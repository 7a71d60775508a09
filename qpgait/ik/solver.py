"""qpgait's walking IK: stance-rooted kinematics + a task stack + a QP backend or pinv rule."""

from __future__ import annotations

import time

import numpy as np
from scipy.linalg.lapack import dposv as _posv
from scipy.linalg.lapack import dpotrs as _potrs

from qpgait.errors import ParameterError
from qpgait.ik.base import Pose, UpdateInfo, WalkingIK
from qpgait.ik.checks import check_start, check_step
from qpgait.ik.pinv import PinvStep
from qpgait.ik.problem import IKProblem, ProblemBuilder
from qpgait.ik.qp import BoxFirstBackend, QPBackend
from qpgait.ik.stack import TaskStack
from qpgait.ik.targets import Targets
from qpgait.kinematics import StanceKinematics, other_side
from qpgait.robot import Robot

_clock = time.perf_counter


def _inside(q: np.ndarray, lo: np.ndarray, hi: np.ndarray, all_true: bytes) -> bool:
    """Whether ``lo <= q <= hi`` everywhere (False where q is NaN); ``all_true`` is
    ``np.ones(q.size, bool).tobytes()``. Comparing the boolean arrays' bytes with it is a few
    times cheaper than two ``.all()`` reductions (a per-update cost on the fast path)."""
    return (q >= lo).tobytes() == all_true and (q <= hi).tobytes() == all_true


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
        names = [t.name for t in self.extra_tasks]
        clash = sorted({n for n in names if names.count(n) > 1 or n in stack.tasks or n in stack.frames})
        if clash:
            raise ParameterError(
                f"got {clash}; task names must be unique, also against the stack's", field="tasks"
            )
        self._fast = None
        if (
            isinstance(step, BoxFirstBackend)
            and self.builder.dense
            and self.project
            and step_limit is None
            and not self.extra_tasks
            and not self.constraints
        ):
            w = self.builder._w_full[:, None]
            self._fast = (w, stack.regularization * np.eye(robot.nv), step)
            m, nv = w.shape[0], robot.nv
            # the fused step's arrays, rewritten by every full step: W S, Jᵀ W J + μ I, Jᵀ W e
            self._Sw, self._H, self._g = np.zeros((m, nv)), np.zeros((nv, nv)), np.zeros(nv)
            self._all_true = np.ones(nv, dtype=bool).tobytes()
        self.reuse_jacobian = bool(reuse_jacobian) and self._fast is not None
        # (targets, (WJ)ᵀ, Cholesky factor, g, block norms before) of the last full step
        self._reuse: tuple | None = None
        self.reused_updates = 0
        self.tolerance_m: float | None = None  # the knot loop's acceptable error, if it said
        self._seen: tuple[Targets, np.ndarray] | None = None  # last error_norms at this posture
        angular = ("base_orientation", "swing_foot_rot")
        self._checked_positions = [
            i
            for i, n in enumerate(self.builder._block_names)
            if n in stack.tasks and stack.tasks[n].converge and n not in angular
        ]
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

    def _seen_norms(self, targets: Targets) -> np.ndarray | None:
        """The block norms of the last :meth:`error_norms` here, if for ``targets`` at this posture."""
        seen = self._seen
        return seen[1] if seen is not None and seen[0] is targets else None

    def _checked_error(self, norms: np.ndarray | None) -> float | None:
        """Largest checked position error [m] among block ``norms`` (None without norms)."""
        if norms is None or not self._checked_positions:
            return None
        return max(norms.item(i) for i in self._checked_positions)

    def start(self, q0: np.ndarray, stance: str, T_world_stance: np.ndarray) -> None:
        q0, stance, T_world_stance = check_start(self.robot.nq, q0, stance, T_world_stance)
        self._reuse = None
        self._q = q0
        self.stance = stance
        self.T_world_stance = T_world_stance
        self._fresh = False
        if isinstance(self.step, PinvStep):
            self.step.reset()

    def set_posture_pull(self, weight: float, q_ref: np.ndarray | None = None) -> None:
        """A light pull of every joint towards ``q_ref`` [rad] (default home): ``w ‖q + Δq − q_ref‖²``
        added to every update's cost (``weight`` w ≥ 0; 0 removes it). Redundant joints then keep
        to the home posture instead of drifting in the null space of the tasks, and a task that
        cannot be met does not drive the others' joints onto their limits. QP mode only; with the
        stack's weights (10⁰–10³) a weight of 1e-4 moves the tasks' solution by ~10⁻⁶ of theirs."""
        if not (np.isfinite(weight) and weight >= 0):
            raise ParameterError(f"got {weight!r}; must be a finite number >= 0", field="weight")
        ref = self.robot.q_home if q_ref is None else np.asarray(q_ref, dtype=float)
        if ref.shape != self._q.shape or not np.all(np.isfinite(ref)):
            raise ParameterError(f"got shape {ref.shape}; must be ({self._q.size},), finite", field="q_ref")
        self._pull = (float(weight), ref.copy()) if weight > 0 else None
        self._reuse = None

    def warm_start(self, q: np.ndarray) -> None:
        """Continue from posture ``q`` [rad] (an initial guess for the next target), same stance
        foot pose; the knot loop's ``predict`` passes the extrapolation of the last knots."""
        q = np.asarray(q, dtype=float)
        if q.shape != self._q.shape or not np.all(np.isfinite(q)):
            raise ParameterError(f"got shape {q.shape}; must be ({self._q.size},), finite", field="q")
        self._q = np.minimum(np.maximum(q, self._q_min), self._q_max)
        self._fresh = False
        self._reuse = None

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
        self._reuse = None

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
                self._errors = {**self._errors, **{t.name: np.asarray(t.compute_error(cfg), dtype=float)
                                                   for t in self.extra_tasks}}  # fmt: skip
            self._errors_for = targets
            self._filled_for = targets
        return self._errors

    def configuration(self):
        """The current posture as tasks and constraints see it (a
        :class:`~qpgait.ik.contract.Configuration`)."""
        from qpgait.ik.contract import Configuration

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
        from qpgait.errors import SolverError
        from qpgait.ik.contract import checked_rows

        cfg = self.configuration()
        J, e, w = [problem.J], [problem.e], [problem.w]
        nv = self.robot.nv
        for task in self.extra_tasks:
            Jt, et = checked_rows(f"task {task.name!r}", ("Jacobian", "error"), nv,
                                  task.compute_jacobian(cfg), task.compute_error(cfg))
            J.append(Jt)
            e.append(et)
            w.append(np.full(et.size, task.weight))
        full = IKProblem(
            q=problem.q, J=np.vstack(J), e=np.concatenate(e), w=np.concatenate(w), J_eq=problem.J_eq,
            e_eq=problem.e_eq, lb=problem.lb, ub=problem.ub, mu=problem.mu, slices=problem.slices,
            hard=problem.hard, h_block=problem.h_block,
        )  # fmt: skip
        G, h = [], []
        for c in self.constraints:
            Gc, hc = checked_rows(f"constraint {c.name!r}", ("G", "h"), nv, *c.compute(cfg))
            G.append(Gc)
            h.append(hc)
        qp = full.to_problem(np.vstack(G) if G else None, np.concatenate(h) if h else None)
        solver = getattr(getattr(self.step, "fallback", self.step), "solver", None) or "daqp"
        if solver not in ("daqp", "proxsuite", "osqp", "quadprog", "clarabel", "highs", "piqp", "scs"):
            solver = "daqp"
        import qpsolvers

        sol = qpsolvers.solve_problem(qp, solver=solver)
        if sol.x is None or not sol.found:
            raise SolverError(f"the QP with user tasks/constraints has no solution ({solver})")
        q = self._q + np.asarray(sol.x)
        np.minimum(np.maximum(q, self._q_min, out=q), self._q_max, out=q)
        self._q = q
        self._fresh = False
        self.last_problem = full
        return UpdateInfo(build_time_s=t1 - t0, solve_time_s=_clock() - t1)

    #: a reused step is taken only if ‖g‖² has shrunk at least this much since the full step, i.e.
    #: if that step contracted the error well (the stale Jacobian is then still a good one)
    REUSE_CONTRACTION = 0.25
    #: ... and, with a tolerance, if its predicted residual is at most this fraction of it
    REUSE_MARGIN = 0.1

    def _reuse_pays(self, targets: Targets, norms_before: np.ndarray | None) -> bool:
        """Whether a reused step should bring the checked errors well under the tolerance.

        A full step took the error from ``e_before`` to ``e_now``; a simplified-Newton step then
        contracts it by about the same ratio, to ``e_now² / e_before``. Without a tolerance or
        the two errors (library use, dictionary checks) only the contraction test decides.
        """
        tol = self.tolerance_m
        e_before = self._checked_error(norms_before)
        if tol is None or not e_before:
            return True
        e_now = self._checked_error(self._seen_norms(targets))
        return e_now is None or e_now * e_now <= self.REUSE_MARGIN * tol * e_before

    def _accept(self, q_new: np.ndarray, t0: float, t1: float, status: str = "ok") -> UpdateInfo:
        """Take a fast path's posture (no problem object left behind) and time the update."""
        self._q = q_new
        self._fresh = False
        self.last_problem = None
        return UpdateInfo(t1 - t0, _clock() - t1, status)

    def _fast_update(self, targets: Targets) -> UpdateInfo:
        """The plain ``qp`` update of a dense stack, fused: one unconstrained Cholesky step.

        Same minimiser as :class:`~qpgait.ik.qp.BoxFirstBackend` (the unconstrained step *is* the
        QP's solution when ``q + Δq`` stays inside the limits); when that step crosses bounds,
        the step with those bounds fixed, and while a bound stays active the step with the last
        QP solution's active bounds fixed — each with up to three active-set corrections, and
        taken only if it satisfies the KKT conditions
        (:meth:`~qpgait.ik.qp.BoxFirstBackend.solve_on_active_set`); otherwise the wrapped backend
        solves the full QP from the same Hessian.

        With ``reuse_jacobian``, the update right after a full one, towards the *same* targets
        object, first tries the simplified-Newton step ``Δq = H₀⁻¹ J₀ᵀW e``: the weighted
        Jacobian ``J₀`` and the Cholesky factor of ``H₀`` of that full step, the error ``e``
        measured at the current posture; no Jacobian, Hessian or factorisation is rebuilt. It is
        taken if it stays inside the limits, the full step contracted the error well
        (``‖J₀ᵀW e‖²`` at most :attr:`REUSE_CONTRACTION` times its value at the full step) and,
        when the caller gave its tolerance (:meth:`set_tolerance`; the knot loop does), the
        step is predicted to end under :attr:`REUSE_MARGIN` times it (:meth:`_reuse_pays`) —
        else the full step, which converges quadratically, would need fewer updates. The update
        after a reused one is a full one again (Newton and simplified steps alternate:
        Shamanskii's method). The knot loop measures every update as usual.
        """
        t0 = _clock()
        if not self._fresh:
            self._refresh()
        builder, kin = self.builder, self.kin
        if self._filled_for is not targets:
            builder.fill_errors(targets)
            self._filled_for = targets
        reuse = self._reuse
        if reuse is not None:
            self._reuse = None
            reuse_targets, Jw_t, factor, g_prev, norms_before = reuse
            if reuse_targets is targets and self._reuse_pays(targets, norms_before):
                g = Jw_t @ builder._E
                if self._pull is not None:
                    g += self._pull[0] * (self._pull[1] - self._q)
                if g @ g <= self.REUSE_CONTRACTION * (g_prev @ g_prev):
                    t1 = _clock()
                    dq, info = _potrs(factor, g)
                    q_new = self._q + dq
                    if info == 0 and _inside(q_new, self._q_min, self._q_max, self._all_true):
                        self.reused_updates += 1
                        return self._accept(q_new, t0, t1, "reused")
        S = kin.stacked(self.jacobian)
        w, mu_diag, backend = self._fast
        Sw, H, g = self._Sw, self._H, self._g
        np.multiply(S, w, out=Sw)
        Jw_t = Sw.T
        np.dot(Jw_t, S, out=H)
        np.add(H, mu_diag, out=H)
        np.dot(builder._E, Sw, out=g)  # Jᵀ W e = −(gradient): H Δq = Jᵀ W e
        pull = self._pull
        if pull is not None:  # w ‖q + Δq − q_ref‖²: w I in H, w (q_ref − q) in g
            H.ravel()[:: H.shape[0] + 1] += pull[0]
            g += pull[0] * (pull[1] - self._q)
        t1 = _clock()
        q = self._q
        dq_free = None
        if not backend._bound_active:
            factor, dq, info = _posv(H, g)
            q_new = q + dq
            if info == 0 and _inside(q_new, self._q_min, self._q_max, self._all_true):
                backend.fast_solves += 1
                if self.reuse_jacobian:
                    self._reuse = (targets, Jw_t, factor, g, self._seen_norms(targets))
                return self._accept(q_new, t0, t1)
            dq_free = dq if info == 0 else None  # a bound becomes active: those it crosses first
        # with a bound active: the step on the active bounds (KKT-checked), else daqp below
        dq = backend.solve_active(H, g, self._q_min - q, self._q_max - q, dq_free)
        if dq is not None:
            q_new = q + dq
            np.minimum(np.maximum(q_new, self._q_min, out=q_new), self._q_max, out=q_new)
            return self._accept(q_new, t0, t1)
        problem = builder.dense_problem(S)
        problem.pull = None if pull is None else (pull[0], pull[1] - q)
        dq = backend.solve_from(problem, H, -g, try_active=False)
        q_new = q + dq
        np.minimum(np.maximum(q_new, self._q_min, out=q_new), self._q_max, out=q_new)
        check_step(q_new)  # (the fast paths above never accept NaN: it fails their bound tests)
        self._q = q_new
        self._fresh = False
        self.last_problem = problem
        return UpdateInfo(t1 - t0, _clock() - t1)
