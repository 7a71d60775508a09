"""``qpgait view RUN_DIR``: write the run's self-contained 3D animation (HTML)."""

from __future__ import annotations

import argparse
from pathlib import Path

from qpgait.display import display_path
from qpgait.viewer.core import DEFAULT_MAX_TRIANGLES, HTML_NAME


def _cmd_view(args: argparse.Namespace) -> int:
    from qpgait.outdir import WRITE_ERRNOS, check_output_file, write_error
    from qpgait.rundir import check_run_dir
    from qpgait.viewer import write_html

    # a scenario file given for a run directory: say so, not "-o: ..." (the rest after the -o check)
    check_run_dir(args.run_dir, summary=False)
    target = Path(args.output) if args.output is not None else Path(args.run_dir) / HTML_NAME
    if target.is_dir():
        target = target / HTML_NAME
    check_output_file(target, what="viewer page", label="-o")  # before any work
    try:  # (a temporary name renamed into place: a failed write leaves the previous page)
        path = write_html(args.run_dir, target, max_triangles=args.max_triangles)
    except OSError as exc:
        if exc.errno not in WRITE_ERRNOS:
            raise
        raise write_error(exc, where=target, kept=f"{target} was not changed") from None
    size = path.stat().st_size / 1e6
    print(f"wrote {display_path(path)} ({size:.1f} MB): open it in a web browser (works offline)")
    return 0


def add_commands(subparsers) -> None:
    """Add the ``view`` subcommand to the ``qpgait`` parser's subparsers."""
    p = subparsers.add_parser(
        "view",
        help="write a self-contained HTML file that animates a solved run in 3D",
        description="Write one self-contained HTML file (no network access needed) that animates "
        "the solved walk of RUN_DIR in 3D: robot, planned and solved swing paths, CoM and ZMP "
        "traces, footholds; play/pause and a time slider.",
    )
    p.add_argument("run_dir", metavar="RUN_DIR", help="run directory written by 'qpgait run'")
    p.add_argument(
        "-o",
        "--output",
        metavar="FILE",
        default=None,
        help=f"output .html file (default: RUN_DIR/{HTML_NAME})",
    )
    p.add_argument(
        "--max-triangles",
        type=int,
        default=DEFAULT_MAX_TRIANGLES,
        metavar="N",
        help=f"triangle budget of the robot meshes, decimated to fit (default {DEFAULT_MAX_TRIANGLES}; "
        "0 keeps them all)",
    )
    p.set_defaults(func=_cmd_view)
