"""``qpgait run SCENARIO``: plan, walk, print a per-step table and a verdict, write the results.

Exit status: 0 every knot met the tolerance and the walk is balanced; 1 some knots failed,
``--strict`` stopped the walk or the walk is not balanced (results written); 2 bad input (handled by
:func:`qpgait.cli.main`), including an unusable output directory; 3 an internal failure; 130 / 143
stopped by SIGINT (Ctrl-C) / SIGTERM (what was solved is written, marked stopped).

The output directory is checked, created and locked before anything is planned (a non-empty
directory that is not a qpgait output, a result file there that is a directory, or the scenario
file being one of the files a run replaces are refused: exit 2). The new run's files are written
into a staging directory inside it and replace the previous run's files as a whole at the end
(:class:`qpgait.outdir.ResultSet`); ``summary.json`` lists the files beside it. A run stopped by a
signal writes what it solved that way, marked stopped; a failure while writing (a full disk) leaves
the previous run as it was.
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
from qpgait.interrupts import SignalGuard
from qpgait.outdir import WRITE_ERRNOS, OutputDir, default_run_dir
from qpgait.scenario.build import JACOBIANS, RunSetup, _load_stack, execute, prepare_run
from qpgait.scenario.outputs import RunWriter, run_file_names
from qpgait.scenario.schema import load_scenario
from qpgait.scenario.verdict import verdict
from qpgait.walk import KnotRecord, WalkResult

EXIT_OK, EXIT_FAILED, EXIT_INTERRUPTED = 0, 1, 130


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``run`` on the ``qpgait`` sub-command parser."""
    p = sub.add_parser(
        "run",
        help="run a scenario: plan the gait, solve its IK, write results and figures",
        description="Plan the scenario's gait, solve every knot's IK, print a per-step table and "
        "a verdict, and write summary.json, knots.csv, joints.csv, plan.json and figures. "
        "Exit status: 0 every knot met the tolerance and the walk is balanced; 1 some knots failed, "
        "--strict stopped the walk, or the walk is not balanced (results written); 2 bad input; 3 an "
        "internal failure (qpgait's, not the input's); 130 interrupted (Ctrl-C), 143 terminated "
        "(SIGTERM): what was solved is written.",
    )
    p.add_argument("scenario", help="scenario YAML file (e.g. scenarios/paper24.yaml)")
    p.add_argument("--solver", help="IK solver overriding the scenario's (qp, qp:<backend>, rdls, ...)")
    p.add_argument("--jacobian", help=f"Jacobian kind overriding the task stack's ({', '.join(JACOBIANS)})")
    p.add_argument("--tolerance-mm", type=float, metavar="X",
                   help="acceptable position error [mm] (1e-6 to 1000)")
    p.add_argument(
        "--out", metavar="DIR", help="output directory (default runs/<scenario>-<solver>-<jacobian>/)"
    )
    p.add_argument("--strict", action="store_true", help="stop at the first failed knot")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.add_argument("--no-figures", action="store_true", help="do not draw the PNG figures")
    p.add_argument("--html", action="store_true", help="also write the 3-D viewer page (qpgait.viewer)")
    p.add_argument("--max-steps", type=int, metavar="N", help="walk only the first N steps (a shortened run)")
    p.add_argument(
        "--chapter",
        action="store_true",
        help="the chapter's mode: its plan (linear swing timing, no standing knots, CoM offset on the "
        "knots), its update count, no second preview stage, no velocity bounds (balance still reported)",
    )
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


def _out_dir(args: argparse.Namespace, scenario) -> tuple[Path, str]:
    """The output directory and where it came from (for messages), known before any planning."""
    if args.out:
        return Path(args.out), "--out"
    if scenario.output.dir:
        return Path(scenario.output.dir), f"{scenario.label}: output.dir"
    if args.jacobian is not None and args.jacobian not in JACOBIANS:
        raise InputError(f"got {args.jacobian!r}; allowed: {', '.join(JACOBIANS)}", field="--jacobian")
    jacobian = args.jacobian or _load_stack(scenario, None)[0].jacobian
    return default_run_dir(scenario.name, args.solver or scenario.solver.name, jacobian), "output directory"


class _Tracker:
    """Progress callback that also keeps the knot records of the walk, so that a signal arriving
    after the knot loop (where the loop's own Ctrl-C handling no longer applies) cannot lose
    them."""

    def __init__(self, inner: _Progress | None):
        self.inner = inner
        self.records: list[KnotRecord] = []

    def __call__(self, rec: KnotRecord, n: int) -> None:
        self.records.append(rec)
        if self.inner is not None:
            self.inner(rec, n)

    def result(self, setup: RunSetup) -> WalkResult:
        """A partial :class:`WalkResult` of the records seen (the walk's own was lost)."""
        plan = setup.plan
        return WalkResult(
            robot=setup.robot.name,
            dof=setup.robot.nq,
            solver=setup.solver_name,
            jacobian=setup.jacobian,
            tolerance_m=setup.settings.tolerance_m,
            knots=list(self.records),
            n_planned=len(plan),
            steps=int(max((k.step for k in plan), default=-1)) + 1,
            stopped="interrupted",
            q0=setup.robot.q_home.copy(),
            plan_time_s=setup.plan_time_s,
            leg_length=setup.robot.leg_length,
            max_updates_per_knot=setup.settings.max_updates_per_knot,
        )


def cmd_run(args: argparse.Namespace) -> int:
    """The ``run`` command (see the module docstring for the exit statuses)."""
    guard = interrupts.current or SignalGuard()
    scenario = load_scenario(args.scenario)
    if args.strict:
        scenario = scenario.model_copy(update={"strict": True})  # keeps its source file
    path, label = _out_dir(args, scenario)
    # checked here (and the scenario file not one of the files it replaces), created and locked
    # before any work
    out = OutputDir(path, label=label, replaces=run_file_names(), inputs={"SCENARIO": args.scenario})
    try:
        out.open()
        return _run_into(out, scenario, args, guard)
    finally:
        # Still holding signals (from the end of the walk on): a late one changes nothing now.
        out.close(keep=out.has_files())


def _run_into(out: OutputDir, scenario, args: argparse.Namespace, guard: SignalGuard) -> int:
    tracker: _Tracker | None = None
    setup = result = progress = None
    try:
        setup = prepare_run(
            scenario,
            solver=args.solver,
            jacobian=args.jacobian,
            tolerance_mm=args.tolerance_mm,
            max_steps=args.max_steps,
            chapter=getattr(args, "chapter", False),
        )
        progress = None if args.quiet else _Progress(setup, sys.stderr)
        tracker = _Tracker(progress)
        result = execute(setup, progress=tracker)
        guard.hold()  # from here on signals are recorded: the files are written, marked stopped
    except BaseException as exc:
        # a signal: the Interrupted, or what C code it was raised in made of it (numpy's comparison
        # raised a TypeError, an extension's initialisation an ImportError); anything else goes on
        if not isinstance(exc, KeyboardInterrupt) and not (isinstance(exc, Exception) and guard.received):
            raise
        guard.hold()
        if result is None and tracker is not None and tracker.records:
            result = tracker.result(setup)  # the signal came after the knot loop
        if result is None:
            signum = getattr(exc, "signum", None) or guard.received or signal.SIGINT
            print(
                f"qpgait: {interrupts.STOPPED.get(signum, 'interrupted')} ({interrupts.signal_name(signum)})"
                f" before the walk started; nothing written to {out.path}",
                file=sys.stderr,
            )
            return interrupts.EXIT_STATUS.get(signum, EXIT_INTERRUPTED)
        result.stopped = "interrupted"
    if progress is not None and result.stopped:
        progress.close()
    writer = RunWriter(setup, result, out)

    def signalled() -> bool:
        if guard.received is None and result.stopped == "interrupted":
            guard.received = signal.SIGINT  # a KeyboardInterrupt without the CLI's handler
        if guard.received is None:
            return False
        result.stopped = guard.stopped
        writer.signal = interrupts.signal_name(guard.received)
        return True

    signalled()
    with out.replacing():  # the new run replaces the previous one as a whole, at the end
        _write_run(writer, scenario, args, guard, result, signalled)
    # The exit status follows what summary.json says: a signal after its last write comes after
    # the end of the run (everything is written) and changes nothing.
    stopped_by = signal.Signals[writer.written_signal] if writer.written_signal else None
    print(step_table(result))
    print(verdict(setup, result, out.path))
    if stopped_by is not None:
        print(
            f"qpgait: {interrupts.STOPPED.get(stopped_by, 'interrupted')} ({stopped_by.name}): "
            f"{len(result.knots)} of {result.n_planned} knots solved, "
            f"written to {display_path(out.path)} (summary.json: \"stopped\": \"{result.stopped}\")",
            file=sys.stderr,
        )
        return interrupts.EXIT_STATUS.get(stopped_by, EXIT_INTERRUPTED)
    return EXIT_OK if result.ok else EXIT_FAILED


def _write_run(writer: RunWriter, scenario, args: argparse.Namespace, guard: SignalGuard, result,
               signalled) -> None:
    """Write the run's files into the open result set of ``writer.out`` (signals held)."""
    out = writer.out
    writer.write_data()
    figures = scenario.output.figures and not args.no_figures
    if not figures:
        writer.figures = "not drawn (figures off)"
    elif signalled():
        writer.figures = f"not drawn ({result.stopped})"
    else:
        guard.resume()  # drawing takes a while: a signal now stops it (the figures done stay)
        failure = None
        try:
            writer.write_figures()
        except KeyboardInterrupt:
            result.stopped = result.stopped or "interrupted"
        except Exception as exc:  # noqa: BLE001 - a figure that cannot be drawn never costs the data
            if isinstance(exc, OSError) and exc.errno in WRITE_ERRNOS:
                raise  # (a full disk: the whole set is abandoned, the previous run kept)
            failure = f"{type(exc).__name__}: {exc}"
        finally:
            guard.hold()
        if signalled():  # (an interrupted matplotlib may also fail with its own error)
            writer.figures = f"partial ({result.stopped})"
        elif failure is not None:
            writer.figures = f"partial (failed: {failure})"
            print(f"qpgait: warning: figures not all drawn: {failure}", file=sys.stderr)
    signalled()
    writer.write_summary()
    if args.html and writer.signal is None:
        guard.resume()
        try:
            html = _write_html(out.work, out.path)
        except KeyboardInterrupt:
            result.stopped, html = result.stopped or "interrupted", None
        finally:
            guard.hold()
        if html is not None:
            writer.add_file(html)
        signalled()
        writer.write_summary()


def _write_html(run_dir: Path, final_dir: Path) -> Path | None:
    """The viewer page of the run (``walk.html``), or None when it cannot be made."""
    try:
        from qpgait import viewer
    except ImportError:
        print(
            "qpgait: --html: the 3-D viewer (qpgait.viewer) is not available in this install; "
            f"the results are in {final_dir}",
            file=sys.stderr,
        )
        return None
    try:
        path = viewer.write_html(run_dir, title_name=final_dir.name)
    except InputError as exc:  # e.g. meshcat missing: the run's results stand
        print(f"qpgait: --html: {exc}", file=sys.stderr)
        return None
    print(f"viewer: {display_path(final_dir / path.name)}")
    return path
