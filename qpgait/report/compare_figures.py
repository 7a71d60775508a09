"""Figures of a comparison report (the chapter's Figs. 9–15 and time per update by solver).

Each function draws one PNG from plain data (rows of ``comparison.json``, walk results, traces) and
returns its path; :func:`comparison_figures` draws every figure the data allows. matplotlib runs on
the non-interactive Agg backend; nothing is shown or printed. Lengths are plotted in mm, times in
s (per step) or µs (per update).
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

log = logging.getLogger(__name__)

HUMAN_STEP_S = 0.55  # the chapter's red reference line: 0.55 s per human step (Fig. 9)
_DPI = 110
_STYLE = {"fjacobian": "-", "conventional": "--", "floating": ":"}
_MARK = {"fjacobian": "o", "conventional": "s", "floating": "^"}


def _plt():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def _colours(solvers: Sequence[str]) -> dict[str, Any]:
    plt = _plt()
    cycle = plt.get_cmap("tab10").colors
    return {s: cycle[i % len(cycle)] for i, s in enumerate(dict.fromkeys(solvers))}


def _save(fig, path: Path, *, layout: bool = True) -> Path:
    from qpgait.outdir import atomic_path

    if layout:
        fig.tight_layout()
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=_DPI)
    finally:
        _plt().close(fig)
    log.debug("figure written: %s", path)
    return path


def _ran(rows: list[dict]) -> list[dict]:
    return [r for r in rows if r.get("iterations_total") is not None]


def plot_per_step(rows: list[dict], key: str, primary: str | None, path: Path, *,
                  ylabel: str, title: str, human_line: bool = False, log_y: bool = False) -> Path:
    """Per-step values of the primary pair as bars (left) and of every method as a table of
    coloured cells (right: one row per method, one column per step, the value written in each,
    colour on a log scale). Some twenty methods as lines shared colours and hid each other.

    Args:
        rows: comparison rows with ``key`` a per-step list (``compute_time_per_step_s`` [s] or
            ``iterations_per_step``).
        primary: solver whose F-Jacobian / conventional pair gets the bar panel, or None.
        human_line: draw the chapter's 0.55 s/step human reference.
    """
    from matplotlib.colors import LogNorm

    plt = _plt()
    rows = _ran(rows)
    n_steps = max((len(r[key]) for r in rows), default=0)
    fig, (ax0, ax1) = plt.subplots(
        1, 2, figsize=(12, max(4.4, 0.24 * len(rows) + 1.6)), gridspec_kw={"width_ratios": [1, 1.4]}
    )
    pair = [r for r in rows if r["solver"] == primary and r["jacobian"] in ("fjacobian", "conventional")]
    for i, r in enumerate(sorted(pair, key=lambda r: r["jacobian"] != "fjacobian")):
        v = np.asarray(r[key], dtype=float)
        x = np.arange(1, len(v) + 1) + (i - 0.5) * 0.38
        ax0.bar(x, v, width=0.38, label=f"{r['solver']} {r['jacobian']}",
                color="tab:blue" if r["jacobian"] == "fjacobian" else "tab:orange")
    ax0.set_title(f"{title}: {primary or '-'}", fontsize=10)
    if human_line:
        ax0.axhline(HUMAN_STEP_S, color="red", lw=2, label="human step 0.55 s")
    if log_y:
        ax0.set_yscale("log")
    ax0.set_xlabel("step")
    ax0.set_ylabel(ylabel)
    ax0.set_xticks(np.arange(1, n_steps + 1))
    ax0.grid(alpha=0.3)
    ax0.margins(y=0.25)  # headroom for the legend above the bars
    ax0.legend(fontsize=8, loc="upper right", ncol=2)

    table = np.full((len(rows), n_steps), np.nan)
    for i, r in enumerate(rows):
        v = np.asarray(r[key], dtype=float)
        table[i, : len(v)] = v
    positive = table[np.isfinite(table) & (table > 0)]
    if positive.size:
        norm = LogNorm(float(positive.min()), max(float(positive.max()), float(positive.min()) * 1.01))
        im = ax1.imshow(np.ma.masked_invalid(np.where(table > 0, table, np.nan)), aspect="auto",
                        cmap="viridis", norm=norm)  # fmt: skip
        bar = fig.colorbar(im, ax=ax1, shrink=0.9, pad=0.01)
        bar.set_label(ylabel + (" (the human step: 0.55 s)" if human_line else ""), fontsize=8)
        if len(rows) * n_steps <= 400:
            for (i, j), v in np.ndenumerate(table):
                if np.isfinite(v):
                    light = v > 0 and norm(v) > 0.6
                    ax1.text(j, i, f"{v:.3g}", ha="center", va="center", fontsize=6,
                             color="k" if light else "w")  # fmt: skip
    ax1.set_yticks(range(len(rows)), [f"{r['solver']} {r['jacobian']}" for r in rows], fontsize=7)
    ax1.set_xticks(range(n_steps), [str(k) for k in range(1, n_steps + 1)])
    ax1.set_xlabel("step")
    ax1.set_title(f"{title}: every method", fontsize=10)
    return _save(fig, path)


def plot_ankle_trajectories(traces: dict[str, Any], path: Path, *, zoom_step: int | None = None) -> Path:
    """Figs. 11–12: the left ankle after every update vs its plan, F-Jacobian and conventional.

    Args:
        traces: Jacobian kind → :class:`~qpgait.report.bench.MethodRun` run with ``trace=True``.
        zoom_step: step (0-based) shown enlarged in the lower row (default: the middle swing step).
    """
    plt = _plt()
    kinds = [k for k in ("fjacobian", "conventional") if k in traces and traces[k].result is not None]
    ncol = max(len(kinds), 1)
    fig, axes = plt.subplots(2, ncol, figsize=(6.2 * ncol, 7.8), squeeze=False)
    for col, kind in enumerate(kinds):
        run = traces[kind]
        knots = [k for k in run.result.knots if k.stance == "right"]  # the left foot swings
        plan = np.array([k.p_world_swing_target for k in knots]).reshape(-1, 3) * 1e3
        final = np.array([k.p_world_swing for k in knots]).reshape(-1, 3) * 1e3
        trace = run.trace if run.trace is not None else np.zeros((0, 7))
        swinging = trace[:, 3] > 0.5  # rows [x, y, z, swinging, x*, y*, z*] [m]
        pts, pts_target = trace[swinging, :3] * 1e3, trace[swinging, 4:] * 1e3
        steps = sorted({k.step for k in knots})
        zs = zoom_step if zoom_step in steps else (steps[len(steps) // 2] if steps else None)
        name = "F-Jacobian" if kind == "fjacobian" else "conventional Jacobian"
        for row, ax in enumerate(axes[:, col]):
            sel = (np.ones(len(knots), bool) if row == 0
                   else np.array([k.step == zs for k in knots], dtype=bool))
            if row == 0 or not sel.any():
                m = np.ones(len(pts), bool)
            else:  # the updates whose target is one of this step's knots
                d = np.linalg.norm(pts_target[:, None, :] - plan[sel][None, :, :], axis=2)
                m = d.min(axis=1) < 1e-6
            ax.plot(plan[sel, 0], plan[sel, 2], "-", color="0.6", lw=1, label="planned (knot targets)")
            ax.plot(pts[m, 0], pts[m, 2], ".", ms=2.5 if row == 0 else 5, color="tab:red",
                    label="after each update")
            ax.plot(final[sel, 0], final[sel, 2], "o", ms=3 if row == 0 else 6, mfc="none",
                    color="tab:blue", label="accepted (within the acceptable error)")
            ax.set_xlabel("x [mm]")
            ax.set_ylabel("z [mm]")
            ax.grid(alpha=0.3)
            where = "whole walk" if row == 0 else f"step {zs + 1 if zs is not None else '-'}"
            ax.set_title(f"left ankle, {run.method.solver} {name} ({where})", fontsize=10)
    if kinds:
        handles, labels = axes[0, 0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return _save(fig, path, layout=False)


def plot_error_after_update(results: dict[str, Any], tolerance_m: float, path: Path) -> Path:
    """Figs. 13–14: largest checked position error after each update, conventional vs F-Jacobian.

    Args:
        results: Jacobian kind → :class:`~qpgait.walk.WalkResult`.
        tolerance_m: acceptable error [m] (drawn as a line).
    """
    plt = _plt()
    kinds = [k for k in ("conventional", "fjacobian") if results.get(k) is not None]
    fig, axes = plt.subplots(1, max(len(kinds), 1), figsize=(6.2 * max(len(kinds), 1), 4.2),
                             squeeze=False, sharey=True)
    for ax, kind in zip(axes[0], kinds):
        res = results[kind]
        err = np.array([e for k in res.knots for e in k.error_history[1:]]) * 1e3
        ax.semilogy(np.arange(1, err.size + 1), np.maximum(err, 1e-9), ".", ms=2.5,
                    color="tab:orange" if kind == "conventional" else "tab:blue")
        ax.axhline(tolerance_m * 1e3, color="red", lw=1, label=f"acceptable error {tolerance_m * 1e3:g} mm")
        peak = err.max() if err.size else 0.0
        fig_no = "13" if kind == "conventional" else "14"
        label = "conventional Jacobian" if kind == "conventional" else "F-Jacobian"
        ax.set_title(f"Fig. {fig_no}: {res.solver} {label} (max {peak:.3g} mm)", fontsize=10)
        ax.set_xlabel("update (cumulative over the walk)")
        ax.set_ylabel("position error after the update [mm]")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    return _save(fig, path)


def plot_sweep(sweep: dict[str, Any], path: Path) -> Path:
    """Fig. 15: total updates vs acceptable error per method (hollow markers: some knots failed)."""
    plt = _plt()
    tol_mm = np.array(sweep["tolerances_m"]) * 1e3
    colours = _colours([m["solver"] for m in sweep["methods"]])
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for m in sweep["methods"]:
        counts = np.array([np.nan if v is None else v for v in m["iterations_total"]], dtype=float)
        if np.all(np.isnan(counts)):
            continue
        failed = np.array([bool(f) for f in m["failed_knots"]])
        kind = m["jacobian"]
        ax.plot(tol_mm, counts, _STYLE.get(kind, "-"), color=colours[m["solver"]],
                marker=_MARK.get(kind, "o"), label=f"{m['solver']} {kind}")
        if failed.any():
            ax.plot(tol_mm[failed], counts[failed], _MARK.get(kind, "o"), ms=11, mfc="none",
                    color="red")
    ax.axhline(sweep["knots"], color="0.5", lw=1, ls="-.", label=f"{sweep['knots']} knots")
    ax.set_xscale("log")
    ax.invert_xaxis()
    ax.set_xlabel("acceptable error [mm]")
    ax.set_ylabel("total updates over the walk")
    ax.set_title("Fig. 15: acceptable error vs total updates (red ring: knots failed)", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return _save(fig, path)


def plot_time_per_update(rows: list[dict], path: Path) -> Path:
    """Median full update per method [µs] with its 95th percentile (whisker), log scale; each bar's
    figures written after its whisker's end (written at the bar's end, the whiskers struck them
    through)."""
    plt = _plt()
    rows = [r for r in _ran(rows) if r.get("time_per_update_s")]
    fig, ax = plt.subplots(figsize=(8, 0.32 * len(rows) + 1.4))
    labels = [f"{r['solver']} {r['jacobian']}" for r in rows]
    med = np.array([r["time_per_update_s"] for r in rows]) * 1e6
    p95 = np.array([r.get("time_per_update_p95_s") or r["time_per_update_s"] for r in rows]) * 1e6
    colours = ["tab:blue" if r["jacobian"] == "fjacobian" else "tab:orange"
               if r["jacobian"] == "conventional" else "tab:green" for r in rows]
    y = np.arange(len(rows))
    ax.barh(y, med, color=colours, xerr=[np.zeros_like(med), np.maximum(p95 - med, 0)], capsize=3)
    for yi, v, top in zip(y, med, p95):
        ax.text(max(v, top) * 1.12, yi, f"{v:.0f} (p95 {top:.0f})", va="center", fontsize=7)
    ax.set_yticks(y, labels, fontsize=8)
    ax.invert_yaxis()
    ax.set_xscale("log")
    if len(rows):
        ax.set_xlim(right=float(np.max(np.maximum(med, p95))) * 6)  # room for the figures
    ax.set_xlabel("full update [µs] (median; whisker: 95th percentile)")
    ax.set_title("time per update by solver (blue F-Jacobian, orange conventional, green floating base)",
                 fontsize=9)
    ax.grid(alpha=0.3, axis="x", which="both")
    return _save(fig, path)


def comparison_figures(comparison: Any, out_dir: Path) -> dict[str, Path]:
    """Draw every figure the comparison's data allows into ``out_dir``; name → path."""
    data = comparison.data
    rows, primary = data["rows"], data.get("primary_solver")
    out_dir.mkdir(parents=True, exist_ok=True)
    figs: dict[str, Path] = {}
    if _ran(rows):
        figs["fig09"] = plot_per_step(rows, "compute_time_per_step_s", primary,
                                      out_dir / "fig09_compute_time_per_step.png",
                                      ylabel="IK compute time per step [s]",
                                      title="compute time per step", human_line=True, log_y=True)
        figs["fig10"] = plot_per_step(rows, "iterations_per_step", primary,
                                      out_dir / "fig10_updates_per_step.png",
                                      ylabel="IK updates per step", title="updates per step")
        figs["time_per_update"] = plot_time_per_update(rows, out_dir / "time_per_update.png")
    if comparison.traces:
        figs["fig11_12"] = plot_ankle_trajectories(comparison.traces,
                                                   out_dir / "fig11_12_ankle_trajectories.png")
        results = {k: r.result for k, r in comparison.traces.items()}
        figs["fig13_14"] = plot_error_after_update(results, data["tolerance_m"],
                                                   out_dir / "fig13_14_error_after_update.png")
    if data.get("sweep") and data["sweep"]["methods"]:
        figs["fig15"] = plot_sweep(data["sweep"], out_dir / "fig15_acceptable_error_sweep.png")
    return figs
