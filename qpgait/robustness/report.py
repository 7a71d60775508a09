"""The benchmark's report from its rows: survival per category and kind and overall, the largest
survived push per direction and phase, why the robot fell; as JSON (into ``robustness.json``),
a Markdown table (``robustness.md``) and a polar figure of the pushes (``pushes.png``)."""

from __future__ import annotations

import json
import logging
import math
from collections import Counter
from pathlib import Path
from typing import Any

from qpgait.robustness.trials import CATEGORIES, PushSearch

log = logging.getLogger(__name__)

__all__ = ["MD_NAME", "PNG_NAME", "markdown", "plot_pushes", "summarize", "write_report"]

MD_NAME = "robustness.md"
PNG_NAME = "pushes.png"
ORDER = ("nominal", *CATEGORIES)


def _rate(rows: list[dict[str, Any]]) -> dict[str, Any]:
    ok = [r for r in rows if r["status"] == "ok"]
    up = sum(bool(r.get("upright")) for r in ok)
    return {
        "trials": len(rows),
        "ran": len(ok),
        "errors": len(rows) - len(ok),
        "survived": up,
        "survival_rate": up / len(ok) if ok else None,
    }


def _reason(text: str | None) -> str:
    """A fall's reason without its numbers (``trunk tilt``, ``base height``, ...)."""
    if not text:
        return "unknown"
    return " ".join(w for w in text.split()[:2] if not any(c.isdigit() for c in w))


def summarize(
    rows: list[dict[str, Any]],
    searches: dict[tuple[int, int], PushSearch],
    spec: Any,
    mass: float | None = None,
) -> dict:
    """The report as a JSON-ready dict (see the module docstring); ``mass``: the robot's [kg], for
    the impulses (Δv × mass)."""
    sampled = [r for r in rows if r.get("category") != "push"]
    categories: dict[str, Any] = {}
    for cat in ORDER:
        of = [r for r in sampled if r.get("category") == cat]
        if not of:
            continue
        entry = _rate(of)
        entry["kinds"] = {
            k: _rate([r for r in of if r.get("kind") == k]) for k in dict.fromkeys(r["kind"] for r in of)
        }
        falls = [r for r in of if r["status"] == "ok" and not r.get("upright")]
        entry["falls"] = dict(Counter(_reason(r.get("fall_reason")) for r in falls))
        entry["fall_time_s"] = sorted(
            float(r["fall_time_s"]) for r in falls if r.get("fall_time_s") is not None
        )
        categories[cat] = entry
    overall = _rate([r for r in sampled if r.get("category") != "nominal"])
    out: dict[str, Any] = {"categories": categories, "overall": overall}
    s = spec.pushes
    if s is not None and searches:
        cells = []
        for (d, ph), search in sorted(searches.items(), key=lambda kv: (kv[0][1], kv[0][0])):
            done = search.next() is None
            cells.append({
                "direction_deg": 360.0 * d / s.directions,
                "phase": s.phases[ph],
                "dv_survived_m_s": search.survived,
                "dv_fallen_m_s": search.fallen,
                "probes": len(search.probes),
                "complete": done,
            })  # fmt: skip
        for c in cells:
            c["impulse_survived_N_s"] = c["dv_survived_m_s"] * mass if mass else None
        worst = min(cells, key=lambda c: c["dv_survived_m_s"])
        out["pushes"] = {
            "duration_s": s.duration,
            "recover_s": s.recover,
            "dv_tolerance_m_s": s.dv_tolerance,
            "dv_max_m_s": s.dv_max,
            "mass_kg": mass,
            "cells": cells,
            "complete": all(c["complete"] for c in cells),
            "smallest_survived": worst,
            "probes": sum(c["probes"] for c in cells),
        }
    timed = [r["elapsed_s"] for r in rows if r["status"] == "ok" and r.get("elapsed_s") is not None]
    cpu = [r["cpu_s"] for r in rows if r["status"] == "ok" and r.get("cpu_s") is not None]
    simulated = [r["simulated_s"] for r in rows if r["status"] == "ok" and r.get("simulated_s") is not None]
    out["timing"] = {
        "trials": len(timed),
        "trial_mean_s": sum(timed) / len(timed) if timed else None,
        "trial_max_s": max(timed) if timed else None,
        "trial_cpu_mean_s": sum(cpu) / len(cpu) if cpu else None,
        "simulated_mean_s": sum(simulated) / len(simulated) if simulated else None,
        "trials_wall_total_s": sum(timed),
    }
    return out


def _pct(entry: dict[str, Any]) -> str:
    rate = entry["survival_rate"]
    text = "—" if rate is None else f"{100 * rate:.0f} %"
    err = f", {entry['errors']} errors" if entry["errors"] else ""
    return f"{text} ({entry['survived']}/{entry['ran']}{err})"


def markdown(summary: dict[str, Any], doc: dict[str, Any]) -> str:
    """``robustness.md``: survival per category and kind, the push table."""
    bench = doc.get("benchmark", {})
    lines = [
        f"# Robustness of {doc.get('scenario') or doc.get('robot')} ({doc.get('robot')}), "
        f"controller {bench.get('controller')}",
        "",
        f"{bench.get('trials_per_kind')} trial(s) per kind, seed {bench.get('seed')}; "
        f"status {doc.get('status')}.",
        "",
        "| category | kind | survived |",
        "|---|---|---|",
    ]
    for cat, entry in summary["categories"].items():
        lines.append(f"| **{cat}** | all | {_pct(entry)} |")
        if len(entry["kinds"]) > 1:
            for kind, k in entry["kinds"].items():
                lines.append(f"| | {kind} | {_pct(k)} |")
    lines.append(f"| **overall** (not nominal) | | {_pct(summary['overall'])} |")
    pushes = summary.get("pushes")
    if pushes:
        phases = sorted({c["phase"] for c in pushes["cells"]})
        dirs = sorted({c["direction_deg"] for c in pushes["cells"]})
        at = {(c["direction_deg"], c["phase"]): c for c in pushes["cells"]}
        lines += [
            "",
            f"Largest survived push, Δv [m/s] (impulse [N s]), {pushes['duration_s']:g} s at the pelvis, "
            f"robot {pushes['mass_kg'] or float('nan'):.1f} kg; "
            "direction from the heading (0 forward, 90 left); phase of "
            "the middle stride (0 and 0.5: a step's start, 0.25 and 0.75: mid single support).",
            "",
            "| direction [deg] | " + " | ".join(f"phase {p:g}" for p in phases) + " |",
            "|---|" + "---|" * len(phases),
        ]
        for d in dirs:
            cells = []
            for p in phases:
                c = at.get((d, p))
                if c is None:
                    cells.append("")
                    continue
                imp = c["impulse_survived_N_s"]
                mark = "" if c["complete"] else " (incomplete)"
                cap = " (≥, the cap)" if c["dv_fallen_m_s"] is None and c["complete"] else ""
                if c["dv_survived_m_s"] == 0 and c["dv_fallen_m_s"] is not None:  # the smallest probe fell
                    cells.append(f"< {c['dv_fallen_m_s']:.3f}{mark}")
                else:
                    cells.append(
                        f"{c['dv_survived_m_s']:.3f} ({imp:.2f}){cap}{mark}" if imp is not None else ""
                    )
            lines.append(f"| {d:g} | " + " | ".join(cells) + " |")
    t = summary.get("timing", {})
    if t.get("trial_mean_s") is not None:
        lines += [
            "",
            f"Trials: {t['trials']}, {t['trial_mean_s']:.2f} s each on average "
            f"(max {t['trial_max_s']:.2f} s)"
            + (f", {t['trial_cpu_mean_s']:.2f} s of CPU." if t.get("trial_cpu_mean_s") is not None else "."),
        ]
    return "\n".join(lines) + "\n"


def plot_pushes(summary: dict[str, Any], path: Path, title: str = "") -> Path | None:
    """The polar figure: the largest survived Δv [m/s] against the push direction, one line per
    phase; None when the benchmark has no pushes."""
    pushes = summary.get("pushes")
    if not pushes:
        return None
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from qpgait.outdir import atomic_path

    fig = Figure(figsize=(5.5, 5.5))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="polar")
    ax.set_theta_zero_location("N")  # forward up, left to the left
    for phase in sorted({c["phase"] for c in pushes["cells"]}):
        cells = sorted((c for c in pushes["cells"] if c["phase"] == phase), key=lambda c: c["direction_deg"])
        th = [math.radians(c["direction_deg"]) for c in cells]
        r = [c["dv_survived_m_s"] for c in cells]
        ax.plot([*th, th[0]], [*r, r[0]], marker="o", label=f"phase {phase:g}")
    ax.set_title(title or "largest survived push Δv [m/s]", fontsize=10)
    ax.legend(loc="lower left", bbox_to_anchor=(-0.1, -0.12), fontsize=8, ncol=2)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    return path


def write_report(out: Any, rows: list[dict[str, Any]], searches: dict, spec: Any, doc: dict) -> dict:
    """Write ``robustness.md`` and ``pushes.png`` into the output directory ``out`` (an
    :class:`~qpgait.outdir.OutputDir`); returns ``{"summary": ...}`` for ``robustness.json``."""
    summary = summarize(rows, searches, spec, doc.get("mass_kg"))
    doc = {**doc, "summary": summary}
    out.write_text(MD_NAME, markdown(summary, doc))
    try:
        title = f"{doc.get('robot')} ({spec.controller}): largest survived push Δv [m/s]"
        plot_pushes(summary, Path(out.path) / PNG_NAME, title)
    except Exception as exc:  # a figure that cannot be drawn does not lose the table
        log.warning("pushes.png not drawn: %s", exc)
    json.dumps(summary)  # (JSON-ready: raises here, not when the caller writes it)
    return {"summary": summary}
