"""MuJoCo's import of a robot's URDF for :func:`qpgait.sim.build_sim_model`: the URDF text MuJoCo
reads (no meshes, no ``<mimic>``), its compiler options, folding a joint into its body, and whose
fault a model that does not compile is."""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET

import numpy as np

from qpgait.errors import InputError, QpgaitError
from qpgait.robot import Robot

log = logging.getLogger(__name__)

_STRIPPED_LINK_TAGS = ("visual", "collision")
_STRIPPED_ROBOT_TAGS = ("transmission", "gazebo", "mujoco", "material")
_STRIPPED_JOINT_TAGS = ("mimic",)


class SimModelError(QpgaitError):
    """MuJoCo rejects the model qpgait built of a robot whose URDF MuJoCo itself reads: a fault of
    the conversion (a qpgait bug to report), not bad input; the message is one line."""


def urdf_for_mujoco(path: str) -> str:
    """The URDF at ``path`` as text for MuJoCo's importer: without visuals, collisions,
    transmissions, gazebo/mujoco tags, and without the joints' ``<mimic>`` tags.

    A mimic joint is an independent joint in the robot's pinocchio model (``buildModelFromUrdf``
    without ``mimic=True``), which :func:`qpgait.robot.build_robot` locks at home (a mimic joint in
    a limb is refused): the plan never moves one. MuJoCo must read it the same way, so
    :func:`qpgait.sim.build_sim_model` holds it at home with the other joints outside the robot. Left in,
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


def lock_joint(mujoco, joint, value: float) -> None:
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


def import_urdf(mujoco, text: str, source: str):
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


def compile_error(mujoco, text: str, robot: Robot, exc: ValueError) -> QpgaitError:
    """The error for a model that does not compile: the URDF's (:class:`InputError`) when MuJoCo's
    import of it does not compile either, else qpgait's (:class:`SimModelError`)."""
    source = str(robot.urdf_path)
    try:
        import_urdf(mujoco, text, source).compile()
    except ValueError as raw:
        return InputError(f"MuJoCo cannot compile the URDF: {_mujoco_message(raw)}", source=source)
    return SimModelError(
        f"{robot.name}: MuJoCo {mujoco.__version__} cannot compile qpgait's model of the robot, though it "
        f"compiles the URDF ({source}): {_mujoco_message(exc)} (a qpgait bug: please report it)"
    )
