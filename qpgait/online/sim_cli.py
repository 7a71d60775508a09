"""``qpgait simulate --online SCENARIO --commands FILE``: the online walker in the loop with MuJoCo.

Hooked into ``qpgait simulate`` (:mod:`qpgait.sim.cli`) by :func:`add_online_arguments`: with
``--online`` the positional is a scenario YAML instead of a run directory, ``--commands`` a command
file in the ``qpgait stream`` format, and the run goes to :func:`qpgait.online.sim.simulate_online`.
The other options keep their meaning (``--hold``: time kept after the walk has come to rest).
Writes ``sim.json``, ``sim.csv``, ``sim.png`` as the offline replay. Exit status: 0 upright,
1 fallen, 2 bad input or MuJoCo missing (one line on stderr, by :func:`qpgait.cli.main`).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from qpgait.display import display_path
from qpgait.errors import InputError, as_option
from qpgait.online.cli import ik_miss
from qpgait.sim.cli import fall_head

EXIT_UPRIGHT, EXIT_FALLEN = 0, 1


def add_online_arguments(parser: argparse.ArgumentParser) -> None:
    """Add ``--online`` and ``--commands`` to the ``simulate`` parser and dispatch on them."""
    for action in parser._actions:
        if action.dest == "run_dir":
            action.help = "run directory written by 'qpgait run'; with --online: a scenario YAML"
    parser.add_argument(
        "--online",
        action="store_true",
        help="run the scenario's online walker (qpgait.online.Walker) in the loop with the physics, "
        "driven by --commands; the positional is then a scenario YAML",
    )
    parser.add_argument(
        "--commands",
        metavar="FILE",
        default=None,
        help="with --online: command file (.yaml, .yml or .csv, the qpgait stream format)",
    )
    parser.add_argument(
        "--mode",
        choices=("knots", "tick"),
        default=None,
        help="with --online: the walker's mode (default knots: IK knots in time slices, "
        "interpolated; tick: an IK update every control period)",
    )
    parser.add_argument(
        "--no-stabilizer",
        action="store_true",
        help="with --online: no balance stabilizer (DCM feedback on the contact moments): the "
        "walker's motion replayed open loop",
    )
    parser.add_argument(
        "--controller",
        choices=("open", "ankle", "step"),
        default=None,
        help="with --online: the closed-loop controller (qpgait.control; docs/control.md): open (no "
        "feedback), ankle (DCM stabilizer, ZMP bounded by the soles), step (and step adjustment; "
        "the walker in tick mode unless --mode). Default: the stabilizer as before (ZMP shift <= 30 mm)",
    )
    parser.add_argument(
        "--push",
        metavar="FX,FY,T[,DURATION]",
        default=None,
        help="with --online: push the pelvis with a horizontal world force (FX, FY) [N] from walker "
        "time T [s] for DURATION [s] (default 0.1)",
    )
    offline = parser.get_default("func")

    def dispatch(args: argparse.Namespace) -> int:
        if args.online:
            if getattr(args, "compliance_compensation", False):
                raise InputError(
                    "--compliance-compensation is of the offline replay (the plan's postures); "
                    "not with --online",
                    field="--compliance-compensation",
                )
            return cmd_simulate_online(args)
        for name in ("commands", "mode", "controller", "push"):
            if getattr(args, name) is not None:
                raise InputError(f"--{name} needs --online", field=f"--{name}")
        if args.no_stabilizer:
            raise InputError("--no-stabilizer needs --online", field="--no-stabilizer")
        return offline(args)

    parser.set_defaults(func=dispatch)


def _settings(args: argparse.Namespace):
    from dataclasses import replace

    from qpgait.online.sim import OnlineSimSettings
    from qpgait.sim import ModelSettings

    model_changes = {
        k: getattr(args, k) for k in ("timestep", "stiffness_bound") if getattr(args, k, None) is not None
    }
    try:
        model = ModelSettings(**model_changes)  # --stiffness-bound as offline: kp capped, kd = 20 ms x kp
    except InputError as exc:  # named by the option, not the settings field
        raise as_option(exc) from None
    settings = OnlineSimSettings(model=model, feedforward=not args.no_feedforward)
    if args.no_stabilizer and args.stabilizer:
        raise InputError("--stabilizer and --no-stabilizer: give one", field="--no-stabilizer")
    if args.no_stabilizer:
        from qpgait.sim.stabilizer import StabilizerSettings

        settings = replace(settings, stabilizer=StabilizerSettings(enabled=False))
    controller = getattr(args, "controller", None)
    if controller is not None:
        from qpgait.control import ControllerSettings

        if args.no_stabilizer or args.stabilizer:
            raise InputError("--controller and --(no-)stabilizer: give one", field="--controller")
        c = ControllerSettings.named(controller)
        settings = replace(settings, stabilizer=c.stabilizer, step_adjustment=c.step_adjustment)
    mode = getattr(args, "mode", None)
    if mode is None and controller == "step":
        mode = "tick"  # a landing can change until 80 ms before its touchdown (knots: 180 ms lead)
    if mode is not None:
        from qpgait.online import WalkerSettings

        settings = replace(settings, walker=WalkerSettings(mode=mode))
    if getattr(args, "push", None) is not None:
        settings = replace(settings, push=_push(args.push))
    changes = {k: getattr(args, k) for k in ("settle", "hold") if getattr(args, k) is not None}
    return replace(settings, **changes) if changes else settings


def _push(text: str):
    """``FX,FY,T[,DURATION]`` → a :class:`~qpgait.online.sim.Push` (one line on bad input)."""
    from qpgait.online.sim import Push

    try:
        v = [float(x) for x in text.split(",")]
    except ValueError:
        v = []
    bad = len(v) not in (3, 4) or not all(math.isfinite(x) for x in v)
    if bad or v[2] < 0 or (len(v) == 4 and v[3] <= 0):
        raise InputError(
            f"got {text!r}; must be FX,FY,T[,DURATION]: a force [N], a time >= 0 [s], a duration > 0 [s]",
            field="--push",
        )
    return Push((v[0], v[1], 0.0), v[2], v[3] if len(v) == 4 else 0.1)


def _moved(online: dict) -> str:
    """``"2 landings moved by the step adjustment (largest 45 mm)"``, or empty."""
    adj = online.get("step_adjustment") or {}
    n = adj.get("landings_moved") or 0
    if not n:
        return ""
    largest = 1e3 * adj["largest_move_m"]
    return f"{n} landing{'s' if n > 1 else ''} moved by the step adjustment (largest {largest:.0f} mm)"


def verdict_line(metrics: dict, out: Path) -> str:
    """One line: upright or fallen, distance and heading against the walker's footholds and the
    commands, slip, the per-tick cost."""
    m, o = metrics, metrics["online"]
    head = fall_head(m)
    px, py = m["distance_planned_m"]
    planned = (px * px + py * py) ** 0.5
    ratio = m["distance_ratio"]
    walk = (
        f"walked {ratio * planned:.3f} of {planned:.3f} m ({100 * ratio:.1f} %)"
        if ratio is not None
        else "no displacement planned"
    )
    turn = f"heading {o['heading_walked_rad']:+.3f} rad" if o.get("heading_walked_rad") is not None else ""
    if o.get("heading_commanded_rad") is not None:
        turn += f" (commanded {o['heading_commanded_rad']:+.3f}, footholds {m['heading_planned_rad']:+.3f})"
    tm = o["timing"]["walker_plus_feedforward_tick"]
    cost = (
        f"walker + feedforward per tick p50 {1e6 * tm['p50_s']:.0f} us, p99 {1e6 * tm['p99_s']:.0f} us"
        if tm.get("count")
        else ""
    )
    parts = [f"{o['steps']} steps", walk, f"lateral drift {1e3 * m['lateral_drift_m']:+.1f} mm", turn,
             f"foot slip {1e3 * m['foot_slip_max_m']:.1f} mm", ik_miss(o), _moved(o)]  # fmt: skip
    return (
        f"{head}: {m['robot']} online in MuJoCo {m['versions']['mujoco']}: "
        f"{', '.join(p for p in parts if p)}; {cost + '; ' if cost else ''}results in {display_path(out)}"
    )


def cmd_simulate_online(args: argparse.Namespace) -> int:
    """Run ``qpgait simulate --online``; returns the exit status."""
    from qpgait.online.commands import load_commands
    from qpgait.online.sim import simulate_online, write_online_outputs
    from qpgait.outdir import OutputDir, safe_component
    from qpgait.scenario import load_scenario
    from qpgait.sim import require_mujoco
    from qpgait.sim.outputs import SIM_FILES

    require_mujoco()
    if args.commands is None:
        raise InputError("--online needs --commands FILE", field="--commands")
    settings = _settings(args)
    script = load_commands(args.commands)
    scenario = load_scenario(args.run_dir)
    out_path = Path(args.out) if args.out else Path("runs") / f"{safe_component(scenario.name)}-sim-online"
    inputs = {"--commands": args.commands, "SCENARIO": args.run_dir}
    out = OutputDir(out_path, replaces=SIM_FILES, inputs=inputs)
    with out:  # (checked before any work; the replay's files replace the previous ones as a whole)
        result = simulate_online(scenario, script, settings)
        write_online_outputs(result, out, figures=not args.no_figures)
    print(verdict_line(result.metrics, out_path))
    return EXIT_UPRIGHT if result.upright else EXIT_FALLEN
