"""Scenario validation: every bad input is one line on stderr, exit status 2, no traceback."""

from __future__ import annotations

from pathlib import Path

import pytest

from qpgait.cli import main
from qpgait.errors import InputError
from qpgait.scenario import Scenario, load_scenario, parse_scenario

ROOT = Path(__file__).resolve().parents[1]

# (file content, words the one-line message must contain)
BAD_INPUTS = {
    "yaml_syntax": ("robot: paper24\ngait:\n  steps: [1, 2\n  lift: 0.02\n", ["YAML syntax error", "line"]),
    "not_a_mapping": ("- robot\n- paper24\n", ["must be a mapping", "list"]),
    "empty": ("", ["must be a mapping", "empty"]),
    "unknown_field": ("robot: paper24\ngait: {stpes: 3}\n", ["gait.stpes", "unknown field", "'steps'"]),
    "unknown_top_field": ("robot: paper24\nsolvr: qp\n", ["solvr", "did you mean 'solver'"]),
    "wrong_type": ("robot: paper24\ngait: {steps: many}\n", ["gait.steps", "'many'", "integer"]),
    "out_of_range": (
        "robot: paper24\ngait: {knots_per_step: 2}\n",
        ["gait.knots_per_step", "2", "from 3 to 1000"],
    ),
    "bad_choice": (
        "robot: paper24\ngait: {first_swing: up}\n",
        ["gait.first_swing", "'up'", "'left' or 'right'"],
    ),
    "nan": ("robot: paper24\ngait: {lift: .nan}\n", ["gait.lift", "nan", "finite"]),
    "inf": ("robot: paper24\ncom: {dt: .inf}\n", ["com.dt", "inf", "finite"]),
    "negative_tolerance": (
        "robot: paper24\ntolerance_mm: -0.2\n",
        ["tolerance_mm", "-0.2", "in [1e-06, 1000] mm"],
    ),
    "zero_tolerance": ("robot: paper24\ntolerance_mm: 0\n", ["tolerance_mm", "in [1e-06, 1000] mm"]),
    "unknown_robot": ("robot: nao\n", ["robot", "'nao'", "paper24", "talos", "g1"]),
    "unknown_solver": (
        "robot: paper24\nsolver: qpp\n",
        ["solver.name", "'qpp'", "did you mean 'qp'", "rdls"],
    ),
    "missing_robot": ("gait: {steps: 3}\n", ["robot", "missing"]),
    "unknown_tasks": ("robot: paper24\ntasks: nosuch\n", ["tasks", "nosuch", "fjacobian"]),
    "bad_inline_task": (
        "robot: paper24\ntasks: {tasks: {head: {wieght: 1}}}\n",
        ["tasks.tasks.head.wieght", "'weight'"],
    ),
    "unknown_joint": (
        "robot: {name: paper24, limits: {l_kne: [0, 1]}}\n",
        ["robot.limits.l_kne", "'l_knee'"],
    ),
    "limits_reversed": (
        "robot: {name: paper24, limits: {l_knee: [1, 0]}}\n",
        ["robot.limits", "lower < upper"],
    ),
    "hold_knots": ("robot: paper24\ngait: {hold_knots: 14}\n", ["gait.hold_knots", "14", "knots_per_step"]),
    "bad_z_c": ("robot: paper24\ncom: {z_c: high}\n", ["com.z_c", "'high'", "from_home"]),
    "bad_solver_option": (
        "robot: paper24\nsolver: {name: rdls, options: {bogus: 1}}\n",
        ["solver.options", "bogus"],
    ),
    "robot_not_a_name_or_mapping": ("robot: 5\n", ["robot: got 5", "built-in robot name", "spec .yaml"]),
    "output_not_a_string_or_mapping": ("robot: paper24\noutput: 5\n", ["output: got 5", "directory"]),
    "gait_not_a_mapping": ("robot: paper24\ngait: 5\n", ["gait: got 5", "fields steps"]),
    "robot_spec_missing": (
        "robot: /nonexistent/robot.yaml\n",
        ["robot.name", "robot spec file not found", "/nonexistent/robot.yaml"],
    ),
    "inline_task_mask": (
        "robot: paper24\ntasks: {tasks: {left_hand: {mask: [0, 5]}}}\n",
        ["tasks.tasks.left_hand.mask: got [0, 5]", "0 to 2"],
    ),
    "inline_unknown_task": (
        "robot: paper24\ntasks: {tasks: {nosuchtask: {weight: 1}}}\n",
        ["tasks.tasks.nosuchtask: unknown task", "allowed:"],
    ),
    "frame_not_in_robot": (
        "robot: paper24\ntasks: {frames: {x: {frame: nosuchframe, type: position}}}\n",
        ["tasks.frames.x.frame: got 'nosuchframe'", "paper24"],
    ),
    "tiny_durations": (
        "robot: paper24\ngait: {single_support: 0.001, double_support: 0.001}\n",
        ["gait.single_support: got 0.001 s", "com.dt"],
    ),
    "duplicate_key_one_line": (
        "robot: paper24\ngait: {steps: 3, steps: 4}\n",
        ["duplicate key 'steps' at line 2, columns 8 and 18"],
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUTS))
def test_bad_input_is_one_line_exit_2(tmp_path, capsys, case):
    text, words = BAD_INPUTS[case]
    path = tmp_path / f"{case}.yaml"
    path.write_text(text)
    status = main(["run", str(path), "--out", str(tmp_path / "out"), "--quiet", "--no-figures"])
    err = capsys.readouterr().err
    assert status == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    assert str(path) in lines[0] and lines[0].startswith("qpgait: error: ")
    for word in words:
        assert word in lines[0], (word, lines[0])
    for internal in ("Section", "instance of", "Input should", "Value error"):
        assert internal not in lines[0], (internal, lines[0])
    assert not (tmp_path / "out").exists()


def test_missing_file(tmp_path, capsys):
    status = main(["run", str(tmp_path / "nope.yaml")])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1 and "not found" in err[0] and "nope.yaml" in err[0]


@pytest.mark.parametrize(
    "args, words",
    [
        (["--tolerance-mm", "-1"], ["tolerance_mm", "-1", "[1e-06, 1000] mm"]),
        (["--tolerance-mm", "nan"], ["tolerance_mm", "nan"]),
        (["--jacobian", "floating"], ["jacobian", "fjacobian", "conventional"]),
        (["--solver", "nosuch"], ["solver", "nosuch", "available"]),
        (["--max-steps", "0"], ["max_steps", ">= 1"]),
    ],
)
def test_bad_cli_overrides(tmp_path, capsys, args, words):
    status = main(["run", str(ROOT / "scenarios" / "paper24.yaml"), "--out", str(tmp_path), "--quiet", *args])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1
    for word in words:
        assert word in err[0]


def test_defaults_and_short_forms():
    sc = parse_scenario({"robot": "paper24", "solver": "rdls", "output": "somewhere"})
    assert isinstance(sc, Scenario)
    assert sc.robot.name == "paper24" and sc.robot.limits == {}
    assert sc.solver.name == "rdls" and sc.output.dir == "somewhere"
    assert sc.gait.steps == 9 and sc.gait.knots_per_step == 27 and sc.gait.hold_knots == 3
    assert sc.tolerance_mm == 0.2 and sc.tolerance_m == pytest.approx(2e-4)
    assert sc.com.z_c == "from_home" and sc.gait.step_width == "from_home"
    assert sc.tasks == "auto" and sc.max_updates_per_knot == 50 and sc.strict is False


def test_ints_accepted_for_floats_and_bools_rejected():
    sc = parse_scenario({"robot": "paper24", "gait": {"lift": 1, "step_width": 0.1}, "com": {"z_c": 0.25}})
    assert sc.gait.lift == 1.0 and sc.gait.step_width == 0.1 and sc.com.z_c == 0.25
    with pytest.raises(InputError, match="gait.steps"):
        parse_scenario({"robot": "paper24", "gait": {"steps": True}})
    with pytest.raises(InputError, match="gait.lift"):
        parse_scenario({"robot": "paper24", "gait": {"lift": "0.02"}})


def test_footholds_count_must_match_steps():
    with pytest.raises(InputError, match="one per step"):
        parse_scenario(
            {"robot": "paper24", "gait": {"steps": 2, "footholds": [{"side": "right", "x": 0, "y": 0}]}}
        )


def test_name_defaults_to_file_stem(tmp_path):
    path = tmp_path / "my_walk.yaml"
    path.write_text("robot: paper24\n")
    sc = load_scenario(path)
    assert sc.name == "my_walk" and sc.source == path.resolve() and sc.label == str(path)


@pytest.mark.parametrize("path", sorted((ROOT / "scenarios").glob("*.yaml")), ids=lambda p: p.stem)
def test_shipped_scenarios_validate(path):
    sc = load_scenario(path)
    assert sc.name == path.stem
    assert "#" in path.read_text()  # commented: a user's template


def test_tasks_auto_is_the_chapters_stack_on_paper24_and_humanoid_elsewhere():
    """`tasks: auto` (the default): the chapter's stack for the chapter's robot; the `humanoid`
    stack (light, unchecked hands and head) on any other, where the chapter's weight-1 hands and
    head make joints chatter (tests/test_walk.py)."""
    from qpgait.scenario.build import _load_stack
    from qpgait.scenario.schema import auto_stack

    assert auto_stack("paper24") == "fjacobian" and auto_stack("talos") == "humanoid"
    for robot, weight in (("paper24", 1.0), ("g1", 0.01)):
        sc = Scenario.model_validate({"robot": robot})
        stack, _where = _load_stack(sc, None)
        assert stack.tasks["head"].weight == weight


def test_an_inline_stack_on_a_shipped_base_changes_only_what_it_says(tmp_path):
    """`tasks: {base: humanoid, regularization: 1e-3, tasks: {head: {weight: 0.1}, right_hand: null}}`:
    the shipped stack with those fields changed (the head keeps `converge: false`), one task
    removed; a base that does not exist is one line naming tasks.base."""
    from qpgait.scenario.build import _load_stack

    sc = Scenario.model_validate({"robot": "talos", "tasks": {
        "base": "humanoid", "regularization": 1e-3,
        "tasks": {"head": {"weight": 0.1}, "right_hand": None},
    }})  # fmt: skip
    stack, where = _load_stack(sc, None)
    assert where == "inline on humanoid" and stack.regularization == 1e-3
    assert stack.tasks["head"].weight == 0.1 and stack.tasks["head"].converge is False
    assert "right_hand" not in stack.tasks and stack.tasks["com"].weight == 1000.0
    path = tmp_path / "s.yaml"
    path.write_text("robot: talos\ntasks: {base: humanoids}\n")
    with pytest.raises(InputError, match=r"tasks.base: got 'humanoids': no such task stack; did you mean"):
        load_scenario(path)
