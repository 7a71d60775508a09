"""Servo gains of the MuJoCo replay from a robot's mass distribution and size
(:func:`servo_gains`, and the per-joint inertias and gravity loads they rest on: :func:`joint_loads`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from qpgait.robot import Robot

if TYPE_CHECKING:
    from qpgait.sim.model import ModelSettings

_SIDES = ("left", "right")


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
    for side in _SIDES:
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

    With ``settings.stiffness_bound`` set, ``kp`` is then capped at ``stiffness_bound · mass ·
    leg_length`` and ``kd = damping_time · kp`` on every joint (a softer position-servo robot).
    """
    inertia, inertia_min, gravity = joint_loads(robot)
    friction = np.nan_to_num(np.abs(np.array(robot.model.friction, dtype=float)))
    omega = settings.bandwidth_ratio * np.sqrt(settings.gravity / robot.leg_length)
    kp = np.maximum(inertia * omega**2, (gravity + friction) / settings.gravity_deflection)
    kd = 2.0 * settings.damping_ratio * np.sqrt(kp * inertia)
    if settings.stiffness_bound is not None:
        kp = np.minimum(kp, settings.stiffness_bound * robot.mass * robot.leg_length)
        kd = settings.damping_time * kp
    if settings.integrator == "discrete":  # implicit in position: stable at any stiffness
        armature = np.zeros_like(kp)
    else:
        armature = np.maximum(0.0, kp * (settings.timestep / settings.stability) ** 2 - inertia_min)
    effort = np.array(robot.model.effortLimit, dtype=float)
    effort = np.where(np.isfinite(effort) & (effort > 0), effort, np.inf)
    return ServoGains(inertia, inertia_min, gravity, kp, kd, armature, effort, float(omega))
