"""What a run writes: ``summary.json``, ``knots.csv``, ``joints.csv``, ``updates.csv``, ``plan.json``
and figures.

Everything is in SI units (m, s, rad); column names carry their unit where it is not obvious.
Writing works for partial results (interrupted or strict-stopped walks): the files then hold the
knots that were solved, and ``summary.json`` says why the walk stopped.
"""

from __future__ import annotations

import csv
import datetime as _dt
import json
import logging
import math
import os
import platform
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

from qpgait import __version__
from qpgait.gait import GaitPlan
from qpgait.outdir import OutputDir, atomic_path, atomic_write_text
from qpgait.scenario.build import RunSetup
from qpgait.walk import WalkResult

log = logging.getLogger(__name__)

__all__ = [
    "distance_walked",
    "knot_rows",
    "plan_document",
    "summary_document",
    "versions",
    "write_outputs",
]

MAX_TRACE_POINTS = 2000
_ANGULAR = ("base_orientation", "swing_foot_rot")
_BACKEND_PACKAGES = {"placo": "placo", "pink": "pin-pink"}


def _package_version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def _backend(solver: str) -> dict[str, str | None]:
    """Name and version of the package that does the solving for solver name ``solver``."""
    if solver == "qp" or solver.startswith("qp:"):
        from qpgait.ik import registry

        name = solver.split(":", 1)[1] if ":" in solver else getattr(registry, "DEFAULT_QP", "daqp")
        return {"name": name, "version": _package_version(name)}
    if solver in _BACKEND_PACKAGES:
        dist = _BACKEND_PACKAGES[solver]
        return {"name": dist, "version": _package_version(dist)}
    return {"name": "numpy", "version": np.__version__}  # the pseudo-inverse family


def versions(solver: str) -> dict[str, Any]:
    """Versions of qpgait, pinocchio (``pin``), placo, qpsolvers, the solver backend, numpy, python,
    and whether qpgait's compiled kernels were used (:func:`qpgait.kinematics.kernels.status`)."""
    from qpgait.kinematics import kernels

    return {
        "qpgait": __version__,
        "kernels": kernels.status(),
        "pin": _package_version("pin"),
        "placo": _package_version("placo"),
        "qpsolvers": _package_version("qpsolvers"),
        "backend": _backend(solver),
        "numpy": np.__version__,
        "python": platform.python_version(),
    }


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine() -> dict[str, Any]:
    """CPU model, number of usable CPUs and platform of this machine."""
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return {"cpu": _cpu_model(), "cpus": usable, "platform": platform.platform()}


def distance_walked(plan: GaitPlan, result: WalkResult) -> list[float]:
    """Displacement of the feet midpoint from the start to the last solved knot, ``[x, y]`` [m].

    The stance foot of the last solved step stands where the previous step's swing foot actually
    landed (the walk re-roots there); the swing foot is where the last knot left it.
    """
    if not result.knots:
        return [0.0, 0.0]
    last = result.knots[-1]
    previous = [k for k in result.knots if k.step == last.step - 1 and k.p_world_swing is not None]
    if previous:
        stance = np.asarray(previous[-1].p_world_swing[:2])
    else:
        stance = np.asarray(plan.knots[last.index].T_world_stance[:2, 3])
    mid = 0.5 * (stance + np.asarray(last.p_world_swing[:2]))
    return [float(v) for v in mid - plan.footsteps.initial_midpoint]


def summary_document(setup: RunSetup, result: WalkResult) -> dict[str, Any]:
    """The content of ``summary.json``: the walk's figures plus the run's context."""
    doc: dict[str, Any] = {"scenario": setup.name}
    doc.update(result.summary())
    scenario = setup.scenario
    step_period = scenario.gait.single_support + scenario.gait.double_support
    doc.update(
        {
            "scenario_file": str(scenario.source) if scenario.source is not None else None,
            "robot_source": setup.robot_source,
            "limits_overrides": setup.limits_overrides,
            "solver_name": setup.solver_name,
            "solver_options": setup.solver_options,
            "tasks": setup.tasks_source,
            "task_stack": setup.stack.model_dump(mode="json"),
            "max_updates_per_knot": setup.settings.max_updates_per_knot,
            "strict": setup.settings.strict,
            "angular_tolerance_rad": setup.settings.angular_tolerance_rad
            or setup.settings.tolerance_m / setup.robot.leg_length,
            "leg_length_m": setup.robot.leg_length,
            "step_period_s": step_period,
            "z_c_m": setup.z_c,
            "com_offset_m": list(setup.com_offset),
            "distance_walked_m": distance_walked(setup.plan, result),
            "swing_near_floor": setup.plan.near_floor_summary(),
            "ok": result.ok,
            "versions": versions(result.solver),
            "machine": machine(),
            "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
            "gait": scenario.gait.model_dump(mode="json"),
            "com": scenario.com.model_dump(mode="json"),
        }
    )
    return doc


def _error_columns(result: WalkResult) -> list[str]:
    names: list[str] = []
    for k in result.knots:
        for name in k.errors:
            if name not in names:
                names.append(name)
    return names


def _error_header(name: str) -> str:
    return f"error_{name}_{'rad' if name in _ANGULAR else 'm'}"


def _knot_id(k) -> dict[str, Any]:
    """The columns that identify a knot in every CSV: index, step, knot, time, stance."""
    return {"index": k.index, "step": k.step, "knot": k.knot_in_step, "time": k.time, "stance": k.stance}


def _xyz(prefix: str, v: np.ndarray | None) -> dict[str, float]:
    vals = [math.nan] * 3 if v is None else [float(x) for x in v[:3]]
    return {f"{prefix}_{a}_m": val for a, val in zip("xyz", vals)}


def knot_rows(result: WalkResult) -> list[dict[str, Any]]:
    """Rows of ``knots.csv`` (one per solved knot, see the module docstring of the guide)."""
    tasks = _error_columns(result)
    rows = []
    for k in result.knots:
        row: dict[str, Any] = {
            **_knot_id(k),
            "stationary": int(k.stationary),
            "updates": k.updates,
            "reused_updates": k.reused_updates,
            "converged": int(k.converged),
            "failure": k.failure or "",
        }
        for name in tasks:
            row[_error_header(name)] = k.errors.get(name, math.nan)
        row.update(_xyz("target_swing", k.p_world_swing_target))
        row.update(_xyz("target_com", k.p_world_com_target))
        row.update(_xyz("swing", k.p_world_swing))
        row.update(_xyz("com", k.p_world_com))
        row.update(
            {
                "build_time_s": k.build_time_s,
                "solve_time_s": k.solve_time_s,
                "measure_time_s": k.measure_time_s,
                "compute_time_s": k.compute_time_s,
                "limit_violation_rad": k.limit_violation_rad,
                "stance_drift_m": k.stance_drift_m,
            }
        )
        rows.append(row)
    return rows


def _knot_header(result: WalkResult) -> list[str]:
    head = ["index", "step", "knot", "time", "stance", "stationary", "updates", "reused_updates", "converged",
            "failure"]
    head += [_error_header(n) for n in _error_columns(result)]
    for prefix in ("target_swing", "target_com", "swing", "com"):
        head += [f"{prefix}_{a}_m" for a in "xyz"]
    head += ["build_time_s", "solve_time_s", "measure_time_s", "compute_time_s"]
    return head + ["limit_violation_rad", "stance_drift_m"]


def _write_csv(path: Path, header: list[str], rows: list[dict[str, Any]]) -> Path:
    with atomic_path(path) as tmp, tmp.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=header, lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in row.items()})
    return path


def _write_joints(path: Path, setup: RunSetup, result: WalkResult) -> Path:
    names = list(setup.robot.joint_names)
    header = ["index", "step", "knot", "time", "stance", *names]
    rows = []
    for k in result.knots:
        row: dict[str, Any] = _knot_id(k)
        q = k.q if k.q is not None else np.full(len(names), math.nan)
        row.update({n: float(v) for n, v in zip(names, q)})
        rows.append(row)
    return _write_csv(path, header, rows)


def _write_updates(path: Path, result: WalkResult) -> Path:
    """``updates.csv``: the largest checked position error before (update 0) and after each update."""
    header = ["index", "step", "knot", "update", "error_m", "update_time_s"]
    rows = []
    for k in result.knots:
        for u, err in enumerate(k.error_history):
            t = k.update_times_s[u - 1] if 0 < u <= len(k.update_times_s) else ""
            rows.append(
                {
                    "index": k.index,
                    "step": k.step,
                    "knot": k.knot_in_step,
                    "update": u,
                    "error_m": err,
                    "update_time_s": t,
                }
            )
    return _write_csv(path, header, rows)


def _foothold(f, step: int | None) -> dict[str, Any]:
    return {"side": f.side, "x": f.x, "y": f.y, "yaw": f.yaw, "step": step}


def _yaw(R: np.ndarray) -> float:
    return float(math.atan2(R[1, 0], R[0, 0]))


def plan_document(plan: GaitPlan, *, name: str = "", robot: str = "") -> dict[str, Any]:
    """The content of ``plan.json``: footholds, knot times and targets, ZMP and a CoM/ZMP trace.

    The dense trace is the preview-control trajectory (CoM with the knots' offset, the cart-table
    ZMP and the ZMP reference), downsampled to at most :data:`MAX_TRACE_POINTS` points.
    """
    fp = plan.footsteps
    footholds = [_foothold(fp.left0, None), _foothold(fp.right0, None)]
    footholds += [_foothold(s.swing_to, s.index) for s in fp.steps]
    steps = [
        {
            "index": s.index,
            "swing": s.swing,
            "stance": s.stance,
            "t_start": s.t_start,
            "t_liftoff": s.t_liftoff,
            "t_touchdown": s.t_touchdown,
            "t_end": s.t_end,
            "stance_foot": _foothold(s.stance_foot, None),
            "swing_from": _foothold(s.swing_from, None),
            "swing_to": _foothold(s.swing_to, s.index),
        }
        for s in fp.steps
    ]
    knots = plan.knots
    res = plan.preview_result
    T = res.t.size
    idx = np.unique(np.linspace(0, T - 1, min(T, MAX_TRACE_POINTS)).round().astype(int))
    t_trace = res.t[idx]
    offset_knots = plan.p_world_com[:, :2] - res.sample(plan.times)
    offset = np.stack([np.interp(t_trace, plan.times, offset_knots[:, a]) for a in range(2)], axis=-1)
    com = np.column_stack([res.pos[idx] + offset, np.full(idx.size, plan.z_c)])
    swing_trace = []
    for sp in plan.swing_plans:
        ts = np.linspace(sp.step.t_liftoff, sp.step.t_touchdown, 41)
        swing_trace.append(
            {"step": sp.step.index, "side": sp.step.swing, "t": ts.tolist(), "p": sp.world(ts).tolist()}
        )
    return {
        "scenario": name,
        "robot": robot,
        "units": "SI: m, s, rad",
        "z_c": plan.z_c,
        "com_offset": [float(v) for v in plan.com_offset],
        "duration": fp.duration,
        "step_period": fp.params.step_period,
        "knots_per_step": fp.params.knots_per_step,
        "hold_knots": fp.params.hold_knots,
        "footholds": footholds,
        "steps": steps,
        "knots": {
            "index": [k.index for k in knots],
            "time": plan.times.tolist(),
            "step": [k.step for k in knots],
            "knot": [k.knot_in_step for k in knots],
            "stance": [k.stance for k in knots],
            "stationary": [bool(k.stationary) for k in knots],
            "swing_target": plan.p_world_swing.tolist(),
            "com_target": plan.p_world_com.tolist(),
            "zmp_ref": np.array([k.p_world_zmp for k in knots]).reshape(-1, 2).tolist(),
            "base_yaw": [_yaw(k.R_world_base) for k in knots],
            "swing_yaw": [_yaw(k.T_world_swing[:3, :3]) for k in knots],
        },
        "trace": {
            "t": t_trace.tolist(),
            "com": com.tolist(),
            "zmp": res.zmp[idx].tolist(),
            "zmp_ref": res.zmp_ref[idx].tolist(),
        },
        "swing_trace": swing_trace,
    }


def _json_default(obj: Any) -> Any:
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def _sanitize(obj: Any) -> Any:
    """NaN/inf → None so that the JSON files stay standard JSON."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _sanitize(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_sanitize(v) for v in obj]
    return obj


def _write_json(path: Path, doc: dict[str, Any]) -> Path:
    text = json.dumps(_sanitize(doc), indent=1, default=_json_default)
    return atomic_write_text(path, text + "\n")


#: Data files of a run, in the order they are written (``summary.json`` last).
DATA_FILES = ("knots.csv", "joints.csv", "updates.csv", "plan.json")
SUMMARY_FILE = "summary.json"
#: The viewer page ``qpgait run --html`` adds.
HTML_FILE = "walk.html"


def run_file_names() -> list[str]:
    """Every file name a run may write: its result set, which a new run replaces as a whole."""
    from qpgait.dynamics.outputs import BALANCE_CSV, BALANCE_FIGURE, TORQUES_CSV
    from qpgait.report.figures import FIGURE_FILES

    data = [*DATA_FILES, BALANCE_CSV, TORQUES_CSV]
    return [SUMMARY_FILE, *data, *FIGURE_FILES.values(), BALANCE_FIGURE, HTML_FILE]


class RunWriter:
    """Writes a run's files into a locked :class:`~qpgait.outdir.OutputDir`, summary last.

    ``summary.json`` always describes the files beside it: the files are written where the
    directory writes now (:attr:`~qpgait.outdir.OutputDir.work`: the staging directory of its open
    result set, which replaces the previous run's files as a whole when committed); each file is
    written to a temporary name and renamed into place; :meth:`write_summary` lists the files
    written (with the row counts of the CSVs, equal to ``knots_solved`` for ``knots.csv`` and
    ``joints.csv``) and says whether the run is complete.

    Args:
        setup: the run setup.
        result: the walk result (complete or partial).
        out: the output directory (opened, i.e. created and locked).
    """

    def __init__(self, setup: RunSetup, result: WalkResult, out: OutputDir):
        self.setup, self.result, self.out = setup, result, out
        self.files: dict[str, int | None] = {}
        self.figures = "not drawn"
        self.signal: str | None = None
        self.written_signal: str | None = None  # the signal named by the summary on disk

    def write_data(self) -> list[Path]:
        """``knots.csv``, ``joints.csv``, ``updates.csv`` and ``plan.json``."""
        out, setup, result = self.out.work, self.setup, self.result
        n = len(result.knots)
        paths = [_write_csv(out / "knots.csv", _knot_header(result), knot_rows(result))]
        self.files["knots.csv"] = n
        paths.append(_write_joints(out / "joints.csv", setup, result))
        self.files["joints.csv"] = n
        paths.append(_write_updates(out / "updates.csv", result))
        self.files["updates.csv"] = sum(len(k.error_history) for k in result.knots)
        doc = plan_document(setup.plan, name=setup.name, robot=setup.robot.name)
        paths.append(_write_json(out / "plan.json", doc))
        self.files["plan.json"] = None
        report = result.balance_report
        if report is not None:  # the whole-body balance of the walk (qpgait.dynamics)
            from qpgait.dynamics.outputs import BALANCE_CSV, TORQUES_CSV, write_balance_csv, write_torques_csv

            paths.append(write_balance_csv(report, out / BALANCE_CSV))
            self.files[BALANCE_CSV] = len(report.t)
            torques = write_torques_csv(report, setup.robot.joint_names, out / TORQUES_CSV)
            if torques is not None:
                paths.append(torques)
                self.files[TORQUES_CSV] = len(report.t)
        return paths

    def write_figures(self) -> list[Path]:
        """The PNG figures, each renamed into place when drawn. An interrupt (KeyboardInterrupt)
        stops the drawing: the figures finished so far stay and are listed, then it propagates."""
        from qpgait.report.figures import write_run_figures

        self.figures = "partial"
        paths: list[Path] = []
        try:
            write_run_figures(self.result, self.setup.plan, self.out.work, written=paths)
            if self.result.balance_report is not None:
                from qpgait.dynamics.outputs import BALANCE_FIGURE, plot_balance

                title = f"{self.setup.name}: ZMP in the support polygon"
                report, target = self.result.balance_report, self.out.work / BALANCE_FIGURE
                paths.append(plot_balance(report, target, title=title))
        finally:
            for p in paths:
                self.files[p.name] = None
        self.figures = "written"
        return paths

    def add_file(self, path: Path) -> None:
        """List another file of the directory (e.g. the viewer page) in the summary."""
        self.files[Path(path).name] = None

    def write_summary(self) -> Path:
        """``summary.json``, written last, listing the files beside it."""
        from qpgait.scenario.verdict import verdict_lines

        doc = summary_document(self.setup, self.result)
        doc["verdict"], doc["verdict_details"] = verdict_lines(self.setup, self.result, self.out.path)
        doc["figures"] = self.figures
        doc["signal"] = self.signal
        doc["files"] = dict(self.files)
        path = _write_json(self.out.work / SUMMARY_FILE, doc)
        self.written_signal = self.signal
        return path


def write_outputs(
    setup: RunSetup, result: WalkResult, out_dir: str | Path | OutputDir, *, figures: bool = True
) -> list[Path]:
    """Write every output file of a run into ``out_dir`` (created if needed), ``summary.json`` last.

    The new files replace a previous run's in that directory as a whole, at the end
    (:class:`~qpgait.outdir.ResultSet`); the directory is locked while it is written.

    Args:
        setup: the run setup.
        result: the walk result (complete or partial).
        out_dir: output directory (a path, or an :class:`~qpgait.outdir.OutputDir` already opened).
        figures: also draw the PNG figures (Figs. 7–11 and 13 of the chapter).

    Returns:
        The paths written, ``summary.json`` first.

    Raises:
        InputError: the directory cannot be used (a file, not writable, locked by another run).
    """
    if isinstance(out_dir, OutputDir):
        return _write_all(setup, result, out_dir, figures)
    with OutputDir(out_dir, replaces=run_file_names()) as out:
        return _write_all(setup, result, out, figures)


def _write_all(setup: RunSetup, result: WalkResult, out: OutputDir, figures: bool) -> list[Path]:
    with out.replacing(run_file_names()):
        paths = _write_set(setup, result, out, figures)
    return [out.path / p.name for p in paths]


def _write_set(setup: RunSetup, result: WalkResult, out: OutputDir, figures: bool) -> list[Path]:
    writer = RunWriter(setup, result, out)
    written = writer.write_data()
    if figures:
        try:
            written += writer.write_figures()
        except BaseException as exc:  # the summary still describes what is there, then it propagates
            if isinstance(exc, KeyboardInterrupt):
                result.stopped = result.stopped or "interrupted"
            writer.write_summary()
            if out.result_set is not None:
                out.result_set.complete = True  # an interrupt: the partial set replaces the old one
            raise
    else:
        writer.figures = "not drawn (figures off)"
    summary = writer.write_summary()
    log.info("wrote %d files to %s", len(written) + 1, out.path)
    return [summary, *written]
