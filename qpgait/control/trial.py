"""One closed-loop walk in MuJoCo with an optional push on the pelvis, and its outcome — what a
perturbation benchmark runs per trial, and :func:`largest_push` (bisection on the force)."""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace
from typing import Any

from qpgait.control.controller import ControllerSettings

__all__ = ["WalkOutcome", "default_commands", "largest_push", "run_walk"]

log = logging.getLogger(__name__)

#: the walker's mode in these trials: ``tick`` (the plan at the output's time: a landing can
#: change until 80 ms before its touchdown; ``knots`` mode plans 180 ms ahead of its output)
WALKER_MODE = "tick"


@dataclass(frozen=True)
class WalkOutcome:
    """What :func:`run_walk` gives.

    Attributes:
        survived: upright to the end of the walk.
        fall_time: when it fell [s] (walker time), or None.
        fall_reason: why (empty if upright).
        steps: steps the walker committed.
        landings_moved: steps whose landing the step adjustment moved.
        largest_move: the largest landing move [m] (None: none).
        saturated_fraction: fraction of the control periods whose ZMP shift the soles cut off.
        moves: per step moved, its landing's final move from the plan: ``(step, dx [m], dy [m])``.
        metrics: the simulation's full ``sim.json`` metrics.
    """

    survived: bool
    fall_time: float | None
    fall_reason: str
    steps: int
    landings_moved: int
    largest_move: float | None
    saturated_fraction: float | None
    moves: tuple[tuple[int, float, float], ...]
    metrics: dict[str, Any]


def default_commands(scenario, steps: int = 6):
    """A straight walk at the scenario's step length per step period, stopped after ``steps``
    steps (a :class:`~qpgait.online.commands.CommandScript`)."""
    from qpgait.online.commands import parse_commands
    from qpgait.scenario import Scenario, load_scenario

    sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    g = sc.gait
    T = g.single_support + g.double_support
    vx = g.step_length / T
    t_stop = g.start_standing + (steps - 1) * T
    return parse_commands({"events": [{"t": 0.0, "start": True, "vx": vx}, {"t": t_stop, "stop": True}]}, "")


def run_walk(
    scenario,
    commands=None,
    controller: str | ControllerSettings = "ankle",
    push=None,
    *,
    settings=None,
    sim_model=None,
    plant=None,
) -> WalkOutcome:
    """One walk of ``scenario``'s online walker in the loop with MuJoCo.

    Args:
        scenario: a scenario path or :class:`~qpgait.scenario.Scenario`.
        commands: a command file or script; default :func:`default_commands`.
        controller: ``open``, ``ankle`` (stabilizer), ``step`` (stabilizer + step adjustment) or
            :class:`~qpgait.control.ControllerSettings`.
        push: a :class:`qpgait.online.sim.Push` on the pelvis, or None.
        settings: :class:`qpgait.online.sim.OnlineSimSettings` (its controller fields are set
            from ``controller``, its push from ``push``); default: the walker in
            :data:`WALKER_MODE`.
        sim_model: a MuJoCo model of the scenario's robot already built (reused across trials).
        plant: perturbations of the simulated robot and its sensors
            (:class:`qpgait.sim.PlantHooks`, e.g. a benchmark trial's
            :class:`~qpgait.robustness.PerturbedPlant`), or None.
    """
    from qpgait.online.sim import OnlineSimSettings, simulate_online

    c = ControllerSettings.named(controller) if isinstance(controller, str) else controller
    if settings is None:
        from qpgait.online import WalkerSettings

        settings = OnlineSimSettings(walker=WalkerSettings(mode=WALKER_MODE))
    s = settings
    s = replace(
        s,
        stabilizer=c.stabilizer,
        step_adjustment=c.step_adjustment,
        feedforward=c.feedforward,
        sole_polygon=c.sole_polygon,
        push=push,
    )
    script = commands if commands is not None else default_commands(scenario)
    result = simulate_online(scenario, script, s, sim_model=sim_model, plant=plant)
    m = result.metrics
    o = m["online"]
    adj = o.get("step_adjustment", {})
    fall_t = m.get("fall_time_s")
    return WalkOutcome(
        survived=bool(result.upright),
        fall_time=float(fall_t) if fall_t is not None else None,
        fall_reason=m.get("fall_reason") or "",
        steps=int(o["steps"]),
        landings_moved=int(adj.get("landings_moved", 0)),
        largest_move=adj.get("largest_move_m"),
        saturated_fraction=o.get("stabilizer", {}).get("saturated_fraction"),
        moves=tuple((m["step"], m["dx_m"], m["dy_m"]) for m in adj.get("moves", [])),
        metrics=m,
    )


def largest_push(
    scenario,
    direction: tuple[float, float],
    controller: str | ControllerSettings = "ankle",
    *,
    t: float,
    duration: float = 0.1,
    hi: float = 200.0,
    tolerance: float = 5.0,
    commands=None,
    settings=None,
    sim_model=None,
) -> tuple[float, list[tuple[float, bool]]]:
    """The largest push [N] along the horizontal ``direction`` (normalised) at time ``t`` [s] for
    ``duration`` [s] that the walk survives, by bisection between 0 and ``hi`` [N] down to
    ``tolerance`` [N] (``hi`` doubled while it survives, up to 3 times); returns it and the
    trials ``(force [N], survived)``."""
    from qpgait.online.sim import Push
    from qpgait.sim import build_sim_model

    if sim_model is None:
        from qpgait.online import Walker

        sim_model = build_sim_model(Walker.from_scenario(scenario)[1].robot)
    n = math.hypot(*direction)
    ux, uy = direction[0] / n, direction[1] / n
    trials: list[tuple[float, bool]] = []

    def ok(f: float) -> bool:
        out = run_walk(scenario, commands, controller, Push((f * ux, f * uy, 0.0), t, duration),
                       settings=settings, sim_model=sim_model)  # fmt: skip
        trials.append((f, out.survived))
        log.info("push %.1f N along (%.2f, %.2f): %s", f, ux, uy, "survived" if out.survived else "fell")
        return out.survived

    lo = 0.0
    for _ in range(3):
        if not ok(hi):
            break
        lo, hi = hi, 2 * hi
    else:
        return lo, trials
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return lo, trials
