"""The online walker in the loop with MuJoCo physics (``qpgait simulate --online``).

:func:`simulate_online` ticks a :class:`~qpgait.online.Walker` through a command script (the
``qpgait stream`` format, :mod:`qpgait.online.commands`) and, tick by tick, steps the MuJoCo model
of :func:`qpgait.sim.build_sim_model` with the walker's joint targets:

* **Clock.** Walker time is simulation time. The robot starts at rest in the walker's standing
  posture, its base placed by forward kinematics from the walker's stance foot, the floor at the
  soles, ``settle`` seconds before the walker's ``t = 0``. Each control period ``dt`` (5 ms) is
  ``dt / timestep`` physics steps (20 at 0.25 ms).
* **Pipeline.** The walker runs two ticks (10 ms at 5 ms) ahead of the physics: the
  servo targets of the period ``[t_k, t_k+1]`` are interpolated linearly between the tick targets
  at ``t_k`` and ``t_k+1``, and a tick's velocity and acceleration references are central
  differences, which need the posture of the tick after it.
* **Servos** as the offline replay's (:mod:`qpgait.sim.replay`): MuJoCo position actuators fed
  ``ctrl = q_ref + (kd / kp) q̇_ref + τ_ff / kp``, i.e. ``τ = τ_ff + kp (q_ref − q) + kd (q̇_ref − q̇)``.
* **Feedforward** (:class:`qpgait.sim.feedforward.TickFeedforward`, re-exported here), per
  tick, from the walker's own reference only: the base placed from the walker's stance foot,
  the free-flyer velocity and acceleration by central differences over the last three ticks,
  pinocchio's RNEA, and the contact wrenches of the soles on the floor balancing the base's six
  equations (split by the multibody ZMP in double support). The joint torques that remain are
  the feedforward.
* **Feedback** (:class:`qpgait.control.Controller`, its stabilizer on by default;
  ``--no-stabilizer`` for the open loop): once per control period the MuJoCo state becomes what
  a robot measures (:func:`measured_state`: base orientation and gyro, joints, foot forces), the
  controller's leg odometry estimates the divergent component of motion relative to the soles
  in contact, and the ZMP is moved by ``k`` times its error to the reference's, inside the soles,
  through the contact moments — joint torques ``−Jᵀ Δλ`` added to the feedforward. With the step
  adjustment (``step_adjustment``) it also moves the landing of the step under way through the
  walker's replanning (:meth:`~qpgait.online.Walker.retarget_landing`). ``push`` pushes the pelvis.

The result is a :class:`qpgait.sim.SimResult` with the offline replay's measures (upright or
fallen, distance and heading against the walker's footholds, drift, slip, centre of pressure,
tracking, torques; the ticks play the role of the knots), and under ``metrics["online"]`` the
distance and heading against the *commands*, the walker's IK error, and the wall time per tick of
the walker, the feedforward and the physics.
"""

from __future__ import annotations

import logging
import math
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np

from qpgait.control.controller import Controller, ControllerSettings, Reference
from qpgait.control.estimator import MeasuredState
from qpgait.control.step_adjust import StepAdjustSettings
from qpgait.errors import InputError
from qpgait.online.walker import latency_stats
from qpgait.sim.feedforward import TickFeedforward
from qpgait.sim.model import SIDES, ModelSettings, SimModel, build_sim_model, check_numbers, require_mujoco
from qpgait.sim.replay import PlantHooks
from qpgait.sim.stabilizer import StabilizerSettings

__all__ = ["OnlineSimSettings", "Push", "TickFeedforward", "measured_state", "simulate_online"]

log = logging.getLogger(__name__)
_clock = time.perf_counter


@dataclass(frozen=True)
class Push:
    """A push on the base (pelvis): a constant world force [N] (3,) from ``t`` [s] (walker time)
    for ``duration`` [s], applied at the base body's centre of mass."""

    force: tuple[float, float, float]
    t: float
    duration: float = 0.1

    def __post_init__(self) -> None:
        f = tuple(float(v) for v in self.force)
        if len(f) != 3 or not all(math.isfinite(v) for v in f):
            raise InputError(f"got {self.force!r}; must be 3 finite numbers [N]", field="push.force")
        object.__setattr__(self, "force", f)
        check_numbers(self, non_negative=("t",), positive=("duration",))


@dataclass(frozen=True)
class OnlineSimSettings:
    """Settings of the online walker in the loop with MuJoCo (SI units).

    Attributes:
        settle: time at rest in the standing posture before the walker's t = 0 [s].
        hold: time kept after the walk has come to rest (after the last command) [s]; with a
            ``duration`` in the command script, the script ends the stream instead.
        feedforward: add the per-tick inverse-dynamics torques to the servos.
        tilt_limit: fallen when the base's z axis is more than this from the walker's base z axis
            at the same instant [rad].
        height_ratio_limit: fallen when the base height above the floor drops under this fraction
            of the walker's base height [-].
        after_fall: simulated time kept after a fall [s].
        record_period: sample period of ``sim.csv`` [s].
        cop_period: sample period of the contacts' centre of pressure [s].
        jump_acceleration: a tick whose base reference accelerates faster than this [m/s²] is a
            jump of the walker's reference (its start: the CoM target starts at the pre-roll's
            offset), fed to the servos as a position step (no velocity reference, no inertial
            feedforward); g by default, against 1–2 m/s² when walking.
        model: how the robot becomes a MuJoCo model (timestep, integrator, gains rule, friction).
        walker: the walker's settings (control period, mode); default: the scenario's.
        stabilizer: the ankle strategy of the controller (``enabled=False``: open loop).
        step_adjustment: the controller's step adjustment (off by default).
        sole_polygon: the stabilizer's ZMP saturated at the soles in contact.
        push: a push on the pelvis (:class:`Push`), or None.
    """

    settle: float = 0.5
    hold: float = 1.0
    feedforward: bool = True
    tilt_limit: float = 0.5
    height_ratio_limit: float = 0.6
    after_fall: float = 0.5
    record_period: float = 0.01
    cop_period: float = 0.002
    jump_acceleration: float = 9.81
    model: ModelSettings = field(default_factory=ModelSettings)
    walker: Any = None
    stabilizer: StabilizerSettings = field(default_factory=StabilizerSettings)
    step_adjustment: StepAdjustSettings = field(default_factory=lambda: StepAdjustSettings(enabled=False))
    sole_polygon: bool = True
    push: Push | None = None

    def controller_settings(self) -> ControllerSettings:
        """The :class:`~qpgait.control.ControllerSettings` these settings make."""
        return ControllerSettings(
            stabilizer=self.stabilizer,
            step_adjustment=self.step_adjustment,
            feedforward=self.feedforward,
            sole_polygon=self.sole_polygon,
        )

    def __post_init__(self) -> None:
        check_numbers(self, non_negative=("settle", "hold", "after_fall"), positive=(
            "tilt_limit", "height_ratio_limit", "record_period", "cop_period", "jump_acceleration",
        ))  # fmt: skip


# ----------------------------------------------------------------------------------- the loop
class _FallenError(Exception):
    """Raised inside the command player to end the stream once a fall has been simulated (or
    the plant's :meth:`~qpgait.sim.PlantHooks.stop` asked for the end)."""


class _Physics:
    """The MuJoCo side of the loop: steps, records, the fall criteria."""

    def __init__(self, mujoco, sim: SimModel, settings: OnlineSimSettings, floor_z: float, data) -> None:
        self.mujoco, self.sim, self.settings, self.floor_z, self.data = mujoco, sim, settings, floor_z, data
        model = self.model = sim.model
        self.h = float(model.opt.timestep)
        self.a = sim.free_qpos_adr
        self.site_ids = [sim.sole_site[s] for s in SIDES] + [sim.foot_site[s] for s in SIDES]
        self.sole_ids = [sim.sole_site[s] for s in SIDES]
        self.foot_ids = [sim.foot_site[s] for s in SIDES]
        sole_geom = [int(model.geom(f"{s}_sole").id) for s in SIDES]
        self.sole_bits = {g: 1 << i for i, g in enumerate(sole_geom)}
        self.feet = np.array([model.geom_bodyid[g] for g in sole_geom])
        self.cop_every = max(1, int(round(settings.cop_period / self.h)))
        self.rec: dict[str, list] = {
            k: [] for k in ("t", "qpos", "q_ref", "sites", "sole_z", "foot_x", "tau", "base_plan", "z_plan")
        }
        self.cop: list[tuple] = []
        self.fall_index: int | None = None
        self.fall_reason = ""
        self.times_s: list[float] = []
        self.kp, self.kd = sim.gains.kp, sim.gains.kd
        self.controller: Controller | None = None  # set by simulate_online
        self.push = settings.push
        self._push_on = False
        self.plant = PlantHooks()  # set by simulate_online
        self.stopped = False  # the plant's stop hook ended the run

    @property
    def stabilizer(self):
        return self.controller.stabilizer

    def balance_torques(self, r: Reference) -> np.ndarray | None:
        """The controller's feedback torques for the period starting now, from the measured
        state (None: nothing to add)."""
        if r.balance is None or not self.stabilizer.settings.enabled:
            return None
        state = measured_state(self.mujoco, self.sim, self.data, r.t)
        return self.controller.feedback(self.plant.measure(len(self.rec["t"]), state), r)

    def apply_push(self, t: float) -> None:
        """The push's force on the base at time t [s] (on during ``[t_push, t_push + duration)``)."""
        p = self.push
        on = p is not None and p.t - 1e-12 <= t < p.t + p.duration - 1e-12
        if on != self._push_on:
            self.data.xfrc_applied[self.sim.base_body, :3] = p.force if on else 0.0
            self._push_on = on

    def ctrl(self, r: Reference, *, at_rest: bool = False) -> np.ndarray:
        """Position-actuator input of a reference: ``q + (kd/kp) q̇ + τ_ff / kp``."""
        c = r.q.copy() if at_rest else r.q + r.qd * (self.kd / self.kp)
        return c if r.tau is None else c + r.tau / self.kp

    def period(self, r0: Reference, r1: Reference, t0: float, n: int, *, hold: bool = False) -> None:
        """``n`` physics steps from time ``t0`` [s], the servo input linear from ``r0``'s to
        ``r1``'s over ``n`` steps (``hold``: ``r0`` held, at rest)."""
        mujoco, model, data, rec, a = self.mujoco, self.model, self.data, self.rec, self.a
        s = self.settings
        c0 = self.ctrl(r0, at_rest=hold)
        c1 = c0 if hold else self.ctrl(r1)
        every = self.stabilizer.settings.every_step and not hold
        extra = self.balance_torques(r0)
        p0, p1 = r0.T_world_base[:3, 3], r1.T_world_base[:3, 3]
        z0, z1 = r0.T_world_base[:3, 2], r1.T_world_base[:3, 2]
        w0 = _clock()
        for i in range(n):
            alpha = 0.0 if hold else i / n
            t = t0 + i * self.h
            qpos = data.qpos.copy()
            rec["t"].append(t)
            rec["qpos"].append(qpos)
            rec["q_ref"].append(r0.q if hold else (1 - alpha) * r0.q + alpha * r1.q)
            p_plan = (1 - alpha) * p0 + alpha * p1
            z_plan = (1 - alpha) * z0 + alpha * z1
            z_plan = z_plan / np.linalg.norm(z_plan)
            rec["base_plan"].append(p_plan)
            rec["z_plan"].append(z_plan)
            self.apply_push(t)
            if every and i:
                extra = self.balance_torques(r0)
            ctrl = (1 - alpha) * c0 + alpha * c1
            k = len(rec["t"]) - 1
            data.ctrl[self.sim.actuator] = self.plant.command(
                k, ctrl if extra is None else ctrl + extra / self.kp
            )
            self.plant.before_step(k, t, data)
            mujoco.mj_step(model, data)
            rec["sites"].append(data.site_xpos[self.site_ids].copy())
            rec["sole_z"].append(data.site_xmat[self.sole_ids, 8].copy())
            rec["foot_x"].append(data.site_xmat[self.foot_ids][:, [0, 3]].copy())
            rec["tau"].append(data.qfrc_actuator[self.sim.dof_adr].copy())
            if k % self.cop_every == 0:
                self.cop.append(
                    _centre_of_pressure(mujoco, model, data, self.feet, self.sole_bits, self.floor_z)
                )
            if self.fall_index is None:
                qw, qx, qy, qz = qpos[a + 3 : a + 7]
                z_now = (2 * (qx * qz + qw * qy), 2 * (qy * qz - qw * qx), 1 - 2 * (qx * qx + qy * qy))
                tilt = float(np.arccos(np.clip(np.dot(z_now, z_plan), -1.0, 1.0)))
                height, height_plan = qpos[a + 2] - self.floor_z, p_plan[2] - self.floor_z
                if tilt > s.tilt_limit:
                    self.fall_reason = f"trunk tilt {tilt:.2f} rad off the walker's > {s.tilt_limit:g} rad"
                elif height < s.height_ratio_limit * height_plan:
                    self.fall_reason = (
                        f"base height {height:.3f} m < {s.height_ratio_limit:g} x the walker's "
                        f"{height_plan:.3f} m"
                    )
                if self.fall_reason:
                    self.fall_index = k
                    log.info("fell at t = %.3f s: %s", t, self.fall_reason)
            elif t >= rec["t"][self.fall_index] + s.after_fall:
                self.times_s.append(_clock() - w0)
                raise _FallenError
            if not np.all(np.isfinite(data.qpos)):
                log.warning("the simulation diverged at t = %.3f s (non-finite state)", t)
                if self.fall_index is None:
                    self.fall_index, self.fall_reason = k, "the simulation diverged (non-finite state)"
                self.times_s.append(_clock() - w0)
                raise _FallenError
            if self.fall_index is None and not hold and self.plant.stop(t):
                self.stopped = True
                self.times_s.append(_clock() - w0)
                raise _FallenError
        self.times_s.append(_clock() - w0)


def measured_state(mujoco, sim: SimModel, data, t: float) -> MeasuredState:
    """What a robot measures, from the MuJoCo state: the base orientation and gyro, the joints,
    the vertical force under each foot (:class:`~qpgait.control.estimator.MeasuredState`)."""
    a, d = sim.free_qpos_adr, sim.free_dof_adr
    mujoco.mj_rnePostConstraint(sim.model, data)
    force = {}
    for side in SIDES:
        body = int(sim.model.geom_bodyid[int(sim.model.geom(f"{side}_sole").id)])
        force[side] = float(data.cfrc_ext[body][5])
    return MeasuredState(
        t,
        data.qpos[a + 3 : a + 7].copy(),
        data.qvel[d + 3 : d + 6].copy(),
        data.qpos[sim.qpos_adr].copy(),
        data.qvel[sim.dof_adr].copy(),
        force,
    )


def _centre_of_pressure(mujoco, model, data, feet, sole_bits, floor_z):
    from qpgait.sim.replay import centre_of_pressure as cop

    return cop(mujoco, model, data, feet, sole_bits, floor_z)


def simulate_online(
    scenario,
    commands,
    settings: OnlineSimSettings | None = None,
    *,
    sim_model: SimModel | None = None,
    plant: PlantHooks | None = None,
):
    """Run the scenario's online walker on ``commands`` in the loop with MuJoCo physics.

    Args:
        scenario: a scenario YAML path or a :class:`~qpgait.scenario.Scenario` (robot, tasks,
            gait timing, preview control, solver).
        commands: a command file path (YAML/CSV, :func:`~qpgait.online.commands.load_commands`)
            or a :class:`~qpgait.online.commands.CommandScript`.
        settings: :class:`OnlineSimSettings`.
        sim_model: a MuJoCo model already built for the scenario's robot.
        plant: perturbations of the simulated robot and its sensors
            (:class:`qpgait.sim.PlantHooks`, the offline replay's: ``start`` with the robot at
            rest on the floor, ``command`` on the servo input of every physics step,
            ``before_step``, ``measure`` on what the controller measures each period, ``stop``).

    Returns:
        a :class:`qpgait.sim.SimResult` (``run_dir`` None; the ticks play the knots' part), whose
        ``metrics["online"]`` holds the command-relative measures and the per-tick wall times.

    Raises:
        MujocoMissingError: mujoco is not installed.
        InputError: a bad scenario or command file, a control period that is not a whole number
            of physics steps.
    """
    mujoco = require_mujoco()
    from qpgait.online import Walker
    from qpgait.online.commands import CommandScript, load_commands, play

    settings = settings or OnlineSimSettings()
    script = commands if isinstance(commands, CommandScript) else load_commands(commands)
    walker, setup = Walker.from_scenario(scenario, settings=settings.walker)
    robot = setup.robot
    sim = sim_model if sim_model is not None else build_sim_model(robot, settings.model)
    if tuple(sim.robot.joint_names) != tuple(robot.joint_names):
        raise InputError("the MuJoCo model is not of the scenario's robot", field="sim_model")
    h = float(sim.model.opt.timestep)
    n_sub = int(round(walker.dt / h))
    if n_sub < 1 or abs(n_sub * h - walker.dt) > 1e-9:
        raise InputError(
            f"the control period {walker.dt:g} s is not a whole number of physics steps of {h:g} s",
            field="timestep",
        )

    # at rest in the walker's standing posture, the base from its stance foot, the floor at the soles
    stance0 = walker._stance
    controller = Controller(
        walker, settings.controller_settings(), jump_acceleration=settings.jump_acceleration
    )
    ff = controller.feedforward
    q0 = walker.q0.copy()
    data = mujoco.MjData(sim.model)
    sim.set_state(data, ff.base_pose(q0, stance0), q0)
    floor_z = float(min(data.site_xpos[sim.sole_site[s]][2] for s in SIDES))
    sim.set_floor_height(floor_z)
    mujoco.mj_forward(sim.model, data)
    phys = _Physics(mujoco, sim, settings, floor_z, data)
    phys.controller = controller
    if plant is not None:
        phys.plant = plant
    phys.plant.start(sim, data, floor_z)

    refs: list[Reference] = []
    outputs: list = []
    rest = controller.track_rest()
    n = int(round(settings.settle / h))
    if n:
        phys.period(rest, rest, -n * h, n, hold=True)

    def on_tick(o) -> None:
        """A tick's posture: completes the previous tick's reference, which ends a period."""
        outputs.append(o)
        refs.append(controller.track(o))
        if len(refs) > 1:
            r0, r1 = refs[-2], refs[-1]
            phys.period(r0, r1, r0.t, n_sub)

    wall0 = _clock()
    fallen = False
    try:
        play(walker, script, settle=settings.hold, on_tick=on_tick)
        for _ in range(2):  # the pipeline's last two ticks: the walker stands on
            on_tick(walker.tick())
    except _FallenError:
        fallen = not phys.stopped
    wall = _clock() - wall0
    return _result(sim, settings, walker, setup, script, phys, refs, outputs, ff, wall, fallen)


def _result(sim, settings, walker, setup, script, phys: _Physics, refs, outputs, ff, wall, fallen):
    """The :class:`~qpgait.sim.SimResult` and its metrics (the offline replay's, plus ``online``)."""
    from qpgait.gait.footsteps import mean_heading
    from qpgait.sim.replay import SimResult, replay_metrics, tilt_from_vertical, z_axis
    from qpgait.walk import initial_footholds

    rec, a, robot = phys.rec, phys.a, sim.robot
    t = np.asarray(rec["t"])
    qpos = np.asarray(rec["qpos"])
    sites = np.asarray(rec["sites"])
    p_plan = np.asarray(rec["base_plan"])
    z_plan = np.asarray(rec["z_plan"])
    quat = qpos[:, a + 3 : a + 7].copy()
    p_base = qpos[:, a : a + 3].copy()
    cop = np.asarray(phys.cop, dtype=float).reshape(-1, 4)
    refs = [r for r in refs if r.t <= t[-1] + 1e-9]  # the ticks that were simulated
    knot_times = np.array([r.t for r in refs])
    left0, right0 = initial_footholds(robot, walker.q0)
    footholds = [left0, right0] + [step.swing_to for _, step in walker.log_steps]
    result = SimResult(
        robot=robot.name,
        run_dir=None,
        joint_names=tuple(robot.joint_names),
        t=t,
        p_world_base=p_base,
        quat_world_base=quat,
        q=qpos[:, sim.qpos_adr].copy(),
        q_ref=np.asarray(rec["q_ref"]),
        tau=np.asarray(rec["tau"]),
        p_world_sole={s: sites[:, i].copy() for i, s in enumerate(SIDES)},
        p_world_foot={s: sites[:, 2 + i].copy() for i, s in enumerate(SIDES)},
        tilt=tilt_from_vertical(quat),
        tilt_error=np.arccos(np.clip(np.einsum("ij,ij->i", z_axis(quat), z_plan), -1.0, 1.0)),
        height=p_base[:, 2] - phys.floor_z,
        height_planned=p_plan[:, 2] - phys.floor_z,
        p_world_base_planned=p_plan,
        knot_times=knot_times,
        footholds=[(f.side, f.x, f.y) for f in footholds],
        t_cop=t[:: phys.cop_every][: len(cop)],
        p_world_cop=cop[:, :2].copy(),
        force_z=cop[:, 2].copy(),
        soles_in_contact=cop[:, 3].copy(),
        metrics={},
    )
    run = SimpleNamespace(
        footholds=footholds,
        stance=[r.stance for r in refs],
        summary={"complete": True},
        robot_source=setup.robot_source or robot.name,
        run_dir=None,
    )
    motion = SimpleNamespace(T_base=np.array([r.T_world_base for r in refs]))
    replay_settings = SimpleNamespace(
        tilt_limit=settings.tilt_limit,
        height_ratio_limit=settings.height_ratio_limit,
        settle=settings.settle,
        hold=settings.hold,
        interpolation="linear",
        after_fall=settings.after_fall,
        record_period=settings.record_period,
        feedforward=False,
    )
    foot_x = np.asarray(rec["foot_x"])
    end = phys.fall_index + 1 if phys.fall_index is not None else len(t)
    m = replay_metrics(
        sim,
        run,
        motion,
        replay_settings,
        result,
        floor_z=phys.floor_z,
        fall_index=phys.fall_index,
        fall_reason=phys.fall_reason,
        end=end,
        foot_yaw=np.arctan2(foot_x[:, :, 1], foot_x[:, :, 0]),
        sole_tilt=np.arccos(np.clip(np.asarray(rec["sole_z"]), -1.0, 1.0)),
        wall_time=wall,
    )
    m["run_dir"] = None
    m["scenario"] = setup.name
    m["settings"].update(
        {
            "interpolation": "linear between ticks",
            "feedforward": settings.feedforward,
            "feedforward_source": "per tick: RNEA of the walker's reference (central differences), "
            "contact split by the multibody ZMP"
            if settings.feedforward
            else None,
            "pipeline_ticks": 2,
            "dt_s": walker.dt,
            "walker_mode": walker.settings.mode,
        }
    )
    heading0 = mean_heading(left0.yaw, right0.yaw)
    m["online"] = _online_metrics(walker, script, outputs, ff, phys, result, m, end, fallen, heading0)
    result.metrics = m
    return result


def _command_displacement(script, walker, t_from: float, t_to: float) -> tuple[np.ndarray, float]:
    """Midline displacement [m] (2,) and heading change [rad] the velocity commands ask for
    between walker times ``t_from`` and ``t_to`` [s], in the standing feet's walking frame: the
    commands integrated every control period, each clamped to the walker's per-step limits, none
    after a stop."""
    lim, T, dt = walker.plan.limits, walker.params.step_period, walker.dt
    theta, p, vel = 0.0, np.zeros(2), (0.0, 0.0, 0.0)
    events = deque(script.events)
    for i in range(max(0, int(round((t_to - t_from) / dt)))):
        t = t_from + (i + 0.5) * dt
        while events and events[0].t <= t:
            e = events.popleft()
            if e.velocity is not None:
                vel = e.velocity
            if e.stop:  # a stop asks for no more motion, whatever velocity was last commanded
                vel = (0.0, 0.0, 0.0)
        vx = float(np.clip(vel[0], -lim.step_length / T, lim.step_length / T))
        vy = float(np.clip(vel[1], -lim.lateral / T, lim.lateral / T))
        w = float(np.clip(vel[2], -lim.yaw / T, lim.yaw / T))
        mid = theta + 0.5 * w * dt
        p += dt * np.array([math.cos(mid) * vx - math.sin(mid) * vy, math.sin(mid) * vx + math.cos(mid) * vy])
        theta += w * dt
    return p, theta


def _online_metrics(
    walker, script, outputs, ff, phys, result, m, end, fallen, heading0: float
) -> dict[str, Any]:
    """Distance and heading against the commands (from the standing feet's heading ``heading0``
    [rad]), the walker's IK, the wall time per tick."""
    steps = [s for _, s in walker.log_steps]
    errors = [o.error_m for o in outputs if math.isfinite(o.error_m)]
    out: dict[str, Any] = {
        "ticks": len(outputs),
        "steps": len(steps),
        "stream_s": float(outputs[-1].t) if outputs else 0.0,
        "at_rest_at_end": bool(outputs and not walker.walking),
        "stopped_by_fall": fallen,
        "ik_error_max_m": max(errors, default=None),
        "ik_tolerance_m": float(walker.settings.tolerance_m),
        "ik_updates_per_tick": float(np.mean([o.updates for o in outputs])) if outputs else None,
        "replans": len(walker.replan_times_s),
        "reference_jumps": ff.jumps,
        "distance_commanded_m": None,
        "heading_commanded_rad": None,
    }
    if steps:
        t_from, t_to = steps[0].t_start, steps[-1].t_start
        d_cmd, yaw_cmd = _command_displacement(script, walker, t_from, t_to)
        c, s = math.cos(heading0), math.sin(heading0)
        d_world = np.array([c * d_cmd[0] - s * d_cmd[1], s * d_cmd[0] + c * d_cmd[1]])
        mid = 0.5 * (result.p_world_foot["left"][:, :2] + result.p_world_foot["right"][:, :2])
        d_sim = mid[end - 1] - mid[0]
        L = float(np.linalg.norm(d_world))
        yaw_sim = m["heading_planned_rad"] + m["heading_error_rad"]
        out.update(
            {
                "command_window_s": [float(t_from), float(t_to)],
                "distance_commanded_m": [float(d_world[0]), float(d_world[1])],
                "distance_commanded_ratio": float(d_sim @ d_world / L**2) if L > 1e-3 else None,
                "position_error_vs_command_m": float(np.linalg.norm(d_sim - d_world)),
                "heading_commanded_rad": float(yaw_cmd),
                "heading_walked_rad": float(yaw_sim),
                "heading_error_vs_command_rad": float(yaw_sim - yaw_cmd),
            }
        )
    out.update(phys.controller.summary())
    both = [o.elapsed_s + f for o, f in zip(outputs, ff.times_s[-len(outputs) :])] if outputs else []
    out["timing"] = {
        "walker_tick": latency_stats([o.elapsed_s for o in outputs]),
        "feedforward_tick": latency_stats(ff.times_s),
        "walker_plus_feedforward_tick": latency_stats(both),
        "physics_tick": latency_stats(phys.times_s[1:]),
        "replan": latency_stats(walker.replan_times_s),
    }
    return out


def write_online_outputs(result, out_dir, *, figures: bool = True) -> list[Path]:
    """``sim.json``, ``sim.csv`` and ``sim.png`` of an online simulation, as the offline replay's
    (:func:`qpgait.sim.write_sim_outputs`; ``out_dir`` a path or an opened
    :class:`~qpgait.outdir.OutputDir`)."""
    from qpgait.sim.outputs import write_sim_outputs

    return write_sim_outputs(
        result, out_dir, figures=figures, record_period=result.metrics["settings"]["record_period_s"]
    )
