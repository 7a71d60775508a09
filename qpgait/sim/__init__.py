"""Replay a solved run in MuJoCo, open loop (or closed by the balance stabilizer of
:mod:`qpgait.sim.stabilizer`), and check that the walk is dynamically sound.

``simulate_run(run_dir)`` reads a run directory written by ``qpgait run``, converts the run's
robot into a MuJoCo model (:func:`build_sim_model`: MuJoCo's own URDF importer, a free-floating
base, a floor, one contact box per sole, joint position servos with gains from the robot's mass
and size and the URDF's effort limits), plays the knots' joint trajectory through the servos and
measures whether the robot stays upright, how far it walks against the plan, its drift and its
feet's slip. ``write_sim_outputs(result, out_dir)`` writes ``sim.json``, ``sim.csv`` and
``sim.png``. Needs the ``mujoco`` package (``pip install "qpgait[sim]"``); importing this package
does not.

Example::

    from qpgait.sim import simulate_run, write_sim_outputs
    result = simulate_run("runs/paper24-qp-fjacobian")
    print(result.upright, result.metrics["distance_ratio"])
    write_sim_outputs(result, "runs/paper24-qp-fjacobian")
"""

from __future__ import annotations

from qpgait.sim.compliance import compensated_targets, static_torques
from qpgait.sim.gains import ServoGains, joint_loads, servo_gains
from qpgait.sim.model import (
    MUJOCO_HINT,
    ModelSettings,
    MujocoMissingError,
    SimModel,
    SoleBox,
    build_sim_model,
    require_mujoco,
    sole_geometry,
)
from qpgait.sim.outputs import SIM_CSV, SIM_JSON, SIM_PNG, plot_sim, write_sim_outputs
from qpgait.sim.replay import PlantHooks, SimResult, SimSettings, joint_targets, replay, simulate_run
from qpgait.sim.stabilizer import DcmStabilizer, StabilizerSettings

__all__ = [
    "MUJOCO_HINT",
    "SIM_CSV",
    "SIM_JSON",
    "SIM_PNG",
    "DcmStabilizer",
    "ModelSettings",
    "PlantHooks",
    "MujocoMissingError",
    "ServoGains",
    "SimModel",
    "SimResult",
    "SimSettings",
    "SoleBox",
    "StabilizerSettings",
    "build_sim_model",
    "compensated_targets",
    "joint_loads",
    "joint_targets",
    "plot_sim",
    "replay",
    "require_mujoco",
    "servo_gains",
    "simulate_run",
    "sole_geometry",
    "static_torques",
    "write_sim_outputs",
]
