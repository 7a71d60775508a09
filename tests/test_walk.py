"""The knot loop on real robots: the chapter's 1-vs-3 updates per knot, limits, failures."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from qpgait.gait import CHAPTER_PLAN, GaitParameters, PreviewController, build_gait_plan, plan_footsteps
from qpgait.ik import load_task_stack, make_solver
from qpgait.walk import WalkSettings, home_com_offset, initial_footholds, walk
from tests.conftest import robot_by_name


@functools.cache
def plan_for(name: str, steps: int = 9, scale_step: float = 1.0):
    robot = robot_by_name(name)
    l0, r0 = initial_footholds(robot, robot.q_home)
    offset, z_c = home_com_offset(robot, robot.q_home)
    s = robot.leg_length / 0.281
    slow = 1.0 if name == "paper24" else 1.8
    params = GaitParameters(
        steps=steps,
        step_length=-0.05 * s * scale_step,
        step_width=abs(l0.y - r0.y),
        lift=0.02 * s,
        single_support=0.42 * slow,
        double_support=0.12 * slow,
        knots_per_step=27 if name == "paper24" else 45,
        hold_knots=3 if name == "paper24" else 5,
    )
    return build_gait_plan(
        plan_footsteps(params, l0, r0), PreviewController(0.005, z_c), com_offset=offset, **CHAPTER_PLAN
    )


def run(name, solver, kind, steps=9, options=None, **settings):
    robot = robot_by_name(name)
    stack = load_task_stack(kind if name == "paper24" else "humanoid").with_jacobian(kind)
    plan = plan_for(name, steps)
    ik = make_solver(solver, robot, stack, options)
    return walk(plan, ik, robot, stack=stack, settings=WalkSettings(**settings))


@pytest.mark.parametrize("solver", ["rdls", "qp"])
def test_chapter_experiment_fjacobian_one_update_per_knot(solver):
    fj = run("paper24", solver, "fjacobian").summary()
    cv = run("paper24", solver, "conventional").summary()
    assert fj["knots"] == 9 * 27 and fj["moving_knots"] == 9 * 21
    assert fj["failed_knots"] == [] and cv["failed_knots"] == []
    assert fj["iterations_per_moving_knot"] <= 1.1
    assert cv["iterations_per_moving_knot"] >= 2 * fj["iterations_per_moving_knot"]
    assert 1 - fj["iterations_total"] / cv["iterations_total"] >= 0.55  # chapter: 65.7 % fewer
    assert fj["joint_limit_violations"] == 0
    assert fj["stance_drift_max_m"] < 1e-9  # the stance foot is the root: it cannot drift
    # every knot met 0.2 mm
    assert fj["max_error_m"]["swing_foot"] <= 2e-4 and fj["max_error_m"]["com"] <= 2e-4
    # the walk went from x = 0 to about -0.4 m
    assert fj["com_distance_walked_m"][0] == pytest.approx(-0.4, abs=0.03)


def test_tighter_tolerance_costs_conventional_more():
    """Fig. 15 shape: conventional totals grow with log(1/ε), F-Jacobian's stay near the knot count.

    Full Newton steps, as the chapter's updates (reused-Jacobian steps converge linearly: at 2 µm
    they cost more, cheaper, updates).
    """
    newton = {"reuse_jacobian": False}
    tols = (2e-4, 2e-6)
    fj = [run("paper24", "qp", "fjacobian", 3, newton, tolerance_m=t).iterations_total for t in tols]
    cv = [run("paper24", "qp", "conventional", 3, newton, tolerance_m=t).iterations_total for t in tols]
    knots = 3 * 27
    assert fj[1] <= 2.2 * knots
    assert cv[1] - cv[0] > fj[1] - fj[0]


@pytest.mark.parametrize("name", ["talos", "g1"])
def test_real_robots_reach_tolerance(name):
    s = run(name, "qp", "fjacobian", steps=3).summary()
    assert s["failed_knots"] == []
    assert s["joint_limit_violations"] == 0
    assert s["iterations_per_moving_knot"] <= 1.3
    assert max(s["max_error_m"]["swing_foot"], s["max_error_m"]["com"]) <= 2e-4


def test_error_history_decreases_and_records_per_knot():
    res = run("paper24", "qp", "conventional", steps=2)
    rec = next(k for k in res.knots if k.updates >= 2)
    assert len(rec.error_history) == rec.updates + 1
    assert rec.error_history[-1] <= 2e-4 < rec.error_history[0]
    assert rec.q.shape == (24,) and len(rec.update_times_s) == rec.updates
    assert res.summary()["iterations_per_step"] == [
        sum(k.updates for k in res.knots if k.step == s) for s in range(2)
    ]


def unreachable_plan():
    """Two paper24 steps of 0.6 m: far beyond its 0.281 m legs."""
    robot = robot_by_name("paper24")
    l0, r0 = initial_footholds(robot, robot.q_home)
    offset, z_c = home_com_offset(robot, robot.q_home)
    params = GaitParameters(steps=2, step_length=-0.6, step_width=0.08)
    return build_gait_plan(
        plan_footsteps(params, l0, r0), PreviewController(0.005, z_c), com_offset=offset, **CHAPTER_PLAN
    )


def walk_unreachable(**settings):
    """paper24 on the unreachable plan with the F-Jacobian stack: (plan, result)."""
    robot = robot_by_name("paper24")
    plan = unreachable_plan()
    stack = load_task_stack("fjacobian")
    ik = make_solver("qp", robot, stack)
    return plan, walk(plan, ik, robot, stack=stack, settings=WalkSettings(**settings))


def test_unreachable_walk_marks_failures_and_continues():
    plan, res = walk_unreachable(max_updates_per_knot=5)
    assert len(res.knots) == len(plan)  # ran to the end
    assert res.failed_knots and not res.ok
    failed = res.knots[res.failed_knots[0]]
    assert failed.updates == 5 and "max updates" in failed.failure
    assert res.summary()["joint_limit_violations"] == 0  # QP limits hold even when failing


def test_strict_stops_at_first_failure_and_keeps_results():
    plan, res = walk_unreachable(max_updates_per_knot=3, strict=True)
    assert res.stopped and res.stopped.startswith("strict")
    assert 0 < len(res.knots) < len(plan)
    assert res.knots[-1].failure


def test_interrupt_returns_partial_results():
    robot = robot_by_name("paper24")
    stack = load_task_stack("fjacobian")

    def progress(rec, n):
        if rec.index == 10:
            raise KeyboardInterrupt

    res = walk(plan_for("paper24", 2), make_solver("qp", robot, stack), robot, stack=stack, progress=progress)
    assert res.stopped == "interrupted"
    assert len(res.knots) == 11
    assert res.summary()["knots_solved"] == 11


def test_settings_validation():
    from qpgait.errors import ParameterError

    with pytest.raises(ParameterError, match="tolerance_m"):
        WalkSettings(tolerance_m=-1.0)
    with pytest.raises(ParameterError, match="max_updates"):
        WalkSettings(max_updates_per_knot=0)
    assert np.isfinite(WalkSettings().tolerance_m)


def test_vectorised_check_matches_dictionary_check():
    """qpgait's fast per-block check and the generic per-task check take the same decisions."""
    from qpgait.ik import parse_task_stack

    robot = robot_by_name("paper24")
    stack = parse_task_stack(
        {
            "tasks": {
                "base_orientation": {"weight": 1e3},
                "com": {"weight": 1e3, "mask": [0, 1]},
                "swing_foot": {"weight": 1e2, "mask": [0, 1, 2, 5]},
                "left_hand": {"converge": False},
            }
        }
    )

    class DictOnly:
        """Hides error_norms: the walk falls back to measure()'s dictionary."""

        def __init__(self, ik):
            self._ik = ik

        def __getattr__(self, name):
            if name == "error_norms":
                raise AttributeError(name)
            return getattr(self._ik, name)

    plan = plan_for("paper24", 2)
    a = walk(plan, make_solver("qp", robot, stack), robot, stack=stack)
    b = walk(plan, DictOnly(make_solver("qp", robot, stack)), robot, stack=stack)
    assert [k.updates for k in a.knots] == [k.updates for k in b.knots]
    for ka, kb in zip(a.knots, b.knots, strict=True):
        np.testing.assert_allclose(ka.error_history, kb.error_history, atol=1e-15)
    assert not a.failed_knots


@pytest.mark.parametrize("vectorised", [True, False])
def test_a_diverged_update_fails_its_knot_and_the_walk_goes_on(vectorised):
    """An update that leaves non-finite joints: the knot fails as diverged, whichever check path."""
    robot = robot_by_name("paper24")
    stack = load_task_stack("fjacobian")
    ik = make_solver("qp", robot, stack)
    real_update = ik.update
    calls = []

    def broken_update(targets):
        info = real_update(targets)
        calls.append(1)
        if len(calls) == 3:  # the third update blows up
            ik._q = np.full_like(ik.q, np.nan)
        return info

    ik.update = broken_update
    if not vectorised:
        ik.error_norms = lambda targets: None  # the dictionary path of measure()
    result = walk(plan_for("paper24", 1), ik, robot, stack=stack)
    failed = [k for k in result.knots if k.failure]
    assert failed and failed[0].failure == "non-finite error (diverged)"
    assert len(result.knots) == result.n_planned  # not strict: the walk went on


def test_reused_jacobian_steps_only_where_they_finish_the_knot():
    """`qp`'s reused-Jacobian steps, told the tolerance by the knot loop, cost (almost) no extra
    updates, at the walking tolerance and at a 100× tighter one, where full Newton steps win."""
    for tol in (2e-4, 2e-6):
        reuse = run("paper24", "qp", "fjacobian", 3, tolerance_m=tol)
        newton = run("paper24", "qp", "fjacobian", 3, {"reuse_jacobian": False}, tolerance_m=tol)
        assert reuse.ok and newton.ok
        assert reuse.iterations_total <= 1.02 * newton.iterations_total
        assert sum(k.reused_updates for k in newton.knots) == 0
    # the records count the reused steps
    assert sum(k.reused_updates for k in reuse.knots) == reuse.summary()["iterations_reused"] > 0


def test_predicted_initial_guess_needs_one_update_per_knot():
    """predict: each knot starts from the extrapolation of the last two (solvers with warm_start):
    paper24's smooth-timed swing takes one update per moving knot instead of ~1.4."""
    from qpgait.scenario import execute as run_scenario
    from qpgait.scenario import parse_scenario, prepare_run

    gait = {"steps": 3, "swing_timing": "smooth"}
    doc = {"robot": "paper24", "gait": gait, "predict": True, "balance": {"analyse": False}}
    predicted = run_scenario(prepare_run(parse_scenario(doc, "p.yaml"))).summary()
    doc["predict"] = False
    plain = run_scenario(prepare_run(parse_scenario(doc, "p.yaml"))).summary()
    assert predicted["failed_knots"] == [] and plain["failed_knots"] == []
    assert predicted["iterations_per_moving_knot"] == pytest.approx(1.0)
    assert plain["iterations_per_moving_knot"] > 1.2


def _result_with_postures(Q):
    from qpgait.walk import KnotRecord, WalkResult

    knots = [
        KnotRecord(index=i, step=0, knot_in_step=i, time=0.01 * i, stance="left", stationary=False)
        for i in range(len(Q))
    ]
    for k, q in zip(knots, Q):
        k.q = np.asarray(q, dtype=float)
    return WalkResult(
        robot="r", dof=2, solver="qp", jacobian="fjacobian", tolerance_m=2e-4, knots=knots,
        n_planned=len(knots), steps=1, joint_names=("smooth", "chatter"),
    )  # fmt: skip


def test_chattering_joints_found_and_smooth_reversals_not():
    """A joint that reverses its knot-to-knot change at every knot chatters; one whose velocity
    crosses zero (a smooth reversal) does not, and neither does round-off below the floor."""
    t = np.linspace(0.0, 2.0, 200)
    smooth = 0.5 * np.sin(2 * np.pi * t)  # reverses twice, smoothly
    chatter = 0.1 * t + 0.01 * (-1.0) ** np.arange(t.size) * (t > 1.0)  # a 2-cycle in the second half
    res = _result_with_postures(np.c_[smooth, chatter])
    found = res.chattering_joints()
    assert list(found) == ["chatter"]
    assert 90 <= found["chatter"] <= 100  # ~ the knots of the second half
    noise = _result_with_postures(np.c_[smooth, 1e-6 * (-1.0) ** np.arange(t.size)])
    assert noise.chattering_joints() == {}
    assert "chattering_joints" in res.summary()


def test_default_stack_on_talos_chatters_and_is_reported():
    """Talos under the chapter's task stack (hands and head weight 1, μ = 1e-6): its neck and arms
    chatter from knot to knot (a weakly determined direction) and the walk result names them;
    the shipped Talos stack (head weight 1e-3) and the chapter's robot do not."""
    from qpgait.scenario import load_scenario, prepare_run
    from qpgait.scenario.build import execute
    from qpgait.scenario.schema import Scenario

    base = load_scenario("scenarios/talos_walk.yaml")
    no_balance = base.balance.model_copy(update={"analyse": False})
    fields = base.model_dump(exclude={"tasks", "balance"})
    fields.update(tasks="fjacobian", balance=no_balance.model_dump())
    chapter_stack = Scenario.model_validate(fields)
    setup = prepare_run(chapter_stack, max_steps=3)
    result = execute(setup)
    found = result.chattering_joints()
    assert any(j.startswith("head_") for j in found) and sum(found.values()) > 50
    # the verdict's first line stays short; the warning (with its advice) is a line of its own
    from qpgait.scenario.verdict import verdict_lines

    head, details = verdict_lines(setup, result, "OUT")
    assert head.endswith("; 1 warning below; results in OUT") and len(head) < 150
    assert [d for d in details if d.startswith("WARNING: ")][0].count("chatter") == 2
    shipped = base.model_copy(update={"balance": no_balance})
    assert execute(prepare_run(shipped, max_steps=3)).chattering_joints() == {}


def test_a_knot_stalled_above_the_tolerance_stops_updating():
    """A knot whose error is the same update after update (a soft task's residual floor above the
    tolerance) stops after a few updates with a reason, instead of repeating the update 50
    times; converging knots are untouched (the walk's other knots keep one update)."""
    from qpgait.walk.loop import STALL_UPDATES, _stalled

    assert _stalled([1e-3, 5.3e-5, 5.36e-5, 5.36e-5, 5.36e-5, 5.36e-5])
    assert not _stalled([1e-3, 3e-4, 1e-4, 3e-5, 1e-5])  # converging
    assert not _stalled([1e-3, 5e-5, 6e-5, 5e-5, 6e-5])  # oscillating: not this rule's
    # G1 with its head checked: its head point cannot move in some direction (no neck), a residual
    # floor of ~0.2 mm
    import copy

    from qpgait.scenario import load_scenario, prepare_run
    from qpgait.scenario.build import execute

    sc = load_scenario("scenarios/g1_walk.yaml")
    no_balance = sc.balance.model_copy(update={"analyse": False})
    tasks = copy.deepcopy(sc.tasks)
    tasks["tasks"]["head"] = {"weight": 1e-3, "converge": True}
    sc = sc.model_copy(update={"tasks": tasks, "balance": no_balance})
    res = execute(prepare_run(sc, max_steps=1))
    stalled = [k for k in res.knots if (k.failure or "").startswith("stalled")]
    assert stalled and all(k.updates <= 2 * STALL_UPDATES + 3 for k in stalled)
    assert "mm after" in stalled[0].failure and max(k.updates for k in res.knots) < 50
    assert "off: head" in stalled[0].failure
    # the posture pull (default mode) is no suspect any more: it cannot bias the tasks
    assert sc.posture_weight > 0 and "posture_weight" not in stalled[0].failure
