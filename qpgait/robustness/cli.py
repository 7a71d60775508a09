"""``qpgait robustness RUN_OR_SCENARIO``: the perturbation benchmark of a walk."""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import replace
from pathlib import Path

from qpgait.errors import InputError, as_option

__all__ = ["add_commands", "cmd_robustness"]


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``robustness`` on the ``qpgait`` sub-command parser."""
    from qpgait.robustness.trials import CONTROLLERS

    p = sub.add_parser(
        "robustness",
        help="perturbation benchmark: pushes, model and actuator errors, friction, tilted and uneven "
        "floors, sensor noise, in MuJoCo",
        description="Replay RUN (a directory written by 'qpgait run', or a scenario YAML, run first into "
        "OUT/run) in MuJoCo under perturbations of the simulated robot, its floor and its sensors, the "
        "plan and feedforward nominal: seeded trials, independent, on Ray (or --sequential), each a row "
        "of OUT/results.csv. Pushes at the pelvis in 8 directions at 4 gait phases, the largest survived "
        "found by bisection. Writes robustness.json, robustness.md, pushes.png. Exit status: 0 done, "
        "2 bad input, 130/143 interrupted (the rows written are kept: --resume).",
    )
    p.add_argument("source", metavar="RUN_OR_SCENARIO", help="run directory or scenario YAML file")
    p.add_argument("--out", metavar="DIR", help="output directory (default: RUN/robustness-CONTROLLER)")
    p.add_argument("--trials", type=int, default=2, metavar="N", help="trials of each kind (2)")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="seed of the trials (0)")
    p.add_argument(
        "--controller",
        choices=sorted(CONTROLLERS),
        default=None,
        help="what drives the robot (open_loop: the replay of qpgait simulate)",
    )
    p.add_argument("--stabilizer", action="store_true", help="same as --controller stabilizer")
    p.add_argument("--no-pushes", action="store_true", help="no push search")
    p.add_argument("--directions", type=int, default=None, metavar="N", help="push directions (8)")
    p.add_argument(
        "--phases",
        default=None,
        metavar="F,F,..",
        help="push phases, fractions of a stride (0,0.25,0.5,0.75)",
    )
    p.add_argument(
        "--dv-tolerance", type=float, default=None, metavar="M_S", help="push search resolution [m/s] (0.025)"
    )
    p.add_argument(
        "--timestep", type=float, default=2.5e-4, metavar="S", help="simulation step [s] (0.00025)"
    )
    p.add_argument(
        "--stiffness-bound",
        type=float,
        default=None,
        metavar="K",
        help="servos at most K x mass x leg length stiff [N m/rad per kg m], kd = 20 ms x kp "
        "(as qpgait simulate --stiffness-bound; default: the gains rule's)",
    )
    p.add_argument(
        "--address", metavar="ADDR", help="Ray cluster to join (auto, HOST:6379, ray://HOST:10001)"
    )
    p.add_argument("--workers", type=int, default=None, metavar="N", help="CPUs of the local Ray")
    p.add_argument("--sequential", action="store_true", help="no Ray: the trials one after the other here")
    p.add_argument("--resume", action="store_true", help="keep the rows of OUT and run only the others")
    p.add_argument("--overwrite", action="store_true", help="replace an earlier benchmark's results in OUT")
    p.add_argument(
        "--view",
        metavar="TRIAL",
        help="replay trial TRIAL of the benchmark in OUT again into OUT/trials/TRIAL (for qpgait view)",
    )
    p.set_defaults(func=cmd_robustness)


def _source_run(args: argparse.Namespace, out: Path) -> Path:
    """The run directory: SOURCE itself, or the scenario SOURCE run into OUT/run."""
    src = Path(args.source)
    if src.is_dir():
        return src
    if not src.is_file():
        raise InputError("no such run directory or scenario file", source=str(src))
    run_dir = out / "run"
    if args.resume and (run_dir / "summary.json").is_file():
        return run_dir
    from qpgait.scenario import execute, load_scenario, prepare_run, write_outputs

    print(f"qpgait robustness: running {src} into {run_dir}", file=sys.stderr)
    setup = prepare_run(load_scenario(src))
    result = execute(setup)
    write_outputs(setup, result, run_dir, figures=False)
    return run_dir


def _spec(args: argparse.Namespace, run_dir: Path):
    from qpgait.robustness.runner import BenchmarkSpec
    from qpgait.robustness.trials import PushSettings
    from qpgait.sim.model import ModelSettings

    controller = args.controller or ("stabilizer" if args.stabilizer else "open_loop")
    if args.stabilizer and args.controller not in (None, "stabilizer"):
        raise InputError(
            f"--stabilizer with --controller {args.controller}; give one of them", field="--stabilizer"
        )
    try:
        ModelSettings(timestep=args.timestep)  # (checks it)
    except InputError as exc:  # named by the option, not the settings field
        raise as_option(exc) from None
    kb = args.stiffness_bound
    if kb is not None and not (math.isfinite(kb) and kb > 0):
        raise InputError(f"got {kb!r}; allowed: a number > 0 [N m/rad per kg m]", field="--stiffness-bound")
    pushes = None
    if not args.no_pushes:
        pushes = PushSettings()
        if args.directions is not None:
            if not 1 <= args.directions <= 64:
                raise InputError(f"got {args.directions}; allowed: 1 to 64", field="--directions")
            pushes = replace(pushes, directions=args.directions)
        if args.phases is not None:
            try:
                phases = tuple(float(x) for x in args.phases.split(","))
            except ValueError:
                raise InputError(f"got {args.phases!r}; allowed: fractions in [0, 1) separated by commas",
                                 field="--phases") from None  # fmt: skip
            if not phases or not all(math.isfinite(f) and 0 <= f < 1 for f in phases):
                raise InputError(f"got {args.phases!r}; allowed: fractions in [0, 1)", field="--phases")
            pushes = replace(pushes, phases=phases)
        if args.dv_tolerance is not None:
            if not (math.isfinite(args.dv_tolerance) and 0.001 <= args.dv_tolerance <= 1.0):
                raise InputError(
                    f"got {args.dv_tolerance!r}; allowed: 0.001 to 1 m/s", field="--dv-tolerance"
                )
            pushes = replace(pushes, dv_tolerance=args.dv_tolerance)
    if not 0 <= args.trials <= 1000:
        raise InputError(f"got {args.trials}; allowed: 0 to 1000", field="--trials")
    if args.workers is not None and args.workers < 1:  # (as qpgait sweep's; Ray refused it mid-way)
        raise InputError(f"got {args.workers}; allowed: an integer >= 1", field="--workers")
    return BenchmarkSpec(
        run_dir, args.trials, args.seed, controller, args.timestep, pushes=pushes,
        stiffness_bound=args.stiffness_bound,
    )  # fmt: skip


def _progress(p) -> None:
    row = p.row or {}
    what = row.get("point_id", "")
    verdict = "error" if row.get("status") != "ok" else ("upright" if row.get("upright") else "fell")
    print(
        f"\r[{p.elapsed_s:7.1f} s] {p.done} trials ({p.failed} failed), pushes {p.cells_done}/{p.cells} "
        f"cells; last {what}: {verdict}   ",
        end="",
        file=sys.stderr,
        flush=True,
    )


def cmd_robustness(args: argparse.Namespace) -> int:
    """Run the benchmark (or, with ``--view``, one of its trials again); print the summary."""
    controller = args.controller or ("stabilizer" if args.stabilizer else "open_loop")
    src = Path(args.source)
    if args.out:
        out = Path(args.out)
    elif src.is_dir():
        out = src / f"robustness-{controller}"
    else:
        raise InputError("a scenario needs --out (its run is written into OUT/run)", field="--out")
    if args.view:
        from qpgait.robustness.view import replay_trial

        path = replay_trial(out, args.view)
        print(f"trial {args.view} replayed into {path}; show it with: qpgait view {path}")
        return 0
    _spec(args, src)  # bad options refused before anything is written or run
    from qpgait.outdir import OutputDir

    OutputDir(out)  # (checks OUT: not a file, a system path or another program's directory)
    run_dir = _source_run(args, out)
    spec = _spec(args, run_dir)
    from qpgait.robustness.runner import run_benchmark

    outcome = run_benchmark(
        spec,
        out,
        address=args.address,
        workers=args.workers,
        resume=args.resume,
        overwrite=args.overwrite,
        sequential=args.sequential,
        progress=_progress,
        verbose=args.verbose > 0,
    )
    print(file=sys.stderr)
    from qpgait.robustness.report import MD_NAME

    print((outcome.out_dir / MD_NAME).read_text(encoding="utf-8"), end="")
    print(
        f"{outcome.ran} trials run ({outcome.resumed} kept) in {outcome.wall_s:.1f} s; "
        f"results in {outcome.out_dir}"
    )
    return 0
