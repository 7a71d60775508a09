"""Plant-side perturbations of the MuJoCo replay: the simulated robot, floor and sensors differ
from the plan's model; the plan, the feedforward and the controller stay nominal.

A :class:`Perturbation` holds one trial's values (SI units). :func:`perturbed_model` applies the
model-level ones to a copy of the :class:`~qpgait.sim.SimModel`'s ``MjModel``:

* **masses**: each body's mass and inertia × its own factor, uniform in ``1 ± mass_spread``
  (drawn from the trial's ``seed``); **trunk CoM**: the trunk body's centre of mass moved by
  ``com_shift`` [m] in its own frame;
* **servo gains**: each actuator's ``kp`` and ``kd`` × its own factor in ``1 ± gain_spread``
  (the controller still divides its feedforward by the nominal ``kp``); **effort limits**: the
  URDF's, × ``effort_scale`` (1: the URDF's own, which every trial enforces);
* **friction**: the sole–floor sliding coefficient (soles and floor; MuJoCo takes the larger);
* **terrain**: the floor plane is replaced by a heightfield (built into the model by
  :func:`add_terrain`) of independent heights uniform in ``± terrain_amplitude`` on a
  ``terrain_cell`` grid, flat under the robot's first footprint.

:class:`PerturbedPlant` (a :class:`~qpgait.sim.PlantHooks`) does the rest inside the loop: the
floor **tilted** by ``tilt`` [rad] about a horizontal axis at ``tilt_azimuth`` through the first
footprint (lowered until no sole corner is below it), the servo targets **delayed** by
``latency`` [s] (a whole number of physics steps), **encoder** noise on the servos' position and
velocity feedback, **IMU** bias and noise on the base orientation and rate through which the
stabilizer measures the CoM and the feet, and the **push**: a horizontal force on the base body's
centre of mass, ``push_impulse / push_duration`` [N] for ``push_duration`` [s] from ``push_time``
[s], at ``push_direction`` [rad] from the base's heading at that moment (0 forward, π/2 left).
"""

from __future__ import annotations

import copy
import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from qpgait.sim.model import SIDES
from qpgait.sim.replay import PlantHooks

__all__ = [
    "TERRAIN_GEOM",
    "TERRAIN_HALF_SIZE",
    "TERRAIN_TOP",
    "Perturbation",
    "PerturbedPlant",
    "add_terrain",
    "perturbed_model",
    "trunk_body",
]

TERRAIN_GEOM = "terrain"
TERRAIN_HALF_SIZE = 2.5
"""Half the side of the heightfield [m], centred on the first footprint."""
TERRAIN_TOP = 0.02
"""The heightfield's elevation range [m]: amplitudes up to ± half of it."""
TERRAIN_CELL = 0.025
"""Grid spacing of the heightfield [m]."""


@dataclass(frozen=True)
class Perturbation:
    """One trial's perturbation of the plant (SI units); the defaults are the nominal robot.

    Attributes:
        seed: seeds the per-body and per-joint factors, the terrain and the sensor noise.
        mass_spread: each body's mass (and inertia) × U(1 − s, 1 + s) [-].
        com_shift: the trunk's CoM moved by this in the trunk's frame [m] (x, y, z).
        gain_spread: each servo's kp and kd × U(1 − s, 1 + s) [-].
        effort_scale: effort limits × this (1: the URDF's) [-].
        latency: delay of the servo targets [s].
        friction: sole–floor friction coefficient [-] (None: the model's, 1.0).
        tilt: floor slope [rad]; tilt_azimuth: the downhill direction [rad] (world, from +x).
        terrain_amplitude: heightfield heights uniform in ± this [m] (0: the flat plane).
        imu_bias: constant roll and pitch error of the base orientation [rad].
        imu_noise: white noise on roll and pitch, per control period [rad] (standard deviation).
        gyro_noise: white noise on the base's angular velocity [rad/s] (standard deviation).
        encoder_noise: white noise on the joint positions the servos see, per physics step [rad].
        encoder_rate_noise: white noise on the joint velocities the servos see [rad/s].
        push_impulse: push impulse [N·s] (0: no push); push_direction: from the base's heading
            [rad]; push_time: start, on the plan's clock [s]; push_duration: length [s].
        stop_after: end the replay this long after the push ends [s] (None: at the walk's end).
    """

    seed: int = 0
    mass_spread: float = 0.0
    com_shift: tuple[float, float, float] = (0.0, 0.0, 0.0)
    gain_spread: float = 0.0
    effort_scale: float = 1.0
    latency: float = 0.0
    friction: float | None = None
    tilt: float = 0.0
    tilt_azimuth: float = 0.0
    terrain_amplitude: float = 0.0
    imu_bias: tuple[float, float] = (0.0, 0.0)
    imu_noise: float = 0.0
    gyro_noise: float = 0.0
    encoder_noise: float = 0.0
    encoder_rate_noise: float = 0.0
    push_impulse: float = 0.0
    push_direction: float = 0.0
    push_time: float = 0.0
    push_duration: float = 0.1
    stop_after: float | None = None

    def changes(self) -> dict[str, Any]:
        """The fields that differ from the nominal robot (for the row), as plain numbers."""
        nominal = Perturbation()
        out = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.name != "seed" and value != getattr(nominal, f.name):
                out[f.name] = list(value) if isinstance(value, tuple) else value
        return out

    @property
    def needs_terrain(self) -> bool:
        """True when the trial needs the model with the heightfield."""
        return self.terrain_amplitude > 0


def trunk_body(sim: Any) -> int:
    """The trunk: the heaviest of the base body and the bodies welded to it (no joint between)."""
    model = sim.model
    base = sim.base_body
    best, mass = base, float(model.body_mass[base])
    for b in range(model.nbody):
        chain, welded = b, True
        while chain not in (base, 0):
            if model.body_jntnum[chain] > 0:
                welded = False
                break
            chain = int(model.body_parentid[chain])
        if welded and chain == base and float(model.body_mass[b]) > mass:
            best, mass = b, float(model.body_mass[b])
    return best


def add_terrain(spec: Any) -> None:
    """Add the (flat, not colliding) heightfield geom to a robot's ``MjSpec`` (an ``edit`` of
    :func:`qpgait.sim.build_sim_model`); :func:`perturbed_model` turns it on."""
    import mujoco

    n = int(round(2 * TERRAIN_HALF_SIZE / TERRAIN_CELL)) + 1
    spec.add_hfield(
        name=TERRAIN_GEOM,
        nrow=n,
        ncol=n,
        size=[TERRAIN_HALF_SIZE, TERRAIN_HALF_SIZE, TERRAIN_TOP, 0.05],
        userdata=[0.0] * (n * n),
    )
    floor = spec.geom("floor")
    spec.worldbody.add_geom(
        name=TERRAIN_GEOM,
        type=mujoco.mjtGeom.mjGEOM_HFIELD,
        hfieldname=TERRAIN_GEOM,
        contype=0,
        conaffinity=4,  # collides with nothing (0 and 0 would be a visual geom, which the import drops)
        friction=list(floor.friction),
        solref=list(floor.solref),
    )


def _floor_geoms(sim: Any) -> list[int]:
    import mujoco

    out = [sim.floor_geom]
    g = mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_GEOM, TERRAIN_GEOM)
    if g >= 0:
        out.append(int(g))
    return out


def perturbed_model(sim: Any, p: Perturbation) -> Any:
    """A copy of ``sim`` whose ``MjModel`` has ``p``'s model-level changes (see the module
    docstring); ``sim`` itself is unchanged. The terrain needs a ``sim`` built with
    :func:`add_terrain`.

    Raises:
        ValueError: a terrain asked of a model without the heightfield.
    """
    import mujoco

    model = copy.deepcopy(sim.model)
    rng = np.random.default_rng([p.seed, 1])
    if p.mass_spread:
        k = rng.uniform(1 - p.mass_spread, 1 + p.mass_spread, model.nbody)
        k[0] = 1.0  # the world
        model.body_mass[:] *= k
        model.body_inertia[:] *= k[:, None]
    if any(p.com_shift):
        model.body_ipos[trunk_body(sim)] += np.asarray(p.com_shift, dtype=float)
    act = sim.actuator
    if p.gain_spread:
        k = rng.uniform(1 - p.gain_spread, 1 + p.gain_spread, len(act))
        model.actuator_gainprm[act, 0] *= k
        model.actuator_biasprm[act, 1] *= k
        model.actuator_biasprm[act, 2] *= k
    if p.effort_scale != 1.0:
        model.actuator_forcerange[act] *= p.effort_scale
        jnt = model.actuator_trnid[act, 0]
        model.jnt_actfrcrange[jnt] *= p.effort_scale
    if p.friction is not None:
        soles = [int(model.geom(f"{s}_sole").id) for s in SIDES]
        model.geom_friction[_floor_geoms(sim) + soles, 0] = p.friction
    if p.needs_terrain:
        g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, TERRAIN_GEOM)
        if g < 0:
            raise ValueError("a terrain trial needs the model built with add_terrain")
        model.geom_contype[g], model.geom_conaffinity[g] = 1, 2
        model.geom_contype[sim.floor_geom], model.geom_conaffinity[sim.floor_geom] = 0, 0
    return dataclasses.replace(sim, model=model)


def _sole_corners(sim: Any, data: Any) -> np.ndarray:
    """World positions (8, 3) of the soles' corners [m]."""
    pts = []
    for side in SIDES:
        site, box = sim.sole_site[side], sim.soles[side]
        R = data.site_xmat[site].reshape(3, 3)
        for sx in (-0.5, 0.5):
            for sy in (-0.5, 0.5):
                pts.append(data.site_xpos[site] + R @ np.array([sx * box.length, sy * box.width, 0.0]))
    return np.array(pts)


def _rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = np.asarray(axis, dtype=float) / max(np.linalg.norm(axis), 1e-12)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


@dataclass
class PerturbedPlant(PlantHooks):
    """The in-loop perturbations of one trial (see the module docstring)."""

    p: Perturbation
    total_mass: float = 0.0
    floor_z: float = 0.0
    delay_steps: int = 0
    push_force: np.ndarray = field(default_factory=lambda: np.zeros(3))
    _sim: Any = None
    _data: Any = None
    _buffer: np.ndarray | None = None
    _rng: Any = None
    _rate_ratio: np.ndarray | None = None
    _pushing: bool = False

    def start(self, sim: Any, data: Any, floor_z: float) -> None:
        import mujoco

        self._sim, self._data, self.floor_z = sim, data, floor_z
        model = sim.model
        p = self.p
        self._rng = np.random.default_rng([p.seed, 2])
        self.total_mass = float(np.sum(model.body_mass))
        dt = float(model.opt.timestep)
        self.delay_steps = int(round(p.latency / dt))
        self._buffer = None
        self._rate_ratio = sim.gains.kd / sim.gains.kp
        corners = _sole_corners(sim, data)
        centre = corners[:, :2].mean(axis=0)
        drop = 0.0
        if p.tilt:
            axis = np.array([-math.sin(p.tilt_azimuth), math.cos(p.tilt_azimuth), 0.0])  # downhill: azimuth
            R = _rotation(axis, p.tilt)
            n = R[:, 2]
            # plane through (centre, floor_z); lowered until every sole corner is on or above it
            above = floor_z - (n[0] * (corners[:, 0] - centre[0]) + n[1] * (corners[:, 1] - centre[1])) / n[2]
            drop = max(0.0, float(np.max(above - corners[:, 2])))
            quat = np.empty(4)
            mujoco.mju_mat2Quat(quat, R.ravel())
            for g in _floor_geoms(sim):
                model.geom_pos[g] = (centre[0], centre[1], floor_z - drop)
                model.geom_quat[g] = quat
        if p.needs_terrain:
            self._terrain(centre, corners, floor_z - drop)

    def _terrain(self, centre: np.ndarray, corners: np.ndarray, z: float) -> None:
        import mujoco

        model, p = self._sim.model, self.p
        g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, TERRAIN_GEOM)
        h = int(model.geom_dataid[g])
        nrow, ncol = int(model.hfield_nrow[h]), int(model.hfield_ncol[h])
        rx, ry, top = (float(v) for v in model.hfield_size[h][:3])
        amp = min(p.terrain_amplitude, 0.5 * top)
        rng = np.random.default_rng([p.seed, 3])
        u = rng.uniform(-amp, amp, (nrow, ncol))
        # flat (height 0) under the first footprint and a cell around it
        ys = centre[1] + np.linspace(-ry, ry, nrow)
        xs = centre[0] + np.linspace(-rx, rx, ncol)
        lo, hi = corners[:, :2].min(axis=0) - TERRAIN_CELL, corners[:, :2].max(axis=0) + TERRAIN_CELL
        flat = ((ys >= lo[1]) & (ys <= hi[1]))[:, None] & ((xs >= lo[0]) & (xs <= hi[0]))[None, :]
        u[flat] = 0.0
        adr = int(model.hfield_adr[h])
        model.hfield_data[adr : adr + nrow * ncol] = ((u + 0.5 * top) / top).ravel()
        model.geom_pos[g] = (centre[0], centre[1], z - 0.5 * top)

    # --------------------------------------------------------------------- in the loop
    def command(self, k: int, ctrl: np.ndarray) -> np.ndarray:
        p = self.p
        out = ctrl
        d = self.delay_steps
        if d > 0:
            if self._buffer is None:
                self._buffer = np.tile(ctrl, (d + 1, 1))  # at rest before the first command
            self._buffer[k % (d + 1)] = ctrl
            out = self._buffer[(k - d) % (d + 1)].copy()
        if p.encoder_noise or p.encoder_rate_noise:
            n = len(ctrl)
            # kp (u − (q + n_q)) − kd (q̇ + n_q̇) = kp (u − n_q − (kd / kp) n_q̇ − q) − kd q̇
            noise = self._rng.normal(0.0, p.encoder_noise, n) if p.encoder_noise else 0.0
            if p.encoder_rate_noise:
                noise = noise + self._rate_ratio * self._rng.normal(0.0, p.encoder_rate_noise, n)
            out = out - noise
        return out

    def sense(self, k, p_world_com, v_world_com, p_world_feet, yaw_world_feet):
        p = self.p
        if not (any(p.imu_bias) or p.imu_noise or p.gyro_noise):
            return p_world_com, v_world_com, p_world_feet, yaw_world_feet
        rng = self._rng
        roll, pitch = (b + (rng.normal(0.0, p.imu_noise) if p.imu_noise else 0.0) for b in p.imu_bias)
        R = _rotation(np.array([1.0, 0.0, 0.0]), roll) @ _rotation(np.array([0.0, 1.0, 0.0]), pitch)
        p_base = np.array(self._data.xpos[self._sim.base_body])
        com = p_base + R @ (np.asarray(p_world_com) - p_base)
        omega = rng.normal(0.0, p.gyro_noise, 3) if p.gyro_noise else np.zeros(3)
        vel = R @ np.asarray(v_world_com) + np.cross(omega, com - p_base)
        feet = {s: p_base + R @ (np.asarray(f) - p_base) for s, f in p_world_feet.items()}
        return com, vel, feet, yaw_world_feet

    def measure(self, k: int, state: Any) -> Any:
        """What the closed-loop controller reads: the base orientation turned by the IMU's roll
        and pitch error, the gyro with its noise, the joints with the encoders' noise (drawn
        apart from the servos' own: the servo sees its own sample every physics step)."""
        p = self.p
        imu = any(p.imu_bias) or p.imu_noise or p.gyro_noise
        enc = p.encoder_noise or p.encoder_rate_noise
        if not (imu or enc):
            return state
        import mujoco

        rng = self._rng
        quat, omega, q, qd = state.quat_world_base, state.omega_base, state.q, state.qd
        if imu:
            roll, pitch = (b + (rng.normal(0.0, p.imu_noise) if p.imu_noise else 0.0) for b in p.imu_bias)
            R_err = _rotation(np.array([1.0, 0.0, 0.0]), roll) @ _rotation(np.array([0.0, 1.0, 0.0]), pitch)
            R = np.empty(9)
            mujoco.mju_quat2Mat(R, np.asarray(quat, dtype=float))
            quat = np.empty(4)
            mujoco.mju_mat2Quat(quat, (R_err @ R.reshape(3, 3)).ravel())
            if p.gyro_noise:
                omega = omega + rng.normal(0.0, p.gyro_noise, 3)
        if p.encoder_noise:
            q = q + rng.normal(0.0, p.encoder_noise, len(q))
        if p.encoder_rate_noise:
            qd = qd + rng.normal(0.0, p.encoder_rate_noise, len(qd))
        return state._replace(quat_world_base=quat, omega_base=omega, q=q, qd=qd)

    def before_step(self, k: int, t: float, data: Any) -> None:
        p = self.p
        if p.push_impulse <= 0:
            return
        body = self._sim.base_body
        inside = p.push_time <= t < p.push_time + p.push_duration
        if inside and not self._pushing:
            R = data.xmat[body].reshape(3, 3)
            heading = math.atan2(R[1, 0], R[0, 0]) + p.push_direction
            force = p.push_impulse / p.push_duration
            self.push_force = np.array([force * math.cos(heading), force * math.sin(heading), 0.0])
        if inside:
            data.xfrc_applied[body, :3] = self.push_force
        elif self._pushing:
            data.xfrc_applied[body, :3] = 0.0
        self._pushing = inside

    def stop(self, t: float) -> bool:
        p = self.p
        return p.stop_after is not None and t >= p.push_time + p.push_duration + p.stop_after
