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
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from qpgait.errors import InputError, ParameterError, QpgaitError
from qpgait.robot import Robot

log = logging.getLogger(__name__)

SIDES = ("left", "right")
MUJOCO_HINT = 'pip install "qpgait[sim]"'
DEFAULT_SOLE_PER_LEG = (0.22 / 0.6, 0.10 / 0.6)
"""(length, width) of a sole per metre of leg when the robot says nothing of its soles."""

_STRIPPED_LINK_TAGS = ("visual", "collision")
_STRIPPED_ROBOT_TAGS = ("transmission", "gazebo", "mujoco", "material")
_STRIPPED_JOINT_TAGS = ("mimic",)

TIMESTEP_RANGE = (1e-4, 6e-4)
"""Allowed simulation steps [s]. The servo gains and the contacts are designed for 0.5 ms; from 0.1 to
0.6 ms the built-in robots' walks replay with the same verdicts (docs/simulate.md, "Integrator and
timestep"). Longer steps lose the light swing ankles: at 0.75 ms the G1's ankle-pitch servo
saturates (a 0.1 rad tracking error), at 1 ms the G1 falls and Talos' ankle lags 0.15 rad; at 1 s
MuJoCo diverges. Fast walks (short steps of big strides) may need shorter steps than the default:
a servo loop too stiff for the step saturates (qpgait simulate then says so). Below 0.1 ms
nothing changes but the cost: every step is simulated and recorded."""
#: a contact's time constant is at least this many time steps (MuJoCo advises at least 2)
CONTACT_TIMESTEPS = 4
#: the default contact time constant, in time steps (ModelSettings.contact_timeconst)
CONTACT_STEPS_DEFAULT = 14
MAX_DURATION = 60.0
"""Longest settle / hold / after-fall time [s]: the robot comes to rest within a second (servo and
contact time constants of 20–30 ms); each further second is 2000 steps simulated and recorded."""


class MujocoMissingError(InputError):
    """MuJoCo (the ``mujoco`` package) is not installed."""


class SimModelError(QpgaitError):
    """MuJoCo rejects the model qpgait built of a robot whose URDF MuJoCo itself reads: a fault of
    the conversion (a qpgait bug to report), not bad input; the message is one line."""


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
            default): :data:`CONTACT_STEPS_DEFAULT` time steps, 7 ms at 0.5 ms. MuJoCo's own
            default, 20 ms, is a rubbery floor: under the G1 (33 kg on 6 cm wide soles) the stance
            foot rocks by 0.015 rad and the CoP strays 21 mm (rms, sideways) from the plan's ZMP;
            at 7 ms the sole stays within 0.002 rad and the CoP within 5 mm. A stiffer contact
            stiffens the stance ankle's servo loop too, which the time step must resolve: hence
            the scaling with the step.
        sole_thickness_per_leg: sole box thickness per metre of leg [m/m] (only its bottom face
            touches the floor).
        gravity: gravity [m/s²] (along −z).
    """

    timestep: float = 5e-4
    integrator: str = "discrete"
    bandwidth_ratio: float = 10.0
    damping_ratio: float = 1.0
    gravity_deflection: float = 0.01
    stability: float = 0.25
    friction: float = 1.0
    contact_timeconst: float | None = None
    sole_thickness_per_leg: float = 0.02
    gravity: float = 9.81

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
        ))  # fmt: skip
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
        return CONTACT_STEPS_DEFAULT * self.timestep if tc is None else float(tc)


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


@dataclass(frozen=True)
class ServoGains:
    """Per-joint servo gains, in ``robot.joint_names`` order.

    Attributes:
        inertia: inertia the gains are computed for [kg·m²] (kg for prismatic joints).
        inertia_min: lightest inertia the joint can see (swinging only its distal links) [kg·m²].
        gravity_load: largest static gravity torque it holds [N·m] (:func:`joint_loads`).
        kp: stiffness [N·m/rad]; kd: damping [N·m·s/rad].
        armature: added joint armature [kg·m²] (numerical stability, see :func:`servo_gains`).
        effort_limit: force range of the servo [N·m] (``inf``: none in the URDF).
        omega: servo natural frequency at ``inertia`` [rad/s].
    """

    inertia: np.ndarray
    inertia_min: np.ndarray
    gravity_load: np.ndarray
    kp: np.ndarray
    kd: np.ndarray
    armature: np.ndarray
    effort_limit: np.ndarray
    omega: float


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


# ----------------------------------------------------------------------------------- URDF text
def urdf_for_mujoco(path: str) -> str:
    """The URDF at ``path`` as text for MuJoCo's importer: without visuals, collisions,
    transmissions, gazebo/mujoco tags, and without the joints' ``<mimic>`` tags.

    A mimic joint is an independent joint in the robot's pinocchio model (``buildModelFromUrdf``
    without ``mimic=True``), which :func:`qpgait.robot.build_robot` locks at home (a mimic joint in
    a limb is refused): the plan never moves one. MuJoCo must read it the same way, so
    :func:`build_sim_model` holds it at home with the other joints outside the robot. Left in,
    each ``<mimic>`` would become a joint equality constraint naming a joint the model no longer
    has (the model does not compile), or coupling joints the plan moves on their own.

    Raises:
        InputError: the file cannot be read or parsed as XML.
    """
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise InputError(f"cannot read the URDF: {exc}", source=str(path)) from None
    for link in root.iter("link"):
        for tag in _STRIPPED_LINK_TAGS:
            for e in link.findall(tag):
                link.remove(e)
    stripped = 0
    for joint in root.iter("joint"):
        for tag in _STRIPPED_JOINT_TAGS:
            for e in joint.findall(tag):
                joint.remove(e)
                stripped += 1
    if stripped:
        log.debug("%s: %d <mimic> tags removed (mimic joints are held at home)", path, stripped)
    for e in list(root):
        if e.tag in _STRIPPED_ROBOT_TAGS:
            root.remove(e)
    return ET.tostring(root, encoding="unicode")


def _mujoco_message(exc: BaseException) -> str:
    """MuJoCo's error message on one line (its lines joined by ``; ``)."""
    return "; ".join(line.strip() for line in str(exc).splitlines() if line.strip())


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


# ----------------------------------------------------------------------------------- gains
def joint_loads(robot: Robot, q: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Inertia and gravity load of the links on each joint's two sides, at posture ``q`` (home).

    For joint i with unit twist m_i (world frame, at the world origin), the distal links' spatial
    inertia Y_far and the other links' Y_near give ``I_far = m_iᵀ Y_far m_i`` (the fixed-base mass
    matrix's diagonal) and ``I_near = m_iᵀ Y_near m_i``: what the joint swings when its distal end
    (a stance foot) is held on the ground. The gravity load of a side is its largest static
    gravity torque, ``m g ρ`` with ρ the distance of its centre of mass from the joint axis.

    Returns:
        ``(inertia, inertia_min, gravity_load)`` in robot joint order [kg·m², kg·m², N·m]: for joints
        between the base and a foot (either side can be the moving one) the larger inertia, the
        smaller one and the larger load; for the others those of the distal side.
    """
    model = robot.model
    data = model.createData()
    q = robot.q_home if q is None else q
    g = 9.81
    pin.forwardKinematics(model, data, q)
    J = pin.computeJointJacobians(model, data, q)
    Y = [np.array(data.oMi[i].act(model.inertias[i]).matrix()) for i in range(model.njoints)]
    mass = np.array([model.inertias[i].mass for i in range(model.njoints)])
    p_world_c = np.array([data.oMi[i].act(model.inertias[i].lever) for i in range(model.njoints)])
    Y_total = sum(Y)
    m_total = float(mass.sum())
    mc_total = mass @ p_world_c
    on_foot_chain = set()
    for side in SIDES:
        jf = model.frames[robot.frame_ids[f"{side}_foot"]].parentJoint
        on_foot_chain.update(int(j) for j in model.supports[jf] if j > 0)

    def load(m: float, mc: np.ndarray, axis: np.ndarray, p_axis: np.ndarray, revolute: bool) -> float:
        if m <= 0:
            return 0.0
        if not revolute:
            return m * g
        r = mc / m - p_axis
        return m * g * float(np.linalg.norm(r - (r @ axis) * axis))

    inertia = np.empty(model.nv)
    inertia_min = np.empty(model.nv)
    gravity = np.empty(model.nv)
    for i in range(1, model.njoints):
        v = model.idx_vs[i]
        m = J[:, v]
        sub = list(model.subtrees[i])
        Y_far = sum(Y[j] for j in sub)
        I_far = float(m @ Y_far @ m)
        I_near = float(m @ (Y_total - Y_far) @ m)
        w = m[3:]
        revolute = bool(np.linalg.norm(w) > 1e-9)
        axis = w / np.linalg.norm(w) if revolute else m[:3] / np.linalg.norm(m[:3])
        p_axis = data.oMi[i].translation
        m_far = float(mass[sub].sum())
        mc_far = mass[sub] @ p_world_c[sub]
        G_far = load(m_far, mc_far, axis, p_axis, revolute)
        G_near = load(m_total - m_far, mc_total - mc_far, axis, p_axis, revolute)
        if i in on_foot_chain:
            inertia[v], inertia_min[v] = max(I_far, I_near), min(I_far, I_near)
            gravity[v] = max(G_far, G_near)
        else:
            inertia[v] = inertia_min[v] = I_far
            gravity[v] = G_far
    return inertia, inertia_min, gravity


def servo_gains(robot: Robot, settings: ModelSettings) -> ServoGains:
    """Servo gains from the robot's mass distribution and size.

    ``ω = bandwidth_ratio · sqrt(g / leg_length)`` (a multiple of the robot's inverted-pendulum
    frequency, so a bigger robot gets slower servos). Per joint, with ``I`` and the gravity load
    ``G`` of :func:`joint_loads` and the URDF's Coulomb friction ``F``: ``kp = max(I ω², (G + F) /
    gravity_deflection)`` (at least stiff enough that its largest static load deflects it by
    ``gravity_deflection``; the two agree for a point mass at leg length when
    ``gravity_deflection = 1 / bandwidth_ratio²``), ``kd = 2 ζ
    sqrt(kp I)``. Force range: the URDF's effort limit. Under an integrator explicit in position
    (all but ``discrete``) a servo is stable only while ``ω_n · timestep`` stays small on the
    lightest inertia it drives (a swing foot on the ankle servo), so there joint armature
    ``a = max(0, kp (timestep / stability)² − I_min)`` is added; ``discrete`` needs none.
    """
    inertia, inertia_min, gravity = joint_loads(robot)
    friction = np.nan_to_num(np.abs(np.array(robot.model.friction, dtype=float)))
    omega = settings.bandwidth_ratio * np.sqrt(settings.gravity / robot.leg_length)
    kp = np.maximum(inertia * omega**2, (gravity + friction) / settings.gravity_deflection)
    kd = 2.0 * settings.damping_ratio * np.sqrt(kp * inertia)
    if settings.integrator == "discrete":  # implicit in position: stable at any stiffness
        armature = np.zeros_like(kp)
    else:
        armature = np.maximum(0.0, kp * (settings.timestep / settings.stability) ** 2 - inertia_min)
    effort = np.array(robot.model.effortLimit, dtype=float)
    effort = np.where(np.isfinite(effort) & (effort > 0), effort, np.inf)
    return ServoGains(inertia, inertia_min, gravity, kp, kd, armature, effort, float(omega))


# ----------------------------------------------------------------------------------- the model
def _quat_axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    return np.array([np.cos(angle / 2), *(np.sin(angle / 2) * axis)])


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


def _quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    return _quat_mul(_quat_mul(q, np.array([0.0, *v])), q * np.array([1, -1, -1, -1]))[1:]


def _lock_joint(mujoco, joint, value: float) -> None:
    """Fold a hinge or slide joint at ``value`` into its body's pose (the joint is then deleted)."""
    body = joint.parent
    quat = np.asarray(body.quat, dtype=float)
    quat = quat / np.linalg.norm(quat)
    pos = np.asarray(body.pos, dtype=float)
    axis = np.asarray(joint.axis, dtype=float)
    if joint.type == mujoco.mjtJoint.mjJNT_HINGE:
        r = _quat_axis_angle(axis, value)
        p = np.asarray(joint.pos, dtype=float)  # the rotation is about the joint's anchor
        body.pos = pos + _quat_rotate(quat, p - _quat_rotate(r, p))
        body.quat = _quat_mul(quat, r)
    elif joint.type == mujoco.mjtJoint.mjJNT_SLIDE:
        body.pos = pos + _quat_rotate(quat, value * axis / np.linalg.norm(axis))
    else:
        raise InputError(f"cannot lock joint {joint.name!r} of type {joint.type}")


def _import_urdf(mujoco, text: str, source: str):
    """MuJoCo's import of the URDF ``text`` as a :class:`mujoco.MjSpec`, with qpgait's compiler options.

    Raises:
        InputError: MuJoCo cannot import it.
    """
    try:
        spec = mujoco.MjSpec.from_string(text)
    except ValueError as exc:
        raise InputError(f"MuJoCo cannot import the URDF: {_mujoco_message(exc)}", source=source) from None
    spec.compiler.fusestatic = True
    spec.compiler.discardvisual = True
    spec.compiler.boundmass = 1e-6
    spec.compiler.boundinertia = 1e-9
    # an inertia that breaks the triangle inequality (A + B >= C: no rigid body has it, e.g.
    # Romeo's shoulder links) is moved to the nearest one that does, as pinocchio takes it as given
    spec.compiler.balanceinertia = True
    return spec


def _compile_error(mujoco, text: str, robot: Robot, exc: ValueError) -> QpgaitError:
    """The error for a model that does not compile: the URDF's (:class:`InputError`) when MuJoCo's
    import of it does not compile either, else qpgait's (:class:`SimModelError`)."""
    source = str(robot.urdf_path)
    try:
        _import_urdf(mujoco, text, source).compile()
    except ValueError as raw:
        return InputError(f"MuJoCo cannot compile the URDF: {_mujoco_message(raw)}", source=source)
    return SimModelError(
        f"{robot.name}: MuJoCo {mujoco.__version__} cannot compile qpgait's model of the robot, though it "
        f"compiles the URDF ({source}): {_mujoco_message(exc)} (a qpgait bug: please report it)"
    )


def build_sim_model(robot: Robot, settings: ModelSettings | None = None) -> SimModel:
    """Convert ``robot`` into a MuJoCo model (see the module docstring).

    Raises:
        MujocoMissingError: mujoco is not installed.
        InputError: MuJoCo cannot import or compile the URDF, or the joints do not match the robot's.
        SimModelError: MuJoCo compiles the URDF but not the model qpgait made of it (a qpgait bug).
    """
    mujoco = require_mujoco()
    settings = settings or ModelSettings()
    text = urdf_for_mujoco(str(robot.urdf_path))
    spec = _import_urdf(mujoco, text, str(robot.urdf_path))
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
        _lock_joint(mujoco, joint, value)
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
    try:
        model = spec.compile()
    except ValueError as exc:
        raise _compile_error(mujoco, text, robot, exc) from exc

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
