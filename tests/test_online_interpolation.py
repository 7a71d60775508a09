"""The online walker's C² quintic Hermite between knots (qpgait.online.interpolation)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from qpgait.online.interpolation import evaluate, quintic_segment

coefficients = st.lists(st.floats(-5.0, 5.0, allow_nan=False), min_size=5, max_size=5)


@settings(max_examples=50, deadline=None)
@given(c=coefficients, h=st.floats(0.005, 0.1), s=st.floats(0.0, 1.0))
def test_a_quartic_is_reproduced_exactly(c, h, s):
    """Knots sampled from a quartic: the interpolation is that quartic, value and velocity."""
    p = np.polynomial.Polynomial(c)
    knots = [np.array([p(k * h)]) for k in range(-2, 4)]
    q, qd = evaluate(quintic_segment(knots), s, h)
    scale = 1.0 + np.abs(c).sum()
    assert abs(q[0] - p(s * h)) < 1e-9 * scale
    assert abs(qd[0] - p.deriv()(s * h)) < 1e-7 * scale / h


def test_position_velocity_and_acceleration_continuous_across_knots():
    """Consecutive intervals of arbitrary knots meet with the same q, q̇ and q̈ (C²), and each
    passes through its knots."""
    rng = np.random.default_rng(0)
    h = 0.045
    Q = list(rng.normal(size=(12, 3)))
    for j in range(2, 8):
        a = quintic_segment(Q[j - 2 : j + 4])
        b = quintic_segment(Q[j - 1 : j + 5])
        # value, first and second derivative at s = 1 of a and at s = 0 of b
        qa, va = evaluate(a, 1.0, h)
        qb, vb = evaluate(b, 0.0, h)
        assert np.allclose(qa, Q[j + 1]) and np.allclose(qb, Q[j + 1])
        assert np.allclose(evaluate(a, 0.0, h)[0], Q[j])
        assert np.allclose(va, vb)
        acc_a = 2 * a[2] + 6 * a[3] + 12 * a[4] + 20 * a[5]  # h² q̈ at s = 1
        acc_b = 2 * b[2]
        assert np.allclose(acc_a, acc_b)


def test_error_shrinks_as_h_to_the_fifth():
    """On a smooth motion the interpolation error falls like h⁵ (the quartic is exact)."""
    f = np.sin
    errs = []
    for h in (0.08, 0.04):
        knots = [np.array([f(k * h)]) for k in range(-2, 4)]
        seg = quintic_segment(knots)
        s = np.linspace(0.0, 1.0, 41)
        err = max(abs(evaluate(seg, x, h)[0][0] - f(x * h)) for x in s)
        errs.append(err)
    assert errs[1] < errs[0] / 20  # 2⁵ = 32 in theory


def test_matrix_form_matches_the_formulas():
    """The one-product form of the coefficients equals the term-by-term formulas."""
    from qpgait.online.interpolation import _coefficients

    rng = np.random.default_rng(3)
    Q = list(rng.normal(size=(6, 7)))
    assert np.allclose(quintic_segment(Q), _coefficients(Q), rtol=0, atol=1e-12)


def test_the_walkers_knot_interpolator_reproduces_a_quartic_and_clamps():
    """KnotInterpolator (the walker's output between knots): a quartic through knots h apart is
    reproduced between them, and q, q̇ are clamped to the limits and speed bounds."""
    from qpgait.online.interpolation import KnotInterpolator

    h = 0.045
    f = lambda t: np.array([0.3 + t - 2 * t**2 + 5 * t**4, -t])  # noqa: E731
    df = lambda t: np.array([1 - 4 * t + 20 * t**3, -1.0])  # noqa: E731
    wide = np.array([10.0, 10.0])
    interp = KnotInterpolator(h, -wide, wide, None, keep=8)
    for k in range(-2, 6):
        interp.add(k * h, f(k * h))
    t = 2.4 * h
    q, qd = interp.at(t, 2)
    np.testing.assert_allclose(q, f(t), atol=1e-12)
    np.testing.assert_allclose(qd, df(t), atol=1e-9)
    tight = KnotInterpolator(h, np.array([0.0, -0.05]), np.array([0.31, 0.0]), np.array([0.5, 0.5]))
    for k in range(-2, 6):
        tight.add(k * h, f(k * h))
    q, qd = tight.at(t, 2)
    assert q[0] <= 0.31 and q[1] >= -0.05 and np.all(np.abs(qd) <= 0.5)
