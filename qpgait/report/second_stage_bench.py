"""The cost of Kajita's second preview stage in ``qpgait bench --second-stage``.

Each scenario is run as ``qpgait run`` runs it in its default mode (its own plan, the second
stage on: :func:`qpgait.scenario.execute`), ``repeat`` times with the scenarios alternating
within each round; per scenario the passes, the time per pass (walk + whole-body analysis +
correction) and their spread over the runs.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from qpgait.errors import InputError
from qpgait.report.bench import FAILED, OK, _reraise_interrupt

__all__ = ["second_stage_bench", "second_stage_entry"]

_clock = time.perf_counter


def _second_stage_run(setup: Any) -> dict[str, Any]:
    """One ``qpgait run``-like execution of a scenario (its own plan, second stage and analysis)."""
    from qpgait.scenario import execute

    run_setup = replace(setup)  # execute() rebinds the setup's plan to the corrected one
    t0 = _clock()
    result = execute(run_setup)
    total = _clock() - t0
    _reraise_interrupt(result)
    passes = list(getattr(result, "second_stage", None) or [])
    return {"total_s": total, "passes": passes, "failed_knots": len(result.failed_knots),
            "stopped": result.stopped, "balance": getattr(result, "balance", None)}


def _spread(values: list[float]) -> dict[str, float] | None:
    return {"min": min(values), "median": float(np.median(values)), "max": max(values)} if values else None


def second_stage_entry(setup: Any, runs: list[dict[str, Any]]) -> dict[str, Any]:
    """The ``second_stage`` entry of a benched scenario from repeated runs of it (JSON-ready).

    Per pass (walk + whole-body analysis + the correction's preview), medians over every pass of
    every run, and the spread over the runs of each run's median pass; ``passes``: the passes of
    the run (the first stage's walk included; the last run's, with each run's count in
    ``passes_runs``); ``run_total_s``: the whole run as ``qpgait run`` does it (the final analysis
    of the kept pass included).
    """
    b = setup.scenario.balance
    entry: dict[str, Any] = {
        "scenario": getattr(setup, "name", "?"),
        "knots": len(setup.plan),
        "enabled": bool(b.analyse and b.second_stage and b.passes > 0),
        "max_passes": int(b.passes) + 1,
        "target_m": b.target_mm * 1e-3,
        "runs": len(runs),
    }
    keys = ("solve_time_s", "analysis_time_s", "correction_time_s")
    if not entry["enabled"] or not runs or not runs[-1]["passes"]:
        why = "the scenario turns it off (balance.second_stage / analyse / passes)" if not entry["enabled"] \
            else "no pass was run (a walk of fewer than two knots)"
        return entry | {"status": "off", "message": why, "passes": 0} | dict.fromkeys(
            ("pass_time_s", "run_total_s", *keys))
    every = [p for r in runs for p in r["passes"]]
    per_pass = [p["solve_time_s"] + p["analysis_time_s"] + p["correction_time_s"] for p in every]
    per_run = [float(np.median([p["solve_time_s"] + p["analysis_time_s"] + p["correction_time_s"]
                                for p in r["passes"]])) for r in runs]
    last = runs[-1]["passes"]
    kept = next((p["index"] for p in last if p.get("kept")), None)
    failed = runs[-1]["failed_knots"]
    entry |= {
        "status": FAILED if failed else OK,
        "message": f"{failed} knots over the tolerance" if failed else "",
        "passes": len(last),
        "corrections": len(last) - 1,
        "kept_pass": kept,
        "passes_runs": [len(r["passes"]) for r in runs],
        "pass_time_s": float(np.median(per_pass)),
        "pass_time_rounds_s": _spread(per_run),
        **{k: float(np.median([p[k] for p in every])) for k in keys},
        "second_stage_total_s": float(np.median([sum(p["solve_time_s"] + p["analysis_time_s"]
                                                     + p["correction_time_s"] for p in r["passes"])
                                                 for r in runs])),
        "run_total_s": float(np.median([r["total_s"] for r in runs])),
        "run_total_rounds_s": _spread([r["total_s"] for r in runs]),
        "zmp_error_max_first_m": last[0]["zmp_error_max_m"],
        "zmp_error_max_kept_m": next((p["zmp_error_max_m"] for p in last if p.get("kept")), None),
        "pass_rows": last,
    }
    return entry


def second_stage_bench(
    setups: Sequence[Any], *, repeat: int = 1, progress: Callable[[str], None] | None = None
) -> list[dict[str, Any]]:
    """Cost of the second preview stage on each setup: ``repeat`` runs each, rounds interleaved.

    Args:
        setups: run setups of the scenarios' own plans (``prepare_run(..., chapter=False)``: the
            default mode of ``qpgait run``, with its second stage and velocity bounds).
        repeat: runs per setup (>= 1).
        progress: called with one line per run.

    Returns:
        One :func:`second_stage_entry` per setup, in order.
    """
    if int(repeat) < 1:
        raise InputError(f"got {repeat!r}; must be >= 1", field="repeat")
    say = progress or (lambda _msg: None)
    runs: list[list[dict[str, Any]]] = [[] for _ in setups]
    for rnd in range(int(repeat)):
        for i, setup in enumerate(setups):
            run = _second_stage_run(setup)
            runs[i].append(run)
            n = len(run["passes"])
            say(f"{setup.robot.name} second stage, round {rnd + 1}/{repeat}: {n} passes, "
                f"{sum(p['solve_time_s'] + p['analysis_time_s'] for p in run['passes']) * 1e3:.0f} ms "
                f"in the passes, {run['total_s']:.2f} s in all")
    return [second_stage_entry(s, r) for s, r in zip(setups, runs)]
