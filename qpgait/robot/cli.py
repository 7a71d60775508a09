"""``qpgait robot``: a robot's summary, ``robot init URDF`` (draft a spec) and ``robot check SPEC``.

``qpgait robot NAME`` prints the summary of a built-in robot or a spec; when the first word is
``init`` or ``check`` the rest is parsed by that subcommand's own parser. Bad input (a missing
URDF, a file that is not one, a spec that does not load) is one line and exit status 2.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from qpgait.display import display_path
from qpgait.errors import InputError
from qpgait.outdir import atomic_write_text, safe_component, write_error

__all__ = ["add_commands"]


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are :class:`InputError` (one line, exit 2 in ``main``)."""

    def error(self, message: str):  # type: ignore[override]
        raise InputError(f"{self.prog}: {message}")


def _init_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="qpgait robot init",
        description="Draft a robot spec from a humanoid URDF: legs, arms, torso and head from the "
        "kinematic tree, feet/hands/head frames, locked grippers and mimic joints, and a bent-knee "
        "home posture inside the limits with the CoM over the feet.",
    )
    p.add_argument(
        "urdf", help="the URDF file, or example-robot-data:<path inside its robots/ folder> (as in a spec)"
    )
    p.add_argument("--out", "-o", help="spec YAML to write (default: <name>.yaml in the current directory)")
    p.add_argument("--name", help="robot name (default: the URDF's robot name)")
    p.add_argument(
        "--crouch",
        type=float,
        default=None,
        help="how much shorter each leg is at home, a fraction of its length (default 0.06)",
    )
    p.add_argument("--force", action="store_true", help="overwrite an existing --out file")
    return p


def _check_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="qpgait robot check", description="Check a robot spec: figures and warnings.")
    p.add_argument("spec", help="robot spec YAML (or a built-in robot name)")
    return p


def _cmd_summary(name: str) -> int:
    from qpgait.robot import load_robot

    robot = load_robot(name)
    print(robot.summary())
    print(
        "  home posture (rad): "
        + ", ".join(f"{n}={v:+.3f}" for n, v in zip(robot.joint_names, robot.q_home) if v)
    )
    return 0


def _cmd_init(argv: list[str]) -> int:
    from qpgait.robot.check import check_robot
    from qpgait.robot.draft import DEFAULT_CROUCH, draft_spec, spec_yaml, urdf_reference
    from qpgait.robot.model import build_robot
    from qpgait.robot.resources import ERD_PREFIX, resolve_urdf

    args = _init_parser().parse_args(argv)
    if args.urdf.startswith(ERD_PREFIX):  # as in a spec's urdf field
        urdf = resolve_urdf(args.urdf, Path.cwd(), source="qpgait robot init")
    else:
        urdf = Path(args.urdf)
    if not urdf.is_file():
        raise InputError("URDF file not found", source=str(urdf))
    crouch = DEFAULT_CROUCH if args.crouch is None else args.crouch
    if not 0.0 < crouch < 0.3:
        raise InputError(
            f"got {crouch}; must be in (0, 0.3) (a fraction of the leg length)", field="--crouch"
        )
    draft0 = draft_spec(urdf, name=args.name, crouch=crouch)
    # the default file is named after the robot: made one harmless component (never a path)
    out = Path(args.out) if args.out else Path(f"{safe_component(draft0.doc['name'], fallback='robot')}.yaml")
    if os.path.lexists(out) and not args.force and not out.is_file():
        raise InputError("exists and is not a file", source=str(out), field="--out")
    if os.path.lexists(out) and not args.force:
        raise InputError("exists; give --force to overwrite it", source=str(out), field="--out")
    if out.is_dir() or (os.path.lexists(out) and not (out.is_file() or out.is_symlink())):
        raise InputError("exists and is not a file", source=str(out), field="--out")
    if not out.parent.is_dir():
        raise InputError("its folder does not exist", source=str(out), field="--out")
    if out.exists() and os.path.samefile(out, urdf):
        raise InputError(f"is the URDF itself ({urdf}); write the spec to another file", source=str(out),
                         field="--out")
    draft0.doc["urdf"] = urdf_reference(urdf, out.parent)
    for line in draft0.decisions:
        print(f"  {line}")
    text = spec_yaml(draft0, header=f"Robot spec for {urdf.name}.")
    try:  # a temporary name (exclusive, never through a link) renamed into place: whole or not at all
        atomic_write_text(out, text)
    except OSError as exc:
        raise write_error(exc, where=out, kept=f"{out} was not changed") from None
    robot = build_robot(draft0.spec().model_copy(update={"urdf": draft0.doc["urdf"]}), out.resolve())
    print(
        f"wrote {display_path(out)}: {robot.name}, {robot.nq} DOF, {robot.mass:.2f} kg, "
        f"leg {robot.leg_length * 1000:.0f} mm"
    )
    # the checks of `qpgait robot check` on what was written: a draft is only a start
    report = check_robot(robot)
    for line in report.warnings:
        print(f"  warning: {line}")
    if any("falls at home" in w for w in report.warnings):
        print(
            f"the draft does not stand at its home posture: edit home (and the soles) in {out} "
            "before walking it; `qpgait robot check` rechecks it"
        )
        return 1
    said = f"{len(report.warnings)} warning(s)" if report.warnings else "no warnings"
    print(f"{said}; `qpgait robot check {out}` shows the figures")
    return 0


def _cmd_check(argv: list[str]) -> int:
    from qpgait.robot.check import check_robot, check_spec, format_report
    from qpgait.robot.model import BUILTIN_ROBOTS, load_robot

    args = _check_parser().parse_args(argv)
    if args.spec in BUILTIN_ROBOTS:
        report = check_robot(load_robot(args.spec))
    else:
        if not Path(args.spec).is_file():
            raise InputError("robot spec file not found", source=args.spec)
        report = check_spec(args.spec)
    print(format_report(report, args.spec))
    return 0


def _cmd_robot(args: argparse.Namespace) -> int:
    words = list(args.words)
    if words and words[0] == "init":
        return _cmd_init(words[1:])
    if words and words[0] == "check":
        return _cmd_check(words[1:])
    if len(words) > 1:
        import difflib

        near = difflib.get_close_matches(words[0], ["init", "check"], n=1, cutoff=0.6)
        hint = f"; did you mean 'qpgait robot {near[0]}'?" if near else ""
        raise InputError(
            f"qpgait robot: {words[0]!r} is not a subcommand (init, check) and a robot NAME comes "
            f"alone: unexpected {' '.join(words[1:])!r}{hint} (robot NAME | init URDF | check SPEC)"
        )
    return _cmd_summary(words[0] if words else "paper24")


def add_commands(sub) -> None:
    """Register ``robot`` (summary, ``init``, ``check``) on the CLI's subparsers."""
    p = sub.add_parser(
        "robot",
        help="a robot's summary; robot init URDF drafts a spec; robot check SPEC checks one",
        description="qpgait robot [NAME]: print a robot's summary (built-in name or spec YAML, "
        "default paper24). qpgait robot init URDF [--out SPEC.yaml] [--name NAME]: draft a spec from "
        "a URDF. qpgait robot check SPEC: DOF, mass, leg length, soles, home CoM margin, warnings.",
    )
    p.add_argument("words", nargs=argparse.REMAINDER, help="NAME | init URDF [options] | check SPEC")
    p.set_defaults(func=_cmd_robot)
