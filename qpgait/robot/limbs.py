"""Reading a humanoid's limbs off its URDF joint tree, for ``qpgait robot init``: the tree and
its geometry at q = 0 (:class:`JointTree`), the knee of a leg, the joint chains of legs and arms
(an arm stops before its gripper, finger or mimic joints), and the frames of the feet, hands and
head (:func:`foot_frame`, :func:`hand_frame`, :func:`head_point`). :mod:`qpgait.robot.draft`
puts them together into a robot spec.
"""

from __future__ import annotations

import re

import numpy as np
import pinocchio as pin

from qpgait.robot.soles import _geometry_points

__all__ = ["JointTree", "arm_chain", "find_knee", "foot_frame", "hand_frame", "head_point", "simple_chain"]

#: joint names an arm chain stops before (its gripper or hand)
_GRIPPER_NAME = re.compile(r"finger|thumb|gripper|grip|hand|index|pinky|ring|middle|knuckle|claw", re.I)
#: joints kept in an arm, shoulder to wrist
_ARM_MAX = 7


class JointTree:
    """The URDF's joint tree and its geometry at q = 0 (positions in the root frame) [m]."""

    def __init__(self, model: pin.Model, q0: np.ndarray):
        self.model = model
        self.data = model.createData()
        pin.framesForwardKinematics(model, self.data, q0)
        self.children: dict[int, list[int]] = {j: [] for j in range(model.njoints)}
        for j in range(1, model.njoints):
            self.children[model.parents[j]].append(j)
        self.bodies: dict[int, list[int]] = {j: [] for j in range(model.njoints)}
        for fid, fr in enumerate(model.frames):
            if fr.type == pin.FrameType.BODY:
                self.bodies[fr.parentJoint].append(fid)

    def name(self, j: int) -> str:
        return self.model.names[j]

    def pos(self, j: int) -> np.ndarray:
        return self.data.oMi[j].translation.copy()

    def fpos(self, fid: int) -> np.ndarray:
        return self.data.oMf[fid].translation.copy()

    def subtree(self, j: int) -> list[int]:
        out, stack = [], [j]
        while stack:
            k = stack.pop()
            out.append(k)
            stack.extend(self.children[k])
        return sorted(out)

    def path(self, top: int, bottom: int) -> list[int]:
        """Joints from ``top`` down to ``bottom`` (both included)."""
        chain = [bottom]
        while chain[-1] != top:
            chain.append(self.model.parents[chain[-1]])
        return chain[::-1]

    def farthest_body(self, joints: list[int], origin: np.ndarray, direction: np.ndarray | None = None):
        """The body frame on ``joints`` farthest from ``origin`` (along ``direction`` if given)."""
        best, best_d = None, -np.inf
        for j in joints:
            for fid in self.bodies[j]:
                v = self.fpos(fid) - origin
                d = float(v @ direction) if direction is not None else float(np.linalg.norm(v))
                if d > best_d + 1e-9:
                    best, best_d = fid, d
        return best, best_d

    def axis(self, j: int) -> np.ndarray | None:
        """A revolute joint's axis in the root frame at q = 0 (unit), None for other joints."""
        short = self.model.joints[j].shortname()
        m = re.fullmatch(r"JointModelR(?:UB)?([XYZ])", short)
        if m:
            local = np.eye(3)["XYZ".index(m.group(1))]
        elif "Revolute" in short:
            inner = self.model.joints[j].extract()
            if not hasattr(inner, "axis"):
                return None
            local = np.asarray(inner.axis, dtype=float)
        else:
            return None
        a = self.data.oMi[j].rotation @ local
        return a / np.linalg.norm(a)


def find_knee(tree: JointTree, chain: list[int], up: np.ndarray) -> int:
    """The leg's knee: the joint with a horizontal axis farthest from both hip and ankle."""
    top, bottom = tree.pos(chain[0]), tree.pos(chain[-1])
    best, best_d = chain[len(chain) // 2], -1.0
    for j in chain[1:-1]:
        a = tree.axis(j)
        if a is None or abs(a @ up) > 0.5:
            continue
        p = tree.pos(j)
        d = min(np.linalg.norm(p - top), np.linalg.norm(p - bottom))
        if d > best_d:
            best, best_d = j, d
    return best


def simple_chain(tree: JointTree, top: int) -> list[int]:
    chain, j = [], top
    while True:
        if tree.model.nqs[j] == 1:
            chain.append(j)
        kids = tree.children[j]
        if len(kids) != 1:
            return chain
        j = kids[0]


def arm_chain(tree: JointTree, top: int, mimic: dict[str, str]) -> tuple[list[int], str]:
    """Shoulder to wrist: down the branch until it branches again (fingers), without gripper or
    mimic joints at its end, at most :data:`_ARM_MAX` joints."""
    chain = simple_chain(tree, top)
    why = []
    cut = len(chain)
    while cut > 0:
        j = chain[cut - 1]
        name = tree.name(j)
        prismatic = "P" in tree.model.joints[j].shortname().replace("JointModel", "")[:1]
        if name in mimic or _GRIPPER_NAME.search(name) or prismatic:
            cut -= 1
            continue
        break
    if cut < len(chain):
        why.append(f"locked {', '.join(tree.name(j) for j in chain[cut:])} (gripper, finger or mimic joint)")
        chain = chain[:cut]
    if len(chain) > _ARM_MAX:
        why.append(
            f"kept the first {_ARM_MAX} joints, locked {', '.join(tree.name(j) for j in chain[_ARM_MAX:])}"
        )
        chain = chain[:_ARM_MAX]
    return chain, "; ".join(why)


def foot_frame(
    tree: JointTree, ankle: int, up: np.ndarray, R_world: np.ndarray
) -> tuple[str, np.ndarray | None]:
    """The lowest body frame on the ankle joint (not a sensor's; a ``sole``/``foot`` name wins ties
    within 1 mm),
    and the rpy [rad] of a frame levelled with the ground on it if its axes are not forward/left/up."""
    cands = []
    for fid in tree.bodies[ankle]:
        name = tree.model.frames[fid].name
        h = float(tree.fpos(fid) @ up)
        low = name.lower()
        rank = 0 if "sole" in low else 1 if "foot" in low else 2
        sensor = bool(re.search(r"imu|sensor|camera|(^|_)ft(_|$)|fsr|force|optical", low))
        cands.append((sensor, round(h, 3), rank, fid))
    cands.sort()
    fid = cands[0][3]
    name = tree.model.frames[fid].name
    R = tree.data.oMf[fid].rotation
    R_rel = R.T @ R_world
    if np.linalg.norm(R_rel - np.eye(3)) < 1e-6:
        return name, None
    return name, np.asarray(pin.rpy.matrixToRpy(R_rel), dtype=float)


def hand_frame(tree: JointTree, arm: list[int]) -> str:
    """The link at the end of the arm: a body on its last joint named like a hand, palm, tool or
    gripper base (not a finger), else the one farthest from the shoulder."""
    last = arm[-1]
    shoulder = tree.pos(arm[0])
    cands = [fid for fid in tree.bodies[last]]
    named = [
        f
        for f in cands
        if re.search(r"hand|palm|tool|gripper.*base|wrist", tree.model.frames[f].name, re.I)
        and not re.search(r"finger|thumb|tip|optical|(^|_)ft(_|$)", tree.model.frames[f].name, re.I)
    ]
    pool = named or cands
    best = max(pool, key=lambda f: np.linalg.norm(tree.fpos(f) - shoulder))
    return tree.model.frames[best].name


def head_point(
    tree: JointTree,
    joints: list[int],
    up: np.ndarray,
    fwd: np.ndarray,
    collision: pin.GeometryModel | None,
    visual: pin.GeometryModel | None,
) -> tuple[str | None, list[float] | None, str]:
    """The head point: the link (on ``joints``) whose geometry reaches highest, and the centre of
    that geometry in the link's frame [m] (None: the link's origin); with a reason."""
    if not joints:
        return None, None, ""
    body_of_joint = {}
    for j in joints:
        for fid in tree.bodies[j]:
            body_of_joint.setdefault(j, []).append(fid)
    for geom in (visual, collision):
        if geom is None:
            continue
        best = None
        for go in geom.geometryObjects:
            if go.parentJoint not in joints:
                continue
            pts, kind = _geometry_points(go.geometry)
            if len(pts) == 0:
                continue
            T = tree.data.oMi[go.parentJoint] * go.placement  # (mesh vertices come scaled: see soles.py)
            world = pts @ T.rotation.T + T.translation
            top = float((world @ up).max())
            if best is None or top > best[0]:
                best = (top, go, world)
        if best is None:
            continue
        _, go, world = best
        fid = (
            go.parentFrame
            if 0 < go.parentFrame < len(tree.model.frames)
            else body_of_joint[go.parentJoint][0]
        )
        # the front of the geometry's box, at mid height: off the neck's and the torso's yaw axes
        # (a point on a joint's axis is one that joint cannot move)
        B = np.c_[fwd, np.cross(up, fwd), up]
        local_pts = world @ B
        centre_b = 0.5 * (local_pts.min(axis=0) + local_pts.max(axis=0))
        centre_b[0] = local_pts[:, 0].max()
        T_f = tree.data.oMf[fid]
        local = T_f.actInv(B @ centre_b)
        return (
            tree.model.frames[fid].name,
            [float(v) for v in local],
            f"at the front of the geometry of {tree.model.frames[fid].name} (the link reaching highest), "
            "off the neck's and torso's yaw axes",
        )
    fid, _ = tree.farthest_body(joints, np.zeros(3), up)
    if fid is None:
        return None, None, ""
    return tree.model.frames[fid].name, None, "the highest link of the upper body (no geometry to centre on)"
