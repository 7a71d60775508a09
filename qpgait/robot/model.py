"""The :class:`Robot`: a fixed-base pinocchio model rooted at the pelvis, plus its humanoid layout."""

from __future__ import annotations

import logging
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pinocchio as pin

from qpgait.errors import RobotSpecError, UnknownNameError
from qpgait.robot.resources import DATA_DIR, package_dirs_for, resolve_urdf
from qpgait.robot.spec import FRAME_KEYS, LIMB_KEYS, RobotSpec, load_spec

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
            ``base``) → frame name in ``model`` (hands and head may be None).
        frame_ids: frame key → frame index in ``model`` (only the keys that are set).
        q_home: home posture [rad] (bent knees), shape (nq,).
        q_min, q_max: joint position limits [rad], shape (nq,).
        mass: total mass [kg].
        leg_length: hip-pitch axis to foot frame with straight legs [m] (mean of both legs).
        urdf_path: the URDF file the model was built from.
        spec: the validated robot spec.
        spec_path: the spec file (None for specs built in memory).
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

    def with_limits(
        self, limits: Mapping[str, tuple[float, float]], *, source: str | None = None
    ) -> Robot:
        """Copy of this robot with some joint limits replaced ``{joint: (lo, hi)}`` [rad]."""
        q_min = self.q_min.copy()
        q_max = self.q_max.copy()
        for joint, (lo, hi) in limits.items():
            if joint not in self.joint_names:
                raise RobotSpecError(
                    f"unknown joint {joint!r}; joints of {self.name}: {', '.join(self.joint_names)}",
                    source=source,
                    field=f"limits.{joint}",
                )
            if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
                raise RobotSpecError(
                    f"limits must be finite with lower < upper, got [{lo}, {hi}]",
                    source=source,
                    field=f"limits.{joint}",
                )
            i = self.joint_names.index(joint)
            q_min[i], q_max[i] = lo, hi
        return replace(self, q_min=q_min, q_max=q_max)

    def visual_model(self) -> pin.GeometryModel:
        """The URDF's visual geometry for ``model`` (meshes resolved to files where possible)."""
        full = pin.buildModelFromUrdf(str(self.urdf_path))
        geom = pin.buildGeomFromUrdf(
            full,
            str(self.urdf_path),
            pin.GeometryType.VISUAL,
            package_dirs=package_dirs_for(self.urdf_path),
        )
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
        if self.locked_joints:
            lines.append(f"  locked: {', '.join(self.locked_joints)}")
        return "\n".join(lines)


def _full_reference(full: pin.Model, spec: RobotSpec) -> np.ndarray:
    q = pin.neutral(full)
    for joint, value in spec.home.items():
        if full.existJointName(joint):
            q[full.idx_qs[full.getJointId(joint)]] = value
    return q


def build_robot(spec: RobotSpec, spec_path: Path | None = None) -> Robot:
    """Build a :class:`Robot` from a validated spec.

    Raises:
        RobotSpecError: missing URDF, unknown joint or frame, a base that is not the root, a
            joint with more than one DOF, or a home posture outside the limits.
    """
    src = str(spec_path) if spec_path else spec.name
    spec_dir = spec_path.parent if spec_path else DATA_DIR
    urdf_path = resolve_urdf(spec.urdf, spec_dir, source=src)
    try:
        full = pin.buildModelFromUrdf(str(urdf_path))
    except (RuntimeError, ValueError) as exc:
        raise RobotSpecError(
            f"cannot parse URDF {urdf_path}: {exc}", source=src, field="urdf"
        ) from None

    def need_joint(joint: str, where: str) -> None:
        if not full.existJointName(joint):
            raise RobotSpecError(
                f"joint {joint!r} is not in {urdf_path.name}", source=src, field=where
            )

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

    q_ref = _full_reference(full, spec)
    if spec.locked:
        model = pin.buildReducedModel(full, [full.getJointId(j) for j in spec.locked], q_ref)
    else:
        model = full

    for i in range(1, model.njoints):
        if model.nqs[i] != 1 or model.nvs[i] != 1:
            raise RobotSpecError(
                f"joint {model.names[i]!r} has nq={model.nqs[i]}, nv={model.nvs[i]}; qpgait needs one "
                "DOF per joint (lock it or make it revolute/prismatic with limits)",
                source=src,
            )

    for name, extra in spec.extra_frames.items():
        if not model.existFrame(extra.parent):
            raise RobotSpecError(
                f"parent frame {extra.parent!r} is not in {urdf_path.name}",
                source=src,
                field=f"extra_frames.{name}.parent",
            )
        parent = model.frames[model.getFrameId(extra.parent)]
        placement = parent.placement * pin.SE3(pin.rpy.rpyToMatrix(*extra.rpy), np.array(extra.xyz))
        model.addFrame(
            pin.Frame(
                name,
                parent.parentJoint,
                model.getFrameId(extra.parent),
                placement,
                pin.FrameType.OP_FRAME,
            )
        )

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
        frame_ids[key] = model.getFrameId(fname)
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
    bad = [
        joint_names[i]
        for i in range(model.nq)
        if not (np.isfinite(q_min[i]) and np.isfinite(q_max[i]) and q_min[i] < q_max[i])
    ]
    if bad:
        raise RobotSpecError(f"joints without finite limits lower < upper: {bad}", source=src)
    outside = [joint_names[i] for i in range(model.nq) if not (q_min[i] <= q_home[i] <= q_max[i])]
    if outside:
        raise RobotSpecError(
            f"home posture outside the joint limits for {outside}", source=src, field="home"
        )

    limbs = {key: tuple(getattr(spec.limbs, key)) for key in LIMB_KEYS}
    limb_index = {
        key: np.array([model.idx_qs[model.getJointId(j)] for j in joints], dtype=int)
        for key, joints in limbs.items()
    }
    leg_length = float(
        np.mean(
            [
                _leg_length(model, limbs[f"{s}_leg"], frame_ids[f"{s}_foot"])
                for s in ("left", "right")
            ]
        )
    )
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
        locked_joints=tuple(spec.locked),
    )
    log.debug("loaded %s", robot.summary())
    return robot


def _leg_length(model: pin.Model, leg: tuple[str, ...], foot_frame: int) -> float:
    """Distance from the hip-pitch joint (first leg joint whose axis is y) to the foot at q = 0."""
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    hip = model.getJointId(leg[0])
    for joint in leg[:3]:
        jid = model.getJointId(joint)
        if "RY" in model.joints[jid].shortname():
            hip = jid
            break
    return float(np.linalg.norm(data.oMf[foot_frame].translation - data.oMi[hip].translation))


def builtin_robot_names() -> list[str]:
    """Names accepted by :func:`load_robot` besides spec paths."""
    return sorted(BUILTIN_ROBOTS)


def load_robot(name_or_path: str | Path) -> Robot:
    """Load a built-in robot (``paper24``, ``talos``, ``g1``) or a robot spec YAML file.

    Raises:
        UnknownNameError: neither a built-in name nor an existing file.
        RobotSpecError: the spec or its URDF is invalid.
    """
    key = str(name_or_path)
    if key in BUILTIN_ROBOTS:
        spec, path = load_spec(DATA_DIR / BUILTIN_ROBOTS[key])
        return build_robot(spec, path)
    path = Path(key)
    if path.suffix.lower() in (".yaml", ".yml") or path.exists():
        spec, path = load_spec(path)
        return build_robot(spec, path)
    raise UnknownNameError(
        f"unknown robot {key!r}; built-in robots: {', '.join(builtin_robot_names())} "
        "(or give the path to a robot spec .yaml)"
    )
