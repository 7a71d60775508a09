"""meshcat objects for the viewer: materials, compact triangle meshes, the robot's parts.

Objects are meshcat's own (``meshcat.geometry``), lowered to the dicts of meshcat's protocol;
only triangle meshes use :class:`CompactMesh`, which sends 16-bit indices where they fit.
"""

from __future__ import annotations

import uuid
from typing import Any

import numpy as np

from qpgait.viewer.robot_visuals import VisualPart


def mg_module():
    """``meshcat.geometry``, imported on first use (meshcat is an optional dependency)."""
    import meshcat.geometry as mg

    return mg


def material(color: int, opacity: float = 1.0, *, basic: bool = False, **props: Any):
    """A Phong material (``basic``: unlit, flat colour) of colour 0xRRGGBB; extra three.js props."""
    mg = mg_module()
    cls = mg.MeshBasicMaterial if basic else mg.MeshPhongMaterial
    return cls(color=int(color), opacity=float(opacity), transparent=opacity < 1.0, **props)


def rgb_int(rgba: tuple[float, ...]) -> int:
    """(r, g, b[, a]) in [0, 1] as 0xRRGGBB."""
    r, g, b = (int(round(255 * min(max(c, 0.0), 1.0))) for c in rgba[:3])
    return (r << 16) | (g << 8) | b


def mesh_object(V: np.ndarray, F: np.ndarray, mat: Any):
    """A meshcat ``Mesh`` of vertices (n, 3) and triangles (m, 3) with material ``mat``."""
    return mg_module().Mesh(CompactMesh(V, F), mat)


def ext(code: int, a: np.ndarray):
    """A msgpack extension holding a typed array (meshcat's decoder: 0x14 Uint16Array,
    0x16 Uint32Array, 0x17 Float32Array)."""
    import umsgpack

    return umsgpack.Ext(code, np.ascontiguousarray(a).ravel().tobytes())


def f32(a: np.ndarray):
    """A float32 typed array for meshcat's msgpack decoder (ext type 0x17)."""
    return ext(0x17, np.asarray(a, dtype=np.float32))


class CompactMesh:
    """A triangle mesh lowered like meshcat's TriangularMeshGeometry, with 16-bit indices when
    they fit (meshcat's own always sends 32-bit ones)."""

    def __init__(self, V: np.ndarray, F: np.ndarray) -> None:
        self.uuid = str(uuid.uuid4())
        self.V = np.asarray(V, dtype=np.float32)
        self.F = np.asarray(F)

    def intrinsic_transform(self) -> np.ndarray:
        """No extra transform (meshcat's ``Object.lower`` asks for it)."""
        return np.eye(4)

    def lower_in_object(self, object_data: dict) -> str:
        """Add this geometry to a lowered object's ``geometries``; returns its uuid."""
        small = len(self.V) < 65536
        index = ext(0x14, self.F.astype(np.uint16)) if small else ext(0x16, self.F.astype(np.uint32))
        object_data.setdefault("geometries", []).append(
            {
                "uuid": self.uuid,
                "type": "BufferGeometry",
                "data": {
                    "attributes": {
                        "position": {
                            "itemSize": 3,
                            "type": "Float32Array",
                            "array": f32(self.V),
                            "normalized": False,
                        }
                    },
                    "index": {
                        "itemSize": 1,
                        "type": "Uint16Array" if small else "Uint32Array",
                        "array": index,
                        "normalized": False,
                    },
                },
            }
        )
        return self.uuid


def part_object(part: VisualPart):
    """The meshcat ``Mesh`` of one robot visual (primitive or triangle mesh)."""
    mg = mg_module()
    mat = material(
        rgb_int(part.rgba), part.rgba[3] if len(part.rgba) > 3 else 1.0, flatShading=part.kind == "mesh"
    )
    if part.kind == "mesh":
        return mesh_object(part.vertices, part.faces, mat)
    if part.kind == "box":
        geom = mg.Box(list(part.params))
    elif part.kind == "cylinder":
        length, r_top, r_bottom = part.params
        geom = mg.Cylinder(length, radiusTop=r_top, radiusBottom=r_bottom)
    elif part.kind == "sphere":
        geom = mg.Sphere(part.params[0])
    else:
        geom = mg.Ellipsoid(list(part.params))
    return mg.Mesh(geom, mat)
