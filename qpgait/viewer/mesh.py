"""Triangle meshes for the viewer: visual geometry as arrays, decimation, tubes for paths.

Meshes are plain ``(vertices (n, 3) float, faces (m, 3) int)`` pairs. Robot meshes are taken from
the coal/hpp-fcl objects that pinocchio loaded for the visual model (scale already applied), so
STL, DAE and OBJ files all arrive the same way; primitives (box, cylinder, sphere, ...) are left to
three.js and only sampled here (for the ground level and the foot size).
"""

from __future__ import annotations

import logging

import numpy as np

log = logging.getLogger(__name__)

PRIMITIVES = ("Box", "Cylinder", "Sphere", "Capsule", "Cone", "Ellipsoid")


def geometry_kind(geom: object) -> str:
    """Class name of a coal/hpp-fcl geometry ("Box", "BVHModelOBBRSS", "Convex", ...)."""
    return type(geom).__name__


def triangles_of(geom: object) -> tuple[np.ndarray, np.ndarray] | None:
    """Vertices and faces of a mesh-like coal geometry (BVH model or convex), else None."""
    try:
        if hasattr(geom, "tri_indices") and hasattr(geom, "num_tris"):
            n = int(geom.num_tris)
            V = np.array(geom.vertices(), dtype=float).reshape(-1, 3)
            tris = (geom.tri_indices(k) for k in range(n))
        elif hasattr(geom, "polygons") and hasattr(geom, "num_polygons"):
            n = int(geom.num_polygons)
            V = np.array(geom.points(), dtype=float).reshape(-1, 3)
            tris = (geom.polygons(k) for k in range(n))
        else:
            return None
        F = np.array([[t[0], t[1], t[2]] for t in tris], dtype=np.int64).reshape(-1, 3)
    except (AttributeError, RuntimeError, TypeError, IndexError) as exc:
        log.warning("cannot read the triangles of a %s: %s", geometry_kind(geom), exc)
        return None
    if V.size == 0 or F.size == 0 or F.max() >= len(V) or F.min() < 0:
        return None
    return V, F


def sample_points(geom: object) -> np.ndarray | None:
    """A few points on a primitive's surface in its own frame (extremes along x, y, z), or None."""
    kind = geometry_kind(geom)
    if kind == "Box":
        h = np.asarray(geom.halfSide, dtype=float)
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        return signs * h
    if kind in ("Cylinder", "Cone", "Capsule"):
        r, hl = float(geom.radius), float(geom.halfLength)
        a = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
        ring = np.c_[r * np.cos(a), r * np.sin(a), np.zeros_like(a)]
        pts = np.vstack([ring + [0, 0, -hl], ring + [0, 0, hl]])
        if kind == "Capsule":
            pts = np.vstack([pts, [[0, 0, -hl - r], [0, 0, hl + r]]])
        return pts
    if kind == "Sphere":
        r = float(geom.radius)
        return np.vstack([np.eye(3) * r, -np.eye(3) * r])
    if kind == "Ellipsoid":
        radii = np.asarray(geom.radii, dtype=float)
        return np.vstack([np.diag(radii), -np.diag(radii)])
    return None


def decimate(V: np.ndarray, F: np.ndarray, max_faces: int) -> tuple[np.ndarray, np.ndarray]:
    """Reduce a mesh to at most ``max_faces`` triangles by vertex clustering.

    Vertices are snapped to a uniform grid (each cell's vertices merge at their mean), degenerate
    and duplicate triangles are dropped; the cell size is bisected to land just under the budget.
    Coarse, but fast, dependency-free and good enough to see a robot's shape.
    """
    if len(F) <= max_faces:
        return V, F
    max_faces = max(int(max_faces), 4)
    extent = float(np.max(V.max(axis=0) - V.min(axis=0))) or 1.0
    lo, hi = extent * 1e-4, extent / 2.0
    best = _cluster(V, F, hi)
    for _ in range(18):
        mid = np.sqrt(lo * hi)
        Vc, Fc = _cluster(V, F, mid)
        if len(Fc) <= max_faces:
            best, hi = (Vc, Fc), mid
        else:
            lo = mid
        if hi / lo < 1.02:
            break
    return best


def _cluster(V: np.ndarray, F: np.ndarray, cell: float) -> tuple[np.ndarray, np.ndarray]:
    keys = np.floor((V - V.min(axis=0)) / cell).astype(np.int64)
    _, inverse, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    Vc = np.zeros((len(counts), 3))
    np.add.at(Vc, inverse, V)
    Vc /= counts[:, None]
    Fc = inverse[F]
    ok = (Fc[:, 0] != Fc[:, 1]) & (Fc[:, 1] != Fc[:, 2]) & (Fc[:, 0] != Fc[:, 2])
    Fc = Fc[ok]
    if len(Fc):
        _, first = np.unique(np.sort(Fc, axis=1), axis=0, return_index=True)
        Fc = Fc[np.sort(first)]
    used = np.unique(Fc)
    remap = np.full(len(Vc), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return Vc[used], remap[Fc]


def budgets(face_counts: list[int], total: int) -> list[int]:
    """Share a total triangle budget among meshes: small meshes keep all their faces.

    Returns per-mesh limits whose sum is at most ``max(total, sum of kept small meshes)``;
    ``total <= 0`` means no limit.
    """
    counts = [int(c) for c in face_counts]
    if total <= 0 or sum(counts) <= total:
        return counts
    limits = [0] * len(counts)
    remaining, open_ = int(total), sorted(range(len(counts)), key=lambda i: counts[i])
    while open_:
        share = remaining // len(open_)
        i = open_[0]
        if counts[i] <= share:  # fits in an equal share: keep it whole
            limits[i] = counts[i]
            remaining -= counts[i]
            open_.pop(0)
            continue
        for i in open_:  # the rest are cut proportionally to their size
            limits[i] = max(12, int(remaining * counts[i] / sum(counts[j] for j in open_)))
        break
    return limits


def tube(points: np.ndarray, radius: float, sides: int = 8) -> tuple[np.ndarray, np.ndarray] | None:
    """A closed-ring tube mesh along a polyline (WebGL draws lines 1 px wide; tubes scale).

    Returns None for fewer than two distinct points.
    """
    P = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(P) >= 2:
        keep = np.r_[True, np.linalg.norm(np.diff(P, axis=0), axis=1) > 1e-9]
        P = P[keep]
    if len(P) < 2:
        return None
    seg = np.diff(P, axis=0)
    seg /= np.linalg.norm(seg, axis=1, keepdims=True)
    tang = np.vstack([seg[0], seg[:-1] + seg[1:], seg[-1]])
    tang /= np.maximum(np.linalg.norm(tang, axis=1, keepdims=True), 1e-12)
    ref = np.array([0.0, 0.0, 1.0]) if abs(tang[0, 2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    n = np.cross(tang[0], ref)
    n /= np.linalg.norm(n)
    a = np.linspace(0.0, 2 * np.pi, sides, endpoint=False)
    rings = []
    for t in tang:  # parallel transport of the ring normal: no twist where the path turns
        n = n - np.dot(n, t) * t
        n /= max(np.linalg.norm(n), 1e-12)
        b = np.cross(t, n)
        rings.append(P[len(rings)] + radius * (np.outer(np.cos(a), n) + np.outer(np.sin(a), b)))
    V = np.vstack(rings)
    faces = []
    for i in range(len(P) - 1):
        for k in range(sides):
            a0, a1 = i * sides + k, i * sides + (k + 1) % sides
            b0, b1 = a0 + sides, a1 + sides
            faces += [(a0, a1, b1), (a0, b1, b0)]
    return V, np.array(faces, dtype=np.int64)


def merge(meshes: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray] | None:
    """Concatenate meshes into one (None if the list is empty)."""
    meshes = [m for m in meshes if m is not None]
    if not meshes:
        return None
    Vs, Fs, offset = [], [], 0
    for V, F in meshes:
        Vs.append(V)
        Fs.append(F + offset)
        offset += len(V)
    return np.vstack(Vs), np.vstack(Fs)


def simplify(points: np.ndarray, tol: float) -> np.ndarray:
    """Drop polyline points closer than ``tol`` to the chord of their neighbours (Douglas–Peucker)."""
    P = np.asarray(points, dtype=float)
    if len(P) < 3 or tol <= 0:
        return P
    keep = np.zeros(len(P), dtype=bool)
    keep[[0, -1]] = True
    stack = [(0, len(P) - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        a, b = P[i], P[j]
        ab = b - a
        n2 = float(ab @ ab)
        X = P[i + 1 : j] - a
        if n2 > 0:
            t = np.clip(X @ ab / n2, 0.0, 1.0)
            d = np.linalg.norm(X - np.outer(t, ab), axis=1)
        else:
            d = np.linalg.norm(X, axis=1)
        k = int(np.argmax(d))
        if d[k] > tol:
            m = i + 1 + k
            keep[m] = True
            stack += [(i, m), (m, j)]
    return P[keep]
