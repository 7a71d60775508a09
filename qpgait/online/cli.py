"""``qpgait stream SCENARIO --commands FILE``: the online walker driven by a command file.

Writes ``stream.csv`` (one row per control tick: time, phase, step, stance, IK error, updates,
tick time, the CoM and swing targets, q), ``latency.json`` (per-tick and per-replan wall times:
p50/p99/max) and ``stream.png``, as one set replacing a previous stream's at the end (a stream
stopped by SIGINT / SIGTERM writes the ticks it made, ``latency.json`` saying ``stopped``, no
figure, exit 130 / 143; one that fails leaves the previous stream as it was). Exit status 0; 1
when the walker's IK missed its targets by more than five times the tolerance (commands the robot
cannot follow: a WARNING line says so); 2 on bad input (one line on stderr, by
:func:`qpgait.cli.main`).
"""

from __future__ import annotations

import argparse
import json
import platform
import signal
import sys
from pathlib import Path

import numpy as np

from qpgait.display import display_path
from qpgait.errors import InputError

STREAM_FILES = ("stream.csv", "latency.json", "stream.png")

#: the walker's IK error over this many times its tolerance means its targets were out of reach
IK_MISS_FACTOR = 5.0


def ik_miss(online: dict) -> str:
    """``the walker's IK missed its targets by up to X mm ...`` when its largest error is over
    :data:`IK_MISS_FACTOR` times the tolerance (commands the robot cannot follow), else ``""``."""
    err, tol = online.get("ik_error_max_m"), online.get("ik_tolerance_m")
    if not isinstance(err, (int, float)) or not isinstance(tol, (int, float)) or err <= IK_MISS_FACTOR * tol:
        return ""
    return (
        f"the walker's IK missed its targets by up to {1e3 * err:.1f} mm (tolerance {1e3 * tol:.1f} mm): "
        "commands beyond what the robot can follow, or tighter CommandLimits needed"
    )


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``stream`` on the ``qpgait`` sub-command parser."""
    p = sub.add_parser(
        "stream",
        help="run the online walker on a command file (velocity commands, start/stop)",
        description="Drive qpgait's online walker (qpgait.online.Walker) with the robot, task stack, "
        "gait timing and preview control of SCENARIO, following the velocity commands and start/stop "
        "events of FILE (YAML or CSV, docs/online.md). Writes stream.csv, latency.json and stream.png. "
        "Exit status 0; 1 when the walker's IK missed its targets by more than 5x the tolerance; 2 on "
        "bad input.",
    )
    p.add_argument("scenario", metavar="SCENARIO", help="scenario YAML")
    p.add_argument("--commands", metavar="FILE", required=True, help="command file (.yaml, .yml or .csv)")
    p.add_argument("--rate", type=float, metavar="HZ", default=200.0, help="control rate [Hz] (200)")
    p.add_argument(
        "--mode",
        choices=("tick", "knots"),
        default="knots",
        help="knots (the default): IK knots solved in time slices, interpolated; tick: one IK update "
        "per control period",
    )
    p.add_argument("--out", metavar="DIR", help="output directory (default runs/<scenario>-stream)")
    p.add_argument("--no-figures", action="store_true", help="do not draw stream.png")
    p.set_defaults(func=cmd_stream)


def _settings(args: argparse.Namespace):
    from qpgait.online import WalkerSettings

    rate = args.rate
    if not (isinstance(rate, float) and np.isfinite(rate) and 10.0 <= rate <= 10000.0):
        raise InputError(f"got {rate!r}; must be in [10, 10000] Hz", field="--rate")
    return WalkerSettings(dt=1.0 / rate, mode=args.mode)


def cmd_stream(args: argparse.Namespace) -> int:
    """Run ``qpgait stream``; returns the exit status."""
    from qpgait import __version__, interrupts
    from qpgait.online.commands import load_commands, play
    from qpgait.online.factory import walker_from_scenario
    from qpgait.outdir import OutputDir, safe_component
    from qpgait.scenario import load_scenario

    settings = _settings(args)
    script = load_commands(args.commands)
    scenario = load_scenario(args.scenario)
    out_path = Path(args.out) if args.out else Path("runs") / f"{safe_component(scenario.name)}-stream"
    # checked before any work: not another program's folder, no result file a directory, neither
    # input one of the files the stream replaces
    out = OutputDir(out_path, replaces=STREAM_FILES, inputs={"--commands": args.commands,
                                                               "SCENARIO": args.scenario})
    walker, setup = walker_from_scenario(scenario, settings=settings)
    rows: list = []
    stopped = None

    def record(o) -> None:
        tg = walker.last_targets
        rows.append((o, tg.p_world_com.copy(), tg.T_world_swing[:3, 3].copy()))

    guard = interrupts.current
    signum = None
    with out:
        try:
            outputs = play(walker, script, on_tick=record)
        except KeyboardInterrupt as exc:  # the ticks done are written, as a whole new set
            signum = getattr(exc, "signum", None) or (guard.received if guard else None) or signal.SIGINT
            stopped = interrupts.STOPPED.get(signum, "interrupted")
            if not rows:
                raise
            outputs = [o for o, _, _ in rows]
        if guard is not None:
            guard.hold()  # the files are written whole: a signal now is recorded, acted on after
        latency = stream_latency(walker)
        latency.update(qpgait=__version__, ticks=len(rows), stopped=stopped)
        with out.replacing(first="latency.json"):
            out.write_text("stream.csv", stream_csv(setup.robot.joint_names, rows))
            latency["figure"] = "not drawn (--no-figures)" if args.no_figures else f"not drawn ({stopped})"
            if not args.no_figures and stopped is None:
                latency["figure"] = _draw(out.file("stream.png"), walker, rows, guard)
            out.write_text("latency.json", json.dumps(latency, indent=2) + "\n")
    if guard is not None and guard.received is not None:
        signum = signum or guard.received
    if signum is not None:
        what = f"{len(rows)} ticks ({outputs[-1].t:.2f} s)"
        said = f'"stopped": "{stopped}"' if stopped else f'"figure": "{latency["figure"]}"'
        print(f"qpgait: {interrupts.STOPPED.get(signum, 'interrupted')} ({interrupts.signal_name(signum)}): "
              f"{what} written to {out_path} (latency.json: {said})", file=sys.stderr)
        return interrupts.EXIT_STATUS.get(signum, 130)
    t = latency["tick"]
    r = latency["replan"]
    worst = max((o.error_m for o in outputs if np.isfinite(o.error_m)), default=float("nan"))
    print(
        f"{setup.robot.name}: {len(outputs)} ticks of {1e3 * walker.dt:.1f} ms ({outputs[-1].t:.2f} s), "
        f"{len(walker.log_steps)} steps; tick p50 {1e6 * t['p50_s']:.0f} us, p99 {1e6 * t['p99_s']:.0f} us, "
        f"max {1e6 * t['max_s']:.0f} us; replan p50 {1e6 * (r['p50_s'] or 0.0):.0f} us "
        f"({r['count']}); worst IK error {1e3 * worst:.3f} mm; results in {display_path(out_path)}"
    )
    miss = ik_miss({"ik_error_max_m": worst, "ik_tolerance_m": walker.settings.tolerance_m})
    if miss:
        print(f"WARNING: {miss}")
        return 1
    return 0


def _draw(path: Path, walker, rows, guard) -> str:
    """Draw ``stream.png`` with signals let through (drawing takes a while); returns what
    ``latency.json`` says of the figure."""
    if guard is not None:
        if guard.received is not None:  # a signal while the data were written: no figure then
            return "not drawn (interrupted)"
        guard.resume()
    try:
        stream_figure(path, walker, rows)
    except KeyboardInterrupt as exc:
        if guard is not None and guard.received is None:  # (raised without the CLI's handler)
            guard.received = getattr(exc, "signum", None) or signal.SIGINT
        return "not drawn (interrupted)"
    finally:
        if guard is not None:
            guard.hold()
    return "drawn"


def stream_latency(walker) -> dict:
    """``latency.json``: the walker's per-tick and per-replan times [s] and the machine."""
    data = walker.latency()
    data.update(
        {
            "dt_s": walker.dt,
            "mode": walker.settings.mode,
            "robot": walker.robot.name,
            "solver": getattr(walker.ik, "name", "?"),
            "machine": {
                "python": platform.python_version(),
                "processor": platform.processor() or platform.machine(),
            },
        }
    )
    return data


def stream_csv(joint_names, rows) -> str:
    """One row per tick: t, phase, step, stance, error_m, updates, replanned, tick_s, CoM and swing
    targets (world, m), q per joint (rad)."""
    head = [
        "t",
        "phase",
        "step",
        "stance",
        "error_m",
        "updates",
        "replanned",
        "tick_s",
        "com_x",
        "com_y",
        "com_z",
        "swing_x",
        "swing_y",
        "swing_z",
    ] + [f"q_{n}" for n in joint_names]
    lines = [",".join(head)]
    for o, com, sw in rows:
        vals = [
            f"{o.t:.6f}",
            o.phase,
            str(o.step),
            o.stance,
            f"{o.error_m:.3e}",
            str(o.updates),
            str(int(o.replanned)),
            f"{o.elapsed_s:.3e}",
        ]
        vals += [f"{v:.6f}" for v in com] + [f"{v:.6f}" for v in sw] + [f"{v:.6f}" for v in o.q]
        lines.append(",".join(vals))
    return "\n".join(lines) + "\n"


def stream_figure(path: Path, walker, rows) -> None:
    """``stream.png``: the CoM target and the footholds from above (left blue, right red, as in
    every qpgait figure); the tick wall time along the stream [µs], replanning ticks marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from qpgait.gait.figures import FIGURE_STYLE, SIDE_COLORS

    t = np.array([o.t for o, _, _ in rows])
    com = np.array([c for _, c, _ in rows])
    tick_us = 1e6 * np.array([o.elapsed_s for o, _, _ in rows])
    replanned = np.array([bool(o.replanned) for o, _, _ in rows], dtype=bool)
    with plt.rc_context(FIGURE_STYLE):
        fig, (a0, a1) = plt.subplots(1, 2, figsize=(11, 4.2))
        a0.plot(1e3 * com[:, 0], 1e3 * com[:, 1], lw=1, color="0.25", label="CoM target")
        for side in ("left", "right"):
            feet = [step.swing_to for _, step in walker.log_steps if step.swing_to.side == side]
            if feet:
                a0.plot([1e3 * f.x for f in feet], [1e3 * f.y for f in feet], "s", ms=4, ls="none",
                        color=SIDE_COLORS[side], label=f"{side} footholds")  # fmt: skip
        a0.set(xlabel="x [mm]", ylabel="y [mm]", title="CoM target and footholds")
        a0.axis("equal")
        a0.legend(loc="best")
        a1.plot(t, tick_us, lw=0.6, color="0.35", label="tick")
        if replanned.any():
            a1.plot(t[replanned], tick_us[replanned], "o", ms=3, color="tab:orange",
                    label=f"replanning ticks ({int(replanned.sum())})")  # fmt: skip
            a1.legend(loc="upper right")
        a1.set(
            xlabel="t [s]",
            ylabel="tick wall time [µs]",
            title=f"per-tick wall time ({walker.robot.name}, dt {1e3 * walker.dt:.1f} ms)",
        )
        a1.set_yscale("log")
        a1.set_ylim(top=30 * max(float(tick_us.max()), 1.0))  # room for the legend above the ticks
        fig.tight_layout()
        from qpgait.outdir import atomic_path

        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
