"""``qpgait bench``: JSON structure, ratios against placo and pink, targets, and a missing pink.

Walks are shortened to 2 steps; nothing here asserts speed (shared CI machines drift)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from qpgait.cli import main
from qpgait.report.bench import (
    NOT_INSTALLED,
    OK,
    Method,
    bench,
    check_targets,
    default_bench_solvers,
    run_method,
)
from qpgait.report.cli import load_setup
from qpgait.report.html import bench_document

ROOT = Path(__file__).resolve().parents[1]
PAPER24 = ROOT / "scenarios" / "paper24.yaml"
ROW_KEYS = {"solver", "jacobian", "status", "message", "runs", "iterations_total", "iterations_reused",
            "failed_knots",
            "time_per_update_s", "time_per_update_p95_s", "update_call_s", "compute_time_s",
            "time_per_update_vs_placo", "compute_time_vs_placo", "speedup_vs_pink_daqp"}


@pytest.fixture(scope="module")
def setup():
    return load_setup(PAPER24, max_steps=2)


def _hide_pink(monkeypatch):
    """Make ``import pink`` fail, as on a machine without the bench extra."""
    monkeypatch.setitem(sys.modules, "pink", None)


def test_bench_json_structure_and_ratios(setup):
    data = bench([setup], ["qp", "qp:daqp", "placo", "pink"], repeat=2, warmup_knots=3)
    assert {"robots", "targets", "settings", "environment"} <= set(data)
    assert data["settings"]["repeat"] == 2
    (rob,) = data["robots"]
    assert rob["robot"] == "paper24" and rob["knots"] == len(setup.plan)
    rows = {r["solver"]: r for r in rob["rows"]}
    assert list(rows) == ["qp", "qp:daqp", "placo", "pink:daqp"]
    for r in rob["rows"]:
        assert set(r) >= ROW_KEYS, ROW_KEYS - set(r)
    assert rows["qp"]["jacobian"] == "fjacobian" and rows["placo"]["jacobian"] == "floating"
    for name in ("qp", "placo"):
        r = rows[name]
        assert r["status"] == OK and r["runs"] == 2 and len(r["compute_time_runs_s"]) == 2
        assert r["time_per_update_p95_s"] >= r["time_per_update_s"] > 0
        assert r["update_call_s"] < r["time_per_update_s"]  # a full update includes the call
    assert rows["placo"]["time_per_update_vs_placo"] == pytest.approx(1.0)
    assert rows["placo"]["compute_time_vs_placo"] == pytest.approx(1.0)
    if rows["pink:daqp"]["status"] != NOT_INSTALLED:
        assert rows["pink:daqp"]["speedup_vs_pink_daqp"] == pytest.approx(1.0)
        assert rows["qp"]["speedup_vs_pink_daqp"] > 0
    assert data["targets"] == []  # targets are evaluated on Talos only
    md = bench_document(data).to_markdown()
    assert "## Environment" in md and "| qp | fjacobian |" in md


def test_missing_pink_is_listed_as_not_installed(setup, monkeypatch):
    _hide_pink(monkeypatch)
    assert "pink:daqp" in default_bench_solvers()
    data = bench([setup], ["qp", "pink"], repeat=2, warmup_knots=0)
    row = next(r for r in data["robots"][0]["rows"] if r["solver"] == "pink:daqp")
    assert row["status"] == NOT_INSTALLED and "pip install pin-pink" in row["message"]
    assert row["time_per_update_s"] is None and row["runs"] == 0
    qp_row = data["robots"][0]["rows"][0]
    assert qp_row["status"] == OK and qp_row["speedup_vs_pink_daqp"] is None


def test_timed_ik_records_one_full_update_per_update(setup):
    run = run_method(setup, Method("qp", "fjacobian"), tolerance_m=2e-4, warmup_knots=0, trace=True)
    n = run.result.iterations_total
    assert len(run.ticks_s) == len(run.calls_s) == n
    assert (run.ticks_s >= run.calls_s).all()
    assert run.trace.shape == (n, 7) and set(run.trace[:, 3]) <= {0.0, 1.0}


def test_targets_are_checked_on_talos_rows():
    rows = [{"solver": "qp", "time_per_update_s": 4e-5, "time_per_update_vs_placo": 0.7,
             "compute_time_vs_placo": 0.65, "speedup_vs_pink_daqp": 4.0},
            {"solver": "placo", "time_per_update_s": 5e-5}]
    targets = check_targets([{"robot": "talos", "scenario": "talos_walk", "rows": rows}])
    met = {t["target"]: t["met"] for t in targets}
    # the goals: update <= 0.8x placo, total <= 0.6x placo, >= 5x faster than pink + daqp
    assert met == {"time_per_update_vs_placo": True, "compute_time_vs_placo": False,
                   "speedup_vs_pink_daqp": False}


def test_cli_bench(tmp_path, capsys):
    status = main(["bench", str(PAPER24), "--solvers", "qp,placo", "--repeat", "1", "--max-steps", "2",
                   "--warmup-knots", "2", "--quiet", "--out", str(tmp_path)])
    assert status == 0
    data = json.loads((tmp_path / "bench.json").read_text())
    assert [r["solver"] for r in data["robots"][0]["rows"]] == ["qp", "placo"]
    assert (tmp_path / "bench.md").read_text().startswith("# qpgait bench")
    assert "update vs placo" in capsys.readouterr().out


def test_cli_bench_with_online(tmp_path, capsys):
    """--with-online: the online walker's per-tick bench in the same run, report and table."""
    pytest.importorskip("placo")
    status = main(["bench", str(PAPER24), "--solvers", "qp", "--repeat", "1", "--max-steps", "1",
                   "--warmup-knots", "0", "--quiet", "--with-online", "--out", str(tmp_path)])
    assert status == 0
    data = json.loads((tmp_path / "bench.json").read_text())
    online = data["online"]
    assert online["scenario"] == "paper24" and set(online["methods"]) == {"qpgait", "placo"}
    assert online["methods"]["qpgait"]["summary"]["tick_p50_s"]["median"] > 0
    assert "## Online" in (tmp_path / "bench.md").read_text()
    assert "online targets:" in capsys.readouterr().out
    assert main(["bench", "--scaling", "--with-online"]) == 2


def test_cli_bench_bad_input(capsys):
    assert main(["bench", str(PAPER24), "--repeat", "0"]) == 2
    assert "--repeat" in capsys.readouterr().err
    assert main(["bench", "no/such/scenario.yaml"]) == 2


def test_benchmark_script_runs():
    script = ROOT / "benchmarks" / "bench_ik.py"
    out = subprocess.run([sys.executable, str(script), "--help"], capture_output=True, text=True,
                         check=True, cwd=ROOT)
    assert "bench" in out.stdout


def test_a_diverged_method_says_so():
    """The chapter's WLN with the conventional Jacobian diverges on paper24 (joints tens of
    thousands of radians outside their limits): its row says so, not only "knots over"."""
    setup = load_setup(PAPER24, max_steps=3)
    run = run_method(setup, Method("wln", "conventional"), tolerance_m=2e-4, warmup_knots=0)
    assert run.status == "failed knots" and "diverged: joints up to" in run.message
    fine = run_method(setup, Method("qp", "fjacobian"), tolerance_m=2e-4, warmup_knots=0)
    assert fine.status == "ok" and "diverged" not in fine.message
