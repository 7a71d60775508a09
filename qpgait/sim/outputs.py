"""What ``qpgait simulate`` writes: ``sim.json``, ``sim.csv`` and the figure ``sim.png``.

``sim.csv`` is on the plan's clock (the ``time`` of ``joints.csv``), one row per
``record_period``: ``time`` [s], the base pose ``base_x, base_y, base_z`` [m] and quaternion
``base_qw, base_qx, base_qy, base_qz`` (world frame), then one column per joint [rad] in the
robot's joint order — the same columns as ``joints.csv`` after its metadata, so a viewer can play
it the same way with a free base.

The three files are one result set (:class:`qpgait.outdir.ResultSet`): written into a staging
directory and swapped in at the end as a whole, so a previous replay's files are never left beside
new ones (``--no-figures`` leaves no old ``sim.png``), and a failure (a full disk) leaves the
previous replay as it was.
"""

from __future__ import annotations

import csv
import io
import json
import logging
from pathlib import Path

import numpy as np

from qpgait.outdir import OutputDir, atomic_path
from qpgait.sim.replay import SimResult

log = logging.getLogger(__name__)

SIM_JSON, SIM_CSV, SIM_PNG = "sim.json", "sim.csv", "sim.png"
#: The result set of a replay (replaced as a whole).
SIM_FILES = (SIM_JSON, SIM_CSV, SIM_PNG)
BASE_COLUMNS = ("base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz")


def _atomic_write(path: Path, data: bytes) -> None:
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


def _json_safe(value):
    if isinstance(value, dict):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if isinstance(value, (np.floating, float)):
        return float(value) if np.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def sim_csv_rows(result: SimResult, period: float) -> tuple[list[str], np.ndarray]:
    """Header and rows of ``sim.csv``: samples every ``period`` seconds (and the last one)."""
    dt = float(np.median(np.diff(result.t))) if len(result.t) > 1 else period
    step = max(1, int(round(period / dt)))
    idx = np.arange(0, len(result.t), step)
    if idx[-1] != len(result.t) - 1:
        idx = np.r_[idx, len(result.t) - 1]
    rows = np.column_stack(
        [result.t[idx], result.p_world_base[idx], result.quat_world_base[idx], result.q[idx]]
    )
    return ["time", *BASE_COLUMNS, *result.joint_names], rows


def write_sim_outputs(
    result: SimResult,
    out_dir: str | Path | OutputDir,
    *,
    figures: bool = True,
    record_period: float | None = None,
) -> list[Path]:
    """Write ``sim.json``, ``sim.csv`` and (with ``figures``) ``sim.png`` into ``out_dir``, as one
    set replacing a previous replay's (see the module docstring).

    Args:
        out_dir: a path (checked, created and locked here) or an opened
            :class:`~qpgait.outdir.OutputDir`.

    Returns:
        the paths written.
    """
    if not isinstance(out_dir, OutputDir):
        with OutputDir(out_dir, replaces=SIM_FILES) as out:
            return write_sim_outputs(result, out, figures=figures, record_period=record_period)
    with out_dir.replacing(SIM_FILES, first=SIM_JSON):
        names = _write_set(result, out_dir.work, figures, record_period)
    return [out_dir.path / n for n in names]


def _write_set(result: SimResult, out: Path, figures: bool, record_period: float | None) -> list[str]:
    period = record_period or result.metrics.get("settings", {}).get("record_period_s", 0.01)
    paths = []
    doc = json.dumps(_json_safe(result.summary()), indent=2, allow_nan=False) + "\n"
    _atomic_write(out / SIM_JSON, doc.encode())
    paths.append(out / SIM_JSON)
    header, rows = sim_csv_rows(result, period)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for row in rows:
        w.writerow([f"{v:.6f}" if i == 0 else f"{v:.9g}" for i, v in enumerate(row)])
    _atomic_write(out / SIM_CSV, buf.getvalue().encode())
    paths.append(out / SIM_CSV)
    if figures:
        paths.append(plot_sim(result, out / SIM_PNG))
    log.info("wrote %s", ", ".join(p.name for p in paths))
    return [p.name for p in paths]


def plot_sim(result: SimResult, path: str | Path) -> Path:
    """The replay at a glance: trunk tilt, base height, base x/y against time, and a top view."""
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from qpgait.gait.figures import FIGURE_STYLE, SIDE_COLORS

    path = Path(path)
    m = result.metrics
    t = result.t
    crit = m["criteria"]
    t_fall = m["fall_time_s"]
    t0, t1 = m["t_first_knot_s"], m["t_last_knot_s"]
    with matplotlib.rc_context(FIGURE_STYLE):
        fig = Figure(figsize=(9.0, 6.0), layout="constrained")
        FigureCanvasAgg(fig)
        ax_tilt, ax_h, ax_xy, ax_top = fig.subplots(2, 2).ravel()

        def phases(ax) -> None:  # shaded: the first and last postures held; dashed: the fall
            ax.axvspan(t[0], min(t0, t[-1]), color="0.92", lw=0)
            if t1 < t[-1]:
                ax.axvspan(t1, t[-1], color="0.92", lw=0)
            if t_fall is not None:
                ax.axvline(t_fall, color="k", lw=0.8, ls="--")
            ax.set_xlim(t[0], t[-1])

        phases(ax_tilt)
        ax_tilt.plot(t, result.tilt, color="C2", label="from the vertical")
        ax_tilt.plot(t, result.tilt_error, color="C4", ls="-.", label="from the planned base")
        limit = crit["tilt_limit_rad"]
        peak = float(max(np.max(result.tilt), np.max(result.tilt_error)))
        if peak > 0.3 * limit:  # near or past the limit: draw it
            ax_tilt.axhline(limit, color="k", lw=0.8, ls=":", label="fall limit (from the plan)")
            title = "base tilt"
        else:  # far below it: keep the scale of the motion
            ax_tilt.set_ylim(0.0, 1.2 * max(peak, 1e-3))
            title = f"base tilt (fall limit {limit:g} rad, off scale)"
        ax_tilt.set(xlabel="t [s]", ylabel="trunk tilt [rad]", title=title)
        ax_tilt.legend(loc="upper left")

        phases(ax_h)
        ax_h.plot(t, result.height, color="C2", label="simulated")
        ax_h.plot(t, result.height_planned, color="0.4", ls="--", label="planned")
        ratio = crit["height_ratio_limit"]
        if np.min(result.height / np.maximum(result.height_planned, 1e-9)) < 0.5 * (1 + ratio):
            ax_h.plot(t, ratio * result.height_planned, color="k", lw=0.8, ls=":", label="fall limit")
            title = "base height"
        else:
            title = f"base height (fall limit {ratio:g} x planned, off scale)"
        ax_h.set(xlabel="t [s]", ylabel="height above floor [m]", title=title)
        ax_h.legend(loc="lower left")

        phases(ax_xy)
        for k, (axis, color) in enumerate((("x", "C0"), ("y", "C1"))):
            ax_xy.plot(t, result.p_world_base[:, k], color=color, label=f"{axis} simulated")
            ax_xy.plot(t, result.p_world_base_planned[:, k], color=color, ls="--", label=f"{axis} planned")
        ax_xy.set(xlabel="t [s]", ylabel="base position [m]", title="base x, y")
        ax_xy.legend(loc="best", ncol=2)

        ax_top.plot(
            result.p_world_base_planned[:, 0],
            result.p_world_base_planned[:, 1],
            color="0.4",
            ls="--",
            label="base planned",
        )
        ax_top.plot(result.p_world_base[:, 0], result.p_world_base[:, 1], color="C2", label="base simulated")
        for side in ("left", "right"):
            fh = np.array([(x, y) for s, x, y in result.footholds if s == side]).reshape(-1, 2)
            if len(fh):
                ax_top.plot(
                    fh[:, 0],
                    fh[:, 1],
                    "s",
                    mfc="none",
                    color=SIDE_COLORS[side],
                    ms=5,
                    label=f"{side} footholds",
                )
            p = result.p_world_foot[side]
            ax_top.plot(p[:, 0], p[:, 1], color=SIDE_COLORS[side], lw=0.6, alpha=0.7)
        ax_top.set(xlabel="x [m]", ylabel="y [m]", title="top view")
        ax_top.set_aspect("equal", adjustable="datalim")
        ax_top.legend(loc="best")

        verdict = "upright" if m["upright"] else f"fell at t = {t_fall:.2f} s ({m['fall_reason']})"
        ratio = m["distance_ratio"]
        walked = f", walked {100 * ratio:.0f} % of the plan" if ratio is not None else ""
        fig.suptitle(f"{m['robot']} in MuJoCo {m['versions']['mujoco']}: {verdict}{walked}", fontsize=9)
        path.parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=150)
    return path
