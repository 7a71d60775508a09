"""One trial on a worker: the run and the robot's MuJoCo models built once per process, the
perturbed copy and the controller's replay per trial, the outcome as a row."""

from __future__ import annotations

import hashlib
import json
import logging
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from qpgait.robustness.perturb import PerturbedPlant, add_terrain, perturbed_model
from qpgait.robustness.trials import CONTROLLERS, SCENARIO_FILE, Trial

log = logging.getLogger(__name__)

__all__ = ["RUN_FILES", "TrialTask", "run_trial", "task_for"]

RUN_FILES = ("summary.json", "joints.csv", "plan.json", "knots.csv", "torques.csv")
"""The files of a run directory a trial reads (shipped to the workers, so a cluster needs no
shared disk)."""


@dataclass(frozen=True)
class TrialTask:
    """What every trial of a benchmark shares: the run's files (name → bytes), the controller,
    the replay's time step [s] and the servos' stiffness bound (``ModelSettings.stiffness_bound``,
    None: the gains rule's)."""

    files: dict[str, bytes]
    controller: str
    timestep: float
    fingerprint: str = field(default="")
    stiffness_bound: float | None = None


def task_for(
    run_dir: Path, controller: str, timestep: float, stiffness_bound: float | None = None
) -> TrialTask:
    """The task of a benchmark of the run in ``run_dir``."""
    files = {n: (run_dir / n).read_bytes() for n in RUN_FILES if (run_dir / n).is_file()}
    if CONTROLLERS[controller].needs_scenario:
        scenario = json.loads(files.get("summary.json", b"{}")).get("scenario_file")
        if isinstance(scenario, str) and Path(scenario).is_file():
            files[SCENARIO_FILE] = Path(scenario).read_bytes()
    h = hashlib.sha256(
        json.dumps([controller, timestep] + ([stiffness_bound] if stiffness_bound else [])).encode()
    )
    for name in sorted(files):
        h.update(name.encode())
        h.update(files[name])
    return TrialTask(files, controller, timestep, h.hexdigest()[:16], stiffness_bound)


class _Context:
    """The run and models of one task, in this process."""

    def __init__(self, task: TrialTask):
        from qpgait.robot import load_robot
        from qpgait.rundir import load_run
        from qpgait.sim import ModelSettings, SimSettings, build_sim_model

        self.dir = tempfile.TemporaryDirectory(prefix="qpgait-robustness-")
        for name, data in task.files.items():
            (Path(self.dir.name) / name).write_bytes(data)
        self.run = load_run(self.dir.name)
        self.robot = load_robot(self.run.robot_source)
        self.model_settings = ModelSettings(timestep=task.timestep, stiffness_bound=task.stiffness_bound)
        self.settings = SimSettings(model=self.model_settings)
        self.sim = build_sim_model(self.robot, self.model_settings)
        self._terrain = None
        self._build = build_sim_model

    def sim_for(self, trial: Trial) -> Any:
        if not trial.perturbation.needs_terrain:
            return self.sim
        if self._terrain is None:
            self._terrain = self._build(self.robot, self.model_settings, edit=add_terrain)
        return self._terrain


_contexts: dict[str, _Context] = {}


def _context(task: TrialTask) -> _Context:
    ctx = _contexts.get(task.fingerprint)
    if ctx is None:
        _contexts.clear()
        ctx = _contexts[task.fingerprint] = _Context(task)
    return ctx


def run_trial(task: TrialTask, trial: Trial) -> dict[str, Any]:
    """Run one trial; its row (``status`` ``ok`` with the outcome, or ``error`` with the reason)."""
    from qpgait.sweep.worker import worker_name

    t0, cpu0 = time.perf_counter(), time.process_time()
    row: dict[str, Any] = trial_columns(trial, task.controller)
    try:
        ctx = _context(task)
        sim = perturbed_model(ctx.sim_for(trial), trial.perturbation)
        plant = PerturbedPlant(trial.perturbation)
        result = CONTROLLERS[task.controller].run(sim, ctx.run, ctx.settings, plant)
        m = result.metrics
        row.update(
            status="ok",
            upright=bool(m["upright"]),
            fall_time_s=m["fall_time_s"],
            fall_reason=m["fall_reason"],
            tilt_error_max_rad=m["tilt_error_max_rad"],
            distance_ratio=m["distance_ratio"],
            foot_slip_max_m=m["foot_slip_max_m"],
            torque_saturated_fraction=m["torque_saturated_fraction"],
            simulated_s=m["simulated_s"],
            mass_kg=plant.total_mass,
        )
        if trial.push_dv is not None:
            row["push_impulse_N_s"] = trial.perturbation.push_impulse
    except Exception as exc:  # a trial that fails is a row; the benchmark goes on
        log.warning("trial %s failed: %s", trial.trial_id, exc)
        row.update(status="error", error=f"{type(exc).__name__}: {' '.join(str(exc).split())[:400]}")
    row.update(elapsed_s=time.perf_counter() - t0, cpu_s=time.process_time() - cpu0, worker=worker_name())
    return row


def trial_columns(trial: Trial, controller: str) -> dict[str, Any]:
    """The row's columns that describe the trial (before it runs)."""
    import math

    p = trial.perturbation
    row: dict[str, Any] = {
        "index": trial.index,
        "point_id": trial.trial_id,
        "category": trial.category,
        "kind": trial.kind,
        "controller": controller,
        "seed": p.seed,
        "perturbation": json.dumps(p.changes(), sort_keys=True),
    }
    if trial.push_cell is not None:
        row.update(
            push_direction_deg=math.degrees(p.push_direction),
            push_phase=trial.push_phase,
            push_time_s=p.push_time,
            push_dv_m_s=trial.push_dv,
        )
    return row
