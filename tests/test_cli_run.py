"""``qpgait run`` end to end through :func:`qpgait.cli.main`: every shipped scenario, the chapter's
figures on paper24, exit statuses, partial results (unreachable, strict, Ctrl-C)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from qpgait.cli import main
from qpgait.report.figures import FIGURE_FILES

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
DATA_FILES = ("summary.json", "knots.csv", "joints.csv", "updates.csv", "plan.json")


def run(tmp: Path, scenario: str | Path, *extra: str) -> tuple[int, dict | None]:
    """Run the CLI quietly into ``tmp``; returns (exit status, summary or None)."""
    status = main(["run", str(scenario), "--out", str(tmp), "--quiet", *extra])
    summary = tmp / "summary.json"
    return status, json.loads(summary.read_text()) if summary.is_file() else None


def verdict_of(stdout: str) -> tuple[str, list[str]]:
    """(the verdict's head line, its indented detail lines) from ``qpgait run``'s stdout."""
    lines = stdout.rstrip().splitlines()
    k = len(lines) - 1
    while k > 0 and lines[k].startswith("  "):
        k -= 1
    return lines[k], [line.strip() for line in lines[k + 1 :]]


@pytest.fixture(scope="module")
def paper24_qp(tmp_path_factory) -> tuple[int, dict, Path]:
    out = tmp_path_factory.mktemp("paper24_qp")
    status, summary = run(out, SCENARIOS / "paper24.yaml", "--chapter")
    return status, summary, out


@pytest.fixture(scope="module")
def paper24_balanced(tmp_path_factory) -> tuple[int, dict, Path]:
    """The default run: standing knots, smooth swing, second preview stage, velocity bounds."""
    out = tmp_path_factory.mktemp("paper24_balanced")
    status, summary = run(out, SCENARIOS / "paper24.yaml")
    return status, summary, out


@pytest.fixture(scope="module")
def paper24_rdls(tmp_path_factory) -> dict[str, dict]:
    out = {}
    for kind in ("fjacobian", "conventional"):
        d = tmp_path_factory.mktemp(f"paper24_rdls_{kind}")
        status, summary = run(
            d, SCENARIOS / "paper24.yaml", "--solver", "rdls", "--jacobian", kind, "--no-figures", "--chapter"
        )
        assert status == 0
        out[kind] = summary
    return out


SUMMARY_FIELDS = (
    "scenario",
    "robot",
    "dof",
    "solver",
    "jacobian",
    "tolerance_m",
    "steps",
    "knots",
    "moving_knots",
    "iterations_total",
    "iterations_per_step",
    "iterations_per_knot_max",
    "compute_time_s",
    "compute_time_per_step_s",
    "time_per_update_s",
    "plan_time_s",
    "max_error_m",
    "failed_knots",
    "joint_limit_violations",
    "max_limit_violation_rad",
    "stance_drift_max_m",
    "distance_walked_m",
    "versions",
    "robot_source",
    "limits_overrides",
)


def test_paper24_qp_summary_and_files(paper24_qp):
    status, s, out = paper24_qp
    assert status == 0
    for key in SUMMARY_FIELDS:
        assert key in s, key
    assert s["scenario"] == "paper24" and s["robot"] == "paper24" and s["dof"] == 24
    assert s["robot_source"] == "paper24" and s["limits_overrides"] == {}
    assert s["steps"] == 9 and s["knots"] == 243 and s["moving_knots"] == 189
    assert s["tolerance_m"] == pytest.approx(2e-4)
    assert s["failed_knots"] == [] and s["ok"] is True
    assert s["iterations_per_moving_knot"] <= 1.1
    assert s["joint_limit_violations"] == 0
    assert s["distance_walked_m"][0] == pytest.approx(-0.4, abs=1e-3)
    assert abs(s["distance_walked_m"][1]) < 1e-3
    assert len(s["iterations_per_step"]) == 9 and sum(s["iterations_per_step"]) == s["iterations_total"]
    assert len(s["compute_time_per_step_s"]) == 9
    assert 0 < s["compute_time_s"] < 5.0 and s["plan_time_s"] > 0
    assert max(s["max_error_m"].values()) <= 2e-4 + 1e-12
    for key in ("qpgait", "pin", "placo", "qpsolvers", "backend", "numpy", "python"):
        assert s["versions"][key], key
    assert s["versions"]["backend"]["name"] == "daqp"
    for name in DATA_FILES + tuple(FIGURE_FILES.values()):
        path = out / name
        assert path.is_file() and path.stat().st_size > 1000, name
    for name in FIGURE_FILES.values():
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


BALANCE_FIELDS = (
    "zmp_error_max_m",
    "zmp_margin_min_m",
    "zmp_margin_single_support_min_m",
    "velocity_limit_ratio_max",
    "torque_limit_ratio_max",
    "friction_required_max",
    "com_speed_first_m_s",
    "com_speed_last_m_s",
    "second_stage_passes",
    "balanced",
)


def test_paper24_balanced_run(paper24_balanced, capsys):
    """The default paper24 run meets the balance goals and reports them (summary, CSV, figure)."""
    status, s, out = paper24_balanced
    assert status == 0 and s["ok"] is True and s["failed_knots"] == []
    for key in BALANCE_FIELDS:
        assert key in s, key
    assert s["balanced"] is True and s["tipping_steps"] == []
    assert s["zmp_error_max_m"] <= 0.005  # the multibody ZMP follows the reference (goal 5 mm)
    near = s["swing_near_floor"]  # each swing sole within 5 mm of the floor <= 8 % of its swing
    assert near["height_m"] == 0.005 and len(near["after_liftoff_s"]) == len(near["before_touchdown_s"]) == 9
    for end in ("after_liftoff", "before_touchdown"):
        assert 0 < near[f"{end}_fraction_max"] <= 0.08
    assert max(near["after_liftoff_s"]) == pytest.approx(near["after_liftoff_fraction_max"] * 0.42)
    assert s["zmp_margin_single_support_min_m"] >= 0.020
    assert s["com_speed_first_m_s"] <= 0.02 and s["com_speed_last_m_s"] <= 0.02
    assert s["velocity_limit_ratio_max"] <= 1.0 and s["torque_limit_ratio_max"] <= 1.0
    passes = s["second_stage_passes"]
    assert passes[0]["index"] == 0 and len(passes) >= 2
    assert passes[0]["zmp_error_max_m"] > s["zmp_error_max_m"]  # the second stage did the work
    assert sum(p["kept"] for p in passes) == 1
    with (out / "balance.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == s["files"]["balance.csv"] > 1000
    assert max(float(r["zmp_error_m"]) for r in rows) == pytest.approx(s["zmp_error_max_m"], rel=1e-4)
    assert (out / "balance.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # standing knots: the run starts at t = 0 at home and ends at rest
    with (out / "knots.csv").open() as fh:
        knots = list(csv.DictReader(fh))
    assert float(knots[0]["time"]) == 0.0 and len(knots) == s["knots"] > 243
    assert s["distance_walked_m"][0] == pytest.approx(-0.4, abs=1e-3)


def test_chapter_mode_keeps_the_chapter_counts_and_reports_balance(paper24_qp):
    _, s, _ = paper24_qp
    assert s["knots"] == 243 and s["second_stage_passes"] == []
    assert s["gait"]["swing_timing"] == "linear" and s["gait"]["standing_knots"] is False
    assert s["zmp_error_max_m"] > 0.01  # the cart-table plan as the chapter makes it: 20 mm off


def test_paper24_csv_and_plan(paper24_qp):
    _, s, out = paper24_qp
    with (out / "knots.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 243
    assert {
        "index",
        "step",
        "knot",
        "time",
        "stance",
        "updates",
        "error_swing_foot_m",
        "target_swing_x_m",
        "build_time_s",
        "solve_time_s",
    } <= set(rows[0])
    assert sum(int(r["updates"]) for r in rows) == s["iterations_total"]
    with (out / "updates.csv").open() as fh:
        updates = list(csv.DictReader(fh))
    assert sum(int(u["update"]) > 0 for u in updates) == s["iterations_total"]
    assert len(updates) == 243 + s["iterations_total"]
    with (out / "joints.csv").open() as fh:
        header = next(csv.reader(fh))
    assert header[:5] == ["index", "step", "knot", "time", "stance"] and len(header) == 5 + 24
    plan = json.loads((out / "plan.json").read_text())
    assert len(plan["footholds"]) == 2 + 9
    assert {"side", "x", "y", "yaw"} <= set(plan["footholds"][0])
    assert plan["footholds"][-1]["x"] == pytest.approx(-0.4)
    assert len(plan["knots"]["time"]) == 243 and len(plan["knots"]["zmp_ref"]) == 243
    assert len(plan["knots"]["swing_target"][0]) == 3 and len(plan["knots"]["com_target"][0]) == 3
    assert 10 < len(plan["trace"]["t"]) <= 2000 and len(plan["trace"]["com"]) == len(plan["trace"]["t"])


def test_paper24_stdout_table_and_verdict(tmp_path, capsys):
    status = main(
        ["run", str(SCENARIOS / "paper24.yaml"), "--out", str(tmp_path), "--no-figures", "--max-steps", "2"]
    )
    assert status == 0
    cap = capsys.readouterr()
    lines = cap.out.strip().splitlines()
    head, details = verdict_of(cap.out)
    assert head.startswith("OK: paper24") and head.endswith(f"results in {tmp_path}")
    assert details[0].startswith("IK: ") and details[1].startswith("balance: multibody ZMP within")
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["verdict"] == head and summary["verdict_details"] == details
    assert any(line.split()[:1] == ["1"] for line in lines) and any(line.startswith(" all") for line in lines)
    assert "step 2/2" in cap.err  # progress on stderr


def test_paper24_rdls_fjacobian_vs_conventional(paper24_rdls):
    f, c = paper24_rdls["fjacobian"], paper24_rdls["conventional"]
    assert f["jacobian"] == "fjacobian" and c["jacobian"] == "conventional"
    assert f["failed_knots"] == [] and c["failed_knots"] == []
    assert f["iterations_per_moving_knot"] <= 1.1
    assert c["iterations_per_moving_knot"] >= 2 * f["iterations_per_moving_knot"]
    assert c["iterations_total"] >= 2 * f["iterations_total"]
    assert f["versions"]["backend"]["name"] == "numpy"


def test_paper24_turn(tmp_path):
    status, s = run(tmp_path, SCENARIOS / "paper24_turn.yaml", "--no-figures")
    assert status == 0 and s["failed_knots"] == []
    assert s["iterations_per_moving_knot"] <= 1.5  # smooth x, y timing: 1.5x faster mid-swing
    assert s["zmp_error_max_m"] <= 0.005 and s["balanced"] is True
    plan = json.loads((tmp_path / "plan.json").read_text())
    assert plan["footholds"][-1]["yaw"] == pytest.approx(0.8)
    assert s["distance_walked_m"][1] < -0.1  # an arc, not a line


@pytest.mark.parametrize("name, leg, step", [("talos_walk", 0.812, 0.146), ("g1_walk", 0.676, 0.118)])
def test_big_robots_shortened(tmp_path, name, leg, step):
    status, s = run(tmp_path, SCENARIOS / f"{name}.yaml", "--max-steps", "2", "--no-figures")
    assert status == 0, s["failed_knots"]
    assert s["steps"] == 2 and s["failed_knots"] == [] and s["joint_limit_violations"] == 0
    assert s["iterations_per_moving_knot"] <= 1.1
    assert s["leg_length_m"] == pytest.approx(leg, abs=1e-3)
    assert s["distance_walked_m"][0] == pytest.approx(step, rel=0.02)  # one regular advance


def test_talos_thinned_walk_shortened(tmp_path):
    """27 knots per step on Talos (the peers' benchmark walk): ~14 mm per knot, still converges."""
    status, s = run(tmp_path, SCENARIOS / "talos_thin.yaml", "--max-steps", "2", "--no-figures", "--chapter")
    assert status == 0, s["failed_knots"]
    assert s["knots"] == 2 * 27 and s["joint_limit_violations"] == 0
    assert 1.0 <= s["iterations_per_moving_knot"] <= 2.0


def test_g1_turn_shortened(tmp_path):
    """The G1 turning 15 degrees a step (its whole walk is replayed in tests/test_balance.py)."""
    status, s = run(tmp_path, SCENARIOS / "g1_turn.yaml", "--max-steps", "3", "--no-figures")
    assert status == 0 and s["failed_knots"] == [] and s["joint_limit_violations"] == 0
    assert s["iterations_per_moving_knot"] <= 1.0
    plan = json.loads((tmp_path / "plan.json").read_text())
    assert plan["footholds"][-1]["yaw"] == pytest.approx(2 * 0.2618, abs=1e-6)


def test_every_shipped_scenario_is_tested():
    shipped = {p.stem for p in SCENARIOS.glob("*.yaml")}
    assert shipped == {"paper24", "paper24_turn", "talos_walk", "talos_thin", "g1_walk", "g1_turn"}


def _write(tmp: Path, text: str) -> Path:
    path = tmp / "scenario.yaml"
    path.write_text(text)
    return path


def test_unreachable_walk_runs_to_the_end(tmp_path, capsys):
    sc = _write(tmp_path, "robot: paper24\ngait: {steps: 2, step_length: -2.81}\nmax_updates_per_knot: 5\n")
    status, s = run(tmp_path / "out", sc, "--no-figures")
    assert status == 1
    assert s["knots"] > 54 and s["knots_solved"] == s["knots"] and s["complete"] is True
    assert len(s["failed_knots"]) > 10 and s["iterations_per_knot_max"] == 5
    for name in DATA_FILES:
        assert (tmp_path / "out" / name).is_file()
    assert verdict_of(capsys.readouterr().out)[0].startswith("FAILED")


def test_strict_stops_early_but_writes(tmp_path, capsys):
    sc = _write(tmp_path, "robot: paper24\ngait: {steps: 2, step_length: -2.81}\nmax_updates_per_knot: 5\n")
    status, s = run(tmp_path / "out", sc, "--strict")
    assert status == 1
    assert s["stopped"].startswith("strict") and s["knots_solved"] < s["knots"]
    for name in DATA_FILES + tuple(FIGURE_FILES.values()):
        assert (tmp_path / "out" / name).is_file(), name
    assert "STOPPED" in capsys.readouterr().out


def test_ctrl_c_writes_partial_results(tmp_path, monkeypatch, capsys):
    """A KeyboardInterrupt in the middle of the walk: partial results written, exit 130."""
    import qpgait.scenario.build as build

    real = build.make_solver

    def interrupting(*args, **kwargs):
        ik = real(*args, **kwargs)
        update, calls = ik.update, [0]

        def update_then_interrupt(targets):
            calls[0] += 1
            if calls[0] > 40:
                raise KeyboardInterrupt
            return update(targets)

        ik.update = update_then_interrupt
        return ik

    monkeypatch.setattr(build, "make_solver", interrupting)
    status, s = run(tmp_path, SCENARIOS / "paper24.yaml", "--no-figures")
    assert status == 130
    assert s["stopped"] == "interrupted" and 0 < s["knots_solved"] < s["knots"]
    with (tmp_path / "joints.csv").open() as fh:
        assert len(list(csv.reader(fh))) == 1 + s["knots_solved"]
    assert verdict_of(capsys.readouterr().out)[0].startswith("INTERRUPTED")


def test_html_flag(tmp_path, capsys):
    status, _ = run(tmp_path, SCENARIOS / "paper24.yaml", "--max-steps", "1", "--no-figures", "--html")
    assert status == 0
    cap = capsys.readouterr()
    assert "viewer:" in cap.out or "--html" in cap.err


def test_default_out_dir(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    status = main(
        [
            "run",
            str(SCENARIOS / "paper24.yaml"),
            "--quiet",
            "--no-figures",
            "--max-steps",
            "1",
            "--solver",
            "rdls",
            "--jacobian",
            "conventional",
        ]
    )
    assert status == 0
    assert (tmp_path / "runs" / "paper24-rdls-conventional" / "summary.json").is_file()


@pytest.mark.parametrize(
    "argv",
    [
        ["run", "scenarios/paper24.yaml", "--tolerance-mm", "abc"],
        ["run"],
        ["simulate", "--online", "scenarios/paper24.yaml", "--mode", "bogus"],
        ["no-such-command"],
    ],
)
def test_usage_errors_are_one_line_and_exit_2(argv, capsys):
    """argparse's own errors (a value of the wrong type, a missing argument, an unknown choice or
    command) follow the bad-input rule too: one line on stderr, exit status 2."""
    with pytest.raises(SystemExit) as stop:
        main(argv)
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "error:" in err[0] and "-h)" in err[0]


def test_python_dash_m_qpgait_is_the_command():
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "qpgait", "--version"], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.startswith("qpgait ")


def test_a_stalled_knot_says_so_in_the_verdict(tmp_path, capsys):
    """A checked task the robot cannot meet (G1's head point: no neck) stalls its knots; the
    verdict's first failure reads "stalled at ... after N updates", not only the error left, on a
    line of its own below the short head line."""
    text = (SCENARIOS / "g1_walk.yaml").read_text(encoding="utf-8")
    head_task = "head: {weight: 1.0e-3, converge: false}"
    checked = text.replace(head_task, head_task.replace("false", "true"))
    assert checked != text
    scenario = tmp_path / "g1_head_checked.yaml"
    scenario.write_text(checked, encoding="utf-8")
    status, s = run(tmp_path / "out", scenario, "--max-steps", "1", "--no-figures")
    head, details = verdict_of(capsys.readouterr().out)
    assert status == 1 and head.startswith("FAILED: ")
    assert "stalled" not in head.replace(str(tmp_path), "")
    assert len(head) - len(str(tmp_path)) < 150  # the reason is on a line of its own
    first = next(d for d in details if d.startswith("first failed knot: "))
    assert "stalled at" in first and "updates (the same error update after update" in first
    assert s["verdict"] == head and first in s["verdict_details"]
    assert s["iterations_per_knot_max"] < 50


def test_every_command_prints_its_paths_the_same_way(tmp_path, monkeypatch, capsys):
    """run, view and stream print result paths by one rule: relative to the current directory
    when inside it (the default runs/... directories), absolute otherwise (run printed absolute
    paths, simulate, view and stream relative ones)."""
    from qpgait.display import display_path

    scenario = SCENARIOS / "paper24.yaml"
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    assert main(["run", str(scenario), "--max-steps", "1", "--no-figures", "--quiet"]) == 0
    assert verdict_of(capsys.readouterr().out)[0].endswith("; results in runs/paper24-qp-fjacobian")
    assert main(["view", "runs/paper24-qp-fjacobian", "--max-triangles", "2000"]) == 0
    assert capsys.readouterr().out.startswith("wrote runs/paper24-qp-fjacobian/walk.html (")
    cmds = work / "c.yaml"
    cmds.write_text("events:\n  - {t: 0.0, start: true, vx: -0.05}\n  - {t: 0.6, stop: true}\n")
    assert main(["stream", str(scenario), "--commands", "c.yaml", "--no-figures"]) == 0
    assert capsys.readouterr().out.rstrip().endswith("; results in runs/paper24-stream")
    outside = tmp_path / "elsewhere"  # outside the current directory: absolute, whatever was typed
    quick = ["--max-steps", "1", "--no-figures", "--quiet"]
    assert main(["run", str(scenario), *quick, "--out", "../elsewhere"]) == 0
    assert verdict_of(capsys.readouterr().out)[0].endswith(f"; results in {outside}")
    assert display_path(work) == "." and display_path("a/../b") == "b"


def _help(capsys, *command: str) -> str:
    with pytest.raises(SystemExit) as exc:
        main([*command, "--help"])
    assert exc.value.code == 0
    return " ".join(capsys.readouterr().out.split())  # argparse's line wrapping undone


def test_help_says_what_the_commands_do(capsys):
    """The exit statuses run really has, the defaults that stream and simulate really use."""
    run_help = _help(capsys, "run")
    for status in ("0 every knot", "1 some knots failed", "not balanced", "2 bad input", "3 an internal",
                   "130 interrupted", "143 terminated"):  # fmt: skip
        assert status in run_help, status
    stream_help = _help(capsys, "stream")
    assert "--mode {tick,knots}" in stream_help and "knots (the default)" in stream_help
    assert "default: RUN; with --online: runs/<scenario>-sim-online" in _help(capsys, "simulate")


def test_typos_are_named_with_the_nearest_name(capsys):
    """A mistyped robot subcommand is named (not its argument), a mistyped option gets the nearest one."""
    assert main(["robot", "chek", "g1"]) == 2
    err = capsys.readouterr().err
    assert "'chek' is not a subcommand" in err and "did you mean 'qpgait robot check'?" in err
    with pytest.raises(SystemExit) as exc:
        main(["run", str(SCENARIOS / "paper24.yaml"), "--solvr", "qp"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("qpgait run: error: unrecognized arguments: --solvr qp")
    assert len(err.splitlines()) == 1
    assert "--solvr: did you mean --solver?" in err and "(usage: qpgait run -h)" in err
    with pytest.raises(SystemExit):
        main(["view", "x", "--max-triangls=5", "--zzz"])
    err = capsys.readouterr().err
    assert "--max-triangls: did you mean --max-triangles?" in err and "--zzz:" not in err
