"""Swing clearance: the sole leaves and approaches the floor steeply (``swing_timing: clearance``).

Properties over step lengths, lifts, tensions and single supports: the height is C² with zero
velocity and acceleration at lift-off and touch-down, keeps the clearance between its phases,
stays between the floor and the apex, and the swing stays a relative input; the near-floor time
(``summary.json``'s ``swing_near_floor``) is where the height crosses the threshold.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from qpgait.errors import InputError, ParameterError
from qpgait.gait import GaitParameters, PreviewController, build_gait_plan, plan_footsteps
from qpgait.gait.footsteps import Foothold
from qpgait.gait.plan import (
    CLEARANCE_PHASE,
    NEAR_FLOOR_HEIGHT,
    SwingPlan,
    clearance_profile,
    default_clearance,
)
from qpgait.gait.spline import normalised_tension, rest_to_rest
from qpgait.scenario import parse_scenario

PREVIEW = PreviewController(0.005, 0.25)


def _steps(step_length: float, lift: float, single_support: float, yaw: float = 0.0):
    params = GaitParameters(
        steps=3, step_length=step_length, lift=lift, single_support=single_support, yaw_per_step=yaw
    )
    return plan_footsteps(params).steps


swings = st.fixed_dictionaries(
    {
        "step_length": st.floats(-0.3, 0.3).filter(lambda v: abs(v) > 1e-3),
        "lift": st.floats(0.005, 0.15),
        "single_support": st.floats(0.2, 1.5),
        "tension": st.floats(0.05, 20.0),
        "clearance_fraction": st.floats(0.05, 0.6),
        "phase": st.floats(0.02, 0.2),
        "yaw": st.floats(-0.4, 0.4),
    }
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(swings)
def test_clearance_swing_properties(p):
    """C² at rest at both ends, the clearance kept, 0 <= z <= lift, monotone halves, the path in
    the stance frame (relative input) ending on the footholds."""
    lift = p["lift"]
    clearance = p["clearance_fraction"] * lift
    for step in _steps(p["step_length"], lift, p["single_support"], p["yaw"]):
        sp = SwingPlan(step, lift, p["tension"], "clearance", clearance, p["phase"])
        t0, t1 = step.t_liftoff, step.t_touchdown
        T = t1 - t0
        h = sp.height
        # rest at both ends: value 0, velocity and acceleration 0 (analytic derivatives)
        for t_end in (t0, t1):
            assert abs(float(h(t_end))) <= 1e-12 * lift
            assert abs(float(h(t_end, nu=1))) <= 1e-9 * lift / T
            assert abs(float(h(t_end, nu=2))) <= 1e-7 * lift / T**2
        # C²: one-sided values, velocities and accelerations agree at every interior knot
        for k in range(1, h.t.size - 1):
            for nu, scale in ((0, lift), (1, lift / T), (2, lift / T**2)):
                left = float(h.evaluate_piece(k - 1, h.t[k], nu=nu))
                right = float(h.evaluate_piece(k, h.t[k], nu=nu))
                assert abs(left - right) <= 1e-7 * max(scale, abs(left))
        t = np.linspace(t0, t1, 2001)
        z = sp.relative(t)[:, 2]
        mid = t <= 0.5 * (t0 + t1)
        tol = 1e-9 * lift
        assert z.min() >= 0.0 and z.max() <= lift + tol
        assert np.all(np.diff(z[mid]) >= -tol) and np.all(np.diff(z[~mid]) <= tol)
        band = (t >= t0 + p["phase"] * T) & (t <= t1 - p["phase"] * T)
        assert z[band].min() >= clearance - tol
        # relative input: ends on the footholds in the stance frame; world = stance ∘ relative
        np.testing.assert_allclose(sp.relative(t0), sp.hold_state(end=False), atol=1e-12)
        np.testing.assert_allclose(sp.relative(t1), sp.hold_state(end=True), atol=1e-12)
        rel = sp.relative(t[::100])
        world = step.stance_foot.position + rel[:, :3] @ step.stance_foot.R.T
        np.testing.assert_allclose(sp.world(t[::100]), world, atol=1e-12)
        # horizontal motion at rest too (smooth timing of x, y, yaw): one-sided differences
        d = 1e-6 * T
        for t_end, sign in ((t0, 1.0), (t1, -1.0)):
            r = sp.relative(np.array([t_end, t_end + sign * d, t_end + sign * 2 * d]))
            acc = (r[2] - 2 * r[1] + r[0]) / d**2
            assert np.abs(acc[[0, 1, 3]]).max() <= 1e-3 * (abs(p["step_length"]) + 1.0) / T**2


@settings(max_examples=40, deadline=None)
@given(
    st.floats(0.005, 0.15), st.floats(0.2, 1.5), st.floats(0.1, 0.9), st.floats(0.1, 0.9)
)
def test_near_floor_is_the_crossing(lift, single_support, fraction, clearance_fraction):
    """near_floor(height) ends where the sole first / last reaches ``height``; below the
    clearance it is within the clearance phase."""
    step = _steps(0.1, lift, single_support)[1]
    sp = SwingPlan(step, lift, 2.0, "clearance", clearance_fraction * lift)
    height = fraction * lift
    up, down = sp.near_floor(height)
    t0, t1 = step.t_liftoff, step.t_touchdown
    assert 0 < up < 0.5 * (t1 - t0) and 0 < down < 0.5 * (t1 - t0)
    eps = 1e-6 * (t1 - t0)
    assert sp.relative(t0 + up - eps)[2] < height < sp.relative(t0 + up + eps)[2]
    assert sp.relative(t1 - down + eps)[2] < height < sp.relative(t1 - down - eps)[2]
    if height <= clearance_fraction * lift:
        assert up <= CLEARANCE_PHASE * (t1 - t0) + 1e-9
        assert down <= CLEARANCE_PHASE * (t1 - t0) + 1e-9
    assert sp.near_floor(2 * lift) == (t1 - t0, t1 - t0)  # never that high: the whole swing


@pytest.mark.parametrize(
    "lift, single_support", [(0.02, 0.42), (0.057, 0.8), (0.046, 0.8), (0.0246, 0.556), (0.0443, 0.746)]
)
def test_default_swing_leaves_the_floor_within_8_percent(lift, single_support):
    """The shipped walks' lifts and single supports (paper24, Talos, G1, iCub, Alexander): each sole
    is within 5 mm of the floor for at most 8 % of the single support at each end (smooth timing:
    19-26 %)."""
    fp = plan_footsteps(GaitParameters(steps=4, step_length=0.1, lift=lift, single_support=single_support))
    clear = build_gait_plan(fp, PREVIEW).near_floor_summary()
    smooth = build_gait_plan(fp, PREVIEW, swing_timing="smooth").near_floor_summary()
    assert clear["height_m"] == NEAR_FLOOR_HEIGHT
    for key in ("after_liftoff_fraction_max", "before_touchdown_fraction_max"):
        assert clear[key] <= 0.08 + 1e-9
        assert smooth[key] >= 0.18
    assert len(clear["after_liftoff_s"]) == len(clear["before_touchdown_s"]) == 4
    plan = build_gait_plan(fp, PREVIEW)
    assert plan.p_world_swing[:, 2].min() >= 0.0 and plan.p_world_swing[:, 2].max() <= lift + 1e-12


def test_relative_input_independent_of_the_stance_pose():
    """The same step from a moved and turned start gives the same relative swing (eq. 15)."""
    params = GaitParameters(steps=3, step_length=0.12, lift=0.04, single_support=0.6)
    a = build_gait_plan(plan_footsteps(params), PREVIEW)
    moved = plan_footsteps(
        params, Foothold("left", 1.0 - 0.04 * np.sin(0.7), 2.0 + 0.04 * np.cos(0.7), 0.7),
        Foothold("right", 1.0 + 0.04 * np.sin(0.7), 2.0 - 0.04 * np.cos(0.7), 0.7),
    )
    b = build_gait_plan(moved, PREVIEW)
    for ka, kb in zip(a, b):
        np.testing.assert_allclose(ka.T_stance_swing, kb.T_stance_swing, atol=1e-9)
        np.testing.assert_allclose(kb.T_world_swing, kb.T_world_stance @ kb.T_stance_swing, atol=1e-12)


def test_rest_to_rest_spline():
    """Zero velocity and acceleration at both ends for any data; the other knots interpolated."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        t = np.cumsum(rng.uniform(0.05, 0.5, 7))
        y = rng.normal(size=7)
        s = rest_to_rest(t, y, normalised_tension(t, rng.uniform(0.1, 10)), free=(1, 5))
        np.testing.assert_allclose(s(t[[0, -1]], nu=1), 0.0, atol=1e-9)
        np.testing.assert_allclose(s(t[[0, -1]], nu=2), 0.0, atol=1e-7 * np.abs(s.z).max())
        keep = [0, 2, 3, 4, 6]
        np.testing.assert_allclose(s(t[keep]), y[keep], atol=1e-12)
    with pytest.raises(ParameterError, match="free"):
        rest_to_rest(t, y, normalised_tension(t, 2.0), free=(0, 5))


def test_bad_clearance():
    step = _steps(0.1, 0.04, 0.6)[1]
    with pytest.raises(ParameterError, match="clearance"):
        SwingPlan(step, 0.04, 2.0, "clearance", 0.05)  # above the lift
    with pytest.raises(ParameterError, match="clearance_phase"):
        SwingPlan(step, 0.04, 2.0, "clearance", 0.01, 0.3)
    with pytest.raises(ParameterError, match="lift"):
        clearance_profile(0.0, 1.0, 0.0, 0.01, 0.075, 2.0)
    assert SwingPlan(step, 0.04, 2.0).clearance == NEAR_FLOOR_HEIGHT  # at least 5 mm ...
    assert default_clearance(0.08) == pytest.approx(0.01)  # ... else an eighth of the lift
    assert default_clearance(0.006) == 0.003  # ... and at most half a tiny lift


def test_scenario_clearance_fields():
    def doc(**gait):
        return {"name": "x", "robot": "paper24", "gait": {"lift": 0.02, **gait}}

    sc = parse_scenario(doc(clearance=0.006, clearance_phase=0.06), source="x.yaml")
    assert sc.gait.swing_timing == "clearance" and sc.gait.clearance == 0.006
    with pytest.raises(InputError, match=r"gait\.clearance"):
        parse_scenario(doc(clearance=0.02), source="x.yaml")
    with pytest.raises(InputError, match="clearance_phase"):
        parse_scenario(doc(clearance_phase=0.3), source="x.yaml")
