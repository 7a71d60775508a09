"""Open-loop replay of a solved run in MuJoCo, and what it measures.

The knots' joint positions (``joints.csv``) are interpolated in time — a cubic spline with zero
velocity at the first and last knot (``interpolation="cubic"``), or PCHIP (``"pchip"``) — and
tracked by the joint servos with their velocity reference and, when the run has them
(``torques.csv``, written by ``qpgait run``'s balance analysis), the inverse-dynamics torques of
the planned motion fed forward: ``ctrl = q_ref + (kd / kp) q̇_ref + τ_ff / kp`` on a MuJoCo
position actuator gives ``τ = τ_ff + kp (q_ref − q) + kd (q̇_ref − q̇)``, clipped at the URDF's
effort limit. Without the feedforward the servos must deflect to produce every torque of the walk
(up to 10 mrad at the gains' rule), which lags the weight transfers by ~20 ms: on the G1 the
multibody ZMP then trails the plan by 25 mm and its 60 mm sole rolls. Without the feedforward,
``compliance_compensation="static"`` moves the targets by the servos' static deflection under the
plan's quasi-static torques instead (:mod:`qpgait.sim.compliance`: what a position-controlled
robot that knows its joints' stiffness does). No balance feedback either way: whether the robot
stays up is the plan's dynamic soundness.

Timeline, on the plan's clock (``t`` of ``joints.csv``; sim.csv uses the same clock): the robot
starts at rest in the first knot's posture, its base placed by stance-rooted forward kinematics
(:func:`qpgait.viewer.motion.compute_motion`) and the floor at the first stance sole, at
``t_first − settle``; it holds that posture until ``t_first``, plays the knots until ``t_last``,
and holds the last posture for ``hold`` seconds. It stops ``after_fall`` seconds after a fall.
"""

from __future__ import annotations

import logging
import time as _time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from qpgait.errors import InputError
from qpgait.sim.model import SIDES, ModelSettings, SimModel, build_sim_model, check_numbers, require_mujoco
from qpgait.sim.stabilizer import DcmStabilizer, StabilizerSettings, measured_feet

log = logging.getLogger(__name__)

INTERPOLATIONS = ("cubic", "pchip")
COP_EDGE = 0.002
"""A centre of pressure closer than this to its sole's edge [m] has the foot on its edge (rolling)."""
CONTACT_SETTLE = 0.05
"""The first this many seconds of the settle [s] are not in the centre-of-pressure figures: the soles
take the robot's weight then (a sole 0.3 mm lower than the other touches first)."""


@dataclass(frozen=True)
class SimSettings:
    """Replay settings (SI units).

    Attributes:
        settle: time the first posture is held before the first knot [s].
        hold: time the last posture is held after the last knot [s].
        interpolation: ``cubic`` (C², zero end velocities) or ``pchip`` (C¹, no overshoot).
        tilt_limit: fallen when the base's z axis is more than this away from the planned base's
            z axis at the same instant [rad] (the plan keeps a walking trunk upright, so this is
            its tilt from the vertical; a plan that bends the trunk on purpose is not a fall).
        height_ratio_limit: fallen when the base's height above the floor drops under this
            fraction of the planned height at the same instant [-].
        after_fall: simulated time kept after a fall [s].
        record_period: sample period of ``sim.csv`` [s].
        cop_period: sample period of the contacts' centre of pressure [s].
        model: how the robot becomes a MuJoCo model.
        feedforward: add the run's inverse-dynamics torques (``torques.csv``) to the servos.
        stabilizer: the balance stabilizer (:mod:`qpgait.sim.stabilizer`); off by default: the
            replay checks the plan open loop (``qpgait simulate --stabilizer`` turns it on).
        control_period: the stabilizer's period [s] (a whole number of physics steps).
        compliance_compensation: ``none``, or ``static``: each servo's target moved by its static
            deflection ``τ_static / kp`` under the plan's quasi-static torques
            (:mod:`qpgait.sim.compliance`), so that position servos without feedforward hold the
            planned posture under the robot's weight; needs ``feedforward`` off (the feedforward
            already carries those torques).
    """

    settle: float = 0.5
    hold: float = 1.0
    interpolation: str = "cubic"
    tilt_limit: float = 0.5
    height_ratio_limit: float = 0.6
    after_fall: float = 0.5
    record_period: float = 0.01
    cop_period: float = 0.002
    model: ModelSettings = field(default_factory=ModelSettings)
    feedforward: bool = True
    stabilizer: StabilizerSettings = field(default_factory=lambda: StabilizerSettings(enabled=False))
    control_period: float = 0.005
    compliance_compensation: str = "none"

    def __post_init__(self) -> None:
        positive = ("tilt_limit", "height_ratio_limit", "record_period", "cop_period", "control_period")
        check_numbers(self, non_negative=("settle", "hold", "after_fall"), positive=positive)
        if self.interpolation not in INTERPOLATIONS:
            raise InputError(
                f"got {self.interpolation!r}; allowed: {', '.join(INTERPOLATIONS)}", field="interpolation"
            )
        from qpgait.sim.compliance import COMPENSATIONS

        if self.compliance_compensation not in COMPENSATIONS:
            raise InputError(
                f"got {self.compliance_compensation!r}; allowed: {', '.join(COMPENSATIONS)}",
                field="compliance_compensation",
            )
        if self.compliance_compensation != "none" and self.feedforward:
            raise InputError(
                "compliance compensation replaces the torque feedforward (both would carry the "
                "robot's weight twice): turn the feedforward off (--no-feedforward)",
                field="compliance_compensation",
            )


@dataclass
class SimResult:
    """What one replay did and measured.

    Time series (``n`` samples, one per simulation step, plan clock): ``t`` [s], ``p_world_base``
    (n, 3) [m], ``quat_world_base`` (n, 4) (w, x, y, z), ``q`` (n, nq) and ``q_ref`` (n, nq) [rad]
    in robot joint order, ``tau`` (n, nq) [N·m], ``p_world_sole`` / ``p_world_foot`` side → (n, 3)
    [m], ``tilt`` (n,) [rad] from the vertical, ``tilt_error`` (n,) [rad] from the planned base's
    z axis, ``height`` and ``height_planned`` (n,) [m above the floor],
    ``p_world_base_planned`` (n, 3) [m]. Every ``cop_period``: ``t_cop`` [s], ``p_world_cop``
    (m, 2) [m] the centre of pressure of the floor contacts (NaN without contact), ``force_z``
    (m,) [N] their vertical force, ``soles_in_contact`` (m,) (1 left, 2 right, 3 both, 0 none).

    ``metrics`` is the measured summary (the body of ``sim.json``); ``upright`` and ``fall_time``
    are its verdict.
    """

    robot: str
    run_dir: Path | None
    joint_names: tuple[str, ...]
    t: np.ndarray
    p_world_base: np.ndarray
    quat_world_base: np.ndarray
    q: np.ndarray
    q_ref: np.ndarray
    tau: np.ndarray
    p_world_sole: dict[str, np.ndarray]
    p_world_foot: dict[str, np.ndarray]
    tilt: np.ndarray
    tilt_error: np.ndarray
    height: np.ndarray
    height_planned: np.ndarray
    p_world_base_planned: np.ndarray
    knot_times: np.ndarray
    footholds: list[tuple[str, float, float]]
    t_cop: np.ndarray
    p_world_cop: np.ndarray
    force_z: np.ndarray
    soles_in_contact: np.ndarray
    metrics: dict[str, Any]

    @property
    def upright(self) -> bool:
        """True when the robot did not fall."""
        return bool(self.metrics["upright"])

    @property
    def fall_time(self) -> float | None:
        """Plan-clock time of the fall [s], or None."""
        return self.metrics["fall_time_s"]

    def summary(self) -> dict[str, Any]:
        """The ``sim.json`` document."""
        return dict(self.metrics)


# ----------------------------------------------------------------------------------- targets
#: most MuJoCo steps of one replay: ~1.5 kB of records each, 1.2 GB at this bound (20 min at 1 ms)
MAX_REPLAY_SAMPLES = 1_200_000


def joint_targets(
    times: np.ndarray, Q: np.ndarray, t: np.ndarray, interpolation: str = "cubic"
) -> tuple[np.ndarray, np.ndarray]:
    """Joint targets at times ``t`` from knots ``(times, Q)``: positions and velocities.

    Before the first knot the first posture is held, after the last one the last (zero velocity
    there; the cubic spline is clamped to zero velocity at its ends, PCHIP's ends are flat by
    construction of its padding).

    Raises:
        InputError: the knot times are not strictly increasing.
    """
    from scipy.interpolate import CubicSpline, PchipInterpolator

    times = np.asarray(times, dtype=float)
    if len(times) > 1 and np.any(np.diff(times) <= 0):
        k = int(np.argmax(np.diff(times) <= 0))
        raise InputError(
            f"knot times must increase strictly; knot {k + 1} is at {times[k + 1]} s after {times[k]} s",
            field="joints.csv time",
        )
    n, nq = len(t), Q.shape[1]
    if len(times) == 1:
        return np.tile(Q[0], (n, 1)), np.zeros((n, nq))
    tc = np.clip(t, times[0], times[-1])
    if interpolation == "cubic":
        spline = CubicSpline(times, Q, axis=0, bc_type="clamped")
    else:
        h = float(np.min(np.diff(times)))
        tp = np.r_[times[0] - h, times, times[-1] + h]
        spline = PchipInterpolator(tp, np.vstack([Q[:1], Q, Q[-1:]]), axis=0)
    q_ref = spline(tc)
    dq_ref = spline(tc, 1)
    dq_ref[(t < times[0]) | (t > times[-1])] = 0.0
    return q_ref, dq_ref


def centre_of_pressure(mujoco, model, data, feet: np.ndarray, sole_bits: dict[int, int], floor_z: float):
    """(x, y, Fz, soles bitmask) of the floor's push on the feet after a step; x, y NaN when Fz ~ 0.

    From the feet bodies' external wrenches (``cfrc_ext``, about the tree's centre of mass ``c``):
    the centre of pressure p on the floor plane is where their moment has no horizontal part.
    """
    mujoco.mj_rnePostConstraint(model, data)
    w = data.cfrc_ext[feet].sum(axis=0)  # torque about c, then force
    tau, F = w[:3], w[3:]
    mask = 0
    for g in data.contact.geom[: data.ncon].ravel():
        mask |= sole_bits.get(int(g), 0)
    if F[2] <= 1e-6:
        return np.nan, np.nan, float(F[2]), mask
    c = data.subtree_com[model.body_rootid[feet[0]]]
    h = c[2] - floor_z
    return (
        float(c[0] - (tau[1] + h * F[0]) / F[2]),
        float(c[1] + (tau[0] - h * F[1]) / F[2]),
        float(F[2]),
        mask,
    )


def z_axis(quat: np.ndarray) -> np.ndarray:
    """World z axis of bodies with orientations ``quat`` (n, 4) (w, x, y, z), shape (n, 3)."""
    w, x, y, z = quat.T
    return np.column_stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])


def tilt_from_vertical(quat: np.ndarray) -> np.ndarray:
    """Angle between the body's z axis and the world's vertical [rad], quaternions (n, 4) wxyz."""
    return np.arccos(np.clip(z_axis(quat)[:, 2], -1.0, 1.0))


def _wrap(a: float) -> float:
    return float((a + np.pi) % (2 * np.pi) - np.pi)


# ----------------------------------------------------------------------------------- replay
def simulate_run(
    run_dir: str | Path,
    settings: SimSettings | None = None,
    *,
    sim_model: SimModel | None = None,
) -> SimResult:
    """Replay the run in ``run_dir`` (written by ``qpgait run``) in MuJoCo.

    Args:
        run_dir: the run directory (``summary.json``, ``joints.csv``; ``plan.json`` and
            ``knots.csv`` are used when present).
        settings: replay settings (defaults: :class:`SimSettings`).
        sim_model: a model already built for the run's robot (else built here).

    Raises:
        MujocoMissingError: mujoco is not installed.
        InputError: the run directory is missing or malformed, or its robot cannot be loaded.
    """
    require_mujoco()
    from qpgait.robot import load_robot
    from qpgait.rundir import load_run

    settings = settings or SimSettings()
    run = load_run(run_dir)
    if sim_model is None:
        sim_model = build_sim_model(load_robot(run.robot_source), settings.model)
    return replay(sim_model, run, settings)


class PlantHooks:
    """The plant side of the replay's loop, for perturbations (``qpgait robustness``): what the
    servos receive, what the stabilizer measures, forces on the bodies, when to stop. The plan,
    the feedforward and the stabilizer are untouched. These defaults change nothing. The online
    loop (:func:`qpgait.online.sim.simulate_online`) calls the same hooks, with ``measure`` in
    place of ``sense`` (its controller reads the sensors, not the CoM)."""

    def start(self, sim: SimModel, data: Any, floor_z: float) -> None:
        """Called once, the robot at rest in its first posture on the floor at ``floor_z`` [m]."""

    def command(self, k: int, ctrl: np.ndarray) -> np.ndarray:
        """The servo targets of step ``k`` as they reach the servos (robot joint order) [rad]."""
        return ctrl

    def sense(
        self,
        k: int,
        p_world_com: np.ndarray,
        v_world_com: np.ndarray,
        p_world_feet: dict,
        yaw_world_feet: dict,
    ) -> tuple[np.ndarray, np.ndarray, dict, dict]:
        """What the stabilizer measures at step ``k``: CoM [m], CoM velocity [m/s], foot frames
        (side → position [m]) and headings (side → yaw [rad])."""
        return p_world_com, v_world_com, p_world_feet, yaw_world_feet

    def measure(self, k: int, state: Any) -> Any:
        """What a closed-loop controller measures at physics step ``k`` (the online loop,
        :mod:`qpgait.online.sim`): a :class:`qpgait.control.estimator.MeasuredState` (base
        orientation and gyro, joint positions and velocities, foot forces) as the sensors give it."""
        return state

    def before_step(self, k: int, t: float, data: Any) -> None:
        """Called before each physics step (``t`` on the plan's clock [s]); may set ``xfrc_applied``."""

    def stop(self, t: float) -> bool:
        """True: the replay ends at ``t`` [s] (a fall ends it anyway)."""
        return False


def replay(
    sim: SimModel, run: Any, settings: SimSettings | None = None, plant: PlantHooks | None = None
) -> SimResult:
    """Replay ``run`` (a :class:`qpgait.rundir.RunData`) on ``sim`` and measure it; ``plant``
    perturbs the simulated robot and its sensors (:class:`PlantHooks`; None: nothing)."""
    import mujoco

    from qpgait.rundir import RunData, check_run_robot
    from qpgait.viewer.motion import compute_motion, q_in_model_order

    settings = settings or SimSettings()
    robot, model = sim.robot, sim.model
    if isinstance(run, RunData):
        check_run_robot(run, robot)  # another robot's joints would be replayed at home: refused
    if settings.model.timestep != model.opt.timestep:
        log.info("replay at the model's timestep %.4g s", model.opt.timestep)
    dt = float(model.opt.timestep)
    times = np.asarray(run.times, dtype=float)
    t0, t_end = times[0] - settings.settle, times[-1] + settings.hold
    samples = (t_end - t0) / dt + 1.0
    if not samples <= MAX_REPLAY_SAMPLES:  # (NaN too)
        raise InputError(
            f"knots from {times[0]:g} s to {times[-1]:g} s: {t_end - t0:.6g} s of replay at {dt:g} s "
            f"steps is more than {MAX_REPLAY_SAMPLES} steps (~1.5 kB of records each); at most "
            f"{MAX_REPLAY_SAMPLES * dt:g} s",
            field="joints.csv time",
        )
    n = int(np.floor((t_end - t0) / dt + 1e-9)) + 1
    Q = q_in_model_order(robot, run)
    motion = compute_motion(robot, run)
    t = t0 + dt * np.arange(n)
    q_ref, dq_ref = joint_targets(times, Q, t, settings.interpolation)
    ctrl = q_ref + dq_ref * (sim.gains.kd / sim.gains.kp)
    tau_ff = _feedforward(run, robot, t) if settings.feedforward else None
    if tau_ff is not None:
        ctrl = ctrl + tau_ff / sim.gains.kp
    if settings.compliance_compensation == "static":  # the servos' sag under the planned loads
        from qpgait.sim.compliance import compensated_targets, static_torques

        tau_static = static_torques(robot, run, Q, times, t, settings.control_period)
        ctrl = compensated_targets(ctrl, tau_static, sim.gains.kp)

    # planned base, per sample (linear between knots, held outside): position and z axis
    p_base_knots = motion.T_base[:, :3, 3]
    p_base_plan = np.column_stack([np.interp(t, times, p_base_knots[:, k]) for k in range(3)])
    z_base_plan = np.column_stack([np.interp(t, times, motion.T_base[:, k, 2]) for k in range(3)])
    z_base_plan /= np.linalg.norm(z_base_plan, axis=1, keepdims=True)

    data = mujoco.MjData(model)
    sim.set_state(data, motion.T_base[0], Q[0])
    stance0 = run.stance[0]
    floor_z = float(data.site_xpos[sim.sole_site[stance0]][2])
    sim.set_floor_height(floor_z)
    mujoco.mj_forward(model, data)
    height_plan = p_base_plan[:, 2] - floor_z
    plant = plant or PlantHooks()
    plant.start(sim, data, floor_z)

    a = sim.free_qpos_adr
    nq = robot.nq
    rec_qpos = np.empty((n, model.nq))
    rec_tau = np.empty((n, nq))
    site_ids = [sim.sole_site[s] for s in SIDES] + [sim.foot_site[s] for s in SIDES]
    rec_sites = np.empty((n, len(site_ids), 3))
    sole_ids = [sim.sole_site[s] for s in SIDES]
    rec_sole_z = np.empty((n, len(SIDES)))  # z component of each sole's z axis (cos of its tilt)
    foot_ids = [sim.foot_site[s] for s in SIDES]
    rec_foot_x = np.empty((n, len(SIDES), 2))  # x, y of each foot frame's x axis (its heading)
    act = sim.actuator
    dofs = sim.dof_adr
    # centre of pressure of the floor contacts, every cop_every steps: x, y [m], Fz [N], soles touching
    cop_every = max(1, int(round(settings.cop_period / dt)))
    rec_cop = np.full(((n + cop_every - 1) // cop_every, 4), np.nan)
    sole_geom = [int(model.geom(f"{s}_sole").id) for s in SIDES]
    sole_bits = {g: 1 << i for i, g in enumerate(sole_geom)}
    feet = np.array([model.geom_bodyid[g] for g in sole_geom])
    fall_index: int | None = None
    fall_reason = ""
    stop = n
    stab = DcmStabilizer(robot.mass, 9.81, settings.stabilizer)
    balance = stabilizer_references(robot, run, Q, times, settings) if settings.stabilizer.enabled else None
    every = max(1, int(round(settings.control_period / dt)))
    extra = None
    wall = _time.perf_counter()
    for k in range(n):
        rec_qpos[k] = data.qpos
        if balance is not None and k % every == 0:  # the stabilizer, once per control period
            tc, refs = balance
            j = min(max(int(round((t[k] - tc[0]) / settings.control_period)), 0), len(refs) - 1)
            mujoco.mj_subtreeVel(model, data)
            body = sim.base_body
            p_com, v_com, p_feet, yaws = plant.sense(
                k, data.subtree_com[body], data.subtree_linvel[body], *measured_feet(data, sim)
            )
            extra = stab.torques(refs[j], p_com, v_com, p_feet, floor_z, yaws)
            extra = None if extra is None else extra / sim.gains.kp
        data.ctrl[act] = plant.command(k, ctrl[k] if extra is None else ctrl[k] + extra)
        plant.before_step(k, float(t[k]), data)
        mujoco.mj_step(model, data)
        rec_sites[k] = data.site_xpos[site_ids]  # computed in the step from the state at t[k]
        rec_sole_z[k] = data.site_xmat[sole_ids, 8]
        rec_foot_x[k] = data.site_xmat[foot_ids][:, [0, 3]]
        rec_tau[k] = data.qfrc_actuator[dofs]  # applied: also clipped by the joints' actfrcrange
        if k % cop_every == 0:
            rec_cop[k // cop_every] = centre_of_pressure(mujoco, model, data, feet, sole_bits, floor_z)
        if fall_index is None:
            qw, qx, qy, qz = rec_qpos[k, a + 3 : a + 7]
            z_now = (2 * (qx * qz + qw * qy), 2 * (qy * qz - qw * qx), 1 - 2 * (qx * qx + qy * qy))
            tilt = float(np.arccos(np.clip(np.dot(z_now, z_base_plan[k]), -1.0, 1.0)))
            h = rec_qpos[k, a + 2] - floor_z
            if tilt > settings.tilt_limit:
                fall_index = k
                fall_reason = f"trunk tilt {tilt:.2f} rad off the plan > {settings.tilt_limit:g} rad"
            elif h < settings.height_ratio_limit * height_plan[k]:
                fall_index = k
                limit = settings.height_ratio_limit
                fall_reason = f"base height {h:.3f} m < {limit:g} x planned {height_plan[k]:.3f} m"
            if fall_index is not None:
                log.info("fell at t = %.3f s: %s", t[k], fall_reason)
        elif t[k] >= t[fall_index] + settings.after_fall:
            stop = k + 1
            break
        if fall_index is None and plant.stop(float(t[k])):
            stop = k + 1
            break
        if not np.all(np.isfinite(data.qpos)):  # numerics gave up: a fall, on the finite samples
            log.warning("the simulation diverged at t = %.3f s (non-finite state)", t[k])
            if fall_index is None:
                fall_index, fall_reason = k, "the simulation diverged (non-finite state)"
            stop = k + 1
            break
    wall = _time.perf_counter() - wall

    t, q_ref, height_plan = t[:stop], q_ref[:stop], height_plan[:stop]
    p_base_plan, z_base_plan = p_base_plan[:stop], z_base_plan[:stop]
    qpos, tau, sites = rec_qpos[:stop], rec_tau[:stop], rec_sites[:stop]
    n_cop = (stop + cop_every - 1) // cop_every
    t_cop, cop = t[::cop_every][:n_cop], rec_cop[:n_cop]
    sole_tilt = np.arccos(np.clip(rec_sole_z[:stop], -1.0, 1.0))
    foot_yaw = np.arctan2(rec_foot_x[:stop, :, 1], rec_foot_x[:stop, :, 0])
    p_base = qpos[:, a : a + 3].copy()
    quat = qpos[:, a + 3 : a + 7].copy()
    q = qpos[:, sim.qpos_adr].copy()
    p_sole = {s: sites[:, i].copy() for i, s in enumerate(SIDES)}
    p_foot = {s: sites[:, 2 + i].copy() for i, s in enumerate(SIDES)}
    tilt = tilt_from_vertical(quat)
    tilt_error = np.arccos(np.clip(np.einsum("ij,ij->i", z_axis(quat), z_base_plan), -1.0, 1.0))
    height = p_base[:, 2] - floor_z

    footholds = [(f.side, f.x, f.y) for f in run.footholds]
    result = SimResult(
        robot=robot.name,
        run_dir=Path(run.run_dir) if getattr(run, "run_dir", None) else None,
        joint_names=tuple(robot.joint_names),
        t=t,
        p_world_base=p_base,
        quat_world_base=quat,
        q=q,
        q_ref=q_ref,
        tau=tau,
        p_world_sole=p_sole,
        p_world_foot=p_foot,
        tilt=tilt,
        tilt_error=tilt_error,
        height=height,
        height_planned=height_plan,
        p_world_base_planned=p_base_plan,
        knot_times=times,
        footholds=footholds,
        t_cop=t_cop,
        p_world_cop=cop[:, :2].copy(),
        force_z=cop[:, 2].copy(),
        soles_in_contact=cop[:, 3].copy(),
        metrics={},
    )
    end = fall_index + 1 if fall_index is not None else stop
    stabilizer = stab.summary()
    result.metrics = replay_metrics(
        sim,
        run,
        motion,
        settings,
        result,
        floor_z=floor_z,
        fall_index=fall_index,
        fall_reason=fall_reason,
        end=end,
        foot_yaw=foot_yaw,
        sole_tilt=sole_tilt,
        wall_time=wall,
    )
    result.metrics["stabilizer"] = stabilizer
    return result


def stabilizer_references(robot: Any, run: Any, Q: np.ndarray, times: np.ndarray, settings: SimSettings):
    """The stabilizer's references of a run, one per control period over its knots: ``(times
    [s], BalanceReference list)`` — the plan's joint targets resampled at the control period and
    put through the per-tick inverse dynamics of the online loop
    (:class:`qpgait.sim.feedforward.TickFeedforward`: the base from the stance foot, CoM and its
    velocity, the soles on the floor, their Jacobians and load shares)."""
    from qpgait.sim.feedforward import TickFeedforward
    from qpgait.viewer.motion import initial_stance_pose

    period = settings.control_period
    tc = times[0] + period * np.arange(int(np.floor((times[-1] - times[0]) / period + 1e-9)) + 2)
    q_c, _ = joint_targets(times, Q, tc, settings.interpolation)
    idx = np.clip(np.searchsorted(times, tc, side="right") - 1, 0, len(times) - 1)
    stance = [run.stance[i] for i in idx]
    ff = TickFeedforward(robot, period, initial_stance_pose(robot, run, Q[0]))
    refs = []
    for k in range(len(tc)):
        ff.push(q_c[k], stance[k])
        refs.append(ff.last_balance)  # of tick k − 1 (the first push: tick 0 at rest)
    return tc[:-1], refs[1:]


# ----------------------------------------------------------------------------------- measures
FEEDFORWARD_FILE = "torques.csv"


def _feedforward(run: Any, robot: Any, t: np.ndarray) -> np.ndarray | None:
    """The run's inverse-dynamics joint torques at times ``t`` [N·m], shape (len(t), nq), or None.

    Read from the run directory's ``torques.csv`` (columns by joint name; a joint it lacks gets
    none); linear between its samples, held outside them (the robot stands there).
    """
    import csv

    run_dir = getattr(run, "run_dir", None)
    path = Path(run_dir) / FEEDFORWARD_FILE if run_dir else None
    if path is None or not path.is_file():
        return None
    try:
        with path.open(newline="") as fh:
            rows = list(csv.reader(fh))
        header, body = rows[0], np.array(rows[1:], dtype=float)
    except (OSError, ValueError, IndexError) as exc:
        log.warning("%s: unreadable (%s); replaying without feedforward", path, exc)
        return None
    if body.ndim != 2 or len(body) < 2 or header[0] != "t_s" or not np.all(np.isfinite(body)):
        log.warning("%s: not a torque table; replaying without feedforward", path)
        return None
    col = {name: i for i, name in enumerate(header)}
    out = np.zeros((len(t), robot.nq))
    for j, name in enumerate(robot.joint_names):
        if name in col:
            out[:, j] = np.interp(t, body[:, 0], body[:, col[name]])
    return out


def _stance_intervals(times: np.ndarray, stance: list[str], t_start: float, t_stop: float):
    """(side, t_a, t_b) for each run of knots with the same stance side (ends extended)."""
    out = []
    i = 0
    while i < len(stance):
        j = i
        while j + 1 < len(stance) and stance[j + 1] == stance[i]:
            j += 1
        a = t_start if i == 0 else times[i]
        b = t_stop if j == len(stance) - 1 else times[j]
        out.append((stance[i], float(a), float(b)))
        i = j + 1
    return out


def _planned_feet(run: Any, motion: Any, robot: Any) -> tuple[np.ndarray, np.ndarray, str]:
    """Planned feet midpoints at the start and at the end (x, y) [m], and where they come from."""
    complete = run.summary.get("complete", True) is not False
    fh = run.footholds
    sides = {f.side for f in fh}
    if complete and len(fh) >= 2 and sides == {"left", "right"}:
        first = {}
        for f in fh:
            first.setdefault(f.side, f)
        last = {f.side: f for f in fh}
        start = 0.5 * np.array([first["left"].x + first["right"].x, first["left"].y + first["right"].y])
        end = 0.5 * np.array([last["left"].x + last["right"].x, last["left"].y + last["right"].y])
        return start, end, "plan footholds"
    # the solved motion: foot frames at the first and last knot
    mids = []
    for k in (0, -1):
        pts = []
        for side in SIDES:
            frame = robot.model.frames[robot.frame_ids[f"{side}_foot"]]
            T = motion.T_joint[k, frame.parentJoint] @ np.array(frame.placement.homogeneous)
            pts.append(T[:2, 3])
        mids.append(0.5 * (pts[0] + pts[1]))
    return mids[0], mids[1], "solved knots"


def replay_metrics(
    sim: SimModel,
    run: Any,
    motion: Any,
    settings: SimSettings,
    r: SimResult,
    *,
    floor_z: float,
    fall_index: int | None,
    fall_reason: str,
    end: int,
    foot_yaw: np.ndarray,
    sole_tilt: np.ndarray,
    wall_time: float,
) -> dict[str, Any]:
    """The measured summary of a replay (the body of ``sim.json``): the verdict, distances,
    drift, heading, slip, centre-of-pressure margins, tracking errors and torque ratios, from the
    recorded series of ``r`` (the offline replay's; the online loop passes its own)."""
    import mujoco

    from qpgait import __version__

    robot = sim.robot
    t = r.t
    upright = fall_index is None
    sl = slice(0, end)

    # distance: feet midpoint (the robot's foot frames, as the footholds are given), at the end
    # or at the fall
    start_plan, end_plan, planned_source = _planned_feet(run, motion, robot)
    mid = 0.5 * (r.p_world_foot["left"][:, :2] + r.p_world_foot["right"][:, :2])
    start_sim, end_sim = mid[0], mid[end - 1]
    d_plan, d_sim = end_plan - start_plan, end_sim - start_sim
    L = float(np.linalg.norm(d_plan))
    if L > 1e-3:
        u = d_plan / L
        ratio = float(d_sim @ u / L)
        lateral = float(np.array([-u[1], u[0]]) @ (end_sim - (start_sim + d_plan)))
    else:
        ratio = None
        lateral = float(np.linalg.norm(end_sim - start_sim))
    yaw_plan = 0.0
    fh = run.footholds
    if fh and {f.side for f in fh} == {"left", "right"}:
        last = {f.side: f for f in fh}
        first: dict[str, Any] = {}
        for f in fh:
            first.setdefault(f.side, f)
        yaw_plan = np.mean([_wrap(last[s].yaw - first[s].yaw) for s in SIDES])
    yaw_sim = np.mean([_wrap(foot_yaw[end - 1, i] - foot_yaw[0, i]) for i in range(len(SIDES))])

    # slip: horizontal sole displacement while the plan has the foot in stance (both feet while
    # the first and last postures are held), until a fall; and how far a stance sole tilts
    t_stop = float(t[end - 1])
    intervals = _stance_intervals(r.knot_times, list(run.stance), float(t[0]), float(t[-1]))
    for side in SIDES:
        intervals.append((side, float(t[0]), float(r.knot_times[0])))
        intervals.append((side, float(r.knot_times[-1]), float(t[-1])))
    slip = {s: 0.0 for s in SIDES}
    tilt_sole = {s: 0.0 for s in SIDES}
    for side, ta, tb in intervals:
        idx = np.nonzero((t >= ta) & (t <= min(tb, t_stop)))[0]
        if len(idx) == 0:
            continue
        xy = r.p_world_sole[side][idx, :2]
        slip[side] = max(slip[side], float(np.max(np.linalg.norm(xy - xy[0], axis=1))))
        tilt_sole[side] = max(tilt_sole[side], float(np.max(sole_tilt[idx, SIDES.index(side)])))

    # centre of pressure: its margin inside the sole when one sole touches (0: the foot is on its
    # edge and rolls), and the time the plan's stance sole spends off the floor
    cop_margin, cop_margin_t, cop_margin_side = None, None, None
    stance_off = on_edge = single = 0.0
    # (not in the first moments of the settle: the soles take the robot's weight then)
    contact_start = float(t[0]) + min(CONTACT_SETTLE, 0.5 * (float(r.knot_times[0]) - float(t[0])))
    cop_ok = (r.t_cop <= t_stop) & (r.t_cop >= contact_start)
    cop_dt = float(r.t_cop[1] - r.t_cop[0]) if len(r.t_cop) > 1 else 0.0
    step_of = np.clip(np.searchsorted(t, r.t_cop), 0, len(t) - 1)
    knot_of = np.clip(np.searchsorted(r.knot_times, r.t_cop, side="right") - 1, 0, len(r.knot_times) - 1)
    for i in np.nonzero(cop_ok)[0]:
        mask = int(r.soles_in_contact[i])
        if r.knot_times[0] <= r.t_cop[i] <= r.knot_times[-1]:
            planned = SIDES.index(run.stance[knot_of[i]])
            stance_off += cop_dt * (not mask & (1 << planned))
        if mask not in (1, 2) or not np.isfinite(r.p_world_cop[i, 0]):
            continue
        j = mask - 1
        side = SIDES[j]
        k = step_of[i]
        c, s_ = np.cos(foot_yaw[k, j]), np.sin(foot_yaw[k, j])
        d = r.p_world_cop[i] - r.p_world_sole[side][k, :2]
        x, y = c * d[0] + s_ * d[1], -s_ * d[0] + c * d[1]
        box = sim.soles[side]
        margin = min(0.5 * box.length - abs(x), 0.5 * box.width - abs(y))
        single += cop_dt
        on_edge += cop_dt * (margin < COP_EDGE)
        if cop_margin is None or margin < cop_margin:
            cop_margin, cop_margin_t, cop_margin_side = float(margin), float(r.t_cop[i]), side

    err = np.abs(r.q[sl] - r.q_ref[sl])
    j_worst = int(np.argmax(err.max(axis=0)))
    limit = sim.gains.effort_limit
    ratio_tau = np.abs(r.tau[sl]) / limit
    on_limit = ratio_tau >= 0.999
    saturated = np.any(on_limit, axis=1)
    # the worst servo: the one longest on its effort limit (the largest ratio when none was)
    per_joint = np.mean(on_limit, axis=0) if len(on_limit) else np.zeros(ratio_tau.shape[1])
    longest = per_joint.max(initial=0.0) > 0
    j_tau = int(np.argmax(per_joint)) if longest else int(np.argmax(ratio_tau.max(axis=0)))
    planned_tilt = float(
        np.max(np.arccos(np.clip(motion.T_base[:, 2, 2], -1.0, 1.0))) if len(motion.T_base) else 0.0
    )
    base_d_sim = r.p_world_base[end - 1, :2] - r.p_world_base[0, :2]
    base_d_plan = motion.T_base[-1, :2, 3] - motion.T_base[0, :2, 3]

    def xy(v: np.ndarray) -> list[float]:
        return [float(v[0]), float(v[1])]

    return {
        "robot": robot.name,
        "robot_source": run.robot_source,
        "run_dir": str(r.run_dir) if r.run_dir else None,
        "upright": upright,
        "status": "upright" if upright else "fallen",
        "fall_time_s": None if upright else float(t[fall_index]),
        "fall_reason": None if upright else fall_reason,
        "criteria": {
            "tilt_limit_rad": settings.tilt_limit,
            "height_ratio_limit": settings.height_ratio_limit,
            "rule": "fallen when the base's z axis is more than tilt_limit from the planned base's z axis, "
            "or the base's height above the floor drops under height_ratio_limit x the planned height, "
            "both at the same instant",
        },
        "tilt_max_rad": float(np.max(r.tilt[sl])),
        "tilt_error_max_rad": float(np.max(r.tilt_error[sl])),
        "planned_tilt_max_rad": planned_tilt,
        "base_height_min_ratio": float(np.min(r.height[sl] / np.maximum(r.height_planned[sl], 1e-9))),
        "base_height_start_m": float(r.height[0]),
        "distance_planned_m": xy(d_plan),
        "distance_walked_m": xy(d_sim),
        "distance_ratio": ratio,
        "lateral_drift_m": lateral,
        "final_position_error_m": float(np.linalg.norm(end_sim - (start_sim + d_plan))),
        "heading_planned_rad": float(yaw_plan),
        "heading_error_rad": float(_wrap(yaw_sim - yaw_plan)),
        "planned_distance_source": planned_source,
        "base_distance_walked_m": xy(base_d_sim),
        "base_distance_planned_m": xy(base_d_plan),
        "foot_slip_max_m": max(slip.values()),
        "foot_slip_m": slip,
        "stance_sole_tilt_max_rad": max(tilt_sole.values()),
        "cop_margin_min_m": cop_margin,
        "cop_margin_min_time_s": cop_margin_t,
        "cop_margin_min_side": cop_margin_side,
        "cop_on_edge_s": on_edge,
        "single_contact_s": single,
        "stance_sole_off_floor_s": stance_off,
        "joint_tracking_error_max_rad": float(err.max()),
        "joint_tracking_error_max_joint": robot.joint_names[j_worst],
        "joint_tracking_error_rms_rad": float(np.sqrt(np.mean(err**2))),
        "torque_limit_ratio_max": float(ratio_tau.max()),
        "torque_limit_ratio_max_joint": robot.joint_names[j_tau],
        "torque_saturated_fraction": float(np.mean(saturated)),
        "torque_saturated_joint_fraction": float(per_joint[j_tau]),
        "timestep_s": float(sim.model.opt.timestep),
        # a run that stopped early (strict, interrupted) replays only its solved knots
        "run_knots_solved": run.summary.get("knots_solved"),
        "run_knots_planned": run.summary.get("knots"),
        "run_stopped": run.summary.get("stopped"),
        # the plan's own largest torque over the limits (summary.json of the run, if it says)
        "planned_torque_limit_ratio_max": run.summary.get("torque_limit_ratio_max"),
        "floor_z_m": floor_z,
        "knots": int(len(r.knot_times)),
        "t_first_knot_s": float(r.knot_times[0]),
        "t_last_knot_s": float(r.knot_times[-1]),
        "t_start_s": float(t[0]),
        "t_end_s": float(t[-1]),
        "simulated_s": float(t[-1] - t[0]),
        "wall_time_s": wall_time,
        "settings": {
            "settle_s": settings.settle,
            "hold_s": settings.hold,
            "interpolation": settings.interpolation,
            "after_fall_s": settings.after_fall,
            "record_period_s": settings.record_period,
            "feedforward": settings.feedforward and _feedforward(run, sim.robot, t[:1]) is not None,
            # (the online loop's settings have none: its targets are the walker's)
            "compliance_compensation": getattr(settings, "compliance_compensation", "none"),
            "model": sim.describe(),
        },
        "versions": {"mujoco": mujoco.__version__, "qpgait": __version__},
    }
