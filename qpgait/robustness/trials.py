"""The benchmark's trials: what each one perturbs (drawn from the seed), the controllers a trial
can run, and the push search.

Categories and their kinds (``--trials N`` trials of each kind, each with its own seed):

* ``model``: ``masses`` (every link's mass ± ``mass_spread``), ``trunk_com`` (the trunk's CoM
  moved, uniform in ± ``com_shift`` per axis);
* ``actuator``: ``gains`` (every servo's kp, kd ± ``gain_spread``), ``latency`` (uniform in
  ``latency``); the URDF's effort limits hold in every trial (× ``effort_scale``);
* ``contact``: ``friction`` (uniform in ``friction``), ``tilt`` (slope uniform in [0, ``tilt``],
  downhill direction uniform), ``terrain`` (the ± ``terrain`` heightfield);
* ``sensor``: ``imu`` (roll / pitch bias uniform in ± ``imu_bias``, white noise ``imu_noise``,
  gyro noise ``gyro_noise``), ``encoders`` (``encoder_noise``, ``encoder_rate_noise``);
* ``combined``: ``all`` (every kind above at once, each drawn as in its own trials);
* ``nominal``: one trial, nothing perturbed (the baseline).

Pushes (``push``): a grid of ``directions`` × ``phases``; in each cell a search of the velocity
change ``Δv = impulse / mass`` [m/s]: from ``dv_start`` doubled while the robot stands (up to
``dv_max``), then halved between the largest survived and the smallest fallen until they are
``dv_tolerance`` apart (:class:`PushSearch`). The phases are fractions of the middle stride of the
plan (two steps from the start of the middle step: 0 the first step's start, 0.25 its middle, 0.5
the second step's start, 0.75 its middle).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from qpgait.robustness.perturb import Perturbation

__all__ = [
    "CATEGORIES",
    "CONTROLLERS",
    "Controller",
    "PushSearch",
    "PushSettings",
    "Ranges",
    "Trial",
    "bisect_push",
    "push_phases",
    "register_controller",
    "sampled_trials",
]

CATEGORIES: dict[str, tuple[str, ...]] = {
    "model": ("masses", "trunk_com"),
    "actuator": ("gains", "latency"),
    "contact": ("friction", "tilt", "terrain"),
    "sensor": ("imu", "encoders"),
    "combined": ("all",),
}


@dataclass(frozen=True)
class Ranges:
    """How far the sampled trials perturb the plant (SI units; see the module docstring)."""

    mass_spread: float = 0.10
    com_shift: float = 0.02
    gain_spread: float = 0.30
    latency: tuple[float, float] = (0.002, 0.010)
    effort_scale: float = 1.0
    friction: tuple[float, float] = (0.4, 1.0)
    tilt: float = math.radians(2.0)
    terrain: float = 0.005
    imu_bias: float = math.radians(0.5)
    imu_noise: float = math.radians(0.2)
    gyro_noise: float = 0.01
    encoder_noise: float = 5e-4
    encoder_rate_noise: float = 0.02


@dataclass(frozen=True)
class PushSettings:
    """The push grid and search (SI units; see the module docstring)."""

    directions: int = 8
    phases: tuple[float, ...] = (0.0, 0.25, 0.5, 0.75)
    duration: float = 0.1
    dv_start: float = 0.1
    dv_max: float = 1.6
    dv_tolerance: float = 0.025
    recover: float = 2.0


@dataclass(frozen=True)
class Trial:
    """One simulation: an id (the row's key), its category and kind, the perturbation, and for
    pushes the cell (direction index, phase index) and the probe's Δv [m/s]."""

    trial_id: str
    index: int
    category: str
    kind: str
    perturbation: Perturbation
    push_cell: tuple[int, int] | None = None
    push_dv: float | None = None
    push_phase: float | None = None


def _kind(kind: str, r: Ranges, rng: np.random.Generator) -> dict[str, Any]:
    """The perturbation fields of one kind, drawn from ``rng``."""
    if kind == "masses":
        return {"mass_spread": r.mass_spread}
    if kind == "trunk_com":
        return {"com_shift": tuple(float(v) for v in rng.uniform(-r.com_shift, r.com_shift, 3))}
    if kind == "gains":
        return {"gain_spread": r.gain_spread, "effort_scale": r.effort_scale}
    if kind == "latency":
        return {"latency": float(rng.uniform(*r.latency)), "effort_scale": r.effort_scale}
    if kind == "friction":
        return {"friction": float(rng.uniform(*r.friction))}
    if kind == "tilt":
        return {
            "tilt": float(rng.uniform(0.0, r.tilt)),
            "tilt_azimuth": float(rng.uniform(-math.pi, math.pi)),
        }
    if kind == "terrain":
        return {"terrain_amplitude": r.terrain}
    if kind == "imu":
        bias = rng.uniform(-r.imu_bias, r.imu_bias, 2)
        return {
            "imu_bias": (float(bias[0]), float(bias[1])),
            "imu_noise": r.imu_noise,
            "gyro_noise": r.gyro_noise,
        }
    if kind == "encoders":
        return {"encoder_noise": r.encoder_noise, "encoder_rate_noise": r.encoder_rate_noise}
    raise ValueError(f"unknown kind {kind!r}")


def sampled_trials(trials: int, seed: int, ranges: Ranges | None = None) -> list[Trial]:
    """The nominal trial, then ``trials`` trials of every kind (see the module docstring); the
    same ``seed`` gives the same trials."""
    r = ranges or Ranges()
    out = [Trial("nominal", 0, "nominal", "nominal", Perturbation(seed=seed))]
    kinds = [(c, k) for c, ks in CATEGORIES.items() for k in ks]
    for ki, (category, kind) in enumerate(kinds):
        for i in range(trials):
            rng = np.random.default_rng([seed, ki, i])
            trial_seed = int(rng.integers(2**31))
            if kind == "all":
                fields: dict[str, Any] = {}
                for other in [k for c, ks in CATEGORIES.items() if c != "combined" for k in ks]:
                    fields.update(_kind(other, r, rng))
            else:
                fields = _kind(kind, r, rng)
            p = Perturbation(seed=trial_seed, **fields)
            out.append(Trial(f"{kind}-{i}", len(out), category, kind, p))
    return out


# ----------------------------------------------------------------------------- pushes
def push_phases(plan: dict[str, Any], phases: tuple[float, ...]) -> list[float]:
    """Plan-clock times [s] of the push phases (fractions of the middle stride, see the module
    docstring), from ``plan.json``'s steps.

    Raises:
        ValueError: the plan has fewer than two steps.
    """
    steps = plan.get("steps") or []
    if len(steps) < 2:
        raise ValueError("a push needs a plan of two steps or more (plan.json 'steps')")
    i = max(0, min(len(steps) // 2 - 1, len(steps) - 2))
    a, b = steps[i], steps[i + 1]
    out = []
    for f in phases:
        step, frac = (a, 2 * f) if f < 0.5 else (b, 2 * f - 1)
        out.append(float(step["t_start"] + frac * (step["t_end"] - step["t_start"])))
    return out


@dataclass
class PushSearch:
    """The search of the largest survived Δv in one push cell [m/s] (see the module docstring):
    ``next()`` is the next Δv to try (None: done), ``feed(dv, survived)`` its outcome."""

    settings: PushSettings
    survived: float = 0.0
    fallen: float | None = None
    probes: list[tuple[float, bool]] = field(default_factory=list)

    def next(self) -> float | None:
        s = self.settings
        if self.fallen is None:
            dv = s.dv_start if self.survived == 0.0 else 2 * self.survived
            if dv > s.dv_max * (1 + 1e-9):
                return None if self.survived >= s.dv_max * (1 - 1e-9) else s.dv_max
            return dv
        if self.fallen - self.survived <= s.dv_tolerance * (1 + 1e-9):
            return None
        return 0.5 * (self.survived + self.fallen)

    def feed(self, dv: float, survived: bool) -> None:
        self.probes.append((dv, survived))
        if survived:
            self.survived = max(self.survived, dv)
        else:
            self.fallen = dv if self.fallen is None else min(self.fallen, dv)


def bisect_push(survives: Callable[[float], bool], settings: PushSettings | None = None) -> PushSearch:
    """Run a :class:`PushSearch` on ``survives(dv)`` to the end; returns it."""
    search = PushSearch(settings or PushSettings())
    while (dv := search.next()) is not None:
        search.feed(dv, bool(survives(dv)))
    return search


def push_trial(
    cell: tuple[int, int], probe: int, dv: float, t_push: float, phase: float, mass: float, s: PushSettings,
    seed: int, index: int,
) -> Trial:  # fmt: skip
    """The trial of probe ``probe`` (Δv ``dv`` [m/s]) of push cell ``cell`` (direction, phase)."""
    d, ph = cell
    p = Perturbation(
        seed=seed,
        push_impulse=dv * mass,
        push_direction=2 * math.pi * d / s.directions,
        push_time=t_push,
        push_duration=s.duration,
        stop_after=s.recover,
    )
    return Trial(f"push-d{d}-p{ph}-{probe}", index, "push", "push", p, cell, dv, phase)


# ----------------------------------------------------------------------------- controllers
@dataclass(frozen=True)
class Controller:
    """A controller a trial can run: ``run(sim, run, settings, plant)`` replays the run on the
    (perturbed) model with the plant hooks and returns its :class:`~qpgait.sim.SimResult`;
    ``needs_scenario``: it walks the run's scenario (shipped with the task as ``scenario.yaml``)."""

    name: str
    description: str
    run: Callable[..., Any]
    needs_scenario: bool = False


CONTROLLERS: dict[str, Controller] = {}


def register_controller(controller: Controller) -> None:
    """Make ``controller`` a choice of ``qpgait robustness --controller``."""
    CONTROLLERS[controller.name] = controller


def _replay(stabilizer: bool) -> Callable[..., Any]:
    def run(sim: Any, run_data: Any, settings: Any, plant: Any) -> Any:
        from qpgait.sim import replay
        from qpgait.sim.stabilizer import StabilizerSettings

        return replay(
            sim, run_data, replace(settings, stabilizer=StabilizerSettings(enabled=stabilizer)), plant
        )

    return run


def scenario_of(run_data: Any) -> Any:
    """The scenario a run was solved from: the copy shipped with the benchmark's task
    (``scenario.yaml`` in the run's directory) or the summary's ``scenario_file``.

    Raises:
        ValueError: neither is there (a closed-loop trial walks the scenario's online walker).
    """
    from pathlib import Path

    shipped = Path(run_data.run_dir) / SCENARIO_FILE if getattr(run_data, "run_dir", None) else None
    named = run_data.summary.get("scenario_file")
    if isinstance(named, str) and Path(named).is_file():
        return Path(named)  # its own directory: robot files named relative to it resolve
    if shipped is not None and shipped.is_file():
        return shipped
    raise ValueError(f"the closed-loop controller needs the run's scenario; {named!r} is not a file")


SCENARIO_FILE = "scenario.yaml"
"""The name of the run's scenario in a benchmark task's files (for the closed-loop controller)."""


def _closed_loop(run_name: str) -> Callable[..., Any]:
    def run(sim: Any, run_data: Any, settings: Any, plant: Any) -> Any:
        from qpgait.control.trial import WALKER_MODE, default_commands
        from qpgait.online import WalkerSettings
        from qpgait.online.sim import OnlineSimSettings, simulate_online

        scenario = scenario_of(run_data)
        c = _controller_settings(run_name)
        steps = max(2, len(getattr(run_data, "footholds", [])) - 3)  # the plan's steps, its closing one last
        s = OnlineSimSettings(
            model=settings.model,
            walker=WalkerSettings(mode=WALKER_MODE),
            stabilizer=c.stabilizer,
            step_adjustment=c.step_adjustment,
            feedforward=c.feedforward,
            sole_polygon=c.sole_polygon,
        )
        return simulate_online(scenario, default_commands(scenario, steps), s, sim_model=sim, plant=plant)

    return run


def _controller_settings(name: str) -> Any:
    from qpgait.control.controller import ControllerSettings

    return ControllerSettings.named(name)


register_controller(Controller("open_loop", "the plan's joints and feedforward, no feedback", _replay(False)))
register_controller(
    Controller("stabilizer", "open loop + the DCM stabilizer of qpgait simulate --stabilizer", _replay(True))
)
register_controller(
    Controller(
        "closed",
        "qpgait.control's Controller in the loop: the online walker of the run's scenario, the DCM "
        "stabilizer and the step adjustment",
        _closed_loop("step"),
        needs_scenario=True,
    )
)
register_controller(
    Controller(
        "closed_ankle",
        "qpgait.control's Controller in the loop, the stabilizer without the step adjustment",
        _closed_loop("ankle"),
        needs_scenario=True,
    )
)
