"""Bounded, validated inputs: sizes with their bound and why, YAML bombs and duplicate keys,
extreme finite values, non-UTF-8 files, solver options by schema, the library API's own errors,
and ``compare --max-steps 1``."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pytest

import qpgait
from qpgait.cli import main
from qpgait.errors import InputError, ParameterError, QpgaitError, SolverError
from qpgait.yamlio import MAX_DEPTH, MAX_FILE_BYTES, load_yaml_file, load_yaml_text

ROOT = Path(__file__).resolve().parents[1]


def run_bad(tmp_path: Path, capsys, text: str | bytes, name: str = "s.yaml") -> str:
    """Run the scenario text; expect exit 2 with one line (returned), fast, nothing written."""
    path = tmp_path / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    t0 = time.perf_counter()
    status = main(["run", str(path), "--out", str(tmp_path / "out"), "--quiet", "--no-figures"])
    elapsed = time.perf_counter() - t0
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2, err
    assert len(err) == 1 and "Traceback" not in err[0], err
    assert elapsed < 5.0, elapsed
    assert not (tmp_path / "out").exists()
    return err[0]


# ----------------------------------------------------------------------------- sizes
@pytest.mark.parametrize(
    "text, words",
    [
        ("robot: paper24\ngait: {steps: 1000000}\n", ["gait.steps", "1000000", "1 to 1000"]),
        ("robot: paper24\ngait: {knots_per_step: 10000000}\n", ["gait.knots_per_step", "3 to 1000"]),
        ("robot: paper24\ngait: {steps: 900, knots_per_step: 900}\n", ["knots", "at most 20000"]),
        ("robot: paper24\ngait: {single_support: 1.0e+6}\n", ["gait.single_support", "[0.001, 60] s"]),
        ("robot: paper24\ngait: {start_standing: 1.0e+7}\n", ["gait.start_standing", "[0, 600] s"]),
        ("robot: paper24\ncom: {dt: 1.0e-7}\n", ["com.dt", "[0.0001, 0.1] s"]),
        ("robot: paper24\ncom: {horizon: 1.0e+6}\n", ["com.horizon", "[0.001, 10] s"]),
        ("robot: paper24\ncom: {horizon: 9.0, dt: 0.0005}\n", ["com.horizon", "preview samples", "10000"]),
        ("robot: paper24\ngait: {start_standing: 40, end_standing: 0, knots_per_step: 3, hold_knots: 1}\n"
         "com: {dt: 0.0001, horizon: 0.5}\n", ["com.dt", "preview-control samples", "400000"]),
        ("robot: paper24\ngait: {start_standing: 600, end_standing: 600}\n",
         ["gait.start_standing", "20000"]),
        ("robot: paper24\nmax_updates_per_knot: 100000\n", ["max_updates_per_knot", "1 to 1000"]),
        ("robot: paper24\ngait: {steps: 700}\nmax_updates_per_knot: 1000\n",
         ["max_updates_per_knot", "2000000"]),
    ],
)
def test_sizes_are_bounded_with_the_reason(tmp_path, capsys, text, words):
    line = run_bad(tmp_path, capsys, text)
    for word in words:
        assert word in line, (word, line)
    assert "(" in line  # the reason of the bound


@pytest.mark.parametrize(
    "field, section, value",
    [
        ("tension", "gait", "1.0e+300"), ("tension", "gait", "1.0e-300"), ("z_c", "com", "1.0e+300"),
        ("z_c", "com", "1.0e-300"), ("dt", "com", "1.0e-300"), ("g", "com", "1.0e+300"),
        ("g", "com", "1.0e-300"), ("weights", "com", "{zmp: 1.0e+300}"),
        ("weights", "com", "{jerk: 1.0e+300}"), ("weights", "com", "{jerk: 1.0e-300}"),
        ("lift", "gait", "1.0e+300"), ("step_length", "gait", "1.0e+300"),
        ("step_width", "gait", "1.0e-300"), ("offset", "com", "[1.0e+300, 0]"),
    ],
)
def test_extreme_finite_values_rejected_naming_field_and_range(tmp_path, capsys, field, section, value):
    line = run_bad(tmp_path, capsys, f"robot: paper24\n{section}: {{{field}: {value}}}\n")
    assert f"{section}.{field}" in line and "must be" in line and "[" in line, line


def test_extreme_task_weights_and_limits(tmp_path, capsys):
    line = run_bad(tmp_path, capsys, "robot: paper24\ntasks: {tasks: {com: {weight: 1.0e+300}}}\n")
    assert "tasks.tasks.com.weight" in line
    line = run_bad(tmp_path, capsys, "robot: {name: paper24, limits: {l_knee: [-1.0e+300, 1.0e+300]}}\n")
    assert "robot.limits" in line


# ----------------------------------------------------------------------------- YAML
def test_billion_laughs_fails_fast(tmp_path, capsys):
    lines = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for prev, cur in zip("abcdefgh", "bcdefghi"):
        lines.append(f"{cur}: &{cur} [" + ",".join([f"*{prev}"] * 9) + "]")
    text = "\n".join(lines) + "\nrobot: paper24\nname: *i\n"
    line = run_bad(tmp_path, capsys, text)
    assert "expands to more than" in line and "nodes" in line


def test_recursive_alias_and_deep_nesting(tmp_path, capsys):
    assert "recursive alias" in run_bad(tmp_path, capsys, "robot: paper24\nname: &a [*a]\n")
    deep = "robot: paper24\ndescription: " + "[" * 100_000 + "]" * 100_000 + "\n"
    line = run_bad(tmp_path, capsys, deep)
    assert f"deeper than {MAX_DEPTH} levels" in line


def test_duplicate_keys_name_key_and_both_lines(tmp_path, capsys):
    line = run_bad(tmp_path, capsys, "robot: paper24\ngait:\n  steps: 3\n  lift: 0.02\n  steps: 5\n")
    assert "duplicate key 'steps' at lines 3 and 5" in line
    assert load_yaml_text("a: &x {w: 1}\nb: {<<: *x, w: 2}\n") == {"a": {"w": 1}, "b": {"w": 2}}


def test_file_size_and_encoding(tmp_path, capsys):
    big = b"robot: paper24\n" + b"#" * (MAX_FILE_BYTES + 10) + b"\n"
    assert f"at most {MAX_FILE_BYTES} bytes" in run_bad(tmp_path, capsys, big)
    line = run_bad(tmp_path, capsys, b"robot: paper24\nname: caf\xe9\n")
    assert "not UTF-8" in line and "line 2" in line
    assert "integer of" in run_bad(tmp_path, capsys, "robot: paper24\ngait: {steps: " + "9" * 5000 + "}\n")
    assert "NUL" in run_bad(tmp_path, capsys, b"robot: paper24\x00\n")


def test_non_utf8_spec_and_task_stack(tmp_path, capsys):
    spec = tmp_path / "spec.yaml"
    spec.write_bytes(b"name: r\xff\n")
    line = run_bad(tmp_path, capsys, f"robot: {spec}\n")
    assert "spec.yaml" in line and "not UTF-8" in line
    stack = tmp_path / "stack.yaml"
    stack.write_bytes(b"tasks: {com: {weight: 1}}\n# \xe9\xe9\n")
    line = run_bad(tmp_path, capsys, f"robot: paper24\ntasks: {stack}\n")
    assert "stack.yaml" in line and "not UTF-8" in line
    stack.write_text("tasks: {com: {weight: 1}}\ntasks: {com: {weight: 2}}\n")
    assert "duplicate key 'tasks'" in run_bad(tmp_path, capsys, f"robot: paper24\ntasks: {stack}\n")


def test_nan_in_spec_extra_frames_rejected(tmp_path):
    src = (ROOT / "qpgait" / "robot" / "data" / "paper24.yaml").read_text()
    spec = tmp_path / "p.yaml"
    spec.write_text(src.replace("urdf: ", f"urdf: {ROOT / 'qpgait' / 'robot' / 'data'}/", 1)
                    + "\nextra_frames:\n  tip: {parent: base_link, xyz: [.nan, 0, 0]}\n")
    with pytest.raises(InputError, match=r"extra_frames\.tip\.xyz"):
        qpgait.load_robot(spec)


def test_loader_errors_are_input_errors(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_yaml_file(tmp_path / "none.yaml")
    with pytest.raises(InputError, match="directory"):
        load_yaml_file(tmp_path)


# ----------------------------------------------------------------------------- solver options
@pytest.mark.parametrize(
    "options, words",
    [
        ("{bogus: 1}",
         ["solver.options.bogus", "unknown option", "allowed:", "step_limit", "reuse_jacobian"]),
        ("{step_limit: .nan}", ["solver.options.step_limit", "nan", "1e-09"]),
        ("{step_limit: 0}", ["solver.options.step_limit", "got 0"]),
        ("{step_limit: -1}", ["solver.options.step_limit", "got -1"]),
        ("{step_limit: abc}", ["solver.options.step_limit", "'abc'", "number"]),
        ("{reuse_jacobian: 'false'}", ["solver.options.reuse_jacobian", "'false'", "boolean"]),
        ("{primal_tol: -1}", ["solver.options.primal_tol", "got -1"]),
        ("{step_limitt: 0.1}", ["did you mean 'step_limit'"]),
    ],
)
def test_solver_options_by_schema(tmp_path, capsys, options, words):
    line = run_bad(tmp_path, capsys, f"robot: paper24\nsolver: {{name: qp, options: {options}}}\n")
    for word in words:
        assert word in line, (word, line)


def test_solver_options_per_solver(tmp_path, capsys):
    text = "robot: paper24\nsolver: {name: rdls, options: {reuse_jacobian: true}}\n"
    line = run_bad(tmp_path, capsys, text)
    assert "allowed: alpha0, h_s, h_s_ratio, schedule, step_limit" in line
    line = run_bad(tmp_path, capsys, "robot: paper24\nsolver: {name: rdls, options: {schedule: cubic}}\n")
    assert "'squared'" in line
    from qpgait.ik import load_task_stack, make_solver

    robot = qpgait.load_robot("paper24")
    with pytest.raises(InputError, match="unknown option"):
        make_solver("dls", robot, load_task_stack("fjacobian"), {"alpha0": 1.0})
    ik = make_solver("qp", robot, load_task_stack("fjacobian"), {"reuse_jacobian": False, "step_limit": 0.5})
    assert ik.reuse_jacobian is False


def test_valid_options_still_run(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("robot: paper24\nsolver: {name: qp, options: {step_limit: 0.5, reuse_jacobian: false}}\n")
    out = tmp_path / "o"
    assert main(["run", str(path), "--out", str(out), "--quiet", "--no-figures", "--max-steps", "1"]) == 0
    assert json.loads((out / "summary.json").read_text())["solver_options"]["step_limit"] == 0.5


# ----------------------------------------------------------------------------- library API
def test_library_constructors_raise_qpgait_errors():
    from qpgait.gait import GaitParameters, PreviewController

    for kwargs in ({"step_length": "x"}, {"step_length": "1.5"}, {"steps": 10**7}, {"lift": 1e300},
                   {"single_support": None}, {"knots_per_step": 2.5}):
        with pytest.raises(ParameterError):
            GaitParameters(**kwargs)
    for kwargs in ({"R": 1e300}, {"Qe": 1e-300}, {"z_c": 1e300}, {"dt": 1e-300}, {"g": "9.81"},
                   {"preview_time": 1e6}):
        with pytest.raises(ParameterError):
            PreviewController(**{"dt": 0.005, "z_c": 0.8, **kwargs})


@pytest.fixture(scope="module")
def ik_setup():
    from qpgait.ik import load_task_stack
    from qpgait.scenario import load_scenario, prepare_run

    setup = prepare_run(load_scenario(ROOT / "scenarios" / "paper24.yaml"), max_steps=2)
    return setup, load_task_stack("fjacobian")


@pytest.mark.parametrize("solver", ["qp", "qp:daqp", "rdls", "pinv", "placo"])
def test_start_and_update_validate(ik_setup, solver):
    from qpgait.ik import make_solver
    from qpgait.walk.loop import HomeReference, knot_targets

    setup, stack = ik_setup
    robot = setup.robot
    ik = make_solver(solver, robot, stack)
    bad_starts = ((np.zeros(3), "left", np.eye(4)), (np.full(robot.nq, np.nan), "left", np.eye(4)),
                  (robot.q_home, "up", np.eye(4)), (robot.q_home, "left", np.eye(3)),
                  (robot.q_home, "left", np.full((4, 4), np.nan)))
    for q0, stance, T in bad_starts:
        with pytest.raises(QpgaitError):
            ik.start(q0, stance, T)
    knot = [k for k in setup.plan if not k.stationary][5]
    targets = knot_targets(knot, np.eye(4), HomeReference(robot, robot.q_home), None)
    targets = targets.replace(p_world_com=np.full(3, np.nan))
    ik.start(robot.q_home, knot.stance, knot.T_world_stance)
    with pytest.raises(SolverError):
        ik.update(targets)
    assert np.isfinite(ik.pose().q).all()


# ----------------------------------------------------------------------------- compare
def test_compare_max_steps_1_writes_its_outputs(tmp_path, capsys):
    out = tmp_path / "cmp"
    status = main(["compare", str(ROOT / "scenarios" / "paper24.yaml"), "--max-steps", "1",
                   "--out", str(out), "--quiet", "--repeat", "1", "--warmup-knots", "0",
                   "--solvers", "qp,rdls", "--sweep-solvers", "qp", "--tolerances-mm", "0.2,2"])
    assert status == 0, capsys.readouterr().err
    for name in ("comparison.json", "report.md", "report.html"):
        assert (out / name).is_file()
    data = json.loads((out / "comparison.json").read_text())
    assert all((out / p).is_file() for p in data["figures"].values())
    assert "fig11_12" in data["figures"]


# ----------------------------------------------------------------------------- the right field
def api_message(path: Path) -> str:
    """The one line the Python API raises for the scenario at ``path`` (as the CLI prints it)."""
    from qpgait.scenario import load_scenario, prepare_run

    with pytest.raises(InputError) as exc:
        prepare_run(load_scenario(path), max_steps=1)
    return f"qpgait: error: {exc.value}"


def same_as_api(tmp_path: Path, line: str) -> str:
    assert line == api_message(tmp_path / "s.yaml")
    for internal in ("Section", "instance of", "Input should", "Value error", "TaskSpec", "Traceback"):
        assert internal not in line, (internal, line)
    return line


@pytest.mark.parametrize(
    "tasks, words",
    [
        ("{frames: {x: {frame: nosuchframe, type: position}}}",
         ["tasks.frames.x.frame: got 'nosuchframe'", "not a frame of robot paper24", "l_hand", "l_sole"]),
        ("{tasks: {com: {}}, frames: {x: {frame: l_hnd}}}",
         ["tasks.frames.x.frame", "did you mean 'l_hand'"]),
        ("{tasks: {left_hand: {mask: [0, 5]}}}",
         ["tasks.tasks.left_hand.mask: got [0, 5]", "row indices from 0 to 2", "3 rows"]),
        ("{tasks: {swing_foot: {mask: []}}}", ["tasks.tasks.swing_foot.mask: got []", "from 0 to 5"]),
        ("{tasks: {lefthand: {weight: 1}}}",
         ["tasks.tasks.lefthand: unknown task 'lefthand'", "did you mean 'left_hand'", "posture"]),
        ("{tasks: {com: {}}, frames: {x: {frame: l_hand, type: pose, mask: [6]}}}",
         ["tasks.frames.x.mask: got [6]", "from 0 to 5", "a pose task has 6 rows"]),
        ("{frames: {com: {frame: l_hand}}}", ["tasks.frames.com: frame task name 'com'", "pick another"]),
        ("{tasks: {com: 5}}", ["tasks.tasks.com: got 5", "a mapping with the fields weight, priority"]),
    ],
)
def test_inline_task_errors_name_the_task_field(tmp_path, capsys, tasks, words):
    line = same_as_api(tmp_path, run_bad(tmp_path, capsys, f"robot: paper24\ntasks: {tasks}\n"))
    assert "solver.options" not in line and "tasks.tasks: got a mapping" not in line, line
    for word in words:
        assert word in line, (word, line)


def test_task_stack_file_errors_name_the_file_and_field(tmp_path, capsys):
    stack = tmp_path / "stack.yaml"
    for text, words in [
        ("tasks: {com: {}}\nframes: {x: {frame: nosuch}}\n", ["stack.yaml: frames.x.frame: got 'nosuch'"]),
        ("tasks: {left_hand: {mask: [0, 5]}}\n", ["stack.yaml: tasks.left_hand.mask: got [0, 5]"]),
        ("tasks: {bogus: {}}\n", ["stack.yaml: tasks.bogus: unknown task 'bogus'", "allowed:"]),
        ("tasks: {com: {wieght: 1}}\n", ["tasks.com.wieght", "did you mean 'weight'", "allowed:"]),
    ]:
        stack.write_text(text)
        line = same_as_api(tmp_path, run_bad(tmp_path, capsys, f"robot: paper24\ntasks: {stack}\n"))
        for word in words:
            assert word in line, (word, line)


def test_tiny_step_durations_blame_the_durations(tmp_path, capsys):
    text = "robot: paper24\ngait: {single_support: 0.001, double_support: 0.001}\n"
    line = same_as_api(tmp_path, run_bad(tmp_path, capsys, text))
    assert "gait.single_support: got 0.001 s" in line and "com.dt = 0.005 s" in line, line
    assert "gait.double_support = 0.001 s" in line and "start_standing" not in line, line
    line = run_bad(tmp_path, capsys, "robot: paper24\ngait: {double_support: 0.002}\n")
    assert "gait.double_support: got 0.002 s" in line and "single_support" not in line, line
    # many standing knots from a fine knot spacing: the knot count names its terms
    text = "robot: paper24\ngait: {single_support: 0.01, double_support: 0.01, knots_per_step: 1000}\n"
    line = same_as_api(tmp_path, run_bad(tmp_path, capsys, text))
    for word in ("gait.knots_per_step: got 1000", "9000 knots", "100000 standing knots", "0.02 ms",
                 "at most 20000"):
        assert word in line, (word, line)


def test_robot_spec_path_not_found(tmp_path, capsys):
    line = same_as_api(tmp_path, run_bad(tmp_path, capsys, "robot: /nonexistent/robot.yaml\n"))
    assert "robot.name: got '/nonexistent/robot.yaml'; robot spec file not found" in line, line
    assert "unknown robot" not in line and "paper24" in line
    line = same_as_api(tmp_path, run_bad(tmp_path, capsys, "robot: sub/robot.yml\n"))
    assert "robot spec file not found" in line and str(tmp_path / "sub" / "robot.yml") in line, line
    assert "next to the scenario file" in line
    (tmp_path / "dir.yaml").mkdir()
    line = same_as_api(tmp_path, run_bad(tmp_path, capsys, "robot: dir.yaml\n"))
    assert "is not a file" in line, line
    line = same_as_api(tmp_path, run_bad(tmp_path, capsys, "robot: paper42\n"))
    assert "unknown robot; did you mean 'paper24'" in line, line


@pytest.mark.parametrize(
    "text, words",
    [
        ("robot: 5\n", ["robot: got 5", "a built-in robot name (g1, paper24, talos)", "robot spec .yaml",
                        "a mapping with the fields name and limits"]),
        ("robot: paper24\noutput: 5\n", ["output: got 5", "an output directory (text)", "dir and figures"]),
        ("robot: paper24\ngait: 5\n", ["gait: got 5", "a mapping with the fields steps, step_length"]),
        ("robot: paper24\nsolver: [qp]\n", ["solver: got ['qp']", "a solver name (qp", "name and options"]),
        ("robot: paper24\ntasks: 5\n", ["tasks: got 5", "fjacobian", "task stack .yaml", "inline stack"]),
        ("robot: paper24\ncom: {weights: 5}\n", ["com.weights: got 5", "fields zmp, jerk"]),
        ("robot: paper24\ngait: {footholds: [5]}\n", ["gait.footholds[0]: got 5", "side, x, y, yaw"]),
        ("robot: {name: paper24, limits: 5}\n", ["robot.limits: got 5", "joint: [lower, upper]"]),
        ("robot: {nme: paper24}\n", ["robot.nme: unknown field 'nme'; did you mean 'name'"]),
    ],
)
def test_wrong_types_say_what_is_allowed_without_class_names(tmp_path, capsys, text, words):
    line = same_as_api(tmp_path, run_bad(tmp_path, capsys, text))
    for word in words:
        assert word in line, (word, line)


def test_duplicate_keys_on_one_line_name_the_columns(tmp_path, capsys):
    line = run_bad(tmp_path, capsys, "robot: paper24\ngait: {steps: 3, steps: 4}\n")
    assert "duplicate key 'steps' at line 2, columns 8 and 18" in line, line
    with pytest.raises(InputError, match="at line 1, columns 2 and 8"):
        load_yaml_text("{a: 1, a: 2}")


def test_robot_spec_unknown_field_as_in_scenarios(tmp_path, capsys):
    src = (ROOT / "qpgait" / "robot" / "data" / "paper24.yaml").read_text()
    spec = tmp_path / "spec.yaml"
    base = src.replace("urdf: ", f"urdf: {ROOT / 'qpgait' / 'robot' / 'data'}/", 1)
    spec.write_text(base + "\nfooo: 1\n")
    line = run_bad(tmp_path, capsys, f"robot: {spec}\n")
    assert f"{spec}: fooo: unknown field 'fooo' (allowed: description, extra_frames" in line, line
    spec.write_text(base + "\nlimts: {}\n")
    line = run_bad(tmp_path, capsys, f"robot: {spec}\n")
    assert "limts: unknown field 'limts'; did you mean 'limits'?" in line, line
    with pytest.raises(InputError, match="limts: unknown field 'limts'; did you mean 'limits'"):
        qpgait.load_robot(spec)
    spec.write_text(base + "\nextra_frames: {tip: 5}\n")
    with pytest.raises(InputError, match=r"extra_frames\.tip: got 5; must be a mapping with the fields par"):
        qpgait.load_robot(spec)
