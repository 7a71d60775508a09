"""Figures of a gait plan (the chapter's Figs. 7 and 8), drawn without pyplot global state.

Plot axes are in millimetres (the plan itself is in metres).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from qpgait.errors import ParameterError
from qpgait.gait.footsteps import Foothold
from qpgait.gait.plan import GaitPlan

__all__ = ["plot_swing_ankle", "plot_com_zmp"]

_MM = 1e3
#: Colours of the left and right feet in every qpgait figure.
SIDE_COLORS = {"left": "#1f77b4", "right": "#d62728"}
_COLORS = SIDE_COLORS
#: Matplotlib rc settings shared by qpgait's figures (paper-sized text).
FIGURE_STYLE = {
    "font.size": 8,
    "axes.titlesize": 9,
    "axes.labelsize": 8,
    "legend.fontsize": 7,
    "lines.linewidth": 1.2,
}
_STYLE = FIGURE_STYLE


def _save(fig: Figure, path: str | Path) -> Path:
    """Write ``fig`` as PNG (at ``path`` or next to it) and as PDF if ``path`` ends in .pdf."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".png", ".pdf"):
        raise ParameterError(f"got {str(path)!r}; must end in .png or .pdf", field="path")
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path.with_suffix(".png"), dpi=200)
    if suffix == ".pdf":
        fig.savefig(path)
    return path


def _new_figure(size: tuple[float, float]) -> Figure:
    import matplotlib

    with matplotlib.rc_context(_STYLE):
        fig = Figure(figsize=size, layout="constrained")
    return fig


def _foot_outline(f: Foothold, length: float, width: float) -> np.ndarray:
    """Corners of a schematic sole rectangle [mm], shape (4, 2)."""
    c, s = np.cos(f.yaw), np.sin(f.yaw)
    local = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]]) * [length / 2, width / 2]
    rot = np.array([[c, -s], [s, c]])
    return (local @ rot.T + [f.x, f.y]) * _MM


def _draw_footholds(ax, plan: GaitPlan) -> None:
    fp = plan.footsteps
    width = 0.5 * fp.params.step_width
    length = 1.6 * width
    feet = [fp.left0, fp.right0] + [s.swing_to for s in fp.steps]
    for i, f in enumerate(feet):
        ax.add_patch(
            Polygon(
                _foot_outline(f, length, width),
                closed=True,
                facecolor=_COLORS[f.side],
                alpha=0.15 if i >= 2 else 0.3,
                edgecolor=_COLORS[f.side],
                linewidth=0.6,
            )
        )


def plot_swing_ankle(plan: GaitPlan, path: str | Path) -> Path:
    """Planned swing-ankle paths (chapter Fig. 7): side view, top view and x/y/z versus time.

    Args:
        plan: the gait plan.
        path: output file, ``.png`` or ``.pdf`` (a PDF also gets a PNG next to it).

    Returns:
        ``Path(path)``.
    """
    import matplotlib

    with matplotlib.rc_context(_STYLE):
        fig = _new_figure((7.0, 6.2))
        grid = fig.add_gridspec(3, 2)
        side = fig.add_subplot(grid[0, :])
        top = fig.add_subplot(grid[1, 0])
        rel = fig.add_subplot(grid[1, 1])
        tim = fig.add_subplot(grid[2, :])
        tim_z = tim.twinx()
        seen = set()
        for sp in plan.swing_plans:
            st = sp.step
            ts = np.linspace(st.t_start, st.t_end, 200)
            p = sp.world(ts) * _MM
            sel = plan.steps == st.index
            k = plan.p_world_swing[sel] * _MM
            mov = plan.moving_mask[sel]
            c = _COLORS[st.swing]
            label = f"{st.swing} foot" if st.swing not in seen else None
            seen.add(st.swing)
            side.plot(p[:, 0], p[:, 2], color=c, label=label)
            side.plot(k[mov, 0], k[mov, 2], "o", ms=2.5, color=c)
            side.plot(k[~mov, 0], k[~mov, 2], "s", ms=3, mfc="none", color=c)
            top.plot(p[:, 0], p[:, 1], color=c)
            top.plot(k[mov, 0], k[mov, 1], "o", ms=2, color=c)
            phase = (ts - st.t_liftoff) / (st.t_touchdown - st.t_liftoff)
            r = sp.relative(ts) * _MM
            rel.plot(phase, r[:, 0], color=c, alpha=0.7)
            rel.plot(phase, r[:, 2], color=c, ls="--", alpha=0.7)
            tim.plot(ts, p[:, 0], color="k")
            tim.plot(ts, p[:, 1], color="0.55")
            tim_z.plot(ts, p[:, 2], color=c)
            kt = plan.times[sel]
            tim_z.plot(kt[mov], k[mov, 2], "o", ms=2, color=c)
        _draw_footholds(top, plan)
        side.set(xlabel="x [mm]", ylabel="z [mm]", title="Swing ankle, side view")
        side.set_ylim(-0.05 * plan.footsteps.params.lift * _MM, 1.45 * plan.footsteps.params.lift * _MM)
        side.plot([], [], "o", ms=2.5, color="0.3", label="moving knot")
        side.plot([], [], "s", ms=3, mfc="none", color="0.3", label="stationary knot")
        side.legend(loc="upper center", ncols=4, frameon=False)
        top.set(xlabel="x [mm]", ylabel="y [mm]", title="Top view")
        top.set_aspect("equal", adjustable="datalim")
        rel.set(
            xlabel="single-support phase [-]",
            ylabel="offset in stance frame [mm]",
            title="Relative input: x (solid), z (dashed)",
        )
        tim.set(xlabel="t [s]", ylabel="x (black), y (grey) [mm]", title="Swing ankle vs time")
        tim_z.set_ylabel("z [mm]")
        tim_z.set_ylim(-0.05 * plan.footsteps.params.lift * _MM, 4.0 * plan.footsteps.params.lift * _MM)
        for ax in (side, top, rel, tim):
            ax.grid(True, lw=0.3, alpha=0.5)
        return _save(fig, path)


def plot_com_zmp(plan: GaitPlan, path: str | Path) -> Path:
    """CoM versus ZMP (chapter Fig. 8): x and y versus time and a top view with the footholds.

    Shows the ZMP reference, the cart-table ZMP of the planned CoM and the CoM (dense and at the
    knots).

    Args:
        plan: the gait plan.
        path: output file, ``.png`` or ``.pdf`` (a PDF also gets a PNG next to it).

    Returns:
        ``Path(path)``.
    """
    import matplotlib

    res = plan.preview_result
    offset_world = plan.p_world_com[:, :2] - res.sample(plan.times)  # constant or heading-rotated
    with matplotlib.rc_context(_STYLE):
        fig = _new_figure((7.0, 5.6))
        grid = fig.add_gridspec(2, 2, height_ratios=[1.0, 0.9])
        axes = [fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])]
        top = fig.add_subplot(grid[1, :])
        for a, (ax, name) in enumerate(zip(axes, ("x", "y"), strict=True)):
            ax.plot(res.t, res.zmp_ref[:, a] * _MM, color="0.5", lw=1.6, label="ZMP reference")
            ax.plot(res.t, res.zmp[:, a] * _MM, color="#2ca02c", lw=0.9, label="cart-table ZMP")
            ax.plot(res.t, res.pos[:, a] * _MM, color="k", label="CoM (preview)")
            ax.plot(
                plan.times,
                plan.p_world_com[:, a] * _MM,
                ".",
                ms=1.8,
                color="#ff7f0e",
                label="CoM at knots",
            )
            ax.set(xlabel="t [s]", ylabel=f"{name} [mm]", title=f"CoM and ZMP, {name}")
            ax.grid(True, lw=0.3, alpha=0.5)
        axes[0].legend(loc="best")
        _draw_footholds(top, plan)
        top.plot(res.zmp_ref[:, 0] * _MM, res.zmp_ref[:, 1] * _MM, color="0.5", lw=1.6, label="ZMP reference")
        top.plot(res.pos[:, 0] * _MM, res.pos[:, 1] * _MM, color="k", label="CoM (preview)")
        com_k = plan.p_world_com * _MM
        top.plot(com_k[:, 0], com_k[:, 1], ".", ms=1.8, color="#ff7f0e", label="CoM at knots")
        if np.any(np.abs(offset_world) > 1e-12):
            top.plot([], [], " ", label="(knots include com_offset)")
        top.set(xlabel="x [mm]", ylabel="y [mm]", title="Top view with footholds")
        top.set_aspect("equal", adjustable="datalim")
        top.grid(True, lw=0.3, alpha=0.5)
        top.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
        return _save(fig, path)
