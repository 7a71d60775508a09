"""The feet's soles: where each foot touches the ground, and how big its contact rectangle is.

A robot spec names a *foot frame* for each leg; on many URDFs that frame is the ankle, not the
sole (the G1's is 35 mm above and 35 mm behind its sole's centre). Footholds, the ZMP reference,
the cart-table height ``z_c`` and every support polygon need the sole, so qpgait finds it:

1. from the spec, ``feet: {sole_offset: [x, y, z], length, width}`` (offset of the left sole's
   centre in the left foot frame [m]; the right foot uses ``[x, -y, z]``); any of the three may be
   given alone, the others are then found as below;
2. else from the URDF's collision geometry on the foot's link: a box gives its bottom face;
   spheres, meshes, cylinders and capsules give the rectangle spanned by their lowest points (within
   :data:`CONTACT_BAND` of the lowest one) in the foot frame;
3. else the foot frame itself is the sole, with a rectangle scaled from the leg length
   (:data:`DEFAULT_SOLE_PER_LEG`), and a warning.

The sole frame has the foot frame's orientation (its z axis is taken as the vertical when the
robot stands at home) and sits at the centre of the contact rectangle.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

log = logging.getLogger(__name__)

__all__ = ["CONTACT_BAND", "DEFAULT_SOLE_PER_LEG", "Sole", "sole_from_collision"]

CONTACT_BAND = 0.004
"""Points within this height [m] of a foot's lowest collision point are in contact with the floor."""

DEFAULT_SOLE_PER_LEG = (0.36, 0.18)
"""(length, width) of a sole per metre of leg, used when neither the spec nor the URDF tells."""


@dataclass(frozen=True)
class Sole:
    """The sole of one foot.

    Attributes:
        side: ``"left"`` or ``"right"``.
        length: extent of the contact rectangle along the sole's x axis [m].
        width: extent along its y axis [m].
        p_foot_sole: position of the sole's centre in the spec's foot frame [m], shape (3,).
        source: where it came from: ``spec``, ``collision box``, ``collision spheres``,
            ``collision mesh``, ``collision`` (mixed shapes) or ``default``.
    """

    side: str
    length: float
    width: float
    p_foot_sole: tuple[float, float, float]
    source: str

    @property
    def offset_is_zero(self) -> bool:
        """True when the sole's centre is the foot frame's origin (within 0.1 mm)."""
        return bool(np.linalg.norm(self.p_foot_sole) < 1e-4)

    def corners(self) -> np.ndarray:
        """Corners of the contact rectangle in the sole frame, counter-clockwise, shape (4, 2) [m]."""
        a, b = 0.5 * self.length, 0.5 * self.width
        return np.array([[a, b], [-a, b], [-a, -b], [a, -b]])


def _geometry_points(geometry) -> tuple[np.ndarray, str]:
    """Sample points [m] of one hpp-fcl shape in its own frame, and the shape's kind."""
    kind = type(geometry).__name__
    if kind == "Box":
        h = np.asarray(geometry.halfSide, dtype=float)
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        return signs * h, "box"
    if kind == "Sphere":
        r = float(geometry.radius)
        return np.array(
            [[0.0, 0.0, -r], [r, 0.0, 0.0], [-r, 0.0, 0.0], [0.0, r, 0.0], [0.0, -r, 0.0]]
        ), "spheres"
    if kind in ("Cylinder", "Capsule"):
        r, h = float(geometry.radius), float(geometry.halfLength)
        ang = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
        ring = np.c_[r * np.cos(ang), r * np.sin(ang)]
        ends = [np.c_[ring, np.full(16, z)] for z in (-h, h)]
        pts = np.vstack(ends)
        if kind == "Capsule":
            pts = np.vstack([pts, [[0.0, 0.0, -h - r], [0.0, 0.0, h + r]]])
        return pts, kind.lower()
    verts = None
    try:
        verts = np.asarray(geometry.vertices(), dtype=float)
    except (AttributeError, TypeError, RuntimeError):
        n = getattr(geometry, "num_vertices", 0)
        if n:
            verts = np.array([geometry.vertices(i) for i in range(n)], dtype=float)
    if verts is None or verts.ndim != 2 or verts.shape[1] != 3 or len(verts) == 0:
        return np.zeros((0, 3)), kind
    return verts, "mesh"


def sole_from_collision(
    full: pin.Model, geom: pin.GeometryModel, joint_name: str, T_joint_foot: pin.SE3, side: str
) -> Sole | None:
    """The sole of a foot from the collision geometry attached to its joint, or None.

    Args:
        full: the URDF's full model (the one ``geom`` was built for).
        geom: its collision geometry.
        joint_name: the joint the foot frame hangs on.
        T_joint_foot: the foot frame in that joint's frame.
        side: ``"left"`` or ``"right"``.
    """
    if not full.existJointName(joint_name):
        return None
    jid = full.getJointId(joint_name)
    T_foot_joint = T_joint_foot.inverse()
    clouds, kinds = [], set()
    for go in geom.geometryObjects:
        if go.parentJoint != jid:
            continue
        pts, kind = _geometry_points(go.geometry)
        if len(pts) == 0:
            continue
        # (a mesh's vertices come scaled: pinocchio applies the URDF's scale when it loads the mesh,
        # and keeps meshScale for viewers; scaling them again shrank a 0.0067-scaled foot to 2 mm)
        T = T_foot_joint * go.placement
        clouds.append(pts @ T.rotation.T + T.translation)
        kinds.add(kind)
    if not clouds:
        return None
    pts = np.vstack(clouds)
    z_min = float(pts[:, 2].min())
    low = pts[pts[:, 2] <= z_min + CONTACT_BAND]
    lo, hi = low[:, :2].min(axis=0), low[:, :2].max(axis=0)
    if np.any(hi - lo < 0.01):  # a single contact point or line: use the whole footprint
        lo, hi = pts[:, :2].min(axis=0), pts[:, :2].max(axis=0)
    if np.any(hi - lo < 0.01):
        return None
    centre = 0.5 * (lo + hi)
    source = "collision " + kinds.pop() if len(kinds) == 1 else "collision"
    if hi[1] - lo[1] > 1.2 * (hi[0] - lo[0]):
        log.warning(
            "%s sole from the collision geometry is wider (%.0f mm) than long (%.0f mm): the foot "
            "frame's x axis may not point forward, or its mesh may be turned; check it (qpgait robot "
            "check) or give feet: {sole_offset, length, width} in the spec",
            side,
            1e3 * (hi[1] - lo[1]),
            1e3 * (hi[0] - lo[0]),
        )
    return Sole(
        side=side,
        length=float(hi[0] - lo[0]),
        width=float(hi[1] - lo[1]),
        p_foot_sole=(float(centre[0]), float(centre[1]), z_min),
        source=source,
    )
