"""``qpgait bench --online``: the options, and the command that runs :func:`qpgait.online.bench.bench_online`.

Registered on ``qpgait bench``'s parser by :func:`add_online_arguments`; ``cmd_bench`` dispatches
to :func:`cmd_bench_online` when ``--online`` is given. Writes ``online_bench.json`` and
``online_bench.md`` into the bench output directory and prints the table (progress on stderr).
Exit status 0 (the targets are reported, not enforced); 2 on bad input (one line).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from qpgait.display import display_path
from qpgait.errors import InputError

ONLINE_FILES = ("online_bench.json", "online_bench.md")


def add_online_arguments(parser: argparse.ArgumentParser) -> None:
    """Add ``--online``, ``--commands`` and ``--rate`` to ``qpgait bench``'s parser."""
    g = parser.add_argument_group("online walking (--online)")
    g.add_argument(
        "--online",
        action="store_true",
        help="time the online walker against placo's walk pattern generator + IK on the same commands, "
        "per tick and per replan (one scenario, default scenarios/talos_walk.yaml; --repeat rounds); "
        "writes DIR/online_bench.json and DIR/online_bench.md",
    )
    g.add_argument(
        "--commands",
        metavar="FILE",
        help="command file of qpgait stream (YAML or CSV; default: walk off, speed up, turn, reverse, stop)",
    )
    g.add_argument("--rate", type=float, default=200.0, metavar="HZ", help="control rate [Hz] (default 200)")
    g.add_argument(
        "--walker-mode",
        choices=("knots", "tick"),
        default=None,
        help="qpgait walker's mode (default knots: time-sliced IK knots, interpolated; tick: an IK "
        "update every control period)",
    )


def _check(args: argparse.Namespace) -> str:
    """The scenario of an online bench; refuses the options that only the IK bench takes."""
    from qpgait.online.bench import DEFAULT_SCENARIO

    unused = [
        flag
        for flag, given in (
            ("--solvers", args.solvers),
            ("--tolerance-mm", args.tolerance_mm is not None),
            ("--max-steps", args.max_steps is not None),
            ("--balanced", args.balanced),
            ("--jacobian", args.jacobian != "fjacobian"),
        )
        if given
    ]
    if unused:
        raise InputError(
            f"{', '.join(unused)}: not an option of --online (the scenario's own settings are used)"
        )
    if args.repeat is None or args.repeat < 1:
        raise InputError(f"got {args.repeat}; must be an integer >= 1", field="--repeat")
    if not (math.isfinite(args.rate) and args.rate > 0):
        raise InputError(f"got {args.rate!r}; must be a finite number > 0 [Hz]", field="--rate")
    paths = list(args.scenarios or [])
    if len(paths) > 1:
        raise InputError(f"got {len(paths)} scenarios; --online takes one")
    path = paths[0] if paths else DEFAULT_SCENARIO
    if not Path(path).is_file():
        raise InputError("scenario file not found", source=str(path))
    return path


def cmd_bench_online(args: argparse.Namespace) -> int:
    """``qpgait bench --online``: exit 0 once ``online_bench.json`` and ``.md`` are written."""
    from qpgait.online.bench import bench_online, online_markdown, online_table
    from qpgait.outdir import OutputDir
    from qpgait.report.html import write_json

    scenario = _check(args)
    if args.commands is not None:
        from qpgait.online.commands import load_commands

        commands = load_commands(args.commands)  # bad files fail before the output directory is made
    else:
        commands = None
    say = None if args.quiet else (lambda msg: print(f"  {msg}", file=sys.stderr, flush=True))
    out = OutputDir(args.out, replaces=ONLINE_FILES, inputs={"--commands": args.commands}).open()
    try:
        data = bench_online(
            scenario, commands, rounds=args.repeat, rate_hz=args.rate, mode=args.walker_mode, progress=say
        )
        with out.replacing(first="online_bench.json"):  # the new set replaces the old as a whole
            write_json(out.file("online_bench.json"), data)
            out.write_text("online_bench.md", online_markdown(data))
    finally:
        out.close(keep=out.has_files())
    headers, rows = online_table(data)
    print(
        f"{data['robot']} ({data['scenario']}, {data['dof']} DOF) online at {data['rate_hz']:g} Hz, "
        f"{data['rounds']} rounds: median (min–max) over rounds"
    )
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(headers)]
    print(
        "  "
        + "  ".join(h.ljust(w) if i == 0 else h.rjust(w) for i, (h, w) in enumerate(zip(headers, widths)))
    )
    for r in rows:
        print(
            "  " + "  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths)))
        )
    for m, info in data["methods"].items():
        if info["reason"]:
            print(f"{m} not run: {info['reason']}")
    items = []
    for t in data["targets"]:
        met = {True: "met", False: "MISSED", None: "not measured"}[t["met"]]
        value = "–" if t["value"] is None else f"{t['value']:.3g}"
        items.append(f"{t['target']} {value} (≤ {t['limit']:g}: {met})")
    print("targets: " + "; ".join(items))
    json_path, md_path = (display_path(out.path / name) for name in ("online_bench.json", "online_bench.md"))
    print(f"wrote {json_path} and {md_path}")
    return 0
