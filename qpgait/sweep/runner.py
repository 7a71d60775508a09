"""The sweep's driver: its points as Ray tasks (or a plain loop), rows written as they finish.

:func:`run_sweep` opens and locks the output directory, writes ``sweep.json`` (the sweep as
resolved, with its fingerprint), and runs every point not yet in the table:

* **Ray** (default): ``ray.init()`` on this machine with ``workers`` CPUs (default: the usable
  CPUs), or ``ray.init(address=...)`` to join a running cluster. Each point is one task
  (``num_cpus=1``) of :func:`qpgait.sweep.worker.run_point`; what the points share is put in the
  object store once. At most as many tasks are in flight as there are CPUs (``workers`` or the
  cluster's), so a task submitted starts at once and its timeout counts from then.
* **A point that fails is a row**: an exception inside the point (``error``), a point still
  running after ``timeout_s`` (its task is cancelled with ``force=True``, which ends its worker
  process: ``timeout``), a worker process or node that dies (Ray runs the task again up to
  ``retries`` times, then ``worker_died``). The sweep goes on.
* **Interrupted** (Ctrl-C, SIGTERM), the driver leaves the tasks in flight to Ray to stop (a local
  Ray is shut down; a cluster ends a departed driver's tasks), writes the Parquet file and
  ``sweep.json`` (``"status": "interrupted"``) and re-raises; every finished point is already in
  ``results.csv``, and ``resume=True`` runs only the others.
* ``sequential=True`` runs the points one after the other in this process (no Ray; no timeout):
  the baseline of the throughput figures.

Progress is reported through a callback (the CLI prints it on stderr); the library prints nothing.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import platform
import signal
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from qpgait import __version__, interrupts
from qpgait.errors import InputError
from qpgait.sweep.metrics import feasible
from qpgait.sweep.points import Point
from qpgait.sweep.results import CSV_NAME, PARQUET_NAME, ResultsStore, columns_for, require_pyarrow
from qpgait.sweep.spec import SweepSpec
from qpgait.sweep.worker import PointTask, run_point

log = logging.getLogger(__name__)

__all__ = ["RAY_HINT", "SWEEP_JSON", "Progress", "SweepOutcome", "require_ray", "run_sweep", "usable_cpus"]

SWEEP_JSON = "sweep.json"
RAY_HINT = 'pip install "qpgait[sweep]"'
#: Files of a sweep's output directory (replaced by a new sweep, kept by --resume); with the
#: report's files (:data:`qpgait.sweep.report.REPORT_FILES`), the sweep's result set.
SWEEP_FILES = (SWEEP_JSON, CSV_NAME, PARQUET_NAME)
_clock = time.monotonic


def require_ray():
    """Import and return ``ray``.

    Raises:
        InputError: Ray is not installed (the message names the extra).
    """
    try:
        import ray
    except ImportError:
        raise InputError(
            f"qpgait sweep runs its points on Ray, which is not installed: {RAY_HINT} "
            "(or run them one by one in this process with --sequential)"
        ) from None
    return ray


def usable_cpus() -> int:
    """CPUs this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


@dataclass
class Progress:
    """Where a sweep stands (passed to the progress callback after every finished point).

    Attributes:
        done: points with a row (including those of earlier sessions).
        total: points of the sweep.
        failed: points whose row is not ``ok`` (error, timeout, worker_died).
        resumed: rows kept from earlier sessions.
        elapsed_s: wall time of this session [s].
        rate: points finished per second in this session.
        eta_s: estimated time to the end [s] (None before the first point).
        row: the row just written (None for the first call).
    """

    done: int
    total: int
    failed: int
    resumed: int
    elapsed_s: float
    rate: float
    eta_s: float | None
    row: dict[str, Any] | None = None


@dataclass
class SweepOutcome:
    """What :func:`run_sweep` did.

    Attributes:
        out_dir: the output directory.
        rows: every point's row (by index).
        ran: points run in this session; resumed: rows kept from before.
        wall_s: wall time of this session [s]; startup_s: of which starting or joining Ray [s].
        rate: points per second once Ray was up (``ran / (wall_s - startup_s)``).
        mode: ``ray`` or ``sequential``; slots: tasks in flight at most.
        address: the Ray address (None: a local Ray started here).
        cache: ``workers`` seen and their caches' summed ``hits`` / ``misses`` per kind.
    """

    out_dir: Path
    rows: list[dict[str, Any]]
    ran: int
    resumed: int
    wall_s: float
    rate: float
    mode: str
    slots: int
    address: str | None = None
    startup_s: float = 0.0
    cache: dict[str, Any] = field(default_factory=dict)

    @property
    def counts(self) -> dict[str, int]:
        """Rows per status, and ``feasible``."""
        out: dict[str, int] = {}
        for r in self.rows:
            out[r["status"]] = out.get(r["status"], 0) + 1
        out["feasible"] = sum(bool(r.get("feasible")) for r in self.rows)
        return out


# ----------------------------------------------------------------------------- sweep.json
def _sweep_doc(spec: SweepSpec) -> dict[str, Any]:
    f = spec.file
    return {
        "name": spec.name,
        "qpgait": __version__,
        "sweep_file": str(spec.path) if spec.path else spec.source,
        "fingerprint": spec.fingerprint,
        "scenario": spec.base_label,
        "scenario_path": str(spec.base_path) if spec.base_path else None,
        "axes": {k: a.model_dump(exclude_none=True) for k, a in f.axes.items()},
        "samples": f.samples,
        "sampling": f.sampling,
        "seed": f.seed,
        "max_steps": f.max_steps,
        "simulate": f.simulate,
        "metrics": spec.metrics,
        "objective": {spec.objective.goal + "imize": spec.objective.metric},
        "constraints": {k: c.model_dump(exclude_none=True) for k, c in spec.constraints.items()},
        "pareto": list(spec.pareto),
        "timeout_s": f.timeout_s,
        "retries": f.retries,
        "points": len(spec.points),
        "base_scenario": spec.base_doc,
        "sessions": [],
        "status": "running",
    }


def _read_json(path: Path) -> dict[str, Any] | None:
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return doc if isinstance(doc, dict) else None


def _write_json(out, doc: dict[str, Any]) -> None:
    out.write_text(SWEEP_JSON, json.dumps(doc, indent=2, default=str) + "\n")


# ----------------------------------------------------------------------------- rows
def _failure_row(point: Point, status: str, error: str) -> dict[str, Any]:
    return {
        "index": point.index,
        "point_id": point.point_id,
        "status": status,
        "error": " ".join(error.split())[:500],
    }


def _with_params(spec: SweepSpec, point: Point, row: dict[str, Any]) -> dict[str, Any]:
    row = dict(row)
    row.update(point.params)
    row["feasible"] = feasible(row, spec.constraints)
    return row


class _Recorder:
    """Writes rows and reports progress."""

    def __init__(
        self, spec: SweepSpec, store: ResultsStore, progress: Callable[[Progress], None] | None, resumed: int
    ):
        self.spec, self.store, self.progress = spec, store, progress
        self.total = len(spec.points)
        self.resumed = resumed
        self.ran = 0
        self.t0 = _clock()
        self.failed = sum(r["status"] != "ok" for r in store.rows.values())
        self.caches: dict[str, dict] = {}  # worker -> its cache counts (cumulative, the latest)

    def cache_counts(self) -> dict[str, Any]:
        """The workers' cache hits and misses, summed over the workers seen."""
        out: dict[str, Any] = {"workers": len(self.caches), "hits": {}, "misses": {}}
        for counts in self.caches.values():
            for what in ("hits", "misses"):
                for k, v in (counts.get(what) or {}).items():
                    out[what][k] = out[what].get(k, 0) + int(v)
        return out

    def report(self, row: dict[str, Any] | None) -> None:
        if self.progress is None:
            return
        elapsed = _clock() - self.t0
        rate = self.ran / elapsed if elapsed > 0 and self.ran else 0.0
        done = len(self.store.rows)
        eta = (self.total - done) / rate if rate > 0 else None
        self.progress(Progress(done, self.total, self.failed, self.resumed, elapsed, rate, eta, row))

    def add(self, point: Point, row: dict[str, Any]) -> None:
        if isinstance(row.get("_cache"), dict) and row.get("worker"):
            self.caches[str(row["worker"])] = row["_cache"]
        previous = self.store.rows.get(point.point_id)
        if previous is not None and previous["status"] != "ok":
            self.failed -= 1
        # the row, written (and synced) to results.csv, and the session's count of it go together:
        # a Ctrl-C in between would leave a row that sweep.json's "points_run" does not count
        guard = interrupts.current
        with guard.deferred() if guard is not None else contextlib.nullcontext():
            stored = self.store.add(_with_params(self.spec, point, row))
            self.ran += 1
            self.failed += stored["status"] != "ok"
        if guard is not None:
            guard.check()  # (a signal that came during the write stops the sweep now)
        self.store.write_parquet()
        self.report(stored)


# ----------------------------------------------------------------------------- drivers
def _task(spec: SweepSpec, out_dir: Path) -> PointTask:
    return PointTask(
        base_doc=spec.base_doc,
        base_path=str(spec.base_path) if spec.base_path else None,
        source=spec.source,
        name=spec.name,
        max_steps=spec.file.max_steps,
        simulate=spec.file.simulate,
        metrics=tuple(spec.metrics),
        runs_dir=str(out_dir / "runs") if spec.file.keep_runs else None,
    )


def _run_sequential(spec: SweepSpec, todo: list[Point], task: PointTask, rec: _Recorder) -> None:
    for point in todo:
        rec.add(point, run_point(task, point.index, point.point_id, point.params))


#: Ray's settings (environment variables, read when it joins) for joining a cluster: one attempt
#: to reach its GCS instead of 20
JOIN_SETTINGS = {"RAY_gcs_server_port_wait_time_s": "1", "RAY_py_gcs_connect_timeout_s": "5"}

#: how long joining a cluster may wait for its address to answer [s] (Ray itself retries for minutes)
CONNECT_TIMEOUT_S = 3.0


def _host_port(address: str) -> tuple[str, int] | None:
    """``(host, port)`` of ``HOST:PORT`` or ``ray://HOST:PORT``; None for ``auto``, ``local`` or
    an address whose form Ray resolves itself."""
    text = address.strip()
    if "://" in text:
        scheme, _, text = text.partition("://")
        if scheme != "ray":
            return None
    host, sep, port = text.rpartition(":")
    host = host.strip("[]")
    if not sep or not host or not port.isdigit():
        return None
    return host, int(port)


def check_reachable(address: str, timeout_s: float = CONNECT_TIMEOUT_S) -> None:
    """Raise :class:`InputError` unless ``address``'s host accepts a TCP connection on its port
    within ``timeout_s`` (an unreachable cluster fails in seconds, before Ray's long retries)."""
    import socket

    hp = _host_port(address)
    if hp is None:
        return
    host, port = hp
    if not 0 < port < 65536:
        raise InputError(f"got {address!r}; the port must be 1 to 65535", field="--address")
    try:
        with socket.create_connection((host, port), timeout=timeout_s):
            pass
    except OSError as exc:
        why = f"no answer within {timeout_s:g} s" if isinstance(exc, TimeoutError) else exc.strerror or exc
        raise InputError(
            f"cannot join the Ray cluster at {address!r}: nothing answers on {host}:{port} ({why}); "
            "start it with 'ray start --head' or give its address",
            field="--address",
        ) from None


def _ray_init(ray, address: str | None, workers: int | None, verbose: bool) -> bool:
    """Start or join Ray; returns whether this call started it (and so must shut it down)."""
    if ray.is_initialized():
        return False
    if address:
        check_reachable(address)
        # something answers, maybe not Ray: one attempt (45 s measured on a web server's port;
        # Ray's default retries 20 times, 15 minutes)
        for name, value in JOIN_SETTINGS.items():
            os.environ.setdefault(name, value)
    kwargs: dict[str, Any] = {
        "logging_level": logging.INFO if verbose else logging.ERROR,
        "log_to_driver": verbose,
    }
    saved = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        with contextlib.ExitStack() as quiet:
            if address and not verbose:  # Ray's C++ core writes its retries to fd 2, not the terminal
                quiet.enter_context(_stderr_to_devnull())
            _init(ray, address, workers, kwargs)
    except (ConnectionError, ValueError, RuntimeError) as exc:
        where = f"the Ray cluster at {address!r}" if address else "a local Ray"
        raise InputError(
            f"cannot start or join {where}: {' '.join(str(exc).split())[:300]}",
            field="--address" if address else None,
        ) from None
    finally:  # Ray may install its own handlers: the caller's (the CLI's clean stop) stay in charge
        for s, h in saved.items():
            with contextlib.suppress(ValueError, TypeError, OSError):
                if h is not None:
                    signal.signal(s, h)
    return True


@contextlib.contextmanager
def _stderr_to_devnull():
    """File descriptor 2 on /dev/null for the block (C++ code writes there, past ``sys.stderr``)."""
    import sys

    with contextlib.suppress(AttributeError, ValueError, OSError):
        sys.stderr.flush()
    try:
        saved = os.dup(2)
    except OSError:  # no fd 2 at all
        yield
        return
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def _init(ray, address: str | None, workers: int | None, kwargs: dict[str, Any]) -> None:
    """``ray.init`` joining ``address``, or starting a local Ray of ``workers`` CPUs."""
    if address:
        ray.init(address=address, **kwargs)
        return
    # address="local": a new Ray of its own, even when `ray start` runs on this machine;
    # workers at the driver's priority (Ray's default, nice 15, leaves them only the CPU
    # time other jobs of the machine do not take: the sweep would be slower than a loop)
    local = {"address": "local", "num_cpus": workers or usable_cpus(), "include_dashboard": False}
    try:
        ray.init(**local, _system_config={"worker_niceness": 0}, **kwargs)
    except (TypeError, ValueError):  # a Ray without that setting
        ray.init(**local, **kwargs)


def _run_ray(
    spec: SweepSpec, todo: list[Point], task: PointTask, rec: _Recorder, ray, slots: int, poll_s: float = 0.2
) -> None:
    from ray import exceptions as rex

    remote = ray.remote(num_cpus=1, max_retries=spec.file.retries, retry_exceptions=False)(run_point)
    shared = ray.put(task)
    timeout = float(spec.file.timeout_s)
    pending = deque(todo)
    inflight: dict[Any, tuple[Point, float]] = {}
    try:
        while pending or inflight:
            while pending and len(inflight) < slots:
                point = pending.popleft()
                ref = remote.remote(shared, point.index, point.point_id, point.params)
                inflight[ref] = (point, _clock())
            # the first point to finish ends the wait at once (then any others finished as well)
            ready, rest = ray.wait(list(inflight), num_returns=1, timeout=poll_s)
            if ready and rest:
                ready += ray.wait(rest, num_returns=len(rest), timeout=0)[0]
            for ref in ready:
                point, _t = inflight.pop(ref)
                try:
                    row = ray.get(ref)
                except rex.TaskCancelledError as exc:
                    row = _failure_row(point, "error", f"cancelled: {exc}")
                except (rex.WorkerCrashedError, rex.NodeDiedError, rex.LocalRayletDiedError) as exc:
                    row = _failure_row(
                        point,
                        "worker_died",
                        f"{type(exc).__name__} after {spec.file.retries} "
                        f"retries: {str(exc).splitlines()[0] if str(exc) else ''}",
                    )
                except rex.RayTaskError as exc:  # an error outside the point's own handling
                    cause = getattr(exc, "cause", None) or exc
                    last = (str(cause).strip().splitlines() or [""])[-1]
                    row = _failure_row(point, "error", f"{type(cause).__name__}: {last}")
                except rex.RayError as exc:  # out of memory, object lost, ...
                    row = _failure_row(
                        point, "worker_died", f"{type(exc).__name__}: {str(exc).splitlines()[0]}"
                    )
                rec.add(point, row)
            now = _clock()
            for ref, (point, t0) in list(inflight.items()):
                if now - t0 > timeout:
                    if ray.wait([ref], timeout=0)[0]:
                        continue  # finished after all: its row comes with the next wait
                    with contextlib.suppress(Exception):
                        ray.cancel(ref, force=True)
                    del inflight[ref]
                    rec.add(
                        point, _failure_row(point, "timeout", f"still running after {timeout:g} s; stopped")
                    )
            rec.store.write_parquet()
    finally:
        # Interrupted (or failing), the tasks in flight are not cancelled one by one: force-cancelling
        # tasks that are just completing can abort the driver inside Ray (a failed check in its task
        # manager, seen with Ray 2.61). Ray ends them itself: a local Ray with ray.shutdown(), a
        # cluster when this driver's job ends.
        if inflight:
            log.info("%d points in flight left to Ray to stop", len(inflight))


def run_sweep(
    spec: SweepSpec,
    out_dir: str | Path,
    *,
    address: str | None = None,
    workers: int | None = None,
    resume: bool = False,
    retry_failed: bool = False,
    overwrite: bool = False,
    sequential: bool = False,
    progress: Callable[[Progress], None] | None = None,
    verbose: bool = False,
    hold: Callable[[], Any] | None = None,
) -> SweepOutcome:
    """Run the sweep's points not yet in ``out_dir``'s table (see the module docstring).

    Args:
        spec: from :func:`qpgait.sweep.load_sweep`.
        out_dir: the output directory (created and locked; see :class:`qpgait.outdir.OutputDir`).
        address: a Ray cluster to join (``auto``, ``HOST:6379``, ``ray://HOST:10001``); None: a
            local Ray with ``workers`` CPUs.
        workers: CPUs of the local Ray (default: the usable CPUs), or at most this many points in
            flight on a cluster.
        resume: keep the rows already written and run only the missing points.
        retry_failed: with ``resume``, also run again the points whose row is not ``ok``.
        overwrite: replace a previous sweep's results in ``out_dir`` (else they are refused).
        sequential: run the points in this process, one after the other (no Ray).
        progress: called after every finished point (and once at the start).
        verbose: Ray's own log lines and the workers' output on stderr.
        hold: called once the points are done or interrupted, before the final writes (the CLI
            passes a function that defers signals from then on).

    Returns:
        The :class:`SweepOutcome`.

    Raises:
        InputError: an unusable output directory, results of another sweep there (without
            ``overwrite``), Ray or pyarrow missing, a Ray cluster that cannot be joined.
        KeyboardInterrupt: interrupted (every finished point is written).
    """
    from qpgait.outdir import OutputDir
    from qpgait.sweep.report import REPORT_FILES

    require_pyarrow()
    ray = None if sequential else require_ray()
    if workers is not None and workers < 1:
        raise InputError(f"got {workers}; must be >= 1", field="--workers")
    # the path is checked here, before anything else: not another program's folder, no file of the
    # sweep's a directory (results.csv, results.parquet, the report's), the sweep file not one of them
    out = OutputDir(out_dir, replaces=[*SWEEP_FILES, *REPORT_FILES], inputs={"SWEEP": spec.path})
    out.open()
    store: ResultsStore | None = None
    ray_was_up = ray is not None and ray.is_initialized()
    try:
        previous = _read_json(out.file(SWEEP_JSON))
        has_results = out.file(CSV_NAME).exists() or previous is not None
        if resume and previous is not None and previous.get("fingerprint") != spec.fingerprint:
            raise InputError(
                f"{out.path} holds the results of another sweep ({previous.get('name')!r}, fingerprint "
                f"{previous.get('fingerprint')}; this one: {spec.fingerprint}): its scenario, axes, samples, "
                "max_steps, simulate or metrics differ; use another --out, or --overwrite to replace them",
                field="--resume",
            )
        if resume and previous is None and out.file(CSV_NAME).exists():
            raise InputError(
                f"{out.path} holds a {CSV_NAME} without its {SWEEP_JSON}: which sweep's rows these are "
                "cannot be checked (another sweep's would be adopted as this one's); use another --out, "
                "or --overwrite to replace them",
                field="--resume",
            )
        if has_results and not resume and not overwrite:
            raise InputError(
                f"{out.path} holds a sweep's results ({CSV_NAME}); --resume completes them, --overwrite "
                "replaces them, or choose another --out",
                field="--out",
            )
        columns = columns_for(spec.param_types, spec.metrics)
        if resume:  # read (not changed) before Ray starts: a refusal leaves the directory as it was
            store = ResultsStore(out.path, columns, resume=True)
        rows = store.rows if store is not None else {}
        valid = {p.point_id for p in spec.points}
        for pid in [k for k in rows if k not in valid]:
            rows.pop(pid)  # rows of points this sweep does not have (cannot happen with one fingerprint)
        done = {pid for pid, r in rows.items() if r["status"] == "ok" or not retry_failed}
        todo = [p for p in spec.points if p.point_id not in done]
        t0 = _clock()
        slots = 1
        if todo and not sequential:  # started before any file is written: a failure writes nothing
            _ray_init(ray, address, workers, verbose)
            cpus = int(ray.cluster_resources().get("CPU", 1))
            slots = max(1, min(workers, cpus) if (workers and address) else cpus)
        startup = _clock() - t0
        if store is None:  # a new sweep: the previous one's whole set goes (table and report)
            out.clear([SWEEP_JSON, *SWEEP_FILES[1:], *REPORT_FILES])
            store = ResultsStore(out.path, columns, resume=False)
        doc = previous if resume and previous is not None else _sweep_doc(spec)
        doc["status"] = "running"
        _write_json(out, doc)
        run = _Session(spec, out, doc, store, todo, sequential, address, slots, t0, startup)
        return run.drive(ray, progress, hold)
    finally:
        if store is not None:
            store.close(write=False)  # (written by the session when it ran)
        if ray is not None and not ray_was_up and ray.is_initialized():
            with contextlib.suppress(Exception):
                ray.shutdown()
        out.close(keep=out.has_files())


class _Session:
    """One run of the driver over the points still to do (see :func:`run_sweep`)."""

    def __init__(self, spec, out, doc, store, todo, sequential, address, slots, t0, startup):
        self.spec, self.out, self.doc, self.store, self.todo = spec, out, doc, store, todo
        self.sequential, self.address, self.slots, self.t0, self.startup = (
            sequential,
            address,
            slots,
            t0,
            startup,
        )

    def drive(self, ray, progress, hold) -> SweepOutcome:
        spec, store, todo = self.spec, self.store, self.todo
        resumed = len(store.rows)
        for r in store.rows.values():  # constraints may have changed since they were written
            r["feasible"] = feasible(r, spec.constraints)
        rec = _Recorder(spec, store, progress, resumed)
        task = _task(spec, self.out.path)
        status = "interrupted"
        session = {
            "started": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "points_run": 0,
            "mode": "sequential" if self.sequential else "ray",
            "address": self.address,
            "slots": self.slots,
            "machine": platform.node(),
            "qpgait": __version__,
        }
        log.info(
            "sweep %s: %d points, %d to run (%d rows kept), %s with %d slot(s)",
            spec.name,
            len(spec.points),
            len(todo),
            resumed,
            session["mode"],
            self.slots,
        )
        try:
            rec.t0 = _clock()  # the points' rate and ETA: from the first submission on
            rec.report(None)
            if todo:
                if self.sequential:
                    _run_sequential(spec, todo, task, rec)
                else:
                    _run_ray(spec, todo, task, rec, ray, self.slots)
            status = "complete"
        finally:
            if hold is not None:
                hold()
            wall = _clock() - self.t0
            points_wall = max(0.0, wall - self.startup)
            session.update(
                finished=datetime.now(timezone.utc).isoformat(timespec="seconds"),
                points_run=rec.ran,
                wall_s=round(wall, 3),
                startup_s=round(self.startup, 3),
                points_wall_s=round(points_wall, 3),
                points_per_s=(rec.ran / points_wall) if points_wall > 0 and rec.ran else None,
                worker_cache=rec.cache_counts(),
                status=status,
            )
            self.doc.setdefault("sessions", []).append(session)
            self.doc["status"] = status
            self.doc["rows"] = len(store.rows)
            store.write_parquet(force=True)
            _write_json(self.out, self.doc)
        return SweepOutcome(
            out_dir=self.out.path,
            rows=store.table_rows(),
            ran=rec.ran,
            resumed=resumed,
            wall_s=wall,
            rate=session["points_per_s"] or 0.0,
            mode=session["mode"],
            slots=self.slots,
            address=self.address,
            startup_s=self.startup,
            cache=session["worker_cache"],
        )
