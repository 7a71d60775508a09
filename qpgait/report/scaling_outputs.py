"""The outputs of ``qpgait bench --scaling``: the table, the fit lines, ``scaling.csv`` and
``scaling.png`` of a :func:`qpgait.report.scaling.scaling` result.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Any

import numpy as np

from qpgait.report.bench import OK

__all__ = ["fit_lines", "scaling_csv", "scaling_table", "write_scaling_figure"]


def _us(v: float | None, fmt: str = "{:.1f}") -> str:
    return "–" if v is None else fmt.format(v * 1e6)


def scaling_table(data: dict[str, Any]) -> tuple[list[str], list[list[str]]]:
    """Headers and cells of the scaling table (one row per robot)."""
    solvers = data["settings"]["solvers"]
    headers = ["robot", "DOF", "knots"]
    for s in solvers:
        headers += [f"{s} [µs/update]", f"{s} min–max"]
    if "placo" in solvers and "qp" in solvers:
        headers.append("qp / placo")
    headers.append("status")
    rows = []
    for r in data["robots"]:
        cells = [
            r["key"],
            "–" if r["dof"] is None else str(r["dof"]),
            "–" if r["knots"] is None else str(r["knots"]),
        ]
        for s in solvers:
            p = r["solvers"].get(s, {})
            cells += [
                _us(p.get("time_per_update_s")),
                "–"
                if p.get("time_per_update_min_s") is None
                else f"{_us(p['time_per_update_min_s'])}–{_us(p['time_per_update_max_s'])}",
            ]
        if "placo" in solvers and "qp" in solvers:
            a = r["solvers"].get("qp", {}).get("time_per_update_s")
            b = r["solvers"].get("placo", {}).get("time_per_update_s")
            cells.append(f"{a / b:.2f}×" if a and b else "–")
        cells.append(r["status"] if r["status"] == OK else f"{r['status']}: {r['message']}")
        rows.append(cells)
    return headers, rows


def fit_lines(data: dict[str, Any]) -> list[str]:
    """One sentence per solver: its growth exponent and whether it is at most linear."""
    out = []
    for s, f in data["fits"].items():
        if f["exponent"] is None:
            out.append(f"{s}: no fit (fewer than two DOF counts walked)")
            continue
        ci = "" if f["ci95"] is None else f" (95 % interval {f['ci95'][0]:.2f} to {f['ci95'][1]:.2f})"
        verdict = "≤ linear" if f["at_most_linear"] else "faster than linear"
        if f["at_most_linear_95"] is False and f["at_most_linear"]:
            verdict += ", but the interval reaches above 1"
        out.append(
            f"{s}: time per update ∝ DOF^{f['exponent']:.2f}{ci} over {f['points']} robots, "
            f"{f['dof_range'][0]}–{f['dof_range'][1]} DOF: {verdict}"
        )
    for fam, v in data["families"].items():
        parts = [f"{s} DOF^{f['exponent']:.2f}" for s, f in v["fits"].items() if f["exponent"] is not None]
        out.append(
            f"  within {fam} ({', '.join(map(str, v['dof']))} DOF, same robot, joints freed): "
            + ", ".join(parts)
        )
    return out


def scaling_csv(data: dict[str, Any]) -> str:
    """``scaling.csv``: one line per robot and solver (times in seconds)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(
        [
            "robot",
            "family",
            "scenario",
            "dof",
            "knots",
            "solver",
            "status",
            "runs",
            "updates",
            "failed_knots",
            "time_per_update_s",
            "time_per_update_min_s",
            "time_per_update_max_s",
        ]
    )
    for r in data["robots"]:
        for s in data["settings"]["solvers"]:
            p = r["solvers"].get(s, {})
            w.writerow(
                [
                    r["key"],
                    r["family"],
                    r["scenario"],
                    r["dof"],
                    r["knots"],
                    s,
                    p.get("status", r["status"]),
                    p.get("runs", 0),
                    p.get("updates"),
                    p.get("failed_knots"),
                    p.get("time_per_update_s"),
                    p.get("time_per_update_min_s"),
                    p.get("time_per_update_max_s"),
                ]
            )
    return buf.getvalue()


def write_scaling_figure(data: dict[str, Any], path: str | Path) -> Path:
    """``scaling.png``: µs per full update against DOF (log–log), medians with min–max bars, one
    series per solver, its fitted power law dashed."""
    import matplotlib
    import matplotlib.ticker
    from matplotlib.figure import Figure

    from qpgait.gait.figures import FIGURE_STYLE

    path = Path(path)
    colors = {"qp": "tab:blue", "placo": "tab:orange"}
    with matplotlib.rc_context(FIGURE_STYLE):
        fig = Figure(figsize=(7.0, 4.5), layout="constrained")
        ax = fig.add_subplot()
        for k, s in enumerate(data["settings"]["solvers"]):
            pts = [
                (r["dof"], r["solvers"][s], r["key"])
                for r in data["robots"]
                if r["solvers"].get(s, {}).get("time_per_update_s")
            ]
            if not pts:
                continue
            color = colors.get(s, f"C{k + 2}")
            ok = [(d, p, n) for d, p, n in pts if p["status"] == OK]
            bad = [(d, p, n) for d, p, n in pts if p["status"] != OK]
            for group, marker, label in ((ok, "o", s), (bad, "x", f"{s} (did not walk: not fitted)")):
                if not group:
                    continue
                d = np.array([g[0] for g in group], dtype=float) * (1 + 0.012 * (2 * k - 1))  # side by side
                med = np.array([g[1]["time_per_update_s"] for g in group]) * 1e6
                lo = med - np.array([g[1]["time_per_update_min_s"] for g in group]) * 1e6
                hi = np.array([g[1]["time_per_update_max_s"] for g in group]) * 1e6 - med
                ax.errorbar(d, med, yerr=[lo, hi], fmt=marker, color=color, capsize=3, label=label)
            f = data["fits"].get(s, {})
            if f.get("exponent") is not None:
                xs = np.linspace(*f["dof_range"], 50)
                ax.plot(
                    xs,
                    f["prefactor_s"] * xs ** f["exponent"] * 1e6,
                    "--",
                    color=color,
                    lw=1,
                    label=f"{s} fit: ∝ DOF^{f['exponent']:.2f}",
                )
            if s == "qp":
                for d, p, n in pts:
                    ax.annotate(
                        n,
                        (d, p["time_per_update_s"] * 1e6),
                        textcoords="offset points",
                        xytext=(4, -10),
                        fontsize=7,
                        color="0.3",
                    )
        ax.set_xscale("log")
        ax.set_yscale("log")
        dofs = [r["dof"] for r in data["robots"] if r["dof"]]
        if dofs:
            lo, hi = min(dofs), max(dofs)
            ticks = sorted({lo, hi} | {t for t in (10, 20, 30, 40, 50, 60) if lo + 3 <= t <= hi - 3})
            ax.set_xticks(ticks, [str(t) for t in ticks])
            ax.set_xticks([], minor=True)
        ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.set_xlabel("degrees of freedom")
        ax.set_ylabel("full update [µs] (update + error measurement)")
        s = data["settings"]
        ax.set_title(
            f"cost per IK update vs DOF: medians of {s['repeat']} interleaved rounds, "
            f"bars min–max ({s['max_steps']} steps per robot)",
            fontsize=9,
        )
        ax.legend(fontsize=8)
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=150)
    return path
