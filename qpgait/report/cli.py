"""``qpgait compare`` and ``qpgait bench``: the solver comparison report and the peer benchmark.

Progress goes to stderr, the result table to stdout; bad input raises
:class:`~qpgait.errors.InputError` (one line, exit status 2, printed by :func:`qpgait.cli.main`).
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import sys
from pathlib import Path
from typing import Any

from qpgait import limits
from qpgait.display import display_path
from qpgait.errors import InputError
from qpgait.outdir import OutputDir, public_path, safe_component

log = logging.getLogger(__name__)


_PREDICT_HELP = (
    "start each knot from the posture extrapolated from the last two solved knots (qpgait's solvers: "
    "the scenario's predict) instead of the chapter's last-knot posture; with the chapter's count, most "
    "knots then take one update at tolerances where the chapter takes two"
)
_BALANCED_HELP = (
    "walk the scenario's own plan (standing knots, smooth swing timing, one update per knot, velocity "
    "bounds for qpgait's solvers; no second preview stage) instead of the chapter's plan and count"
)


def add_commands(sub) -> None:
    """Register ``compare`` and ``bench`` on the ``qpgait`` sub-command parser."""
    from qpgait.report.bench import DEFAULT_BENCH_SCENARIOS
    from qpgait.report.compare import DEFAULT_SWEEP_SOLVERS, DEFAULT_TOLERANCES_M

    p = sub.add_parser(
        "compare",
        help="every IK method on the same knots: comparison.json, report.md, report.html",
        description="Walk the scenario's plan with every IK method (each after a warm-up, one process), "
        "sweep the acceptable error (the chapter's Fig. 15) and write DIR/comparison.json, "
        "DIR/report.md, a self-contained DIR/report.html and DIR/figures/.",
    )
    p.add_argument("scenario", help="scenario YAML file (e.g. scenarios/paper24.yaml)")
    p.add_argument("--solvers", metavar="LIST",
                   help="comma-separated solvers (default: qp backends, pinv, dls, rdls, wln, rwln, placo)")
    p.add_argument("--jacobians", metavar="LIST", default="fjacobian,conventional",
                   help="Jacobian kinds of qpgait's solvers (default fjacobian,conventional); "
                   "placo and pink always use their floating base")
    p.add_argument("--tolerance-mm", type=float, metavar="X",
                   help="acceptable error of the rows [mm] (default: the scenario's)")
    p.add_argument("--tolerances-mm", metavar="LIST",
                   default=",".join(f"{t * 1e3:g}" for t in DEFAULT_TOLERANCES_M),
                   help="acceptable errors of the sweep [mm] (default %(default)s)")
    p.add_argument("--sweep-solvers", metavar="LIST", default=",".join(DEFAULT_SWEEP_SOLVERS),
                   help="solvers of the sweep, crossed with --jacobians (default %(default)s; "
                   "'none' = no sweep)")
    p.add_argument("--warmup-knots", type=int, default=10, metavar="N",
                   help="knots solved and discarded before each timed walk (default 10)")
    p.add_argument("--repeat", type=int, default=3, metavar="N",
                   help="timed walks per method; a row is the walk of median total time (default 3)")
    p.add_argument("--max-steps", type=int, metavar="N", help="walk only the first N steps")
    p.add_argument("--balanced", action="store_true", help=_BALANCED_HELP)
    p.add_argument("--predict", action="store_true", help=_PREDICT_HELP)
    p.add_argument("--out", metavar="DIR", help="output directory (default runs/compare-<scenario>/)")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(func=cmd_compare)

    b = sub.add_parser(
        "bench",
        help="time per IK update and to tolerance: qpgait's QP backends vs placo vs pink",
        description="Time each solver's full update (median, p95) and its total IK time to the "
        "tolerance on each scenario, repeated and measured in one run, with ratios against placo "
        "and pink + daqp. Prints a table; writes DIR/bench.json and DIR/bench.md.",
    )
    b.add_argument("scenarios", nargs="*", default=None,
                   help=f"scenario YAML files (default: {' '.join(DEFAULT_BENCH_SCENARIOS)}, "
                   "those that exist)")
    b.add_argument("--solvers", metavar="LIST",
                   help="comma-separated solvers (default: qp:<every installed backend>, placo, pink:daqp)")
    b.add_argument("--jacobian", default="fjacobian", help="Jacobian of qpgait's solvers (default fjacobian)")
    b.add_argument("--repeat", type=int, default=3, metavar="N", help="runs per solver (default 3)")
    b.add_argument("--tolerance-mm", type=float, metavar="X",
                   help="acceptable error [mm] (default: each scenario's)")
    b.add_argument("--warmup-knots", type=int, default=10, metavar="N", help="warm-up knots (default 10)")
    b.add_argument("--max-steps", type=int, metavar="N", help="walk only the first N steps")
    b.add_argument("--balanced", action="store_true", help=_BALANCED_HELP)
    b.add_argument("--predict", action="store_true", help=_PREDICT_HELP)
    b.add_argument("--out", metavar="DIR", default="runs/bench", help="output directory (default runs/bench)")
    b.add_argument("--quiet", action="store_true", help="no progress on stderr")
    b.add_argument("--with-online", action="store_true",
                   help="also run the online bench (the walker against placo's walk pattern generator, "
                   "per tick and per replan, on scenarios/talos_walk.yaml or the first scenario given, "
                   "--repeat rounds) and put it in bench.json, bench.md and the table")
    b.add_argument("--end-to-end", action="store_true",
                   help="the whole walk in process (plan, every IK pass, the second stage, the balance "
                   "analysis, the outputs without figures) against placo's walk pattern generator and its "
                   "IK on the same walk, --repeat interleaved rounds, each phase's share; start-up "
                   "(import + prepare) in a fresh interpreter; sweep throughput on the quick sweep; "
                   "default scenarios talos_walk, paper24, g1_walk; in end_to_end.json and end_to_end.md")
    b.add_argument("--sweep", metavar="FILE", help="with --end-to-end: the sweep whose points/s are measured "
                   f"(default {_QUICK_SWEEP}; 'none' for no sweep)")
    b.add_argument("--second-stage", action="store_true",
                   help="also time the second preview stage of each scenario in its own plan (the default "
                   "mode of qpgait run): time per pass (walk + whole-body analysis + correction) and the "
                   "number of passes, --repeat runs each; in bench.json, bench.md and the table")
    s = b.add_argument_group("cost growth with DOF (--scaling)")
    s.add_argument("--scaling", action="store_true",
                   help="time a full update of qp and placo on robots of 13 to 55 DOF (built-in, example and "
                   "robots with more joints free), --max-steps steps each (default 2), --repeat rounds "
                   "interleaved; fit the growth exponent; writes DIR/scaling.json, scaling.csv, scaling.png")
    s.add_argument("--robots", metavar="LIST",
                   help="with --scaling: comma-separated robots (default: all; see qpgait.report.scaling)")
    from qpgait.online.bench_cli import add_online_arguments

    add_online_arguments(b)  # --online, --commands, --rate: qpgait.online.bench
    b.set_defaults(func=cmd_bench)


def _deferred():
    """Signals held (recorded, not raised) while a report is written, when the CLI installed them."""
    from qpgait import interrupts

    guard = interrupts.current
    return guard.deferred() if guard is not None else contextlib.nullcontext()


def _progress(args: argparse.Namespace):
    if args.quiet:
        return None
    return lambda msg: print(f"  {msg}", file=sys.stderr, flush=True)


def _mm_list(text: str, field: str) -> list[float]:
    """Comma-separated tolerances in mm → metres, each inside the scenario field's bounds."""
    out = []
    for item in (s.strip() for s in text.split(",")):
        if not item:
            continue
        try:
            v = float(item)
        except ValueError:
            raise InputError(f"got {item!r}; must be a number [mm]", field=field) from None
        if not limits.in_range("tolerance_mm", v):  # a scenario's tolerance_mm bounds
            raise InputError(f"got {item!r}; must be a number {limits.describe_range('tolerance_mm')}",
                             field=field)
        out.append(v * 1e-3)
    if not out:
        raise InputError("needs at least one value [mm]", field=field)
    return out


def _check_int(value: int | None, field: str, minimum: int) -> None:
    if value is not None and value < minimum:
        raise InputError(f"got {value}; must be an integer >= {minimum}", field=field)


def load_setup(
    path: str | Path, *, max_steps: int | None = None, chapter: bool = True, predict: bool | None = None
) -> Any:
    """The :class:`~qpgait.scenario.RunSetup` of a scenario file (shortened to ``max_steps``).

    Comparisons and benchmarks walk the chapter's plan and count by default (``chapter``): they are
    the chapter's experiment, every method on the same knots; ``--balanced`` walks the scenario's
    own plan instead. ``predict`` (``--predict``) overrides the walk's predicted initial guesses.
    """
    from dataclasses import replace

    from qpgait.scenario import load_scenario, prepare_run

    setup = prepare_run(load_scenario(path), max_steps=max_steps, chapter=chapter)
    if predict is not None:
        setup = replace(setup, settings=replace(setup.settings, predict=bool(predict)))
    return setup


def cmd_compare(args: argparse.Namespace) -> int:
    """``qpgait compare``: exit 0 once the report is written (a method's failed knots are a finding,
    shown in its row), 1 when no method could run at all."""
    from qpgait.report.compare import default_solvers, methods_for, parse_list

    _check_int(args.warmup_knots, "--warmup-knots", 0)
    _check_int(args.max_steps, "--max-steps", 1)
    _check_int(args.repeat, "--repeat", 1)
    if args.tolerance_mm is not None:
        _mm_list(str(args.tolerance_mm), "--tolerance-mm")
    tolerances = _mm_list(args.tolerances_mm, "--tolerances-mm")
    jacobians = parse_list(args.jacobians)
    methods = methods_for(parse_list(args.solvers) or default_solvers(), jacobians)
    sweep_names = [] if args.sweep_solvers.strip().lower() == "none" else parse_list(args.sweep_solvers)
    sweep = methods_for(sweep_names, jacobians) if sweep_names else []
    from qpgait.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    where = Path(args.out) if args.out else default_compare_dir(scenario.name)
    out = OutputDir(where, replaces=COMPARE_FILES, patterns=COMPARE_PATTERNS,
                    inputs={"SCENARIO": args.scenario}).open()
    try:
        return _compare_into(out, args, methods, sweep, tolerances)
    finally:
        out.close(keep=out.has_files())


#: The files of a comparison (replaced as a whole by the next one into the same directory).
COMPARE_FILES = ("comparison.json", "report.md", "report.html")
COMPARE_PATTERNS = ("figures/*.png",)
BENCH_FILES = ("bench.json", "bench.md")
SCALING_FILES = ("scaling.json", "scaling.csv", "scaling.png")


def default_compare_dir(name: str) -> Path:
    """``runs/compare-<scenario>`` (the name made safe for a path)."""
    return Path("runs") / f"compare-{safe_component(name)}"


def _compare_into(out: OutputDir, args: argparse.Namespace, methods, sweep, tolerances) -> int:
    from qpgait.report.compare import compare, write_comparison

    setup = load_setup(args.scenario, max_steps=args.max_steps, chapter=not args.balanced,
                       predict=True if args.predict else None)
    say = _progress(args)
    if say:
        say(f"compare {setup.name}: {len(methods)} methods, sweep of {len(sweep)} methods × "
            f"{len(tolerances)} tolerances, {len(setup.plan)} knots")
    comparison = compare(setup, methods,
                         tolerance_m=None if args.tolerance_mm is None else args.tolerance_mm * 1e-3,
                         sweep_methods=sweep, tolerances_m=tolerances, warmup_knots=args.warmup_knots,
                         repeat=args.repeat, progress=say)
    # the report's files are written whole, even if Ctrl-C comes now, as one set replacing the
    # previous report's
    with _deferred(), out.replacing(first="comparison.json"):
        staged = write_comparison(comparison, out.work)
    paths = {k: public_path(p) for k, p in staged.items()}  # (where they are now)
    _print_rows(comparison.data)
    print(f"wrote {display_path(paths['json'])}, {display_path(paths['markdown'])}, "
          f"{display_path(paths['html'])} "
          f"and {sum(k.startswith('figure:') for k in paths)} figures")
    return 0 if any(r["iterations_total"] is not None for r in comparison.data["rows"]) else 1


def _print_rows(data: dict[str, Any]) -> None:
    print(f"{data['scenario']}: {data['robot']}, {data['knots']} knots, "
          f"{data['tolerance_m'] * 1e3:g} mm")
    print(f"  {'solver':<14}{'Jacobian':<14}{'status':<15}{'updates':>8}{'IK [ms]':>10}"
          f"{'µs/update':>11}{'p95':>8}{'vs placo':>10}{'failed':>8}")
    for r in data["rows"]:
        if r["iterations_total"] is None:
            print(f"  {r['solver']:<14}{r['jacobian']:<14}{r['status']:<15}{r['message']}")
            continue
        ratio = "" if r["time_per_update_vs_placo"] is None else f"{r['time_per_update_vs_placo']:.2f}×"
        per = r["time_per_update_s"] or 0.0
        p95 = r["time_per_update_p95_s"] or 0.0
        print(f"  {r['solver']:<14}{r['jacobian']:<14}{r['status']:<15}{r['iterations_total']:>8}"
              f"{r['compute_time_s'] * 1e3:>10.1f}{per * 1e6:>11.1f}{p95 * 1e6:>8.0f}{ratio:>10}"
              f"{len(r['failed_knots']):>8}")


def cmd_bench(args: argparse.Namespace) -> int:
    """``qpgait bench``: exit 0 (the table is the result; targets are reported, not enforced)."""
    scaling, second = getattr(args, "scaling", False), getattr(args, "second_stage", False)
    if getattr(args, "end_to_end", False):
        return cmd_bench_end_to_end(args)
    if getattr(args, "sweep", None) is not None:
        raise InputError("--sweep: only an option of --end-to-end")
    if getattr(args, "robots", None) is not None and not scaling:
        raise InputError("--robots: only an option of --scaling")
    if getattr(args, "with_online", False) and (scaling or getattr(args, "online", False)):
        raise InputError("--with-online: not with --scaling or --online (it adds the online bench to "
                         "the IK bench)")
    if scaling or (second and getattr(args, "online", False)):
        clash = [f for f, on in (("--online", getattr(args, "online", False)), ("--second-stage", second),
                                 ("scenario files", bool(args.scenarios))) if on]
        if scaling and clash:
            raise InputError(f"{', '.join(clash)}: not with --scaling (it walks its own robots and "
                             "scenarios)")
        if not scaling:
            raise InputError("--second-stage: not an option of --online")
        return cmd_bench_scaling(args)
    if getattr(args, "online", False):
        from qpgait.online.bench_cli import cmd_bench_online

        return cmd_bench_online(args)
    from qpgait.report import html
    from qpgait.report.bench import DEFAULT_BENCH_SCENARIOS, bench, canonical_solver, default_bench_solvers
    from qpgait.report.compare import parse_list

    _check_int(args.repeat, "--repeat", 1)
    _check_int(args.warmup_knots, "--warmup-knots", 0)
    _check_int(args.max_steps, "--max-steps", 1)
    tol = None if args.tolerance_mm is None else _mm_list(str(args.tolerance_mm), "--tolerance-mm")[0]
    say = _progress(args)
    paths = list(args.scenarios or [])
    if not paths:
        paths = [p for p in DEFAULT_BENCH_SCENARIOS if Path(p).is_file()]
        missing = [p for p in DEFAULT_BENCH_SCENARIOS if p not in paths]
        if missing and say:
            say(f"skipping missing default scenarios: {', '.join(missing)}")
        if not paths:
            raise InputError(f"no scenario given and none of {', '.join(DEFAULT_BENCH_SCENARIOS)} exists "
                             "here (run from the project's top folder or name the files)")
    solvers = parse_list(args.solvers) or default_bench_solvers()
    for name in solvers:
        canonical_solver(name)  # unknown names fail before any scenario is planned
    # checked (no scenario file among the files it replaces), created and locked before any work
    inputs = {f"scenario {i + 1}": p for i, p in enumerate(paths)}
    out = OutputDir(args.out, replaces=BENCH_FILES, inputs=inputs).open()
    try:
        setups = [load_setup(p, max_steps=args.max_steps, chapter=not args.balanced,
                             predict=True if args.predict else None) for p in paths]
        data = bench(setups, solvers, jacobian=args.jacobian, repeat=args.repeat, tolerance_m=tol,
                     warmup_knots=args.warmup_knots, progress=say)
        if second:
            _add_second_stage(data, paths, args, say)
        online_md = ""
        if getattr(args, "with_online", False):
            from qpgait.online.bench import DEFAULT_SCENARIO, bench_online, online_markdown

            scenario = next((p for p in paths if Path(p).name == Path(DEFAULT_SCENARIO).name), paths[0])
            data["online"] = bench_online(scenario, None, rounds=args.repeat, progress=say)
            online_md = "\n" + online_markdown(data["online"]).replace("# qpgait bench --online", "## Online")
        with _deferred(), out.replacing(first="bench.json"):
            html.write_json(out.file("bench.json"), data)
            out.write_text("bench.md", html.bench_document(data).to_markdown() + _second_stage_markdown(data)
                           + online_md)
    finally:
        out.close(keep=out.has_files())
    out = out.path
    for rob in data["robots"]:
        headers, rows = html.bench_table(rob)
        print(f"{rob['robot']} ({rob['scenario']}, {rob['dof']} DOF, {rob['knots']} knots, "
              f"{rob['tolerance_m'] * 1e3:g} mm)")
        widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(headers)]
        print("  " + "  ".join(h.rjust(w) for h, w in zip(headers, widths)))
        for r in rows:
            print("  " + "  ".join(c.rjust(w) for c, w in zip(r, widths)))
        if rob.get("second_stage") is not None:
            print("  " + _second_stage_line(rob["second_stage"]))
    names = {"time_per_update_vs_placo": "update {v}× placo", "compute_time_vs_placo": "total {v}× placo",
             "speedup_vs_pink_daqp": "{v}× faster than pink+daqp"}
    by_solver: dict[str, list[str]] = {}
    for t in data["targets"]:
        met = {True: "met", False: "MISSED", None: "not measured"}[t["met"]]
        value = "–" if t["value"] is None else f"{t['value']:.2f}"
        sense = "≤" if t["sense"] == "le" else "≥"
        by_solver.setdefault(t["solver"], []).append(
            f"{names[t['target']].format(v=value)} ({sense} {t['limit']:g}: {met})")
    for solver, items in by_solver.items():
        print(f"targets on Talos, {solver}: " + "; ".join(items))
    if data.get("online") is not None:
        from qpgait.online.bench import online_table

        headers, rows = online_table(data["online"])
        print(f"online: {data['online']['robot']} ({data['online']['scenario']}) at "
              f"{data['online']['rate_hz']:g} Hz, median (min–max) over rounds")
        widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(headers)]
        for r in [headers, *rows]:
            print("  " + "  ".join(c.rjust(w) for c, w in zip(r, widths)))
        verdict = {True: "met", False: "MISSED", None: "not measured"}
        items = [f"{t['target']} {'–' if t['value'] is None else format(t['value'], '.3g')} "
                 f"(≤ {t['limit']:g}: {verdict[t['met']]})" for t in data["online"]["targets"]]
        print("online targets: " + "; ".join(items))
    print(f"wrote {display_path(out / 'bench.json')} and {display_path(out / 'bench.md')}")
    return 0


# ------------------------------------------------------------------ --second-stage
#: the quick sweep ``--end-to-end`` measures by default
_QUICK_SWEEP = "examples/sweeps/paper24_quick.yaml"
END_TO_END_FILES = ("end_to_end.json", "end_to_end.md")


def cmd_bench_end_to_end(args: argparse.Namespace) -> int:
    """``qpgait bench --end-to-end``: exit 0 (the table is the result; the goals are reported)."""
    flags = [f for f, on in (("--online", getattr(args, "online", False)),
                             ("--scaling", getattr(args, "scaling", False)),
                             ("--second-stage", getattr(args, "second_stage", False)),
                             ("--with-online", getattr(args, "with_online", False))) if on]  # fmt: skip
    if flags:
        raise InputError(f"{', '.join(flags)}: not with --end-to-end (it times the whole walk on its own)")
    from qpgait.report import html
    from qpgait.report.end_to_end import DEFAULT_SCENARIOS, end_to_end_bench, end_to_end_markdown

    _check_int(args.repeat, "--repeat", 1)
    say = _progress(args)
    paths = list(args.scenarios or [])
    for p in paths:
        if not Path(p).is_file():
            raise InputError(f"scenario file {p!r} does not exist")
    if not paths:
        paths = [p for p in DEFAULT_SCENARIOS if Path(p).is_file()]
        if not paths:
            raise InputError(f"no scenario given and none of {', '.join(DEFAULT_SCENARIOS)} exists here "
                             "(run from the project's top folder or name the files)")
    sweep = args.sweep if args.sweep is not None else (_QUICK_SWEEP if Path(_QUICK_SWEEP).is_file() else None)
    if sweep is not None and str(sweep).lower() == "none":
        sweep = None
    if sweep is not None and not Path(sweep).is_file():
        raise InputError(f"--sweep: {sweep!r} does not exist")
    out_arg = args.out if args.out != "runs/bench" else "runs/bench-end-to-end"
    inputs = {f"scenario {i + 1}": p for i, p in enumerate(paths)}
    out = OutputDir(out_arg, replaces=END_TO_END_FILES, inputs=inputs).open()
    try:
        data = end_to_end_bench(paths, rounds=args.repeat, sweep=sweep, progress=say)
        with _deferred(), out.replacing(first="end_to_end.json"):
            html.write_json(out.file("end_to_end.json"), data)
            out.write_text("end_to_end.md", end_to_end_markdown(data))
    finally:
        out.close(keep=out.has_files())
    print(end_to_end_markdown(data), end="")
    print(f"results in {out.path}")
    return 0


def _add_second_stage(data: dict[str, Any], paths: list[str], args: argparse.Namespace, say) -> None:
    """Time the second preview stage of each benched scenario (its own plan) into ``data``."""
    from qpgait.report.second_stage_bench import second_stage_bench

    setups = [load_setup(p, max_steps=args.max_steps, chapter=False) for p in paths]
    entries = second_stage_bench(setups, repeat=args.repeat, progress=say)
    for rob, entry in zip(data["robots"], entries):
        rob["second_stage"] = entry
    for settings in (data["settings"], data["environment"]["settings"]):
        settings["second_stage"] = ("each scenario's own plan (qpgait run's default mode), "
                                    f"{args.repeat} runs, rounds interleaved")


def _ms(v: float | None) -> str:
    return "–" if v is None else f"{v * 1e3:.0f}"


def _second_stage_line(e: dict[str, Any]) -> str:
    if e["status"] == "off":
        return f"second preview stage: off ({e['message']})"
    spread = e["pass_time_rounds_s"]
    return (f"second preview stage ({e['scenario']}'s own plan, {e['knots']} knots): {e['passes']} passes "
            f"({e['corrections']} correction{'' if e['corrections'] == 1 else 's'}, "
            f"pass {e['kept_pass']} kept), "
            f"per pass {_ms(e['pass_time_s'])} ms (runs {_ms(spread['min'])}–{_ms(spread['max'])}; medians: "
            f"walk {_ms(e['solve_time_s'])}, analysis {_ms(e['analysis_time_s'])}, correction "
            f"{_ms(e['correction_time_s'])} ms), all passes "
            f"{_ms(e['second_stage_total_s'])} ms, whole run {e['run_total_s']:.2f} s"
            + ("" if e["status"] == "ok" else f"; {e['status']}: {e['message']}"))


def _second_stage_markdown(data: dict[str, Any]) -> str:
    """The second preview stage section appended to ``bench.md`` ("" when not measured)."""
    entries = [r["second_stage"] for r in data["robots"] if r.get("second_stage") is not None]
    if not entries:
        return ""
    lines = ["", "## Second preview stage (each scenario's own plan)", "",
             "Medians over every pass of every run; a pass = the IK walk + the whole-body analysis + the "
             "correction's preview; the whole run includes the final analysis of the kept pass.", "",
             "| scenario | knots | passes (kept) | per pass [ms] | walk [ms] | analysis [ms] "
             "| correction [ms] | per pass, runs min–max [ms] | all passes [ms] | whole run [s] | status |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for e in entries:
        if e["status"] == "off":
            lines.append(f"| {e['scenario']} | {e['knots']} | off | | | | | | | | {e['message']} |")
            continue
        sp = e["pass_time_rounds_s"]
        lines.append(f"| {e['scenario']} | {e['knots']} | {e['passes']} ({e['kept_pass']}) "
                     f"| {_ms(e['pass_time_s'])} | {_ms(e['solve_time_s'])} | {_ms(e['analysis_time_s'])} "
                     f"| {_ms(e['correction_time_s'])} "
                     f"| {_ms(sp['min'])}–{_ms(sp['max'])} | {_ms(e['second_stage_total_s'])} "
                     f"| {e['run_total_s']:.2f} | {e['status']} {e['message']} |")
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------ --scaling
def cmd_bench_scaling(args: argparse.Namespace) -> int:
    """``qpgait bench --scaling``: exit 0 once written, 1 when no robot could be timed at all."""
    from qpgait.report import html
    from qpgait.report.bench import canonical_solver, check_jacobians
    from qpgait.report.compare import parse_list
    from qpgait.report.scaling import (
        DEFAULT_SCALING_SOLVERS,
        fit_lines,
        scaling,
        scaling_csv,
        scaling_table,
        select_robots,
        write_scaling_figure,
    )

    _check_int(args.repeat, "--repeat", 1)
    _check_int(args.warmup_knots, "--warmup-knots", 0)
    _check_int(args.max_steps, "--max-steps", 1)
    tol = None if args.tolerance_mm is None else _mm_list(str(args.tolerance_mm), "--tolerance-mm")[0]
    check_jacobians([args.jacobian])
    solvers = parse_list(args.solvers) or list(DEFAULT_SCALING_SOLVERS)
    for name in solvers:
        canonical_solver(name)
    robots = parse_list(args.robots) if args.robots is not None else None
    if args.robots is not None and not robots:
        raise InputError("needs at least one robot", field="--robots")
    select_robots(robots)  # unknown names fail before the output directory is made
    say = _progress(args)
    out = OutputDir(args.out, replaces=SCALING_FILES).open()
    try:
        data = scaling(robots, solvers, repeat=args.repeat, max_steps=args.max_steps or 2,
                       jacobian=args.jacobian, tolerance_m=tol, warmup_knots=args.warmup_knots,
                       chapter=not args.balanced, progress=say)
        with _deferred(), out.replacing(first="scaling.json"):
            html.write_json(out.file("scaling.json"), data)
            out.write_text("scaling.csv", scaling_csv(data))
            write_scaling_figure(data, out.file("scaling.png"))
    finally:
        out.close(keep=out.has_files())
    headers, rows = scaling_table(data)
    s = data["settings"]
    print(f"cost per full update vs DOF: {s['repeat']} rounds interleaved, {s['max_steps']} steps per "
          f"robot, {s['plan']} plan; medians, min–max over the rounds")
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(headers)]
    for cells in [headers, *rows]:
        print("  " + "  ".join(c.ljust(w) if i in (0, len(cells) - 1) else c.rjust(w)
                               for i, (c, w) in enumerate(zip(cells, widths))).rstrip())
    for line in fit_lines(data):
        print(line)
    print(f"wrote {display_path(out.path / 'scaling.json')}, {display_path(out.path / 'scaling.csv')} "
          f"and {display_path(out.path / 'scaling.png')}")
    timed = any(p.get("time_per_update_s") for r in data["robots"] for p in r["solvers"].values())
    return 0 if timed else 1
