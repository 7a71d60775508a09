r"""Building one IK update: stacked task errors and Jacobians → an inspectable problem.

For tasks ``k`` with row Jacobians :math:`J_k`, errors :math:`e_k` (target − current, world frame)
and weights :math:`w_k`, the update :math:`\Delta q` solves

.. math::
    \min_{\Delta q}\ \sum_k w_k \|J_k \Delta q - e_k\|^2 + \mu \|\Delta q\|^2
    \quad \text{s.t.}\quad lb \le \Delta q \le ub,\ J_h \Delta q = e_h\ (\text{hard tasks}),

with :math:`lb = q_{min} - q`, :math:`ub = q_{max} - q` (and an optional step limit). In the
standard form :math:`\tfrac12 x^T H x + g^T x`: :math:`H = 2(J^T W J + \mu I)`,
:math:`g = -2 J^T W e`.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from qpgait.errors import ParameterError, UnknownNameError
from qpgait.ik.base import block_names
from qpgait.ik.contract import FrameTask
from qpgait.ik.stack import TaskStack
from qpgait.ik.targets import Targets
from qpgait.kinematics import StanceKinematics, kernels
from qpgait.robot.frames import frame_id


@dataclass
class IKProblem:
    """One linearised IK update, ready for any solver (inspect, save or benchmark it).

    Attributes:
        q: posture the problem was built at [rad], (nv,).
        J: stacked soft-task Jacobian, (m, nv).
        e: stacked soft-task errors, (m,) [m or rad].
        w: per-row weights, (m,).
        J_eq, e_eq: hard-task rows (equalities), (p, nv) and (p,).
        lb, ub: bounds on Δq [rad], (nv,).
        mu: regularisation weight μ.
        slices: task name → its rows in J (soft) or J_eq (hard): a slice or an index array.
        hard: names of the hard tasks.
        h_block: (rows, cols) of J whose manipulability drives RDLS damping — the stance leg's
            base-orientation and CoM rows × its joints (6×6), the singularity that matters in
            walking (straight knee); None = the whole J.
        pull: a posture pull ``(w, dq_ref)`` of the regularisation level (QP mode), or None: a
            step towards ``dq_ref`` in the null space of the tasks after they are solved
            (:mod:`qpgait.ik.priorities`), never a term of :meth:`hessian`'s cost.
        G, h: user inequalities ``G Δq ≤ h``, (k, nv) and (k,), or None (every backend takes them).
    """

    q: np.ndarray
    J: np.ndarray
    e: np.ndarray
    w: np.ndarray
    J_eq: np.ndarray
    e_eq: np.ndarray
    lb: np.ndarray
    ub: np.ndarray
    mu: float
    slices: dict[str, slice | np.ndarray]
    hard: tuple[str, ...]
    h_block: tuple[np.ndarray, np.ndarray] | None = None
    pull: tuple[float, np.ndarray] | None = None
    G: np.ndarray | None = None
    h: np.ndarray | None = None

    def hessian(self) -> tuple[np.ndarray, np.ndarray]:
        """``(H, g)`` of ``½ xᵀHx + gᵀx`` (the factor 2 dropped: same minimiser)."""
        Jw = self.J * self.w[:, None]
        H = Jw.T @ self.J
        g = -(Jw.T @ self.e)
        if self.mu:
            H.ravel()[:: H.shape[0] + 1] += self.mu  # H is a fresh C-contiguous array: a view
        return H, g

    def to_problem(self, G: np.ndarray | None = None, h: np.ndarray | None = None):
        """This update as a ``qpsolvers.Problem`` (``½ xᵀPx + qᵀx``, ``G x ≤ h``, ``A x = b``,
        ``lb ≤ x ≤ ub``): the problem's own inequalities (:attr:`G`, :attr:`h`), or ``G``, ``h``
        given here."""
        import qpsolvers

        P, g = self.hessian()
        p = self.J_eq.shape[0]
        if G is None and self.G is not None and self.G.shape[0]:
            G, h = self.G, self.h
        return qpsolvers.Problem(
            P, g, G, h, self.J_eq if p else None, self.e_eq if p else None, self.lb.copy(), self.ub.copy()
        )

    def n_inequalities(self) -> int:
        """Number of rows of :attr:`G` (0 without inequalities)."""
        return 0 if self.G is None else self.G.shape[0]

    def objective(self, dq: np.ndarray) -> float:
        """Value of the task level's Σ w ‖J Δq − e‖² + μ ‖Δq‖² at ``dq`` (the posture pull, a
        lower level, is not part of it)."""
        r = self.J @ dq - self.e
        return float(self.w @ (r * r) + self.mu * dq @ dq)


_log3 = pin.log3
#: the shape of a frame task's target, by the task's type
_FRAME_TARGET_SHAPES = {"position": (3,), "orientation": (3, 3), "pose": (4, 4)}
_dot = np.dot  # cheaper than the @ operator (np.matmul) for these small 2-D products



class ProblemBuilder:
    """Turns (kinematics, stack, targets) into :class:`IKProblem` s with preallocated arrays.

    Errors are written straight into an array laid out like :meth:`StanceKinematics.stacked`
    (positions of swing foot, hands/head, CoM, then base and swing orientation), so that for the
    common stack — every task a soft, unmasked row block with a target — the problem *is* the
    stacked Jacobian with per-row weights (zero for blocks the stack does not use): no copying.
    Masked, hard and posture tasks take a gathering path instead.
    """

    def __init__(
        self,
        kin: StanceKinematics,
        stack: TaskStack,
        *,
        step_limit: float | np.ndarray | None = None,
    ):
        self.kin = kin
        self.stack = stack
        self.robot = kin.robot
        nv = self.robot.nv
        self.step_limit = (
            None if step_limit is None else np.broadcast_to(np.asarray(step_limit, float), (nv,))
        )
        k = len(kin.point_keys)
        self._k = k
        # rows of each task inside kin.stacked()
        self._layout: dict[str, np.ndarray] = {
            "swing_foot": np.r_[0:3, 3 * (k + 3) : 3 * (k + 4)],
            "com": np.arange(3 * (k + 1), 3 * (k + 2)),
            "base_orientation": np.arange(3 * (k + 2), 3 * (k + 3)),
        }
        for n, key in enumerate(kin.point_keys):
            self._layout[key] = np.arange(3 * (n + 1), 3 * (n + 2))
        self.tasks = [
            (name, spec) for name, spec in stack.tasks.items() if name == "posture" or name in self._layout
        ]
        self.skipped = [name for name in stack.tasks if name != "posture" and name not in self._layout]
        self._rows = {name: self._row_index(name, spec) for name, spec in self.tasks}
        # general frame tasks: (name, spec, frame id, rows of the 6-row frame Jacobian they use)
        self.frame_tasks = []
        self._frame_task: dict[str, FrameTask] = {}
        for name, spec in stack.frames.items():
            if not self.robot.model.existFrame(spec.frame):
                raise UnknownNameError(
                    f"frame task {name!r}: frame {spec.frame!r} is not in robot {self.robot.name}"
                )
            base_rows = {"position": np.arange(3), "orientation": np.arange(3, 6), "pose": np.arange(6)}[
                spec.type
            ]
            rows = base_rows if spec.mask is None else base_rows[np.asarray(spec.mask, dtype=int)]
            self.frame_tasks.append((name, spec, frame_id(self.robot.model, spec.frame), rows))
            self._frame_task[name] = FrameTask.from_spec(name, spec)  # (one frame task, also a user's)
            self._rows[name] = np.arange(len(rows))
        self._frame_err: dict[str, np.ndarray] = {}
        self._frame_kinds = {name: spec.type for name, spec, _fid, _rows in self.frame_tasks}
        self._E = np.zeros(3 * (k + 4))  # errors laid out like the stacked Jacobian rows
        self._row_keep = np.ones(3 * (k + 4))
        self._block_sum = np.kron(np.eye(k + 4), np.ones((3, 1)))
        for name, spec in self.tasks:
            if name != "posture" and spec.mask is not None:
                rows = self._layout[name]
                self._row_keep[rows] = 0.0
                self._row_keep[rows[self._rows[name]]] = 1.0
        self._keep_all = bool((self._row_keep == 1.0).all())
        self._names = {n for n, _ in self.tasks}
        self._block_names = block_names(kin.point_keys)
        self._point_rows = [(key, 1 + n) for n, key in enumerate(kin.point_keys)]
        self._task_names = [n for n, _ in self.tasks]
        self._P = np.zeros((k + 2, 3))  # position targets laid out like kin.W
        self._n_pos = 3 * (k + 2)
        self._pos_keep = np.ones(self._n_pos)  # 0 on the position rows of tasks without a target
        self._norms = np.zeros(k + 4)  # the compiled kernel's block norms
        self._kernel = None  # the compiled fill_errors (qpgait.kinematics.kernels), bound on first use
        self._kernel_bound = not kernels.enabled()  # (switched off or not built: nothing to bind)
        self._layout_now = None
        self._bind_views()
        self._target_layouts: dict[tuple[bool, ...], tuple] = {}
        self._targets: Targets | None = None
        self.dense = not self.frame_tasks and all(
            spec.priority == "soft" and spec.mask is None and name != "posture" for name, spec in self.tasks
        )
        if self.dense:
            self._w_full = np.zeros(3 * (k + 4))
            for name, spec in self.tasks:
                self._w_full[self._layout[name]] = spec.weight
            self._dense_slices = {name: self._layout[name] for name, _ in self.tasks}
        self._prepare()
        h_rows = [self._layout[n] for n in ("base_orientation", "com") if n in dict(self.tasks)]
        if self.dense:
            self._h_rows = np.concatenate(h_rows) if h_rows else None
        else:
            h_tasks = [n for n in ("base_orientation", "com") if n in self.soft_slices]
            self._h_rows = (
                np.concatenate([np.arange(self.J.shape[0])[self.soft_slices[n]] for n in h_tasks])
                if h_tasks
                else None
            )
        self._problem: IKProblem | None = None

    def _bind_views(self) -> None:
        """Views into the error array by block (a copy binds its own: see __setstate__)."""
        k = self._k
        self._E_pos = self._E[: self._n_pos].reshape(k + 2, 3)
        self._E_base = self._E[3 * (k + 2) : 3 * (k + 3)]
        self._E_swing_rot = self._E[3 * (k + 3) :]

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        for key in ("_E_pos", "_E_base", "_E_swing_rot"):
            state.pop(key, None)
        if state["_kernel"] is not None:
            state["_kernel"], state["_kernel_bound"] = None, False  # bound again to the copy's arrays
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._bind_views()

    def _rows_of(self, name: str) -> int:
        if name in self.stack.frames:
            return len(self._rows[name])
        return self.robot.nv if name == "posture" else (6 if name == "swing_foot" else 3)

    def _row_index(self, name: str, spec) -> np.ndarray:
        rows = np.arange(self._rows_of(name))
        return rows if spec.mask is None else np.asarray(spec.mask, dtype=int)

    def _slices(self, tasks) -> tuple[dict[str, slice], int]:
        out, m = {}, 0
        for name, spec in tasks:
            n = self._rows_of(name) if spec.mask is None or name in self.stack.frames else len(spec.mask)
            out[name] = slice(m, m + n)
            m += n
        return out, m

    def _prepare(self) -> None:
        nv = self.robot.nv
        soft_names = [n for n, s in self.tasks if s.priority == "soft" and n != "posture"]
        hard_names = [n for n, s in self.tasks if s.priority == "hard" and n != "posture"]
        self._soft_src = np.concatenate([self._layout[n][self._rows[n]] for n in soft_names] or [[]]).astype(
            int
        )
        self._hard_src = np.concatenate([self._layout[n][self._rows[n]] for n in hard_names] or [[]]).astype(
            int
        )
        # posture rows are constant (identity): after the block rows, written once
        frame_soft = [n for n, sp, _, _ in self.frame_tasks if sp.priority == "soft"]
        frame_hard = [n for n, sp, _, _ in self.frame_tasks if sp.priority == "hard"]
        order = (
            soft_names + frame_soft + [n for n, s in self.tasks if s.priority == "soft" and n == "posture"]
        )
        horder = (
            hard_names + frame_hard + [n for n, s in self.tasks if s.priority == "hard" and n == "posture"]
        )
        specs = {**self.stack.tasks, **self.stack.frames}
        self.soft_slices, m = self._slices([(n, specs[n]) for n in order])
        self.hard_slices, p = self._slices([(n, specs[n]) for n in horder])
        self.J = np.zeros((m, nv))
        self.e = np.zeros(m)
        self.w = np.zeros(m)
        for name in order:
            self.w[self.soft_slices[name]] = specs[name].weight
        self.J_eq = np.zeros((p, nv))
        self.e_eq = np.zeros(p)
        for table, target in ((self.soft_slices, self.J), (self.hard_slices, self.J_eq)):
            sl = table.get("posture")
            if sl is not None:
                target[sl] = np.eye(nv)[self._rows["posture"]]
        self.hard = tuple(horder)
        self._J_eq0 = np.zeros((0, nv))
        self._e_eq0 = np.zeros(0)

    # ------------------------------------------------------------------ errors
    def _check_targets(self, targets: Targets) -> None:
        """Targets that fit this robot and stack: ``q_posture`` of nq joints, ``frames`` keyed by
        the stack's frame tasks with their type's shape; else a ParameterError naming the field."""
        q = targets.q_posture
        if q is not None and q.shape != (self.robot.nq,):
            raise ParameterError(f"got shape {q.shape}; must be ({self.robot.nq},)", field="q_posture")
        if targets.frames:
            kinds = self._frame_kinds
            for key, value in targets.frames.items():
                if key not in kinds:
                    near = difflib.get_close_matches(key, list(kinds), n=1)
                    hint = f"; did you mean {near[0]!r}?" if near else ""
                    allowed = ", ".join(kinds) or "none: the stack has no frame tasks"
                    raise UnknownNameError(
                        f"no frame task {key!r}{hint} (the stack's: {allowed})", field="frames"
                    )
                if value.shape != _FRAME_TARGET_SHAPES[kinds[key]]:
                    raise ParameterError(
                        f"got shape {value.shape}; a {kinds[key]} task's target must be "
                        f"{_FRAME_TARGET_SHAPES[kinds[key]]}",
                        field=f"frames.{key}",
                    )

    def _cache_targets(self, targets: Targets) -> None:
        """Lay the targets out like ``kin.W`` (swing foot, points, CoM) once per targets object."""
        if targets.q_posture is not None or targets.frames:
            self._check_targets(targets)
        T_sw, p_com, R_base = targets.T_world_swing, targets.p_world_com, targets.R_world_base
        points = targets.points
        # which targets are given: the None pattern of the fields and the point keys (cheap to hash)
        signature = (T_sw is None, p_com is None, R_base is None, targets.q_posture is None, *points)
        layout = self._target_layouts.get(signature)
        if layout is None:
            given = tuple(key in points for key, _ in self._point_rows)
            full = (T_sw is not None, p_com is not None, R_base is not None, targets.q_posture is not None)
            layout = self._target_layouts[signature] = self._layout_for((*full, *given))
        has, self._all_targets, self._pos_mask, self._points, given_rows = layout
        if layout is not self._layout_now:
            self._layout_now = layout
            self._pos_keep[:] = 1.0 if self._pos_mask is None else self._pos_mask
        self._has = has
        P = self._P  # rows without a target are unused (masked)
        if T_sw is not None:
            P[0] = T_sw[:3, 3]
            self._R_swing = T_sw[:3, :3]
        for key, row in given_rows:
            P[row] = points[key]
        if p_com is not None:
            P[-1] = p_com
        self._R_base = R_base
        self._has_base = has["base_orientation"]
        self._has_swing = has["swing_foot"]
        self._targets = targets

    def _layout_for(self, signature: tuple[bool, ...]) -> tuple[dict, bool, np.ndarray | None, list, tuple]:
        """Which tasks have a target, for one pattern of given targets (see :meth:`_cache_targets`),
        and the rows of ``_P`` the given points fill."""
        names = self._names
        has_sw, has_com, has_base, has_posture, *has_points = signature
        has = {
            "swing_foot": has_sw and "swing_foot" in names,
            "com": has_com and "com" in names,
            "base_orientation": has_base and "base_orientation" in names,
            "posture": has_posture and "posture" in names,
        }
        mask = np.zeros(self._k + 2, dtype=bool)
        mask[0] = has["swing_foot"]
        mask[-1] = has["com"]
        points = []
        for (key, row), given in zip(self._point_rows, has_points):
            has[key] = mask[row] = given and key in names
            if has[key]:
                points.append((key, row))
        # a task without a target asks to keep its quantity still: its error rows stay 0
        all_targets = all(has[n] for n in self._task_names)
        given_rows = tuple((key, row) for (key, row), given in zip(self._point_rows, has_points) if given)
        return has, all_targets, (None if all_targets else np.repeat(mask, 3)), points, given_rows

    def fill_errors(self, targets: Targets) -> np.ndarray:
        """Write the errors (target − current, world frame) into the stacked layout; returns it.

        Rows: swing-foot position, hand/head points, CoM, base orientation, swing-foot
        orientation (3 each), as :meth:`StanceKinematics.stacked`. Rows of tasks without a
        target are 0.
        """
        if targets is not self._targets:
            self._cache_targets(targets)
        kernel = self._kernel if self._kernel_bound else self._bind_kernel()
        if kernel is not None:  # the lines below, and block_norms', in one C call
            kernel.run(self._R_base if self._has_base else None, self._R_swing if self._has_swing else None)
            return self._E
        kin = self.kin
        np.subtract(self._P, kin.W, out=self._E_pos)
        if not self._all_targets:
            self._E[: self._n_pos] *= self._pos_mask
        if self._has_base:
            self._E_base[:] = _log3(_dot(self._R_base, kin._Rt))  # (kin._Rt is R_WBᵀ)
        else:
            self._E_base[:] = 0.0
        if self._has_swing:
            self._E_swing_rot[:] = _log3(_dot(self._R_swing, kin.R_world_swing.T))
        else:
            self._E_swing_rot[:] = 0.0
        return self._E

    @property
    def errors_array(self) -> np.ndarray:
        """The error array :meth:`fill_errors` writes (laid out like the stacked Jacobian's rows;
        the same array object for the builder's life)."""
        return self._E

    @property
    def row_weights(self) -> np.ndarray:
        """Per-row weights of the dense layout (0 on blocks the stack does not use); dense
        stacks only."""
        if not self.dense:
            raise AttributeError("row_weights: only a dense stack has the stacked layout's weights")
        return self._w_full

    @property
    def block_names(self) -> tuple[str, ...]:
        """Names of the 3-row blocks of :meth:`fill_errors` (``swing_foot_rot`` = its orientation)."""
        return self._block_names

    def _bind_kernel(self):
        """The compiled :meth:`fill_errors` bound to this builder's and its kinematics' arrays, or
        None (not built or switched off: :mod:`qpgait.kinematics.kernels`)."""
        kin = self.kin
        self._kernel = kernels.error_kernel(
            self._P, kin.W, kin._Rt, kin.R_world_swing, self._E, self._pos_keep, self._row_keep, self._norms
        )
        self._kernel_bound = True
        return self._kernel

    def block_norms(self) -> np.ndarray:
        """Euclidean norm of each block of the last :meth:`fill_errors`, masked rows only [m or rad]
        (a fresh array)."""
        if self._kernel is not None:
            return self._norms.copy()  # (the kernel computed them with the errors)
        Em = self._E if self._keep_all else self._E * self._row_keep
        norms = _dot(np.square(Em), self._block_sum)  # sums each block's 3 squared rows
        return np.sqrt(norms, out=norms)

    def errors(self, targets: Targets) -> dict[str, np.ndarray]:
        """Errors (target − current, world frame) of the stack's tasks that have a target.

        Values are views into the builder's error array, valid until the next call.
        """
        E = self.fill_errors(targets)
        has = self._has
        k = self._k
        kin = self.kin
        out: dict[str, np.ndarray] = {}
        if has["base_orientation"]:
            out["base_orientation"] = E[3 * (k + 2) : 3 * (k + 3)]
        if has["swing_foot"]:
            out["swing_foot"] = E[self._layout["swing_foot"]]
        for key, row in self._points:
            out[key] = E[3 * row : 3 * row + 3]
        if has["com"]:
            out["com"] = E[3 * (k + 1) : 3 * (k + 2)]
        if has["posture"]:
            out["posture"] = targets.q_posture - kin.q
        self._frame_err = {}
        for name, spec, fid, _rows in self.frame_tasks:
            target = targets.frames.get(name)
            if target is None:
                continue
            err = self._frame_task[name].error_at(kin.frame_pose(fid), np.asarray(target, dtype=float))
            if spec.mask is not None:
                err = err[np.asarray(spec.mask, dtype=int)]
            out[name] = err
            self._frame_err[name] = err
        return out

    # ------------------------------------------------------------------ problem
    def set_motion_bounds(self, q_lo: np.ndarray | None, q_hi: np.ndarray | None) -> None:
        """Bounds on ``q + Δq`` tighter than the joint limits [rad] (None, None: the joint limits)."""
        self.q_min = self.robot.q_min if q_lo is None else np.asarray(q_lo, dtype=float)
        self.q_max = self.robot.q_max if q_hi is None else np.asarray(q_hi, dtype=float)

    def _bounds(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        q_min = getattr(self, "q_min", self.robot.q_min)
        q_max = getattr(self, "q_max", self.robot.q_max)
        lb = q_min - q
        ub = q_max - q
        if self.step_limit is not None:
            lo = np.maximum(lb, -self.step_limit)
            hi = np.minimum(ub, self.step_limit)
            # outside the limits by more than one step: move towards them by one step
            stuck = lo > hi
            if np.any(stuck):
                toward = np.where(q > q_max, -self.step_limit, self.step_limit)
                lo = np.where(stuck, toward, lo)
                hi = np.where(stuck, toward, hi)
            lb, ub = lo, hi
        return lb, ub

    def dense_problem(self, S: np.ndarray) -> IKProblem:
        """The dense problem (every task a soft, unmasked block) over ``S = kin.stacked()``.

        Its ``J`` is ``S`` itself, its ``e`` the error array of :meth:`fill_errors` and its ``w``
        per-row weights (0 for blocks the stack does not use): nothing is copied.
        """
        kin = self.kin
        q = kin.q
        lb, ub = self._bounds(q)
        h_block = (self._h_rows, kin._support_cols[kin.stance]) if self._h_rows is not None else None
        problem = self._problem
        if problem is None:
            problem = self._problem = IKProblem(
                q=q, J=S, e=self._E, w=self._w_full, J_eq=self._J_eq0, e_eq=self._e_eq0, lb=lb, ub=ub,
                mu=self.stack.regularization, slices=self._dense_slices, hard=(), h_block=h_block,
            )
        else:
            problem.q, problem.J, problem.lb, problem.ub, problem.h_block = q, S, lb, ub, h_block
        return problem

    def build(self, targets: Targets, *, filled: bool = False) -> IKProblem:
        """Build the problem at the kinematics' current posture (call ``kin.update`` first).

        The returned problem's arrays are the builder's own, refilled by the next build (use
        :func:`copy_problem` to keep one). ``filled=True`` says that :meth:`fill_errors` already
        ran for these targets at this posture.
        """
        kin = self.kin
        S = kin.stacked(self.stack.jacobian)
        if not filled or targets is not self._targets:
            self.fill_errors(targets)
        if self.dense:
            return self.dense_problem(S)
        q = kin.q
        lb, ub = self._bounds(q)
        h_block = (self._h_rows, kin._support_cols[kin.stance]) if self._h_rows is not None else None
        E = self._E
        ns = self._soft_src.size
        if ns:
            np.take(S, self._soft_src, axis=0, out=self.J[:ns])
            np.take(E, self._soft_src, out=self.e[:ns])
        nh = self._hard_src.size
        if nh:
            np.take(S, self._hard_src, axis=0, out=self.J_eq[:nh])
            np.take(E, self._hard_src, out=self.e_eq[:nh])
        if self.frame_tasks:
            if not filled:
                self.errors(targets)
            kind = self.stack.jacobian
            for name, _spec, fid, rows in self.frame_tasks:
                hard = name in self.hard_slices
                sl = self.hard_slices[name] if hard else self.soft_slices[name]
                (self.J_eq if hard else self.J)[sl] = kin.frame_jacobian(fid, kind)[rows]
                err = self._frame_err.get(name)
                (self.e_eq if hard else self.e)[sl] = 0.0 if err is None else err
        post = None if targets.q_posture is None else targets.q_posture - q
        for table, vec in ((self.soft_slices, self.e), (self.hard_slices, self.e_eq)):
            sl = table.get("posture")
            if sl is not None:
                vec[sl] = 0.0 if post is None else post[self._rows["posture"]]
        return IKProblem(
            q=q,
            J=self.J,
            e=self.e,
            w=self.w,
            J_eq=self.J_eq,
            e_eq=self.e_eq,
            lb=lb,
            ub=ub,
            mu=self.stack.regularization,
            slices={**self.soft_slices, **self.hard_slices},
            hard=self.hard,
            h_block=h_block,
        )


def copy_problem(problem: IKProblem) -> IKProblem:
    """A deep copy (a builder reuses its arrays: copy a problem to keep it past the next build)."""
    return IKProblem(
        q=problem.q.copy(),
        J=problem.J.copy(),
        e=problem.e.copy(),
        w=problem.w.copy(),
        J_eq=problem.J_eq.copy(),
        e_eq=problem.e_eq.copy(),
        lb=problem.lb.copy(),
        ub=problem.ub.copy(),
        mu=problem.mu,
        slices=dict(problem.slices),
        hard=problem.hard,
        h_block=problem.h_block,
        pull=None if problem.pull is None else (problem.pull[0], problem.pull[1].copy()),
        G=None if problem.G is None else problem.G.copy(),
        h=None if problem.h is None else problem.h.copy(),
    )
