"""Figures of a walk (the chapter's Figs. 9–11 and 13), drawn without pyplot global state.

Each function takes a :class:`~qpgait.walk.WalkResult` (and the :class:`~qpgait.gait.GaitPlan`
where planned curves are drawn) and an output path (``.png``, or ``.pdf`` which also writes a PNG
next to it), and returns the path. Axes are in mm and s; results are in SI units. Partial results
(interrupted walks) and empty ones are drawn as far as they go.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from qpgait.gait import GaitPlan
from qpgait.walk import WalkResult

if TYPE_CHECKING:  # matplotlib is imported when a figure is drawn, not with the module
    from matplotlib.figure import Figure

__all__ = [
    "FIGURE_FILES",
    "HUMAN_STEP_S",
    "plot_error_per_update",
    "plot_solved_ankle",
    "plot_time_per_step",
    "plot_updates_per_step",
    "write_run_figures",
]

#: The chapter's reference line: a human walks 90–110 steps/min, about 0.55 s per step.
HUMAN_STEP_S = 0.55
_MM = 1e3
_DPI = 150

#: File names written by :func:`write_run_figures`, keyed by the chapter's figure number.
FIGURE_FILES = {
    7: "fig07_swing_plan.png",
    8: "fig08_com_zmp.png",
    9: "fig09_time_per_step.png",
    10: "fig10_updates_per_step.png",
    11: "fig11_solved_ankle.png",
    13: "fig13_error_per_update.png",
}


def _style():
    """The figures' matplotlib style, as a context."""
    import matplotlib

    from qpgait.gait.figures import FIGURE_STYLE

    return matplotlib.rc_context(FIGURE_STYLE)


def _figure(size: tuple[float, float]) -> Figure:
    from matplotlib.figure import Figure

    return Figure(figsize=size, layout="constrained")


def _save(fig: Figure, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix.lower() == ".pdf":
        fig.savefig(path)
        fig.savefig(path.with_suffix(".png"), dpi=_DPI)
    else:
        fig.savefig(path.with_suffix(".png"), dpi=_DPI)
    return path


def _label(result: WalkResult) -> str:
    return f"{result.robot}, {result.solver}, {result.jacobian}"


def _no_data(ax, text: str = "no knot solved") -> None:
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, color="0.4")


def _steps_axis(ax, n: int) -> np.ndarray:
    x = np.arange(1, n + 1)
    ax.set_xticks(x)
    ax.set_xlabel("step")
    return x


def plot_time_per_step(result: WalkResult, path: str | Path) -> Path:
    """IK compute time per step (chapter Fig. 9), log scale, with the 0.55 s human-step line.

    Args:
        result: the walk.
        path: output file (.png or .pdf).
    """
    with _style():
        fig = _figure((6.0, 3.4))
        ax = fig.add_subplot()
        times = np.array(result.per_step("compute_time_s")) if result.steps else np.zeros(0)
        x = _steps_axis(ax, result.steps)
        solved = np.isin(np.arange(result.steps), [k.step for k in result.knots])
        ax.bar(x[solved], times[solved], color="#4c72b0", label="IK compute time")
        for xi, t in zip(x[solved], times[solved]):
            if t > 0:
                ax.text(xi, t, f"{t * 1e3:.1f} ms", ha="center", va="bottom", fontsize=6)
        ax.axhline(HUMAN_STEP_S, color="r", lw=1.6, label=f"human step {HUMAN_STEP_S} s")
        if result.knots:
            period = _step_period(result)
            if period:
                ax.axhline(period, color="0.4", ls="--", lw=1, label=f"this gait's step {period:.2f} s")
        ax.set_yscale("log")
        ax.set_ylabel("time per step [s]")
        total = float(times.sum()) if times.size else 0.0
        ax.set_title(f"IK time per step ({_label(result)}): total {total:.3f} s")
        ax.legend(loc="center right")
        ax.grid(True, axis="y", which="both", lw=0.3, alpha=0.5)
        if not result.knots:
            _no_data(ax)
        return _save(fig, path)


def _step_period(result: WalkResult) -> float | None:
    """Step duration [s] from the knot times (knots are evenly spaced within a walk)."""
    by_step: dict[int, list[float]] = {}
    for k in result.knots:
        by_step.setdefault(k.step, []).append(k.time)
    full = [v for v in by_step.values() if len(v) > 1]
    if not full:
        return None
    t = np.array(full[0])
    return float((t[-1] - t[0]) * len(t) / (len(t) - 1))


def plot_updates_per_step(result: WalkResult, path: str | Path) -> Path:
    """IK updates per step (chapter Fig. 10), with the one-update-per-knot level.

    Args:
        result: the walk.
        path: output file (.png or .pdf).
    """
    with _style():
        fig = _figure((6.0, 3.4))
        ax = fig.add_subplot()
        updates = np.array(result.per_step("updates"), dtype=float) if result.steps else np.zeros(0)
        x = _steps_axis(ax, result.steps)
        knots = np.zeros(result.steps)
        moving = np.zeros(result.steps)
        failed = np.zeros(result.steps)
        for k in result.knots:
            knots[k.step] += 1
            moving[k.step] += not k.stationary
            failed[k.step] += not k.converged
        ax.bar(x, updates, color="#55a868", label="IK updates")
        for xi, u in zip(x, updates):
            if u > 0:
                ax.text(xi, u, f"{int(u)}", ha="center", va="bottom", fontsize=6)
        ax.plot(x, knots, "k_", ms=14, mew=1.5, label="knots (1 update each)")
        ax.plot(x, moving, "_", color="0.5", ms=14, mew=1.5, label="moving knots")
        if failed.any():
            ax.plot(x[failed > 0], updates[failed > 0], "rx", label="step with failed knots")
        ax.set_ylabel("updates per step")
        top = max(1.0, float(updates.max(initial=0)), float(knots.max(initial=0)))
        ax.set_ylim(0, top * 1.35)  # room for the legend above the bars
        ax.set_title(f"IK updates per step ({_label(result)}): total {int(updates.sum())}")
        ax.legend(loc="upper center", ncols=4)
        ax.grid(True, axis="y", lw=0.3, alpha=0.5)
        if not result.knots:
            _no_data(ax)
        return _save(fig, path)


def plot_solved_ankle(result: WalkResult, plan: GaitPlan, path: str | Path) -> Path:
    """Solved swing-ankle positions over the planned paths (chapter Figs. 11–12).

    Top: side view (x–z) of the planned swing paths and the solved ankle at each knot; bottom:
    swing-ankle error |solved − target| per knot against time, with the tolerance.

    Args:
        result: the walk.
        plan: its gait plan.
        path: output file (.png or .pdf).
    """
    from qpgait.gait.figures import SIDE_COLORS

    with _style():
        fig = _figure((7.0, 5.4))
        side, err = fig.add_subplot(2, 1, 1), fig.add_subplot(2, 1, 2)
        for sp in plan.swing_plans:
            ts = np.linspace(sp.step.t_liftoff, sp.step.t_touchdown, 120)
            p = sp.world(ts) * _MM
            side.plot(p[:, 0], p[:, 2], color=SIDE_COLORS[sp.step.swing], lw=0.8, alpha=0.5)
        recs = [k for k in result.knots if k.p_world_swing is not None]
        seen: set[str] = set()
        for side_name in ("left", "right"):
            sel = [k for k in recs if k.stance != side_name]  # knots where this foot swings
            if not sel:
                continue
            p = np.array([k.p_world_swing for k in sel]) * _MM
            ok = np.array([k.converged for k in sel])
            label = f"solved {side_name} ankle" if side_name not in seen else None
            seen.add(side_name)
            side.plot(p[ok, 0], p[ok, 2], "o", ms=2.2, color=SIDE_COLORS[side_name], label=label)
            if (~ok).any():
                side.plot(p[~ok, 0], p[~ok, 2], "x", ms=4, color="k")
        side.plot([], [], color="0.5", lw=0.8, label="planned")
        if any(not k.converged for k in recs):
            side.plot([], [], "x", ms=4, color="k", label="failed knot")
        side.set(xlabel="x [mm]", ylabel="z [mm]", title=f"Solved swing ankle ({_label(result)})")
        side.legend(loc="upper right", ncols=2)
        side.grid(True, lw=0.3, alpha=0.5)
        if recs:
            t = np.array([k.time for k in recs])
            e = np.array([np.linalg.norm(k.p_world_swing - k.p_world_swing_target) for k in recs]) * _MM
            e = np.maximum(e, 1e-9)
            err.semilogy(t, e, ".", ms=2.5, color="k", label="|solved − target|")
            err.axhline(result.tolerance_m * _MM, color="r", lw=1, label="acceptable error")
            err.legend(loc="lower right")
        else:
            _no_data(err)
        err.set(xlabel="t [s]", ylabel="swing ankle error [mm]", title="Swing-ankle error per knot")
        err.grid(True, which="both", lw=0.3, alpha=0.5)
        return _save(fig, path)


def plot_error_per_update(result: WalkResult, path: str | Path) -> Path:
    """Largest checked position error after each IK update (chapter Figs. 13–14).

    The x axis counts the updates ("computations") over the whole walk; each point is the error
    after that update [mm], log scale, with the acceptable error.

    Args:
        result: the walk.
        path: output file (.png or .pdf).
    """
    with _style():
        fig = _figure((7.0, 3.6))
        ax = fig.add_subplot()
        after = [e for k in result.knots for e in k.error_history[1:]]
        tol = result.tolerance_m * _MM
        if after:
            e = np.maximum(np.array(after) * _MM, 1e-9)
            n = np.arange(1, e.size + 1)
            ok = e <= tol
            ax.semilogy(n[ok], e[ok], ".", ms=2.5, color="#4c72b0", label="error ≤ acceptable")
            ax.semilogy(n[~ok], e[~ok], ".", ms=2.5, color="#dd8452", label="error > acceptable")
            ax.set_title(
                f"Position error after each IK update ({_label(result)}): {e.size} updates, "
                f"max {e.max():.3g} mm"
            )
        else:
            ax.set_title(f"Position error after each IK update ({_label(result)})")
            _no_data(ax, "no IK update")
        ax.axhline(tol, color="r", lw=1, label=f"acceptable error {tol:g} mm")
        ax.set(xlabel="IK update (computation) number", ylabel="largest position error [mm]")
        ax.legend(loc="upper right")
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
        return _save(fig, path)


def write_run_figures(
    result: WalkResult, plan: GaitPlan, out_dir: str | Path, *, written: list[Path] | None = None
) -> list[Path]:
    """Write all figures of a run into ``out_dir`` (names in :data:`FIGURE_FILES`).

    Each figure is drawn to a temporary name in ``out_dir`` and renamed into place when complete.

    Args:
        result, plan: the walk and its plan.
        out_dir: the directory.
        written: if given, each figure's path is appended as soon as it is in place (so a caller
            interrupted mid-way knows which figures exist).
    """
    from qpgait.gait import plot_com_zmp, plot_swing_ankle
    from qpgait.outdir import atomic_path

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    done = written if written is not None else []
    drawers = (
        (7, lambda p: plot_swing_ankle(plan, p)),
        (8, lambda p: plot_com_zmp(plan, p)),
        (9, lambda p: plot_time_per_step(result, p)),
        (10, lambda p: plot_updates_per_step(result, p)),
        (11, lambda p: plot_solved_ankle(result, plan, p)),
        (13, lambda p: plot_error_per_update(result, p)),
    )
    for number, draw in drawers:
        target = out / FIGURE_FILES[number]
        with atomic_path(target) as tmp:
            draw(tmp)
        done.append(target)
    return list(done)
