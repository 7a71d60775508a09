"""The fused plain-``qp`` update of a dense stack, as one object: :class:`FusedStep`.

It owns what the fast path needs and nothing else reads: its eligibility (:meth:`eligible`),
the ``W S``, ``H`` and ``g`` buffers, the reused Jacobian and Cholesky factor, the decision to
reuse them, the regularisation level's step, and its counters. It reads the builder's error array
and row weights and the box-first backend's active bounds through their public attributes
(:attr:`ProblemBuilder.errors_array`, :attr:`ProblemBuilder.row_weights`,
:attr:`BoxFirstBackend.bound_active`); :class:`~qpgait.ik.StanceIK` holds one and calls
:meth:`update`, and :meth:`forget` is the one place a change of posture, stance or pull
invalidates what it keeps.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.linalg.lapack import dposv as _posv
from scipy.linalg.lapack import dpotrf as _potrf
from scipy.linalg.lapack import dpotrs as _potrs

from qpgait.ik.priorities import feasible_fraction, null_space_step, pull_gain
from qpgait.ik.problem import IKProblem, ProblemBuilder
from qpgait.ik.qp import BoxFirstBackend
from qpgait.ik.targets import Targets

__all__ = ["FusedStep", "inside"]

_clock = time.perf_counter


def inside(q: np.ndarray, lo: np.ndarray, hi: np.ndarray, all_true: bytes) -> bool:
    """Whether ``lo <= q <= hi`` everywhere (False where q is NaN); ``all_true`` is
    ``np.ones(q.size, bool).tobytes()``. Comparing the boolean arrays' bytes with it is a few
    times cheaper than two ``.all()`` reductions (a per-update cost on the fast path)."""
    return (q >= lo).tobytes() == all_true and (q <= hi).tobytes() == all_true


class FusedStep:
    """The fused update (see :meth:`update`) for one solver's kinematics, builder and backend.

    Args:
        kin: the solver's :class:`~qpgait.kinematics.StanceKinematics`.
        builder: its :class:`~qpgait.ik.problem.ProblemBuilder` (dense).
        backend: the :class:`~qpgait.ik.qp.BoxFirstBackend` behind plain ``qp``.
        jacobian: ``fjacobian`` or ``conventional``.
        mu: the stack's regularization μ.
        reuse_jacobian: take reused-Jacobian steps (see :meth:`update`).
        checked_positions: indices of the checked position blocks of ``builder.block_names``.
    """

    #: a reused step is taken only if ‖g‖² has shrunk at least this much since the full step, i.e.
    #: if that step contracted the error well (the stale Jacobian is then still a good one)
    REUSE_CONTRACTION = 0.25
    #: ... and, with a tolerance, if its predicted residual is at most this fraction of it
    REUSE_MARGIN = 0.1

    @staticmethod
    def eligible(step, builder: ProblemBuilder, *, project: bool, step_limit, tasks, constraints) -> bool:
        """Whether a solver can take the fused path: plain ``qp`` (box-first), a dense stack, the
        projection on, no step limit, no user tasks or constraints."""
        return (
            isinstance(step, BoxFirstBackend)
            and builder.dense
            and project
            and step_limit is None
            and not tasks
            and not constraints
        )

    def __init__(self, kin, builder: ProblemBuilder, backend: BoxFirstBackend, *, jacobian: str, mu: float,
                 reuse_jacobian: bool, checked_positions: list[int]) -> None:  # fmt: skip
        self.kin, self.builder, self.backend, self.jacobian = kin, builder, backend, jacobian
        self.mu = float(mu)
        nv = kin.robot.nv
        self._w = builder.row_weights[:, None]
        self._mu_diag = self.mu * np.eye(nv)
        m = self._w.shape[0]
        # the fused step's arrays, rewritten by every full step: W S, Jᵀ W J + μ I, Jᵀ W e
        self._Sw, self._H, self._g = np.zeros((m, nv)), np.zeros((nv, nv)), np.zeros(nv)
        self._all_true = np.ones(nv, dtype=bool).tobytes()
        self.reuse_jacobian = bool(reuse_jacobian)
        # (targets, (WJ)ᵀ, Cholesky factor, g, block norms before) of the last full step
        self._reuse: tuple | None = None
        self.reused_updates = 0
        self.tolerance_m: float | None = None  # the knot loop's acceptable error, if it said
        self.checked_positions = list(checked_positions)

    def forget(self) -> None:
        """Drop the reusable step (the posture, stance or posture pull changed)."""
        self._reuse = None

    # ------------------------------------------------------------------ the reuse decision
    def checked_error(self, norms: np.ndarray | None) -> float | None:
        """Largest checked position error [m] among block ``norms`` (None without norms)."""
        if norms is None or not self.checked_positions:
            return None
        return max(norms.item(i) for i in self.checked_positions)

    def reuse_pays(self, norms_now: np.ndarray | None, norms_before: np.ndarray | None) -> bool:
        """Whether a reused step should bring the checked errors well under the tolerance.

        A full step took the error from ``e_before`` to ``e_now``; a simplified-Newton step then
        contracts it by about the same ratio, to ``e_now² / e_before``. Without a tolerance or
        the two errors (library use, dictionary checks) only the contraction test decides.
        """
        tol = self.tolerance_m
        e_before = self.checked_error(norms_before)
        if tol is None or not e_before:
            return True
        e_now = self.checked_error(norms_now)
        return e_now is None or e_now * e_now <= self.REUSE_MARGIN * tol * e_before

    # ------------------------------------------------------------------ the regularisation level
    def with_pull(self, factor: np.ndarray, dq: np.ndarray, q: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                  pull: tuple[float, np.ndarray], *, bounded: bool = False) -> np.ndarray:  # fmt: skip
        """The task step ``dq`` plus the posture pull's step in the tasks' damped null space
        (:func:`~qpgait.ik.priorities.null_space_step`, with the task step's Cholesky ``factor``).
        The pull's step is scaled to keep ``q + Δq`` inside ``[lo, hi]`` (always when ``bounded``:
        ``dq`` sits on some bounds; else only if the sum leaves them, so that an unconstrained
        task step inside the bounds stays the fast path's)."""
        v = pull[1] - q
        v -= dq  # (the level below minimises ‖Δq − v‖ over the null-space steps added to dq)
        n = null_space_step(factor, self.mu, pull_gain(pull[0], self.mu), v)
        out = dq + n
        d_lo, d_hi = lo - q, hi - q
        if bounded or not inside(out, d_lo, d_hi, self._all_true):
            out = dq + feasible_fraction(dq, n, d_lo, d_hi) * n
        return out

    # ------------------------------------------------------------------ the update
    def update(
        self,
        targets: Targets,
        q: np.ndarray,
        q_min: np.ndarray,
        q_max: np.ndarray,
        pull: tuple[float, np.ndarray] | None,
        norms_now: np.ndarray | None,
    ) -> tuple[np.ndarray, str, IKProblem | None, float]:
        """One fused update from posture ``q`` [rad] inside ``[q_min, q_max]``, the builder's
        errors already filled for ``targets`` at ``q``; ``norms_now`` the block norms measured
        there (or None). Returns ``(q_new, status, problem, t_solve_start)``: ``problem`` is the
        problem handed to the wrapped backend (None when a fused step was taken).

        One unconstrained Cholesky step: the same minimiser as
        :class:`~qpgait.ik.qp.BoxFirstBackend` (the unconstrained step *is* the QP's solution
        when ``q + Δq`` stays inside the limits); when that step crosses bounds, the step with
        those bounds fixed, and while a bound stays active the step with the last QP solution's
        active bounds fixed — each with up to three active-set corrections, and taken only if it
        satisfies the KKT conditions (:meth:`~qpgait.ik.qp.BoxFirstBackend.solve_on_active_set`);
        otherwise the wrapped backend solves the full QP from the same Hessian. The posture pull
        follows as the regularisation level's step (:meth:`with_pull`).

        With ``reuse_jacobian``, the update right after a full one, towards the *same* targets
        object, first tries the simplified-Newton step ``Δq = H₀⁻¹ J₀ᵀW e``: the weighted
        Jacobian ``J₀`` and the Cholesky factor of ``H₀`` of that full step, the error ``e``
        measured at the current posture; no Jacobian, Hessian or factorisation is rebuilt. It is
        taken if it stays inside the limits, the full step contracted the error well
        (``‖J₀ᵀW e‖²`` at most :attr:`REUSE_CONTRACTION` times its value at the full step) and,
        when the caller gave its tolerance (the knot loop does), the step is predicted to end
        under :attr:`REUSE_MARGIN` times it (:meth:`reuse_pays`) — else the full step, which
        converges quadratically, would need fewer updates. The update after a reused one is a
        full one again (Newton and simplified steps alternate: Shamanskii's method).
        """
        builder, backend, all_true = self.builder, self.backend, self._all_true
        E = builder.errors_array
        reuse = self._reuse
        if reuse is not None:
            self._reuse = None
            reuse_targets, Jw_t, factor, g_prev, norms_before = reuse
            if reuse_targets is targets and self.reuse_pays(norms_now, norms_before):
                g = Jw_t @ E
                if g @ g <= self.REUSE_CONTRACTION * (g_prev @ g_prev):
                    t1 = _clock()
                    dq, info = _potrs(factor, g)
                    if info == 0 and pull is not None:
                        dq = self.with_pull(factor, dq, q, q_min, q_max, pull)
                    q_new = q + dq
                    if info == 0 and inside(q_new, q_min, q_max, all_true):
                        self.reused_updates += 1
                        return q_new, "reused", None, t1
        S = self.kin.stacked(self.jacobian)
        Sw, H, g = self._Sw, self._H, self._g
        np.multiply(S, self._w, out=Sw)
        Jw_t = Sw.T
        np.dot(Jw_t, S, out=H)
        np.add(H, self._mu_diag, out=H)
        np.dot(E, Sw, out=g)  # Jᵀ W e = −(gradient): H Δq = Jᵀ W e (the task level)
        t1 = _clock()
        dq_free = None
        factor = None
        if not backend.bound_active:
            factor, dq, info = _posv(H, g)
            if info == 0 and pull is not None:  # the regularisation level, in the null space
                dq = self.with_pull(factor, dq, q, q_min, q_max, pull)
            q_new = q + dq
            if info == 0 and inside(q_new, q_min, q_max, all_true):
                backend.fast_solves += 1
                if self.reuse_jacobian:
                    self._reuse = (targets, Jw_t, factor, g, norms_now)
                return q_new, "ok", None, t1
            if info != 0:
                factor = None
            dq_free = dq if info == 0 else None  # a bound becomes active: those it crosses first
        # with a bound active: the step on the active bounds (KKT-checked), else daqp below
        dq = backend.solve_active(H, g, q_min - q, q_max - q, dq_free)
        problem = None
        if dq is None:
            problem = builder.dense_problem(S)
            dq = backend.solve_from(problem, H, -g, try_active=False)
        if pull is not None:
            if factor is None:
                factor, info = _potrf(H, lower=0)
                factor = factor if info == 0 else None
            if factor is not None:
                dq = self.with_pull(factor, dq, q, q_min, q_max, pull, bounded=True)
        q_new = q + dq
        np.minimum(np.maximum(q_new, q_min, out=q_new), q_max, out=q_new)
        if problem is not None:
            problem.pull = None if pull is None else (pull[0], pull[1] - q)
        return q_new, "ok", problem, t1
