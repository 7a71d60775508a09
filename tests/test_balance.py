"""Whole-body balance (qpgait.dynamics): the ZMP formula, polygons and margins, the second preview
stage, velocity bounds, a walk that tips, and the acceptance figures on paper24 and the G1
(planned with the defaults, then replayed in MuJoCo)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

import qpgait
from qpgait.cli import main
from qpgait.dynamics import analyse_walk, polygon_margin, support_polygon
from qpgait.scenario import execute, load_scenario, parse_scenario, prepare_run
from tests.conftest import robot_by_name

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
DATA = Path(qpgait.robot.__file__).parent / "data"


# ------------------------------------------------------------------------------ geometry
def test_polygon_margin_inside_and_outside():
    square = support_polygon([np.array([[0.1, 0.05], [-0.1, 0.05], [-0.1, -0.05], [0.1, -0.05]])])
    assert len(square) == 4
    assert polygon_margin(square, np.zeros(2)) == pytest.approx(0.05)
    assert polygon_margin(square, np.array([0.08, 0.0])) == pytest.approx(0.02)
    assert polygon_margin(square, np.array([0.13, 0.0])) == pytest.approx(-0.03)
    assert polygon_margin(square, np.array([0.13, 0.09])) == pytest.approx(-0.05)  # to the corner
    # two soles side by side: the hull covers the gap between them
    left = np.array([[0.05, 0.13], [-0.05, 0.13], [-0.05, 0.07], [0.05, 0.07]])
    hull = support_polygon([left, left - [0.0, 0.2]])
    assert len(hull) == 4 and polygon_margin(hull, np.zeros(2)) == pytest.approx(0.05)


# ------------------------------------------------------------------------------ ZMP formula
def test_zmp_formula_matches_the_base_wrench_of_the_inverse_dynamics():
    """Centroidal ZMP inputs (c, ṗ, k̇) against RNEA's base wrench on random motions; standing
    still, the ZMP is the CoM's projection."""
    robot = robot_by_name("g1")
    model = robot.floating_model()
    data = model.createData()
    rng = np.random.default_rng(3)
    mass = sum(I.mass for I in model.inertias)
    g = -model.gravity.linear
    for trial in range(4):
        q = np.r_[rng.normal(size=3) * 0.2, pin.Quaternion(pin.exp3(rng.normal(size=3) * 0.2)).coeffs(),
                  robot.q_home + rng.normal(size=robot.nq) * 0.1]  # fmt: skip
        v = rng.normal(size=model.nv) * 0.5 * (trial > 0)
        a = rng.normal(size=model.nv) * 0.5 * (trial > 0)
        pin.computeCentroidalMomentumTimeVariation(model, data, q, v, a)
        c, dh = data.com[0].copy(), data.dhg
        f = dh.linear + mass * g
        moment_origin = np.cross(c, f) + dh.angular
        tau = pin.rnea(model, data, q, v, a)
        wrench = data.oMi[1].act(pin.Force(tau[:3], tau[3:6]))
        np.testing.assert_allclose(wrench.linear, f, atol=1e-8)
        np.testing.assert_allclose(wrench.angular, moment_origin, atol=1e-8)
        if trial == 0:  # at rest: ZMP = CoM projection
            zmp = np.array([-moment_origin[1], moment_origin[0]]) / f[2]
            np.testing.assert_allclose(zmp, c[:2], atol=1e-9)


# ------------------------------------------------------------------------------ on walks
@pytest.fixture(scope="module")
def paper24_walk():
    setup = prepare_run(load_scenario(SCENARIOS / "paper24.yaml"), max_steps=3)
    return setup, execute(setup)


def test_second_stage_reduces_the_zmp_error_and_keeps_the_best(paper24_walk):
    setup, result = paper24_walk
    passes = result.second_stage
    errors = [p["zmp_error_max_m"] for p in passes]
    assert len(passes) >= 2 and errors[0] > 0.008  # the cart-table plan: ~12 mm off
    kept = [p for p in passes if p["kept"]]
    assert len(kept) == 1 and kept[0]["zmp_error_max_m"] == min(errors) < 0.004
    assert result.balance["zmp_error_max_m"] == pytest.approx(min(errors), rel=1e-9)
    # the plan that was walked is the corrected one, and the result's motion follows it
    assert setup.plan.com_correction is not None
    _, report = analyse_walk(setup.robot, setup.plan, result)
    assert float(np.nanmax(report.zmp_error)) == pytest.approx(min(errors), rel=1e-6)


def test_walk_starts_and_ends_at_rest_with_limits_kept(paper24_walk):
    setup, result = paper24_walk
    b = result.balance
    assert b["com_speed_first_m_s"] < 0.02 and b["com_speed_last_m_s"] < 0.02
    assert b["velocity_limit_ratio_max"] <= 1.0 and b["torque_limit_ratio_max"] < 1.0
    assert result.knots[0].time == 0.0 and np.allclose(result.knots[0].q, setup.robot.q_home, atol=2e-3)
    report = result.balance_report
    assert report.tau is not None and report.tau.shape == (len(report.t), setup.robot.nq)
    # standing, the feet carry the weight: the ZMP is well inside both soles' hull
    assert report.margin[report.t < 0.5].min() > 0.03


def test_velocity_bounds_hold_and_name_the_joint_when_they_bind(tmp_path):
    """A step too fast for the knees: with the bounds no knot moves a joint faster than its
    limit allows, the failed knots say which joint's velocity limit was reached."""
    doc = {
        "robot": "paper24",
        "gait": {"steps": 3, "step_length": -0.06, "single_support": 0.25, "double_support": 0.05,
                 "knots_per_step": 30, "hold_knots": 3},
        "balance": {"second_stage": False},
    }  # fmt: skip
    setup = prepare_run(parse_scenario(doc, "fast"))
    result = execute(setup)
    v = np.asarray(setup.robot.model.velocityLimit) * setup.scenario.balance.velocity_margin
    for a, b in zip(result.knots, result.knots[1:]):
        assert np.all(np.abs(b.q - a.q) <= v * (b.time - a.time) + 1e-9)
    failures = [k.failure for k in result.knots if k.failure]
    assert failures and all("joint velocity limit reached" in f for f in failures)
    assert re.search(r"[lr]_knee", " ".join(failures))
    doc["balance"]["velocity_limits"] = False  # without them the knees go 1.5x over their limit
    free = execute(prepare_run(parse_scenario(doc, "fast")))
    assert not free.failed_knots and free.balance["velocity_limit_ratio_max"] > 1.2


def _tiny_feet_spec(tmp_path: Path, width: float) -> Path:
    spec = yaml.safe_load((DATA / "paper24.yaml").read_text())
    spec.update(
        name="paper24_tiny_feet", urdf=str(DATA / "paper24.urdf"), feet={"length": width, "width": width}
    )
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(spec))
    return path


def test_a_walk_that_tips_fails_and_names_its_steps(tmp_path, capsys):
    """20 mm-wide soles: the chapter's plan (ZMP 20 mm off) leaves them; the run says so, names the
    steps, exits 1 with everything written; the second stage brings the same walk back inside."""
    spec = _tiny_feet_spec(tmp_path, 0.02)
    sc = tmp_path / "tip.yaml"
    sc.write_text(f"robot: {spec}\ngait: {{steps: 4}}\n")
    out = tmp_path / "out"
    status = main(["run", str(sc), "--chapter", "--out", str(out), "--quiet", "--no-figures"])
    s = json.loads((out / "summary.json").read_text())
    printed = capsys.readouterr().out.strip().splitlines()
    k = next(i for i, x in enumerate(printed) if x.startswith("FAILED: "))
    line, details = printed[k], printed[k + 1 :]
    assert status == 1 and s["balanced"] is False and s["ok"] is False and s["failed_knots"] == []
    assert s["tipping_steps"] and "(TIPS)" in line and "not balanced" in line
    steps = f"in steps {', '.join(map(str, s['tipping_steps']))}"
    assert steps not in line and any(d.startswith("  TIPS: ") and steps in d for d in details)
    assert (out / "balance.csv").is_file() and (out / "knots.csv").is_file()
    status = main(["run", str(sc), "--out", str(tmp_path / "fixed"), "--quiet", "--no-figures"])
    s = json.loads((tmp_path / "fixed" / "summary.json").read_text())
    assert status == 0 and s["balanced"] is True and s["zmp_margin_min_m"] > 0.0


# ------------------------------------------------------------------------------ acceptance
#: the G1's turn is the hardest: 60 mm soles, 15 degrees a step (it fell on MuJoCo's default soft
#: contacts, at 6.2 s open loop)
ACCEPTANCE = {"paper24": "paper24.yaml", "g1": "g1_walk.yaml", "g1_turn": "g1_turn.yaml"}


@pytest.fixture(scope="module", params=sorted(ACCEPTANCE))
def accepted_run(request, tmp_path_factory) -> tuple[str, Path, dict]:
    out = tmp_path_factory.mktemp(f"accept_{request.param}")
    status = main(
        ["run", str(SCENARIOS / ACCEPTANCE[request.param]), "--out", str(out), "--quiet", "--no-figures"]
    )
    assert status == 0
    return request.param, out, json.loads((out / "summary.json").read_text())


def test_default_walks_meet_the_balance_goals(accepted_run):
    """Multibody ZMP within 5 mm of its reference, single-support margin >= 20 mm, CoM at rest
    (<= 0.02 m/s) at the first and last knot, no joint over its velocity limit."""
    name, _, s = accepted_run
    assert s["failed_knots"] == [] and s["balanced"] is True
    assert s["zmp_error_max_m"] <= 0.005, name
    assert s["zmp_margin_single_support_min_m"] >= 0.020, name
    assert s["com_speed_first_m_s"] <= 0.02 and s["com_speed_last_m_s"] <= 0.02
    assert s["velocity_limit_ratio_max"] <= 1.0


@pytest.mark.heavy  # MuJoCo: skipped unless QPGAIT_FULL=1 (.ci/run)
def test_default_walks_stay_upright_in_mujoco(accepted_run, tmp_path):
    pytest.importorskip("mujoco", reason="the replay needs mujoco (pip install 'qpgait[sim]')")
    from qpgait.sim import simulate_run

    name, out, _ = accepted_run
    result = simulate_run(out)
    m = result.metrics
    assert result.upright, f"{name} fell at {result.fall_time} s"
    assert m["distance_ratio"] >= 0.9 and abs(m["lateral_drift_m"]) < 0.02
    assert m["settings"]["feedforward"] is True
    assert m["foot_slip_max_m"] < 0.01


def test_a_walk_stopped_at_its_first_knot_is_written_without_a_balance(tmp_path):
    """Strict, unreachable from the first knot: one knot solved, nothing to analyse; exit 1 and
    the run's files, no traceback, no second stage on a walk the IK failed."""
    sc = tmp_path / "s.yaml"
    sc.write_text("robot: paper24\ngait: {steps: 2, step_length: -2.81, start_standing: 0.0}\n"
                  "max_updates_per_knot: 3\nstrict: true\n")  # fmt: skip
    out = tmp_path / "out"
    assert main(["run", str(sc), "--out", str(out), "--quiet", "--no-figures"]) == 1
    s = json.loads((out / "summary.json").read_text())
    assert s["knots_solved"] == 1 and s["stopped"].startswith("strict") and s["balanced"] is None
    assert not (out / "balance.csv").exists() and (out / "knots.csv").is_file()


def test_an_interrupt_during_the_second_stage_keeps_the_best_complete_pass(monkeypatch):
    """Ctrl-C in the first correction pass: the run returns the first pass, whole, marked stopped."""
    import qpgait.scenario.build as build

    real, made = build.make_solver, []

    def solver(*args, **kwargs):
        ik = real(*args, **kwargs)
        made.append(ik)
        if len(made) == 2:  # the second pass's solver: interrupted at once

            def interrupted(targets):
                raise KeyboardInterrupt

            ik.update = interrupted
        return ik

    monkeypatch.setattr(build, "make_solver", solver)
    setup = prepare_run(load_scenario(SCENARIOS / "paper24.yaml"), max_steps=2)
    result = execute(setup)
    assert len(made) == 2 and result.stopped == "interrupted"
    assert len(result.knots) == result.n_planned and result.failed_knots == []  # pass 0, whole
    assert setup.plan.com_correction is None  # the plan of that pass
    assert "second preview stage" in result.second_stage_note


def test_a_motion_that_would_leave_the_floor_says_so_instead_of_a_zmp():
    """Where the ground's vertical reaction drops under a tenth of the weight the ZMP means nothing
    (a review got 'ZMP within 172776 mm'): the summary counts those samples and says when."""
    import numpy as np

    from qpgait.dynamics.balance import UNSUPPORTED_RATIO, BalanceReport

    n = 5
    z = np.zeros((n, 2))
    rep = BalanceReport(
        t=np.arange(n) * 0.1, zmp=z, zmp_point_mass=z, zmp_ref=z, com=np.zeros((n, 3)),
        com_velocity=np.zeros((n, 3)), margin=np.ones(n), contacts=np.full(n, 2), polygons=[],
        friction=np.zeros(n), velocity_ratio=np.zeros(n), torque_ratio=np.zeros(n), acceleration_max=0.0,
        worst_velocity_joint="a", worst_torque_joint="b", step_of_sample=np.zeros(n, dtype=int),
        support_ratio=np.array([1.0, 1.0, 0.5 * UNSUPPORTED_RATIO, -2.0, 1.0]),
    )  # fmt: skip
    s = rep.summary()
    assert s["unsupported_samples"] == 2 and s["unsupported_first_time_s"] == pytest.approx(0.2)
    assert s["support_ratio_min"] == -2.0
