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

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from qpgait.ik.stack import TaskStack
from qpgait.ik.targets import Targets
from qpgait.kinematics import StanceKinematics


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
        slices: task name → slice of its rows in J (soft) or J_eq (hard).
        hard: names of the hard tasks.
        h_block: (rows, cols) of J whose manipulability drives RDLS damping — the stance leg's
            base-orientation and CoM rows × its joints (6×6), the singularity that matters in
            walking (straight knee); None = the whole J.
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
    slices: dict[str, slice]
    hard: tuple[str, ...]
    h_block: tuple[np.ndarray, np.ndarray] | None = None

    def hessian(self) -> tuple[np.ndarray, np.ndarray]:
        """``(H, g)`` of ``½ xᵀHx + gᵀx`` (the factor 2 dropped: same minimiser)."""
        Jw = self.J * self.w[:, None]
        H = Jw.T @ self.J
        H.flat[:: H.shape[0] + 1] += self.mu
        return H, -(Jw.T @ self.e)

    def objective(self, dq: np.ndarray) -> float:
        """Value of Σ w ‖J Δq − e‖² + μ ‖Δq‖² at ``dq``."""
        r = self.J @ dq - self.e
        return float(self.w @ (r * r) + self.mu * dq @ dq)


def orientation_error(R_target: np.ndarray, R: np.ndarray) -> np.ndarray:
    """World-frame rotation error log(R* Rᵀ) [rad], (3,)."""
    return pin.log3(R_target @ R.T)


class ProblemBuilder:
    """Turns (kinematics, stack, targets) into :class:`IKProblem` s with preallocated arrays.

    The chapter's row blocks come from one :meth:`StanceKinematics.stacked` call per update; the
    builder only slices, masks and copies them into the stacked arrays (no per-joint loops).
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
        # rows of each block inside kin.stacked(): (block index, row offset) per task
        self._layout: dict[str, list[int]] = {
            "base_orientation": [0],
            "swing_foot": [1, k + 2],  # linear, angular
            "com": [k + 3],
        }
        for n, key in enumerate(kin.point_keys):
            self._layout[key] = [2 + n]
        self.tasks = [
            (name, spec)
            for name, spec in stack.tasks.items()
            if name == "posture" or name in self._layout
        ]
        self.skipped = [
            name for name in stack.tasks if name != "posture" and name not in self._layout
        ]
        self._rows = {name: self._row_index(name, spec) for name, spec in self.tasks}
        self._prepare()
        h_tasks = [n for n in ("base_orientation", "com") if n in self.soft_slices]
        self._h_rows = (
            np.concatenate([np.arange(self.J.shape[0])[self.soft_slices[n]] for n in h_tasks])
            if h_tasks
            else None
        )

    def _rows_of(self, name: str) -> int:
        return self.robot.nv if name == "posture" else (6 if name == "swing_foot" else 3)

    def _row_index(self, name: str, spec) -> np.ndarray:
        rows = np.arange(self._rows_of(name))
        return rows if spec.mask is None else np.asarray(spec.mask, dtype=int)

    def _slices(self, tasks) -> tuple[dict[str, slice], int]:
        out, m = {}, 0
        for name, spec in tasks:
            n = self._rows_of(name) if spec.mask is None else len(spec.mask)
            out[name] = slice(m, m + n)
            m += n
        return out, m

    def errors(self, targets: Targets) -> dict[str, np.ndarray]:
        """Full (unmasked) errors of the stack's tasks for the current kinematics."""
        kin = self.kin
        data = kin.data
        T_wb = kin.T_world_base
        R_wb, p_wb = T_wb[:3, :3], T_wb[:3, 3]
        out: dict[str, np.ndarray] = {}
        for name, _spec in self.tasks:
            if name == "base_orientation":
                if targets.R_world_base is not None:
                    out[name] = orientation_error(targets.R_world_base, R_wb)
            elif name == "swing_foot":
                if targets.T_world_swing is not None:
                    M = data.oMf[kin._foot_id[kin.swing]]
                    R = R_wb @ M.rotation
                    p = R_wb @ M.translation + p_wb
                    T = targets.T_world_swing
                    out[name] = np.concatenate([T[:3, 3] - p, orientation_error(T[:3, :3], R)])
            elif name == "com":
                if targets.p_world_com is not None:
                    out[name] = targets.p_world_com - (R_wb @ kin.p_base_com + p_wb)
            elif name == "posture":
                if targets.q_posture is not None:
                    out[name] = targets.q_posture - kin.q
            else:
                target = targets.points.get(name)
                if target is not None:
                    fid = self.robot.frame_ids[name]
                    out[name] = target - (R_wb @ data.oMf[fid].translation + p_wb)
        return out

    def _gather_plan(self, names: list[str]) -> tuple[np.ndarray, list[tuple[str, np.ndarray, np.ndarray]]]:
        """Row indices into the flattened ``kin.stacked()`` array for ``names`` (in order), and
        for each task the (name, stacked rows, its own rows) used to lay out its error."""
        src, lay = [], []
        for name in names:
            blocks = self._layout[name]
            flat = np.concatenate([np.arange(3) + 3 * b for b in blocks])
            rows = self._rows[name]
            src.append(flat[rows])
            lay.append((name, flat[rows], rows))
        return (np.concatenate(src) if src else np.zeros(0, dtype=int)), lay

    def _prepare(self) -> None:
        nv = self.robot.nv
        k = len(self.kin.point_keys)
        self._n_blocks = k + 4
        soft_names = [n for n, s in self.tasks if s.priority == "soft" and n != "posture"]
        hard_names = [n for n, s in self.tasks if s.priority == "hard" and n != "posture"]
        # posture rows are constant (identity): put them after the block rows, written once
        self._soft_src, self._soft_lay = self._gather_plan(soft_names)
        self._hard_src, self._hard_lay = self._gather_plan(hard_names)
        order = soft_names + [n for n, s in self.tasks if s.priority == "soft" and n == "posture"]
        horder = hard_names + [n for n, s in self.tasks if s.priority == "hard" and n == "posture"]
        self.soft_slices, m = self._slices([(n, self.stack.tasks[n]) for n in order])
        self.hard_slices, p = self._slices([(n, self.stack.tasks[n]) for n in horder])
        self.J = np.zeros((m, nv))
        self.e = np.zeros(m)
        self.w = np.zeros(m)
        for name in order:
            self.w[self.soft_slices[name]] = self.stack.tasks[name].weight
        self.J_eq = np.zeros((p, nv))
        self.e_eq = np.zeros(p)
        for name, target in (("posture", self.J), ("posture", self.J_eq)):
            sl = (self.soft_slices if target is self.J else self.hard_slices).get(name)
            if sl is not None:
                target[sl] = np.eye(nv)[self._rows[name]]
        self.hard = tuple(horder)
        self._E = np.zeros(3 * self._n_blocks)  # errors laid out like the stacked Jacobian rows

    def build(self, targets: Targets, errors: dict[str, np.ndarray] | None = None) -> IKProblem:
        """Build the problem at the kinematics' current posture (call ``kin.update`` first).

        The arrays of the returned problem are the builder's own, refilled by the next build
        (use :func:`copy_problem` to keep one).
        """
        kin = self.kin
        S = kin.stacked(self.stack.jacobian).reshape(-1, self.robot.nv)
        if errors is None:
            errors = self.errors(targets)
        q = kin.q
        E = self._E
        E[:] = 0.0  # a task without a target asks to keep its quantity still
        k = len(kin.point_keys)
        if "base_orientation" in errors:
            E[0:3] = errors["base_orientation"]
        sw = errors.get("swing_foot")
        if sw is not None:
            E[3:6] = sw[:3]
            E[3 * (k + 2) : 3 * (k + 3)] = sw[3:]
        for n, key in enumerate(kin.point_keys):
            if key in errors:
                E[3 * (2 + n) : 3 * (3 + n)] = errors[key]
        if "com" in errors:
            E[3 * (k + 3) :] = errors["com"]
        ns = self._soft_src.size
        if ns:
            np.take(S, self._soft_src, axis=0, out=self.J[:ns])
            np.take(E, self._soft_src, out=self.e[:ns])
        nh = self._hard_src.size
        if nh:
            np.take(S, self._hard_src, axis=0, out=self.J_eq[:nh])
            np.take(E, self._hard_src, out=self.e_eq[:nh])
        post = errors.get("posture")
        for table, vec in ((self.soft_slices, self.e), (self.hard_slices, self.e_eq)):
            sl = table.get("posture")
            if sl is not None:
                vec[sl] = 0.0 if post is None else post[self._rows["posture"]]
        lb = self.robot.q_min - q
        ub = self.robot.q_max - q
        if self.step_limit is not None:
            lo = np.maximum(lb, -self.step_limit)
            hi = np.minimum(ub, self.step_limit)
            # outside the limits by more than one step: move towards them by one step
            stuck = lo > hi
            if np.any(stuck):
                toward = np.where(q > self.robot.q_max, -self.step_limit, self.step_limit)
                lo = np.where(stuck, toward, lo)
                hi = np.where(stuck, toward, hi)
            lb, ub = lo, hi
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
            h_block=(self._h_rows, kin._support_cols[kin.stance]) if self._h_rows is not None else None,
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
    )
