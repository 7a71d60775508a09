"""The benchmark's driver: the trials on Ray (or a plain loop), each one a row of the sweep's
journal (:class:`qpgait.sweep.results.ResultsStore`: ``results.csv`` appended and synced as rows
come, ``results.parquet``), and ``--resume`` that runs each trial once.

The sampled trials are independent and known from the start; the push searches are adaptive:
each cell's next probe depends on its earlier ones, so the cells advance side by side, one probe
in flight per cell. A probe's id names its cell and rank (``push-d3-p1-2``): resumed, a search
replays its probes' outcomes from the journal and goes on from there, so a benchmark stopped at
any moment and resumed runs every trial once and ends as it would have.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import logging
import os
import platform
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from qpgait import __version__, interrupts
from qpgait.errors import InputError
from qpgait.robustness.trials import (
    CONTROLLERS,
    SCENARIO_FILE,
    PushSearch,
    PushSettings,
    Ranges,
    Trial,
    push_phases,
    push_trial,
    sampled_trials,
)
from qpgait.robustness.worker import TrialTask, run_trial, task_for
from qpgait.sweep.results import CSV_NAME, PARQUET_NAME, Column, ResultsStore

log = logging.getLogger(__name__)

__all__ = ["BENCH_JSON", "BenchmarkOutcome", "BenchmarkSpec", "Progress", "run_benchmark"]

BENCH_JSON = "robustness.json"
PUSH_INDEX = 10_000
"""Row index of the first push probe (cell c, probe k: PUSH_INDEX + 100 c + k)."""
_clock = time.monotonic

COLUMNS = [
    Column("index", "int"),
    Column("point_id", "str"),
    Column("status", "str"),
    Column("error", "str"),
    Column("category", "str"),
    Column("kind", "str"),
    Column("controller", "str"),
    Column("seed", "int"),
    Column("perturbation", "str"),
    Column("push_direction_deg", "float"),
    Column("push_phase", "float"),
    Column("push_time_s", "float"),
    Column("push_dv_m_s", "float"),
    Column("push_impulse_N_s", "float"),
    Column("upright", "bool"),
    Column("fall_time_s", "float"),
    Column("fall_reason", "str"),
    Column("tilt_error_max_rad", "float"),
    Column("distance_ratio", "float"),
    Column("foot_slip_max_m", "float"),
    Column("torque_saturated_fraction", "float"),
    Column("simulated_s", "float"),
    Column("mass_kg", "float"),
    Column("elapsed_s", "float"),
    Column("cpu_s", "float"),
    Column("worker", "str"),
    Column("finished", "str"),
]


@dataclass(frozen=True)
class BenchmarkSpec:
    """A benchmark: the run it perturbs, how many trials of each kind and their seed, the
    controller, the replay's time step [s], the ranges, the push grid (None: no pushes) and the
    simulated servos' stiffness bound (``ModelSettings.stiffness_bound`` [N·m/rad per kg·m];
    None: the gains rule's servos)."""

    run_dir: Path
    trials: int = 2
    seed: int = 0
    controller: str = "open_loop"
    timestep: float = 2.5e-4
    ranges: Ranges = field(default_factory=Ranges)
    pushes: PushSettings | None = field(default_factory=PushSettings)
    stiffness_bound: float | None = None

    def document(self) -> dict[str, Any]:
        """The spec as JSON (``robustness.json``)."""
        return {
            "run_dir": str(self.run_dir),
            "trials_per_kind": self.trials,
            "seed": self.seed,
            "controller": self.controller,
            "timestep_s": self.timestep,
            "ranges": dataclasses.asdict(self.ranges),
            "pushes": dataclasses.asdict(self.pushes) if self.pushes else None,
            "stiffness_bound": self.stiffness_bound,
        }


@dataclass
class Progress:
    """Where the benchmark stands: trials with a row (``done``), of them failed (not ``ok``),
    kept from an earlier session (``resumed``); push cells finished of ``cells``; wall time [s]."""

    done: int
    failed: int
    resumed: int
    cells_done: int
    cells: int
    elapsed_s: float
    row: dict[str, Any] | None = None


@dataclass
class BenchmarkOutcome:
    """What :func:`run_benchmark` did: every row, trials run in this session and kept, wall time
    [s], ``ray`` or ``sequential``, the push searches by cell, the document written."""

    out_dir: Path
    rows: list[dict[str, Any]]
    ran: int
    resumed: int
    wall_s: float
    mode: str
    searches: dict[tuple[int, int], PushSearch]
    document: dict[str, Any]


class _Plan:
    """The trials to run: the sampled ones, then each push cell's probes as its search goes."""

    def __init__(self, spec: BenchmarkSpec, mass: float, t_push: list[float]):
        self.spec = spec
        self.fixed = sampled_trials(spec.trials, spec.seed, spec.ranges)
        self.mass, self.t_push = mass, t_push
        s = spec.pushes
        self.cells: list[tuple[int, int]] = (
            [(d, p) for p in range(len(s.phases)) for d in range(s.directions)] if s else []
        )
        self.searches = {c: PushSearch(s) for c in self.cells} if s else {}
        self.waiting: dict[tuple[int, int], str] = {}  # cell -> id of its probe in flight

    def probe(self, cell: tuple[int, int]) -> Trial | None:
        s = self.spec.pushes
        search = self.searches[cell]
        dv = search.next()
        if dv is None or s is None:
            return None
        c = self.cells.index(cell)
        k = len(search.probes)
        d, ph = cell
        return push_trial(
            cell, k, dv, self.t_push[ph], s.phases[ph], self.mass, s, self.spec.seed, PUSH_INDEX + 100 * c + k
        )

    def todo(self, rows: dict[str, dict[str, Any]], inflight: set[str]) -> list[Trial]:
        """Trials to submit now: sampled ones without a row, and each idle cell's next probe
        (the probes with a row fed back to their search first)."""
        out = [t for t in self.fixed if t.trial_id not in rows and t.trial_id not in inflight]
        for cell in self.cells:
            if cell in self.waiting:
                continue
            while (trial := self.probe(cell)) is not None and trial.trial_id in rows:
                self.feed(trial, rows[trial.trial_id])
            if trial is not None and trial.trial_id not in inflight:
                out.append(trial)
        return out

    def feed(self, trial: Trial, row: dict[str, Any]) -> None:
        if trial.push_cell is None:
            return
        self.waiting.pop(trial.push_cell, None)
        # a probe that failed to run (an error) counts as a fall: the search stays below it
        self.searches[trial.push_cell].feed(float(trial.push_dv), bool(row.get("upright")))

    def cells_done(self) -> int:
        return sum(c not in self.waiting and self.searches[c].next() is None for c in self.cells)


def _fingerprint(spec: BenchmarkSpec, task: TrialTask) -> str:
    doc = spec.document()
    doc.pop("run_dir")
    h = hashlib.sha256(json.dumps([doc, task.fingerprint], sort_keys=True).encode())
    return h.hexdigest()[:16]


def _read_json(path: Path) -> dict[str, Any] | None:
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return doc if isinstance(doc, dict) else None


def _holds_only_its_run(out_dir: Path) -> bool:
    """Whether ``out_dir`` holds nothing but ``run/``, a qpgait run directory: the layout of a
    benchmark of a scenario (``qpgait robustness SCENARIO --out OUT`` runs it into ``OUT/run``
    first), before its own files are there."""
    from qpgait.outdir import is_own_name, is_qpgait_output

    try:
        entries = [e for e in os.scandir(out_dir) if not is_own_name(e.name)]
    except OSError:
        return False
    return bool(entries) and all(
        e.name == "run" and e.is_dir(follow_symlinks=False) and is_qpgait_output(e.path) for e in entries
    )


def run_benchmark(
    spec: BenchmarkSpec,
    out_dir: str | Path,
    *,
    address: str | None = None,
    workers: int | None = None,
    resume: bool = False,
    overwrite: bool = False,
    sequential: bool = False,
    progress: Callable[[Progress], None] | None = None,
    verbose: bool = False,
) -> BenchmarkOutcome:
    """Run the benchmark's trials not yet in ``out_dir``'s journal, then write its report
    (``robustness.json``, ``robustness.md``, ``pushes.png``; :mod:`qpgait.robustness.report`).

    Args:
        spec: the benchmark.
        out_dir: output directory (created and locked).
        address: a Ray cluster to join; None: a local Ray with ``workers`` CPUs.
        workers: CPUs of the local Ray (default: the usable CPUs), or trials in flight at most.
        resume: keep the rows already written and run only the others.
        overwrite: replace an earlier benchmark's results in ``out_dir``.
        sequential: run the trials in this process, one after the other (no Ray).
        progress: called after every finished trial.
        verbose: Ray's own log lines.

    Raises:
        InputError: an unknown controller, a run without the files a trial needs, an output
            directory holding another benchmark, Ray or pyarrow missing.
        KeyboardInterrupt: interrupted (every finished trial is written, and the report of them).
    """
    from qpgait.outdir import OutputDir
    from qpgait.robustness.report import MD_NAME, PNG_NAME, write_report
    from qpgait.sweep.results import require_pyarrow
    from qpgait.sweep.runner import _ray_init, require_ray, usable_cpus

    if spec.controller not in CONTROLLERS:
        raise InputError(f"got {spec.controller!r}; allowed: {', '.join(CONTROLLERS)}", field="--controller")
    if spec.trials < 0:
        raise InputError(f"got {spec.trials}; must be >= 0", field="--trials")
    run_dir = Path(spec.run_dir)
    for name in ("summary.json", "joints.csv"):
        if not (run_dir / name).is_file():
            raise InputError(f"not a run directory of qpgait run (no {name})", source=str(run_dir))
    summary = _read_json(run_dir / "summary.json")
    if summary is None or not (summary.get("robot_source") or summary.get("robot")):
        what = "is not a JSON mapping" if summary is None else "names no robot (robot_source)"
        raise InputError(f"{what} (is this a run directory of qpgait run?)",
                         source=str(run_dir / "summary.json"))
    plan_doc = _read_json(run_dir / "plan.json") or {}
    t_push: list[float] = []
    if spec.pushes is not None:
        try:
            t_push = push_phases(plan_doc, spec.pushes.phases)
        except ValueError as exc:
            raise InputError(f"{exc}; or --no-pushes", source=str(run_dir / "plan.json")) from None
    require_pyarrow()
    ray = None if sequential else require_ray()
    task = task_for(run_dir, spec.controller, spec.timestep, spec.stiffness_bound)
    if CONTROLLERS[spec.controller].needs_scenario and SCENARIO_FILE not in task.files:
        named = summary.get("scenario_file")
        raise InputError(  # (else every trial would be a row of this same error)
            f"--controller {spec.controller} walks the run's scenario; its scenario_file {named!r} is not "
            "a file here (give the scenario itself as RUN_OR_SCENARIO)",
            source=str(run_dir / "summary.json"),
        )
    fingerprint = _fingerprint(spec, task)
    from qpgait.robot import load_robot

    mass = float(load_robot(summary.get("robot_source") or summary.get("robot")).mass)

    out = OutputDir(out_dir, foreign_ok=_holds_only_its_run(Path(out_dir)))
    out.open()
    store: ResultsStore | None = None
    ray_was_up = ray is not None and ray.is_initialized()
    try:
        previous = _read_json(out.file(BENCH_JSON))
        if resume and previous is not None and previous.get("fingerprint") != fingerprint:
            raise InputError(
                f"{out.path} holds another benchmark (fingerprint {previous.get('fingerprint')}, this one "
                f"{fingerprint}: its run, trials, seed, controller, ranges or pushes differ); use another "
                "--out, or --overwrite",
                field="--resume",
            )
        if (out.file(CSV_NAME).exists() or previous is not None) and not resume and not overwrite:
            raise InputError(
                f"{out.path} holds a benchmark's results; --resume completes them, --overwrite replaces "
                "them, or choose another --out",
                field="--out",
            )
        if not resume:
            out.clear((BENCH_JSON, CSV_NAME, PARQUET_NAME, MD_NAME, PNG_NAME))  # (no old report left)
        store = ResultsStore(out.path, COLUMNS, resume=resume)
        plan = _Plan(spec, mass, t_push)
        resumed = len(store.rows)
        doc = previous if resume and previous is not None else {}
        doc.update(
            fingerprint=fingerprint,
            benchmark=spec.document(),
            robot=summary.get("robot"),
            scenario=summary.get("scenario"),
            mass_kg=mass,
            push_times_s=t_push,
            status="running",
        )
        doc.setdefault("sessions", [])
        out.write_text(BENCH_JSON, json.dumps(doc, indent=2, default=str) + "\n")
        session: dict[str, Any] = {
            "started": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "mode": "sequential" if sequential else "ray",
            "address": address,
            "machine": platform.node(),
            "qpgait": __version__,
        }
        t0 = _clock()
        ran = 0
        status = "interrupted"

        def record(trial: Trial, row: dict[str, Any]) -> None:
            nonlocal ran
            guard = interrupts.current  # the row and its count go together (a signal waits)
            with guard.deferred() if guard is not None else contextlib.nullcontext():
                stored = store.add(row)
                ran += 1
                plan.feed(trial, stored)
            if guard is not None:
                guard.check()
            store.write_parquet()
            if progress is not None:
                failed = sum(r["status"] != "ok" for r in store.rows.values())
                progress(
                    Progress(
                        len(store.rows),
                        failed,
                        resumed,
                        plan.cells_done(),
                        len(plan.cells),
                        _clock() - t0,
                        stored,
                    )
                )

        try:
            if sequential:
                while todo := plan.todo(store.rows, set()):
                    for trial in todo:
                        record(trial, run_trial(task, trial))
            elif plan.todo(store.rows, set()):  # (a complete benchmark resumed: the report only)
                _ray_init(ray, address, workers, verbose)
                cpus = int(ray.cluster_resources().get("CPU", 1))
                slots = (
                    max(1, min(workers, cpus) if workers else cpus) if address else (workers or usable_cpus())
                )
                session["slots"] = slots
                _drive_ray(ray, plan, store, task, slots, record)
            status = "complete"
        finally:
            guard = interrupts.current
            hold = guard.deferred() if guard is not None else contextlib.nullcontext()
            with hold:  # the final writes are not cut by a second signal
                wall = _clock() - t0
                session.update(
                    finished=datetime.now(timezone.utc).isoformat(timespec="seconds"),
                    trials_run=ran,
                    wall_s=round(wall, 3),
                    status=status,
                )
                doc["sessions"].append(session)
                doc["status"] = status
                rows = store.table_rows()
                try:
                    doc.update(write_report(out, rows, plan.searches, spec, doc))
                except Exception:  # the journal and robustness.json are written all the same
                    log.exception("the report of %s could not be written", out.path)
                store.write_parquet(force=True)
                out.write_text(BENCH_JSON, json.dumps(doc, indent=2, default=str) + "\n")
        return BenchmarkOutcome(out.path, rows, ran, resumed, wall, session["mode"], plan.searches, doc)
    finally:
        if store is not None:
            store.close(write=False)
        if ray is not None and not ray_was_up and ray.is_initialized():
            with contextlib.suppress(Exception):
                ray.shutdown()
        out.close(keep=out.has_files())


def _drive_ray(ray, plan: _Plan, store: ResultsStore, task: TrialTask, slots: int, record) -> None:
    """Keep ``slots`` trials in flight on Ray until every trial has a row."""
    from ray import exceptions as rex

    remote = ray.remote(num_cpus=1, max_retries=1, retry_exceptions=False)(run_trial)
    shared = ray.put(task)
    inflight: dict[Any, Trial] = {}
    try:
        while True:
            ids = {t.trial_id for t in inflight.values()}
            for trial in plan.todo(store.rows, ids)[: max(0, slots - len(inflight))]:
                inflight[remote.remote(shared, trial)] = trial
                if trial.push_cell is not None:
                    plan.waiting[trial.push_cell] = trial.trial_id
            if not inflight:
                return
            ready, _ = ray.wait(list(inflight), num_returns=1, timeout=1.0)
            for ref in ready:
                trial = inflight.pop(ref)
                try:
                    row = ray.get(ref)
                except rex.RayError as exc:  # the worker died, the task was lost, ...
                    from qpgait.robustness.worker import trial_columns

                    first = (str(exc).strip().splitlines() or [""])[0]
                    row = {**trial_columns(trial, task.controller), "status": "error", "error": first[:400]}
                record(trial, row)
    finally:
        if inflight:
            log.info("%d trials in flight left to Ray to stop", len(inflight))
