"""A qpgait robot as a MuJoCo model: free-floating base, a floor, sole boxes, joint position servos.

The robot's URDF goes through MuJoCo's own URDF importer (``mujoco.MjSpec.from_string``) after its
``<visual>`` and ``<collision>`` elements (meshes with ``package://`` paths), ``<transmission>``,
``<gazebo>`` and ``<mujoco>`` elements and the joints' ``<mimic>`` tags are removed
(:func:`urdf_for_mujoco`): the bodies, joints, joint ranges and the ``<inertial>`` data are
MuJoCo's reading of the file. Then, on the :class:`mujoco.MjSpec`:

- joints the robot does not move (its ``locked_joints``, and any other joint outside
  ``robot.joint_names``) are removed, their child body turned to the robot's home value of the
  joint, so the model's joints are exactly ``robot.joint_names`` (mapped by name, never by order);
  a mimic joint is read as an independent joint and held at home like the others, as in the
  robot's pinocchio model (:func:`qpgait.robot.build_robot` locks every mimic joint);
- a free joint is added at the root body (the robot's base);
- a floor plane, and one box per foot whose bottom face is the sole's contact rectangle
  (:func:`sole_geometry`): the soles are the only geoms, so only they touch the floor;
- one position servo per joint, ``τ = kp (q_ref − q) + kd (q̇_ref − q̇)``, clipped to the URDF's
  effort limit (:func:`servo_gains` for the gains rule).
"""

from __future__ import annotations

import logging
import math
import numbers
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from qpgait.errors import InputError, ParameterError
from qpgait.robot import Robot
from qpgait.sim.gains import ServoGains, servo_gains
from qpgait.sim.urdf_import import SimModelError, compile_error, import_urdf, lock_joint, urdf_for_mujoco

log = logging.getLogger(__name__)

SIDES = ("left", "right")
MUJOCO_HINT = 'pip install "qpgait[sim]"'
DEFAULT_SOLE_PER_LEG = (0.22 / 0.6, 0.10 / 0.6)
"""(length, width) of a sole per metre of leg when the robot says nothing of its soles."""

TIMESTEP_RANGE = (1e-4, 6e-4)
"""Allowed simulation steps [s]. The default is 0.25 ms; from 0.1 to 0.6 ms the built-in robots'
shipped walks replay with the same verdicts (docs/simulate.md, "Integrator and timestep"). Longer
steps lose the light swing ankles: at 0.75 ms the G1's ankle-pitch servo saturates (a 0.1 rad
tracking error), at 1 ms the G1 falls and Talos' ankle lags 0.15 rad; at 1 s MuJoCo diverges.
Faster walks than the shipped ones need the shorter steps: at 0.5 ms, a G1 walk of 0.17 m steps
in 0.5 s falls with its swing ankle's servo on its effort limit (the stiff servo loop resolved too
coarsely) and stands at 0.3 ms and below (qpgait simulate says when a step may be too long). Below 0.1 ms
nothing changes but the cost: every step is simulated and recorded."""
#: a contact's time constant is at least this many time steps (MuJoCo advises at least 2)
CONTACT_TIMESTEPS = 4
#: the default contact time constant [s] (ModelSettings.contact_timeconst): a stiff floor (see there),
#: the same at every time step of TIMESTEP_RANGE (11.7 steps at the longest)
CONTACT_TIME_DEFAULT = 7e-3
MAX_DURATION = 60.0
"""Longest settle / hold / after-fall time [s]: the robot comes to rest within a second (servo and
contact time constants of 20–30 ms); each further second is 2000 steps simulated and recorded."""


class MujocoMissingError(InputError):
    """MuJoCo (the ``mujoco`` package) is not installed."""


def require_mujoco():
    """Import and return the ``mujoco`` module.

    Raises:
        MujocoMissingError: it is not installed (the message names the extra to install).
    """
    try:
        import mujoco
    except ImportError:
        raise MujocoMissingError(
            f"qpgait simulate needs MuJoCo, which is not installed: {MUJOCO_HINT} (or pip install mujoco)"
        ) from None
    return mujoco


@dataclass(frozen=True)
class ModelSettings:
    """How the robot becomes a MuJoCo model.

    Attributes:
        timestep: simulation step [s], within :data:`TIMESTEP_RANGE` (0.1 to 0.6 ms).
        integrator: MuJoCo integrator name: ``discrete`` (the default: implicit in the servos'
            stiffness and damping, and the contact forces solved in the same metric; MuJoCo ≥ 3.13),
            or ``implicitfast``, ``implicit``, ``euler``, ``rk4``.
        bandwidth_ratio: servo natural frequency over the robot's pendulum frequency
            ``sqrt(g / leg_length)`` [-].
        damping_ratio: servo damping ratio ζ [-] at the inertia the gains are computed for.
        gravity_deflection: static deflection of a servo under its largest gravity load [rad].
        stability: for the integrators explicit in position (all but ``discrete``): largest
            ``ω_n · timestep`` a servo may reach on the lightest inertia it can see; joint armature
            is added where it would exceed it [-].
        friction: sole–floor sliding friction coefficient [-].
        contact_timeconst: time constant of the sole–floor contact [s] (MuJoCo's ``solref``,
            critically damped), at least :data:`CONTACT_TIMESTEPS` time steps; None (the
            default): :data:`CONTACT_TIME_DEFAULT`, 7 ms. MuJoCo's own
            default, 20 ms, is a rubbery floor: under the G1 (33 kg on 6 cm wide soles) the stance
            foot rocks by 0.015 rad and the CoP strays 21 mm (rms, sideways) from the plan's ZMP;
            at 7 ms the sole stays within 0.002 rad and the CoP within 5 mm. A stiffer contact
            stiffens the stance ankle's servo loop too, which the time step must resolve (a
            standing Talos slips 0.7 mm with 3.5 ms contacts at 0.25 ms).
        sole_thickness_per_leg: sole box thickness per metre of leg [m/m] (only its bottom face
            touches the floor).
        gravity: gravity [m/s²] (along −z).
        stiffness_bound: None (the default), or a cap on every servo's stiffness per kilogram of
            robot and metre of leg [N·m/rad per kg·m]: ``kp ≤ stiffness_bound · mass ·
            leg_length``, and then ``kd = damping_time · kp`` on every joint (a position-servo robot
            of modest stiffness; ``qpgait simulate --stiffness-bound 200``).
        damping_time: the servos' damping time constant ``kd / kp`` [s] under ``stiffness_bound``.
    """

    timestep: float = 2.5e-4
    integrator: str = "discrete"
    bandwidth_ratio: float = 10.0
    damping_ratio: float = 1.0
    gravity_deflection: float = 0.01
    stability: float = 0.25
    friction: float = 1.0
    contact_timeconst: float | None = None
    sole_thickness_per_leg: float = 0.02
    gravity: float = 9.81
    stiffness_bound: float | None = None
    damping_time: float = 0.02

    def __post_init__(self) -> None:
        lo, hi = TIMESTEP_RANGE
        if not (_is_finite_number(self.timestep) and lo <= self.timestep <= hi):
            raise ParameterError(
                f"got {self.timestep!r}; must be a finite number in [{lo:g}, {hi:g}] s (the servos and "
                f"contacts are designed for {ModelSettings.timestep:g} s: longer steps make the replay "
                "diverge, shorter ones cost time and resolve the stiff servo loops of fast walks better)",
                field="timestep",
            )
        check_numbers(self, positive=(
            "bandwidth_ratio", "damping_ratio", "gravity_deflection", "stability", "friction", "gravity",
            "damping_time",
        ))  # fmt: skip
        kb = self.stiffness_bound
        if kb is not None and not (_is_finite_number(kb) and kb > 0):
            raise ParameterError(
                f"got {kb!r}; must be a finite number > 0 [N·m/rad per kg·m]", field="stiffness_bound"
            )
        tc = self.contact_timeconst
        if tc is not None and not (_is_finite_number(tc) and CONTACT_TIMESTEPS * self.timestep <= tc <= 1.0):
            raise ParameterError(
                f"got {tc!r}; must be a finite number in [{CONTACT_TIMESTEPS} × timestep = "
                f"{CONTACT_TIMESTEPS * self.timestep:g}, 1] s (a stiffer contact than the time step "
                "resolves is unstable)",
                field="contact_timeconst",
            )

    def contact_time(self) -> float:
        """The sole–floor contact's time constant in effect [s] (see ``contact_timeconst``)."""
        tc = self.contact_timeconst
        return max(CONTACT_TIME_DEFAULT, CONTACT_TIMESTEPS * self.timestep) if tc is None else float(tc)


def _is_finite_number(value: Any) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)


def check_numbers(
    settings: Any, *, non_negative: tuple[str, ...] = (), positive: tuple[str, ...] = ()
) -> None:
    """Check settings fields: each ``non_negative`` one a duration [s], a finite number in
    ``[0, MAX_DURATION]``; each ``positive`` one a finite number > 0.

    Raises:
        ParameterError: the first that is not, named, with its value.
    """
    for names, strict in ((non_negative, False), (positive, True)):
        for name in names:
            value = getattr(settings, name)
            if not (_is_finite_number(value) and (value > 0 if strict else 0 <= value <= MAX_DURATION)):
                bound = "> 0" if strict else f"in [0, {MAX_DURATION:g}] s (every step is simulated, recorded)"
                raise ParameterError(f"got {value!r}; must be a finite number {bound}", field=name)


@dataclass(frozen=True)
class SoleBox:
    """The contact rectangle of one foot, as placed in the MuJoCo model.

    Attributes:
        side: ``left`` or ``right``.
        length, width: rectangle size along the sole's x and y axes [m].
        joint: the robot joint whose child body carries the foot.
        T_joint_sole: sole frame (centre of the rectangle, z up) in that joint's frame, 4×4.
        T_joint_foot: the robot's foot frame (``robot.frame_ids[side + '_foot']``) in it, 4×4.
        source: where the rectangle comes from (``robot.soles``, ``collision box``, ``default``, ...).
    """

    side: str
    length: float
    width: float
    joint: str
    T_joint_sole: np.ndarray
    T_joint_foot: np.ndarray
    source: str


@dataclass
class SimModel:
    """A compiled MuJoCo model of a qpgait robot and the maps between the two.

    Attributes:
        robot: the qpgait robot.
        model: the compiled ``mujoco.MjModel``.
        settings: how it was built.
        gains: the servo gains.
        soles: side → :class:`SoleBox`.
        qpos_adr: ``qpos`` address of each of ``robot.joint_names`` (int array).
        dof_adr: ``qvel`` address of each joint (int array).
        actuator: actuator index of each joint (int array).
        base_body: MuJoCo body id of the base.
        free_qpos_adr, free_dof_adr: addresses of the free joint (position xyz + quaternion wxyz,
            linear + angular velocity).
        sole_site, foot_site: side → MuJoCo site id at the sole's centre / at the robot's foot frame.
        floor_geom: geom id of the floor plane (its height is set per replay).
        locked: joints of the URDF removed from the model, name → value held [rad or m].
    """

    robot: Robot
    model: Any
    settings: ModelSettings
    gains: ServoGains
    soles: dict[str, SoleBox]
    qpos_adr: np.ndarray
    dof_adr: np.ndarray
    actuator: np.ndarray
    base_body: int
    free_qpos_adr: int
    free_dof_adr: int
    sole_site: dict[str, int]
    foot_site: dict[str, int]
    floor_geom: int
    locked: dict[str, float] = field(default_factory=dict)

    def set_floor_height(self, z: float) -> None:
        """Put the floor plane at height ``z`` [m]."""
        self.model.geom_pos[self.floor_geom] = (0.0, 0.0, z)

    def set_state(self, data: Any, T_world_base: np.ndarray, q: np.ndarray) -> None:
        """Write a base pose (4×4) and joint positions (robot order) [rad] into ``data``, at rest."""
        import mujoco

        data.qvel[:] = 0.0
        a = self.free_qpos_adr
        data.qpos[a : a + 3] = T_world_base[:3, 3]
        quat = np.empty(4)
        mujoco.mju_mat2Quat(quat, np.ascontiguousarray(T_world_base[:3, :3]).ravel())
        data.qpos[a + 3 : a + 7] = quat
        data.qpos[self.qpos_adr] = q
        mujoco.mj_kinematics(self.model, data)
        mujoco.mj_comPos(self.model, data)

    def joint_positions(self, data: Any) -> np.ndarray:
        """Joint positions of ``data`` in ``robot.joint_names`` order [rad]."""
        return data.qpos[self.qpos_adr].copy()

    def describe(self) -> dict[str, Any]:
        """The model's settings, gains rule and per-joint values, for ``sim.json``."""
        g = self.gains
        names = self.robot.joint_names
        return {
            **asdict(self.settings),
            "servo": {
                "law": "tau = kp (q_ref - q) + kd (dq_ref - dq), clipped to the URDF effort limit",
                "rule": (
                    "kp = max(I w^2, (G + F) / gravity_deflection), kd = 2 zeta sqrt(kp I); I, G = inertia "
                    "about the joint axis and largest gravity torque, at home, of the links the joint "
                    "moves (the larger side for joints between the base and a foot); F = the URDF's "
                    "joint friction; w = bandwidth_ratio * sqrt(g / leg_length); armature (integrators "
                    "explicit in position only) = max(0, kp (timestep / stability)^2 - I_min)"
                    + (
                        "; then kp = min(kp, stiffness_bound * mass * leg_length), kd = damping_time * kp"
                        if self.settings.stiffness_bound is not None
                        else ""
                    )
                ),
                "omega_rad_s": g.omega,
                "kp": dict(zip(names, map(float, g.kp))),
                "kd": dict(zip(names, map(float, g.kd))),
                "inertia_kg_m2": dict(zip(names, map(float, g.inertia))),
                "gravity_load_N_m": dict(zip(names, map(float, g.gravity_load))),
                "armature_kg_m2": dict(zip(names, map(float, g.armature))),
                "effort_limit": dict(zip(names, map(_finite_or_none, g.effort_limit))),
            },
            "soles": {
                s: {"length_m": b.length, "width_m": b.width, "source": b.source}
                for s, b in self.soles.items()
            },
            "locked_joints": dict(self.locked),
        }


def _finite_or_none(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


# ----------------------------------------------------------------------------------- soles
def _se3_matrix(M: pin.SE3) -> np.ndarray:
    return np.array(M.homogeneous)


def sole_geometry(robot: Robot) -> dict[str, SoleBox]:
    """Each foot's contact rectangle, on the joint that carries the foot.

    From ``robot.soles`` (found by :mod:`qpgait.robot.soles` from the spec or the URDF's collision
    geometry; the foot frame is the sole's centre); a robot built without them gets a rectangle of
    :data:`DEFAULT_SOLE_PER_LEG` × leg length centred on the foot frame.
    """
    model = robot.model
    soles = getattr(robot, "soles", None) or {}
    out = {}
    for side in SIDES:
        frame = model.frames[robot.frame_ids[f"{side}_foot"]]
        T_joint_foot = _se3_matrix(frame.placement)
        sole = soles.get(side)
        if sole is not None and sole.length > 0 and sole.width > 0:
            length, width, source = float(sole.length), float(sole.width), f"robot.soles ({sole.source})"
        else:
            length, width = (k * robot.leg_length for k in DEFAULT_SOLE_PER_LEG)
            source = "default"
            log.warning(
                "%s %s sole: no size known; using %.0f x %.0f mm at the foot frame",
                robot.name,
                side,
                length * 1e3,
                width * 1e3,
            )
        out[side] = SoleBox(
            side, length, width, model.names[frame.parentJoint], T_joint_foot, T_joint_foot, source
        )
    return out


# ----------------------------------------------------------------------------------- the model
def build_sim_model(
    robot: Robot, settings: ModelSettings | None = None, *, edit: Callable[[Any], None] | None = None
) -> SimModel:
    """Convert ``robot`` into a MuJoCo model (see the module docstring); ``edit`` is called with
    the :class:`mujoco.MjSpec` just before it is compiled (to add terrain, say).

    Raises:
        MujocoMissingError: mujoco is not installed.
        InputError: MuJoCo cannot import or compile the URDF, or the joints do not match the robot's.
        SimModelError: MuJoCo compiles the URDF but not the model qpgait made of it (a qpgait bug).
    """
    mujoco = require_mujoco()
    settings = settings or ModelSettings()
    text = urdf_for_mujoco(str(robot.urdf_path))
    spec = import_urdf(mujoco, text, str(robot.urdf_path))
    spec.modelname = robot.name
    spec.option.timestep = settings.timestep
    spec.option.gravity = [0.0, 0.0, -settings.gravity]
    integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{settings.integrator.upper()}", None)
    if integrator is None:
        known = ", ".join(n[6:].lower() for n in mujoco.mjtIntegrator.__members__)
        hint = (
            " (it needs MuJoCo >= 3.13: pip install -U mujoco)" if settings.integrator == "discrete" else ""
        )
        raise InputError(
            f"MuJoCo {mujoco.__version__} has no integrator {settings.integrator!r}{hint}; it has: {known}",
            field="integrator",
        )
    spec.option.integrator = integrator

    # joints: exactly the robot's
    wanted = set(robot.joint_names)
    home = {**{j: 0.0 for j in robot.locked_joints}, **dict(robot.spec.home)}
    locked: dict[str, float] = {}
    for joint in list(spec.joints):
        if joint.name in wanted:
            continue
        value = float(home.get(joint.name, 0.0))
        if joint.name not in robot.locked_joints:
            log.warning("%s: URDF joint %r is not a robot joint; held at %.3f", robot.name, joint.name, value)
        lock_joint(mujoco, joint, value)
        spec.delete(joint)
        locked[joint.name] = value
    present = {j.name for j in spec.joints}
    missing = [j for j in robot.joint_names if j not in present]
    if missing:
        raise InputError(f"MuJoCo's import of the URDF lacks joints {missing}", source=str(robot.urdf_path))

    base_name = robot.frames["base"]
    base = spec.body(base_name)
    if base is None or base.parent.name != spec.worldbody.name:
        raise InputError(f"base link {base_name!r} is not the root body of MuJoCo's import")
    base.add_freejoint(name="qpgait_base")

    # floor and soles: the only geoms, the soles collide with the floor only
    spec.worldbody.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[0.0, 0.0, 0.05],
        contype=1,
        conaffinity=2,
        friction=[settings.friction, 0.005, 0.0001],
        solref=[settings.contact_time(), 1.0],
    )
    soles = sole_geometry(robot)
    thickness = settings.sole_thickness_per_leg * robot.leg_length
    for side, sole in soles.items():
        body = spec.joint(sole.joint).parent
        R = sole.T_joint_sole[:3, :3]
        quat = np.empty(4)
        mujoco.mju_mat2Quat(quat, np.ascontiguousarray(R).ravel())
        centre = sole.T_joint_sole[:3, 3] + R[:, 2] * (0.5 * thickness)
        body.add_geom(
            name=f"{side}_sole",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[0.5 * sole.length, 0.5 * sole.width, 0.5 * thickness],
            pos=centre,
            quat=quat,
            contype=2,
            conaffinity=1,
            friction=[settings.friction, 0.005, 0.0001],
            solref=[settings.contact_time(), 1.0],
            mass=0.0,
            density=0.0,
        )
        body.add_site(name=f"{side}_sole", pos=sole.T_joint_sole[:3, 3], quat=quat)
        fq = np.empty(4)
        mujoco.mju_mat2Quat(fq, np.ascontiguousarray(sole.T_joint_foot[:3, :3]).ravel())
        body.add_site(name=f"{side}_foot", pos=sole.T_joint_foot[:3, 3], quat=fq)

    # servos
    gains = servo_gains(robot, settings)
    for i, name in enumerate(robot.joint_names):
        joint = spec.joint(name)
        joint.armature = float(joint.armature + gains.armature[i])
        act = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_position(kp=float(gains.kp[i]), kv=float(gains.kd[i]))
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE
        if np.isfinite(gains.effort_limit[i]):
            act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
            act.forcerange = [-gains.effort_limit[i], gains.effort_limit[i]]
        else:
            act.forcelimited = mujoco.mjtLimited.mjLIMITED_FALSE
    if edit is not None:
        edit(spec)
    try:
        model = spec.compile()
    except ValueError as exc:
        raise compile_error(mujoco, text, robot, exc) from exc

    def oid(kind, name: str) -> int:
        i = mujoco.mj_name2id(model, kind, name)
        if i < 0:  # every name looked up is the robot's or one qpgait gave
            raise SimModelError(f"{robot.name}: MuJoCo model has no {kind.name[6:].lower()} {name!r}")
        return int(i)

    jids = [oid(mujoco.mjtObj.mjOBJ_JOINT, n) for n in robot.joint_names]
    free = oid(mujoco.mjtObj.mjOBJ_JOINT, "qpgait_base")
    sim = SimModel(
        robot=robot,
        model=model,
        settings=settings,
        gains=gains,
        soles=soles,
        qpos_adr=np.array([model.jnt_qposadr[j] for j in jids], dtype=int),
        dof_adr=np.array([model.jnt_dofadr[j] for j in jids], dtype=int),
        actuator=np.array([oid(mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in robot.joint_names], dtype=int),
        base_body=oid(mujoco.mjtObj.mjOBJ_BODY, base_name),
        free_qpos_adr=int(model.jnt_qposadr[free]),
        free_dof_adr=int(model.jnt_dofadr[free]),
        sole_site={s: oid(mujoco.mjtObj.mjOBJ_SITE, f"{s}_sole") for s in SIDES},
        foot_site={s: oid(mujoco.mjtObj.mjOBJ_SITE, f"{s}_foot") for s in SIDES},
        floor_geom=oid(mujoco.mjtObj.mjOBJ_GEOM, "floor"),
        locked=locked,
    )
    log.info(
        "%s in MuJoCo %s: %d joints, servo %.1f rad/s, soles %s",
        robot.name,
        mujoco.__version__,
        len(jids),
        gains.omega,
        ", ".join(f"{s} {b.length * 1e3:.0f}x{b.width * 1e3:.0f} mm" for s, b in soles.items()),
    )
    return sim
