"""The robot as meshcat objects: visual geometry per joint frame, a skeleton, the feet's footprint.

Everything here is expressed in joint frames of ``robot.model`` (index 0 is the root link), so
that the animation only has to move one node per joint.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from qpgait.robot import Robot
from qpgait.viewer import mesh

log = logging.getLogger(__name__)

RX90 = np.array([[1.0, 0, 0, 0], [0, 0, -1.0, 0], [0, 1.0, 0, 0], [0, 0, 0, 1.0]])
"""three.js cylinders run along y, URDF cylinders along z: rotate +90° about x."""


@dataclass
class VisualPart:
    """One visual: ``kind`` ("box", "cylinder", "sphere", "ellipsoid", "mesh") with its data.

    Attributes:
        joint: joint index of ``robot.model`` that carries it.
        name: geometry name (unique).
        placement: pose in the joint frame (4×4), three.js axis conventions already applied.
        kind: primitive kind or "mesh".
        params: primitive sizes (box lengths, cylinder height/radius, sphere radius, radii).
        vertices, faces: the triangles of a mesh (decimated).
        rgba: colour.
    """

    joint: int
    name: str
    placement: np.ndarray
    kind: str
    params: tuple[float, ...] = ()
    vertices: np.ndarray | None = None
    faces: np.ndarray | None = None
    rgba: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)


@dataclass
class RobotVisuals:
    """The robot's visual parts and what the scene needs to know about its feet.

    Attributes:
        parts: the visual parts (empty for a robot without visual geometry).
        triangles_in, triangles_out: mesh triangles before and after decimation.
        foot_min_z: lowest visual point of each foot below its foot frame [m] (<= 0).
        foot_box: per side, (centre x, centre y, length, width) of the foot's footprint in its
            foot frame [m].
        joint_points: per joint index, a few points of its visuals in the joint frame [m] (for
            framing the camera).
    """

    parts: list[VisualPart] = field(default_factory=list)
    triangles_in: int = 0
    triangles_out: int = 0
    foot_min_z: dict[str, float] = field(default_factory=dict)
    foot_box: dict[str, tuple[float, float, float, float]] = field(default_factory=dict)
    joint_points: dict[int, np.ndarray] = field(default_factory=dict)


def load_visuals(robot: Robot, max_triangles: int = 80_000) -> RobotVisuals:
    """Visual parts of ``robot`` with meshes decimated to ``max_triangles`` in total (0: no cap)."""
    try:
        gmodel = robot.visual_model()
    except (RuntimeError, ValueError, OSError) as exc:
        log.warning("%s: no visual model (%s); drawing the skeleton only", robot.name, exc)
        gmodel = None
    out = RobotVisuals()
    if gmodel is None:
        _default_feet(robot, out)
        return out
    pending: list[tuple[int, str, np.ndarray, tuple, np.ndarray, np.ndarray]] = []
    samples: dict[int, list[np.ndarray]] = {}
    for go in gmodel.geometryObjects:
        geom = go.geometry
        kind = mesh.geometry_kind(geom)
        T = np.array(go.placement.homogeneous)
        rgba = tuple(float(c) for c in np.asarray(go.meshColor, dtype=float).reshape(-1)[:4])
        j = int(go.parentJoint)
        pts = mesh.sample_points(geom)
        if pts is not None:
            part = _primitive(j, go.name, T, kind, geom, rgba)
            if part is None:
                log.warning("%s: unsupported visual %s (%s) skipped", robot.name, go.name, kind)
                continue
            out.parts.append(part)
        else:
            tri = mesh.triangles_of(geom)
            if tri is None:
                log.warning("%s: visual %s (%s) has no triangles; skipped", robot.name, go.name, kind)
                continue
            pending.append((j, go.name, T, rgba, *tri))
            pts = tri[0]
        samples.setdefault(j, []).append(pts @ T[:3, :3].T + T[:3, 3])
    limits = mesh.budgets([len(p[5]) for p in pending], max_triangles)
    for (j, name, T, rgba, V, F), limit in zip(pending, limits):
        out.triangles_in += len(F)
        Vd, Fd = mesh.decimate(V, F, limit)
        out.triangles_out += len(Fd)
        out.parts.append(VisualPart(j, name, T, "mesh", vertices=Vd, faces=Fd, rgba=rgba))
    if out.triangles_in:
        log.info(
            "%s: %d mesh triangles, %d after decimation", robot.name, out.triangles_in, out.triangles_out
        )
    _feet_from_samples(robot, samples, out)
    for j, pts in samples.items():
        P = np.vstack(pts)
        out.joint_points[j] = P[:: max(1, len(P) // 200)]
    return out


def _primitive(j: int, name: str, T: np.ndarray, kind: str, geom: object, rgba: tuple) -> VisualPart | None:
    if kind == "Box":
        return VisualPart(j, name, T, "box", tuple(2.0 * np.asarray(geom.halfSide, dtype=float)), rgba=rgba)
    if kind in ("Cylinder", "Capsule"):
        length = 2.0 * float(geom.halfLength) + (2.0 * float(geom.radius) if kind == "Capsule" else 0.0)
        return VisualPart(
            j, name, T @ RX90, "cylinder", (length, float(geom.radius), float(geom.radius)), rgba=rgba
        )
    if kind == "Cone":
        return VisualPart(
            j, name, T @ RX90, "cylinder", (2.0 * float(geom.halfLength), 0.0, float(geom.radius)), rgba=rgba
        )
    if kind == "Sphere":
        return VisualPart(j, name, T, "sphere", (float(geom.radius),), rgba=rgba)
    if kind == "Ellipsoid":
        return VisualPart(j, name, T, "ellipsoid", tuple(float(r) for r in geom.radii), rgba=rgba)
    return None


def _foot_frames(robot: Robot) -> dict[str, tuple[int, np.ndarray]]:
    """Per side: (parent joint index, foot frame pose in that joint frame)."""
    out = {}
    for side in ("left", "right"):
        frame = robot.model.frames[robot.frame_ids[f"{side}_foot"]]
        out[side] = (int(frame.parentJoint), np.array(frame.placement.homogeneous))
    return out


def _default_feet(robot: Robot, out: RobotVisuals) -> None:
    length, width = 0.45 * robot.leg_length, 0.22 * robot.leg_length
    for side in ("left", "right"):
        out.foot_min_z[side] = 0.0
        out.foot_box[side] = (0.0, 0.0, length, width)


def _feet_from_samples(robot: Robot, samples: dict[int, list[np.ndarray]], out: RobotVisuals) -> None:
    _default_feet(robot, out)
    for side, (j, T_jf) in _foot_frames(robot).items():
        if j not in samples:
            continue
        P = np.vstack(samples[j])
        T_fj = np.linalg.inv(T_jf)
        Pf = P @ T_fj[:3, :3].T + T_fj[:3, 3]  # in the foot frame
        zmin = float(Pf[:, 2].min())
        if zmin < -0.5 * robot.leg_length:  # the foot frame's body is not a foot: keep defaults
            continue
        # footprint: the points near the sole
        low = Pf[Pf[:, 2] <= zmin + 0.1 * robot.leg_length]
        lo, hi = low[:, :2].min(axis=0), low[:, :2].max(axis=0)
        out.foot_min_z[side] = min(zmin, 0.0)
        out.foot_box[side] = (
            float((lo[0] + hi[0]) / 2),
            float((lo[1] + hi[1]) / 2),
            float(hi[0] - lo[0]),
            float(hi[1] - lo[1]),
        )


def skeleton(robot: Robot, radius: float) -> dict[int, tuple[np.ndarray, np.ndarray]]:
    """Per joint frame: tubes from its origin to its children's origins and to the feet frames,
    plus a small ball at the joint — the robot drawn as links between joint origins."""
    model = robot.model
    pieces: dict[int, list] = {j: [] for j in range(model.njoints)}
    for j in range(1, model.njoints):
        parent = int(model.parents[j])
        tip = np.array(model.jointPlacements[j].translation)
        pieces[parent].append(mesh.tube(np.array([np.zeros(3), tip]), radius, sides=6))
    for j, T_jf in _foot_frames(robot).values():
        pieces[j].append(mesh.tube(np.array([np.zeros(3), T_jf[:3, 3]]), radius, sides=6))
    ball = _ball(1.8 * radius)
    out = {}
    for j, parts in pieces.items():
        merged = mesh.merge([*parts, ball])
        if merged is not None:
            out[j] = merged
    return out


def _ball(r: float) -> tuple[np.ndarray, np.ndarray]:
    """A small octahedron-ish ball (8 faces) of radius r."""
    V = np.vstack([np.eye(3), -np.eye(3)]) * r
    F = np.array([[0, 1, 2], [1, 3, 2], [3, 4, 2], [4, 0, 2], [1, 0, 5], [3, 1, 5], [4, 3, 5], [0, 4, 5]])
    return V, F
