"""``qpgait sweep SWEEP.yaml``: run a parameter sweep on Ray, write its table and its report.

Exit status: 0 every point has a row and some point is feasible; 1 every point has a row but none
is feasible (the report says why); 2 bad input (handled by :func:`qpgait.cli.main`: one line on
stderr), including a missing Ray or pyarrow and an output directory holding another sweep; 130 /
143 stopped by SIGINT / SIGTERM (every finished point is written; ``--resume`` runs the rest).
"""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path
from typing import TextIO

from qpgait import interrupts
from qpgait.display import display_path
from qpgait.errors import InputError

EXIT_OK, EXIT_NONE_FEASIBLE = 0, 1


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``sweep`` on the ``qpgait`` sub-command parser."""
    p = sub.add_parser(
        "sweep",
        help="run a parameter sweep of a scenario on Ray (local or a cluster): table, report, best point",
        description="Run every point of SWEEP (a base scenario and axes to vary) as a Ray task: plan, solve, "
        "judge the balance and optionally replay in MuJoCo. Writes results.csv (a row per finished point, "
        "at once) and results.parquet, then a report (heatmaps, parallel coordinates, the Pareto front) and "
        "best.yaml, the best feasible point as a scenario for 'qpgait run'. Exit status: 0 done, 1 done but "
        "no point feasible, 2 bad input, 130/143 interrupted (--resume runs the missing points). Needs "
        'pip install "qpgait[sweep]".',
    )
    p.add_argument("sweep", metavar="SWEEP", help="sweep YAML file (e.g. examples/sweeps/paper24_quick.yaml)")
    p.add_argument(
        "--address",
        metavar="ADDR",
        help="join this Ray cluster (auto, HOST:6379, ray://HOST:10001) instead of a local Ray",
    )
    p.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="CPUs of the local Ray (default: the usable CPUs); with --address, at most N points at a time",
    )
    p.add_argument("--out", metavar="DIR", help="output directory (default sweeps/<name>/)")
    p.add_argument(
        "--resume", action="store_true", help="keep the rows in DIR and run only the missing points"
    )
    p.add_argument(
        "--retry-failed",
        action="store_true",
        help="with --resume, also run again the points whose row is an error, timeout or dead worker",
    )
    p.add_argument("--overwrite", action="store_true", help="replace a previous sweep's results in DIR")
    p.add_argument(
        "--sequential",
        action="store_true",
        help="run the points one by one in this process, without Ray (no timeout)",
    )
    p.add_argument("--report-only", action="store_true", help="only (re)write the report from DIR's table")
    p.add_argument("--no-figures", action="store_true", help="do not draw the report's PNG figures")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(func=cmd_sweep)


def _duration(s: float | None) -> str:
    if s is None:
        return "?"
    s = max(0.0, float(s))
    if s < 60:
        return f"{s:.0f} s"
    if s < 3600:
        return f"{int(s // 60)} min {int(s % 60):02d} s"
    return f"{int(s // 3600)} h {int(s % 3600 // 60):02d} min"


class _ProgressLine:
    """Progress on stderr: an in-place line on a terminal, else a line per finished point."""

    def __init__(self, stream: TextIO):
        self.stream = stream
        self.tty = bool(getattr(stream, "isatty", lambda: False)())
        self.last = None

    def __call__(self, p) -> None:
        self.last = p
        head = f"sweep: {p.done}/{p.total} points done"
        if p.failed:
            head += f", {p.failed} failed"
        if p.row is None:
            text = head + (f" ({p.resumed} kept from before)" if p.resumed else "")
        else:
            r = p.row
            what = r["status"] if r["status"] != "ok" else ("feasible" if r.get("feasible") else "infeasible")
            text = (
                f"{head} | point {r['index']} {what} in {float(r.get('elapsed_s') or 0):.1f} s | "
                f"{p.rate:.3g} points/s, ETA {_duration(p.eta_s)}"
            )
        if self.tty:
            self.stream.write("\r" + text.ljust(96)[:160])
            if p.done >= p.total:
                self.stream.write("\n")
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def close(self) -> None:
        if self.tty and self.last is not None and self.last.done < self.last.total:
            self.stream.write("\n")
            self.stream.flush()


def _out_dir(args: argparse.Namespace, spec) -> Path:
    if args.out:
        return Path(args.out)
    from qpgait.outdir import safe_component

    return Path("sweeps") / safe_component(spec.name, fallback="sweep")


def _verdict(spec, outcome, report: dict, out: Path) -> str:
    counts = outcome.counts
    statuses = ", ".join(f"{v} {k}" for k, v in sorted(counts.items()) if k != "feasible")
    start = f" + {outcome.startup_s:.1f} s to start Ray" if outcome.startup_s >= 0.05 else ""
    slots = f"{outcome.slots} slot{'s' if outcome.slots != 1 else ''}"
    run = (
        f"{outcome.ran} run in {outcome.wall_s - outcome.startup_s:.1f} s{start} "
        f"({outcome.rate:.3g} points/s, {outcome.mode}, {slots})"
        if outcome.ran
        else "none run"
    )
    kept = f", {outcome.resumed} kept" if outcome.resumed else ""
    best = report["best"]
    if best is None:
        tail = "no feasible point"
    else:
        values = ", ".join(f"{a}={best.get(a)}" for a in spec.axes)
        v = best.get(spec.objective.metric)
        tail = (
            f"best: point {best['index']} ({values}): {spec.objective.metric} = {v:.4g}"
            if isinstance(v, float)
            else f"best: point {best['index']} ({values})"
        )
    return (
        f"sweep {spec.name}: {len(spec.points)} points ({statuses}), {counts['feasible']} feasible; "
        f"{run}{kept}; {tail}; results in {display_path(out)}"
    )


def cmd_sweep(args: argparse.Namespace) -> int:
    """The ``sweep`` command (see the module docstring for the exit statuses)."""
    from qpgait.sweep.report import write_report
    from qpgait.sweep.runner import SWEEP_JSON, _read_json, run_sweep
    from qpgait.sweep.spec import load_sweep

    if args.workers is not None and args.workers < 1:
        raise InputError(f"got {args.workers}; must be >= 1", field="--workers")
    if args.retry_failed and not args.resume:
        raise InputError("--retry-failed goes with --resume", field="--retry-failed")
    if args.resume and args.overwrite:
        raise InputError("--resume keeps the rows, --overwrite replaces them: give one", field="--overwrite")
    if args.sequential and args.address:
        raise InputError("--sequential runs in this process; it takes no --address", field="--address")
    guard = interrupts.current or interrupts.SignalGuard()
    spec = load_sweep(args.sweep)
    out = _out_dir(args, spec)
    figures = not args.no_figures
    if args.report_only:
        return _report_only(spec, out, figures)
    progress = None if args.quiet else _ProgressLine(sys.stderr)
    try:
        outcome = run_sweep(
            spec,
            out,
            address=args.address,
            workers=args.workers,
            resume=args.resume,
            retry_failed=args.retry_failed,
            overwrite=args.overwrite,
            sequential=args.sequential,
            progress=progress,
            verbose=bool(getattr(args, "verbose", 0)),
            hold=guard.hold,
        )
    except KeyboardInterrupt as exc:
        guard.hold()
        if progress is not None:
            progress.close()
        signum = getattr(exc, "signum", None) or guard.received or signal.SIGINT
        done = progress.last.done if progress is not None and progress.last is not None else None
        what = (
            f"{done} of {len(spec.points)} points done" if done is not None else "every finished point kept"
        )
        print(
            f"qpgait: {interrupts.STOPPED.get(signum, 'interrupted')} ({interrupts.signal_name(signum)}): "
            f"{what}, written to {out}; 'qpgait sweep {args.sweep} --out {out} --resume' runs the rest",
            file=sys.stderr,
        )
        return interrupts.EXIT_STATUS.get(signum, 130)
    if progress is not None:
        progress.close()
    sessions = (_read_json(outcome.out_dir / SWEEP_JSON) or {}).get("sessions", [])
    report = write_report(spec, outcome.rows, outcome.out_dir, sessions=sessions, figures=figures)
    print(_verdict(spec, outcome, report, outcome.out_dir))
    if report["best"] is not None:
        best_yaml = display_path(outcome.out_dir / "best.yaml")
        print(f"best point: {best_yaml} (qpgait run {best_yaml})")
    return EXIT_OK if report["best"] is not None else EXIT_NONE_FEASIBLE


def _report_only(spec, out: Path, figures: bool) -> int:
    from qpgait.outdir import OutputDir
    from qpgait.sweep.report import write_report
    from qpgait.sweep.results import CSV_NAME, ResultsStore, columns_for
    from qpgait.sweep.runner import SWEEP_JSON, _read_json

    if not (out / CSV_NAME).is_file():
        raise InputError(f"no {CSV_NAME} in {out}: run the sweep first", field="--report-only")
    previous = _read_json(out / SWEEP_JSON) or {}
    if previous.get("fingerprint") not in (None, spec.fingerprint):
        raise InputError(
            f"{out} holds the results of another sweep ({previous.get('name')!r})", field="--out"
        )
    from qpgait.sweep.report import REPORT_FILES

    with OutputDir(out, replaces=REPORT_FILES) as d:
        store = ResultsStore(d.path, columns_for(spec.param_types, spec.metrics), resume=True)
        from qpgait.sweep.metrics import feasible

        for r in store.rows.values():
            r["feasible"] = feasible(r, spec.constraints)
        store.close()
        rows = store.table_rows()
        report = write_report(spec, rows, d.path, sessions=previous.get("sessions", []), figures=figures)
    best = report["best"]
    print(
        f"sweep {spec.name}: report of {len(rows)} of {len(spec.points)} points in {display_path(out)}"
        + (f"; best: point {best['index']}" if best else "; no feasible point")
    )
    return EXIT_OK if best is not None else EXIT_NONE_FEASIBLE
