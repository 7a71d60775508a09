"""Reading a run directory (``summary.json``, ``joints.csv``, optional ``plan.json``/``knots.csv``).

Only ``summary.json`` and ``joints.csv`` are required; everything else is read defensively by
key or column name, so that a run written by an older or newer ``qpgait run`` still shows.

What the files say of each other is checked wherever they say it, so that a cut, edited or mixed
directory is refused in one line instead of being replayed or shown as the whole run:
``summary.json``'s row counts (``knots_solved``, ``files``) against the CSVs, its ``dof`` against
the joint columns, its robot and scenario against ``plan.json``'s, the knot times of
``joints.csv`` against the plan's and ``knots.csv``'s, and (:func:`check_run_robot`) the joint
columns against the robot that replays or shows them.

The one reader of run directories: the viewer shows what it returns, the MuJoCo replay (and so
the sweep's ``simulate: true`` and the robustness benchmark) replays it. It sits with the shared
modules below every layer (it needs nothing of qpgait but its errors); ``qpgait.viewer.run``
keeps the old names.
"""

from __future__ import annotations

import csv
import json
import logging
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from qpgait.errors import InputError

__all__ = ["SIM_BASE_COLUMNS", "Foothold", "RunData", "check_run_dir", "check_run_robot", "load_run"]

log = logging.getLogger(__name__)

_META_COLUMNS = ("index", "step", "knot", "knot_in_step", "time", "stance", "t")
_TARGET_WORDS = ("target", "planned", "plan", "ref", "desired", "des")
_UNITS = ("m", "mm", "cm")


@dataclass
class Foothold:
    """A foot placement on the ground: side ("left"/"right"), position [m] and yaw [rad]."""

    side: str
    x: float
    y: float
    yaw: float = 0.0


@dataclass
class RunData:
    """What the viewer needs from a run directory.

    Attributes:
        run_dir: the directory.
        summary: ``summary.json`` as a dict.
        robot_source: built-in robot name or robot spec path.
        joint_names: joint columns of ``joints.csv`` in file order.
        q: joint positions [rad], shape (N, len(joint_names)), one row per solved knot.
        times: knot times [s], shape (N,); steps: step index per knot; stance: stance side per knot.
        index: knot index in the plan per row (0..N-1 if ``joints.csv`` has no ``index`` column).
        footholds: planned footholds (initial feet first), possibly empty.
        planned_swing, planned_com: per-knot targets (N', 3) [m] or None.
        planned_zmp: per-knot ZMP reference (N', 2|3) [m] or None.
        com_trace, zmp_trace: dense planned CoM / ZMP traces (T, 2|3) [m] or None.
        swing_traces: dense planned swing-foot paths, one (n, 3) array per step [m], or None.
        actual_swing, actual_com: solved positions from ``knots.csv`` (N, 3) [m] or None.
        sim_times, sim_base, sim_q: the MuJoCo replay of ``qpgait simulate`` (``sim.csv``), or
            None: times [s] (M,), base poses (M, 4, 4), joint positions (M, len(joint_names)).
    """

    run_dir: Path
    summary: dict[str, Any]
    robot_source: str
    joint_names: list[str]
    q: np.ndarray
    times: np.ndarray
    steps: np.ndarray
    stance: list[str]
    index: np.ndarray
    footholds: list[Foothold] = field(default_factory=list)
    planned_swing: np.ndarray | None = None
    planned_com: np.ndarray | None = None
    planned_zmp: np.ndarray | None = None
    com_trace: np.ndarray | None = None
    zmp_trace: np.ndarray | None = None
    swing_traces: list[np.ndarray] | None = None
    actual_swing: np.ndarray | None = None
    actual_com: np.ndarray | None = None
    sim_times: np.ndarray | None = None
    sim_base: np.ndarray | None = None
    sim_q: np.ndarray | None = None

    @property
    def n_knots(self) -> int:
        """Number of solved knots (rows of ``joints.csv``)."""
        return int(self.q.shape[0])


def check_run_dir(run_dir: str | Path, *, summary: bool = True) -> Path:
    """``run_dir`` as a Path if it is a directory (holding ``summary.json``, if ``summary``).

    Raises:
        InputError: it is missing, a file (a scenario YAML, say: run it first) or a directory
            without ``summary.json``.
    """
    run_dir = Path(run_dir)
    src = str(run_dir)
    if run_dir.is_file():
        hint = f"; run it first: qpgait run {src}" if run_dir.suffix in (".yaml", ".yml") else ""
        raise InputError(f"is a file, not a run directory (one written by 'qpgait run'){hint}", source=src)
    if not run_dir.is_dir():
        raise InputError("run directory not found", source=src)
    if summary and not (run_dir / "summary.json").is_file():
        raise InputError("summary.json not found (is this a qpgait run directory?)", source=src)
    return run_dir


def load_run(run_dir: str | Path) -> RunData:
    """Read a run directory written by ``qpgait run``.

    Raises:
        InputError: the directory, ``summary.json`` or ``joints.csv`` is missing or malformed.
    """
    run_dir = check_run_dir(run_dir)
    src = str(run_dir)
    summary = _read_json(run_dir / "summary.json", required=True)
    if not isinstance(summary, dict):
        raise InputError("summary.json must hold a mapping", source=src)
    robot_source = summary.get("robot_source") or summary.get("robot")
    if not isinstance(robot_source, str) or not robot_source:
        raise InputError("summary.json names no robot (robot_source)", source=src)
    names, q, times, steps, stance, index = _read_joints(run_dir / "joints.csv")
    _check_joints_against_summary(summary, names, len(times), run_dir)
    source = _resolve_source(robot_source, run_dir)
    run = RunData(run_dir, summary, source, names, q, times, steps, stance, index)
    plan = _read_json(run_dir / "plan.json", required=False)
    if isinstance(plan, dict):
        _check_plan(run, plan)
        _apply_plan(run, plan)
    _apply_knots_csv(run, run_dir / "knots.csv")
    _apply_sim_csv(run, run_dir / "sim.csv")
    return run


SIM_BASE_COLUMNS = ("base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz")


def _apply_sim_csv(run: RunData, path: Path, max_rate: float = 50.0) -> None:
    """The replay of ``qpgait simulate`` (``sim.csv``: time, base pose, joints by name), if any,
    resampled to at most ``max_rate`` rows per second. A malformed file is ignored with a warning."""
    if not path.is_file():
        return
    import logging

    try:
        with path.open(newline="") as fh:
            rows = list(csv.reader(fh))
        header, body = rows[0], np.array(rows[1:], dtype=float)
        col = {n: i for i, n in enumerate(header)}
        t = body[:, col["time"]]
        keep = np.unique(np.searchsorted(t, np.arange(t[0], t[-1], 1.0 / max_rate)).clip(0, len(t) - 1))
        body, t = body[keep], t[keep]
        x, y, z, qw, qx, qy, qz = (body[:, col[c]] for c in SIM_BASE_COLUMNS)
        q = np.column_stack([body[:, col[n]] for n in run.joint_names])
    except (OSError, ValueError, KeyError, IndexError) as exc:
        logging.getLogger(__name__).warning("%s: not used (%s)", path, exc)
        return
    n = len(t)
    T = np.zeros((n, 4, 4))
    T[:, 3, 3] = 1.0
    T[:, :3, 3] = np.column_stack([x, y, z])
    T[:, 0, 0] = 1 - 2 * (qy * qy + qz * qz)
    T[:, 0, 1] = 2 * (qx * qy - qz * qw)
    T[:, 0, 2] = 2 * (qx * qz + qy * qw)
    T[:, 1, 0] = 2 * (qx * qy + qz * qw)
    T[:, 1, 1] = 1 - 2 * (qx * qx + qz * qz)
    T[:, 1, 2] = 2 * (qy * qz - qx * qw)
    T[:, 2, 0] = 2 * (qx * qz - qy * qw)
    T[:, 2, 1] = 2 * (qy * qz + qx * qw)
    T[:, 2, 2] = 1 - 2 * (qx * qx + qy * qy)
    run.sim_times, run.sim_base, run.sim_q = t, T, q


# ---------------------------------------------------------------------------- consistency
def _mixed(what: str, src: str) -> InputError:
    return InputError(f"{what} (a cut, edited or mixed run directory: run 'qpgait run' again)", source=src)


def _check_joints_against_summary(
    summary: dict[str, Any], names: list[str], rows: int, run_dir: Path
) -> None:
    """``joints.csv``'s rows and joint columns against what ``summary.json`` says of them."""
    src = str(run_dir)
    solved, files, dof = summary.get("knots_solved"), summary.get("files"), summary.get("dof")
    if _is_int(solved) and solved != rows:
        raise _mixed(f"joints.csv has {rows} knots; summary.json says {solved} were solved", src)
    listed = files.get("joints.csv") if isinstance(files, dict) else None
    if _is_int(listed) and listed != rows:
        raise _mixed(f"joints.csv has {rows} rows; summary.json lists {listed}", src)
    if _is_int(dof) and dof != len(names):
        raise _mixed(f"joints.csv has {len(names)} joint columns; summary.json says {dof} DOF", src)


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _check_plan(run: RunData, plan: dict[str, Any]) -> None:
    """``plan.json``'s robot, scenario, knot count and knot times against the summary and joints."""
    src, s = str(run.run_dir), run.summary
    for key in ("robot", "scenario"):
        mine, theirs = s.get(key), plan.get(key)
        if isinstance(mine, str) and isinstance(theirs, str) and mine != theirs:
            raise _mixed(f"plan.json is of {key} {theirs!r}; summary.json of {mine!r}", src)
    knots = plan.get("knots")
    t_plan = knots.get("time") if isinstance(knots, dict) else None
    if not isinstance(t_plan, list):
        return
    planned = s.get("knots")
    if _is_int(planned) and planned != len(t_plan):
        raise _mixed(f"plan.json has {len(t_plan)} knots; summary.json says {planned} were planned", src)
    try:
        t_plan_arr = np.array(t_plan, dtype=float)
    except (TypeError, ValueError):
        raise _mixed("plan.json's knot times are not numbers", src) from None
    if t_plan_arr.ndim != 1 or not np.all(np.isfinite(t_plan_arr)):
        raise _mixed("plan.json's knot times are not finite numbers", src)
    if np.any(run.index < 0) or np.any(run.index >= len(t_plan_arr)):
        raise _mixed(f"joints.csv's knot index runs outside the plan's {len(t_plan_arr)} knots", src)
    off = np.abs(t_plan_arr[run.index] - run.times)
    if off.size and float(np.max(off)) > 1e-6:
        k = int(np.argmax(off))
        raise _mixed(
            f"joints.csv's knot {int(run.index[k])} is at {run.times[k]:.6g} s; plan.json has it at "
            f"{t_plan_arr[run.index[k]]:.6g} s",
            src,
        )


def check_run_robot(run: RunData, robot: Any) -> None:
    """The robot that replays or shows ``run`` is the run's: its name is the summary's (if it says)
    and its joints are exactly ``joints.csv``'s columns.

    Raises:
        InputError: another robot's run (one line naming the joints that differ).
    """
    src = str(run.run_dir)
    name = run.summary.get("robot")
    if isinstance(name, str) and name != robot.name:
        raise _mixed(f"summary.json names robot {name!r}; its robot {run.robot_source!r} loads as "
                     f"{robot.name!r}", src)  # fmt: skip
    ours, theirs = list(robot.joint_names), run.joint_names
    missing = [n for n in ours if n not in theirs]
    extra = [n for n in theirs if n not in ours]
    if missing or extra:
        def few(names: list[str]) -> str:
            return ", ".join(names[:4]) + (f" and {len(names) - 4} more" if len(names) > 4 else "")

        parts = ([f"lacks {len(missing)} joints of {robot.name} ({few(missing)})"] if missing else []) + (
            [f"has {len(extra)} joints {robot.name} has not ({few(extra)})"] if extra else []
        )
        raise _mixed(f"joints.csv {'; '.join(parts)}", src)


def _read_json(path: Path, *, required: bool) -> Any:
    if not path.is_file():
        if required:
            raise InputError(
                f"{path.name} not found (is this a qpgait run directory?)", source=str(path.parent)
            )
        return None
    try:
        return json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        if required:
            raise InputError(f"not valid JSON: {exc}", source=str(path)) from None
        log.warning("%s: ignored, not valid JSON (%s)", path, exc)
        return None


def _read_csv(path: Path) -> tuple[list[str], list[list[str]]]:
    """Header and rows of a CSV file (blank lines dropped).

    Raises:
        InputError: not a CSV table the csv module reads (a cell over its 128 KiB, a NUL byte).
    """
    with path.open(newline="") as f:
        reader = csv.reader(f)
        try:
            rows = [r for r in reader if r]
        except csv.Error as exc:
            raise InputError(f"line {reader.line_num}: not a CSV table ({exc})", source=str(path)) from None
    if not rows:
        return [], []
    return [h.strip() for h in rows[0]], rows[1:]


def _resolve_source(source: str, run_dir: Path) -> str:
    """A relative spec path that does not exist from here may be relative to the run directory."""
    path = Path(source)
    if not path.is_absolute() and not path.exists() and (run_dir / path).is_file():
        return str(run_dir / path)
    return source


def _read_joints(
    path: Path,
) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray, list[str], np.ndarray]:
    src = str(path)
    if not path.is_file():
        raise InputError("joints.csv not found (is this a qpgait run directory?)", source=str(path.parent))
    header, rows = _read_csv(path)
    for need in ("time", "stance"):
        if need not in header:
            raise InputError(f"joints.csv has no {need!r} column", source=src)
    names = [h for h in header if h not in _META_COLUMNS]
    if not names:
        raise InputError("joints.csv has no joint columns", source=src)
    if not rows:
        raise InputError("joints.csv has no solved knot", source=src)
    col = {h: i for i, h in enumerate(header)}
    try:
        q = np.array([[float(r[col[n]]) for n in names] for r in rows])
        times = np.array([float(r[col["time"]]) for r in rows])
        steps = np.array([int(float(r[col["step"]])) if "step" in col else 0 for r in rows])
        index = np.array([int(float(r[col["index"]])) if "index" in col else i for i, r in enumerate(rows)])
    except (ValueError, IndexError) as exc:
        raise InputError(f"malformed row: {exc}", source=src) from None
    stance = [r[col["stance"]].strip() for r in rows]
    bad = sorted({s for s in stance if s not in ("left", "right")})
    if bad:
        raise InputError(f"stance must be 'left' or 'right', got {bad}", source=src)
    if not np.all(np.isfinite(q)) or not np.all(np.isfinite(times)):
        raise InputError("joint positions and times must be finite", source=src)
    return names, q, times, steps, stance, index


# ---------------------------------------------------------------------------- plan.json
def _points(value: Any) -> np.ndarray | None:
    """``value`` as an (N, 2|3) float array if it is a list of points or a dict of x/y(/z) lists."""
    try:
        if isinstance(value, dict):
            if "x" in value and "y" in value:
                cols = [value["x"], value["y"]] + ([value["z"]] if "z" in value else [])
                arr = np.array(cols, dtype=float).T
            else:
                return None
        elif isinstance(value, list) and value and isinstance(value[0], dict):
            keys = ("x", "y", "z") if all("z" in v for v in value) else ("x", "y")
            arr = np.array([[v[k] for k in keys] for v in value], dtype=float)
        else:
            arr = np.array(value, dtype=float)
    except (TypeError, ValueError, KeyError):
        return None
    if arr.ndim == 3 and arr.shape[1:] == (4, 4):  # poses: keep their positions
        arr = arr[:, :3, 3]
    if arr.ndim != 2 or arr.shape[0] < 1 or arr.shape[1] not in (2, 3) or not np.all(np.isfinite(arr)):
        return None
    return arr


def _walk_json(doc: Any, path: tuple[str, ...] = ()) -> list[tuple[tuple[str, ...], Any]]:
    """All (key path, value) pairs of nested dicts (lists are leaves)."""
    out = []
    if isinstance(doc, dict):
        for k, v in doc.items():
            key = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", str(k)).lower()  # comTrace -> com_trace
            out.append(((*path, key), v))
            out.extend(_walk_json(v, (*path, key)))
    return out


def _words(path: tuple[str, ...]) -> set[str]:
    return {w for key in path for w in re.split(r"[^a-z0-9]+", key) if w}


def _swing_traces(value: Any) -> list[np.ndarray] | None:
    """Per-step dense swing paths: a list of dicts each holding its points under p/points/..."""
    if not isinstance(value, list) or not value or not all(isinstance(v, dict) for v in value):
        return None
    out = []
    for item in value:
        key = next((k for k in ("p", "points", "position", "positions", "xyz") if k in item), None)
        arr = _points(item[key]) if key else None
        if arr is None or arr.shape[1] != 3:
            return None
        out.append(arr)
    return out


def _apply_plan(run: RunData, plan: dict[str, Any]) -> None:
    entries = _walk_json(plan)
    fh = next((v for p, v in entries if p[-1] in ("footholds", "footsteps") and isinstance(v, list)), None)
    for item in fh or []:
        try:
            side, x, y = str(item["side"]), float(item["x"]), float(item["y"])
            yaw = float(item.get("yaw", 0.0) or 0.0)
        except (KeyError, TypeError, ValueError, AttributeError):
            log.warning("plan.json: ignored a malformed foothold %r", item)
            continue
        if not all(np.isfinite((x, y, yaw))) or max(abs(x), abs(y)) > 1e4:
            raise InputError(f"foothold {item!r}: x, y and yaw must be finite, x and y within 10 km",
                             source=str(run.run_dir / "plan.json"))
        run.footholds.append(Foothold(side, x, y, yaw))
    dense_words = {"trace", "traces", "dense"}
    # per-knot series have one entry per planned knot (more than solved if the walk stopped)
    n_plan = max(
        [run.n_knots]
        + [
            len(v)
            for p, v in entries
            if p[-1] in ("time", "times", "knot_times")
            and isinstance(v, list)
            and not _words(p) & dense_words
        ]
    )
    skip = ("actual", "solved", "foothold", "footstep", "vel", "acc", "jerk", "err")
    found: dict[str, list[tuple[set[str], np.ndarray]]] = {}
    for pth, value in entries:
        words = _words(pth)
        if any(w.startswith(skip) for w in words):
            continue
        if "swing" in words and words & dense_words and run.swing_traces is None:
            run.swing_traces = _swing_traces(value)
        arr = _points(value)
        if arr is None:
            continue
        dense = bool(words & dense_words) or arr.shape[0] > 2 * n_plan
        for quantity in ("swing", "zmp", "com"):  # "com" as a whole word: not "complete"
            if quantity in words:
                found.setdefault(f"{quantity}_{'trace' if dense else 'knots'}", []).append((words, arr))
                break

    def pick(
        key: str, prefer: tuple[str, ...] = ("ref", "reference", "target", "planned")
    ) -> np.ndarray | None:
        cands = found.get(key, [])
        best = next((a for w, a in cands if w & set(prefer)), None)
        return best if best is not None else (cands[0][1] if cands else None)

    swing = pick("swing_knots")
    run.planned_swing = swing if swing is not None and swing.shape[1] == 3 else None
    run.planned_com = pick("com_knots")
    run.planned_zmp = pick("zmp_knots")
    run.com_trace = pick("com_trace")
    run.zmp_trace = pick("zmp_trace")


# ---------------------------------------------------------------------------- knots.csv
def _xyz_columns(header: list[str], quantity: str, target: bool) -> list[int] | None:
    """Indices of the x, y, z columns of ``quantity`` (swing/com), targets or actual values."""
    found: list[int] = []
    for axis in ("x", "y", "z"):
        idx = None
        for i, h in enumerate(header):
            name = h.lower()
            tokens = name.replace("-", "_").split("_")
            if tokens and tokens[-1] in _UNITS:  # swing_x_m
                tokens = tokens[:-1]
            if quantity not in tokens or not tokens or tokens[-1] != axis:
                continue
            is_target = any(w in tokens for w in _TARGET_WORDS)
            if is_target == target and not any(w in tokens for w in ("error", "err", "vel")):
                idx = i
                break
        if idx is None:
            return None
        found.append(idx)
    return found


def _apply_knots_csv(run: RunData, path: Path) -> None:
    if not path.is_file():
        return
    try:
        header, rows = _read_csv(path)
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        log.warning("%s: ignored (%s)", path, exc)
        return
    if len(rows) != run.n_knots:  # joints.csv's rows already agree with the summary's count
        raise _mixed(f"knots.csv has {len(rows)} rows; joints.csv {run.n_knots}", str(run.run_dir))
    if "time" in header:
        try:
            t = np.array([float(r[header.index("time")]) for r in rows])
        except (ValueError, IndexError):
            t = None
        if t is None or not np.allclose(t, run.times, rtol=0.0, atol=1e-6):
            raise _mixed("knots.csv's knot times are not joints.csv's", str(run.run_dir))

    def grab(cols: list[int] | None) -> np.ndarray | None:
        if cols is None:
            return None
        try:
            arr = np.array([[float(r[c]) for c in cols] for r in rows])
        except (ValueError, IndexError):
            return None
        return arr if np.all(np.isfinite(arr)) else None

    run.actual_swing = grab(_xyz_columns(header, "swing", target=False))
    run.actual_com = grab(_xyz_columns(header, "com", target=False))
    if run.planned_swing is None:
        run.planned_swing = grab(_xyz_columns(header, "swing", target=True))
    if run.planned_com is None:
        run.planned_com = grab(_xyz_columns(header, "com", target=True))
