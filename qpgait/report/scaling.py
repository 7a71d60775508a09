"""``qpgait bench --scaling``: how the cost of one full IK update grows with the number of DOF.

:func:`scaling` walks a few steps of each robot of :data:`SCALING_ROBOTS` (13 to 55 DOF: the
built-in robots, the example specs, and the same robots with more joints free — Talos with its
grippers, Talos and Romeo with every finger joint, the G1 with its hands, the iCub with its neck)
with qpgait's ``qp`` and placo, timed by :func:`qpgait.report.bench.run_method` exactly as
``qpgait bench`` times them (a full update = ``update`` + the error measurement after it; warm-up;
garbage collector paused). Rounds are interleaved (round 1: every robot and solver, round 2: ...),
so drift of a shared machine hits every point alike. Each point is the median over the rounds of
each walk's median full update, with the rounds' min and max as its spread, and each solver gets a
fitted growth exponent ``b`` of ``t ≈ a · DOF^b`` (least squares on log t vs log DOF).

The robots, and the variants that free joints a robot's spec locks (a free finger is a DOF the
IK moves, with no task of its own), are in :mod:`qpgait.report.scaling_robots`; the table, CSV
and figure in :mod:`qpgait.report.scaling_outputs` (both re-exported here). A robot that cannot
be loaded or cannot walk its scenario keeps its row, with the status and the reason, and is left
out of the fit.
"""

from __future__ import annotations

import logging
import math
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from qpgait.errors import InputError
from qpgait.report.bench import FLOATING, OK, Method, canonical_solver, check_jacobians, is_peer, run_method
from qpgait.report.environment import collect_environment
from qpgait.report.scaling_outputs import fit_lines, scaling_csv, scaling_table, write_scaling_figure
from qpgait.report.scaling_robots import (
    NOT_LOADED,
    SCALING_ROBOTS,
    ScalingRobot,
    load_scaling_robot,
    scaling_robot_names,
    select_robots,
)

log = logging.getLogger(__name__)

__all__ = [
    "DEFAULT_SCALING_SOLVERS",
    "SCALING_ROBOTS",
    "ScalingRobot",
    "fit_exponent",
    "fit_lines",
    "scaling",
    "scaling_csv",
    "scaling_robot_names",
    "scaling_table",
    "select_robots",
    "write_scaling_figure",
]

DEFAULT_SCALING_SOLVERS = ("qp", "placo")


def fit_exponent(dof: Sequence[float], seconds: Sequence[float]) -> dict[str, Any]:
    """Least-squares fit of ``log t = log a + b log DOF``.

    Returns:
        ``exponent`` b, ``prefactor_s`` a, ``stderr`` of b and its 95 % interval ``ci95`` (Student's
        t; None with two points), ``points``, ``dof_range``, ``at_most_linear`` (b ≤ 1) and
        ``at_most_linear_95`` (the interval's upper end ≤ 1; None without an interval). All None
        when fewer than two distinct DOF counts walked.
    """
    x = np.log(np.asarray(dof, dtype=float))
    y = np.log(np.asarray(seconds, dtype=float))
    out: dict[str, Any] = {
        "points": int(x.size),
        "exponent": None,
        "prefactor_s": None,
        "stderr": None,
        "ci95": None,
        "dof_range": None,
        "at_most_linear": None,
        "at_most_linear_95": None,
    }
    if x.size < 2 or np.ptp(x) == 0:
        return out
    b, a = np.polyfit(x, y, 1)
    out.update(
        exponent=float(b),
        prefactor_s=float(np.exp(a)),
        dof_range=[int(round(math.exp(x.min()))), int(round(math.exp(x.max())))],
        at_most_linear=bool(b <= 1.0),
    )
    if x.size > 2:
        from scipy import stats

        resid = y - (a + b * x)
        se = float(np.sqrt(resid @ resid / (x.size - 2) / np.sum((x - x.mean()) ** 2)))
        half = float(stats.t.ppf(0.975, x.size - 2)) * se
        out.update(
            stderr=se, ci95=[float(b - half), float(b + half)], at_most_linear_95=bool(b + half <= 1.0)
        )
    return out


def _point(runs: list[Any]) -> dict[str, Any]:
    """One solver on one robot, over the rounds."""
    ran = [r for r in runs if r.result is not None and r.ticks_s.size]
    last = runs[-1]
    per_run = [float(np.median(r.ticks_s)) for r in ran]
    calls = [float(np.median(r.calls_s)) for r in ran if r.calls_s.size]
    status = last.status if last.result is None or not ran else ran[-1].status
    row: dict[str, Any] = {"status": status, "message": last.message, "runs": len(ran)}
    if not per_run:
        return row | {
            "time_per_update_s": None,
            "time_per_update_min_s": None,
            "time_per_update_max_s": None,
            "time_per_update_runs_s": [],
            "update_call_s": None,
            "updates": None,
            "failed_knots": None,
        }
    res = ran[0].result
    return row | {
        "time_per_update_s": float(np.median(per_run)),
        "time_per_update_min_s": min(per_run),
        "time_per_update_max_s": max(per_run),
        "time_per_update_runs_s": per_run,
        "update_call_s": float(np.median(calls)) if calls else None,
        "updates": int(res.iterations_total),
        "failed_knots": len(res.failed_knots),
    }


def scaling(
    robots: Sequence[str] | None = None,
    solvers: Sequence[str] = DEFAULT_SCALING_SOLVERS,
    *,
    repeat: int = 3,
    max_steps: int = 2,
    jacobian: str = "fjacobian",
    tolerance_m: float | None = None,
    warmup_knots: int = 10,
    chapter: bool = True,
    progress: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Per-update time of ``solvers`` against the DOF of each robot, with a growth exponent each.

    Args:
        robots: keys of :data:`SCALING_ROBOTS` (None = all).
        solvers: solver names (default qpgait's ``qp`` and placo).
        repeat: rounds (>= 1), interleaved over robots and solvers.
        max_steps: steps walked per robot (>= 1).
        jacobian: Jacobian kind of qpgait's solvers (peers use their floating base).
        tolerance_m: acceptable error [m]; None = each scenario's.
        warmup_knots: warm-up knots before each timed walk.
        chapter: walk the chapter's plan and count (as ``qpgait bench``); False = the scenario's.
        progress: called with one line per walk.

    Returns:
        JSON-ready ``robots`` (one row per robot: ``key``, ``dof``, ``scenario``, ``status``, and
        per solver ``time_per_update_s`` with its ``_min_s`` / ``_max_s`` over the rounds), ``fits``
        (per solver: :func:`fit_exponent` over the robots it walked with every knot solved),
        ``families`` (the same fit within each family of one robot with more joints free),
        ``settings`` and ``environment``.
    """
    check_jacobians([jacobian])
    if isinstance(repeat, bool) or int(repeat) != repeat or repeat < 1:
        raise InputError(f"got {repeat!r}; must be an integer >= 1", field="--repeat")
    if isinstance(max_steps, bool) or int(max_steps) != max_steps or max_steps < 1:
        raise InputError(f"got {max_steps!r}; must be an integer >= 1", field="--max-steps")
    entries = select_robots(robots)
    names = list(dict.fromkeys(canonical_solver(s) for s in solvers))
    if not names:
        raise InputError("needs at least one solver", field="--solvers")
    methods = [Method(s, FLOATING if is_peer(s) else jacobian) for s in names]
    say = progress or (lambda _msg: None)
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory(prefix="qpgait-scaling-") as tmpdir:
        tmp = Path(tmpdir)
        setups: dict[str, Any] = {}
        for e in entries:
            row: dict[str, Any] = {
                "key": e.key,
                "family": e.family,
                "note": e.note,
                "scenario": e.scenario,
                "variant": e.variant,
                "dof": None,
                "knots": None,
                "status": OK,
                "message": "",
                "spec": None,
                "solvers": {},
            }
            try:
                setup, spec = load_scaling_robot(e, tmp, max_steps=int(max_steps), chapter=chapter)
            except Exception as exc:  # noqa: BLE001 - a robot that does not load keeps its row
                row.update(status=NOT_LOADED, message=f"{type(exc).__name__}: {exc}")
                say(f"{e.key}: not loaded ({row['message']})")
            else:
                setups[e.key] = setup
                row.update(
                    scenario=setup.name,
                    dof=int(setup.robot.nq),
                    knots=len(setup.plan),
                    spec=spec,
                    tolerance_m=float(tolerance_m if tolerance_m is not None else setup.settings.tolerance_m),
                )
                say(f"{e.key}: {row['dof']} DOF, {row['knots']} knots ({setup.name})")
            rows.append(row)
        runs: dict[tuple[str, Method], list[Any]] = {(k, m): [] for k in setups for m in methods}
        for rnd in range(int(repeat)):
            for row in rows:
                if row["key"] not in setups:
                    continue
                for m in methods:
                    done = runs[(row["key"], m)]
                    if done and done[-1].result is None:
                        continue  # could not run: not retried
                    run = run_method(
                        setups[row["key"]], m, tolerance_m=row["tolerance_m"], warmup_knots=warmup_knots
                    )
                    done.append(run)
                    say(f"round {rnd + 1}/{repeat} {row['key']} ({row['dof']} DOF) {run.one_line()}")
    for row in rows:
        if row["key"] in setups:
            row["solvers"] = {m.solver: _point(runs[(row["key"], m)]) for m in methods}
            bad = {s: p["status"] for s, p in row["solvers"].items() if p["status"] != OK}
            if bad:
                row["status"] = "did not walk"
                row["message"] = "; ".join(
                    f"{s}: {st} ({row['solvers'][s]['message']})" for s, st in bad.items()
                )

    def walked(solver: str, family: str | None = None) -> list[tuple[int, float]]:
        return [
            (r["dof"], r["solvers"][solver]["time_per_update_s"])
            for r in rows
            if r["solvers"].get(solver, {}).get("status") == OK
            and r["solvers"][solver]["time_per_update_s"]
            and (family is None or r["family"] == family)
        ]

    fits = {}
    for m in methods:
        pts = walked(m.solver)
        fits[m.solver] = fit_exponent([d for d, _ in pts], [t for _, t in pts]) | {
            "robots": [r["key"] for r in rows if r["solvers"].get(m.solver, {}).get("status") == OK]
        }
    families: dict[str, dict[str, Any]] = {}
    for fam in dict.fromkeys(r["family"] for r in rows):
        fam_fits = {}
        for m in methods:
            pts = walked(m.solver, fam)
            if len({d for d, _ in pts}) >= 2:
                fam_fits[m.solver] = fit_exponent([d for d, _ in pts], [t for _, t in pts])
        if fam_fits:
            families[fam] = {
                "dof": sorted({r["dof"] for r in rows if r["family"] == fam and r["dof"]}),
                "fits": fam_fits,
            }
    settings = {
        "robots": [e.key for e in entries],
        "solvers": names,
        "jacobian": jacobian,
        "repeat": int(repeat),
        "max_steps": int(max_steps),
        "warmup_knots": warmup_knots,
        "tolerance_m": tolerance_m,
        "plan": "chapter" if chapter else "scenario's own (balanced)",
        "timing": "per point: median over the rounds of each walk's median full update (update + "
        "error measurement, gc paused); spread: the rounds' min and max",
    }
    return {
        "robots": rows,
        "fits": fits,
        "families": families,
        "settings": settings,
        "environment": collect_environment(settings),
    }
