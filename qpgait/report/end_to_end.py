"""``qpgait bench --end-to-end``: the whole walk, qpgait against placo's walk pattern generator.

For each scenario, in one process, rounds interleaved (the order alternates from round to round,
so drift of a shared machine hits both alike):

* **qpgait** — what ``qpgait run SCENARIO --no-figures`` computes, in process: the plan
  (:func:`~qpgait.scenario.prepare_run`, the robot and preview controller from a warm cache, as a
  sweep worker or a library of walks keeps them: :class:`~qpgait.sweep.worker.WorkerCache`),
  every IK pass, the second preview stage, the balance analysis (:func:`~qpgait.scenario.execute`)
  and the output files without figures (:func:`~qpgait.scenario.write_outputs`, into a temporary
  directory). The phases' shares come from the second stage's own timers
  (``result.second_stage``): IK passes, ZMP analyses, CoM corrections; *final balance* is the
  rest of ``execute`` (the last analysis, with torques).
* **placo** — the same robot and gait with placo: ``FootstepsPlannerRepetitive`` (the scenario's
  step length, yaw per step and number of steps), ``WalkPatternGenerator.plan``, then its
  ``WalkTasks`` solved by its ``KinematicsSolver`` once per qpgait knot period over the whole
  trajectory (:class:`~qpgait.online.bench.PlacoWalker` builds the robot, tasks and solver).
  placo's robot and solver construction is its start-up, not its walk.
* **start-up** — in a fresh interpreter (once per round): ``import`` of what ``qpgait run`` needs,
  then :func:`~qpgait.scenario.prepare_run` with a cold cache (robot, stack, plan).
* **sweep throughput** — the points of the shipped quick sweep (``examples/sweeps/paper24_quick.yaml``)
  run one after the other in this process (:func:`~qpgait.sweep.worker.run_point`, as one sweep
  worker runs them): points per second per worker.

Every time is the wall time of :func:`time.perf_counter` [s]. :func:`end_to_end_bench` returns a
JSON-able dict; :func:`end_to_end_markdown` renders it.
"""

from __future__ import annotations

import json
import logging
import math
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np

log = logging.getLogger(__name__)

__all__ = [
    "DEFAULT_SCENARIOS",
    "QUICK_SWEEP",
    "end_to_end_bench",
    "end_to_end_markdown",
    "placo_walk",
    "qpgait_walk",
    "startup",
    "sweep_throughput",
]

DEFAULT_SCENARIOS = ("scenarios/talos_walk.yaml", "scenarios/paper24.yaml", "scenarios/g1_walk.yaml")
QUICK_SWEEP = "examples/sweeps/paper24_quick.yaml"
QPGAIT_KEYS = ("knots", "updates", "passes", "zmp_error_max_m", "zmp_margin_min_m")
PHASES = ("prepare", "ik_passes", "zmp_analyses", "corrections", "final_balance", "outputs")

_clock = time.perf_counter

_STARTUP_SCRIPT = """
import json, sys, time
t0 = time.perf_counter()
import qpgait.cli, qpgait.dynamics, qpgait.scenario.outputs
from qpgait.scenario import load_scenario, prepare_run
t1 = time.perf_counter()
prepare_run(load_scenario(sys.argv[1]))
t2 = time.perf_counter()
print(json.dumps({"import_s": t1 - t0, "prepare_s": t2 - t1}))
"""


def startup(path: str | Path) -> dict[str, float]:
    """Import and prepare time [s] of ``qpgait run`` in a fresh interpreter (its own start excluded)."""
    out = subprocess.run(
        [sys.executable, "-c", _STARTUP_SCRIPT, str(path)], capture_output=True, text=True, check=True
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def qpgait_walk(path: str | Path, cache: Any) -> dict[str, Any]:
    """The whole walk of ``qpgait run PATH --no-figures`` in process; its phases [s] (see the module)."""
    from qpgait.scenario import execute, load_scenario, prepare_run, write_outputs

    t0 = _clock()
    setup = prepare_run(load_scenario(path), cache=cache)
    t1 = _clock()
    result = execute(setup)
    t2 = _clock()
    with tempfile.TemporaryDirectory(prefix="qpgait-e2e-") as tmp:
        write_outputs(setup, result, tmp, figures=False)
    t3 = _clock()
    passes = list(result.second_stage or [])
    ik = sum(p["solve_time_s"] for p in passes)
    zmp = sum(p["analysis_time_s"] for p in passes)
    corr = sum(p["correction_time_s"] for p in passes)
    phases = {"prepare": t1 - t0, "ik_passes": ik, "zmp_analyses": zmp, "corrections": corr,
              "final_balance": max(0.0, (t2 - t1) - ik - zmp - corr), "outputs": t3 - t2}  # fmt: skip
    bal = result.balance or {}
    return {
        "total_s": t3 - t0,
        "phases_s": phases,
        "knots": len(result.knots),
        "updates": int(result.iterations_total),
        "passes": max(0, len(passes) - 1),
        "zmp_error_max_m": bal.get("zmp_error_max_m"),
        "zmp_margin_min_m": bal.get("zmp_margin_min_m"),
        "ik_update_s": float(sum(sum(k.update_times_s) for k in result.knots)),
    }


class _PlacoWalk:
    """placo's robot, tasks and solver for a scenario, built afresh for each walk (untimed: placo's
    start-up), so that every walk starts from the standing robot."""

    def __init__(self, path: str | Path, cache: Any) -> None:
        from qpgait.scenario import load_scenario, prepare_run

        self.setup = setup = prepare_run(load_scenario(path), cache=cache)
        self.gait = gait = setup.plan.footsteps.params
        self.knot_dt = float(gait.step_period / gait.knots_per_step)

    def _walker(self) -> Any:
        from qpgait.online.bench import PlacoWalker

        g = self.gait
        limits = SimpleNamespace(step_length=abs(g.step_length) + 1e-6, lateral=1e-6,
                                 yaw=abs(g.yaw_per_step) + 1e-6)  # fmt: skip
        return PlacoWalker(self.setup, dt=self.knot_dt, limits=limits, steps_ahead=g.steps)

    def run(self) -> dict[str, Any]:
        """Plan the walk and solve its IK on the knot grid; times [s]."""
        w, g = self._walker(), self.gait
        placo, hr = w._placo, w.hr
        t0 = _clock()
        w.planner.configure(float(g.step_length), 0.0, float(g.yaw_per_step), int(g.steps))
        feet = w.planner.plan(w._first_swing, w.T_left0, w.T_right0)
        double = w.parameters.has_double_support()
        supports = placo.FootstepsPlanner.make_supports(feet, 0.0, True, double, True)
        traj = w.wpg.plan(supports, hr.com_world(), 0.0)
        t1 = _clock()
        n = int(math.floor(traj.t_end / self.knot_dt + 1e-9)) + 1
        for i in range(n):
            t = min(i * self.knot_dt, traj.t_end)
            w.tasks.update_tasks_from_trajectory(traj, t)
            hr.update_kinematics()
            w.solver.solve(True)
            if not traj.support_is_both(t):
                hr.update_support_side(str(traj.support_side(t)))
                hr.ensure_on_floor()
        t2 = _clock()
        return {"total_s": t2 - t0, "phases_s": {"plan": t1 - t0, "ik": t2 - t1}, "ik_solves": n,
                "supports": len(supports), "duration_s": float(traj.t_end)}  # fmt: skip


def placo_walk(path: str | Path, cache: Any) -> dict[str, Any]:
    """placo's walk of scenario ``path`` once (its construction excluded); see the module."""
    return _PlacoWalk(path, cache).run()


def sweep_throughput(
    path: str | Path = QUICK_SWEEP, *, progress: Callable[[str], None] | None = None
) -> dict[str, Any]:
    """Points per second of one worker on the sweep ``path`` (every point, in this process)."""
    from qpgait.sweep.runner import _task
    from qpgait.sweep.spec import load_sweep
    from qpgait.sweep.worker import run_point

    spec = load_sweep(path)
    with tempfile.TemporaryDirectory(prefix="qpgait-e2e-sweep-") as tmp:
        task = _task(spec, Path(tmp))
        times, ok = [], 0
        t0 = _clock()
        for point in spec.points:
            t = _clock()
            row = run_point(task, point.index, point.point_id, point.params)
            times.append(_clock() - t)
            ok += row.get("status") == "ok"
            if progress:
                progress(f"sweep point {point.index + 1}/{len(spec.points)}: {times[-1]:.2f} s")
        total = _clock() - t0
    return {"sweep": str(path), "points": len(times), "ok": int(ok), "total_s": total,
            "points_per_s": len(times) / total if total > 0 else None,
            "point_s": _spread(times)}  # fmt: skip


def _spread(values: Sequence[float]) -> dict[str, float | None]:
    v = [float(x) for x in values if x is not None and math.isfinite(x)]
    if not v:
        return {"min": None, "median": None, "max": None}
    return {"min": min(v), "median": float(np.median(v)), "max": max(v)}


def end_to_end_bench(
    paths: Sequence[str | Path] = DEFAULT_SCENARIOS,
    *,
    rounds: int = 3,
    sweep: str | Path | None = QUICK_SWEEP,
    with_placo: bool = True,
    progress: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Rounds of qpgait's and placo's whole walks (interleaved), start-up, sweep throughput.

    Returns:
        ``{"scenarios": [{scenario, qpgait: {rounds, total_s, phases_s}, placo: {...} or None,
        startup: {...}, ratio_total: spread of qpgait/placo per round, startup_over_walk}],
        "sweep": {...} or None, "environment": {...}}``.
    """
    from qpgait.report.environment import collect_environment
    from qpgait.sweep.worker import WorkerCache

    say = progress or (lambda _msg: None)
    cache = WorkerCache()  # robots and preview controllers built once, as a sweep worker keeps them
    entries = []
    for path in paths:
        name = Path(path).stem
        placo = None
        if with_placo:
            from qpgait.online.bench import placo_available

            why = placo_available()
            placo = None if why else _PlacoWalk(path, cache)
            if why:
                say(f"{name}: {why}")
        qpgait_walk(path, cache)  # warm-up: robot cached, code paths loaded
        if placo is not None:
            placo.run()
        q_runs, p_runs, s_runs = [], [], []
        for r in range(rounds):
            order = ("qpgait", "placo") if r % 2 == 0 else ("placo", "qpgait")
            for who in order:
                if who == "qpgait":
                    q_runs.append(qpgait_walk(path, cache))
                elif placo is not None:
                    p_runs.append(placo.run())
            s_runs.append(startup(path))
            say(f"{name} round {r + 1}/{rounds}: qpgait {q_runs[-1]['total_s']:.3f} s"
                + (f", placo {p_runs[-1]['total_s']:.3f} s" if p_runs else "")
                + f", start-up {s_runs[-1]['import_s'] + s_runs[-1]['prepare_s']:.3f} s")  # fmt: skip
        entry: dict[str, Any] = {"scenario": str(path), "name": name, "rounds": rounds}
        entry["qpgait"] = {
            "total_s": _spread([x["total_s"] for x in q_runs]),
            "phases_s": {ph: _spread([x["phases_s"][ph] for x in q_runs]) for ph in PHASES},
            "share": {ph: float(np.median([x["phases_s"][ph] / x["total_s"] for x in q_runs]))
                      for ph in PHASES},
            **{k: q_runs[-1][k] for k in QPGAIT_KEYS},
            "ik_update_s": _spread([x["ik_update_s"] for x in q_runs]),
        }
        if p_runs:
            entry["placo"] = {
                "total_s": _spread([x["total_s"] for x in p_runs]),
                "phases_s": {ph: _spread([x["phases_s"][ph] for x in p_runs]) for ph in ("plan", "ik")},
                **{k: p_runs[-1][k] for k in ("ik_solves", "supports", "duration_s")},
            }
            entry["ratio_total"] = _spread([q["total_s"] / p["total_s"] for q, p in zip(q_runs, p_runs)])
        else:
            entry["placo"], entry["ratio_total"] = None, None
        st = [s["import_s"] + s["prepare_s"] for s in s_runs]
        entry["startup"] = {"import_s": _spread([s["import_s"] for s in s_runs]),
                            "prepare_s": _spread([s["prepare_s"] for s in s_runs]),
                            "total_s": _spread(st)}  # fmt: skip
        entry["startup_over_walk"] = _spread([s / q["total_s"] for s, q in zip(st, q_runs)])
        entries.append(entry)
    data: dict[str, Any] = {"scenarios": entries, "sweep": None, "environment": collect_environment()}
    if sweep is not None:
        say(f"sweep throughput: {sweep}")
        data["sweep"] = sweep_throughput(sweep, progress=say)
    return data


def _ms(s: dict[str, Any] | None, key: str = "median") -> str:
    v = None if s is None else s.get(key)
    return "–" if v is None else f"{1e3 * v:.0f}"


def _x(s: dict[str, Any] | None) -> str:
    if s is None or s.get("median") is None:
        return "–"
    return f"{s['median']:.2f} ({s['min']:.2f}–{s['max']:.2f})"


def end_to_end_markdown(data: dict[str, Any]) -> str:
    """The report of :func:`end_to_end_bench` as Markdown (medians, min–max over rounds)."""
    lines = ["# qpgait bench --end-to-end", "",
             "Whole walk in process (plan, IK passes, second stage, balance analysis, outputs without "
             "figures) against placo's walk pattern generator and its IK on the same walk; "
             "times in ms, median (min–max over rounds).", "",
             "| scenario | knots / updates | qpgait [ms] | placo [ms] | qpgait / placo | start-up [ms] "
             "| start-up / walk |", "|---|---|---|---|---|---|---|"]  # fmt: skip
    for e in data["scenarios"]:
        q, p = e["qpgait"], e["placo"]
        lines.append(
            f"| {e['name']} | {q['knots']} / {q['updates']} | {_ms(q['total_s'])} "
            f"({_ms(q['total_s'], 'min')}–{_ms(q['total_s'], 'max')}) | "
            + ("–" if p is None else f"{_ms(p['total_s'])} ({_ms(p['total_s'], 'min')}–"
                                     f"{_ms(p['total_s'], 'max')})")
            + f" | {_x(e['ratio_total'])} | {_ms(e['startup']['total_s'])} | {_x(e['startup_over_walk'])} |"
        )
    lines += ["", "Phases of qpgait's walk, median ms (share of the walk):", "",
              "| scenario | " + " | ".join(PHASES) + " | placo plan | placo IK |",
              "|---" * (len(PHASES) + 3) + "|"]  # fmt: skip
    for e in data["scenarios"]:
        q, p = e["qpgait"], e["placo"]
        cells = [f"{_ms(q['phases_s'][ph])} ({100 * q['share'][ph]:.0f} %)" for ph in PHASES]
        pc = ["–", "–"] if p is None else [_ms(p["phases_s"]["plan"]), _ms(p["phases_s"]["ik"])]
        lines.append(f"| {e['name']} | " + " | ".join(cells + pc) + " |")
    s = data.get("sweep")
    if s:
        lines += ["", f"Sweep throughput ({s['sweep']}, {s['points']} points, {s['ok']} ok, one worker): "
                  f"**{s['points_per_s']:.2f} points/s**, a point {_ms(s['point_s'])} ms "
                  f"({_ms(s['point_s'], 'min')}–{_ms(s['point_s'], 'max')})."]  # fmt: skip
    return "\n".join(lines) + "\n"
