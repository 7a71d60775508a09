"""Draft, check, walk and replay the robots of the zoo, as a new user would, and print the table.

    python examples/zoo/walk_zoo.py [NAME ...] [--out /tmp/zoo] [--no-sim]

For each ``examples/zoo/<name>/<name>.urdf``: ``qpgait robot init`` (unedited draft),
``qpgait robot check``, ``qpgait run`` of a 5-step walk scaled to the leg as
``examples/scenarios`` does (step 0.18 × leg, lift 0.05 × leg, durations × √(leg / 0.281 m),
knots × leg / 0.281 m, hold knots half a knot inside the double support) and
``qpgait simulate`` of that run. Prints one Markdown row per robot (the table of
docs/robots.md). Run from the repository root; tests/test_zoo.py uses ``walk``.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

ZOO = Path(__file__).resolve().parent


@dataclass
class Outcome:
    """What happened to one robot: exit codes and the lines that say why."""

    name: str
    init_rc: int = -1
    init_out: str = ""
    check_rc: int = -1
    dof: int | None = None
    leg: float | None = None
    run_rc: int = -1
    summary: dict = field(default_factory=dict)
    sim_rc: int = -1
    sim: dict = field(default_factory=dict)

    @property
    def refused(self) -> bool:
        return self.init_rc == 2 or self.check_rc == 2

    @property
    def reason(self) -> str:
        """The refusal's one line (the last line of init's output that says ``error``)."""
        lines = [ln for ln in self.init_out.splitlines() if ln.startswith("qpgait: error:")]
        if not lines:
            return ""
        said = lines[-1].removeprefix("qpgait: error:").strip()
        return said.split(".urdf: ", 1)[-1]  # without the file's path

    @property
    def walks(self) -> bool:
        s = self.summary
        return self.run_rc == 0 and s.get("failed_knots") == [] and bool(s.get("balanced", True))

    @property
    def upright(self) -> bool:
        return self.sim_rc == 0


def urdfs() -> list[Path]:
    """The zoo's URDFs, one per robot folder."""
    return sorted(p / f"{p.name}.urdf" for p in ZOO.iterdir() if (p / f"{p.name}.urdf").is_file())


def scenario(spec: Path, leg: float, steps: int = 5) -> dict:
    """The walk of ``examples/scenarios`` for a drafted robot with leg ``leg`` [m]."""
    k = leg / 0.281
    single, double, knots = round(0.42 * math.sqrt(k), 3), round(0.12 * math.sqrt(k), 3), round(27 * k)
    # the holds stay inside the double support with half a knot to spare: the planner's bound
    # (hold_knots <= half the double support / knot spacing) is exactly 3 at 27 knots, and rounding
    # the scaled 3 x leg / 0.281 m alone crossed it (the swing foot jumped at its first moving knot)
    hold = max(1, math.floor(0.5 * double * knots / (single + double) - 0.5))
    return {
        "name": f"{spec.stem}_walk",
        "robot": str(spec),
        "gait": {
            "steps": steps,
            "step_length": round(0.18 * leg, 4),
            "lift": round(0.05 * leg, 4),
            "single_support": single,
            "double_support": double,
            "knots_per_step": knots,
            "hold_knots": hold,
        },
    }


def _cli(argv: list[str]) -> tuple[int, str]:
    from qpgait.cli import main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(buf):
        try:
            rc = main(argv)
        except SystemExit as exc:
            rc = exc.code if isinstance(exc.code, int) else 1
    return int(rc or 0), buf.getvalue()


def walk(urdf: Path, out: Path, *, simulate: bool = True) -> Outcome:
    """Draft, check, walk and replay one robot under ``out``."""
    import yaml

    import qpgait

    name = urdf.stem
    folder = out / name
    folder.mkdir(parents=True, exist_ok=True)
    spec = folder / f"{name}.yaml"
    o = Outcome(name)
    o.init_rc, o.init_out = _cli(["robot", "init", str(urdf), "--out", str(spec), "--name", name, "--force"])
    if o.init_rc == 2 or not spec.is_file():
        return o
    o.check_rc, _ = _cli(["robot", "check", str(spec)])
    if o.check_rc == 2:
        return o
    robot = qpgait.load_robot(str(spec))
    o.dof, o.leg = robot.nq, robot.leg_length
    scen = folder / "walk.yaml"
    scen.write_text(yaml.safe_dump(scenario(spec, robot.leg_length)), encoding="utf-8")
    run_dir = folder / "run"
    o.run_rc, _ = _cli(["run", str(scen), "--out", str(run_dir), "--no-figures"])
    if o.run_rc == 2:  # refused (bad input): a summary.json there is a previous run's, not this one's
        return o
    if (run_dir / "summary.json").is_file():
        o.summary = json.loads((run_dir / "summary.json").read_text())
    if simulate and (run_dir / "summary.json").is_file():
        o.sim_rc, _ = _cli(["simulate", str(run_dir), "--no-figures"])
        if (run_dir / "sim.json").is_file():
            o.sim = json.loads((run_dir / "sim.json").read_text())
    return o


def row(o: Outcome) -> str:
    """One Markdown row: robot, DOF, what the draft found, the walk, MuJoCo."""
    if o.refused:
        return f"| {o.name} | – | refused: {o.reason} | – | – |"
    s = o.summary
    failed = len(s.get("failed_knots") or [])
    walk_text = (
        f"{s.get('knots', '?')} knots, {failed} failed, "
        + ("balanced" if s.get("balanced", True) else "not balanced")
        if s
        else f"exit {o.run_rc}"
    )
    if s and not o.walks:
        first = next((d for d in s.get("verdict_details", []) if d.startswith("joint on its limit")), "")
        if first:
            walk_text += f" ({first.split(': ', 1)[1].split(';')[0]})"
    sim_text = "upright" if o.sim_rc == 0 else ("fallen" if o.sim_rc == 1 else f"exit {o.sim_rc}")
    leg = f", leg {o.leg * 1000:.0f} mm" if o.leg else ""
    return f"| {o.name} | {o.dof} | drafted (init exit {o.init_rc}){leg} | {walk_text} | {sim_text} |"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*")
    parser.add_argument("--out", default="/tmp/zoo")
    parser.add_argument("--no-sim", action="store_true")
    args = parser.parse_args(argv)
    print("| robot | DOF | the draft | the walk (5 steps) | MuJoCo |\n|---|---|---|---|---|")
    for urdf in urdfs():
        if args.names and urdf.stem not in args.names:
            continue
        o = walk(urdf, Path(args.out), simulate=not args.no_sim)
        print(row(o), flush=True)
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ZOO.parents[1]))
    raise SystemExit(main())
