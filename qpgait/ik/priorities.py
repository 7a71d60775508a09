r"""Priority levels of one IK update, and the regularisation level's step.

An update has three levels, solved in order:

1. **hard** — equalities ``J_h Δq = e_h`` (tasks with ``priority: hard``) and the inequalities
   (joint limits and motion bounds, user constraints ``G Δq ≤ h``);
2. **task** — the weighted soft tasks :math:`\sum_k w_k \|J_k \Delta q - e_k\|^2`, damped by
   :math:`\mu \|\Delta q\|^2` (the stack's ``regularization``);
3. **regularisation** — the posture pull :math:`w_p \|q + \Delta q - q_{ref}\|^2`, in the null
   space of the task level.

Damping does not bias the task level: the task step is :math:`\Delta q_1 = H^{-1} J^T W e` with
:math:`H = J^T W J + \mu I`, and :math:`\Delta q_1 = 0` exactly where :math:`J^T W e = 0` — the
weighted least-squares optimum; μ only shortens the steps. The pull is added as a step in the
(damped) null space of the task level, never as a term of its cost: :math:`N_\mu = I - H^{-1}
J^T W J = \mu H^{-1}` (an identity, since :math:`H - J^T W J = \mu I`) is the damped null-space
projector, and the pull's step is

.. math:: \Delta q_2 = c\, N_\mu^2\, (q_{ref} - q),\qquad c = \frac{w_p}{w_p + \mu}

(:func:`null_space_step`: two solves with the task step's Cholesky factor). ``c`` minimises
:math:`w_p\|n - N v\|^2 + \mu\|n\|^2` over the null-space step ``n``. Along a right singular
vector of :math:`W^{1/2} J` with singular value σ, :math:`N_\mu^2` is :math:`(\mu/(\sigma^2+\mu))^2`:
1 in the null space (the redundant joints go to the reference), :math:`\le \mu^2/\sigma^4` where
the tasks act. At a fixed point of the update :math:`J^T W e = -c\,\mu^2 H^{-1} v`, so the tasks'
error left by the pull is at most :math:`\mu^2 |v| / (\sigma (\sigma^2 + \mu))` along σ — some
10⁻⁹ of the old soft pull's :math:`w_p |v| / \sigma` for σ² ≫ μ, and independent of ``w_p``: a
larger posture weight cannot stall a task. Where the step must stay inside bounds or user
inequalities, the pull's step is scaled down (:func:`feasible_fraction`), never the task's.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg.lapack import dpotrf as _potrf
from scipy.linalg.lapack import dpotrs as _potrs

__all__ = [
    "LEVELS",
    "combine_pulls",
    "feasible_fraction",
    "null_space_step",
    "pull_gain",
    "regularisation_step",
]

#: the priority levels, highest first (a task's ``priority`` is ``hard`` or ``soft`` = the task
#: level; the posture pull is the regularisation level)
LEVELS = ("hard", "soft", "regularisation")


def pull_gain(weight: float, mu: float) -> float:
    """The fraction ``c = w_p / (w_p + μ)`` of the null-space distance to the reference that one
    update moves (1 without damping)."""
    return weight / (weight + mu) if weight + mu > 0 else 0.0


def combine_pulls(pulls) -> tuple[float, np.ndarray] | None:
    """One pull ``(w, v)`` equivalent to several ``(w_i, v_i)`` (scalar weights: ``Σ w_i ‖Δq −
    v_i‖²`` has the minimiser and curvature of ``w ‖Δq − v‖²``, w = Σ w_i, v = Σ w_i v_i / w), or
    None without any."""
    pulls = list(pulls)
    if not pulls:
        return None
    w = float(sum(wi for wi, _ in pulls))
    return w, sum(wi * vi for wi, vi in pulls) / w


def null_space_step(factor: np.ndarray, mu: float, gain: float, v: np.ndarray) -> np.ndarray:
    """``gain · (μ H⁻¹)² v``: the pull towards ``Δq = v`` [rad] in the damped null space of the
    task level, from the lower Cholesky ``factor`` of ``H = JᵀWJ + μI`` (LAPACK ``potrf``/``posv``
    layout, upper or lower as :func:`scipy.linalg.lapack.dposv` returns it: lower=0)."""
    a, info = _potrs(factor, v * (gain * mu))
    if info != 0:
        return np.zeros_like(v)
    n, info = _potrs(factor, a * mu)
    return n if info == 0 else np.zeros_like(v)


def feasible_fraction(
    dq: np.ndarray,
    n: np.ndarray,
    lb: np.ndarray,
    ub: np.ndarray,
    G: np.ndarray | None = None,
    h: np.ndarray | None = None,
) -> float:
    """The largest ``α`` in [0, 1] with ``lb ≤ dq + α n ≤ ub`` and ``G (dq + α n) ≤ h`` (``dq``
    itself feasible, to round-off; where it is not, α = 0 for that row's direction)."""
    alpha = 1.0
    x = dq + n
    if (x < lb).any() or (x > ub).any():
        with np.errstate(divide="ignore", invalid="ignore"):
            up = np.where(n > 0, (ub - dq) / n, np.inf)
            down = np.where(n < 0, (lb - dq) / n, np.inf)
        alpha = min(alpha, float(np.min(up)), float(np.min(down)))
    if G is not None and G.shape[0]:
        Gn = G @ n
        slack = h - G @ dq
        with np.errstate(divide="ignore", invalid="ignore"):
            lim = np.where(Gn > 0, slack / Gn, np.inf)
        alpha = min(alpha, float(np.min(lim)))
    return max(0.0, alpha) if np.isfinite(alpha) else 0.0


def regularisation_step(problem, dq: np.ndarray, weight: float, v: np.ndarray) -> np.ndarray:
    """The pull's step for a solved ``problem`` (an :class:`~qpgait.ik.problem.IKProblem`, its task
    step ``dq``): :func:`null_space_step` with ``H`` of the soft rows, the hard rows added with a
    weight far above the soft ones' (so the pull keeps to their null space too), scaled into the
    bounds and the problem's inequalities. Returns ``dq`` plus that step (a new array)."""
    mu = problem.mu if problem.mu > 0 else 1e-6  # (no damping: the projector needs some)
    Jw = problem.J * problem.w[:, None]
    H = Jw.T @ problem.J
    if problem.J_eq.shape[0]:
        rho = 1e3 * max(float(problem.w.max(initial=1.0)), 1.0)
        H += rho * (problem.J_eq.T @ problem.J_eq)
    H.ravel()[:: H.shape[0] + 1] += mu
    factor, info = _potrf(H, lower=0)
    if info != 0:
        return dq.copy()
    n = null_space_step(factor, mu, pull_gain(weight, mu), v - dq)
    alpha = feasible_fraction(dq, n, problem.lb, problem.ub, problem.G, problem.h)
    return dq + alpha * n
