"""QP backends for one IK update, held persistent and warm-started where the backend allows it.

* ``daqp`` — daqp's own ``daqp.solve`` (dual active set, exact): the default ``qp`` backend.
* ``proxsuite`` — one ``proxsuite.proxqp.dense.QP`` kept alive per solver, updated in place and
  warm-started from the previous result, eps_abs 1e-8 (tighter costs time and changes no update
  count; the result is projected onto the limits anyway).
* anything else qpsolvers finds installed (``osqp``, ``quadprog``, ``clarabel``, ...) through
  ``qpsolvers.solve_qp``; osqp runs with tolerances tightened to 1e-9 and polishing on, so that
  0.2 mm and the limits are met.

Whatever the backend's tolerance, the caller projects ``q + Δq`` onto the joint limits.
"""

from __future__ import annotations

import logging
import signal
from abc import ABC, abstractmethod

import numpy as np

from qpgait.errors import SolverError, UnknownNameError
from qpgait.ik.problem import IKProblem, copy_problem

log = logging.getLogger(__name__)

_QPSOLVERS_ALIASES = {"proxsuite": "proxqp"}
_SPARSE = ("osqp", "scs", "highs", "piqp", "clarabel")
_TIGHT_OPTIONS = {
    "osqp": {
        "eps_abs": 1e-9,
        "eps_rel": 1e-9,
        "polishing": False,
        "max_iter": 100_000,
        "verbose": False,
    },
    "clarabel": {"tol_gap_abs": 1e-10, "tol_gap_rel": 1e-10, "tol_feas": 1e-10},
    "scs": {"eps_abs": 1e-9, "eps_rel": 1e-9},
    "piqp": {"eps_abs": 1e-10, "eps_rel": 1e-10},
    "highs": {},
}


def _n_inequalities(problem) -> int:
    """Rows of a problem's user inequalities ``G Δq ≤ h`` (0 without; duck-typed problems too)."""
    G = getattr(problem, "G", None)
    return 0 if G is None else G.shape[0]


class QPBackend(ABC):
    """Solves an :class:`IKProblem` for Δq."""

    name: str = "?"
    #: attributes a copy or pickle does not carry (modules, LAPACK routines, solver objects);
    #: :meth:`_bind` sets them again
    _TRANSIENT: tuple[str, ...] = ()

    def _bind(self) -> None:  # noqa: B027 (a hook: most backends hold nothing transient)
        """Set the :attr:`_TRANSIENT` attributes (after a copy or unpickling)."""

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        for key in self._TRANSIENT:
            state.pop(key, None)
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._bind()

    @abstractmethod
    def solve(self, problem: IKProblem) -> np.ndarray:
        """Return Δq [rad], (nv,); raise :class:`SolverError` on failure.

        Backends that accept them also take ``H, g`` precomputed by :meth:`IKProblem.hessian`.
        """

    def version(self) -> str:
        return "?"


def _fail(backend: str, problem: IKProblem, output, what: str) -> SolverError:
    # tasks whose error is largest are the likely culprits of an infeasible update
    names = sorted(
        problem.slices,
        key=lambda n: (
            -float(
                np.abs((problem.e_eq if n in problem.hard else problem.e)[problem.slices[n]]).max(initial=0.0)
            )
        ),
    )
    return SolverError(
        f"QP backend {backend} failed: {what}",
        problem=copy_problem(problem),
        output=output,
        tasks=names[:3],
    )


class DaqpBackend(QPBackend):
    """daqp called directly (``daqp.solve``): box bounds as simple bounds, hard tasks as equalities."""

    name = "daqp"

    _TRANSIENT = ("_daqp",)

    def __init__(self, **settings):
        self._bind()
        self.settings = {"primal_tol": 1e-10, "dual_tol": 1e-12, **settings}
        self._sense: np.ndarray | None = None

    def _bind(self) -> None:
        import daqp

        self._daqp = daqp

    def version(self) -> str:
        from importlib.metadata import version

        return version("daqp")

    def solve(
        self, problem: IKProblem, H: np.ndarray | None = None, g: np.ndarray | None = None
    ) -> np.ndarray:
        if H is None or g is None:
            H, g = problem.hessian()
        p = problem.J_eq.shape[0]
        k = _n_inequalities(problem)
        n = H.shape[0]
        if self._sense is None or self._sense.shape[0] != n + p + k:
            self._sense = np.zeros(n + p + k, dtype=np.int32)
            self._sense[n : n + p] = 5  # equality (the inequalities after them: 0, two-sided)
        if k:  # G Δq ≤ h: rows with an infinite lower bound
            A = np.vstack([problem.J_eq, problem.G])
            bu = np.concatenate([problem.ub, problem.e_eq, problem.h])
            bl = np.concatenate([problem.lb, problem.e_eq, np.full(k, -1e30)])
        elif p:
            A = problem.J_eq
            bu = np.concatenate([problem.ub, problem.e_eq])
            bl = np.concatenate([problem.lb, problem.e_eq])
        else:
            A = np.zeros((0, n))
            bu, bl = problem.ub, problem.lb
        x, _f, flag, info = self._daqp.solve(H, g, A, bu, bl, self._sense, **self.settings)
        if flag < 1:
            raise _fail("daqp", problem, {"exitflag": flag, "info": info}, f"exit flag {flag}")
        return np.asarray(x)


class ProxsuiteBackend(QPBackend):
    """A persistent ``proxsuite.proxqp.dense.QP``, updated in place and warm-started."""

    name = "proxsuite"

    _TRANSIENT = ("_px", "_qp")  # (a copy starts cold)

    def __init__(self, eps_abs: float = 1e-8, eps_rel: float = 0.0, max_iter: int = 10_000):
        self._bind()
        self.eps_abs, self.eps_rel, self.max_iter = eps_abs, eps_rel, max_iter
        self._shape: tuple[int, int] | None = None
        self._warm = False

    def _bind(self) -> None:
        import proxsuite

        self._px = proxsuite
        self._qp = None

    def version(self) -> str:
        from importlib.metadata import version

        return version("proxsuite")

    def solve(self, problem: IKProblem) -> np.ndarray:
        px = self._px.proxqp
        H, g = problem.hessian()
        n, p, k = H.shape[0], problem.J_eq.shape[0], _n_inequalities(problem)
        A = problem.J_eq if p else None
        b = problem.e_eq if p else None
        C, u = (problem.G, problem.h) if k else (None, None)
        l_in = np.full(k, -1e30) if k else None  # G Δq ≤ h: no lower side
        if self._qp is None or self._shape != (n, p, k):
            qp = px.dense.QP(n, p, k, True)
            qp.settings.eps_abs = self.eps_abs
            qp.settings.eps_rel = self.eps_rel
            qp.settings.max_iter = self.max_iter
            qp.settings.verbose = False
            qp.init(H, g, A, b, C, l_in, u, problem.lb, problem.ub)
            qp.solve()  # cold start; later solves warm-start from the previous result
            self._warm = False
            qp.settings.initial_guess = px.InitialGuess.WARM_START_WITH_PREVIOUS_RESULT
            self._qp, self._shape = qp, (n, p, k)
        else:
            qp = self._qp
            qp.update(H=H, g=g, A=A, b=b, C=C, l=l_in, u=u, l_box=problem.lb, u_box=problem.ub,
                      update_preconditioner=False)  # fmt: skip
            qp.solve()
            self._warm = True
        status = qp.results.info.status
        if status != px.QPSolverOutput.PROXQP_SOLVED and self._qp is qp and self._warm:
            # a warm start from a far-away previous solution (e.g. after a support switch) can stall:
            # retry once from scratch before giving up
            self._qp = None
            return self.solve(problem)
        if status != px.QPSolverOutput.PROXQP_SOLVED:
            self._qp = None  # start cold next time
            raise _fail("proxsuite", problem, str(status), f"status {status}")
        return np.array(qp.results.x)


class QpsolversBackend(QPBackend):
    """Any backend of ``qpsolvers.solve_qp`` (one-shot; breadth rather than speed)."""

    _TRANSIENT = ("_qps",)

    def __init__(self, solver: str, **options):
        self._bind()
        self.solver = _QPSOLVERS_ALIASES.get(solver, solver)
        self.name = solver
        self.options = {**_TIGHT_OPTIONS.get(self.solver, {}), **options}

    def _bind(self) -> None:
        import qpsolvers

        self._qps = qpsolvers

    def version(self) -> str:
        from importlib.metadata import PackageNotFoundError, version

        try:
            return version(self.solver)
        except PackageNotFoundError:
            return "?"

    def solve(self, problem: IKProblem) -> np.ndarray:
        H, g = problem.hessian()
        if self.solver in _SPARSE:
            import scipy.sparse as sp

            H = sp.csc_matrix(H)
        p, k = problem.J_eq.shape[0], _n_inequalities(problem)
        qp = self._qps.Problem(
            H, g, problem.G if k else None, problem.h if k else None, problem.J_eq if p else None,
            problem.e_eq if p else None, problem.lb, problem.ub,
        )  # fmt: skip
        sol = self._qps.solve_problem(qp, solver=self.solver, **self.options)
        if sol.x is None or not sol.found:
            info = (getattr(sol, "extras", None) or {}).get("info")
            status = str(getattr(info, "status", "") or "")
            if "interrupt" in status.lower():  # OSQP catches Ctrl-C itself and returns: pass it on
                from qpgait.interrupts import Interrupted

                raise Interrupted(signal.SIGINT)
            why = "no solution returned" + (f" ({status})" if status else "")
            raise _fail(self.name, problem, None, why)
        return np.asarray(sol.x)


class BoxFirstBackend(QPBackend):
    """Exact fast path: try the unconstrained minimiser, fall back to a QP backend if it leaves the box.

    For a convex QP whose only inequalities are the bounds, the unconstrained minimiser
    ``−H⁻¹g`` (one Cholesky solve) *is* the QP's solution whenever it lies inside ``[lb, ub]`` — the
    common case while walking, where no joint limit is active. While bounds are active (a joint
    held on its limit for many updates), the bounds active at the last QP solution are tried
    first: with those variables fixed on them, the rest is one Cholesky solve, and the result *is*
    the QP's solution if it satisfies the KKT conditions (the free variables inside their bounds,
    the fixed ones' multipliers of the right sign; :meth:`solve_on_active_set`). Otherwise (or
    with hard tasks) the wrapped backend solves the full QP. This is the solver behind the plain
    ``qp`` name.
    """

    _TRANSIENT = ("_posv",)

    def __init__(self, fallback: QPBackend):
        self.fallback = fallback
        self.name = fallback.name
        self._bind()
        self.fast_solves = 0
        self.fallback_solves = 0
        self.active_set_solves = 0
        self._bound_active = False
        self._active: tuple | None = None  # the last QP solution's active bounds (see _remember_active)

    def _bind(self) -> None:
        from scipy.linalg.lapack import dposv

        self._posv = dposv  # Cholesky factor + solve in one LAPACK call

    def version(self) -> str:
        return self.fallback.version()

    @property
    def bound_active(self) -> bool:
        """Whether the last solution sat on a bound (the next update then skips the
        unconstrained attempt and starts from the active set)."""
        return self._bound_active

    def solve(self, problem: IKProblem) -> np.ndarray:
        H, g = problem.hessian()
        if _n_inequalities(problem):  # general inequalities: the wrapped backend's
            self.fallback_solves += 1
            return self.fallback.solve(problem)
        if problem.J_eq.shape[0] == 0 and not self._bound_active:
            _c, x, info = self._posv(H, -g, overwrite_a=1, overwrite_b=1)  # factorises H in place
            if info == 0 and (x >= problem.lb).all() and (x <= problem.ub).all():
                self.fast_solves += 1
                return x
            H, g = problem.hessian()
        return self.solve_from(problem, H, g)

    def solve_from(
        self, problem: IKProblem, H: np.ndarray, g: np.ndarray, *, try_active: bool = True
    ) -> np.ndarray:
        """The QP's solution from a precomputed ``(H, g)`` (``½ xᵀHx + gᵀx``): on the last active
        bounds if that solution satisfies the KKT conditions (unless ``try_active`` is False: the
        caller just tried), else the wrapped backend's; tracks the active bounds."""
        if try_active and problem.J_eq.shape[0] == 0:
            x = self.solve_active(H, -g, problem.lb, problem.ub)
            if x is not None:
                return x
        self.fallback_solves += 1
        try:
            x = self.fallback.solve(problem, H, g)
        except TypeError:  # a backend without the (H, g) shortcut
            x = self.fallback.solve(problem)
        # while the QP's solution sits on a bound, the next update likely does too: skip the
        # unconstrained attempt until the solution leaves the bounds again
        margin = 1e-9
        lo, hi = (x - problem.lb) < margin, (problem.ub - x) < margin
        self._bound_active = bool(lo.any() or hi.any())
        self._remember_active(lo, hi, problem)
        return x

    def solve_active(
        self, H: np.ndarray, h: np.ndarray, lb: np.ndarray, ub: np.ndarray, x_free: np.ndarray | None = None
    ) -> np.ndarray | None:
        """The box QP's solution by :meth:`solve_on_active_set`, or None (then the wrapped
        backend's turn). Its first guess: the bounds that the free minimiser ``x_free`` (``H⁻¹ h``)
        crosses when the caller gives it (it just left the box), else the last solution's active
        bounds, else those the free minimiser (solved here) crosses. Keeps ``_bound_active`` up to
        date."""
        if x_free is not None or self._active is None:
            if x_free is None:
                _c, x_free, info = self._posv(H, h)
                if info != 0:
                    return None
            self._active = self._active_set(x_free < lb, x_free > ub)
        x = self.solve_on_active_set(H, h, lb, ub)
        if x is not None:
            self._bound_active = self._active is not None
        return x

    def _remember_active(self, lo: np.ndarray, hi: np.ndarray, problem: IKProblem) -> None:
        """Keep the bounds that the solution sits on (``lo``, ``hi``: masks), with the constant
        arrays of :meth:`solve_on_active_set`. They are only its guess of the next active set:
        what it returns satisfies the KKT conditions, whichever bounds it fixed."""
        self._active = None if problem.J_eq.shape[0] else self._active_set(lo, hi)

    @staticmethod
    def _active_set(lo: np.ndarray, hi: np.ndarray) -> tuple | None:
        """The constant arrays of a set of variables fixed on their lower (``lo``) or upper
        (``hi``) bounds (masks), or None when none is."""
        fixed = lo | hi
        if not fixed.any():
            return None
        n = fixed.size
        fix = np.flatnonzero(fixed)
        k = fix.size
        rhs = np.zeros((n, 1 + k), order="F")  # [h | e_A]: column 0 is written by every solve
        rhs[fix, 1 + np.arange(k)] = 1.0
        # multiplier sign per fixed variable: ≥ 0 on a lower bound, ≤ 0 on an upper one, either
        # when both coincide (lb = ub)
        sign = lo[fix].astype(float) - hi[fix].astype(float)
        all_true = np.ones(n, dtype=bool).tobytes()
        return (lo, fix, rhs, sign, all_true, np.ones(k, dtype=bool).tobytes())

    #: active-set corrections tried after the last solution's active set fails the KKT check
    ACTIVE_SET_ITERATIONS = 3

    def solve_on_active_set(
        self, H: np.ndarray, h: np.ndarray, lb: np.ndarray, ub: np.ndarray
    ) -> np.ndarray | None:
        """The QP's solution ``x`` found from the last solution's active bounds, else None.

        The QP is ``min ½ xᵀHx − hᵀx, lb ≤ x ≤ ub`` (``h = −g``). With the variables ``A`` fixed on
        their bounds ``b_A``, its minimiser is ``x = x_u + W λ``: ``x_u = H⁻¹ h`` the unconstrained
        one, ``W = H⁻¹ E_A`` (``E_A`` the unit columns of ``A``), ``λ = (W_A)⁻¹ (b_A − x_u,A)`` —
        one Cholesky solve with ``1 + |A|`` right-hand sides. ``H x − h = E_A λ``: ``λ`` are the
        bounds' multipliers. That ``x`` is the (unique: H is positive definite) minimiser of the
        box-constrained QP iff ``lb ≤ x ≤ ub`` and ``λ`` is ≥ 0 on lower bounds, ≤ 0 on upper
        ones (KKT). The checks are exact (no tolerance): a borderline case returns None, for the
        wrapped backend. When the last active set fails them, up to
        :attr:`ACTIVE_SET_ITERATIONS` primal-dual active-set corrections follow (keep the fixed
        variables whose multiplier has its sign, fix the free ones outside their bounds on the
        bound they cross), each checked the same way. Counts the solves it returns in
        ``active_set_solves``.
        """
        active = self._active
        for iteration in range(1 + self.ACTIVE_SET_ITERATIONS):
            if active is None:
                if not iteration:
                    return None
                # no bound left: the unconstrained minimiser, if it is inside the box
                _c, x, info = self._posv(H, h)
                every = np.ones(x.size, dtype=bool).tobytes()
                if info != 0 or (x >= lb).tobytes() != every or (x <= ub).tobytes() != every:
                    return None
                self.active_set_solves += 1
                self._active, self._bound_active = None, False
                return x
            lo, fix, rhs, sign, all_true, fix_true = active
            np.copyto(rhs[:, 0], h)
            _c, Z, info = self._posv(H, rhs)
            if info != 0:
                return None
            x_u = Z[:, 0]
            if fix.size == 1:  # one bound (the common case): scalars
                i = fix.item()
                b = lb.item(i) if lo.item(i) else ub.item(i)
                w = Z[:, 1]
                w_i = w.item(i)  # (H⁻¹)_ii > 0
                if not w_i > 0.0:
                    return None
                lam_i = (b - x_u.item(i)) / w_i
                x = w * lam_i
                x += x_u
                x[i] = b  # exactly on the bound (x_i = b up to round-off above)
                # the KKT conditions hold (NaN fails them)
                if (
                    lam_i * sign.item(0) >= 0.0
                    and (x >= lb).tobytes() == all_true
                    and (x <= ub).tobytes() == all_true
                ):
                    self.active_set_solves += 1
                    if iteration:
                        self._active, self._bound_active = active, True
                    return x
                lam = np.array([lam_i])  # (not the solution: the general checks and corrections)
                sign_ok = lam * sign >= 0.0
            else:
                b = np.where(lo, lb, ub).take(fix)  # the fixed variables' bounds
                W = Z[:, 1:]
                _c, lam, info = self._posv(W.take(fix, axis=0), b - x_u.take(fix))  # W_A: a block of H⁻¹
                if info != 0:
                    return None
                x = np.dot(W, lam)
                x += x_u
                x.put(fix, b)  # exactly on the bounds (x_A = b_A up to round-off above)
                sign_ok = lam * sign >= 0.0
            below, above = x < lb, x > ub
            if sign_ok.tobytes() == fix_true and not below.any() and not above.any():
                if (x >= lb).tobytes() == all_true and (x <= ub).tobytes() == all_true:  # (NaN fails)
                    self.active_set_solves += 1
                    if iteration:
                        self._active, self._bound_active = active, True
                    return x
                return None
            if iteration == self.ACTIVE_SET_ITERATIONS:
                return None
            # the next guess: drop the fixed variables pulling off their bound, fix the violators
            keep = np.zeros(x.size, dtype=bool)
            keep[fix[sign_ok]] = True
            new_lo = (lo & keep) | below
            new_hi = (~lo & keep) | above
            active = self._active_set(new_lo, new_hi)
        return None


def qp_backend_names() -> list[str]:
    """Backend names usable as ``qp:<name>`` on this machine."""
    import qpsolvers

    names = set(qpsolvers.available_solvers)
    if "proxqp" in names:
        names.discard("proxqp")
        names.add("proxsuite")
    try:
        import daqp  # noqa: F401

        names.add("daqp")
    except ImportError:
        pass
    return sorted(names)


def make_backend(name: str, **options) -> QPBackend:
    """A QP backend by name (``daqp``, ``proxsuite``, ``osqp``, ``quadprog``, ...)."""
    available = qp_backend_names()
    if name not in available:
        raise UnknownNameError(
            f"unknown or unavailable QP backend {name!r}; available here: {', '.join(available)} "
            f"(install others with pip, e.g. pip install qpsolvers[open_source_solvers])"
        )
    if name == "daqp":
        return DaqpBackend(**options)
    if name == "proxsuite":
        return ProxsuiteBackend(**options)
    return QpsolversBackend(name, **options)
