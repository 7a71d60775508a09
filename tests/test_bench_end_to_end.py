"""``qpgait bench --end-to-end``: the whole walk against placo's walk pattern generator, start-up and
sweep throughput; its report and its refusals."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from qpgait.cli import main
from qpgait.report.end_to_end import PHASES, end_to_end_markdown, placo_walk, qpgait_walk
from qpgait.scenario.build import RunCache

ROOT = Path(__file__).resolve().parents[1]
PAPER24 = ROOT / "scenarios" / "paper24.yaml"


def test_the_whole_walk_is_timed_by_phase_and_keeps_its_figures():
    """The phases add up to the walk (within the untimed glue) and the walk is the run's: every
    knot, one update each, the second stage applied, the ZMP within a few mm."""
    run = qpgait_walk(PAPER24, RunCache())
    phases = run["phases_s"]
    assert set(phases) == set(PHASES) and all(v >= 0 for v in phases.values())
    assert sum(phases.values()) == pytest.approx(run["total_s"], rel=0.05)
    assert run["knots"] == run["updates"] == 344 and run["passes"] >= 1
    assert run["zmp_error_max_m"] < 0.005 and run["ik_update_s"] < phases["ik_passes"]  # (3.0 mm today)


def test_placo_walks_the_same_number_of_steps_on_the_knot_grid():
    pytest.importorskip("placo")
    run = placo_walk(PAPER24, RunCache())
    assert run["supports"] >= 2 * 9  # a single and a double support per step, and the ends
    assert run["ik_solves"] > 300 and run["total_s"] == pytest.approx(sum(run["phases_s"].values()))


@pytest.mark.slow
def test_cli_bench_end_to_end(tmp_path, capsys):
    pytest.importorskip("placo")
    out = tmp_path / "e2e"
    assert main(["bench", "--end-to-end", str(PAPER24), "--repeat", "1", "--sweep", "none", "--out", str(out),
                 "--quiet"]) == 0  # fmt: skip
    data = json.loads((out / "end_to_end.json").read_text())
    (entry,) = data["scenarios"]
    assert entry["ratio_total"]["median"] > 0 and entry["startup"]["import_s"]["median"] > 0
    assert "qpgait / placo" in (out / "end_to_end.md").read_text()
    assert "paper24" in capsys.readouterr().out


def test_markdown_names_every_phase_and_the_sweep():
    s = {"min": 0.1, "median": 0.2, "max": 0.3}
    q = {"knots": 3, "updates": 3, "total_s": s, "phases_s": dict.fromkeys(PHASES, s),
         "share": dict.fromkeys(PHASES, 0.1)}  # fmt: skip
    entry = {"name": "x", "qpgait": q,
             "placo": {"total_s": s, "phases_s": {"plan": s, "ik": s}}, "ratio_total": s,
             "startup": {"total_s": s}, "startup_over_walk": s}  # fmt: skip
    sweep = {"sweep": "q.yaml", "points": 12, "ok": 12, "points_per_s": 4.0, "point_s": s}
    md = end_to_end_markdown({"scenarios": [entry], "sweep": sweep})
    assert all(ph in md for ph in PHASES) and "4.00 points/s" in md and "0.20 (0.10–0.30)" in md


def test_cli_bench_end_to_end_refusals(capsys):
    assert main(["bench", "--end-to-end", "--online"]) == 2
    assert main(["bench", "--end-to-end", "--scaling"]) == 2
    assert main(["bench", "--end-to-end", "no/such.yaml"]) == 2
    assert main(["bench", "--end-to-end", str(PAPER24), "--sweep", "no/such.yaml"]) == 2
    assert main(["bench", str(PAPER24), "--sweep", "x.yaml"]) == 2
    err = capsys.readouterr().err
    assert "--end-to-end" in err and "Traceback" not in err
