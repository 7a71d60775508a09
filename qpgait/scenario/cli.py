"""``qpgait run SCENARIO``: plan, walk, print a per-step table and a verdict, write the results.

Exit status: 0 every knot met the tolerance; 1 some knots failed (results written); 2 bad input
(handled by :func:`qpgait.cli.main`); 130 interrupted by Ctrl-C (what was computed is written).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TextIO

from qpgait.errors import InputError
from qpgait.scenario.build import JACOBIANS, RunSetup, execute, prepare_run
from qpgait.scenario.outputs import distance_walked, write_outputs
from qpgait.scenario.schema import load_scenario
from qpgait.walk import KnotRecord, WalkResult

EXIT_OK, EXIT_FAILED, EXIT_INTERRUPTED = 0, 1, 130


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``run`` on the ``qpgait`` sub-command parser."""
    p = sub.add_parser(
        "run",
        help="run a scenario: plan the gait, solve its IK, write results and figures",
        description="Plan the scenario's gait, solve every knot's IK, print a per-step table and "
        "a verdict, and write summary.json, knots.csv, joints.csv, plan.json and figures. "
        "Exit status: 0 all knots met the tolerance, 1 some failed, 2 bad input, 130 interrupted.",
    )
    p.add_argument("scenario", help="scenario YAML file (e.g. scenarios/paper24.yaml)")
    p.add_argument("--solver", help="IK solver overriding the scenario's (qp, qp:<backend>, rdls, ...)")
    p.add_argument("--jacobian", help=f"Jacobian kind overriding the task stack's ({', '.join(JACOBIANS)})")
    p.add_argument("--tolerance-mm", type=float, metavar="X", help="acceptable position error [mm] (> 0)")
    p.add_argument(
        "--out", metavar="DIR", help="output directory (default runs/<scenario>-<solver>-<jacobian>/)"
    )
    p.add_argument("--strict", action="store_true", help="stop at the first failed knot")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.add_argument("--no-figures", action="store_true", help="do not draw the PNG figures")
    p.add_argument("--html", action="store_true", help="also write the 3-D viewer page (qpgait.viewer)")
    p.add_argument("--max-steps", type=int, metavar="N", help="walk only the first N steps (a shortened run)")
    p.set_defaults(func=cmd_run)


class _Progress:
    """Progress on stderr: one in-place line per knot on a terminal, else one line per step."""

    def __init__(self, setup: RunSetup, stream: TextIO):
        self.stream = stream
        self.tty = bool(getattr(stream, "isatty", lambda: False)())
        self.steps = setup.plan.footsteps.params.steps
        self.per_step = setup.plan.footsteps.params.knots_per_step
        self.updates = 0
        self.step_updates = 0
        self.failed = 0
        self.step_time = 0.0
        self.pending = ""  # line of a step not finished yet (non-terminal output)

    def __call__(self, rec: KnotRecord, n: int) -> None:
        self.updates += rec.updates
        self.step_updates += rec.updates
        self.step_time += rec.compute_time_s
        self.failed += not rec.converged
        last_of_step = rec.knot_in_step == self.per_step - 1 or rec.index == n - 1
        line = (
            f"step {rec.step + 1}/{self.steps}  knot {rec.index + 1}/{n}  updates {self.updates}"
            f"  failed {self.failed}"
        )
        if self.tty:
            self.stream.write("\r" + line.ljust(72))
            if rec.index == n - 1:
                self.stream.write("\n")
            self.stream.flush()
        else:
            self.pending = f"{line}  (step: {self.step_updates} updates, {self.step_time * 1e3:.1f} ms)"
            if last_of_step:
                self.stream.write(self.pending + "\n")
                self.pending = ""
        if last_of_step:
            self.step_updates, self.step_time = 0, 0.0

    def close(self) -> None:
        """End the progress output of a walk that stopped early."""
        if self.tty:
            self.stream.write("\n")
        elif self.pending:
            self.stream.write(self.pending + "  [stopped]\n")
        self.stream.flush()


def step_table(result: WalkResult) -> str:
    """Per-step table: knots, moving knots, updates, updates per knot, IK time, failed knots."""
    rows = []
    names = ("step", "knots", "moving", "updates", "upd/knot", "IK time [ms]", "failed")
    head = " ".join(f"{n:>{w}}" for n, w in zip(names, (4, 6, 6, 8, 8, 12, 6)))
    rows.append(head)
    rows.append("-" * len(head))
    tot = [0, 0, 0, 0.0, 0]
    for s in range(result.steps):
        ks = [k for k in result.knots if k.step == s]
        if not ks:
            continue
        n, mv = len(ks), sum(not k.stationary for k in ks)
        up, t = sum(k.updates for k in ks), sum(k.compute_time_s for k in ks)
        fl = sum(not k.converged for k in ks)
        rows.append(f"{s + 1:>4} {n:>6} {mv:>6} {up:>8} {up / n:>8.2f} {t * 1e3:>12.2f} {fl:>6}")
        for i, v in enumerate((n, mv, up, t, fl)):
            tot[i] += v
    rows.append("-" * len(head))
    n = max(tot[0], 1)
    rows.append(
        f"{'all':>4} {tot[0]:>6} {tot[1]:>6} {tot[2]:>8} {tot[2] / n:>8.2f} {tot[3] * 1e3:>12.2f} {tot[4]:>6}"
    )
    return "\n".join(rows)


def verdict(setup: RunSetup, result: WalkResult, out_dir: Path) -> str:
    """One line: OK / FAILED / STOPPED / INTERRUPTED with the run's main figures."""
    s = result.summary()
    tol_mm = setup.settings.tolerance_m * 1e3
    dx, dy = distance_walked(setup.plan, result)
    reused = f", {s['iterations_reused']} reusing a Jacobian" if s["iterations_reused"] else ""
    figures = (
        f"{s['iterations_total']} updates ({s['iterations_per_moving_knot']:.2f} per moving knot{reused}), "
        f"IK {s['compute_time_s'] * 1e3:.1f} ms, walked ({dx:+.3f}, {dy:+.3f}) m"
    )
    what = f"{setup.name} ({result.robot}, {result.solver}, {result.jacobian})"
    failed = result.failed_knots
    if result.stopped == "interrupted":
        head = f"INTERRUPTED: {what}: {len(result.knots)} of {result.n_planned} knots solved"
    elif result.stopped:
        head = f"STOPPED: {what}: {result.stopped}; {len(result.knots)} of {result.n_planned} knots solved"
    elif failed:
        head = (
            f"FAILED: {what}: {len(failed)} of {result.n_planned} knots above {tol_mm:g} mm "
            f"(first: knot {failed[0]})"
        )
    else:
        head = f"OK: {what}: all {result.n_planned} knots within {tol_mm:g} mm"
    return f"{head}; {figures}; results in {out_dir}"


def cmd_run(args: argparse.Namespace) -> int:
    """The ``run`` command (see the module docstring for the exit statuses)."""
    scenario = load_scenario(args.scenario)
    if args.strict:
        scenario = scenario.model_copy(update={"strict": True})  # keeps its source file
    setup = prepare_run(
        scenario,
        solver=args.solver,
        jacobian=args.jacobian,
        tolerance_mm=args.tolerance_mm,
        max_steps=args.max_steps,
    )
    out_dir = Path(args.out or scenario.output.dir or setup.default_out_dir)
    progress = None if args.quiet else _Progress(setup, sys.stderr)
    result = execute(setup, progress=progress)
    if progress is not None and result.stopped:
        progress.close()
    figures = scenario.output.figures and not args.no_figures
    write_outputs(setup, result, out_dir, figures=figures)
    print(step_table(result))
    print(verdict(setup, result, out_dir))
    if args.html:
        _write_html(out_dir)
    if result.stopped == "interrupted":
        return EXIT_INTERRUPTED
    return EXIT_OK if result.ok else EXIT_FAILED


def _write_html(out_dir: Path) -> None:
    try:
        from qpgait import viewer
    except ImportError:
        print(
            "qpgait: --html: the 3-D viewer (qpgait.viewer) is not available in this install; "
            f"the results are in {out_dir}",
            file=sys.stderr,
        )
        return
    try:
        path = viewer.write_html(out_dir)
    except InputError as exc:  # e.g. meshcat missing: the run's results stand
        print(f"qpgait: --html: {exc}", file=sys.stderr)
        return
    print(f"viewer: {path}")
