"""``qpgait simulate RUN``: replay a solved run in MuJoCo, print a verdict, write sim.json/csv/png.

The verdict is ``UPRIGHT``, ``UPRIGHT, marginal (...)`` (servos sat on their effort limits: the
replay stood, with little to spare) or ``FALLEN at t = ... (...)``, then the distance, tilt and slip.

Exit status: 0 the robot stayed upright (marginal included); 1 it fell (everything is still
written); 2 bad input
(including ``--timestep`` outside 0.1 to 0.6 ms, ``--settle`` / ``--hold`` outside 0 to 60 s: the
settings' own checks, :mod:`qpgait.sim.model`) or MuJoCo not installed (handled by
:func:`qpgait.cli.main`: one line on stderr); 3 an internal failure, such as MuJoCo rejecting the
model qpgait built of a robot whose URDF it compiles (:class:`~qpgait.sim.model.SimModelError`):
one line on stderr, no ``sim.json`` (a fall always writes one).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from qpgait.display import display_path
from qpgait.errors import InputError, as_option
from qpgait.sim.model import MAX_DURATION, TIMESTEP_RANGE

EXIT_UPRIGHT, EXIT_FALLEN = 0, 1


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``simulate`` on the ``qpgait`` sub-command parser."""
    p = sub.add_parser(
        "simulate",
        help="replay a solved run in MuJoCo (open loop) and check that the robot stays upright",
        description="Replay the joint trajectory of RUN (a directory written by 'qpgait run') open loop "
        "in MuJoCo: free-floating base on a floor, the soles as contact boxes, joint position servos "
        "with the URDF's effort limits. Writes sim.json (upright or fallen and when, tilt, distance "
        "walked vs planned, drift, foot slip), sim.csv and sim.png. Exit status: 0 upright, 1 fallen, "
        '2 bad input or MuJoCo not installed (pip install "qpgait[sim]"), 3 an internal failure.',
    )
    p.add_argument("run_dir", metavar="RUN", help="run directory written by 'qpgait run'")
    p.add_argument(
        "--out",
        metavar="DIR",
        help="output directory (default: RUN; with --online: runs/<scenario>-sim-online)",
    )
    p.add_argument(
        "--settle",
        type=float,
        metavar="S",
        default=None,
        help=f"time the first posture is held first [s] (0.5; 0 to {MAX_DURATION:g})",
    )
    p.add_argument(
        "--hold",
        type=float,
        metavar="S",
        default=None,
        help=f"time the last posture is held [s] (1.0; 0 to {MAX_DURATION:g})",
    )
    p.add_argument(
        "--timestep",
        type=float,
        metavar="S",
        default=None,
        help=f"simulation step [s] (0.00025; {TIMESTEP_RANGE[0]:g} to {TIMESTEP_RANGE[1]:g})",
    )
    p.add_argument(
        "--stiffness-bound",
        type=float,
        metavar="K",
        default=None,
        help="cap every servo's stiffness at K x mass x leg length [N m/rad per kg m] (e.g. 200), "
        "with kd = 20 ms x kp (softer position servos than the default gains rule)",
    )
    p.add_argument(
        "--compliance-compensation",
        action="store_true",
        help="with --no-feedforward: move each servo's target by its static deflection under the "
        "plan's quasi-static joint torques (tau_static / kp; docs/simulate.md), as position-"
        "controlled humanoids compensate their joints' sag",
    )
    p.add_argument("--no-figures", action="store_true", help="do not draw sim.png")
    p.add_argument(
        "--no-feedforward",
        action="store_true",
        help="servos without the run's inverse-dynamics torques (torques.csv) fed forward",
    )
    p.add_argument(
        "--stabilizer",
        action="store_true",
        help="close the loop with the balance stabilizer (DCM feedback on the contact moments; "
        "the default with --online); without it the run is replayed open loop",
    )
    p.set_defaults(func=cmd_simulate)
    from qpgait.online.sim_cli import add_online_arguments  # --online: the online walker in the loop

    add_online_arguments(p)


def _settings(args: argparse.Namespace):
    from dataclasses import replace

    from qpgait.sim import ModelSettings, SimSettings

    model_changes = {
        k: getattr(args, k) for k in ("timestep", "stiffness_bound") if getattr(args, k, None) is not None
    }
    try:
        model = ModelSettings(**model_changes)
    except InputError as exc:  # named by the option, not the settings field
        raise as_option(exc) from None
    compensation = "static" if getattr(args, "compliance_compensation", False) else "none"
    if compensation != "none" and not getattr(args, "no_feedforward", False):
        raise InputError(
            "--compliance-compensation replaces the torque feedforward: give --no-feedforward too",
            field="--compliance-compensation",
        )
    settings = SimSettings(
        model=model,
        feedforward=not getattr(args, "no_feedforward", False),
        compliance_compensation=compensation,
    )
    if getattr(args, "stabilizer", False):
        from qpgait.sim.stabilizer import StabilizerSettings

        settings = replace(settings, stabilizer=StabilizerSettings())
    changes = {k: getattr(args, k) for k in ("settle", "hold") if getattr(args, k) is not None}
    return replace(settings, **changes) if changes else settings


def _out_dir(args: argparse.Namespace):
    """The output directory (checked before any work: see :class:`qpgait.outdir.OutputDir`)."""
    from qpgait.outdir import OutputDir
    from qpgait.sim.outputs import SIM_FILES

    out = Path(args.out) if args.out else Path(args.run_dir)
    own_run = out.is_dir() and os.path.samefile(out, args.run_dir)  # the run read (checked by the replay)
    return OutputDir(out, replaces=SIM_FILES, foreign_ok=own_run)


#: a replay whose servos sat on their effort limit this fraction of the time or more says so (an
#: upright one is then called marginal)
SATURATION_MARGINAL = 0.01
#: time steps above this [s] are the ones a saturated servo loop may be an artefact of
SHORT_TIMESTEP = 2.5e-4


def _shorter_step_advice(m: dict) -> str:
    """``: try a shorter --timestep (0.0002)`` where that can help: a servo saturated although the
    plan needs well under its limits, at a time step above :data:`SHORT_TIMESTEP`."""
    planned_ratio = m.get("planned_torque_limit_ratio_max")
    step = m.get("timestep_s")
    if not (isinstance(planned_ratio, (int, float)) and planned_ratio < 0.9):
        return ""
    needs = f", where the plan needs at most {planned_ratio:.2f}x the limits"
    if isinstance(step, (int, float)) and step <= SHORT_TIMESTEP:
        return needs
    return needs + ": try a shorter --timestep (0.0002)"


def _saturation(m: dict) -> str:
    joint = m.get("torque_limit_ratio_max_joint", "?")
    own = m.get("torque_saturated_joint_fraction")
    own_txt = f" ({100 * own:.0f} % for it)" if isinstance(own, (int, float)) and own > 0 else ""
    return (
        f"a servo on its effort limit {100 * m['torque_saturated_fraction']:.0f} % of the time, the worst "
        f"{joint}{own_txt}"
    )


def fall_head(m: dict) -> str:
    """``UPRIGHT`` (``UPRIGHT, marginal (...)`` when servos saturated), or ``FALLEN at t = … s
    (why)`` naming the servo longest on its effort limit.

    A servo saturated although the plan needs well under its limit
    (``planned_torque_limit_ratio_max``, from the run's ``summary.json``) points at the
    simulation's time step (the stiff servo loop resolved too coarsely), and the line says so
    when the step is above :data:`SHORT_TIMESTEP`.
    """
    saturated = m.get("torque_saturated_fraction") or 0.0
    if m["upright"]:
        if saturated < SATURATION_MARGINAL:
            return "UPRIGHT"
        track = m.get("joint_tracking_error_max_rad")
        track_txt = f", joint tracking error up to {1e3 * track:.0f} mrad" if track else ""
        return f"UPRIGHT, marginal ({_saturation(m)}{track_txt}{_shorter_step_advice(m)})"
    head = f"FALLEN at t = {m['fall_time_s']:.2f} s ({m['fall_reason']}"
    if saturated >= SATURATION_MARGINAL:
        head += f"; {_saturation(m)}{_shorter_step_advice(m)}"
    return head + ")"


def verdict_line(metrics: dict, out: Path) -> str:
    """One line: upright or fallen, distance walked against the plan, tilt, slip, where the files are."""
    m = metrics
    head = fall_head(m)
    ratio = m["distance_ratio"]
    px, py = m["distance_planned_m"]
    planned = (px * px + py * py) ** 0.5
    if ratio is not None:
        walk = (
            f"walked {ratio * planned:.3f} of {planned:.3f} m ({100 * ratio:.1f} %), "
            f"lateral drift {1e3 * m['lateral_drift_m']:+.1f} mm"
        )
    else:
        walk = f"no displacement planned, drifted {1e3 * m['lateral_drift_m']:.1f} mm"
    # a base link whose z axis is not up (the planned base itself tilted: e.g. a root +y up) has
    # its tilt from the vertical meaningless: then the tilt off the plan
    if (m.get("planned_tilt_max_rad") or 0.0) > 0.5:
        tilt = f"max trunk tilt off the plan {m['tilt_error_max_rad']:.3f} rad"
    else:
        tilt = f"max trunk tilt {m['tilt_max_rad']:.3f} rad"
    partial = ""
    solved, planned_knots = m.get("run_knots_solved"), m.get("run_knots_planned")
    if isinstance(solved, int) and isinstance(planned_knots, int) and solved < planned_knots:
        partial = (
            f"; the run stopped after {solved} of {planned_knots} knots "
            f"({m.get('run_stopped') or 'incomplete'}): only those were replayed, then the last posture held"
        )
    return (
        f"{head}: {m['robot']} in MuJoCo {m['versions']['mujoco']}: {walk}, {tilt}, "
        f"foot slip {1e3 * m['foot_slip_max_m']:.1f} mm{partial}; results in {display_path(out)}"
    )


def cmd_simulate(args: argparse.Namespace) -> int:
    """Run ``qpgait simulate``; returns the exit status."""
    from qpgait.sim import require_mujoco, simulate_run, write_sim_outputs

    require_mujoco()
    settings = _settings(args)
    if not Path(args.run_dir).is_dir():
        raise InputError("run directory not found", source=args.run_dir)
    out = _out_dir(args)
    with out:
        result = simulate_run(args.run_dir, settings)
        write_sim_outputs(result, out, figures=not args.no_figures, record_period=settings.record_period)
    line = verdict_line(result.metrics, out.path)
    if not result.upright and not settings.stabilizer.enabled:
        line += (
            "; this was the plan replayed open loop: --stabilizer closes a balance loop (DCM feedback "
            "on the contact moments) around it"
        )
    print(line)
    return EXIT_UPRIGHT if result.upright else EXIT_FALLEN
