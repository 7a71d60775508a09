"""One trial of a benchmark replayed again (its perturbation is its row's, seeded: the same
replay) into a directory ``qpgait view`` shows: the run's files and the trial's ``sim.csv``."""

from __future__ import annotations

import dataclasses
import json
import shutil
from pathlib import Path

from qpgait.errors import InputError
from qpgait.robustness.perturb import Perturbation, PerturbedPlant, perturbed_model

__all__ = ["perturbation_of", "replay_trial"]


def perturbation_of(row: dict) -> Perturbation:
    """The :class:`Perturbation` of a benchmark row (its ``seed`` and ``perturbation`` JSON)."""
    changes = json.loads(row.get("perturbation") or "{}")
    tuples = {f.name for f in dataclasses.fields(Perturbation) if "tuple" in str(f.type)}
    fields = {k: tuple(v) if k in tuples else v for k, v in changes.items()}
    return Perturbation(seed=int(row["seed"]), **fields)


def replay_trial(out_dir: str | Path, trial_id: str) -> Path:
    """Replay trial ``trial_id`` of the benchmark in ``out_dir`` into ``out_dir/trials/trial_id``.

    Raises:
        InputError: no benchmark there, or no such trial.
    """
    from qpgait.robustness.runner import BENCH_JSON, COLUMNS
    from qpgait.robustness.trials import CONTROLLERS, Trial
    from qpgait.robustness.worker import RUN_FILES, _context, task_for
    from qpgait.sim import write_sim_outputs
    from qpgait.sweep.results import ResultsStore

    out = Path(out_dir)
    try:
        doc = json.loads((out / BENCH_JSON).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        raise InputError(f"no benchmark here ({BENCH_JSON} missing or unreadable)", source=str(out)) from None
    store = ResultsStore(out, COLUMNS, resume=True)
    try:
        row = store.rows.get(trial_id)
    finally:
        store.close(write=False)
    if row is None:
        known = ", ".join(sorted(store.rows)[:8])
        raise InputError(f"no trial {trial_id!r} in results.csv (some there: {known})", field="--view")
    from qpgait.outdir import OutputDir
    from qpgait.sim.outputs import SIM_FILES

    dest = out / "trials" / trial_id
    # checked before the replay, locked, the files replaced as wholes (never through a planted link)
    target = OutputDir(dest, replaces=[*RUN_FILES, *SIM_FILES], label="--view")
    try:
        bench = doc["benchmark"]
        run_dir, controller = Path(bench["run_dir"]), bench["controller"]
        timestep = float(bench["timestep_s"])
    except (KeyError, TypeError, ValueError):
        raise InputError(f"{BENCH_JSON} does not describe its benchmark (benchmark: run_dir, controller, "
                         "timestep_s)", source=str(out)) from None  # fmt: skip
    if not isinstance(controller, str) or controller not in CONTROLLERS:
        raise InputError(f"{BENCH_JSON} names controller {controller!r}; known: {', '.join(CONTROLLERS)}",
                         source=str(out))  # fmt: skip
    task = task_for(run_dir, controller, timestep, bench.get("stiffness_bound"))
    ctx = _context(task)
    p = perturbation_of(row)
    trial = Trial(trial_id, int(row["index"]), row["category"], row["kind"], p)
    sim = perturbed_model(ctx.sim_for(trial), p)
    result = CONTROLLERS[task.controller].run(sim, ctx.run, ctx.settings, PerturbedPlant(p))
    with target:
        with target.replacing(RUN_FILES, first="summary.json"):
            for name in RUN_FILES:
                if (run_dir / name).is_file():
                    shutil.copyfile(run_dir / name, target.file(name))
        write_sim_outputs(result, target, figures=True)
    return dest
