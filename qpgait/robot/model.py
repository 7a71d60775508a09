"""The :class:`Robot`: a fixed-base pinocchio model rooted at the pelvis, plus its humanoid layout."""

from __future__ import annotations

import difflib
import logging
import os
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pinocchio as pin

from qpgait.errors import RobotSpecError, UnknownNameError
from qpgait.robot.frames import frame_id, reduced_model
from qpgait.robot.resources import (
    DATA_DIR,
    check_moved_mass,
    check_urdf_physics,
    resolve_urdf,
    urdf_geometry,
    urdf_model,
)
from qpgait.robot.soles import DEFAULT_SOLE_PER_LEG, Sole, sole_from_collision
from qpgait.robot.spec import FRAME_KEYS, LIMB_KEYS, ExtraFrame, RobotSpec, load_spec

log = logging.getLogger(__name__)

BUILTIN_ROBOTS: dict[str, str] = {
    "paper24": "paper24.yaml",
    "talos": "talos.yaml",
    "g1": "g1.yaml",
}


@dataclass(frozen=True, eq=False)
class Robot:
    """A humanoid robot as qpgait sees it.

    Attributes:
        name: robot name.
        model: fixed-base ``pinocchio.Model`` whose root body is the base (pelvis); one DOF per
            joint, so ``nq == nv`` and ``q`` is in model order.
        joint_names: joint names in ``q`` order.
        limbs: limb key (``left_leg``, ``right_leg``, ``left_arm``, ``right_arm``, ``torso``,
            ``head``) → joint names.
        limb_index: limb key → indices into ``q`` (int arrays).
        frames: frame key (``left_foot``, ``right_foot``, ``left_hand``, ``right_hand``, ``head``,
            ``base``) → frame name in ``model`` (hands and head may be None). The feet are the
            *soles* (see ``soles``): the spec's foot frame when it is the sole, else a frame
            ``<foot frame>_sole`` that qpgait adds at the sole's centre.
        frame_ids: frame key → frame index in ``model`` (only the keys that are set).
        q_home: home posture [rad] (bent knees), shape (nq,).
        q_min, q_max: joint position limits [rad], shape (nq,).
        mass: total mass [kg].
        leg_length: hip centre (where the hip joints' axes meet) to the sole's centre with every
            joint at zero, i.e. straight legs [m] (mean of both legs).
        urdf_path: the URDF file the model was built from.
        spec: the validated robot spec.
        spec_path: the spec file (None for specs built in memory).
        locked_joints: joints held at home and removed from the model.
        soles: side → :class:`~qpgait.robot.soles.Sole` (contact rectangle, offset from the
            spec's foot frame).
        added_frames: frames qpgait added to the URDF's (the spec's ``extra_frames`` and the sole
            frames), name → :class:`~qpgait.robot.spec.ExtraFrame`, for peers that load the URDF.
    """

    name: str
    model: pin.Model
    joint_names: tuple[str, ...]
    limbs: Mapping[str, tuple[str, ...]]
    limb_index: Mapping[str, np.ndarray]
    frames: Mapping[str, str | None]
    frame_ids: Mapping[str, int]
    q_home: np.ndarray
    q_min: np.ndarray
    q_max: np.ndarray
    mass: float
    leg_length: float
    urdf_path: Path
    spec: RobotSpec
    spec_path: Path | None = None
    locked_joints: tuple[str, ...] = field(default_factory=tuple)
    soles: Mapping[str, Sole] = field(default_factory=dict)
    added_frames: Mapping[str, ExtraFrame] = field(default_factory=dict)

    @property
    def nq(self) -> int:
        """Number of configuration variables (= number of joints)."""
        return self.model.nq

    @property
    def nv(self) -> int:
        """Number of velocity variables (= nq for qpgait robots)."""
        return self.model.nv

    def new_data(self) -> pin.Data:
        """A fresh ``pinocchio.Data`` for ``model`` (one per thread / solver)."""
        return self.model.createData()

    def leg(self, side: str) -> str:
        """Limb key of the leg on ``side`` ("left" or "right")."""
        if side not in ("left", "right"):
            raise UnknownNameError(f"side must be 'left' or 'right', got {side!r}")
        return f"{side}_leg"

    def with_limits(self, limits: Mapping[str, tuple[float, float]], *, source: str | None = None) -> Robot:
        """Copy of this robot with some joint limits replaced ``{joint: (lo, hi)}`` [rad]."""
        q_min, q_max = self.q_min.copy(), self.q_max.copy()
        _replace_limits(self.name, self.joint_names, q_min, q_max, limits, source)
        return replace(self, q_min=q_min, q_max=q_max)

    def floating_model(self) -> pin.Model:
        """A free-flyer pinocchio model of this robot: ``q = [x, y, z, qx, qy, qz, qw, joints]``.

        Same joints (locked ones held at home), same order, same added frames (soles, extra
        frames) as :attr:`model`; for whole-body dynamics (:mod:`qpgait.dynamics`).
        """
        full = urdf_model(self.urdf_path, pin.JointModelFreeFlyer())
        if self.locked_joints:
            q_ref = _full_reference(full, self.spec)
            ids = [full.getJointId(j) for j in self.locked_joints]
            full = reduced_model(full, ids, q_ref, str(self.urdf_path))
        _add_frames(full, self.added_frames)
        return full

    def visual_model(self) -> pin.GeometryModel:
        """The URDF's visual geometry for ``model`` (meshes resolved to files where possible)."""
        full = urdf_model(self.urdf_path)
        geom = urdf_geometry(full, self.urdf_path, pin.GeometryType.VISUAL)
        if self.locked_joints:
            ids = [full.getJointId(j) for j in self.locked_joints]
            q_ref = _full_reference(full, self.spec)
            _, geom = pin.buildReducedModel(full, geom, ids, q_ref)
        return geom

    def summary(self) -> str:
        """Human-readable multi-line summary (DOF per limb, mass, leg length, frames)."""
        lines = [
            f"robot {self.name}: {self.nq} DOF, mass {self.mass:.3f} kg, leg length "
            f"{self.leg_length * 1000:.1f} mm",
            f"  urdf: {self.urdf_path}",
        ]
        for key in LIMB_KEYS:
            joints = self.limbs[key]
            lines.append(f"  {key:<10} {len(joints):>2} DOF  {', '.join(joints)}")
        for key in FRAME_KEYS:
            lines.append(f"  frame {key:<10} {self.frames[key]}")
        for side, sole in self.soles.items():
            x, y, z = (1000 * v for v in sole.p_foot_sole)
            foot = getattr(self.spec.frames, f"{side}_foot")
            lines.append(
                f"  sole {side:<5} {sole.length * 1000:.0f} x {sole.width * 1000:.0f} mm at "
                f"({x:+.1f}, {y:+.1f}, {z:+.1f}) mm from {foot} ({sole.source})"
            )
        if self.locked_joints:
            lines.append(f"  locked: {', '.join(self.locked_joints)}")
        return "\n".join(lines)


def _full_reference(full: pin.Model, spec: RobotSpec) -> np.ndarray:
    q = pin.neutral(full)
    for joint, value in spec.home.items():
        if full.existJointName(joint):
            q[full.idx_qs[full.getJointId(joint)]] = value
    return q


def _add_frames(model: pin.Model, frames: Mapping[str, ExtraFrame]) -> None:
    """Add operational frames, each rigidly attached to an existing (or earlier added) frame."""
    for name, extra in frames.items():
        parent_id = frame_id(model, extra.parent)
        parent = model.frames[parent_id]
        placement = parent.placement * pin.SE3(pin.rpy.rpyToMatrix(*extra.rpy), np.array(extra.xyz))
        model.addFrame(pin.Frame(name, parent.parentJoint, parent_id, placement, pin.FrameType.OP_FRAME))


def _replace_limits(
    robot: str,
    joint_names: tuple[str, ...],
    q_min: np.ndarray,
    q_max: np.ndarray,
    limits: Mapping[str, tuple[float, float]],
    source: str | None,
) -> list[int]:
    """Write ``limits`` ``{joint: (lo, hi)}`` [rad] into ``q_min``/``q_max``; the indices changed.

    Raises:
        RobotSpecError: an unknown joint (the nearest name suggested) or limits not finite with
            lower < upper, naming ``source`` and ``limits.<joint>``.
    """
    changed = []
    for joint, (lo, hi) in limits.items():
        if joint not in joint_names:
            near = difflib.get_close_matches(joint, joint_names, n=1)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            raise RobotSpecError(
                f"unknown joint {joint!r}{hint} (joints of {robot}: {', '.join(joint_names)})",
                source=source,
                field=f"limits.{joint}",
            )
        if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
            raise RobotSpecError(
                f"got [{lo}, {hi}]; must be finite with lower < upper [rad]",
                source=source,
                field=f"limits.{joint}",
            )
        i = joint_names.index(joint)
        q_min[i], q_max[i] = float(lo), float(hi)
        changed.append(i)
    return changed


def _mimic_joints(urdf_path: Path) -> dict[str, str]:
    """URDF joints that mimic another: name → the joint they follow."""
    import xml.etree.ElementTree as ET

    try:
        root = ET.fromstring(urdf_path.read_text(encoding="utf-8", errors="replace"))
    except ET.ParseError:
        return {}
    out = {}
    for joint in root.iter("joint"):
        mimic = joint.find("mimic")
        if mimic is not None and joint.get("name"):
            out[joint.get("name")] = mimic.get("joint", "?")
    return out


def _check_limb_structure(spec: RobotSpec, model: pin.Model, frame_ids: dict[str, int], src: str) -> None:
    """Each joint in at most one limb, each leg a chain from hip to ankle above its own foot, and
    the two feet on two different branches of the tree.

    Raises:
        RobotSpecError: a joint in two limbs (or twice in one), a leg joint that does not move its
            foot or out of hip-to-ankle order, both feet on one link or one foot below the other.
    """
    seen: dict[str, str] = {}
    for key in LIMB_KEYS:
        for joint in getattr(spec.limbs, key):
            if joint in seen:
                where = "twice" if seen[joint] == key else f"also in limbs.{seen[joint]}"
                raise RobotSpecError(f"joint {joint!r} is {where}; a joint belongs to one limb",
                                     source=src, field=f"limbs.{key}")  # fmt: skip
            seen[joint] = key
    feet = {side: model.frames[frame_ids[f"{side}_foot"]].parentJoint for side in ("left", "right")}
    for side in ("left", "right"):
        support = list(model.supports[feet[side]])  # joints from the root to the foot's, in order
        leg = getattr(spec.limbs, f"{side}_leg")
        ids = [model.getJointId(j) for j in leg]
        off = [j for j, i in zip(leg, ids) if i not in support]
        if off:
            raise RobotSpecError(
                f"{off[0]} does not move the {side} foot ({getattr(spec.frames, f'{side}_foot')}): a leg's "
                "joints are the chain from its hip to its foot",
                source=src,
                field=f"limbs.{side}_leg",
            )
        if [support.index(i) for i in ids] != sorted(support.index(i) for i in ids):
            raise RobotSpecError(f"joints {leg} are not in order from the hip to the ankle", source=src,
                                 field=f"limbs.{side}_leg")  # fmt: skip
    left, right = feet["left"], feet["right"]
    if left == right or left in model.supports[right] or right in model.supports[left]:
        raise RobotSpecError(
            f"both feet are on one branch ({spec.frames.left_foot}, {spec.frames.right_foot}): each foot "
            "needs a leg of its own",
            source=src,
            field="frames.right_foot",
        )


def _check_urdf_numbers(urdf_path: Path) -> None:
    """Masses and joint axes of the URDF (:func:`qpgait.robot.resources.check_urdf_physics`)."""
    import xml.etree.ElementTree as ET

    try:
        root = ET.fromstring(urdf_path.read_text(encoding="utf-8", errors="replace"))
    except ET.ParseError:
        return  # pinocchio parsed it: leave its own reading be
    check_urdf_physics(root, str(urdf_path))


def build_robot(
    spec: RobotSpec,
    spec_path: Path | None = None,
    *,
    limits: Mapping[str, tuple[float, float]] | None = None,
    limits_source: str | None = None,
) -> Robot:
    """Build a :class:`Robot` from a validated spec.

    Args:
        spec: the validated spec.
        spec_path: its file (for messages and relative paths).
        limits: joint limits ``{joint: (lower, upper)}`` [rad] replacing the URDF's and the spec's
            ``limits`` (e.g. a scenario's ``robot.limits``); applied before the home check.
        limits_source: where ``limits`` come from (for messages).

    Mimic joints of the URDF that no limb names are locked at home (a warning names them): qpgait
    moves every joint it keeps independently, so a follower left free would be a DOF the robot does
    not have.

    Raises:
        RobotSpecError: missing URDF, unknown joint or frame, a base that is not the root, a
            joint with more than one DOF, a mimic joint in a limb, or a home posture outside the
            limits (each joint named with its value and limits).
    """
    src = str(spec_path) if spec_path else spec.name
    spec_dir = spec_path.parent if spec_path else DATA_DIR
    urdf_path = resolve_urdf(spec.urdf, spec_dir, source=src)
    _check_urdf_numbers(urdf_path)  # (before pinocchio: its data for 500 joints takes 8 GB)
    try:
        full = urdf_model(urdf_path)
    except (RuntimeError, ValueError) as exc:
        raise RobotSpecError(f"cannot parse URDF {urdf_path}: {exc}", source=src, field="urdf") from None

    def need_joint(joint: str, where: str) -> None:
        if not full.existJointName(joint):
            raise RobotSpecError(f"joint {joint!r} is not in {urdf_path.name}", source=src, field=where)

    for key in LIMB_KEYS:
        for joint in getattr(spec.limbs, key):
            need_joint(joint, f"limbs.{key}")
    for joint in spec.home:
        need_joint(joint, f"home.{joint}")
    for joint in spec.locked:
        need_joint(joint, "locked")
    in_limbs = {j for key in LIMB_KEYS for j in getattr(spec.limbs, key)}
    overlap = in_limbs.intersection(spec.locked)
    if overlap:
        raise RobotSpecError(
            f"joints both in a limb and locked: {sorted(overlap)}", source=src, field="locked"
        )

    locked = list(spec.locked)
    mimics = _mimic_joints(urdf_path)
    bad = sorted(j for j in mimics if j in in_limbs)
    if bad:
        raise RobotSpecError(
            f"mimic joints in a limb: {', '.join(f'{j} (follows {mimics[j]})' for j in bad)}; qpgait moves "
            "every limb joint on its own: lock them (locked:) or name the joint they follow instead",
            source=src,
            field="limbs",
        )
    auto = sorted(j for j in mimics if j not in locked and full.existJointName(j))
    if auto:
        log.warning(
            "%s: mimic joints locked at home: %s", src, ", ".join(f"{j} (follows {mimics[j]})" for j in auto)
        )
        locked += auto

    q_ref = _full_reference(full, spec)
    model = reduced_model(full, [full.getJointId(j) for j in locked], q_ref, src) if locked else full
    check_moved_mass(model, src)

    for i in range(1, model.njoints):
        if model.nqs[i] != 1 or model.nvs[i] != 1:
            raise RobotSpecError(
                f"joint {model.names[i]!r} has nq={model.nqs[i]}, nv={model.nvs[i]}; qpgait needs one "
                "DOF per joint (lock it or make it revolute/prismatic with limits)",
                source=src,
            )

    added: dict[str, ExtraFrame] = {}
    for name, extra in spec.extra_frames.items():
        if not model.existFrame(extra.parent):
            raise RobotSpecError(
                f"parent frame {extra.parent!r} is not in {urdf_path.name}",
                source=src,
                field=f"extra_frames.{name}.parent",
            )
        parent = model.frames[frame_id(model, extra.parent)]
        placement = parent.placement * pin.SE3(pin.rpy.rpyToMatrix(*extra.rpy), np.array(extra.xyz))
        model.addFrame(
            pin.Frame(
                name,
                parent.parentJoint,
                frame_id(model, extra.parent),
                placement,
                pin.FrameType.OP_FRAME,
            )
        )
        added[name] = extra

    frames: dict[str, str | None] = {}
    frame_ids: dict[str, int] = {}
    for key in FRAME_KEYS:
        fname = getattr(spec.frames, key)
        frames[key] = fname
        if fname is None:
            continue
        if not model.existFrame(fname):
            raise RobotSpecError(
                f"frame {fname!r} is not in {urdf_path.name}", source=src, field=f"frames.{key}"
            )
        frame_ids[key] = frame_id(model, fname)
    _check_limb_structure(spec, model, frame_ids, src)
    soles = _find_soles(spec, full, model, frame_ids, urdf_path, src)
    for side, sole in soles.items():
        if sole.offset_is_zero:
            continue
        foot = frames[f"{side}_foot"]
        assert foot is not None
        name = f"{foot}_sole"
        parent = model.frames[frame_ids[f"{side}_foot"]]
        placement = parent.placement * pin.SE3(np.eye(3), np.array(sole.p_foot_sole))
        frame_ids[f"{side}_foot"] = model.addFrame(
            pin.Frame(name, parent.parentJoint, frame_ids[f"{side}_foot"], placement, pin.FrameType.OP_FRAME)
        )
        frames[f"{side}_foot"] = name
        added[name] = ExtraFrame(parent=foot, xyz=sole.p_foot_sole)
    base_frame = model.frames[frame_ids["base"]]
    if base_frame.parentJoint != 0 or base_frame.type != pin.FrameType.BODY:
        raise RobotSpecError(
            f"base frame {frames['base']!r} must be the URDF's root link (the robot is re-rooted "
            "at its stance foot, and its base is the root of the fixed-base model)",
            source=src,
            field="frames.base",
        )

    joint_names = tuple(model.names[i] for i in range(1, model.njoints))
    q_home = np.zeros(model.nq)
    for joint, value in spec.home.items():
        if joint in joint_names:
            q_home[model.idx_qs[model.getJointId(joint)]] = value
    q_min = np.array(model.lowerPositionLimit, dtype=float)
    q_max = np.array(model.upperPositionLimit, dtype=float)
    limit_origin: dict[int, tuple[str, str]] = {}  # joint index → (file, field) of its limits
    for origin, table in ((src, spec.limits), (limits_source or src, limits or {})):
        for i in _replace_limits(spec.name, joint_names, q_min, q_max, table, origin):
            limit_origin[i] = (origin, f"limits.{joint_names[i]}")
    model.lowerPositionLimit[:] = q_min
    model.upperPositionLimit[:] = q_max
    bad = [
        joint_names[i]
        for i in range(model.nq)
        if not (np.isfinite(q_min[i]) and np.isfinite(q_max[i]) and q_min[i] < q_max[i])
    ]
    if bad:
        raise RobotSpecError(f"joints without finite limits lower < upper: {bad}", source=src)
    outside = [i for i in range(model.nq) if not (q_min[i] <= q_home[i] <= q_max[i])]
    if outside:
        shown = "; ".join(
            f"{joint_names[i]} = {q_home[i]:+.4f} rad not in [{q_min[i]:+.4f}, {q_max[i]:+.4f}]"
            for i in outside[:6]
        )
        more = f" (and {len(outside) - 6} more)" if len(outside) > 6 else ""
        origin, where = limit_origin.get(outside[0], (src, "home"))
        raise RobotSpecError(
            f"home posture outside the joint limits: {shown}{more}; move home inside them, or widen the "
            "limits (spec limits:, or the scenario's robot.limits)",
            source=origin,
            field=where,
        )

    limbs = {key: tuple(getattr(spec.limbs, key)) for key in LIMB_KEYS}
    limb_index = {
        key: np.array([model.idx_qs[model.getJointId(j)] for j in joints], dtype=int)
        for key, joints in limbs.items()
    }
    leg_length = float(  # hip centre to sole, legs straight
        np.mean([_leg_length(model, limbs[f"{s}_leg"], frame_ids[f"{s}_foot"]) for s in ("left", "right")])
    )
    soles = {s: _default_sole(sole, leg_length) for s, sole in soles.items()}
    robot = Robot(
        name=spec.name,
        model=model,
        joint_names=joint_names,
        limbs=limbs,
        limb_index=limb_index,
        frames=frames,
        frame_ids=frame_ids,
        q_home=q_home,
        q_min=q_min,
        q_max=q_max,
        mass=float(sum(I.mass for I in model.inertias)),  # root link (universe) included
        leg_length=leg_length,
        urdf_path=urdf_path,
        spec=spec,
        spec_path=spec_path,
        locked_joints=tuple(locked),
        soles=soles,
        added_frames=added,
    )
    log.debug("loaded %s", robot.summary())
    return robot


def _find_soles(
    spec: RobotSpec, full: pin.Model, model: pin.Model, frame_ids: dict[str, int], urdf_path: Path, src: str
) -> dict[str, Sole]:
    """Each foot's sole: the spec's ``feet`` fields, the rest from the foot's collision geometry.

    A sole whose size is still unknown gets length/width 0 here (filled by :func:`_default_sole`
    once the leg length is known).
    """
    feet = spec.feet
    need_geometry = feet.sole_offset is None or feet.length is None or feet.width is None
    geom = None
    if need_geometry:
        try:
            geom = urdf_geometry(full, urdf_path, pin.GeometryType.COLLISION, source=src)
        except (RuntimeError, ValueError, OSError) as exc:  # meshes not found: the spec must tell
            log.warning(
                "%s: cannot read the collision geometry (%s); soles from the spec or defaults", src, exc
            )
    out = {}
    for side in ("left", "right"):
        foot = model.frames[frame_ids[f"{side}_foot"]]
        found = None
        if geom is not None:
            found = sole_from_collision(full, geom, model.names[foot.parentJoint], foot.placement, side)
        sign = 1.0 if side == "left" else -1.0
        if feet.sole_offset is not None:
            x, y, z = feet.sole_offset
            offset, source = (float(x), sign * float(y), float(z)), "spec"
        elif found is not None:
            offset, source = found.p_foot_sole, found.source
        else:
            offset, source = (0.0, 0.0, 0.0), "default"
        length = feet.length if feet.length is not None else (found.length if found is not None else 0.0)
        width = feet.width if feet.width is not None else (found.width if found is not None else 0.0)
        if feet.length is not None and feet.width is not None and feet.sole_offset is not None:
            source = "spec"
        out[side] = Sole(side, float(length), float(width), offset, source)
    return out


def _default_sole(sole: Sole, leg_length: float) -> Sole:
    if sole.length > 0 and sole.width > 0:
        return sole
    length = sole.length or DEFAULT_SOLE_PER_LEG[0] * leg_length
    width = sole.width or DEFAULT_SOLE_PER_LEG[1] * leg_length
    log.warning(
        "%s sole: no size in the spec (feet.length / feet.width) nor in the URDF's collision geometry; "
        "using %.0f x %.0f mm (scaled from the leg)",
        sole.side,
        length * 1000,
        width * 1000,
    )
    return replace(sole, length=length, width=width, source="default")


def hip_centre(model: pin.Model, data: pin.Data, leg: tuple[str, ...]) -> np.ndarray:
    """The hip's centre [m] in the model's frame (after forward kinematics in ``data``): the point
    nearest, in least squares, to the axes of the leg's first three joints (they meet at one point
    on most humanoids); the first joint's origin if the axes are (nearly) parallel."""
    A = np.zeros((3, 3))
    b = np.zeros(3)
    for joint in leg[:3]:
        jid = model.getJointId(joint)
        M = data.oMi[jid]
        S = model.joints[jid].shortname()
        axis_local = _joint_axis(model, jid, S)
        if axis_local is None:
            continue
        u = M.rotation @ axis_local
        u /= np.linalg.norm(u)
        P = np.eye(3) - np.outer(u, u)  # distance to the line (p, u) is |P (x - p)|
        A += P
        b += P @ M.translation
    if np.linalg.cond(A) > 1e6:
        return data.oMi[model.getJointId(leg[0])].translation.copy()
    return np.linalg.solve(A, b)


def _joint_axis(model: pin.Model, jid: int, shortname: str) -> np.ndarray | None:
    """Rotation axis of a revolute joint in its own frame, or None (prismatic and others)."""
    import re

    m = re.fullmatch(r"JointModelR(?:UB)?([XYZ])", shortname)
    if m:
        return np.eye(3)["XYZ".index(m.group(1))]
    if "Revolute" in shortname:  # unaligned axes (RevoluteUnaligned, RevoluteUnboundedUnaligned)
        inner = model.joints[jid].extract()
        if hasattr(inner, "axis"):
            return np.asarray(inner.axis, dtype=float)
    return None


def _leg_length(model: pin.Model, leg: tuple[str, ...], sole_frame: int) -> float:
    """Hip centre (:func:`hip_centre`) to the sole's centre, with every joint at zero [m]."""
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    return float(np.linalg.norm(data.oMf[sole_frame].translation - hip_centre(model, data, leg)))


def builtin_robot_names() -> list[str]:
    """Names accepted by :func:`load_robot` besides spec paths."""
    return sorted(BUILTIN_ROBOTS)


def load_robot(
    name_or_path: str | Path,
    *,
    limits: Mapping[str, tuple[float, float]] | None = None,
    limits_source: str | None = None,
) -> Robot:
    """Load a built-in robot (``paper24``, ``talos``, ``g1``) or a robot spec YAML file.

    Args:
        name_or_path: built-in name or spec path.
        limits: joint limits ``{joint: (lower, upper)}`` [rad] replacing the URDF's (applied before
            the home posture is checked against them); limits_source names where they come from.

    Raises:
        UnknownNameError: neither a built-in name nor an existing file.
        RobotSpecError: the spec or its URDF is invalid.
    """
    key = str(name_or_path)
    if key in BUILTIN_ROBOTS:
        spec, path = load_spec(DATA_DIR / BUILTIN_ROBOTS[key])
        return build_robot(spec, path, limits=limits, limits_source=limits_source)
    path = Path(key)
    if path.suffix.lower() in (".yaml", ".yml") or path.exists() or "/" in key or os.sep in key:
        spec, path = load_spec(path)
        return build_robot(spec, path, limits=limits, limits_source=limits_source)
    raise UnknownNameError(
        f"unknown robot {key!r}; built-in robots: {', '.join(builtin_robot_names())} "
        "(or give the path to a robot spec .yaml)"
    )
