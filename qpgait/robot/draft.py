"""Drafting a robot spec from a URDF alone (``qpgait robot init``).

:func:`draft_spec` reads the kinematic tree and the geometry of a humanoid URDF and guesses what a
robot spec (:mod:`qpgait.robot.spec`) says:

- **legs**: the two chains from the root that reach farthest (the lowest links), hip to ankle;
  the *up* direction runs from their ankles to their hips, the *lateral* one between their hips,
  and *forward* is where the knees point (a knee bends, inside its limits, with the ankle moving
  backwards): the root's own axes are not trusted. *Left* is the leg on the side of
  ``up × forward``.
- **torso**: the joints from the root of the upper body to where it branches; **arms**: the two
  branches reaching farthest sideways, shoulder to wrist (fingers and grippers, where the arm
  branches again or a joint is named like a gripper or mimics another, are locked); **head**: the
  branch reaching highest.
- **frames**: the feet are the lowest links below the ankles (a frame levelled with the ground is
  added when the link's axes are not forward/left/up at q = 0); the hands the links at the ends of
  the arms; a ``head_point`` at the centre of the geometry of the highest link; the base is the
  root link.
- **locked**: every joint outside the limbs (fingers, grippers, mimic joints, sensors).
- **home**: bent knees found by least squares inside the joint limits: each leg shorter by
  ``crouch`` × its length, the feet keeping their q = 0 orientation (soles flat and level) and
  their lateral place, the whole-robot CoM over the soles' midpoint.

Every decision is kept with its reason (:attr:`Draft.decisions`); :func:`spec_yaml` writes the
spec as commented YAML. Units are SI (m, rad).
"""

from __future__ import annotations

import logging
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from qpgait.errors import RobotSpecError
from qpgait.robot.frames import frame_id, reduced_model
from qpgait.robot.home_search import HomeSearch, inner_limits
from qpgait.robot.limbs import (
    JointTree,
    arm_chain,
    find_knee,
    foot_frame,
    hand_frame,
    head_point,
    simple_chain,
)
from qpgait.robot.resources import (
    ERD_PREFIX,
    check_moved_mass,
    check_urdf_physics,
    example_robot_data_dir,
    urdf_geometry,
    urdf_model,
)
from qpgait.robot.soles import sole_from_collision
from qpgait.robot.spec import RobotSpec
from qpgait.robot.spec_yaml import spec_yaml  # (re-exported: the draft's writer)

log = logging.getLogger(__name__)

__all__ = ["DEFAULT_CROUCH", "Draft", "draft_spec", "spec_yaml", "urdf_reference"]

DEFAULT_CROUCH = 0.06
"""How much shorter [fraction of the leg length] each leg is at the drafted home (bent knees)."""

_SNAP_ANGLE = math.radians(10.0)
"""A guessed direction within this angle of one of the root's axes is taken to be that axis."""
_LEG_MAX = 6  # joints kept in a leg, hip to ankle (the arm's limit is qpgait.robot.limbs')


@dataclass
class Draft:
    """A drafted robot spec.

    Attributes:
        doc: the spec as a mapping (the fields of :class:`~qpgait.robot.spec.RobotSpec`).
        decisions: one line per guess, with the reason.
        comments: field → a comment for the YAML (what to check or edit).
        urdf_path: the URDF file read.
        leg_length: hip to foot frame with straight legs [m] (mean of both legs).
        crouch_m: how much shorter each leg is at home [m].
        com_offset: the home CoM's horizontal offset from the soles' midpoint [m] (forward, left).
        residual: the home search's largest error: foot position [m] or orientation [rad].
    """

    doc: dict[str, Any]
    decisions: list[str] = field(default_factory=list)
    comments: dict[str, str] = field(default_factory=dict)
    urdf_path: Path | None = None
    leg_length: float = 0.0
    crouch_m: float = 0.0
    com_offset: tuple[float, float] = (0.0, 0.0)
    residual: float = 0.0

    def spec(self) -> RobotSpec:
        """The draft as a validated :class:`~qpgait.robot.spec.RobotSpec`."""
        return RobotSpec.model_validate(self.doc)


# --------------------------------------------------------------------------------------- reading


def _read_urdf(path: Path) -> tuple[pin.Model, dict[str, str]]:
    """The URDF's pinocchio model (fixed base, mimic joints as independent joints) and its mimic
    joints (name → the joint it follows); bad input raises :class:`RobotSpecError`."""
    src = str(path)
    if not path.is_file():
        raise RobotSpecError("URDF file not found", source=src)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise RobotSpecError("not a URDF: the file is not UTF-8 text", source=src) from None
    except OSError as exc:
        raise RobotSpecError(f"cannot read the URDF ({exc.strerror})", source=src) from None
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise RobotSpecError(f"not a URDF: XML syntax error ({exc})", source=src) from None
    if root.tag != "robot":
        raise RobotSpecError(f"not a URDF: the root element is <{root.tag}>, expected <robot>", source=src)
    check_urdf_physics(root, src)
    mimic = {}
    for joint in root.iter("joint"):
        m = joint.find("mimic")
        if m is not None and joint.get("name"):
            mimic[joint.get("name", "")] = m.get("joint", "?")
    try:
        model = urdf_model(path)
    except (RuntimeError, ValueError) as exc:
        raise RobotSpecError(f"cannot parse the URDF: {exc}", source=src) from None
    check_moved_mass(model, src)
    if model.njoints < 7:
        raise RobotSpecError(
            f"the URDF has {model.njoints - 1} moving joints; a biped needs at least 6 (two legs of 3)",
            source=src,
        )
    return model, mimic


def _geometry(model: pin.Model, path: Path) -> tuple[pin.GeometryModel | None, pin.GeometryModel | None]:
    """The URDF's collision and visual geometry (None where they cannot be read)."""
    out = []
    for kind in (pin.GeometryType.COLLISION, pin.GeometryType.VISUAL):
        try:
            out.append(urdf_geometry(model, path, kind))
        except (RuntimeError, ValueError, OSError) as exc:
            log.warning("%s: cannot read the %s geometry (%s)", path, kind, exc)
            out.append(None)
    return out[0], out[1]


def urdf_reference(urdf: Path, spec_dir: Path) -> str:
    """The spec's ``urdf`` field for ``urdf``: ``example-robot-data:<path>`` for a file of that
    package, else a path relative to ``spec_dir`` (absolute when on another drive/tree root)."""
    urdf = urdf.resolve()
    erd = example_robot_data_dir()
    if erd is not None:
        try:
            return ERD_PREFIX + urdf.relative_to(erd.resolve()).as_posix()
        except ValueError:
            pass
    try:
        import os

        return Path(os.path.relpath(urdf, spec_dir.resolve())).as_posix()
    except ValueError:
        return urdf.as_posix()


# ----------------------------------------------------------------------------------------- tree


def _snap(v: np.ndarray) -> tuple[np.ndarray, str]:
    """``v`` (unit) snapped to a root axis within :data:`_SNAP_ANGLE`, and its description."""
    k = int(np.argmax(np.abs(v)))
    if abs(v[k]) >= math.cos(_SNAP_ANGLE):
        out = np.zeros(3)
        out[k] = math.copysign(1.0, v[k])
        return out, f"root {'+' if v[k] > 0 else '-'}{'xyz'[k]}"
    return v, f"root ({v[0]:+.2f}, {v[1]:+.2f}, {v[2]:+.2f})"


# ---------------------------------------------------------------------------------------- draft


def draft_spec(
    urdf: str | Path,
    *,
    name: str | None = None,
    urdf_ref: str | None = None,
    crouch: float = DEFAULT_CROUCH,
) -> Draft:
    """Draft a robot spec for a humanoid URDF (see the module docstring).

    Args:
        urdf: the URDF file.
        name: the robot's name (default: the URDF's ``<robot name>``, else its file name).
        urdf_ref: the spec's ``urdf`` field (default: the absolute path).
        crouch: how much shorter each leg is at home, a fraction of its length in (0, 0.3).

    Raises:
        RobotSpecError: a missing file, not a URDF, or a tree without two legs.
    """
    path = Path(urdf)
    if not 0.0 < crouch < 0.3:
        raise RobotSpecError(f"crouch must be in (0, 0.3), got {crouch}", source=str(path), field="crouch")
    state = _DraftState.read(path, name=name, urdf_ref=urdf_ref, crouch=crouch)
    _find_legs(state)
    _find_knees(state)
    _check_leg_dof(state)
    _find_upper_body(state)
    _lock_other_joints(state)
    _add_frames(state)
    _assemble_doc(state)
    _find_soles(state)
    _home_posture(state)
    return Draft(
        doc=state.doc,
        decisions=state.decisions,
        comments=state.comments,
        urdf_path=state.path,
        leg_length=state.info["leg"],
        crouch_m=state.info["crouch"],
        com_offset=state.info["com"],
        residual=state.info["residual"],
    )


@dataclass(eq=False, repr=False)
class _DraftState:
    """What the steps of :func:`draft_spec` share: the URDF read, what each step found, and the spec
    being built.

    The fields under a step's name are set by that step (``init=False``: unset until it has run);
    ``decisions``, ``comments`` and ``locked`` grow through the steps. Joints are ids in :attr:`full`
    (as in :attr:`tree`); directions are unit vectors in the root frame; positions are at the URDF's
    zero, in m; joint values in rad.
    """

    full: pin.Model  # the URDF's model: fixed base, mimic joints as independent joints
    mimic: dict[str, str]  # mimic joint → the joint it follows
    path: Path  # the URDF file, resolved
    src: str  # the URDF as given, the source of error messages
    tree: JointTree  # the URDF's zero: straight legs, feet flat (assumed)
    lo_all: np.ndarray  # the model's lower position limits, in q order
    hi_all: np.ndarray  # the model's upper position limits, in q order
    q0: np.ndarray  # every joint at zero, or just inside its nearest limit when zero is outside them
    robot_name: str
    urdf_ref: str | None  # the spec's urdf field (None: the absolute path)
    crouch: float  # how much shorter each leg is at home [fraction of its length]
    decisions: list[str] = field(default_factory=list)  # one line per guess, with the reason, in order
    comments: dict[str, str] = field(default_factory=dict)  # field → a comment for the YAML
    locked: set[str] = field(default_factory=set)  # names of the joints locked so far
    # _find_legs
    leg_chains: list[list[int]] = field(init=False)  # the two legs, hip to ankle (in branch order)
    hips: list[np.ndarray] = field(init=False)  # each leg's hip position [m]
    ankles: list[np.ndarray] = field(init=False)  # each leg's last joint's position [m]
    up: np.ndarray = field(init=False)
    side_vec: np.ndarray = field(init=False)  # from the second leg to the first, perpendicular to up
    # _find_knees
    fwd: np.ndarray = field(init=False)
    left: np.ndarray = field(init=False)  # up × forward
    hip_mid: np.ndarray = field(init=False)  # the hips' midpoint [m]
    leg: dict[str, list[int]] = field(init=False)  # "left"/"right" → that leg's joints
    knee: dict[str, int] = field(init=False)  # "left"/"right" → that leg's knee
    frame_of_world: np.ndarray = field(init=False)  # columns: forward, left, up in the root frame
    # _find_upper_body
    torso: list[int] = field(init=False)
    arms: dict[str, list[int]] = field(init=False)  # "left"/"right" → shoulder to wrist (maybe empty)
    head: list[int] = field(init=False)
    # _add_frames
    frames: dict[str, str | None] = field(init=False)  # the spec's frames
    extra: dict[str, dict[str, Any]] = field(init=False)  # the spec's extra_frames
    collision: pin.GeometryModel | None = field(init=False)
    visual: pin.GeometryModel | None = field(init=False)
    # _assemble_doc
    doc: dict[str, Any] = field(init=False)  # the spec (without home until _home_posture)
    # _find_soles
    reduced: pin.Model = field(init=False)  # the model without the locked joints, with the extra frames
    rframes: dict[str, int] = field(init=False)  # the spec's frames' ids in reduced
    red_q0: np.ndarray = field(init=False)  # q0 in reduced's order
    # _home_posture
    info: dict[str, Any] = field(init=False)  # the home search's findings (leg, crouch, com, residual)

    @classmethod
    def read(cls, path: Path, *, name: str | None, urdf_ref: str | None, crouch: float) -> _DraftState:
        """The state before the steps: the URDF's model and mimic joints (bad input raises
        :class:`RobotSpecError`), its limits, q0 (zero, or just inside the nearest limit where zero
        is outside them, rad) and the joint tree at zero; the robot's name is ``name``, else the
        URDF's ``<robot name>``, else the file name."""
        src = str(path)
        full, mimic = _read_urdf(path)
        path = path.resolve()
        lo_all = np.array(full.lowerPositionLimit, dtype=float)
        hi_all = np.array(full.upperPositionLimit, dtype=float)
        finite = np.isfinite(lo_all) & np.isfinite(hi_all) & (lo_all < hi_all)
        # q0: every joint at zero, or just inside its nearest limit when zero is outside them
        q0 = pin.neutral(full)
        for j in range(1, full.njoints):
            i = full.idx_qs[j]
            if full.nqs[j] == 1 and finite[i] and not lo_all[i] < 0.0 < hi_all[i]:
                q0[i] = float(np.clip(0.0, *inner_limits(lo_all[i], hi_all[i])))
        tree = JointTree(full, pin.neutral(full))  # the URDF's zero: straight legs, feet flat (assumed)
        robot_name = name or _urdf_robot_name(path) or path.stem
        return cls(
            full=full,
            mimic=mimic,
            path=path,
            src=src,
            tree=tree,
            lo_all=lo_all,
            hi_all=hi_all,
            q0=q0,
            robot_name=robot_name,
            urdf_ref=urdf_ref,
            crouch=crouch,
        )


def _find_legs(state: _DraftState) -> None:
    """The legs, up and sideways.

    The legs are the two root branches whose farthest links reach farthest from the root at q = 0
    (of similar reach: the nearer more than 0.75 of the farther, in m), each from its top down to
    its deepest joint (the lowest link breaking ties), one-DOF joints only: the first
    :data:`_LEG_MAX` of them (hip to ankle; the rest, and the other joints of the branch, are
    locked), at least 3. *Up* runs from the ankles to the hips (snapped to a root axis within
    :data:`_SNAP_ANGLE`); the sideways vector from the second leg's hip and ankle to the first's,
    perpendicular to up.

    Raises:
        RobotSpecError: no two branches of similar reach, a leg of fewer than 3 joints, or hips and
            ankles that are not side by side (less than 1 mm apart across up, summed).
    """
    tree, model, src = state.tree, state.full, state.src
    out, locked = state.decisions, state.locked
    legs, parent = _leg_pair(tree)
    if legs is None:
        branches = [tree.name(c) for c in tree.children[0]]
        raise RobotSpecError(
            "no two leg-like chains from the root (two branches of similar reach); is the root link "
            f"the pelvis? root branches: {', '.join(branches) or 'none'}",
            source=src,
        )
    if parent != 0:
        root_link = model.frames[_root_body(model)].name
        raise RobotSpecError(
            f"the legs ({tree.name(legs[0][1])}…, {tree.name(legs[1][1])}…) hang below joint "
            f"{tree.name(parent)}, not from the root link {root_link}: qpgait's base is the URDF's "
            "root, and must be the pelvis the legs hang from (re-root the URDF at the pelvis)",
            source=src,
        )
    leg_chains = []
    for _reach, _top, joints, _fid in legs:
        # down to the deepest joint (ankle roll below ankle pitch), the lowest link breaking ties
        leaves = [j for j in joints if not tree.children[j]]
        end = max(leaves, key=lambda j: (len(tree.path(_top, j)), float(np.linalg.norm(tree.pos(j)))))
        chain = tree.path(_top, end)
        chain = [j for j in chain if model.nqs[j] == 1]
        span = float(np.linalg.norm(tree.pos(chain[0]) - tree.pos(chain[-1])))
        while len(chain) > _LEG_MAX:  # first the second of two close parallel neighbours (a rolling knee)
            twin = next(
                (
                    b
                    for a, b in zip(chain, chain[1:])
                    if tree.axis(a) is not None
                    and tree.axis(b) is not None
                    and abs(float(tree.axis(a) @ tree.axis(b))) > 0.999
                    and np.linalg.norm(tree.pos(a) - tree.pos(b)) < 0.15 * span
                ),
                None,
            )
            if twin is None:
                break
            chain = [j for j in chain if j != twin]
            locked.add(tree.name(twin))
            out.append(
                f"leg {tree.name(chain[0])}…: locked {tree.name(twin)}, parallel and next to the joint "
                "above it (two joints on one axis, such as a rolling knee, move the foot as one)"
            )
        if len(chain) > _LEG_MAX:
            extra = chain[_LEG_MAX:]
            locked.update(tree.name(j) for j in extra)
            out.append(
                f"leg {tree.name(chain[0])}…: {len(chain)} joints down to the lowest link; kept the first "
                f"{_LEG_MAX} (hip to ankle), locked {', '.join(tree.name(j) for j in extra)}"
            )
            chain = chain[:_LEG_MAX]
        if len(chain) < 3:
            raise RobotSpecError(
                f"the leg from {tree.name(_top)} has {len(chain)} joints; a leg needs at least 3",
                source=src,
            )
        leg_chains.append(chain)
        locked.update(tree.name(j) for j in joints if j not in chain)

    frozen = [
        tree.name(j)
        for c in leg_chains
        for j in c
        if not state.lo_all[model.idx_qs[j]] < state.hi_all[model.idx_qs[j]]
    ]
    if len(frozen) > len(leg_chains):  # a wheel may be frozen; legs whose joints do not move cannot walk
        raise RobotSpecError(
            f"{len(frozen)} leg joints have no range (lower limit not below the upper one; a <limit> "
            f"without lower and upper is [0, 0]: "
            f"{_short_list(frozen, 4)}): the legs cannot move; give the URDF its joint limits",
            source=src,
        )
    hips = [tree.pos(c[min(2, len(c) - 4)]) if len(c) >= 4 else tree.pos(c[0]) for c in leg_chains]
    ankles = [tree.pos(c[-1]) for c in leg_chains]
    up_raw = sum(h - a for h, a in zip(hips, ankles))
    up, up_txt = _snap(up_raw / np.linalg.norm(up_raw))
    out.append(f"up = {up_txt}: from the ankles to the hips at q = 0")
    side_vec = (hips[0] - hips[1]) + (ankles[0] - ankles[1])
    side_vec = side_vec - (side_vec @ up) * up
    if np.linalg.norm(side_vec) < 1e-3:
        raise RobotSpecError("the two legs are not side by side (hips and ankles coincide)", source=src)
    side_vec /= np.linalg.norm(side_vec)
    state.leg_chains, state.hips, state.ankles = leg_chains, hips, ankles
    state.up, state.side_vec = up, side_vec


def _leg_pair(tree: JointTree) -> tuple[tuple | None, int]:
    """The two legs: of every two sibling branches of similar reach (the nearer more than 0.75 of
    the farther, from where they branch) anywhere in the tree, the pair whose farthest links' midpoint
    lies farthest from the root: the feet, below the pelvis, and not two hands, whose midpoint is
    near the chest whether they are stretched out or hang down.

    Returns:
        ((reach, top joint, subtree joints, farthest body frame) for each leg, or None; the joint
        they branch from, 0 for the root).
    """
    best, best_score = (None, 0), -np.inf
    for node in range(tree.model.njoints):
        kids = tree.children[node]
        if len(kids) < 2:
            continue
        origin = tree.pos(node) if node else np.zeros(3)
        info = []
        for c in kids:
            joints = tree.subtree(c)
            fid, reach = tree.farthest_body(joints, origin)
            if fid is not None and reach > 0:
                info.append((reach, c, joints, fid))
        for i, a in enumerate(info):
            for b in info[i + 1 :]:
                if min(a[0], b[0]) / max(a[0], b[0]) <= 0.75:
                    continue
                score = float(np.linalg.norm(0.5 * (tree.fpos(a[3]) + tree.fpos(b[3]))))
                if score > best_score + 1e-9:
                    best, best_score = ((a, b) if a[0] >= b[0] else (b, a), node), score
    return best


def _find_knees(state: _DraftState) -> None:
    """The knees, forward, and which leg is the left one.

    Each leg's knee (:func:`~qpgait.robot.limbs.find_knee`) is bent alone by 0.5 rad towards its
    wider limit (clipped to its limits); *forward* is opposite to the ankles' horizontal motion
    then, summed over the legs and made perpendicular to up and sideways (snapped to a root axis
    within :data:`_SNAP_ANGLE`). *Left* is up × forward; the left leg is the one whose ankle lies
    farther along it from the hips' midpoint [m].

    Raises:
        RobotSpecError: the knees bend the legs in opposite directions (limits not mirrored), or
            do not move the ankles horizontally (less than 0.1 mm, summed).
    """
    tree, full, src = state.tree, state.full, state.src
    lo_all, hi_all, out = state.lo_all, state.hi_all, state.decisions
    leg_chains, hips, ankles = state.leg_chains, state.hips, state.ankles
    up, side_vec = state.up, state.side_vec
    knees, fwd_votes = [], []
    for chain in leg_chains:
        knee = find_knee(tree, chain, up)
        knees.append(knee)
        j = knee
        i = full.idx_qs[j]
        lo, hi = lo_all[i], hi_all[i]
        sign = 1.0 if hi >= -lo else -1.0
        q = pin.neutral(full)
        q[i] = float(np.clip(sign * 0.5, lo, hi))
        d = full.createData()
        pin.forwardKinematics(full, d, q)
        delta = d.oMi[chain[-1]].translation - ankles[leg_chains.index(chain)]
        delta -= (delta @ up) * up
        fwd_votes.append(-delta)
    fwd = sum(fwd_votes)
    fwd = fwd - (fwd @ up) * up - (fwd @ side_vec) * side_vec
    votes = [v - (v @ side_vec) * side_vec for v in fwd_votes]
    names = ", ".join(tree.name(k) for k in knees)
    # the legs' names: a second cue for left/right, hence for forward (= left × up)
    sides = [_named_side([tree.name(j) for j in chain]) for chain in leg_chains]
    by_name = None
    if sorted(s for s in sides if s) == ["left", "right"]:
        left_hip = hips[sides.index("left")] - hips[sides.index("right")]
        left_dir = left_hip - (left_hip @ up) * up
        if np.linalg.norm(left_dir) > 1e-6:
            by_name = np.cross(left_dir / np.linalg.norm(left_dir), up)
    from_names = False
    strength = np.linalg.norm(fwd) / max(max(np.linalg.norm(v) for v in votes), 1e-12)
    ref = votes[0] / max(np.linalg.norm(votes[0]), 1e-12)
    vote_mm = " and ".join(f"{1e3 * float(v @ ref):+.1f}" for v in votes)
    # a knee with symmetric limits bends either way: its vote's sign is noise (ROBOTIS OP3, ±2.83 rad)
    knee_limits = [(lo_all[full.idx_qs[k]], hi_all[full.idx_qs[k]]) for k in knees]
    symmetric = any(abs(hi + lo) < 0.1 * (hi - lo) for lo, hi in knee_limits)
    if strength < 0.5:  # the knees' votes nearly cancel
        if by_name is None or not symmetric:  # limits not mirrored, or nothing else to go by
            ranges = "; ".join(
                f"{tree.name(k)} [{lo_all[full.idx_qs[k]]:+.3f}, {hi_all[full.idx_qs[k]]:+.3f}]"
                for k in knees
            )
            raise RobotSpecError(
                f"cannot tell forward from backward: the knees ({names}) bend the two legs in opposite "
                f"directions within their limits ({ranges} rad; ankle travel {vote_mm} mm)"
                + (
                    " and the joint names do not say which leg is the left one"
                    if by_name is None
                    else ", and neither knee bends both ways"
                )
                + ": are one leg's limits not mirrored? Correct them in (a copy of) the URDF",
                source=src,
            )
        fwd, from_names = by_name, True
        out.append(
            f"forward: the knees ({names}) do not agree (their votes nearly cancel: ankle travel "
            f"{vote_mm} mm along their sum), so the legs' names decide left and right"
        )
    elif by_name is not None and float(by_name @ fwd) < 0:
        raise RobotSpecError(
            f"the cues disagree: the knees ({names}) say forward is the other way from what the legs' "
            "names (left/right) imply; check the knee limits and the joint names of the URDF",
            source=src,
        )
    if np.linalg.norm(fwd) < 1e-4:
        raise RobotSpecError(
            f"cannot tell forward from backward: the knees ({', '.join(tree.name(k) for k in knees)}) "
            "do not move the ankles horizontally",
            source=src,
        )
    fwd, fwd_txt = _snap(fwd / np.linalg.norm(fwd))
    left = np.cross(up, fwd)
    out.append(
        f"forward = {fwd_txt}: up × the direction from the right hip to the left one (named so)"
        if from_names
        else f"forward = {fwd_txt}: the knees ({tree.name(knees[0])}, {tree.name(knees[1])}) bend, inside "
        "their limits, with the ankles moving the other way"
    )
    hip_mid = 0.5 * (hips[0] + hips[1])
    ys = [float((a - hip_mid) @ left) for a in ankles]
    order = (0, 1) if ys[0] > ys[1] else (1, 0)
    leg = {"left": leg_chains[order[0]], "right": leg_chains[order[1]]}
    knee = {"left": knees[order[0]], "right": knees[order[1]]}
    out.append(
        f"left leg = {tree.name(leg['left'][0])} … {tree.name(leg['left'][-1])} ({len(leg['left'])} joints; "
        f"its ankle at {max(ys):+.3f} m along up × forward), right leg = {tree.name(leg['right'][0])} … "
        f"{tree.name(leg['right'][-1])} ({len(leg['right'])} joints)"
    )
    state.fwd, state.left, state.hip_mid, state.leg, state.knee = fwd, left, hip_mid, leg, knee
    state.frame_of_world = np.c_[fwd, left, up]  # columns: the robot's forward, left, up in the root frame


#: a joint turns "about" a direction when its axis is within this angle of it [rad]
_AXIS_ANGLE = math.radians(30.0)


def _named_side(names: list[str]) -> str | None:
    """"left" or "right" when the joint names of a chain say so (``l_``, ``left_``, ``LLEG``…), else None."""
    votes = {"left": 0, "right": 0}
    for name in names:
        low = name.lower()
        for side, short in (("left", "l"), ("right", "r")):
            if re.search(rf"(^|[_\W]){side}|^{short}(_|leg|arm|$)|[_\W]{short}_", low):
                votes[side] += 1
    if votes["left"] == votes["right"]:
        return None
    return "left" if votes["left"] > votes["right"] else "right"


def _check_leg_dof(state: _DraftState) -> None:
    """Refuse legs that cannot walk with flat feet: each leg needs 6 joints, among them, below the
    knee, an ankle pitch (an axis along left) and an ankle roll (an axis along forward).

    Without an ankle roll the sole cannot stay flat while the CoM shifts over the stance foot (the
    Unitree H1's 5-joint legs: most knots of a walk fail, the first failure naming a shoulder).

    Raises:
        RobotSpecError: naming the leg, its joints and what it lacks.
    """
    tree, src = state.tree, state.src
    cos = math.cos(_AXIS_ANGLE)
    for side in ("left", "right"):
        chain = state.leg[side]
        below = chain[chain.index(state.knee[side]) + 1 :]
        axes = [tree.axis(j) for j in below]
        pitch = any(a is not None and abs(a @ state.left) >= cos for a in axes)
        roll = any(a is not None and abs(a @ state.fwd) >= cos for a in axes)
        missing = [n for n, ok in (("an ankle pitch", pitch), ("an ankle roll", roll)) if not ok]
        if missing or len(chain) < 6:
            lacks = " and ".join(m.removeprefix("an ") for m in missing) if missing else "sixth joint"
            names = ", ".join(tree.name(j) for j in chain)
            raise RobotSpecError(
                f"the {side} leg ({names}: {len(chain)} joints) has no {lacks}"
                f" below its knee {tree.name(state.knee[side])}: a flat foot cannot stay flat and level "
                "while the CoM shifts over it; qpgait walks legs of 6 joints (hip yaw, roll and pitch, "
                "knee, ankle pitch and roll)",
                source=src,
            )


def _find_upper_body(state: _DraftState) -> None:
    """The torso, the arms and the head.

    The upper body is the largest root branch that is not a leg (the other such branches, sensors
    or props, are locked). The torso is its one-DOF joints from the root down to where it branches.
    Of the branches there, the arms are the two whose farthest links reach farthest to the left and
    to the right of the torso's top joint (the hips' midpoint without a torso), more than 0.02 m
    either way, shoulder to wrist (:func:`~qpgait.robot.limbs.arm_chain`; the rest of each branch
    is locked); the head is the simple chain of the other branch reaching highest along up (the
    rest locked).
    """
    tree, model, mimic = state.tree, state.full, state.mimic
    out, locked = state.decisions, state.locked
    up, left, hip_mid = state.up, state.left, state.hip_mid
    leg_tops = {c[0] for c in state.leg_chains}
    upper_roots = [c for c in tree.children[0] if c not in leg_tops]
    upper_roots.sort(key=lambda c: -len(tree.subtree(c)))
    for c in upper_roots[1:]:  # a second upper branch: sensors, props
        locked.update(tree.name(j) for j in tree.subtree(c))
        out.append(f"locked {tree.name(c)} and below: a root branch that is neither a leg nor the upper body")
    torso: list[int] = []
    branch_tops: list[int] = []
    if upper_roots:
        j = upper_roots[0]
        while True:
            if model.nqs[j] == 1:
                torso.append(j)
            kids = tree.children[j]
            if len(kids) == 1:
                j = kids[0]
                continue
            branch_tops = list(kids)
            break
    torso_top = torso[-1] if torso else 0
    base_point = tree.pos(torso_top) if torso else hip_mid
    arms: dict[str, list[int]] = {"left": [], "right": []}
    head: list[int] = []
    if branch_tops:
        lateral = []
        for b in branch_tops:
            fid, _ = tree.farthest_body(tree.subtree(b), base_point)
            end = tree.fpos(fid) if fid is not None else tree.pos(b)
            lateral.append(float((end - base_point) @ left))
        arm_ids = {}
        ilft, irgt = int(np.argmax(lateral)), int(np.argmin(lateral))
        if ilft != irgt and lateral[ilft] > 0.02 and lateral[irgt] < -0.02:
            arm_ids = {"left": branch_tops[ilft], "right": branch_tops[irgt]}
        for side, top in arm_ids.items():
            arms[side], why = arm_chain(tree, top, mimic)
            if why:
                out.append(f"{side} arm: {why}")
            locked.update(tree.name(k) for k in tree.subtree(top) if k not in arms[side])
        rest = [b for b in branch_tops if b not in arm_ids.values()]
        if rest:
            heights = []
            for b in rest:
                fid, h = tree.farthest_body(tree.subtree(b), base_point, up)
                heights.append(h)
            top = rest[int(np.argmax(heights))]
            head = simple_chain(tree, top)
            locked.update(tree.name(k) for b in rest for k in tree.subtree(b) if k not in head)
            others = [tree.name(b) for b in rest if b != top]
            out.append(
                f"head = {', '.join(tree.name(k) for k in head) or 'no joint'}: the upper branch reaching "
                "highest" + (f" (locked the other branches: {', '.join(others)})" if others else "")
            )
    if torso:
        out.append(
            f"torso = {', '.join(tree.name(k) for k in torso)}: from the root to where the upper body "
            "branches"
        )
    for side in ("left", "right"):
        if arms[side]:
            out.append(
                f"{side} arm = {', '.join(tree.name(k) for k in arms[side])}: the upper branch reaching "
                f"farthest to the {side}"
            )
        else:
            out.append(f"{side} arm: none found (no upper branch reaching to the {side})")
    state.torso, state.arms, state.head = torso, arms, head


def _lock_other_joints(state: _DraftState) -> None:
    """The locked joints: mimic joints are taken out of their limbs; every joint outside the limbs
    (fingers, grippers, mimic joints, sensors) is locked, and so is every limb joint with more than
    one configuration variable (taken out of its limb). The limbs' joint lists are edited in place."""
    tree, full, mimic = state.tree, state.full, state.mimic
    out, locked = state.decisions, state.locked
    leg, arms, torso, head = state.leg, state.arms, state.torso, state.head
    in_limbs = {tree.name(k) for ch in (*leg.values(), *arms.values(), torso, head) for k in ch}
    for jname, leader in mimic.items():
        if jname in in_limbs and full.existJointName(jname):
            for ch in (*leg.values(), *arms.values(), torso, head):
                if full.getJointId(jname) in ch:
                    ch.remove(full.getJointId(jname))
            in_limbs.discard(jname)
            out.append(f"{jname} mimics {leader}: taken out of its limb and locked")
    for j in range(1, full.njoints):
        if tree.name(j) not in in_limbs:
            locked.add(tree.name(j))
    for ch in (*leg.values(), *arms.values(), torso, head):
        for k in list(ch):
            if full.nqs[k] != 1:
                ch.remove(k)
                locked.add(tree.name(k))
                out.append(f"{tree.name(k)} has {full.nqs[k]} configuration variables: locked")
    mimic_locked = sorted(j for j in locked if j in mimic)
    if mimic_locked:
        out.append(f"locked {len(mimic_locked)} mimic joints ({_short_list(mimic_locked)}): never left free")
    others = sorted(j for j in locked if j not in mimic)
    if others:
        out.append(f"locked {len(others)} joints outside the limbs: {_short_list(others)}")


def _add_frames(state: _DraftState) -> None:
    """The spec's frames and extra frames.

    The base is the root link. Each foot is the lowest link below its leg's last joint
    (:func:`~qpgait.robot.limbs.foot_frame`), or an extra frame on it (rpy in rad) whose x is
    forward and z up where the link's axes are not. Each hand is the link at the end of its arm
    (None without an arm). The head is an extra frame at the front of the geometry of the link
    reaching highest (xyz in m; :func:`~qpgait.robot.limbs.head_point`), on the head's joints, else
    on the torso's top joint, where it is an extra frame only (no head task). Reads the collision
    and visual geometry (kept for the soles).
    """
    tree, full, path = state.tree, state.full, state.path
    out, leg, arms, torso, head = state.decisions, state.leg, state.arms, state.torso, state.head
    up, fwd = state.up, state.fwd
    extra: dict[str, dict[str, Any]] = {}
    frames: dict[str, str | None] = {"base": full.frames[_root_body(full)].name}
    out.append(f"base = {frames['base']}: the URDF's root link")
    for side in ("left", "right"):
        fname, flat = foot_frame(tree, leg[side][-1], up, state.frame_of_world)
        if flat is not None:
            new = _unique_name(full, f"{fname}_flat", extra)
            extra[new] = {"parent": fname, "xyz": [0.0, 0.0, 0.0], "rpy": [round(v, 6) for v in flat]}
            out.append(
                f"{side} foot = {new}: on {fname} (the lowest link below {tree.name(leg[side][-1])}), turned "
                "so that its x is forward and its z up (the link's own axes are not)"
            )
            frames[f"{side}_foot"] = new
        else:
            frames[f"{side}_foot"] = fname
            out.append(f"{side} foot = {fname}: the lowest link below {tree.name(leg[side][-1])}")
    for side in ("left", "right"):
        if arms[side]:
            hand = hand_frame(tree, arms[side])
            on_axis = _on_arm_axes(tree, arms[side], hand)
            if on_axis:
                # a point the arm can move: off the link, in the direction farthest from its axes
                fid = full.getFrameId(hand)
                axes = [tree.axis(full.getJointId(n)) for n in on_axis]
                out_dir = state.left if side == "left" else -state.left
                cands = [fwd, -up, out_dir, fwd - up, fwd + out_dir, -up + out_dir, fwd - up + out_dir]
                cands = [c / np.linalg.norm(c) for c in cands]
                away = min(cands, key=lambda c: max(abs(float(c @ a)) for a in axes))
                xyz = tree.data.oMf[fid].rotation.T @ (_HAND_OFFSET * away)
                new = _unique_name(full, f"{side}_hand_point", extra)
                extra[new] = {"parent": hand, "xyz": [round(float(v), 4) for v in xyz], "rpy": [0.0] * 3}
                frames[f"{side}_hand"] = new
                out.append(
                    f"{side} hand = {new}: {1e3 * _HAND_OFFSET:.0f} mm off {hand} (the link at the end of "
                    f"the {side} arm), which lies on the axis of {', '.join(on_axis)}"
                )
            else:
                frames[f"{side}_hand"] = hand
                out.append(f"{side} hand = {hand}: the link at the end of the {side} arm")
        else:
            frames[f"{side}_hand"] = None
    collision, visual = _geometry(full, path)
    upper_joints: list[int] = []
    if head:
        upper_joints = tree.subtree(head[0])
    elif torso:
        upper_joints = [torso[-1]]
    head_frame, head_xyz, why = head_point(tree, upper_joints, up, fwd, collision, visual)
    if head_frame is None:
        frames["head"] = None
        out.append("head point: none (no upper body)")
    elif head_xyz is not None:
        new = _unique_name(full, "head_point", extra)
        extra[new] = {"parent": head_frame, "xyz": [round(v, 4) for v in head_xyz], "rpy": [0.0, 0.0, 0.0]}
        if head:
            frames["head"] = new
            out.append(f"head = {new}: {why}")
        else:
            frames["head"] = None
            out.append(
                f"head: no task: the robot has no neck joints, and a point on its torso ({new}, {why}) would "
                "only fight the CoM and base orientation tasks; it is in extra_frames for frames.head"
            )
    else:
        frames["head"] = head_frame
        out.append(f"head = {head_frame}: {why}")
    state.frames, state.extra, state.collision, state.visual = frames, extra, collision, visual


#: how far in front of a hand link on a joint axis the drafted hand point is [m]
_HAND_OFFSET = 0.04


def _on_arm_axes(tree: JointTree, arm: list[int], frame: str) -> list[str]:
    """The arm joints (past the shoulder) whose axis passes within 5 mm of ``frame`` at q = 0."""
    fid = tree.model.getFrameId(frame)
    p = tree.fpos(fid)
    hits = []
    for j in arm[3:]:
        a = tree.axis(j)
        if a is None:
            continue
        d = p - tree.pos(j)
        if np.linalg.norm(d - (d @ a) * a) < 5e-3:
            hits.append(tree.name(j))
    return hits


def _assemble_doc(state: _DraftState) -> None:
    """The spec as a mapping, from the steps' findings: name, description, urdf, limbs (joint
    names), frames, locked (in the model's joint order) and extra frames; home is empty until
    :func:`_home_posture`."""
    tree, full, leg, arms = state.tree, state.full, state.leg, state.arms
    limbs = {
        "left_leg": [tree.name(k) for k in leg["left"]],
        "right_leg": [tree.name(k) for k in leg["right"]],
        "left_arm": [tree.name(k) for k in arms["left"]],
        "right_arm": [tree.name(k) for k in arms["right"]],
        "torso": [tree.name(k) for k in state.torso],
        "head": [tree.name(k) for k in state.head],
    }
    state.doc = {
        "name": state.robot_name,
        "description": f"drafted by qpgait robot init from {state.path.name}",
        "urdf": state.urdf_ref or state.path.as_posix(),
        "limbs": limbs,
        "frames": state.frames,
        "home": {},
        "locked": sorted(state.locked, key=lambda n: full.getJointId(n)),
        "extra_frames": state.extra,
    }


def _find_soles(state: _DraftState) -> None:
    """The soles: qpgait's own search in the feet's collision geometry needs no ``feet:`` section;
    else one from the visual geometry, else none (a rectangle scaled from the leg); see
    :func:`_feet`. Sets the reduced model the home search works on (rebuilt with ``feet:``)."""
    full, doc, q0 = state.full, state.doc, state.q0
    reduced, rframes, red_q0 = _reduced(full, doc, q0, str(state.path))
    feet = _feet(full, reduced, rframes, state.path, state.collision, state.visual, state.decisions, doc)
    if feet is not None:
        doc["feet"] = feet
        reduced, rframes, red_q0 = _reduced(full, doc, q0, str(state.path))
    state.reduced, state.rframes, state.red_q0 = reduced, rframes, red_q0


def _home_posture(state: _DraftState) -> None:
    """The home posture (:class:`~qpgait.robot.home_search.HomeSearch`): bent knees inside the
    joint limits, each leg shorter by ``crouch`` × its length, soles flat and level, the CoM over
    the soles' midpoint. The spec's home lists the joints away from zero (by more than 5e-4 rad)
    or whose limits exclude zero, and the locked joints held off zero (rad, 4 decimals)."""
    full, tree, doc, q0, crouch = state.full, state.tree, state.doc, state.q0, state.crouch
    reduced, rframes, red_q0, knee = state.reduced, state.rframes, state.red_q0, state.knee
    zero = np.zeros(reduced.nq)
    knee_names = {s: tree.name(knee[s]) for s in ("left", "right")}
    home = HomeSearch(reduced, rframes, doc, red_q0, zero, crouch, state.frame_of_world, knee_names)
    q_home, info = home.solve()
    names = [reduced.names[j] for j in range(1, reduced.njoints)]
    home_doc = {}
    for jn, v in zip(names, q_home):
        if abs(v) > 5e-4 or not (
            reduced.lowerPositionLimit[names.index(jn)] < 0 < reduced.upperPositionLimit[names.index(jn)]
        ):
            home_doc[jn] = round(float(v), 4)
    for jn in doc["locked"]:  # locked joints held where zero is not allowed
        j = full.getJointId(jn)
        if full.nqs[j] == 1 and abs(q0[full.idx_qs[j]]) > 0:
            home_doc[jn] = round(float(q0[full.idx_qs[j]]), 4)
    doc["home"] = home_doc
    knees_txt = ", ".join(
        f"{tree.name(knee[s])}={q_home[reduced.idx_qs[reduced.getJointId(tree.name(knee[s]))]]:+.3f}"
        for s in ("left", "right")
    )
    state.decisions.append(
        f"home: knees {knees_txt} rad, "
        f"legs {info['crouch'] * 1000:.1f} mm ({crouch * 100:.0f} %) shorter, soles level within "
        f"{info['tilt']:.1e} rad, CoM {info['com'][0] * 1000:+.1f} / {info['com'][1] * 1000:+.1f} mm "
        "(forward / left) from the soles' midpoint, every joint inside its limits"
    )
    state.comments["home"] = (
        "rad; found by qpgait robot init: bent knees, soles flat and level, CoM over the soles' midpoint"
    )
    state.info = info


def _urdf_robot_name(path: Path) -> str | None:
    try:
        name = ET.parse(path).getroot().get("name")
    except (ET.ParseError, OSError):
        return None
    if not name:
        return None
    return re.sub(r"[^A-Za-z0-9_.-]", "_", name)


def _short_list(names: list[str], n: int = 8) -> str:
    return ", ".join(names[:n]) + (f", … ({len(names) - n} more)" if len(names) > n else "")


def _root_body(model: pin.Model) -> int:
    for fid, fr in enumerate(model.frames):
        if fr.type == pin.FrameType.BODY and fr.parentJoint == 0:
            return fid
    return 0


def _unique_name(model: pin.Model, name: str, taken: dict[str, Any]) -> str:
    out, k = name, 1
    while model.existFrame(out) or out in taken:
        k += 1
        out = f"{name}{k}"
    return out


def _reduced(
    full: pin.Model, doc: dict[str, Any], q0: np.ndarray, source: str = "the URDF"
) -> tuple[pin.Model, dict[str, int], np.ndarray]:
    """The model with ``doc``'s locked joints removed and its extra frames added, the ids of the
    spec's frames in it, and q0 in its order."""
    locked = [full.getJointId(n) for n in doc["locked"]]
    model = reduced_model(full, locked, q0, source) if locked else full.copy()
    for name, e in doc["extra_frames"].items():
        pid = frame_id(model, e["parent"])
        parent = model.frames[pid]
        placement = parent.placement * pin.SE3(
            pin.rpy.rpyToMatrix(*e["rpy"]), np.array(e["xyz"], dtype=float)
        )
        model.addFrame(pin.Frame(name, parent.parentJoint, pid, placement, pin.FrameType.OP_FRAME))
    ids = {k: frame_id(model, v) for k, v in doc["frames"].items() if v}
    q = np.zeros(model.nq)
    for j in range(1, model.njoints):
        q[model.idx_qs[j]] = q0[full.idx_qs[full.getJointId(model.names[j])]]
    return model, ids, q


def _feet(full, reduced, rframes, path, collision, visual, out, doc) -> dict[str, Any] | None:
    """Soles: qpgait finds them from the collision geometry; otherwise a ``feet:`` section from the
    visual geometry, else from the leg length (returned for the spec)."""
    found = {}
    for geom, what in ((collision, "collision"), (visual, "visual")):
        if geom is None:
            continue
        for side in ("left", "right"):
            fr = reduced.frames[rframes[f"{side}_foot"]]
            jname = reduced.names[fr.parentJoint]
            s = sole_from_collision(full, geom, jname, _placement_in_full(full, reduced, fr), side)
            if s is not None:
                found[side] = s
        if len(found) == 2:
            s = found["left"]
            if s.width > s.length:
                out.append(
                    f"soles: the feet's {what} geometry spans {s.length * 1000:.0f} mm along the foot and "
                    f"{s.width * 1000:.0f} mm across it, wider than long: its mesh is likely turned "
                    "(a Collada "
                    "up axis); written as feet: centred on the foot frame, "
                    f"{s.width * 1000:.0f} x {s.length * 1000:.0f} mm (check them)"
                )
                return {
                    "sole_offset": [0.0, 0.0, 0.0],
                    "length": round(s.width, 4),
                    "width": round(s.length, 4),
                }
            if what == "collision":
                out.append(
                    f"soles: {s.length * 1000:.0f} x {s.width * 1000:.0f} mm, found by qpgait in the feet's "
                    f"collision geometry ({s.source}); no feet: section needed"
                )
                return None
            out.append(
                f"soles: {s.length * 1000:.0f} x {s.width * 1000:.0f} mm from the feet's visual geometry (no "
                "collision geometry on the feet): written as feet:"
            )
            return {
                "sole_offset": [round(v, 4) for v in s.p_foot_sole],
                "length": round(s.length, 4),
                "width": round(s.width, 4),
            }
        found = {}
    feet = ", ".join(reduced.frames[rframes[f"{side}_foot"]].name for side in ("left", "right"))
    raise RobotSpecError(
        f"the feet ({feet}) have no collision or visual geometry qpgait can read: the soles' size and "
        "place are unknown (add the feet's collision geometry to the URDF, or write the spec by hand "
        "with a feet: section)",
        source=str(path),
    )


def _placement_in_full(full: pin.Model, reduced: pin.Model, fr: pin.Frame) -> pin.SE3:
    """A reduced model's frame placement in the frame of the same joint of the full model."""
    return fr.placement  # reducing keeps the joints that stay; their frames are the same

