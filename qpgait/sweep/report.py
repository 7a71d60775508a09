"""The report of a sweep: figures of the metrics over the axes, the Pareto front, the best point.

:func:`write_report` writes into the sweep's output directory:

* ``heatmaps.png`` — each key metric over the first two axes that vary (one cell per pair of
  values; more than 12 values, or sampled axes, are cut into 8 bins), the best value over the other
  axes among the cell's feasible points (the fraction of all its points for a boolean), the best
  point's cell outlined; with one axis, each metric against it; a metric of one value everywhere
  is named, not drawn;
* ``parallel.png`` — parallel coordinates: every point that ran as a line through its axes and key
  metrics (each scaled to its range), feasible points coloured by the objective (colour bar), the
  others grey, the best point in red; an axis of one value is named, not drawn;
* ``pareto.png`` and ``pareto.csv`` — the two Pareto metrics of every point that ran, and the
  front of the feasible points (those no other feasible point beats on both);
* ``best.yaml`` — the best feasible point as a scenario that runs as is (``qpgait run best.yaml``):
  the base scenario with the point's values, ``gait.steps`` cut to ``max_steps``, relative paths
  made absolute;
* ``report.md`` — counts, throughput, the best point, the front, the errors.
"""

from __future__ import annotations

import copy
import csv
import io
import logging
import math
from pathlib import Path
from typing import Any

import numpy as np

from qpgait.sweep.metrics import METRICS, best_row, pareto_front
from qpgait.sweep.spec import SweepSpec

log = logging.getLogger(__name__)

__all__ = ["REPORT_FILES", "best_scenario", "write_report"]

REPORT_FILES = ("report.md", "heatmaps.png", "parallel.png", "pareto.png", "pareto.csv", "best.yaml")
_MAX_CELLS = 12
_BINS = 8


def _num(v: Any) -> float:
    if v is None or isinstance(v, str):
        return math.nan
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def _key_metrics(spec: SweepSpec, limit: int = 9) -> list[str]:
    order = [spec.objective.metric, *spec.pareto, *spec.constraints, *spec.metrics]
    keep = [m for m in dict.fromkeys(order) if m in spec.metrics and m not in ("run_time_s", "sim_time_s")]
    return keep[:limit]


def _numeric_axes(spec: SweepSpec, rows: list[dict]) -> list[str]:
    out = []
    for a in spec.axes:
        if spec.param_types.get(a) in ("int", "float", "bool") and len({r.get(a) for r in rows}) > 1:
            out.append(a)
    return out


def _varying_axes(spec: SweepSpec, rows: list[dict]) -> list[str]:
    return [a for a in spec.axes if len({str(r.get(a)) for r in rows}) > 1]


def _cells(values: list[Any], numeric: bool) -> tuple[list[str], list[int]]:
    """Labels of the cells of one axis and each row's cell index."""
    distinct = (
        sorted({v for v in values}, key=lambda v: (_num(v), str(v)))
        if numeric
        else list(dict.fromkeys(str(v) for v in values))
    )
    if not numeric or len(distinct) <= _MAX_CELLS:
        labels = [f"{v:.4g}" if isinstance(v, float) else str(v) for v in distinct]
        pos = {str(v): i for i, v in enumerate(distinct)}
        return labels, [pos[str(v)] for v in values]
    x = np.array([_num(v) for v in values])
    edges = np.linspace(np.nanmin(x), np.nanmax(x), _BINS + 1)
    idx = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, _BINS - 1)
    labels = [f"{0.5 * (edges[i] + edges[i + 1]):.4g}" for i in range(_BINS)]
    return labels, [int(i) for i in idx]


def _scaled_rows(rows: list[dict]) -> list[dict]:
    """The rows whose values set a figure's scales: those whose walk was solved and balanced
    (``ok``), when there are two; a walk whose knots failed can have absurd figures (a ZMP
    kilometres away), which would flatten every other point. The others are drawn clipped."""
    good = [r for r in rows if r.get("ok") is True]
    return good if len(good) >= 2 else rows


def _constant(rows: list[dict], names: list[str]) -> dict[str, float]:
    """The names whose value is the same (and a number) for every row: {name: value}. A panel or
    an axis of one value draws nothing; the figures name these instead."""
    out = {}
    for name in names:
        vals = {_num(r.get(name)) for r in rows}
        if len(vals) == 1 and not math.isnan(next(iter(vals))):
            out[name] = next(iter(vals))
    return out


def _aggregate(vals: list[float], metric: str) -> float:
    vals = [v for v in vals if not math.isnan(v)]
    if not vals:
        return math.nan
    m = METRICS[metric]
    if m.dtype == "bool" or m.goal is None:
        return float(np.mean(vals))
    return max(vals) if m.goal == "max" else min(vals)


def _figure(nrows: int, ncols: int, size: tuple[float, float]):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    return fig, fig.subplots(nrows, ncols, squeeze=False)


def _save(fig, path: Path) -> Path:
    from qpgait.outdir import atomic_path

    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110)
    return path


def _heat_cells(
    ran: list[dict], metric: str, i0: list[int], i1: list[int], shape: tuple[int, int]
) -> tuple[np.ndarray, np.ndarray]:
    """(the metric per cell, whether the cell has no feasible point). A numeric metric is its best
    (or mean) over the cell's feasible points, over all its points when none is; a boolean one the
    fraction of all its points."""
    m = METRICS[metric]
    vals = [_num(r.get(metric)) for r in ran]
    feasible = [bool(r.get("feasible")) for r in ran]
    img = np.full(shape, np.nan)
    none_feasible = np.zeros(shape, dtype=bool)
    for c1, c0 in np.ndindex(*shape):
        members = [j for j in range(len(ran)) if i0[j] == c0 and i1[j] == c1]
        if not members:
            continue
        chosen = members
        if m.dtype != "bool":
            chosen = [j for j in members if feasible[j]] or members
            none_feasible[c1, c0] = not any(feasible[j] for j in members)
        img[c1, c0] = _aggregate([vals[j] for j in chosen], metric)
    return img, none_feasible


def plot_heatmaps(spec: SweepSpec, rows: list[dict], path: Path, best: dict | None = None) -> Path | None:
    """``heatmaps.png`` (see the module docstring); None when no axis varies.

    A numeric metric's cell is its best (or mean) over the cell's feasible points, so that the
    objective's best cell is the best feasible point's (outlined in red); a cell without a
    feasible point is grey and hatched, its value (of all its points) in brackets. A boolean
    metric is the fraction of all the cell's points. A metric whose cells all show one value gets
    no panel: the title names it."""
    from matplotlib import colormaps
    from matplotlib.patches import Rectangle

    ran = [r for r in rows if r["status"] == "ok"]
    axes = _varying_axes(spec, ran)
    metrics = [m for m in _key_metrics(spec) if any(not math.isnan(_num(r.get(m))) for r in ran)]
    if not ran or not axes or not metrics:
        return None
    a0 = axes[0]
    lab0, i0 = _cells([r.get(a0) for r in ran], spec.param_types.get(a0) != "str")
    a1 = axes[1] if len(axes) > 1 else None
    lab1, i1 = [""], [0] * len(ran)
    if a1 is not None:
        lab1, i1 = _cells([r.get(a1) for r in ran], spec.param_types.get(a1) != "str")
    cells = {m: _heat_cells(ran, m, i0, i1, (len(lab1), len(lab0))) for m in metrics}
    constant: dict[str, float] = {}
    for metric, (img, _) in cells.items():
        shown = {float(v) for v in img[np.isfinite(img)]}
        if len(shown) == 1:
            constant[metric] = shown.pop()
    metrics = [m for m in metrics if m not in constant]
    if not metrics:
        return None
    n = len(metrics)
    ncols = min(3, n)
    nrows = math.ceil(n / ncols)
    fig, grid = _figure(nrows, ncols, (4.6 * ncols, 3.6 * nrows + 0.3))
    b = next((k for k, r in enumerate(ran) if best is not None and r["point_id"] == best["point_id"]), None)
    over = " over the other axes" if len(axes) > (2 if a1 else 1) else ""
    hatched_any = False
    for k, metric in enumerate(metrics):
        ax = grid[k // ncols][k % ncols]
        m = METRICS[metric]
        img, none_feasible = cells[metric]
        if none_feasible.all():  # nothing feasible anywhere: colour what there is
            none_feasible = np.zeros_like(none_feasible)
        hatched_any |= bool(none_feasible.any())
        if m.dtype == "bool":
            what = "fraction of the points"
        else:
            what = f"{'best' if m.goal else 'mean'} of the feasible points"
        if a1 is None:
            y = img[0]
            ax.plot(range(len(lab0)), np.where(none_feasible[0], np.nan, y), "o-", color="C0")
            hatched = np.flatnonzero(none_feasible[0])
            if hatched.size:
                ax.plot(hatched, y[hatched], "x", color="0.4", ms=8, ls="none",
                        label="no feasible point: all points")  # fmt: skip
                ax.legend(loc="best")
            if b is not None:
                ax.plot([i0[b]], [y[i0[b]]], "o", ms=11, mfc="none", mec="C3", mew=2)
            ax.set_xticks(range(len(lab0)), lab0, rotation=45, ha="right", fontsize=7)
            ax.set_xlabel(a0)
            ax.set_ylabel(metric, fontsize=8)
        else:
            cmap = colormaps["viridis" if m.goal != "min" else "viridis_r"].with_extremes(bad="0.86")
            im = ax.imshow(np.ma.masked_where(none_feasible | np.isnan(img), img), origin="lower",
                           aspect="auto", cmap=cmap)  # fmt: skip
            fig.colorbar(im, ax=ax, shrink=0.85)
            ax.set_xticks(range(len(lab0)), lab0, rotation=45, ha="right", fontsize=7)
            ax.set_yticks(range(len(lab1)), lab1, fontsize=7)
            ax.set_xlabel(a0)
            ax.set_ylabel(a1)
            for c1, c0 in np.ndindex(*img.shape):
                if none_feasible[c1, c0]:
                    cell = Rectangle((c0 - 0.5, c1 - 0.5), 1, 1, fill=False, hatch="//", ec="0.6", lw=0)
                    ax.add_patch(cell)
                if math.isnan(img[c1, c0]) or len(lab0) * len(lab1) > 64:
                    continue
                if none_feasible[c1, c0]:
                    text, colour = f"({img[c1, c0]:.3g})", "0.25"
                else:
                    shade = im.norm(img[c1, c0])
                    shade = 0.5 if np.ma.is_masked(shade) else float(shade)
                    light = shade > 0.6 if m.goal != "min" else shade < 0.4
                    text, colour = f"{img[c1, c0]:.3g}", "k" if light else "w"
                ax.text(c0, c1, text, ha="center", va="center", fontsize=6, color=colour)
            if b is not None:
                ax.add_patch(Rectangle((i0[b] - 0.5, i1[b] - 0.5), 1, 1, fill=False, ec="C3", lw=2.5))
        ax.set_title(f"{metric} ({what}{over})", fontsize=8)
    for k in range(n, nrows * ncols):
        grid[k // ncols][k % ncols].set_visible(False)
    notes = [f"sweep {spec.name}: {len(ran)} points"]
    if b is not None:
        notes.append(f"red: the best feasible point ({best['index']})")
    if hatched_any:
        notes.append(
            "grey, hatched: no feasible point in the cell (in brackets: its points' value)"
            if a1 is not None
            else "x: no feasible point there (the value of its points)"
        )
    title = "; ".join(notes)
    if constant:
        title += "\nthe same in every cell: " + ", ".join(f"{k} = {v:.4g}" for k, v in constant.items())
    fig.suptitle(title, fontsize=9)
    return _save(fig, path)


def plot_parallel(spec: SweepSpec, rows: list[dict], best: dict | None, path: Path) -> Path | None:
    """``parallel.png`` (see the module docstring); None without points that ran."""
    ran = [r for r in rows if r["status"] == "ok"]
    cols = _numeric_axes(spec, ran) + [
        m for m in _key_metrics(spec) if any(not math.isnan(_num(r.get(m))) for r in ran)
    ]
    if not ran or len(cols) < 2:
        return None
    # an axis of one value for every point draws nothing: named in the title instead (e.g.
    # failed_knots = 0 where every walk was solved)
    constant = _constant(ran, cols)
    cols = [c for c in cols if c not in constant]
    if len(cols) < 2:
        return None
    data = np.array([[_num(r.get(c)) for c in cols] for r in ran], dtype=float)
    ref = np.array([[_num(r.get(c)) for c in cols] for r in _scaled_rows(ran)], dtype=float)
    with np.errstate(all="ignore"):
        lo, hi = np.nanmin(ref, axis=0), np.nanmax(ref, axis=0)
    with np.errstate(all="ignore"):
        dlo, dhi = np.nanmin(data, axis=0), np.nanmax(data, axis=0)
    # one value over the solved walks (failed_knots 0, ok 1) but not over all: the whole range
    degenerate = ~np.isfinite(lo) | ~np.isfinite(hi) | (hi <= lo)
    lo, hi = np.where(degenerate, dlo, lo), np.where(degenerate, dhi, hi)
    span = np.where(hi > lo, hi - lo, 1.0)
    z = np.clip((data - lo) / span, -0.08, 1.08)  # beyond the scale: drawn at its edge
    fig, grid = _figure(1, 1, (max(7.0, 1.3 * len(cols)), 4.8))
    ax = grid[0][0]
    obj = spec.objective.metric
    ov = np.array([_num(r.get(obj)) for r in ran])
    feas = np.array([bool(r.get("feasible")) for r in ran])
    from matplotlib import colormaps

    cmap = colormaps["viridis"]
    if feas.any() and np.isfinite(ov[feas]).any():
        omin, omax = np.nanmin(ov[feas]), np.nanmax(ov[feas])
    else:
        omin, omax = 0.0, 1.0
    x = np.arange(len(cols))
    for k in np.argsort(feas, kind="stable"):  # infeasible first (underneath)
        if feas[k] and np.isfinite(ov[k]):
            t = (ov[k] - omin) / (omax - omin) if omax > omin else 1.0
            t = t if spec.objective.goal == "max" else 1.0 - t
            ax.plot(x, z[k], color=cmap(t), lw=1.0, alpha=0.85)
        else:
            ax.plot(x, z[k], color="0.75", lw=0.7, alpha=0.6)
    if best is not None:
        b = next((k for k, r in enumerate(ran) if r["point_id"] == best["point_id"]), None)
        if b is not None:
            ax.plot(x, z[b], color="C3", lw=2.5, label=f"best: point {best['index']}")
            ax.legend(loc="upper right", fontsize=7)
    for j in x:
        ax.axvline(j, color="0.3", lw=0.6)
        ax.text(j, -0.06, f"{lo[j]:.3g}", ha="center", va="top", fontsize=6)
        ax.text(j, 1.04, f"{hi[j]:.3g}", ha="center", va="bottom", fontsize=6)
    ax.set_xticks(x, cols, rotation=30, ha="right", fontsize=7)
    ax.set_yticks([])
    ax.set_ylim(-0.12, 1.1)
    if feas.any():  # the colour scale of the objective (its better end at the top)
        from matplotlib.cm import ScalarMappable
        from matplotlib.colors import Normalize

        scale = cmap if spec.objective.goal == "max" else cmap.reversed()
        bar = fig.colorbar(ScalarMappable(Normalize(omin, omax), scale), ax=ax, shrink=0.9, pad=0.01)
        bar.set_label(f"{obj} (feasible points)", fontsize=7)
    goal = spec.objective.goal
    title = f"sweep {spec.name}: colour = {obj} ({goal}) of the feasible points, grey = infeasible"
    if constant:
        same = ", ".join(f"{k} = {v:.4g}" for k, v in constant.items())
        title += f"\nthe same for every point: {same}"
    ax.set_title(title, fontsize=8)
    return _save(fig, path)


def plot_pareto(
    spec: SweepSpec, rows: list[dict], front: list[dict], best: dict | None, path: Path
) -> Path | None:
    """``pareto.png`` (see the module docstring); None without points that have both metrics."""
    mx, my = spec.pareto
    ran = [
        r
        for r in rows
        if r["status"] == "ok" and not math.isnan(_num(r.get(mx))) and not math.isnan(_num(r.get(my)))
    ]
    if not ran:
        return None
    fig, grid = _figure(1, 1, (6.4, 4.8))
    ax = grid[0][0]
    ref = _scaled_rows(ran)
    limits = []
    for m in (mx, my):
        v = [_num(r[m]) for r in ref]
        lo, hi = min(v), max(v)
        pad = 0.06 * (hi - lo) if hi > lo else max(abs(hi), 1e-9) * 0.05
        limits.append((lo - pad, hi + pad))
    clipped = [r for r in ran if not all(a <= _num(r[m]) <= b for m, (a, b) in zip((mx, my), limits))]
    inside = [r for r in ran if r not in clipped]  # each point drawn once: inside, or at the edge
    feas = [r for r in inside if r.get("feasible")]
    infeas = [r for r in inside if not r.get("feasible")]
    if infeas:
        ax.plot(
            [_num(r[mx]) for r in infeas],
            [_num(r[my]) for r in infeas],
            "x",
            color="0.6",
            label=f"infeasible ({len(infeas)})",
        )
    if feas:
        ax.plot(
            [_num(r[mx]) for r in feas],
            [_num(r[my]) for r in feas],
            "o",
            color="C0",
            ms=4,
            label=f"feasible ({len(feas)})",
        )
    if front:
        ax.plot(
            [_num(r[mx]) for r in front],
            [_num(r[my]) for r in front],
            "-o",
            color="C1",
            ms=6,
            mfc="none",
            label=f"Pareto front ({len(front)})",
        )
    if best is not None:
        ax.plot(
            [_num(best.get(mx))],
            [_num(best.get(my))],
            "*",
            color="C3",
            ms=14,
            label=f"best {spec.objective.metric}: point {best['index']}",
        )
    if clipped:  # outside the scales (a walk that failed): at the edge, named in the legend
        ax.plot(
            [min(max(_num(r[mx]), limits[0][0]), limits[0][1]) for r in clipped],
            [min(max(_num(r[my]), limits[1][0]), limits[1][1]) for r in clipped],
            "v",
            color="0.4",
            ms=7,
            mfc="none",
            label=f"off the scale, at its edge ({len(clipped)}: "
            f"{sum(bool(r.get('feasible')) for r in clipped)} feasible)",
            clip_on=False,
        )
    ax.set_xlim(*limits[0])
    ax.set_ylim(*limits[1])
    gx, gy = METRICS[mx].goal, METRICS[my].goal
    ax.set_xlabel(f"{mx} ({'higher' if gx == 'max' else 'lower'} is better)")
    ax.set_ylabel(f"{my} ({'higher' if gy == 'max' else 'lower'} is better)")
    # below the axes: a legend inside would cover the markers at the scale's edges
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, frameon=False)
    ax.set_title(f"sweep {spec.name}", fontsize=9)
    return _save(fig, path)


def _goals(spec: SweepSpec) -> tuple[str, str]:
    return tuple(METRICS[m].goal or "max" for m in spec.pareto)  # type: ignore[return-value]


# ----------------------------------------------------------------------------- best.yaml
def _absolute(doc: dict[str, Any], spec: SweepSpec) -> dict[str, Any]:
    """Relative robot / task-stack paths of ``doc`` made absolute (they were relative to the base
    scenario, the best point's YAML lives elsewhere)."""
    from qpgait.robot import builtin_robot_names

    base_dir = spec.base_path.parent if spec.base_path is not None else Path.cwd()

    def resolve(value: str) -> str:
        p = Path(value).expanduser()
        if p.is_absolute():
            return value
        for c in (base_dir / p, Path.cwd() / p):
            if c.is_file():
                return str(c.resolve())
        return value

    robot = doc.get("robot")
    if isinstance(robot, str) and robot not in builtin_robot_names():
        doc["robot"] = resolve(robot)
    elif (
        isinstance(robot, dict)
        and isinstance(robot.get("name"), str)
        and robot["name"] not in builtin_robot_names()
    ):
        robot["name"] = resolve(robot["name"])
    tasks = doc.get("tasks")
    if isinstance(tasks, str) and Path(tasks).suffix:
        doc["tasks"] = resolve(tasks)
    return doc


def best_scenario(spec: SweepSpec, row: dict[str, Any]) -> dict[str, Any]:
    """The scenario document of a row's point that runs as is (see the module docstring)."""
    point = next(p for p in spec.points if p.point_id == row["point_id"])
    doc = spec.point_document(point)
    doc["name"] = f"{spec.name}-best"
    doc["description"] = (
        f"best feasible point of sweep {spec.name} (point {point.index}, {point.point_id}): "
        + ", ".join(f"{k}={v}" for k, v in point.params.items())
    )
    n = spec.file.max_steps
    gait = doc.setdefault("gait", {})
    if n is not None:
        steps = int(gait.get("steps", 9))
        if n < steps:
            gait["steps"] = n
            if isinstance(gait.get("footholds"), list):
                gait["footholds"] = gait["footholds"][:n]
    out = doc.get("output")
    if isinstance(out, dict):
        out.pop("dir", None)
    elif isinstance(out, str):
        doc.pop("output")
    return _absolute(copy.deepcopy(doc), spec)


def _yaml_text(spec: SweepSpec, row: dict[str, Any], doc: dict[str, Any]) -> str:
    import yaml

    lines = [
        f"# The best feasible point of sweep {spec.name} ({spec.source}), written by qpgait sweep.",
        f"# Point {row['index']} ({row['point_id']}): "
        + ", ".join(f"{a} = {row.get(a)}" for a in spec.axes)
        + ".",
        f"# Best by {spec.objective.goal}imum {spec.objective.metric}, among the points that "
        + ", ".join(_constraint_text(k, c) for k, c in spec.constraints.items())
        + ".",
        "# Its measured figures: " + ", ".join(f"{m} = {_fmt(row.get(m))}" for m in spec.metrics) + ".",
    ]
    if spec.file.max_steps is not None:
        lines.append(f"# The sweep walked --max-steps {spec.file.max_steps}: gait.steps is cut to it here.")
    lines += ["#", "#     qpgait run best.yaml", ""]
    return "\n".join(lines) + yaml.safe_dump(doc, sort_keys=False, allow_unicode=True)


def _constraint_text(name: str, c) -> str:
    if c.equals is not None:
        return f"{name} is {'true' if c.equals else 'false'}"
    parts = []
    if c.min is not None:
        parts.append(f"{name} >= {c.min:g}")
    if c.max is not None:
        parts.append(f"{name} <= {c.max:g}")
    return " and ".join(parts)


def _fmt(v: Any) -> str:
    if isinstance(v, bool) or v is None:
        return str(v).lower() if isinstance(v, bool) else "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


# ----------------------------------------------------------------------------- report.md
def _table(rows: list[dict], cols: list[str], limit: int = 30) -> str:
    out = ["| " + " | ".join(["point", *cols]) + " |", "|" + "---|" * (len(cols) + 1)]
    for r in rows[:limit]:
        out.append("| " + " | ".join([str(r["index"]), *(_fmt(r.get(c)) for c in cols)]) + " |")
    if len(rows) > limit:
        out.append(f"\n({len(rows) - limit} more rows in the table)")
    return "\n".join(out)


def write_report(
    spec: SweepSpec,
    rows: list[dict],
    out_dir: str | Path,
    *,
    sessions: list | None = None,
    figures: bool = True,
) -> dict[str, Any]:
    """Write the report files (see the module docstring) into ``out_dir``.

    Returns:
        ``{"best": row or None, "front": [rows], "files": [names written]}``.
    """
    from qpgait.outdir import ResultSet

    # one set, replacing the previous report's files as a whole (never mixed with this one's; a
    # failure, such as a full disk, leaves the previous report as it was)
    with ResultSet(out_dir, REPORT_FILES, first="report.md") as rs:
        return _write_report(spec, rows, rs.work, sessions, figures)


def _write_report(spec: SweepSpec, rows: list[dict], out: Path, sessions, figures: bool) -> dict[str, Any]:
    from qpgait.outdir import atomic_write_text

    feasible_rows = [r for r in rows if r.get("feasible")]
    obj = spec.objective.metric
    other = next((m for m in spec.pareto if m != obj), None)  # ties go to the other Pareto metric
    tiebreak = (other, METRICS[other].goal or "max") if other else None
    best = best_row(feasible_rows, obj, spec.objective.goal, tiebreak)
    front = pareto_front(feasible_rows, spec.pareto, _goals(spec))
    written: list[str] = []
    if figures:
        import matplotlib

        from qpgait.gait.figures import FIGURE_STYLE

        for name, draw in (
            ("heatmaps.png", lambda p: plot_heatmaps(spec, rows, p, best)),
            ("parallel.png", lambda p: plot_parallel(spec, rows, best, p)),
            ("pareto.png", lambda p: plot_pareto(spec, rows, front, best, p)),
        ):
            try:
                with matplotlib.rc_context(FIGURE_STYLE):
                    drawn = draw(out / name)
                if drawn is not None:
                    written.append(name)
            except Exception as exc:  # noqa: BLE001 - a figure never costs the table or best.yaml
                log.warning("%s not drawn: %s: %s", name, type(exc).__name__, exc)
    cols = [*spec.axes, *spec.pareto]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["index", "point_id", *dict.fromkeys(cols)])
    for r in front:
        w.writerow([r["index"], r["point_id"], *(r.get(c) for c in dict.fromkeys(cols))])
    atomic_write_text(out / "pareto.csv", buf.getvalue())
    written.append("pareto.csv")
    if best is not None:
        atomic_write_text(out / "best.yaml", _yaml_text(spec, best, best_scenario(spec, best)))
        written.append("best.yaml")
    atomic_write_text(out / "report.md", _markdown(spec, rows, best, front, written, sessions or []))
    written.insert(0, "report.md")
    return {"best": best, "front": front, "files": written}


def _markdown(spec, rows, best, front, files, sessions) -> str:
    counts: dict[str, int] = {}
    for r in rows:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    n_feas = sum(bool(r.get("feasible")) for r in rows)
    lines = [f"# Sweep {spec.name}", ""]
    if spec.file.description:
        lines += [spec.file.description.strip(), ""]
    lines += [
        f"Base scenario `{spec.base_label}`, {len(spec.points)} points over "
        + ", ".join(f"`{a}`" for a in spec.axes)
        + (f", walks cut to {spec.file.max_steps} steps" if spec.file.max_steps else "")
        + (", each replayed in MuJoCo" if spec.file.simulate else "")
        + ".",
        "",
        f"- rows: {len(rows)} of {len(spec.points)} ("
        + ", ".join(f"{k}: {v}" for k, v in sorted(counts.items()))
        + f"); feasible: {n_feas}",
        "- feasible: ran, and " + ", ".join(_constraint_text(k, c) for k, c in spec.constraints.items()),
        f"- objective: {spec.objective.goal}imize `{spec.objective.metric}`",
    ]
    for s in sessions:
        rate = s.get("points_per_s")
        start = s.get("startup_s") or 0.0
        lines.append(
            f"- session {s.get('started')}: {s.get('points_run')} points in "
            f"{s.get('points_wall_s', s.get('wall_s'))} s"
            + (f" (+ {start:.1f} s to start Ray)" if start >= 0.05 else "")
            + (f" = {rate:.3f} points/s" if rate else "")
            + f", {s.get('mode')}, {s.get('slots')} slot(s)"
            + (f", cluster {s['address']}" if s.get("address") else "")
            + f", {s.get('status')}"
        )
    lines += ["", "## Best feasible point", ""]
    if best is None:
        lines.append("No point is feasible.")
    else:
        lines += [
            f"Point {best['index']} (`{best['point_id']}`), written as `best.yaml` (`qpgait run best.yaml`):",
            "",
            _table([best], [*spec.axes, *spec.metrics]),
        ]
    lines += ["", f"## Pareto front: `{spec.pareto[0]}` vs `{spec.pareto[1]}` (feasible points)", ""]
    lines.append(_table(front, [*spec.axes, *spec.pareto]) if front else "Empty.")
    errors = [r for r in rows if r["status"] != "ok"]
    if errors:
        lines += ["", "## Points that did not run", ""]
        for r in errors[:20]:
            lines.append(f"- point {r['index']} ({r['status']}): {r.get('error')}")
        if len(errors) > 20:
            lines.append(f"- ... {len(errors) - 20} more (see `results.csv`)")
    lines += (
        ["", "## Files", ""]
        + [f"- `{f}`" for f in files]
        + ["- `results.csv`, `results.parquet`: one row per point", ""]
    )
    return "\n".join(lines)
