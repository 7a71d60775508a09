"""Report documents: one block list rendered as Markdown and as self-contained HTML.

A :class:`Document` holds headings, paragraphs, bullet lists, tables and figures. ``to_markdown``
links figures by relative path; ``to_html`` embeds them as base64 PNG, so that ``report.html`` is a
single file to mail or attach. :func:`comparison_document` and :func:`bench_document` turn the JSON
of ``qpgait compare`` / ``qpgait bench`` into documents (lengths shown in mm, times in µs / ms).
"""

from __future__ import annotations

import base64
import html as _html
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from qpgait.report.environment import environment_rows

_CSS = """body{font-family:system-ui,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:13px}th,td{border:1px solid #ccc;padding:3px 7px}
th{background:#f2f2f2}td{text-align:right}td:first-child,td:nth-child(2){text-align:left}
img{max-width:100%}figure{margin:1.5em 0}figcaption{color:#555;font-size:13px}
code{background:#f4f4f4;padding:0 3px}"""


@dataclass
class Document:
    """Blocks of a report: ``("h", level, text)``, ``("p", text)``, ``("ul", items)``,
    ``("table", headers, rows)``, ``("fig", relative path, caption)``."""

    title: str
    blocks: list[tuple] = field(default_factory=list)

    def h(self, text: str, level: int = 2) -> None:
        self.blocks.append(("h", level, text))

    def p(self, text: str) -> None:
        self.blocks.append(("p", text))

    def ul(self, items: list[str]) -> None:
        if items:
            self.blocks.append(("ul", list(items)))

    def table(self, headers: list[str], rows: list[list[Any]]) -> None:
        self.blocks.append(("table", list(headers), [[_cell(c) for c in r] for r in rows]))

    def fig(self, path: str, caption: str) -> None:
        self.blocks.append(("fig", path, caption))

    def to_markdown(self) -> str:
        out = [f"# {self.title}", ""]
        for b in self.blocks:
            if b[0] == "h":
                out += ["#" * b[1] + " " + b[2], ""]
            elif b[0] == "p":
                out += [b[1], ""]
            elif b[0] == "ul":
                out += [f"- {item}" for item in b[1]] + [""]
            elif b[0] == "table":
                esc = [[c.replace("|", "\\|") for c in r] for r in [b[1], *b[2]]]
                out.append("| " + " | ".join(esc[0]) + " |")
                out.append("|" + "|".join("---" for _ in esc[0]) + "|")
                out += ["| " + " | ".join(r) + " |" for r in esc[1:]]
                out.append("")
            elif b[0] == "fig":
                out += [f"![{b[2]}]({b[1]})", "", f"*{b[2]}*", ""]
        return "\n".join(out)

    def to_html(self, base: Path) -> str:
        """Self-contained HTML; figure paths are resolved against ``base`` and embedded."""
        out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{_esc(self.title)}</title>",
               f"<style>{_CSS}</style></head><body>", f"<h1>{_inline(self.title)}</h1>"]
        for b in self.blocks:
            if b[0] == "h":
                out.append(f"<h{b[1]}>{_inline(b[2])}</h{b[1]}>")
            elif b[0] == "p":
                out.append(f"<p>{_inline(b[1])}</p>")
            elif b[0] == "ul":
                out.append("<ul>" + "".join(f"<li>{_inline(i)}</li>" for i in b[1]) + "</ul>")
            elif b[0] == "table":
                head = "".join(f"<th>{_inline(h)}</th>" for h in b[1])
                body = "".join("<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>"
                               for r in b[2])
                out.append(f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")
            elif b[0] == "fig":
                data = base64.b64encode((base / b[1]).read_bytes()).decode("ascii")
                out.append(f"<figure><img alt='{_esc(b[2])}' src='data:image/png;base64,{data}'>"
                           f"<figcaption>{_inline(b[2])}</figcaption></figure>")
        out.append("</body></html>")
        return "\n".join(out)


def _esc(text: str) -> str:
    return _html.escape(str(text), quote=True)


def _inline(text: str) -> str:
    """Escape, then the two inline marks the reports use: `code` and **bold**."""
    t = _esc(text)
    t = re.sub(r"`([^`]+)`", r"<code>\1</code>", t)
    return re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", t)


def _cell(value: Any) -> str:
    if value is None:
        return "–"
    if isinstance(value, float):
        return f"{value:.3g}"
    return str(value)


def _num(value: Any, scale: float = 1.0, fmt: str = "{:.1f}") -> str:
    return "–" if value is None else fmt.format(value * scale)


def _clean(obj: Any) -> Any:
    """JSON-safe copy: numpy scalars/arrays to Python, NaN/inf to None, paths to str."""
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if hasattr(obj, "tolist"):
        return _clean(obj.tolist())
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, Path):
        return str(obj)
    return obj


def write_json(path: Path, data: dict[str, Any]) -> Path:
    """Write ``data`` as indented, strict JSON (no NaN)."""
    from qpgait.outdir import atomic_write_text

    path.parent.mkdir(parents=True, exist_ok=True)
    return atomic_write_text(path, json.dumps(_clean(data), indent=1, allow_nan=False) + "\n")


def _environment(doc: Document, env: dict[str, Any]) -> None:
    doc.h("Environment")
    doc.table(["field", "value"], [list(r) for r in environment_rows(env)])


# ------------------------------------------------------------------------------ compare report
_FIGURES = (
    ("fig09", "Compute time per step (chapter Fig. 9): the primary pair with the 0.55 s human-step "
     "line (log scale), and every method per step (a cell each, log colour scale)."),
    ("fig10", "IK updates per step (chapter Fig. 10): the primary pair, and every method per step."),
    ("fig11_12", "Solved left-ankle trajectory with and without F-Jacobian (chapter Figs. 11–12): "
                 "the ankle after every update (dots) and the accepted knots (rings)."),
    ("fig13_14", "Position error after each update, conventional vs F-Jacobian (chapter Figs. 13–14)."),
    ("fig15", "Acceptable error vs total updates (chapter Fig. 15)."),
    ("time_per_update", "Time per full update by solver: median and 95th percentile."),
)


def comparison_document(data: dict[str, Any]) -> Document:
    """The ``report.md`` / ``report.html`` of a comparison (``comparison.json`` content)."""
    doc = Document(f"qpgait compare: {data['scenario']} ({data['robot']}, {data['dof']} DOF)")
    tol_mm = data["tolerance_m"] * 1e3
    doc.p(f"{data['knots']} knots ({data['moving_knots']} moving) in {data['steps']} steps; acceptable "
          f"error {tol_mm:g} mm ({100 * data['tolerance_m'] / data['leg_length_m']:.4f} % of the "
          f"{data['leg_length_m'] * 1e3:.0f} mm leg). Every method walks the same plan in one process, "
          f"with a fresh solver after a warm-up on the first {data['warmup_knots']} knots.")
    _environment(doc, data["environment"])
    doc.h("Results")
    rows = data["rows"]
    doc.table(
        ["solver", "Jacobian", "status", "updates", "per moving knot", "total IK [ms]",
         "update median [µs]", "p95 [µs]", "update call [µs]", "update vs placo", "total vs placo",
         "failed knots", "limit violations", "max violation [rad]", "stance drift [mm]"],
        [[r["solver"], r["jacobian"], r["status"], r["iterations_total"],
          _num(r["iterations_per_moving_knot"], 1, "{:.2f}"), _num(r["compute_time_s"], 1e3),
          _num(r["time_per_update_s"], 1e6), _num(r["time_per_update_p95_s"], 1e6),
          _num(r["update_call_s"], 1e6), _num(r["time_per_update_vs_placo"], 1, "{:.2f}×"),
          _num(r["compute_time_vs_placo"], 1, "{:.2f}×"),
          None if r["failed_knots"] is None else len(r["failed_knots"]), r["joint_limit_violations"],
          _num(r["max_limit_violation_rad"], 1, "{:.1e}"), _num(r["stance_drift_max_m"], 1e3, "{:.4f}")]
         for r in rows])
    doc.ul([f"`{r['solver']} / {r['jacobian']}`: {r['status']} — {r['message']}"
            + (f"; {r['failed_update_time_s'] * 1e3:.1f} ms spent in updates that raised (not in total IK)"
               if r.get("failed_update_time_s") else "")
            for r in rows if r["message"]])
    doc.p("**update** = the solver's `update` call plus the error measurement after it (the solvers "
          "refresh their kinematics in one or the other); **update call** = the `update` call alone; "
          "**total IK** = every measurement, build and solve of the walk.")
    tasks = list(dict.fromkeys(t for r in rows if r["max_error_m"] for t in r["max_error_m"]))
    doc.h("Largest error per task after each knot [mm; rad for orientations]", 3)
    doc.table(["solver", "Jacobian", *tasks],
              [[r["solver"], r["jacobian"], *[_num((r["max_error_m"] or {}).get(t), 1e3 if "rot" not in t
                and t != "base_orientation" else 1, "{:.4g}") for t in tasks]] for r in rows])
    _chapter_section(doc, data)
    _sweep_section(doc, data.get("sweep"))
    doc.h("Figures")
    for key, caption in _FIGURES:
        if key in data.get("figures", {}):
            doc.fig(data["figures"][key], caption)
    return doc


def _chapter_section(doc: Document, data: dict[str, Any]) -> None:
    ch, pairs = data["chapter"], data["fjacobian_vs_conventional"]
    doc.h("The chapter's figures beside this run's")
    primary = next((p for p in pairs if p["solver"] == data.get("primary_solver")), None)
    if primary is None:
        doc.p("No solver ran with both Jacobians: nothing to set beside the chapter.")
        return
    f, c = primary, ch
    steps = max(data["steps"], 1)
    doc.table(
        ["quantity", f"chapter ({ch['machine']})", f"this run ({f['solver']})"],
        [["knots", ch["knots"], data["knots"]],
         ["updates, F-Jacobian", c["fjacobian"]["iterations_total"], f["iterations_fjacobian"]],
         ["updates, conventional", c["conventional"]["iterations_total"], f["iterations_conventional"]],
         ["fewer updates with F-Jacobian", f"{100 * c['iteration_reduction']:.1f} %",
          _num(f["iteration_reduction"], 100, "{:.1f} %")],
         ["updates per knot, F-Jacobian / conventional",
          f"{c['fjacobian']['iterations_per_knot']:.2f} / {c['conventional']['iterations_per_knot']:.2f}",
          f"{f['iterations_per_knot_fjacobian']:.2f} / {f['iterations_per_knot_conventional']:.2f}"],
         ["IK time, F-Jacobian", f"{c['fjacobian']['compute_time_s']:.2f} s",
          _num(f["compute_time_fjacobian_s"], 1e3, "{:.1f} ms")],
         ["IK time, conventional", f"{c['conventional']['compute_time_s']:.2f} s",
          _num(f["compute_time_conventional_s"], 1e3, "{:.1f} ms")],
         ["time saved with F-Jacobian", f"{100 * c['time_reduction']:.1f} %",
          _num(f["time_reduction"], 100, "{:.1f} %")],
         ["IK time per step, F-Jacobian", f"{c['fjacobian']['time_per_step_s']:.3f} s",
          _num(f["compute_time_fjacobian_s"] / steps, 1e3, "{:.2f} ms")],
         ["cost of one update, F-Jacobian / conventional", f"{3.07 / 232 / (4.62 / 677):.2f}×",
          _num(f["update_cost_ratio"], 1, "{:.2f}×")],
         ["max error after an update, conventional / F-Jacobian", f"≈ {ch['max_error_ratio']:.0f}×",
          _num(f["max_error_ratio"], 1, "{:.1f}×")]])
    doc.h("F-Jacobian vs conventional, per solver", 3)
    doc.table(["solver", "updates F", "updates conv.", "fewer updates", "time F [ms]", "time conv. [ms]",
               "time saved", "failed knots"],
              [[p["solver"], p["iterations_fjacobian"], p["iterations_conventional"],
                _num(p["iteration_reduction"], 100, "{:.1f} %"), _num(p["compute_time_fjacobian_s"], 1e3),
                _num(p["compute_time_conventional_s"], 1e3), _num(p["time_reduction"], 100, "{:.1f} %"),
                p["failed_knots"]] for p in pairs])


def _sweep_section(doc: Document, sweep: dict[str, Any] | None) -> None:
    if not sweep:
        return
    doc.h("Acceptable-error sweep (Fig. 15): total updates")
    tols = [f"{t * 1e3:g} mm" for t in sweep["tolerances_m"]]
    doc.table(["solver", "Jacobian", "status", *tols],
              [[m["solver"], m["jacobian"], m["status"],
                *["–" if v is None else (f"{v} ({fk} failed)" if fk else str(v))
                  for v, fk in zip(m["iterations_total"], m["failed_knots"])]]
               for m in sweep["methods"]])
    doc.p(f"{sweep['knots']} knots; a method at one update per knot needs {sweep['knots']} updates.")


# -------------------------------------------------------------------------------- bench report
def bench_document(data: dict[str, Any]) -> Document:
    """The ``bench.md`` of ``qpgait bench`` (``bench.json`` content)."""
    doc = Document("qpgait bench: time per IK update and to tolerance, qpgait vs placo vs pink")
    s = data["settings"]
    doc.p(f"{s['repeat']} runs per solver (rounds interleaved), medians kept; warm-up on the first "
          f"{s['warmup_knots']} knots; Jacobian of qpgait's solvers: {s['jacobian']}.")
    _environment(doc, data["environment"])
    for rob in data["robots"]:
        doc.h(f"{rob['robot']} ({rob['scenario']}, {rob['dof']} DOF, {rob['knots']} knots, "
              f"{rob['tolerance_m'] * 1e3:g} mm)", 3)
        doc.table(*bench_table(rob))
    if data["targets"]:
        doc.h("Speed targets on Talos")
        doc.table(["solver", "target", "limit", "measured", "met"],
                  [[t["solver"], t["target"], f"{'≤' if t['sense'] == 'le' else '≥'} {t['limit']:g}",
                    _num(t["value"], 1, "{:.2f}"), {True: "yes", False: "no", None: "–"}[t["met"]]]
                   for t in data["targets"]])
    return doc


def _spread(row: dict[str, Any]) -> str:
    """``0.85–1.01 / 0.70–0.90``: the per-round ratios' range, update and total, or –."""
    parts = []
    for key in ("time_per_update_vs_placo_rounds", "compute_time_vs_placo_rounds"):
        r = row.get(key)
        parts.append("–" if not r else f"{r['min']:.2f}–{r['max']:.2f}")
    return " / ".join(parts)


def bench_table(robot: dict[str, Any]) -> tuple[list[str], list[list[str]]]:
    """Headers and cells of one robot's bench table."""
    headers = ["solver", "Jacobian", "status", "updates", "failed knots", "update median [µs]",
               "p95 [µs]", "update call [µs]", "total IK [ms]", "update vs placo", "total vs placo",
               "vs placo, rounds min–max (update / total)", "speed-up vs pink+daqp"]
    rows = [[r["solver"], r["jacobian"], r["status"], _cell(r["iterations_total"]), _cell(r["failed_knots"]),
             _num(r["time_per_update_s"], 1e6), _num(r["time_per_update_p95_s"], 1e6),
             _num(r["update_call_s"], 1e6), _num(r["compute_time_s"], 1e3),
             _num(r["time_per_update_vs_placo"], 1, "{:.2f}×"),
             _num(r["compute_time_vs_placo"], 1, "{:.2f}×"), _spread(r),
             _num(r["speedup_vs_pink_daqp"], 1, "{:.1f}×")] for r in robot["rows"]]
    return headers, [[_cell(c) for c in r] for r in rows]
