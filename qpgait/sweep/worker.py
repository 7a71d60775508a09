"""One point of a sweep, as a Ray task runs it (and as ``--sequential`` runs it in the driver).

:func:`run_point` builds the point's scenario, plans, solves, analyses the balance
(:func:`qpgait.scenario.execute`), optionally replays the walk in MuJoCo, and returns the point's
row: its metrics, or its error. It never raises for a point that fails: an exception becomes a row
with ``status: error`` and the error's one-line text.

**Per-worker caches.** A Ray worker process runs many points; what does not change between them is
built once per process (:class:`WorkerCache`): the loaded robot per (robot, joint-limit
overrides) — 0.75 s for the G1 —, the preview controller per (dt, z_c, g, horizon, Qe, R) — its
Riccati solution and gains —, and the MuJoCo model per robot. The cache is a
:class:`qpgait.scenario.build.RunCache`, which ``prepare_run(..., cache=)`` asks for its robot and
preview controller. Cached objects are not mutated by a run
(tested: a point run after another on cached objects gives the same figures as run fresh).
"""

from __future__ import annotations

import logging
import os
import socket
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from qpgait.errors import InputError
from qpgait.scenario.build import RunCache

log = logging.getLogger(__name__)

__all__ = ["PointTask", "WorkerCache", "cache", "run_point"]

_clock = time.perf_counter
#: Longest error text kept in a row [characters].
MAX_ERROR = 500


@dataclass(frozen=True)
class PointTask:
    """What every point of a sweep shares (sent once to the cluster, ``ray.put``).

    Attributes:
        base_doc: the base scenario document (see :class:`qpgait.sweep.spec.SweepSpec`).
        base_path: the file its relative paths are resolved against (a string; None: the cwd).
        source: the sweep file as named (for messages).
        name: the sweep's name.
        max_steps: walk only the first N steps.
        simulate: replay in MuJoCo.
        metrics: the metrics to return.
        runs_dir: keep each point's run directory under this directory (None: a temporary one).
    """

    base_doc: dict[str, Any]
    base_path: str | None
    source: str
    name: str
    max_steps: int | None
    simulate: bool
    metrics: tuple[str, ...]
    runs_dir: str | None = None


@dataclass
class WorkerCache(RunCache):
    """What a worker process keeps between points (see the module docstring).

    Attributes:
        robots: (robot reference, limits) -> :class:`~qpgait.robot.Robot`.
        previews: (dt, z_c, g, horizon, Qe, R) -> :class:`~qpgait.gait.PreviewController`.
        sim_models: (robot reference, limits) -> :class:`~qpgait.sim.SimModel`.
        hits, misses: lookups answered from the cache / built, per kind.
    """

    robots: dict[tuple, Any] = field(default_factory=dict)
    previews: dict[tuple, Any] = field(default_factory=dict)
    sim_models: dict[tuple, Any] = field(default_factory=dict)
    hits: dict[str, int] = field(default_factory=lambda: {"robot": 0, "preview": 0, "sim_model": 0})
    misses: dict[str, int] = field(default_factory=lambda: {"robot": 0, "preview": 0, "sim_model": 0})
    #: most entries of each kind (a sweep over many robots or heights stays bounded in memory)
    max_entries: int = 32

    def clear(self) -> None:
        """Forget everything (and the counts)."""
        self.robots.clear()
        self.previews.clear()
        self.sim_models.clear()
        for d in (self.hits, self.misses):
            for k in d:
                d[k] = 0

    def _get(self, kind: str, store: dict, key: tuple, build) -> Any:
        if key in store:
            self.hits[kind] += 1
            return store[key]
        self.misses[kind] += 1
        value = build()
        if len(store) >= self.max_entries:
            store.pop(next(iter(store)))
        store[key] = value
        return value

    @staticmethod
    def _limits_key(limits: Any) -> tuple:
        return tuple(sorted((str(j), tuple(float(x) for x in v)) for j, v in dict(limits or {}).items()))

    def robot(self, ref: Any, limits: Any = None, limits_source: str | None = None) -> Any:
        """The robot ``load_robot(ref, limits=limits)`` would build, built once."""
        from qpgait.robot import load_robot

        key = (str(ref), self._limits_key(limits))
        return self._get(
            "robot", self.robots, key, lambda: load_robot(ref, limits=limits, limits_source=limits_source)
        )

    def preview(self, dt: float, z_c: float, g: float, preview_time: float, Qe: float, R: float) -> Any:
        """The preview controller of these parameters (:meth:`RunCache.preview`), built once."""
        params = (dt, z_c, g, preview_time, Qe, R)
        key = tuple(float(v) for v in params)
        return self._get("preview", self.previews, key, lambda: super(WorkerCache, self).preview(*params))

    def sim_model(self, robot: Any, ref: str, limits: Any = None) -> Any:
        """The MuJoCo model of ``robot``, built once per (robot, limits)."""
        from qpgait.sim import build_sim_model

        key = (str(ref), self._limits_key(limits))
        return self._get("sim_model", self.sim_models, key, lambda: build_sim_model(robot))

#: The cache of this process.
cache = WorkerCache()


def _one_line(text: str) -> str:
    out = " ".join(str(text).split())
    return out if len(out) <= MAX_ERROR else out[: MAX_ERROR - 3] + "..."


def worker_name() -> str:
    """``host:pid`` of this process."""
    return f"{socket.gethostname()}:{os.getpid()}"


def _walk(task: PointTask, doc: dict[str, Any], label: str):
    from qpgait.scenario import execute, parse_scenario, prepare_run

    base = Path(task.base_path) if task.base_path else None
    scenario = parse_scenario(doc, source=label, path=base)
    setup = prepare_run(scenario, max_steps=task.max_steps, cache=cache)
    result = execute(setup)
    if result.stopped in ("interrupted", "terminated"):  # Ctrl-C reached this process
        from qpgait import interrupts

        guard = interrupts.current
        raise interrupts.Interrupted(guard.received if guard is not None and guard.received else 2)
    return setup, result


def _simulate(task: PointTask, setup, result, point_id: str, speed: float) -> dict[str, Any]:
    from qpgait.scenario import write_outputs
    from qpgait.sim import simulate_run
    from qpgait.sweep.metrics import sim_metrics

    t0 = _clock()
    model = cache.sim_model(setup.robot, setup.robot_source, setup.limits_overrides)
    if task.runs_dir:
        run_dir = Path(task.runs_dir) / point_id
        write_outputs(setup, result, run_dir, figures=False)
        sim = simulate_run(run_dir, sim_model=model)
        from qpgait.sim import write_sim_outputs

        write_sim_outputs(sim, run_dir, figures=False)
    else:
        with tempfile.TemporaryDirectory(prefix="qpgait-sweep-") as tmp:
            write_outputs(setup, result, tmp, figures=False)
            sim = simulate_run(tmp, sim_model=model)
    return sim_metrics(sim.metrics, speed, _clock() - t0)


def run_point(task: PointTask, index: int, point_id: str, params: dict[str, Any]) -> dict[str, Any]:
    """Run one point; returns its row (see the module docstring).

    Row fields: ``index``, ``point_id``, ``status`` (``ok`` or ``error``), ``error`` (None or one
    line), ``worker`` (``host:pid``), ``elapsed_s`` (the point's wall time on its worker [s]), and
    ``task.metrics``. KeyboardInterrupt (Ctrl-C in ``--sequential`` mode) is not caught.
    """
    from qpgait.sweep.metrics import run_metrics
    from qpgait.sweep.points import apply_params

    t0 = _clock()
    row: dict[str, Any] = {
        "index": index,
        "point_id": point_id,
        "status": "ok",
        "error": None,
        "worker": worker_name(),
    }
    values: dict[str, Any] = {}
    label = f"{task.source}: point {index}"
    try:
        doc = apply_params(task.base_doc, params)
        doc["name"] = f"{task.name}-{index}"
        setup, result = _walk(task, doc, label)
        values = run_metrics(setup, result, _clock() - t0)
        if task.simulate:
            values.update(_simulate(task, setup, result, point_id, values["speed_m_s"]))
    except InputError as exc:
        row.update(status="error", error=_one_line(f"InputError: {exc}"))
    except Exception as exc:  # noqa: BLE001 - a failing point is a row, never the end of the sweep
        log.debug("point %d failed", index, exc_info=True)
        row.update(status="error", error=_one_line(f"{type(exc).__name__}: {exc}"))
    for name in task.metrics:
        row[name] = values.get(name)
    row["elapsed_s"] = _clock() - t0
    row["_cache"] = {"hits": dict(cache.hits), "misses": dict(cache.misses)}  # for the session's record
    return row
