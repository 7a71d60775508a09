"""``qpgait bench --scaling`` (cost per update vs DOF) and ``qpgait bench --second-stage``.

Walks are shortened to 1–2 steps and 1 round; nothing here asserts speed (shared machines drift),
only the structure and the properties every measurement must have."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from qpgait.cli import main
from qpgait.report.bench import OK
from qpgait.report.cli import load_setup
from qpgait.report.scaling import (
    SCALING_ROBOTS,
    fit_exponent,
    scaling,
    scaling_csv,
    scaling_table,
    write_scaling_figure,
)
from qpgait.report.second_stage_bench import second_stage_bench
from qpgait.scenario import prepare_run
from qpgait.scenario.schema import load_scenario

ROOT = Path(__file__).resolve().parents[1]
PAPER24 = ROOT / "scenarios" / "paper24.yaml"


@pytest.fixture(scope="module")
def two_robots():
    # paper24 as it ships, and Talos with its grippers unlocked (a variant built by the module)
    return scaling(["paper24", "talos_grippers"], repeat=1, max_steps=1, warmup_knots=2)


def test_scaling_rows_and_fit(two_robots):
    data = two_robots
    assert [r["key"] for r in data["robots"]] == ["paper24", "talos_grippers"]
    dof = {r["key"]: r["dof"] for r in data["robots"]}
    assert dof == {"paper24": 24, "talos_grippers": 32}  # Talos's 30 + its two grippers
    grippers = data["robots"][1]
    assert grippers["spec"]["locked"] == [] and grippers["variant"] == "talos_grippers"
    assert -1.05 < grippers["spec"]["home"]["gripper_left_joint"] < 0  # moved off its limit at 0
    for r in data["robots"]:
        assert r["status"] == OK, r["message"]
        assert r["knots"] > 0
        assert set(r["solvers"]) == {"qp", "placo"}
        for p in r["solvers"].values():
            assert p["status"] == OK and p["runs"] == 1 and p["failed_knots"] == 0
            assert p["updates"] >= r["knots"]  # at least one update per knot
            assert p["time_per_update_s"] > 0
            assert p["time_per_update_min_s"] <= p["time_per_update_s"] <= p["time_per_update_max_s"]
            assert p["update_call_s"] < p["time_per_update_s"]  # a full update includes the call
    for solver, fit in data["fits"].items():
        assert fit["points"] == 2 and fit["robots"] == ["paper24", "talos_grippers"], solver
        assert math.isfinite(fit["exponent"]) and fit["prefactor_s"] > 0
        assert fit["dof_range"] == [24, 32]
        assert fit["at_most_linear"] == (fit["exponent"] <= 1)
        # the power law goes through both points (two points: an exact fit)
        for r in data["robots"]:
            t = r["solvers"][solver]["time_per_update_s"]
            assert fit["prefactor_s"] * r["dof"] ** fit["exponent"] == pytest.approx(t, rel=1e-9)
    assert data["families"] == {}  # no family with two DOF counts among these two robots
    assert data["settings"]["repeat"] == 1 and data["settings"]["max_steps"] == 1
    assert data["environment"]["settings"]["solvers"] == ["qp", "placo"]
    json.dumps(data, allow_nan=False)  # JSON-ready


def test_scaling_outputs(two_robots, tmp_path):
    data = two_robots
    headers, rows = scaling_table(data)
    assert headers[:3] == ["robot", "DOF", "knots"] and "qp / placo" in headers
    assert [r[:2] for r in rows] == [["paper24", "24"], ["talos_grippers", "32"]]
    lines = scaling_csv(data).splitlines()
    assert len(lines) == 1 + 2 * 2  # header + robots × solvers
    assert lines[1].startswith("paper24,paper24,paper24,24,")
    png = write_scaling_figure(data, tmp_path / "scaling.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_fit_exponent_recovers_a_power_law():
    dof = [13, 24, 30, 44, 55]
    fit = fit_exponent(dof, [2e-6 * d**0.8 for d in dof])
    assert fit["exponent"] == pytest.approx(0.8) and fit["prefactor_s"] == pytest.approx(2e-6)
    assert fit["at_most_linear"] and fit["at_most_linear_95"]
    assert fit["ci95"][0] == pytest.approx(0.8) and fit["ci95"][1] == pytest.approx(0.8)
    steep = fit_exponent(dof, [1e-7 * d**1.5 * (1.1 if i % 2 else 0.9) for i, d in enumerate(dof)])
    assert 1.2 < steep["exponent"] < 1.8 and not steep["at_most_linear"]
    assert steep["ci95"][0] < steep["exponent"] < steep["ci95"][1]
    assert fit_exponent([30], [1e-5])["exponent"] is None
    assert fit_exponent([30, 30], [1e-5, 2e-5])["exponent"] is None  # one DOF count: no slope


def test_scaling_robots_are_distinct_and_span_the_range():
    keys = [r.key for r in SCALING_ROBOTS]
    assert len(keys) == len(set(keys))
    assert {"paper24", "g1", "talos", "talos_grippers"} <= set(keys)


@pytest.mark.parametrize(
    "argv, word",
    [
        (["bench", "--scaling", "--robots", "paper24,nosuchrobot"], "nosuchrobot"),
        (["bench", "--scaling", "--repeat", "0"], "--repeat"),
        (["bench", "--scaling", "--max-steps", "0"], "--max-steps"),
        (["bench", "--scaling", "--solvers", "qp,nosuchsolver"], "nosuchsolver"),
        (["bench", "--scaling", str(PAPER24)], "--scaling"),
        (["bench", "--scaling", "--second-stage"], "--second-stage"),
        (["bench", "--robots", "paper24"], "--robots"),
        (["bench", "--online", "--second-stage"], "--second-stage"),
    ],
)
def test_cli_bad_input_is_one_line_exit_2(argv, word, capsys, tmp_path):
    out = tmp_path / "out"
    assert main([*argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and word in err, err
    assert not out.exists()  # nothing created before the input is checked


def test_cli_scaling(tmp_path, capsys):
    out = tmp_path / "scaling"
    status = main(["bench", "--scaling", "--robots", "paper24,talos", "--repeat", "1", "--max-steps", "1",
                   "--warmup-knots", "2", "--out", str(out), "--quiet"])
    assert status == 0
    text = capsys.readouterr().out
    assert "paper24" in text and "qp: time per update ∝ DOF^" in text
    data = json.loads((out / "scaling.json").read_text())
    assert [r["dof"] for r in data["robots"]] == [24, 30]
    assert (out / "scaling.csv").read_text().count("\n") == 5
    assert (out / "scaling.png").stat().st_size > 0


def _check_second_stage(e: dict, knots: int) -> None:
    assert e["enabled"] and e["status"] == OK and e["knots"] == knots
    assert 1 <= e["passes"] <= e["max_passes"] and e["corrections"] == e["passes"] - 1
    assert 0 <= e["kept_pass"] < e["passes"]
    assert e["solve_time_s"] > 0 and e["analysis_time_s"] > 0 and e["correction_time_s"] >= 0
    sp = e["pass_time_rounds_s"]
    assert sp["min"] <= sp["median"] <= sp["max"]
    assert e["pass_time_s"] > 0
    assert e["second_stage_total_s"] >= e["pass_time_s"]  # every pass, at least one
    assert e["run_total_s"] >= e["second_stage_total_s"]  # the run adds its final analysis
    assert len(e["pass_rows"]) == e["passes"]
    assert [p["index"] for p in e["pass_rows"]] == list(range(e["passes"]))
    assert sum(p["kept"] for p in e["pass_rows"]) == 1
    assert e["zmp_error_max_kept_m"] <= e["zmp_error_max_first_m"]  # a worse correction is not kept


def test_second_stage_bench_fields():
    setup = load_setup(PAPER24, max_steps=2, chapter=False)
    (e,) = second_stage_bench([setup], repeat=2)
    _check_second_stage(e, len(setup.plan))
    assert e["runs"] == 2 and len(e["passes_runs"]) == 2


def test_second_stage_off_is_reported():
    scenario = load_scenario(PAPER24)
    balance = scenario.balance.model_copy(update={"second_stage": False})
    setup = prepare_run(scenario.model_copy(update={"balance": balance}), max_steps=1)
    (e,) = second_stage_bench([setup], repeat=1)
    assert not e["enabled"] and e["status"] == "off" and e["passes"] == 0
    assert "second_stage" in e["message"] and e["pass_time_s"] is None


def test_cli_bench_second_stage(tmp_path, capsys):
    out = tmp_path / "bench"
    status = main(["bench", str(PAPER24), "--solvers", "qp", "--repeat", "1", "--max-steps", "1",
                   "--warmup-knots", "2", "--second-stage", "--out", str(out), "--quiet"])
    assert status == 0
    assert "second preview stage (paper24's own plan" in capsys.readouterr().out
    data = json.loads((out / "bench.json").read_text())
    (rob,) = data["robots"]
    setup = load_setup(PAPER24, max_steps=1, chapter=False)
    _check_second_stage(rob["second_stage"], len(setup.plan))
    assert rob["second_stage"]["knots"] != rob["knots"]  # its own plan, not the chapter's
    assert "second_stage" in data["settings"]
    assert "## Second preview stage" in (out / "bench.md").read_text()
