"""``qpgait bench --online``: the online walker against placo's walk pattern generator, tick by tick.

Both walkers get the same robot, the same command script and the same control period, in one
process, rounds interleaved (the order alternates from round to round, so drift of a shared
machine hits both alike):

* **qpgait** — :class:`~qpgait.online.Walker` (by default ``knots`` mode: stance-rooted IK
  knots 45 ms apart, each solved to the tolerance in eight slices on eight control periods, the
  output their quintic interpolation; ``mode="tick"``: one QP update per tick, more while a
  checked error is over the tolerance; footsteps and the ZMP reference replanned at every step
  start and after a command, Kajita's preview servo stepped online).
* **placo** — :class:`~qpgait.peers.placo_walker.PlacoWalker` (in ``qpgait.peers``; imported
  here under its old name too): placo's ``HumanoidRobot`` (the robot's URDF with massless
  ``left_foot``/``right_foot``/``trunk`` links added on qpgait's soles and base), a
  ``FootstepsPlannerRepetitive`` configured from the command, ``WalkPatternGenerator.plan`` at
  the start and ``replan_supports`` + ``replan`` at every single-support start and after a
  command (whenever placo allows it: ``can_replan_supports``), and ``WalkTasks`` (feet, CoM,
  trunk orientation) plus a joints task holding the upper body at home on a
  ``KinematicsSolver`` with joint and velocity limits, solved once per tick.

A *tick* is everything a control period costs: the command events due at that tick
(``command``/``start``/``stop``), then ``tick()`` — replans included, amortised. A *replan* is
the footstep + CoM replanning alone: qpgait's rolling plan, ZMP reference and (at the start) the
preview pre-roll; placo's ``plan`` or ``replan_supports`` + ``replan``. Every time is the wall
time of :func:`time.perf_counter` [s], with Python's garbage collector paused during a walk.

:func:`bench_online` returns a JSON-able dict (per round and per method: tick p50/p99/max/mean,
replan count/p50/max/mean, steps walked, displacement, largest IK error; min/median/max over the
rounds, per-round ratios qpgait/placo, and the issue's targets).
"""

from __future__ import annotations

import gc
import logging
import math
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from qpgait.errors import InputError
from qpgait.gait.footsteps import mean_heading, wrap_angle
from qpgait.peers.placo_walker import PlacoWalker, placo_available, placo_urdf  # (old place kept)
from qpgait.timing import latency_stats

__all__ = [
    "DEFAULT_COMMANDS",
    "DEFAULT_SCENARIO",
    "METHODS",
    "PlacoWalker",
    "bench_online",
    "online_table",
    "placo_urdf",
]

log = logging.getLogger(__name__)
_clock = time.perf_counter

DEFAULT_SCENARIO = "scenarios/talos_walk.yaml"
METHODS = ("qpgait", "placo")
#: The default command script (``qpgait stream`` format, docs/online.md): walk off, speed up,
#: turn, reverse, stop. Times [s], speeds [m/s], turn rate [rad/s].
DEFAULT_COMMANDS: dict[str, Any] = {
    "events": [
        {"t": 0.0, "start": True, "vx": 0.1},
        {"t": 3.0, "vx": 0.15},
        {"t": 5.0, "vx": 0.12, "yaw_rate": 0.2},
        {"t": 7.0, "vx": -0.08, "yaw_rate": 0.0},
        {"t": 9.0, "stop": True},
    ]
}
#: Targets (key, limit, le): qpgait's tick p99 with replans amortised ≤ 1 ms; qpgait/placo
#: ratios ≤ 1. A tick's time is the issue's "everything the walker does in a tick, replans
#: amortised": each tick without its replans, plus the walk's replan time over its ticks — for
#: both walkers alike (the mean is the same either way). The raw tick figures are reported too.
TARGETS = (
    ("qpgait_tick_amortised_p99_s", 1e-3),
    ("tick_amortised_p50_vs_placo", 1.0),
    ("tick_amortised_p99_vs_placo", 1.0),
    ("tick_mean_vs_placo", 1.0),
    ("replan_p50_vs_placo", 1.0),
    ("replan_max_vs_placo", 1.0),
)
_RATIOS = (
    ("tick_p50_vs_placo", "tick", "p50_s"),
    ("tick_p99_vs_placo", "tick", "p99_s"),
    ("tick_max_vs_placo", "tick", "max_s"),
    ("tick_mean_vs_placo", "tick", "mean_s"),
    ("tick_amortised_p50_vs_placo", "tick_amortised", "p50_s"),
    ("tick_amortised_p99_vs_placo", "tick_amortised", "p99_s"),
    ("tick_amortised_max_vs_placo", "tick_amortised", "max_s"),
    ("replan_p50_vs_placo", "replan", "p50_s"),
    ("replan_max_vs_placo", "replan", "max_s"),
    ("replan_mean_vs_placo", "replan", "mean_s"),
)


# ---------------------------------------------------------------------- driving and statistics
def _spread(values: Sequence[float | None]) -> dict[str, float | None]:
    v = [x for x in values if x is not None and math.isfinite(x)]
    if not v:
        return {"min": None, "median": None, "max": None}
    return {"min": float(min(v)), "median": float(np.median(v)), "max": float(max(v))}


def _displacement(start, end) -> dict[str, float]:
    """Midline advance, sideways and turn in the start's walking frame [m, m, rad]."""
    (l0, r0), (l1, r1) = start, end
    th0 = mean_heading(l0[2], r0[2])
    th1 = mean_heading(l1[2], r1[2])
    d = np.array([(l1[0] + r1[0] - l0[0] - r0[0]) / 2, (l1[1] + r1[1] - l0[1] - r0[1]) / 2])
    c, s = math.cos(th0), math.sin(th0)
    return {
        "advance_m": c * d[0] + s * d[1],
        "lateral_m": -s * d[0] + c * d[1],
        "turn_rad": wrap_angle(th1 - th0),
    }


def _drive(walker: Any, script: Any, *, settle: float, error: Callable[[Any], float]) -> dict[str, Any]:
    """Tick ``walker`` through ``script`` (as :func:`qpgait.online.commands.play`), timing each
    tick with the events due at it; the collector is paused. Returns the raw records."""
    from qpgait.online.commands import apply_due_events

    events = deque(script.events)
    t_last = events[-1].t if events else 0.0
    end = script.duration
    ticks: list[float] = []
    in_replans: list[float] = []  # the replan time inside each tick [s]
    replans = walker.replan_times_s
    worst = 0.0
    rest_since = None
    gc.collect()
    was_enabled = gc.isenabled()
    gc.disable()
    c_run = _clock()
    try:
        while True:
            r0 = replans.total_s
            c0 = _clock()
            t_next = walker.t + walker.dt
            apply_due_events(walker, events, t_next)
            out = walker.tick()
            ticks.append(_clock() - c0)
            in_replans.append(replans.total_s - r0)
            err = error(out)
            if math.isfinite(err) and err > worst:
                worst = err
            t = walker.t
            if end is not None:
                if t >= end - 1e-9:
                    break
                continue
            if not events and not walker.walking:
                rest_since = t if rest_since is None else rest_since
                if t - rest_since >= settle - 1e-9:
                    break
            else:
                rest_since = None
            if t > t_last + 60.0:
                break
    finally:
        total = _clock() - c_run
        if was_enabled:
            gc.enable()
    # replans amortised: each tick without its own replans, plus the walk's replan time / ticks
    share = sum(in_replans) / max(len(ticks), 1)
    amortised = [t - r + share for t, r in zip(ticks, in_replans)]
    return {
        "ticks": ticks,
        "ticks_amortised": amortised,
        "total_s": total,
        "max_error_m": worst,
        "duration_s": walker.t,
    }


def _load_script(commands: Any):
    from qpgait.online.commands import CommandScript, load_commands, parse_commands

    if commands is None:
        return parse_commands(DEFAULT_COMMANDS, "<default commands>")
    if isinstance(commands, CommandScript):
        return commands
    if isinstance(commands, (str, Path)):
        return load_commands(commands)
    return parse_commands(commands, "<commands>")


def _script_json(script: Any) -> list[dict[str, Any]]:
    out = []
    for e in script.events:
        item: dict[str, Any] = {"t": e.t}
        if e.velocity is not None:
            item.update(zip(("vx", "vy", "yaw_rate"), e.velocity))
        if e.start:
            item["start"] = True
        if e.stop:
            item["stop"] = True
        out.append(item)
    return out


def bench_online(
    scenario: str | Path | Any = DEFAULT_SCENARIO,
    commands: Any = None,
    *,
    rounds: int = 3,
    rate_hz: float = 200.0,
    warmup: bool = True,
    settle: float = 0.5,
    placo_steps_ahead: int | None = None,
    mode: str | None = None,
    progress: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Per-tick and per-replan wall times of qpgait's online walker and of placo's walk pattern
    generator with its own IK, on the same robot and commands, interleaved round by round.

    Args:
        scenario: scenario file (or a loaded :class:`~qpgait.scenario.Scenario`): robot, task
            stack, gait timing, preview control, solver, tolerance, joint velocity limits.
        commands: a command script (path to a YAML/CSV command file, a parsed mapping, a
            :class:`~qpgait.online.commands.CommandScript`), or None for :data:`DEFAULT_COMMANDS`.
        rounds: timed rounds (each runs both methods, order alternating), >= 1.
        rate_hz: control rate [Hz]; the period must divide the preview period (5 ms).
        warmup: walk the script once per method, untimed, before the rounds.
        settle: time kept after coming to rest [s].
        placo_steps_ahead: placo's footsteps per (re)plan; default: cover qpgait's look-ahead.
        mode: qpgait walker's mode (``knots``, ``tick``); default :class:`~qpgait.online.WalkerSettings`'.
        progress: called with one-line progress messages.

    Returns:
        JSON-able dict: ``scenario``, ``robot``, ``dof``, ``rate_hz``, ``dt_s``, ``rounds``,
        ``commands``, ``methods`` (per method: ``available``, ``reason``, ``label``,
        ``rounds`` — per round ``ticks``, ``tick`` and ``replan`` stats [s], ``steps``,
        ``displacement``, ``max_error_m``, ``duration_s``, ``total_s`` —, and ``summary``: the
        min/median/max over rounds of each stat), ``ratios`` (qpgait/placo per round, spread),
        ``targets`` and ``environment``.

    Raises:
        InputError: bad rounds, rate, settle or command script; a scenario that cannot be loaded.
    """
    from qpgait.online import Walker, WalkerSettings
    from qpgait.online.factory import walker_from_scenario
    from qpgait.report.environment import collect_environment
    from qpgait.scenario import load_scenario

    if isinstance(rounds, bool) or not isinstance(rounds, int) or rounds < 1:
        raise InputError(f"got {rounds!r}; must be an integer >= 1", field="rounds")
    if not (isinstance(rate_hz, (int, float)) and math.isfinite(rate_hz) and rate_hz > 0):
        raise InputError(f"got {rate_hz!r}; must be a finite number > 0 [Hz]", field="rate")
    if not (math.isfinite(settle) and settle >= 0):
        raise InputError(f"got {settle!r}; must be >= 0 [s]", field="settle")
    script = _load_script(commands)
    sc = scenario if hasattr(scenario, "gait") else load_scenario(scenario)
    base = WalkerSettings(dt=1.0 / float(rate_hz))
    walker0, setup = walker_from_scenario(sc, settings=base if mode is None else replace(base, mode=mode))
    settings = walker0.settings
    horizon = walker0._horizon  # preview horizon + one step + 2 samples [s]
    say = progress or (lambda msg: None)

    def make_qpgait() -> Any:
        return Walker(
            setup.robot,
            setup.stack,
            setup.plan.footsteps.params,
            setup.preview,
            com_offset=setup.com_offset,
            tension=walker0.tension,
            swing_timing=walker0.swing_timing,
            clearance=walker0.clearance,
            clearance_phase=walker0.clearance_phase,
            solver=setup.solver_name,
            solver_options=setup.solver_options,
            settings=replace(settings),
            posture_weight=setup.settings.posture_weight,
        )

    def make_placo() -> Any:
        return PlacoWalker(
            setup,
            dt=settings.dt,
            limits=walker0.plan.limits,
            steps_ahead=placo_steps_ahead,
            horizon_s=horizon,
        )

    reason = placo_available()
    makers = {"qpgait": make_qpgait, "placo": make_placo}
    available = {"qpgait": None, "placo": reason}
    runnable = [m for m in METHODS if available[m] is None]
    if reason:
        log.warning("placo's side is not run: %s", reason)

    def one(method: str) -> dict[str, Any]:
        w = makers[method]()
        if method == "qpgait":
            start = _feet_of(w.plan.feet)
            raw = _drive(w, script, settle=settle, error=lambda o: o.error_m)
            replans, steps, end = w.replan_times_s, len(w.log_steps), _feet_of(w.plan.feet)
        else:
            start = w.feet()
            raw = _drive(w, script, settle=settle, error=lambda o: o.error_m())
            replans, steps, end = w.replan_times_s, w.steps, w.feet()
        return {
            "ticks": len(raw["ticks"]),
            "tick": latency_stats(raw["ticks"]),
            "tick_amortised": latency_stats(raw["ticks_amortised"]),
            "replan": latency_stats(replans),
            "steps": steps,
            "displacement": _displacement(start, end),
            "max_error_m": raw["max_error_m"],
            "duration_s": raw["duration_s"],
            "total_s": raw["total_s"],
        }

    method_settings: dict[str, dict[str, Any]] = {
        "qpgait": {
            "mode": settings.mode,
            "solver": setup.solver_name,
            "tolerance_m": settings.tolerance_m,
            "max_updates": settings.max_updates,
            "preview_horizon_s": walker0._N * walker0.dt_p,
            "preview_dt_s": walker0.dt_p,
        },
        "placo": {},
    }
    if available["placo"] is None:
        probe = make_placo()
        P = probe.parameters
        method_settings["placo"] = {
            "steps_ahead": probe.steps_ahead,
            "lipm_dt_s": P.dt(),
            "single_support_s": P.single_support_duration,
            "double_support_s": P.double_support_duration(),
            "startend_double_support_s": P.startend_double_support_duration(),
            "ik": "WalkTasks (feet, CoM, trunk orientation) + joints task (upper body at home), "
            "one solve per tick",
        }
        del probe
    if warmup:
        for m in runnable:
            say(f"warm-up: {m}")
            one(m)
    runs: dict[str, list[dict[str, Any]]] = {m: [] for m in METHODS}
    for r in range(rounds):
        order = runnable if r % 2 == 0 else runnable[::-1]
        for m in order:
            res = one(m)
            runs[m].append(res)
            say(
                f"round {r + 1}/{rounds} {m}: {res['ticks']} ticks, {res['steps']} steps, tick p50 "
                f"{res['tick']['p50_s'] * 1e6:.0f} µs p99 {res['tick']['p99_s'] * 1e6:.0f} µs, "
                f"{res['replan']['count']} replans"
            )

    methods: dict[str, Any] = {}
    for m in METHODS:
        rs = runs[m]
        summary = {
            f"{kind}_{stat}": _spread([x[kind][stat] for x in rs])
            for kind in ("tick", "tick_amortised", "replan")
            for stat in ("p50_s", "p99_s", "max_s", "mean_s")
        }
        summary["replan_count"] = _spread([x["replan"]["count"] for x in rs])
        summary["steps"] = _spread([x["steps"] for x in rs])
        summary["max_error_m"] = _spread([x["max_error_m"] for x in rs])
        methods[m] = {
            "available": available[m] is None,
            "reason": available[m],
            "label": _label(m, setup, settings),
            "settings": method_settings[m],
            "rounds": rs,
            "summary": summary if rs else None,
        }
    ratios: dict[str, Any] = {}
    if runs["placo"] and runs["qpgait"]:
        for key, kind, stat in _RATIOS:
            per = []
            for q, p in zip(runs["qpgait"], runs["placo"]):
                a, b = q[kind][stat], p[kind][stat]
                per.append(a / b if a is not None and b else None)
            ratios[key] = {"rounds": per, **_spread(per)}
    targets = []
    for key, limit in TARGETS:
        if key == "qpgait_tick_amortised_p99_s":
            value = methods["qpgait"]["summary"]["tick_amortised_p99_s"]["median"]
        else:
            value = ratios.get(key, {}).get("median")
        targets.append(
            {"target": key, "limit": limit, "value": value, "met": None if value is None else value <= limit}
        )
    return {
        "scenario": sc.name,
        "robot": setup.robot.name,
        "dof": int(setup.robot.nq),
        "rate_hz": float(rate_hz),
        "dt_s": settings.dt,
        "rounds": rounds,
        "warmup": bool(warmup),
        "commands": _script_json(script),
        "methods": methods,
        "ratios": ratios,
        "targets": targets,
        "environment": collect_environment(
            {"rounds": rounds, "rate_hz": rate_hz, "warmup": warmup, "mode": settings.mode}
        ),
    }


def _feet_of(feet: dict) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    return tuple((f.x, f.y, f.yaw) for f in (feet["left"], feet["right"]))  # type: ignore[return-value]


def _label(method: str, setup: Any, settings: Any) -> str:
    if method == "qpgait":
        return f"qpgait Walker ({settings.mode} mode, {setup.solver_name})"
    return "placo WalkPatternGenerator + WalkTasks (KinematicsSolver)"


# ---------------------------------------------------------------------- the table
def _us(spread: dict[str, Any] | None) -> str:
    if not spread or spread.get("median") is None:
        return "–"
    return f"{spread['median'] * 1e6:.0f} ({spread['min'] * 1e6:.0f}–{spread['max'] * 1e6:.0f})"


def _ratio(spread: dict[str, Any] | None) -> str:
    if not spread or spread.get("median") is None:
        return "–"
    return f"{spread['median']:.2f}× ({spread['min']:.2f}–{spread['max']:.2f})"


def online_table(data: dict[str, Any]) -> tuple[list[str], list[list[str]]]:
    """The short table of ``qpgait bench --online``: one row per statistic; per method the
    median over rounds and (min–max) [µs], and the ratio qpgait/placo."""
    methods = data["methods"]
    headers = ["", "qpgait [µs]", "placo [µs]", "qpgait / placo"]
    rows = []
    for kind, stat, label in (
        ("tick", "p50_s", "tick p50"),
        ("tick", "p99_s", "tick p99"),
        ("tick", "max_s", "tick max"),
        ("tick", "mean_s", "tick mean"),
        ("tick_amortised", "p50_s", "tick p50, replans amortised"),
        ("tick_amortised", "p99_s", "tick p99, replans amortised"),
        ("tick_amortised", "max_s", "tick max, replans amortised"),
        ("replan", "p50_s", "replan p50"),
        ("replan", "max_s", "replan max"),
        ("replan", "mean_s", "replan mean"),
    ):
        cells = [label]
        for m in METHODS:
            s = methods[m]["summary"]
            cells.append(_us(s[f"{kind}_{stat}"]) if s else "not run")
        cells.append(_ratio(data["ratios"].get(f"{kind}_{stat[:-2]}_vs_placo")))
        rows.append(cells)
    extra = []
    for m in METHODS:
        s = methods[m]["summary"]
        if not s:
            extra.append("not run")
            continue
        r = methods[m]["rounds"][0]
        extra.append(
            f"{s['replan_count']['median']:.0f} replans, {s['steps']['median']:.0f} steps, "
            f"{r['displacement']['advance_m']:.2f} m, {math.degrees(r['displacement']['turn_rad']):.0f}°"
        )
    rows.append(["walk", *extra, ""])
    errs = []
    for m in METHODS:
        s = methods[m]["summary"]
        errs.append("–" if not s else f"{s['max_error_m']['max'] * 1e3:.3f} mm")
    rows.append(["largest IK error", *errs, ""])
    return headers, rows


def online_markdown(data: dict[str, Any]) -> str:
    """``online_bench.md``: the table, the targets and the machine."""
    headers, rows = online_table(data)
    lines = [
        f"# qpgait bench --online: {data['robot']} ({data['scenario']}, {data['dof']} DOF)",
        "",
        f"{data['rounds']} rounds at {data['rate_hz']:g} Hz, methods interleaved; "
        "median (min–max) over rounds.",
        "",
        "| " + " | ".join(headers) + " |",
        "|" + "---|" * len(headers),
    ]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    lines += ["", "Targets:", ""]
    for t in data["targets"]:
        met = {True: "met", False: "MISSED", None: "not measured"}[t["met"]]
        value = "–" if t["value"] is None else f"{t['value']:.3g}"
        lines.append(f"- {t['target']} = {value} (≤ {t['limit']:g}): {met}")
    env = data["environment"]
    lines += ["", f"Machine: {env['cpu']}, {env['cores']} cores, Python {env['python']}, {env['date']}.", ""]
    for m in METHODS:
        if data["methods"][m]["reason"]:
            lines.append(f"{m}: {data['methods'][m]['reason']}")
    return "\n".join(lines) + "\n"
