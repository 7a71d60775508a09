"""Footstep and timing model, ZMP reference, parameter validation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from qpgait.errors import ParameterError
from qpgait.gait import Foothold, GaitParameters, plan_footsteps, zmp_reference
from qpgait.gait.footsteps import mean_heading


def _lateral(stance: Foothold, other: Foothold, heading: float) -> float:
    """y of ``other`` relative to ``stance`` in the frame of ``heading``."""
    dx, dy = other.x - stance.x, other.y - stance.y
    return -math.sin(heading) * dx + math.cos(heading) * dy


def test_chapter_walk_footholds():
    plan = plan_footsteps(GaitParameters())
    steps = plan.steps
    assert len(steps) == 9
    assert [s.swing for s in steps] == ["right", "left"] * 4 + ["right"]
    assert all(s.stance != s.swing for s in steps)
    landing = [s.swing_to.x for s in steps]
    np.testing.assert_allclose(landing, [-0.05 * k for k in range(1, 9)] + [-0.40], atol=1e-12)
    travel = [s.swing_to.x - s.swing_from.x for s in steps]
    np.testing.assert_allclose(travel, [-0.05] + [-0.10] * 7 + [-0.05], atol=1e-12)
    for s in steps:
        assert s.swing_to.y == pytest.approx(0.04 if s.swing == "left" else -0.04)
        assert s.swing_from.side == s.swing_to.side == s.swing
        assert s.stance_foot.side == s.stance
    assert plan.final_left.x == pytest.approx(-0.4) and plan.final_right.x == pytest.approx(-0.4)
    assert plan.final_left.y == pytest.approx(0.04) and plan.final_right.y == pytest.approx(-0.04)
    np.testing.assert_allclose(plan.final_midpoint, [-0.4, 0.0], atol=1e-12)


def test_stance_foot_is_the_previous_landing():
    plan = plan_footsteps(GaitParameters(steps=5, first_swing="left"))
    assert plan.steps[0].swing == "left" and plan.steps[0].stance_foot == plan.right0
    for prev, cur in zip(plan.steps, plan.steps[1:], strict=False):
        assert cur.stance_foot == prev.swing_to
        assert cur.swing == prev.stance


def test_timing():
    p = GaitParameters()
    plan = plan_footsteps(p)
    assert p.step_period == pytest.approx(0.54)
    assert p.knot_spacing == pytest.approx(0.02)
    assert plan.t_first_step == 1.0
    assert plan.duration == pytest.approx(1.0 + 9 * 0.54 + 1.0)
    for k, s in enumerate(plan.steps):
        assert s.index == k
        assert s.t_start == pytest.approx(1.0 + k * 0.54)
        assert s.t_end == pytest.approx(s.t_start + 0.54)
        assert s.t_liftoff == pytest.approx(s.t_start + 0.06)
        assert s.t_touchdown == pytest.approx(s.t_liftoff + 0.42)
    for a, b in zip(plan.steps, plan.steps[1:], strict=False):
        assert b.t_start == pytest.approx(a.t_end)


def test_single_step_is_a_step_in_place():
    plan = plan_footsteps(GaitParameters(steps=1))
    s = plan.steps[0]
    assert s.swing_to.x == pytest.approx(0.0) and s.swing_to.y == pytest.approx(-0.04)


@pytest.mark.parametrize("psi", [0.1, -0.15])
@pytest.mark.parametrize("L", [-0.05, 0.05, 0.0])
def test_turning_walk(psi, L):
    n = 9
    plan = plan_footsteps(GaitParameters(yaw_per_step=psi, step_length=L, steps=n))
    final = mean_heading(plan.final_left.yaw, plan.final_right.yaw)
    assert final == pytest.approx((n - 1) * psi, abs=1e-12)  # ≈ steps × yaw (first/last halves)
    assert abs(final - n * psi) <= abs(psi) + 1e-12
    feet = {"left": plan.left0, "right": plan.right0}
    for s in plan.steps:
        feet[s.swing] = s.swing_to
        heading = mean_heading(feet["left"].yaw, feet["right"].yaw)
        # the left foot stays on the left of the right foot: feet never cross
        lat = _lateral(feet["right"], feet["left"], heading)
        assert lat > 0.9 * 0.08 * math.cos(psi / 2) - 1e-12
    if L:
        # the midline advances by L per regular step along the turn
        dist = np.linalg.norm(plan.final_midpoint - plan.initial_midpoint)
        chord = abs(L) * abs(math.sin((n - 1) * psi / 2) / math.sin(psi / 2))
        assert dist == pytest.approx(chord, rel=1e-9)


def test_custom_initial_feet():
    left0 = Foothold("left", 1.0, 2.1, 0.5)
    right0 = Foothold("right", 1.0 + 0.08 * math.sin(0.5), 2.1 - 0.08 * math.cos(0.5), 0.5)
    plan = plan_footsteps(GaitParameters(steps=3, step_length=0.1), left0, right0)
    assert plan.left0 == left0 and plan.right0 == right0
    s = plan.steps[0]
    x_rel, y_rel, yaw_rel = s.swing_to.in_frame_of(s.stance_foot)
    assert x_rel == pytest.approx(0.1) and y_rel == pytest.approx(-0.08)
    assert yaw_rel == pytest.approx(0.0)


def test_foothold_overrides_are_honoured():
    fh = (
        Foothold("right", 0.06, -0.05, 0.05),
        Foothold("left", 0.13, 0.045, 0.0),
        Foothold("right", 0.13, -0.04, -0.02),
    )
    plan = plan_footsteps(GaitParameters(steps=3, footholds=fh))
    assert [s.swing_to for s in plan.steps] == list(fh)
    assert plan.final_left == fh[1] and plan.final_right == fh[2]


def test_foothold_transform():
    f = Foothold("left", 0.3, -0.2, math.pi / 2)
    T = f.T
    np.testing.assert_allclose(T[:3, 3], [0.3, -0.2, 0.0])
    np.testing.assert_allclose(T[:3, :3] @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(T[3], [0, 0, 0, 1])
    g = Foothold("right", 0.3, -0.3, math.pi / 2 + 0.1)
    x, y, yaw = g.in_frame_of(f)
    assert (x, y, yaw) == pytest.approx((-0.1, 0.0, 0.1))
    with pytest.raises(AttributeError):
        f.x = 1.0


# --------------------------------------------------------------------------- ZMP reference
def test_zmp_reference_shape():
    plan = plan_footsteps(GaitParameters())
    t, p = zmp_reference(plan, 0.005)
    assert p.shape == (t.size, 2)
    np.testing.assert_allclose(np.diff(t), 0.005)
    assert t[0] == 0.0 and t[-1] == pytest.approx(plan.duration)


def test_zmp_reference_values():
    plan = plan_footsteps(GaitParameters())
    dt = 0.001
    t, p = zmp_reference(plan, dt)

    def at(time):
        return p[int(round(time / dt))]

    np.testing.assert_allclose(at(0.0), plan.initial_midpoint, atol=1e-12)
    np.testing.assert_allclose(at(0.99), plan.initial_midpoint, atol=1e-12)
    for s in plan.steps:
        foot = [s.stance_foot.x, s.stance_foot.y]
        for tau in np.linspace(s.t_liftoff, s.t_touchdown, 7):
            np.testing.assert_allclose(at(tau), foot, atol=1e-9)
    # linear across a double support, from the previous stance foot to the next one
    a, b = plan.steps[3], plan.steps[4]
    mid = 0.5 * (a.t_touchdown + b.t_liftoff)
    expect = 0.5 * (np.array([a.stance_foot.x, a.stance_foot.y]) + [b.stance_foot.x, b.stance_foot.y])
    np.testing.assert_allclose(at(mid), expect, atol=1e-9)
    # first DS from the midpoint to the first stance foot
    s0 = plan.steps[0]
    np.testing.assert_allclose(
        at(0.5 * (s0.t_start + s0.t_liftoff)),
        0.5 * (plan.initial_midpoint + [0.0, 0.04]),
        atol=1e-9,
    )
    # last DS to the final midpoint, then held
    np.testing.assert_allclose(at(plan.steps[-1].t_end), plan.final_midpoint, atol=1e-9)
    np.testing.assert_allclose(p[-1], [-0.4, 0.0], atol=1e-12)


def test_zmp_reference_bad_dt():
    plan = plan_footsteps(GaitParameters(steps=2))
    with pytest.raises(ParameterError, match="dt"):
        zmp_reference(plan, 0.0)


# --------------------------------------------------------------------------- validation
@pytest.mark.parametrize(
    "field, value",
    [
        ("steps", 0),
        ("steps", 2.5),
        ("step_length", np.nan),
        ("step_width", 0.0),
        ("step_width", -0.08),
        ("lift", 0.0),
        ("lift", -0.01),
        ("single_support", 0.0),
        ("single_support", np.inf),
        ("double_support", -0.1),
        ("knots_per_step", 0),
        ("knots_per_step", 2),
        ("hold_knots", 14),
        ("hold_knots", -1),
        ("yaw_per_step", 2.0),
        ("yaw_per_step", np.nan),
        ("first_swing", "middle"),
        ("start_standing", -1.0),
        ("end_standing", np.nan),
        ("footholds", (Foothold("right", 0, 0),)),
    ],
)
def test_bad_parameters_name_the_field(field, value):
    with pytest.raises(ParameterError) as info:
        GaitParameters(**{field: value})
    assert info.value.field == field
    if field != "footholds":  # the footholds message gives the count instead
        assert repr(value) in str(info.value)
    assert "must" in str(info.value)


def test_hold_knots_limit_is_inclusive():
    GaitParameters(knots_per_step=7, hold_knots=3)
    with pytest.raises(ParameterError, match="hold_knots"):
        GaitParameters(knots_per_step=6, hold_knots=3)


def test_foothold_override_side_must_alternate():
    fh = (Foothold("right", -0.05, -0.04), Foothold("right", -0.1, -0.04))
    with pytest.raises(ParameterError) as info:
        GaitParameters(steps=2, footholds=fh)
    assert info.value.field == "footholds[1]"


def test_foothold_override_must_not_cross():
    fh = (Foothold("right", -0.05, 0.06),)  # right foot placed left of the left foot
    with pytest.raises(ParameterError) as info:
        plan_footsteps(GaitParameters(steps=1, footholds=fh))
    assert info.value.field == "footholds[0]"
    assert "left of the right foot" in str(info.value)


def test_bad_initial_feet():
    with pytest.raises(ParameterError) as info:
        plan_footsteps(GaitParameters(), left0=Foothold("right", 0, 0.04))
    assert info.value.field == "left0"
    with pytest.raises(ParameterError) as info:
        plan_footsteps(GaitParameters(), left0=Foothold("left", 0, -0.1))
    assert info.value.field == "left0"
    with pytest.raises(ParameterError) as info:
        Foothold("up", 0, 0)
    assert info.value.field == "side"
    with pytest.raises(ParameterError) as info:
        Foothold("left", np.nan, 0)
    assert info.value.field == "x"


def test_foothold_inverse_transform():
    from qpgait.gait import Foothold

    for x, y, yaw in ((0.3, -0.2, 0.7), (-1.0, 2.0, -3.0), (0.0, 0.0, 0.0)):
        f = Foothold("left", x, y, yaw)
        assert np.allclose(f.T_inverse @ f.T, np.eye(4), atol=1e-14)


@pytest.mark.parametrize("psi", [0.0, 0.1, -0.3])
def test_the_step_by_step_placement_rule_is_the_closed_form_one(psi):
    """advance_midline (the online walker's rule, one step at a time) walked k steps lands where
    plan_footsteps' closed-form chords do; step_times / make_step give plan_footsteps' timing."""
    from qpgait.gait.footsteps import _midline, advance_midline, make_step, midline_of, step_times

    params = GaitParameters(steps=6, yaw_per_step=psi)
    plan = plan_footsteps(params)
    mid, theta = midline_of(plan.left0, plan.right0)
    mid0, theta0 = mid.copy(), theta
    for k in range(1, 6):
        mid, theta = advance_midline(mid, theta, params.step_length, 0.0, psi)
        closed, heading = _midline(mid0, theta0, params.step_length, psi, k)
        np.testing.assert_allclose(mid, closed, atol=1e-12)
        assert theta == pytest.approx(heading, abs=1e-12)
    feet = {"left": plan.left0, "right": plan.right0}
    for step in plan.steps:
        assert step == make_step(params, step.index, step.swing, feet, step.swing_to)
        assert step_times(params, step.index, 2.5)[0] == pytest.approx(step.t_start + 2.5, abs=1e-12)
        feet[step.swing] = step.swing_to
