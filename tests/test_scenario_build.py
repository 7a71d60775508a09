"""The scenario API: prepare_run → execute → write_outputs (what compare and the viewer build on)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from qpgait.errors import InputError
from qpgait.report.figures import FIGURE_FILES
from qpgait.scenario import RunSetup, execute, load_scenario, parse_scenario, prepare_run, write_outputs
from qpgait.walk import WalkResult, WalkSettings

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def paper24_setup() -> RunSetup:
    return prepare_run(load_scenario(ROOT / "scenarios" / "paper24.yaml"))


def test_prepare_run_fields(paper24_setup):
    s = paper24_setup
    assert s.name == "paper24" and s.robot.name == "paper24"
    assert s.solver_name == "qp" and s.solver_options == {} and s.jacobian == "fjacobian"
    assert isinstance(s.settings, WalkSettings) and s.settings.tolerance_m == pytest.approx(2e-4)
    assert s.settings.max_updates_per_knot == 50 and s.settings.strict is False
    assert s.plan.n_moving == 189 and s.plan_time_s > 0
    assert len([k for k in s.plan if k.phase == "step"]) == 243 and len(s.plan) > 243  # + standing
    assert s.settings.min_updates_per_knot == 1 and s.settings.joint_velocity_limits is not None
    chapter = prepare_run(s.scenario, chapter=True)
    assert len(chapter.plan) == 243 and chapter.settings.min_updates_per_knot == 0
    assert chapter.settings.joint_velocity_limits is None and chapter.scenario.balance.second_stage is False
    assert chapter.plan.com_mode == "shifted" and chapter.scenario.source == s.scenario.source
    fp = s.plan.footsteps
    assert fp.final_midpoint[0] == pytest.approx(-0.4) and fp.params.step_width == pytest.approx(0.08)
    assert s.z_c == pytest.approx(s.plan.z_c) and 0.2 < s.z_c < 0.3  # from the bent-knee home
    assert s.robot_source == "paper24" and s.tasks_source == "fjacobian"
    assert s.default_out_dir == Path("runs/paper24-qp-fjacobian")


def test_overrides_and_max_steps(paper24_setup):
    sc = paper24_setup.scenario
    s = prepare_run(sc, solver="rdls", jacobian="conventional", tolerance_mm=0.5, max_steps=2)
    assert s.solver_name == "rdls" and s.stack.jacobian == "conventional"
    assert s.settings.tolerance_m == pytest.approx(5e-4)
    assert s.plan.n_moving == 42 and s.plan.footsteps.params.steps == 2
    assert s.default_out_dir.name == "paper24-rdls-conventional"
    with pytest.raises(InputError, match="jacobian"):
        prepare_run(sc, jacobian="floating")
    with pytest.raises(InputError, match="tolerance_mm"):
        prepare_run(sc, tolerance_mm=-0.1)


def test_execute_and_write_outputs(tmp_path, paper24_setup):
    setup = prepare_run(paper24_setup.scenario, max_steps=2)
    result = execute(setup)
    assert isinstance(result, WalkResult) and result.ok
    assert result.plan_time_s == setup.plan_time_s
    assert result.balance is not None and result.balance["zmp_margin_min_m"] > 0.02
    assert len(result.second_stage) >= 2 and setup.plan.com_correction is not None  # the plan walked
    paths = write_outputs(setup, result, tmp_path / "out", figures=False)
    names = [
        "summary.json",
        "knots.csv",
        "joints.csv",
        "updates.csv",
        "plan.json",
        "balance.csv",
        "torques.csv",
    ]
    assert [p.name for p in paths] == names
    summary = json.loads(paths[0].read_text())
    assert summary["scenario"] == "paper24" and summary["knots"] == len(setup.plan) and summary["ok"] is True


def test_scenario_values_reach_the_plan():
    sc = parse_scenario(
        {
            "robot": {"name": "paper24", "limits": {"l_knee": [0.0, 2.0]}},
            "gait": {
                "steps": 3,
                "step_length": 0.04,
                "step_width": 0.09,
                "lift": 0.015,
                "single_support": 0.5,
                "double_support": 0.1,
                "knots_per_step": 20,
                "hold_knots": 2,
                "first_swing": "left",
                "start_standing": 0.5,
                "end_standing": 0.5,
            },
            "com": {"z_c": 0.25, "offset": [0.01, 0.0], "dt": 0.01, "horizon": 1.0},
            "tasks": {
                "jacobian": "fjacobian",
                "tasks": {"com": {"weight": 10.0}, "swing_foot": {"weight": 1.0}},
            },
            "solver": {"name": "rdls", "options": {"alpha0": 0.002}},
            "tolerance_mm": 1.0,
            "max_updates_per_knot": 7,
            "strict": True,
        }
    )
    s = prepare_run(sc)
    p = s.plan.footsteps.params
    assert (p.steps, p.step_length, p.step_width, p.lift) == (3, 0.04, 0.09, 0.015)
    assert (p.single_support, p.double_support, p.knots_per_step, p.hold_knots) == (0.5, 0.1, 20, 2)
    assert p.first_swing == "left" and s.plan.z_c == 0.25
    assert np.allclose(s.plan.com_offset, [0.01, 0.0]) and s.plan.preview_result.dt == pytest.approx(0.01)
    i = s.robot.joint_names.index("l_knee")
    assert (s.robot.q_min[i], s.robot.q_max[i]) == (0.0, 2.0)
    assert s.limits_overrides == {"l_knee": [0.0, 2.0]}
    assert set(s.stack.tasks) == {"com", "swing_foot"} and s.tasks_source == "inline"
    assert s.solver_options == {"alpha0": 0.002}
    assert (s.settings.tolerance_m, s.settings.max_updates_per_knot, s.settings.strict) == (1e-3, 7, True)


def test_limits_must_contain_home():
    sc = parse_scenario({"robot": {"name": "paper24", "limits": {"l_knee": [1.0, 2.0]}}})
    with pytest.raises(InputError, match="home posture"):
        prepare_run(sc)


def test_relative_paths_resolve_next_to_the_scenario(tmp_path):
    (tmp_path / "stack.yaml").write_text("jacobian: conventional\ntasks: {com: {weight: 1.0}}\n")
    path = tmp_path / "s.yaml"
    path.write_text("robot: paper24\ntasks: stack.yaml\n")
    s = prepare_run(load_scenario(path), max_steps=1)
    assert s.stack.jacobian == "conventional" and s.tasks_source == str((tmp_path / "stack.yaml").resolve())


def test_planner_errors_name_the_scenario():
    sc = parse_scenario(
        {"robot": "paper24", "gait": {"steps": 1, "footholds": [{"side": "right", "x": 0.0, "y": 0.2}]}},
        source="crossing.yaml",
    )
    with pytest.raises(InputError, match=r"^crossing\.yaml: gait"):
        prepare_run(sc)


def test_outputs_of_an_empty_result(tmp_path, paper24_setup):
    """A walk interrupted before its first knot still writes every file and figure."""
    setup = prepare_run(paper24_setup.scenario, max_steps=1)
    r = setup.robot
    empty = WalkResult(
        robot=r.name,
        dof=r.nq,
        solver="qp",
        jacobian="fjacobian",
        tolerance_m=2e-4,
        knots=[],
        n_planned=len(setup.plan),
        steps=1,
        stopped="interrupted",
    )
    paths = write_outputs(setup, empty, tmp_path, figures=True)
    assert {p.name for p in paths} >= set(FIGURE_FILES.values())
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["knots_solved"] == 0 and summary["distance_walked_m"] == [0.0, 0.0]


def test_a_walk_with_failed_knots_says_the_second_stage_was_not_applied(tmp_path):
    """paper24 at 0.25 x leg steps in 0.42 s, smooth swing timing: its knee reaches the velocity
    bound and knots fail;
    the second preview stage then corrects nothing, and the run's summary and verdict say so
    (a review read 'TIPS' without knowing the balance correction had been skipped)."""
    from qpgait.scenario import execute, load_scenario, prepare_run

    doc = Path("scenarios/paper24.yaml").read_text()
    doc = doc.replace("steps: 9 ", "steps: 4 ").replace("step_length: -0.05", "step_length: 0.070")
    doc = doc.replace("  tension: 2.0", "  swing_timing: smooth\n  tension: 2.0")
    path = tmp_path / "fast.yaml"
    path.write_text(doc)
    res = execute(prepare_run(load_scenario(path)))
    assert res.failed_knots  # (the knee's velocity bound: the premise of the test)
    assert res.second_stage_note and "not applied" in res.second_stage_note
    assert res.summary()["second_stage_note"] == res.second_stage_note
