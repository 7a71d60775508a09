"""Interpolating splines under tension (the chapter's eq. 16, corrected: docs/gait.md §4).

On segment ``i`` (``t_i <= t <= t_{i+1}``, ``h_i = t_{i+1} - t_i``) and for one coordinate with
tension ``σ = σ_i > 0`` the spline lies in span{1, t, sinh σt, cosh σt}:

.. math::

    S(t) = \\frac{z_i \\sinh σ(t_{i+1}-t) + z_{i+1} \\sinh σ(t-t_i)}{σ^2 \\sinh σh_i}
         + (y_i - z_i/σ^2)\\frac{t_{i+1}-t}{h_i} + (y_{i+1} - z_{i+1}/σ^2)\\frac{t-t_i}{h_i}

with knot values ``y_i`` and knot second derivatives ``z_i``.  ``S'' - σ^2 S`` is affine on every
segment (the chapter's eq. 17, which *defines* the family; it does not determine the ``z_i``).
The ``z_i`` come from the tridiagonal C¹ system (omitted by the chapter)

``e_{k-1} z_{k-1} + (d_{k-1} + d_k) z_k + e_k z_{k+1} = Δ_k - Δ_{k-1}``,

``d_i = coth(σh)/σ - 1/(σ²h)``, ``e_i = 1/(σ²h) - 1/(σ sinh σh)``, ``Δ_i = (y_{i+1}-y_i)/h_i``,
with ``z_0 = z_n = 0`` (natural) or velocity rows (clamped).

Numerics: every hyperbolic ratio is evaluated as a ratio of exponentials with ``expm1`` (no overflow
for σh up to 1e5 and beyond), and the combinations that cancel for small σh (``sinh`` minus its
linear part, divided by σ²) use their Taylor series below ``x = σh = 1``; the spline is therefore
accurate from σh ≈ 1e-8 (where it equals the cubic spline) to the polygonal limit σh → ∞.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Literal

import numpy as np
from scipy.linalg import solve_banded

from qpgait.errors import ParameterError, check_finite

__all__ = ["TensionSpline", "normalised_tension", "rest_to_rest"]

_SERIES_BELOW = 1.0  # use Taylor series for x = σh below this
_N_TERMS = 10  # series terms: x^(2k-2)/(2k)! < 1e-21 for x < 1 and k > 10
_FACT = [math.factorial(n) for n in range(2 * _N_TERMS + 3)]


def _sinh_ratio(u: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``sinh(u x) / sinh(x)`` for x > 0, 0 <= u <= 1, without overflow."""
    return np.exp(-(1.0 - u) * x) * np.expm1(-2.0 * u * x) / np.expm1(-2.0 * x)


def _xcosh_ratio(u: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``x cosh(u x) / sinh(x)`` for x > 0, 0 <= u <= 1, without overflow."""
    return x * np.exp(-(1.0 - u) * x) * (1.0 + np.exp(-2.0 * u * x)) / -np.expm1(-2.0 * x)


def _sinhc(x: np.ndarray) -> np.ndarray:
    """``sinh(x)/x`` by its series (x small)."""
    x2 = x * x
    out = np.zeros_like(x2)
    for k in range(_N_TERMS, -1, -1):
        out = out * x2 + 1.0 / _FACT[2 * k + 1]
    return out


def _g0(u: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``(sinh(u x)/sinh(x) - u) / x²``: the tension part of the position basis (dimensionless).

    Tends to ``(u³ - u)/6`` (the cubic-spline basis) as x → 0 and to ``-u/x²`` away from u = 1 as
    x → ∞.
    """
    u, x = np.broadcast_arrays(np.asarray(u, float), np.asarray(x, float))
    out = np.empty(u.shape)
    small = x < _SERIES_BELOW
    if np.any(~small):
        xb, ub = x[~small], u[~small]
        out[~small] = (_sinh_ratio(ub, xb) - ub) / (xb * xb)
    if np.any(small):
        xs, us = x[small], u[small]
        x2, u2 = xs * xs, us * us
        # u [s(ux) - s(x)] / (x² s(x)),  s(y) = sinh(y)/y = Σ y^{2k}/(2k+1)!
        acc = np.zeros_like(xs)
        for k in range(_N_TERMS, 0, -1):
            acc = acc * x2 + (u2**k - 1.0) / _FACT[2 * k + 1]
        out[small] = us * acc / _sinhc(xs)
    return out


def _g1(u: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``(x cosh(u x)/sinh(x) - 1) / x²``: the tension part of the velocity basis (dimensionless).

    ``d_i = h g1(1, x)`` and ``e_i = -h g1(0, x)``; tends to ``(3u² - 1)/6`` as x → 0.
    """
    u, x = np.broadcast_arrays(np.asarray(u, float), np.asarray(x, float))
    out = np.empty(u.shape)
    small = x < _SERIES_BELOW
    if np.any(~small):
        xb, ub = x[~small], u[~small]
        out[~small] = (_xcosh_ratio(ub, xb) - 1.0) / (xb * xb)
    if np.any(small):
        xs, us = x[small], u[small]
        x2, u2 = xs * xs, us * us
        # [c(ux) - s(x)] / (x² s(x)),  c(y) = cosh(y) = Σ y^{2k}/(2k)!
        acc = np.zeros_like(xs)
        for k in range(_N_TERMS, 0, -1):
            acc = acc * x2 + (u2**k / _FACT[2 * k] - 1.0 / _FACT[2 * k + 1])
        out[small] = acc / _sinhc(xs)
    return out


def tension_coefficients(sigma: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Tridiagonal coefficients ``d_i, e_i`` [s] of the C¹ system (docs/gait.md §4).

    Args:
        sigma: tensions σ_i [1/s], > 0.
        h: segment lengths h_i [s], > 0, broadcastable with ``sigma``.

    Returns:
        ``(d, e)`` with ``d > e > 0``; ``d → h/3``, ``e → h/6`` as σh → 0.
    """
    x = np.asarray(sigma, float) * np.asarray(h, float)
    h = np.broadcast_to(h, x.shape)
    return h * _g1(np.ones_like(x), x), -h * _g1(np.zeros_like(x), x)


def normalised_tension(t: Sequence[float] | np.ndarray, tau: float = 2.0) -> np.ndarray:
    """Per-segment tensions ``σ_i = τ / h_i`` [1/s] for a normalised tension ``τ = σh``.

    Args:
        t: knot times [s], strictly increasing, at least two.
        tau: normalised tension σh (dimensionless, > 0). τ ≈ 1–3 is a slightly tightened cubic,
            τ ≥ 10 is nearly polygonal. Default 2 (docs/gait.md §4).

    Returns:
        Array of shape (n-1,).
    """
    t = _check_times(t)
    _check_tension_value("tau", tau)
    with np.errstate(over="ignore"):
        sigma = float(tau) / np.diff(t)
    if not np.isfinite(sigma).all():
        raise ParameterError(f"got {tau!r}; too large: tau / h overflows for these knot times", field="tau")
    return sigma


def _check_times(t) -> np.ndarray:
    try:
        t = np.asarray(t, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ParameterError(f"got {t!r}; must be a 1-D array of numbers", field="t") from exc
    if t.ndim != 1 or t.size < 2:
        raise ParameterError(
            f"got shape {t.shape}; must be a 1-D array with at least 2 knot times", field="t"
        )
    check_finite("t", t)
    if np.any(np.diff(t) <= 0):
        i = int(np.argmax(np.diff(t) <= 0))
        raise ParameterError(
            f"got t[{i}] = {float(t[i])!r} >= t[{i + 1}] = {float(t[i + 1])!r}; knot times must be "
            "strictly increasing",
            field="t",
        )
    return t


#: largest normalised tension σh of a segment: the spline equals its polygon to round-off from
#: about 1e16, and past about 1e150 cosh/sinh ratios overflow (a singular system)
MAX_SIGMA_H = 1e100


def _check_tension_value(name: str, value) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    check_finite(name, arr)
    if np.any(arr <= 0):
        raise ParameterError(f"got {value!r}; every tension must be > 0", field=name)
    return arr


class TensionSpline:
    """Interpolating spline under tension with per-segment, per-coordinate tension σ_{j,i}.

    The spline is C² (position, velocity and acceleration are continuous). Its **jerk jumps at the
    interior knots**: the chapter's claim of a "smooth jerk" does not hold for its eqs. 16–17 —
    :meth:`jerk_jumps` reports the jumps as a diagnostic.  σ → 0 gives the cubic spline, σ → ∞ the
    polygon through the data (at rate O(1/σ)).

    Args:
        t: knot times [s], shape (n,), strictly increasing, n >= 2.
        y: knot values, shape (n,) or (n, d) (units of the data, e.g. [m]).
        sigma: tension [1/s], > 0: a scalar, one per segment (n-1,) or one per segment and
            coordinate (n-1, d).
        bc: ``"natural"`` (zero second derivative at both ends) or ``"clamped"`` (given end
            velocities).
        v0: clamped start velocity [units/s], scalar or (d,); default 0.
        vn: clamped end velocity [units/s], scalar or (d,); default 0.

    Raises:
        ParameterError: bad shapes, unsorted or non-finite knots, σ <= 0, unknown ``bc``.

    Example:
        >>> s = TensionSpline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0], sigma=2.0, bc="clamped")
        >>> float(s(1.0))
        1.0
    """

    def __init__(
        self,
        t: Sequence[float] | np.ndarray,
        y: Sequence[float] | np.ndarray,
        sigma: float | Sequence[float] | np.ndarray,
        bc: Literal["natural", "clamped"] = "natural",
        v0: float | Sequence[float] | np.ndarray | None = None,
        vn: float | Sequence[float] | np.ndarray | None = None,
    ) -> None:
        t = _check_times(t)
        n = t.size
        try:
            y = np.asarray(y, dtype=float)
        except (TypeError, ValueError) as exc:
            raise ParameterError(f"got {y!r}; must be an array of numbers", field="y") from exc
        if y.ndim not in (1, 2) or y.shape[0] != n:
            raise ParameterError(f"got shape {y.shape}; must be ({n},) or ({n}, d) to match t", field="y")
        check_finite("y", y)
        self._scalar = y.ndim == 1
        y2 = y.reshape(n, -1)
        dim = y2.shape[1]
        if bc not in ("natural", "clamped"):
            raise ParameterError(f"got {bc!r}; must be 'natural' or 'clamped'", field="bc")
        sig = _check_tension_value("sigma", sigma)
        if sig.ndim == 1 and sig.shape[0] == n - 1:
            sig = sig[:, None]
        if not (sig.ndim == 0 or (sig.ndim == 2 and sig.shape in ((n - 1, 1), (n - 1, dim)))):
            raise ParameterError(
                f"got shape {np.shape(sigma)}; must be a scalar, ({n - 1},) or ({n - 1}, {dim})",
                field="sigma",
            )
        sig = np.broadcast_to(sig, (n - 1, dim)).astype(float)
        ends = []
        for name, v in (("v0", v0), ("vn", vn)):
            if v is not None and bc != "clamped":
                raise ParameterError(f"got {v!r}; must be None unless bc='clamped'", field=name)
            arr = np.zeros(dim) if v is None else np.asarray(v, dtype=float)
            check_finite(name, arr)
            if arr.ndim > 1 or arr.size not in (1, dim):
                raise ParameterError(f"got shape {arr.shape}; must be a scalar or ({dim},)", field=name)
            ends.append(np.broadcast_to(arr.reshape(-1), (dim,)).astype(float))

        self.t: np.ndarray = t
        self.y: np.ndarray = y
        self.bc = bc
        self.sigma: np.ndarray = sig  # (n-1, d)
        self._y2 = y2
        self._h = np.diff(t)
        self._x = sig * self._h[:, None]  # σh per segment and coordinate
        if not np.all(self._x <= MAX_SIGMA_H):
            raise ParameterError(
                f"got σh up to {float(np.max(self._x)):.3g}; must be at most {MAX_SIGMA_H:g} (the spline is "
                "its polygon to round-off long before; beyond, its equations overflow)",
                field="sigma",
            )
        self.v0, self.vn = ends
        self.z: np.ndarray = self._solve_second_derivatives().reshape(y.shape)
        self._z2 = self.z.reshape(n, dim)

    # ------------------------------------------------------------------ construction
    def _solve_second_derivatives(self) -> np.ndarray:
        n, dim = self._y2.shape
        h = self._h[:, None]
        d, e = tension_coefficients(self.sigma, h)  # (n-1, d)
        delta = np.diff(self._y2, axis=0) / h  # (n-1, d)
        z = np.zeros((n, dim))
        clamped = self.bc == "clamped"
        # one banded solve per distinct tension column (shared by coordinates with equal σ)
        groups: dict[bytes, list[int]] = {}
        for j in range(dim):
            groups.setdefault(self.sigma[:, j].tobytes(), []).append(j)
        for cols in groups.values():
            j = cols[0]
            ab = np.zeros((3, n))
            rhs = np.zeros((n, len(cols)))
            # interior rows k = 1..n-2: e_{k-1} z_{k-1} + (d_{k-1} + d_k) z_k + e_k z_{k+1}
            ab[1, 1:-1] = d[:-1, j] + d[1:, j]
            ab[0, 2:] = e[1:, j]  # super-diagonal: row k, column k+1
            ab[2, :-2] = e[:-1, j]  # sub-diagonal: row k, column k-1
            rhs[1:-1] = delta[1:, cols] - delta[:-1, cols]
            if clamped:
                ab[1, 0], ab[0, 1] = d[0, j], e[0, j]
                rhs[0] = delta[0, cols] - self.v0[cols]
                ab[1, -1], ab[2, -2] = d[-1, j], e[-1, j]
                rhs[-1] = self.vn[cols] - delta[-1, cols]
            else:
                ab[1, 0] = ab[1, -1] = 1.0
            z[:, cols] = solve_banded((1, 1), ab, rhs, check_finite=False)
        return z

    # ------------------------------------------------------------------ evaluation
    @property
    def dim(self) -> int:
        """Number of coordinates d (1 for scalar data)."""
        return self._y2.shape[1]

    def __call__(self, t: float | np.ndarray, nu: int = 0) -> np.ndarray:
        """Evaluate the spline or one of its derivatives.

        Args:
            t: time(s) [s] inside ``[t_0, t_n]`` (a tolerance of 1e-9 of the span is clipped).
            nu: derivative order: 0 position, 1 velocity, 2 acceleration, 3 jerk.

        Returns:
            Array of shape ``np.shape(t) + y.shape[1:]``.

        Raises:
            ParameterError: ``nu`` not in 0..3, ``t`` non-finite or outside the knot range.
        """
        tq = np.asarray(t, dtype=float)
        check_finite("t", tq)
        span = self.t[-1] - self.t[0]
        tol = 1e-9 * span
        if np.any(tq < self.t[0] - tol) or np.any(tq > self.t[-1] + tol):
            raise ParameterError(
                f"got values in [{float(tq.min())!r}, {float(tq.max())!r}]; must lie in the knot "
                f"range [{float(self.t[0])!r}, {float(self.t[-1])!r}] (no extrapolation)",
                field="t",
            )
        flat = np.clip(tq.reshape(-1), self.t[0], self.t[-1])
        seg = np.clip(np.searchsorted(self.t, flat, side="right") - 1, 0, self.t.size - 2)
        out = self._eval(seg, flat, nu)
        return out.reshape(tq.shape + self.y.shape[1:])

    def evaluate_piece(self, i: int, t: float | np.ndarray, nu: int = 0) -> np.ndarray:
        """Evaluate the formula of segment ``i`` at ``t`` (one-sided values at its end knots).

        Args:
            i: segment index, 0 <= i <= n-2.
            t: time(s) [s] inside ``[t_i, t_{i+1}]``.
            nu: derivative order 0..3.

        Returns:
            Array of shape ``np.shape(t) + y.shape[1:]``.
        """
        if not 0 <= int(i) <= self.t.size - 2 or int(i) != i:
            raise ParameterError(f"got {i!r}; must be an integer in 0..{self.t.size - 2}", field="i")
        tq = np.asarray(t, dtype=float)
        flat = np.clip(tq.reshape(-1), self.t[i], self.t[i + 1])
        out = self._eval(np.full(flat.size, int(i)), flat, nu)
        return out.reshape(tq.shape + self.y.shape[1:])

    def _eval(self, seg: np.ndarray, tq: np.ndarray, nu: int) -> np.ndarray:
        if nu not in (0, 1, 2, 3) or isinstance(nu, bool):
            raise ParameterError(f"got {nu!r}; derivative order must be 0, 1, 2 or 3", field="nu")
        h = self._h[seg][:, None]  # (m, 1)
        x = self._x[seg]  # (m, d)
        ua = np.clip((tq - self.t[seg]) / h[:, 0], 0.0, 1.0)[:, None]  # (t - t_i)/h
        ub = np.clip((self.t[seg + 1] - tq) / h[:, 0], 0.0, 1.0)[:, None]  # (t_{i+1} - t)/h
        ua, ub = np.broadcast_to(ua, x.shape), np.broadcast_to(ub, x.shape)
        y0, y1 = self._y2[seg], self._y2[seg + 1]
        z0, z1 = self._z2[seg], self._z2[seg + 1]
        if nu == 0:
            return y0 * ub + y1 * ua + h * h * (z0 * _g0(ub, x) + z1 * _g0(ua, x))
        if nu == 1:
            return (y1 - y0) / h + h * (z1 * _g1(ua, x) - z0 * _g1(ub, x))
        if nu == 2:
            return z0 * _sinh_ratio(ub, x) + z1 * _sinh_ratio(ua, x)
        return (z1 * _xcosh_ratio(ua, x) - z0 * _xcosh_ratio(ub, x)) / h

    # ------------------------------------------------------------------ diagnostics
    def jerk_jumps(self) -> np.ndarray:
        """Jerk discontinuities ``S'''(t_k+) - S'''(t_k-)`` at the interior knots [units/s³].

        Returns:
            Array of shape (n-2,) or (n-2, d). Generally non-zero: the spline is C², not C³.
        """
        n = self.t.size
        jumps = np.zeros((max(n - 2, 0), self.dim))
        for k in range(1, n - 1):
            right = self.evaluate_piece(k, self.t[k], nu=3).reshape(-1)
            left = self.evaluate_piece(k - 1, self.t[k], nu=3).reshape(-1)
            jumps[k - 1] = right - left
        return jumps[:, 0] if self._scalar else jumps

    def __repr__(self) -> str:
        return (
            f"TensionSpline(n={self.t.size}, dim={self.dim}, bc={self.bc!r}, "
            f"sigma*h in [{self._x.min():.3g}, {self._x.max():.3g}])"
        )


def rest_to_rest(
    t: Sequence[float] | np.ndarray,
    y: Sequence[float] | np.ndarray,
    sigma: Sequence[float] | np.ndarray,
    free: tuple[int, int],
) -> TensionSpline:
    """A scalar clamped tension spline at rest at both ends: zero velocity *and* acceleration.

    A clamped spline takes zero end velocities; its end second derivatives ``z_0``, ``z_n`` are
    what the C¹ system gives. They are linear in the knot values (the system is linear in ``y``),
    so freeing the values of two interior knots ``free = (i, j)`` and solving the 2×2 system
    ``z_0(y) = z_n(y) = 0`` by superposition makes the spline start and end at rest
    (docs/derivations.md, *Swing clearance*). Near an end the spline then rises like the cube of
    the time from it.

    Args:
        t: knot times [s], strictly increasing, at least four.
        y: knot values, shape (n,); the entries at ``free`` are ignored (replaced).
        sigma: per-segment tensions [1/s], shape (n-1,), > 0.
        free: indices of the two interior knots whose values are solved for (e.g. the second and
            the second-to-last).

    Returns:
        The :class:`TensionSpline` (``bc="clamped"``, ``v0 = vn = 0``) with the solved values in
        its ``y``.

    Raises:
        ParameterError: bad knots or tensions, ``free`` not two distinct interior indices, or the
            end accelerations do not depend on the freed values independently.
    """
    t = _check_times(t)
    n = t.size
    y0 = np.array(y, dtype=float)
    if y0.shape != (n,):
        raise ParameterError(f"got shape {y0.shape}; must be ({n},) to match t", field="y")
    i, j = (int(k) for k in free)
    if not (0 < i < n - 1 and 0 < j < n - 1 and i != j):
        raise ParameterError(
            f"got {free!r}; must be two distinct interior knot indices in 1..{n - 2}", field="free"
        )
    y0[[i, j]] = 0.0
    check_finite("y", y0)

    def ends(values: np.ndarray) -> np.ndarray:
        z = TensionSpline(t, values, sigma, bc="clamped").z
        return np.array([z[0], z[-1]])

    base = ends(y0)
    unit = np.zeros((n, 2))
    unit[i, 0] = unit[j, 1] = 1.0
    # the second derivatives are linear in y: the response to each freed value, without the rest
    A = np.column_stack([ends(unit[:, 0]), ends(unit[:, 1])])
    if abs(np.linalg.det(A)) <= 1e-12 * max(1.0, float(np.abs(A).max()) ** 2):
        raise ParameterError(
            f"got {free!r}; the end accelerations do not depend on these knots independently", field="free"
        )
    y0[[i, j]] = np.linalg.solve(A, -base)
    return TensionSpline(t, y0, sigma, bc="clamped")
