"""Command-line interface: ``qpgait run | compare | bench | view | robot``.

Only this module prints. Bad input (:class:`qpgait.errors.InputError`) becomes one line on stderr
and exit status 2, never a traceback; SIGINT / SIGTERM give 130 / 143 and one line.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import signal
import sys
from collections.abc import Sequence

from qpgait import __version__
from qpgait.errors import InputError, QpgaitError

log = logging.getLogger("qpgait")

#: exit status of a failure that is qpgait's, not the input's (one line on stderr, no traceback)
INTERNAL_ERROR = 3


class _OneLineParser(argparse.ArgumentParser):
    """argparse's usage errors as one line on stderr (and where the usage is), exit status 2."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (usage: {self.prog} -h)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="qpgait",
        description="Walking gaits for biped and humanoid robots: tension-spline swing ankle, "
        "ZMP preview-control CoM and stance-rooted (F-Jacobian) IK, one QP per update.",
    )
    parser.add_argument("--version", action="version", version=f"qpgait {__version__}")
    parser.add_argument(
        "-v", "--verbose", action="count", default=0, help="more log output (-vv: debug)"
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_OneLineParser)

    _add_optional_commands(sub)
    return parser


def _add_optional_commands(sub) -> None:
    """Subcommands whose implementation lives in other modules (run, compare, bench, view).

    Each of ``qpgait.scenario.cli``, ``qpgait.report.cli`` and ``qpgait.viewer.cli`` exposes
    ``add_commands(subparsers)``; each command sets ``func(args) -> exit status``.
    """
    import importlib

    for module in (
        "qpgait.robot.cli",  # robot NAME | robot init URDF | robot check SPEC
        "qpgait.scenario.cli",
        "qpgait.report.cli",
        "qpgait.viewer.cli",
        "qpgait.sim.cli",
        "qpgait.online.cli",
        "qpgait.sweep.cli",
        "qpgait.robustness.cli",
    ):
        try:
            mod = importlib.import_module(module)
        except ModuleNotFoundError as exc:  # a layer not installed/built yet
            if exc.name and module.startswith(exc.name):
                continue
            raise
        mod.add_commands(sub)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``qpgait`` console script; returns the exit status.

    SIGINT and SIGTERM are turned into a clean stop (:mod:`qpgait.interrupts`): exit status 130 or
    143 with one line on stderr, never a traceback; ``run`` first writes what it solved.
    """
    from qpgait import interrupts

    guard = interrupts.SignalGuard().install()
    previous, interrupts.current = interrupts.current, guard
    try:
        try:
            return _main(argv)
        except Exception as exc:
            # a signal raised inside C code comes back as what that code made of it (an extension's
            # initialisation: ImportError; numpy: TypeError): once a signal came, it is the signal
            if guard.received is not None or isinstance(exc.__cause__, KeyboardInterrupt):
                raise interrupts.Interrupted(guard.received or signal.SIGINT) from None
            raise
    except KeyboardInterrupt as exc:
        signum = getattr(exc, "signum", None) or guard.received or signal.SIGINT
        name = interrupts.signal_name(signum)
        print(f"qpgait: {interrupts.STOPPED.get(signum, 'interrupted')} ({name})", file=sys.stderr)
        return interrupts.EXIT_STATUS.get(signum, 130)
    finally:
        guard.uninstall()
        interrupts.current = previous


def _main(argv: Sequence[str] | None) -> int:
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:  # argparse's own message, with the nearest option of the command for each typo
        _unrecognized(parser, args, extra)
    level = logging.WARNING - 10 * min(args.verbose, 2)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        print(f"qpgait: error: {_one_line(str(exc))}", file=sys.stderr)
        return 2
    except QpgaitError as exc:  # not the input's fault: qpgait's (a model it built, a solver)
        print(f"qpgait: internal error: {_one_line(str(exc))}", file=sys.stderr)
        return INTERNAL_ERROR
    except BrokenPipeError:  # e.g. `qpgait run ... | head -1`: the reader went away
        return _broken_pipe()
    except OSError as exc:
        from qpgait.outdir import WRITE_ERRNOS, write_error

        if exc.errno not in WRITE_ERRNOS:
            raise
        # a write that failed (a full disk, a read-only or failing filesystem) where no writer said
        # more (e.g. a sweep's journal): one line; what was written before it stays
        print(f"qpgait: error: {_one_line(str(write_error(exc, kept='what was written before it is kept')))}",
              file=sys.stderr)
        return 2
    except (MemoryError, RecursionError) as exc:
        what = "out of memory" if isinstance(exc, MemoryError) else "input nested too deeply"
        print(f"qpgait: error: {what} ({type(exc).__name__}); the input is too large", file=sys.stderr)
        return 2


def _broken_pipe() -> int:
    with contextlib.suppress(OSError):
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - keeps the interpreter's flush quiet
    return 141


def _unrecognized(parser: argparse.ArgumentParser, args: argparse.Namespace, extra: list[str]) -> None:
    """Exit (status 2) naming the unrecognized arguments and, for a mistyped option, the nearest
    option of the command (``--solvr``: did you mean ``--solver``?)."""
    import difflib

    command = parser
    for action in parser._actions:  # the subcommand's own parser, for its options and its usage
        if isinstance(action, argparse._SubParsersAction) and getattr(args, "command", None):
            command = action.choices.get(args.command, parser)
    options = [o[2:] for o in command._option_string_actions if o.startswith("--")]
    hints = []
    for word in extra:
        name = word.split("=", 1)[0]
        if name.startswith("--"):
            near = difflib.get_close_matches(name[2:], options, n=1, cutoff=0.6)
            if near:
                hints.append(f"{name}: did you mean --{near[0]}?")
    hint = f" ({'; '.join(hints)})" if hints else ""
    command.error(f"unrecognized arguments: {' '.join(extra)}{hint}")


def _one_line(text: str, limit: int = 2000) -> str:
    """``text`` on one line (control characters escaped), cut to ``limit`` characters."""
    out = "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
    return out if len(out) <= limit else out[: limit - 3] + "..."


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
