"""Gait plan: knots, relative swing input, CoM sampling, the chapter's 9-step walk."""

from __future__ import annotations

import math

import numpy as np
import pytest

from qpgait.errors import ParameterError
from qpgait.gait import (
    Foothold,
    GaitParameters,
    GaitPlan,
    Knot,
    PreviewController,
    build_gait_plan,
    plan_footsteps,
)
from qpgait.gait.plan import CHAPTER_PLAN

Z_C = 0.25


@pytest.fixture(scope="module")
def preview() -> PreviewController:
    return PreviewController(0.005, Z_C)


@pytest.fixture(scope="module")
def chapter(preview) -> GaitPlan:
    return build_gait_plan(plan_footsteps(GaitParameters()), preview, **CHAPTER_PLAN)


@pytest.fixture(scope="module")
def turning(preview) -> GaitPlan:
    return build_gait_plan(plan_footsteps(GaitParameters(yaw_per_step=0.1)), preview, **CHAPTER_PLAN)


def _yaw(R: np.ndarray) -> float:
    return math.atan2(R[1, 0], R[0, 0])


# --------------------------------------------------------------------------- chapter walk
def test_chapter_counts(chapter):
    assert len(chapter) == 9 * 27
    assert chapter.n_moving == 9 * 21
    assert chapter.times.shape == (243,)
    assert chapter.p_world_com.shape == (243, 3)
    assert chapter.p_world_swing.shape == (243, 3)
    assert chapter.moving_mask.shape == (243,) and chapter.moving_mask.dtype == bool
    np.testing.assert_array_equal(chapter.steps, np.repeat(np.arange(9), 27))
    for k in range(9):
        in_step = chapter.moving_mask[chapter.steps == k]
        np.testing.assert_array_equal(in_step, [False] * 3 + [True] * 21 + [False] * 3)


def test_knot_times(chapter):
    fp = chapter.footsteps
    np.testing.assert_allclose(np.diff(chapter.times), 0.02, atol=1e-12)
    for s in fp.steps:
        last = [k for k in chapter if k.step == s.index][-1]
        assert last.time == pytest.approx(s.t_end)
        assert last.knot_in_step == 26
    assert chapter[0].time == pytest.approx(fp.t_first_step + 0.02)
    assert [k.index for k in chapter] == list(range(243))


def test_chapter_ends_with_both_feet_at_minus_400mm(chapter):
    fp = chapter.footsteps
    assert fp.final_left.x == pytest.approx(-0.400) and fp.final_right.x == pytest.approx(-0.400)
    last = chapter[-1]
    np.testing.assert_allclose(last.T_world_swing[:3, 3], [-0.4, -0.04, 0.0], atol=1e-12)
    np.testing.assert_allclose(last.T_world_stance[:3, 3], [-0.4, 0.04, 0.0], atol=1e-12)
    np.testing.assert_allclose(chapter.preview_result.zmp_ref[-1], [-0.4, 0.0], atol=1e-12)
    np.testing.assert_allclose(last.p_world_zmp, [-0.4, 0.0], atol=1e-12)
    # one second of standing later the CoM has settled over the final midpoint
    np.testing.assert_allclose(chapter.preview_result.pos[-1], [-0.4, 0.0], atol=1e-4)


def test_swing_height(chapter):
    z = chapter.p_world_swing[:, 2]
    assert np.all(z >= 0.0)
    np.testing.assert_array_equal(z[~chapter.moving_mask], 0.0)
    assert z.max() == pytest.approx(0.02, abs=1e-3)
    # the dense relative spline itself never dips below the stance sole
    for sp in chapter.swing_plans:
        tt = np.linspace(sp.step.t_liftoff, sp.step.t_touchdown, 2001)
        assert sp.spline(tt)[:, 2].min() >= -1e-12
        dense = chapter.swing_trajectory(sp.step.index, tt)
        assert dense[:, 2].min() >= 0.0 and dense[:, 2].max() <= 0.02 + 1e-12


def test_moving_knots_are_close(chapter):
    for k in range(9):
        p = chapter.p_world_swing[chapter.steps == k]
        gaps = np.linalg.norm(np.diff(p, axis=0), axis=1)
        assert gaps.max() <= 0.008
    com_gap = np.linalg.norm(np.diff(chapter.p_world_com, axis=0), axis=1)
    assert com_gap.max() < 0.008


def test_swing_lands_on_the_next_foothold(chapter):
    fp = chapter.footsteps
    for s in fp.steps:
        knots = [k for k in chapter if k.step == s.index]
        np.testing.assert_allclose(knots[0].T_world_swing, s.swing_from.T, atol=1e-12)
        np.testing.assert_allclose(knots[-1].T_world_swing, s.swing_to.T, atol=1e-12)
        touch = [k for k in knots if abs(k.time - s.t_touchdown) < 1e-9][0]
        np.testing.assert_allclose(touch.T_world_swing, s.swing_to.T, atol=1e-12)
        dense = chapter.swing_trajectory(s.index, s.t_touchdown)
        np.testing.assert_allclose(dense, s.swing_to.position, atol=1e-12)


def test_stance_alternates_and_roots_the_knots(chapter):
    fp = chapter.footsteps
    for k in chapter:
        s = fp.steps[k.step]
        assert k.stance == s.stance and k.swing == s.swing and k.stance != k.swing
        np.testing.assert_array_equal(k.T_world_stance, s.stance_foot.T)
        np.testing.assert_allclose(k.T_world_swing, k.T_world_stance @ k.T_stance_swing)
    stances = [s.stance for s in fp.steps]
    assert all(a != b for a, b in zip(stances, stances[1:], strict=False))


def test_relative_input_is_expressed_in_the_stance_frame(turning):
    for k in turning:
        s = turning.footsteps.steps[k.step]
        rel = np.linalg.inv(s.stance_foot.T) @ k.T_world_swing
        np.testing.assert_allclose(rel, k.T_stance_swing, atol=1e-12)


def test_com_targets(chapter, preview):
    com = chapter.p_world_com
    np.testing.assert_array_equal(com[:, 2], Z_C)
    np.testing.assert_allclose(com[:, :2], chapter.preview_result.sample(chapter.times), atol=1e-15)
    # CoM moves from the start midpoint towards the end, x monotone in the mean
    assert com[0, 0] > -0.01 and com[-1, 0] < -0.39
    for k in chapter:
        np.testing.assert_allclose(k.R_world_base, np.eye(3), atol=1e-15)


def test_com_offset_is_added_and_turns_with_the_heading(preview):
    """The chapter-era ``shifted`` mode: the offset is added to every CoM knot."""
    fp = plan_footsteps(GaitParameters(yaw_per_step=0.1))
    base = build_gait_plan(fp, preview, **CHAPTER_PLAN)
    shifted = build_gait_plan(fp, preview, com_offset=(0.01, -0.005), **CHAPTER_PLAN)
    for a, b in zip(base, shifted, strict=True):
        yaw = _yaw(b.R_world_base)
        R = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
        np.testing.assert_allclose(b.p_world_com[:2] - a.p_world_com[:2], R @ [0.01, -0.005])
    assert _yaw(shifted[-1].R_world_base) == pytest.approx(0.8, abs=1e-9)


# --------------------------------------------------------------------------- turning
def test_turning_plan(turning):
    fp = turning.footsteps
    final = _yaw(turning[-1].R_world_base)
    assert final == pytest.approx(0.8, abs=1e-9)  # (steps - 1) × yaw_per_step
    assert abs(final - 9 * 0.1) <= 0.1 + 1e-12  # roughly steps × yaw
    for k in turning:
        R = k.R_world_base
        d = R.T @ (k.T_world_swing[:3, 3] - k.T_world_stance[:3, 3])
        # swing foot stays on its own side of the stance foot in the heading frame
        if k.swing == "left":
            assert d[1] > 0.05
        else:
            assert d[1] < -0.05
    assert fp.final_left.yaw == pytest.approx(0.8)
    # base yaw is continuous (swing yaw interpolated smoothly)
    yaws = np.unwrap([_yaw(k.R_world_base) for k in turning])
    assert np.max(np.abs(np.diff(yaws))) < 0.01


def test_swing_yaw_has_zero_rate_at_the_ends(turning):
    for sp in turning.swing_plans:
        s = sp.step
        assert sp.spline(s.t_liftoff, 1)[3] == pytest.approx(0.0, abs=1e-12)
        assert sp.spline(s.t_touchdown, 1)[3] == pytest.approx(0.0, abs=1e-12)
        np.testing.assert_allclose(sp.spline(s.t_liftoff, 1)[:3], 0.0, atol=1e-12)


def test_foothold_overrides_honoured(preview):
    fh = (
        Foothold("right", -0.04, -0.05, 0.0),
        Foothold("left", -0.11, 0.05, 0.1),
        Foothold("right", -0.11, -0.03, 0.1),
    )
    plan = build_gait_plan(plan_footsteps(GaitParameters(steps=3, footholds=fh)), preview)
    for s, f in zip(plan.footsteps.steps, fh, strict=True):
        last = [k for k in plan if k.step == s.index][-1]
        np.testing.assert_allclose(last.T_world_swing, f.T, atol=1e-12)
    assert len([k for k in plan if k.phase == "step"]) == 3 * 27


# --------------------------------------------------------------------------- balanced plans
@pytest.fixture(scope="module")
def balanced(preview) -> GaitPlan:
    """The default plan: standing knots, smooth swing timing, ZMP reference from the home CoM."""
    fp = plan_footsteps(GaitParameters(yaw_per_step=0.1))
    return build_gait_plan(fp, preview, com_offset=(0.012, -0.004))


def test_standing_knots_start_at_home_and_end_at_rest(balanced):
    fp = balanced.footsteps
    first, last = balanced[0], balanced[-1]
    assert first.time == 0.0 and first.phase == "start" and first.stationary
    assert last.time == pytest.approx(fp.duration) and last.phase == "end" and last.stationary
    np.testing.assert_allclose(np.diff(balanced.times).max(), fp.params.knot_spacing, rtol=1e-9)
    assert np.all(np.diff(balanced.times) > 0)
    # the CoM starts where the home CoM is (midpoint + offset), at rest (to within what the far end
    # of the preview horizon already sees: tens of µm and under 1 mm/s)
    np.testing.assert_allclose(first.p_world_com[:2], fp.initial_midpoint + [0.012, -0.004], atol=1e-4)
    pr = balanced.preview_result
    assert np.abs(pr.sample(0.0, 1)).max() < 1e-3
    assert np.abs(pr.acc[:10]).max() < 0.02  # no burst of jerk at the start (it was ~1 m/s²)
    # and ends close to rest over the final midpoint + the offset turned with the feet
    yaw = math.atan2(last.R_world_base[1, 0], last.R_world_base[0, 0])
    R = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    np.testing.assert_allclose(last.p_world_com[:2], fp.final_midpoint + R @ [0.012, -0.004], atol=2e-4)
    assert np.linalg.norm(pr.sample(fp.duration, 1)) < 0.02
    # standing knots keep both feet on their footholds
    for k in balanced:
        if k.phase != "step":
            assert k.T_world_swing[2, 3] == 0.0 and k.stationary
    assert [k.index for k in balanced] == list(range(len(balanced)))


def test_balanced_zmp_reference_is_under_the_stance_sole(balanced):
    """Single supports have the ZMP reference at the stance sole's centre, whatever the offset."""
    for k in balanced:
        if k.phase == "step" and not k.stationary:
            np.testing.assert_allclose(k.p_world_zmp, k.T_world_stance[:2, 3], atol=1e-12)
        np.testing.assert_allclose(balanced.zmp_reference(k.time), k.p_world_zmp, atol=1e-12)
    # the CoM knots are the preview trajectory itself (no offset added)
    np.testing.assert_allclose(balanced.p_world_com[:, :2], balanced.com_xy(balanced.times), atol=1e-12)


def test_smooth_swing_timing_has_no_acceleration_step(preview):
    """Velocity and acceleration of the swing sole vanish at lift-off and touch-down (smooth), not
    with the chapter's linear timing; both follow the same path in space."""
    fp = plan_footsteps(GaitParameters(steps=3, yaw_per_step=0.1))
    smooth = build_gait_plan(fp, preview, swing_timing="smooth")
    linear = build_gait_plan(fp, preview, **CHAPTER_PLAN)
    h = 1e-4
    for sp_s, sp_l in zip(smooth.swing_plans, linear.swing_plans):
        s = sp_s.step
        for t_end, sign in ((s.t_liftoff, 1), (s.t_touchdown, -1)):
            t = np.array([t_end, t_end + sign * h, t_end + sign * 2 * h])
            p_s, p_l = sp_s.relative(t), sp_l.relative(t)
            acc_s = (p_s[2] - 2 * p_s[1] + p_s[0]) / h**2
            acc_l = (p_l[2] - 2 * p_l[1] + p_l[0]) / h**2
            assert np.abs(acc_s[:3]).max() < 0.05  # → 0 as h → 0
            assert np.abs(acc_l[:3]).max() > 0.5  # the chapter's timing: m/s² at once
        ts = np.linspace(s.t_liftoff, s.t_touchdown, 201)
        np.testing.assert_allclose(
            sp_s.relative(ts)[[0, 100, 200]], sp_l.relative(ts)[[0, 100, 200]], atol=1e-12
        )


def test_com_correction_moves_the_knots(balanced):
    t = balanced.preview_result.t
    d = np.c_[0.003 * np.sin(t), -0.002 * np.ones_like(t)]
    moved = balanced.with_com_correction(t, d)
    np.testing.assert_allclose(
        moved.p_world_com[:, :2] - balanced.p_world_com[:, :2],
        np.c_[0.003 * np.sin(balanced.times), np.full(len(balanced), -0.002)],
        atol=1e-6,
    )
    again = moved.with_com_correction(t, d)  # corrections accumulate
    np.testing.assert_allclose(again.com_xy(2.0) - balanced.com_xy(2.0), 2 * d[400], atol=1e-9)
    np.testing.assert_allclose(again.p_world_com[:, 2], balanced.p_world_com[:, 2])
    np.testing.assert_allclose(
        again.p_world_com[:, :2] - balanced.p_world_com[:, :2],
        2 * (moved.p_world_com[:, :2] - balanced.p_world_com[:, :2]),
        atol=1e-12,
    )
    np.testing.assert_allclose(again.p_world_com[:, :2], again.com_xy(again.times), atol=1e-9)


def test_bad_modes(preview):
    fp = plan_footsteps(GaitParameters(steps=2))
    with pytest.raises(ParameterError, match="swing_timing"):
        build_gait_plan(fp, preview, swing_timing="cubic")
    with pytest.raises(ParameterError, match="com_mode"):
        build_gait_plan(fp, preview, com_mode="x")


# --------------------------------------------------------------------------- API
def test_container_protocol(chapter):
    assert isinstance(chapter[5], Knot)
    assert list(iter(chapter))[7] is chapter[7]
    assert chapter.at_time(chapter.times[10]) is chapter[10]
    assert chapter.at_time(chapter.times[10] + 0.011) is chapter[10]
    assert chapter.at_time(100.0) is chapter[-1]
    with pytest.raises(ParameterError, match="first knot"):
        chapter.at_time(0.0)
    assert "243 knots" in repr(chapter)


def test_jerk_jumps_diagnostic(chapter):
    jj = chapter.jerk_jumps
    assert jj.shape == (9, 3)
    assert np.all(np.isfinite(jj))
    assert np.all(jj[:, 2] > 1.0)  # the z spline has a jerk jump at the apex: C², not C³


def test_tension_changes_the_path(preview):
    fp = plan_footsteps(GaitParameters(steps=2))
    soft = build_gait_plan(fp, preview, tension=0.01)
    stiff = build_gait_plan(fp, preview, tension=20.0)
    assert not np.allclose(soft.p_world_swing, stiff.p_world_swing)
    np.testing.assert_allclose(soft.p_world_com, stiff.p_world_com)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(tension=0.0), "tension"),
        (dict(tension=-1.0), "tension"),
        (dict(tension=np.nan), "tension"),
        (dict(tension=[1.0, 2.0]), "tension"),
        (dict(com_offset=(0.0,)), "com_offset"),
        (dict(com_offset=(0.0, np.nan)), "com_offset"),
    ],
)
def test_bad_inputs(preview, kwargs, field):
    fp = plan_footsteps(GaitParameters(steps=2))
    with pytest.raises(ParameterError) as info:
        build_gait_plan(fp, preview, **kwargs)
    assert info.value.field == field


def test_bad_argument_types(preview):
    with pytest.raises(ParameterError) as info:
        build_gait_plan(GaitParameters(), preview)
    assert info.value.field == "footsteps"
    with pytest.raises(ParameterError) as info:
        build_gait_plan(plan_footsteps(GaitParameters()), object())
    assert info.value.field == "preview"
    with pytest.raises(ParameterError) as info:
        build_gait_plan(plan_footsteps(GaitParameters()), preview).swing_trajectory(9, 1.0)
    assert info.value.field == "step"


def test_gait_layer_imports_no_robot_or_solver_code():
    import subprocess
    import sys

    code = (
        "import sys, qpgait.gait as g; g.build_gait_plan; "
        "bad = [m for m in sys.modules if m.split('.')[0] in "
        "('pinocchio', 'placo', 'qpsolvers', 'proxsuite', 'osqp', 'daqp', 'matplotlib') "
        "or m.startswith(('qpgait.robot', 'qpgait.ik', 'qpgait.kinematics', 'qpgait.walk'))]; "
        "print(bad); sys.exit(1 if bad else 0)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr


def test_knot_arrays_are_read_only(chapter):
    k = chapter[30]
    for arr in (k.T_world_swing, k.T_world_stance, k.T_stance_swing, k.p_world_com, k.R_world_base):
        with pytest.raises(ValueError):
            arr[0] = 0.0


def test_hold_knots_past_the_lift_off_warn_with_the_largest_that_fits(caplog):
    """A review scaled hold_knots with the leg (Talos: 9) and got the warning without a way out:
    it now says the largest that keeps the holds inside the double support."""
    import logging

    from qpgait.scenario import load_scenario, prepare_run

    sc = load_scenario("scenarios/talos_walk.yaml")
    sc = sc.model_copy(update={"gait": sc.gait.model_copy(update={"hold_knots": 9})})
    with caplog.at_level(logging.WARNING, logger="qpgait.gait.plan"):
        prepare_run(sc, max_steps=1)
    assert "hold_knots <= 7 keeps the holds inside the double support" in caplog.text
