"""``qpgait bench --online``: structure of the result, both walkers ran and followed the commands.

A short walk (two steps on Talos), one round. Nothing here asserts speed: times are measured and
reported, never pass/fail criteria (shared machines drift)."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pytest

from qpgait.cli import main
from qpgait.errors import InputError
from qpgait.online.bench import METHODS, bench_online, online_markdown, online_table

ROOT = Path(__file__).resolve().parents[1]
TALOS = ROOT / "scenarios" / "talos_walk.yaml"
#: walk off at 0.1 m/s, stop during the first step: the half step, then the closing step
SHORT = {"events": [{"t": 0.0, "start": True, "vx": 0.1}, {"t": 1.5, "stop": True}]}
STAT_KEYS = {"count", "p50_s", "p99_s", "max_s", "mean_s"}
ROUND_KEYS = {"ticks", "tick", "replan", "steps", "displacement", "max_error_m", "duration_s", "total_s"}


def _placo_reason() -> str | None:
    try:
        import placo  # noqa: F401
    except ImportError as exc:
        return f"placo is not installed ({exc}); pip install placo"
    return None


needs_placo = pytest.mark.skipif(_placo_reason() is not None, reason=_placo_reason() or "")


@pytest.fixture(scope="module")
def data():
    if _placo_reason() is not None:
        pytest.skip(_placo_reason())
    return bench_online(TALOS, SHORT, rounds=1, warmup=False)


@needs_placo
def test_structure_and_both_ran(data):
    assert data["robot"] == "talos" and data["dof"] == 30 and data["rounds"] == 1
    assert data["dt_s"] == pytest.approx(0.005)
    assert [e.get("start", False) for e in data["commands"]] == [True, False]
    assert set(data["methods"]) == set(METHODS)
    for m in METHODS:
        info = data["methods"][m]
        assert info["available"] and info["reason"] is None
        (r,) = info["rounds"]
        assert set(r) >= ROUND_KEYS
        assert set(r["tick"]) == STAT_KEYS and set(r["replan"]) == STAT_KEYS
        assert r["ticks"] == r["tick"]["count"] > 400  # 1 s standing, 2 steps, 1 s standing, 0.5 s
        assert 0 < r["tick"]["p50_s"] <= r["tick"]["p99_s"] <= r["tick"]["max_s"]
        # replans amortised: the same total time, spread over the ticks
        a = r["tick_amortised"]
        assert a["count"] == r["tick"]["count"]
        assert a["mean_s"] == pytest.approx(r["tick"]["mean_s"], rel=1e-9)
        assert r["replan"]["count"] >= 1 and r["replan"]["p50_s"] > 0  # the start at least
        assert math.isfinite(r["max_error_m"])
        s = info["summary"]
        assert s["tick_p99_s"]["min"] == s["tick_p99_s"]["median"] == s["tick_p99_s"]["max"]
    assert set(data["methods"]["placo"]["settings"]) >= {"steps_ahead", "lipm_dt_s", "double_support_s"}
    ratio_keys = ("tick_p50_vs_placo", "tick_p99_vs_placo", "tick_amortised_p99_vs_placo")
    ratio_keys += ("replan_p50_vs_placo",)
    for key in ratio_keys:
        assert data["ratios"][key]["median"] > 0 and len(data["ratios"][key]["rounds"]) == 1
    assert [t["target"] for t in data["targets"]][0] == "qpgait_tick_amortised_p99_s"
    assert all(t["met"] in (True, False) for t in data["targets"])
    from qpgait.report.html import _clean

    json.dumps(_clean(data), allow_nan=False)  # what online_bench.json holds


@needs_placo
def test_both_followed_the_commands(data):
    q, p = (data["methods"][m]["rounds"][0] for m in METHODS)
    # the half step, then the stop's closing step; both walkers come to rest
    assert q["steps"] == p["steps"] == 2
    for r in (q, p):
        d = r["displacement"]
        assert 0.02 < d["advance_m"] < 0.15  # 0.1 m/s × 1 s per step, half steps at both ends
        assert abs(d["turn_rad"]) < 1e-3 and abs(d["lateral_m"]) < 0.01
        assert r["max_error_m"] < 0.01  # both IKs track their targets (qpgait to its 0.2 mm tolerance)
    assert q["max_error_m"] < 2.1e-4
    assert abs(q["displacement"]["advance_m"] - p["displacement"]["advance_m"]) < 0.02


@needs_placo
def test_table_and_markdown(data):
    headers, rows = online_table(data)
    assert headers[1:3] == ["qpgait [µs]", "placo [µs]"]
    assert [r[0] for r in rows][:2] == ["tick p50", "tick p99"]
    assert all(len(r) == len(headers) for r in rows)
    md = online_markdown(data)
    assert "| tick p99 |" in md and "qpgait_tick_amortised_p99_s" in md


def test_without_placo_runs_qpgait_alone(monkeypatch):
    monkeypatch.setitem(sys.modules, "placo", None)  # as on a machine without placo
    d = bench_online(TALOS, SHORT, rounds=1, warmup=False)
    assert d["methods"]["qpgait"]["available"] and d["methods"]["qpgait"]["rounds"][0]["steps"] == 2
    placo = d["methods"]["placo"]
    assert not placo["available"] and "pip install placo" in placo["reason"]
    assert placo["rounds"] == [] and placo["summary"] is None and d["ratios"] == {}
    assert [t["met"] for t in d["targets"]][1:] == [None] * (len(d["targets"]) - 1)
    _, rows = online_table(d)
    assert rows[0][2] == "not run"


@pytest.mark.parametrize(
    "kwargs",
    [{"rounds": 0}, {"rounds": 1.5}, {"rate_hz": 0.0}, {"rate_hz": 300.0}, {"commands": {"events": []}}],
)
def test_bad_arguments_are_input_errors(kwargs):
    with pytest.raises(InputError):
        bench_online(TALOS, **{"commands": SHORT, **kwargs})


@needs_placo
def test_cli_writes_json_and_table(tmp_path, capsys):
    cmds = tmp_path / "cmds.yaml"
    cmds.write_text("events:\n  - {t: 0.0, start: true, vx: 0.1}\n  - {t: 1.5, stop: true}\n")
    out = tmp_path / "bench"
    code = main(
        [
            "bench",
            "--online",
            str(TALOS),
            "--commands",
            str(cmds),
            "--repeat",
            "1",
            "--out",
            str(out),
            "--quiet",
        ]
    )
    assert code == 0
    data = json.loads((out / "online_bench.json").read_text())
    assert data["rounds"] == 1 and data["methods"]["placo"]["rounds"][0]["steps"] == 2
    assert "| tick p50 |" in (out / "online_bench.md").read_text()
    printed = capsys.readouterr().out
    assert "tick p99" in printed and "targets:" in printed and "online_bench.json" in printed


@pytest.mark.parametrize(
    "argv",
    [
        ["--solvers", "qp"],
        ["--rate", "0"],
        ["--repeat", "0"],
        ["--max-steps", "2"],
        [str(TALOS), str(TALOS)],
        ["missing.yaml"],
        ["--commands", "missing.yaml"],
    ],
)
def test_cli_bad_input_exits_2(argv, tmp_path, capsys):
    assert main(["bench", "--online", "--out", str(tmp_path / "b"), "--quiet", *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
