"""Vendor one robot of the zoo from a bare git mirror of its description repository.

    python examples/zoo/gather.py MIRROR.git PATH/IN/REPO.urdf NAME [--license LICENSE_PATH]
        [--url https://github.com/OWNER/REPO]

Writes ``examples/zoo/NAME/NAME.urdf``, ``LICENSE`` and ``SOURCE.md``. The URDF keeps every
link, joint, inertial and material as published; each ``<mesh>`` (visual and collision) is
replaced by the box that bounds it (its axis-aligned bounding box in the mesh's own frame, the
origin moved to the box's centre), so the zoo needs no mesh files: the feet's collision boxes give
the soles' bottom faces. A mesh that cannot be found or read is dropped with its element, and
listed in SOURCE.md. Run from the repository root; not part of the package.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np


def _git(mirror: str, *args: str) -> bytes:
    return subprocess.run(["git", "--git-dir", mirror, *args], check=True, capture_output=True).stdout


def _rpy_matrix(rpy: np.ndarray) -> np.ndarray:
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _find_mesh(uri: str, files: list[str], urdf_dir: str) -> str | None:
    """The repository path a mesh URI names: the longest path suffix that matches a file."""
    path = uri
    for prefix in ("package://", "file://", "model://"):
        if path.startswith(prefix):
            path = path[len(prefix) :]
    if not uri.startswith(("package://", "model://")):
        candidate = str(Path(urdf_dir, path)).replace("\\", "/")
        parts = []
        for part in candidate.split("/"):
            if part == "..":
                parts = parts[:-1]
            elif part not in ("", "."):
                parts.append(part)
        joined = "/".join(parts)
        if joined in files:
            return joined
    parts = path.split("/")
    for start in range(len(parts)):
        suffix = "/".join(parts[start:])
        matches = [f for f in files if f == suffix or f.endswith("/" + suffix)]
        if matches:
            return min(matches, key=len)
    return None


def _aabb(mirror: str, repo_path: str, scale: np.ndarray, tmp: Path) -> tuple[np.ndarray, np.ndarray]:
    import coal

    local = tmp / Path(repo_path).name
    local.write_bytes(_git(mirror, "show", f"HEAD:{repo_path}"))
    bvh = coal.MeshLoader().load(str(local), scale)
    bvh.computeLocalAABB()
    return np.array(bvh.aabb_local.min_), np.array(bvh.aabb_local.max_)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mirror")
    parser.add_argument("urdf")
    parser.add_argument("name")
    parser.add_argument("--license", default="LICENSE")
    parser.add_argument("--url", default="")
    parser.add_argument("--text", help="a URDF file on disk (e.g. expanded from xacro) instead of the repo's")
    args = parser.parse_args(argv)
    out = Path("examples/zoo") / args.name
    out.mkdir(parents=True, exist_ok=True)
    commit = _git(args.mirror, "rev-parse", "HEAD").decode().strip()
    files = _git(args.mirror, "ls-tree", "-r", "--name-only", "HEAD").decode().splitlines()
    text = Path(args.text).read_bytes() if args.text else _git(args.mirror, "show", f"HEAD:{args.urdf}")
    root = ET.fromstring(text)
    dropped: list[str] = []
    boxed = 0
    with tempfile.TemporaryDirectory() as tmpdir:
        for link in root.iter("link"):
            for kind in ("visual", "collision"):
                for element in list(link.findall(kind)):
                    geometry = element.find("geometry")
                    mesh = None if geometry is None else geometry.find("mesh")
                    if mesh is None:
                        continue
                    uri = mesh.get("filename", "")
                    scale = np.array([float(s) for s in mesh.get("scale", "1 1 1").split()])
                    found = _find_mesh(uri, files, str(Path(args.urdf).parent))
                    try:
                        if found is None:
                            raise FileNotFoundError(uri)
                        lo, hi = _aabb(args.mirror, found, scale, Path(tmpdir))
                        if not (np.all(np.isfinite(lo)) and np.all(hi >= lo)):
                            raise ValueError("empty mesh")
                    except subprocess.CalledProcessError:
                        dropped.append(f"{link.get('name')} {kind}: {uri} (not in the snapshot)")
                        link.remove(element)
                        continue
                    except Exception as exc:  # noqa: BLE001 - a vendoring tool: report and go on
                        dropped.append(f"{link.get('name')} {kind}: {uri} ({type(exc).__name__}: {exc})")
                        link.remove(element)
                        continue
                    origin = element.find("origin")
                    if origin is None:
                        origin = ET.SubElement(element, "origin")
                    xyz = np.array([float(v) for v in origin.get("xyz", "0 0 0").split()])
                    rpy = np.array([float(v) for v in origin.get("rpy", "0 0 0").split()])
                    centre = xyz + _rpy_matrix(rpy) @ ((lo + hi) / 2)
                    origin.set("xyz", " ".join(f"{v:.6g}" for v in centre))
                    origin.set("rpy", " ".join(f"{v:.6g}" for v in rpy))
                    geometry.remove(mesh)
                    size = np.maximum(hi - lo, 1e-4)
                    ET.SubElement(geometry, "box", size=" ".join(f"{v:.6g}" for v in size))
                    boxed += 1
    ET.indent(root, space="  ")
    body = ET.tostring(root, encoding="unicode")
    header = (
        f"<?xml version=\"1.0\"?>\n<!-- {args.name}: {args.url or args.mirror} @ {commit}, {args.urdf};\n"
        "     vendored by examples/zoo/gather.py: every mesh replaced by its bounding box -->\n"
    )
    (out / f"{args.name}.urdf").write_text(header + body + "\n")
    try:
        (out / "LICENSE").write_bytes(_git(args.mirror, "show", f"HEAD:{args.license}"))
    except subprocess.CalledProcessError:
        print(f"{args.name}: no {args.license} in the repository", file=sys.stderr)
    lines = [
        f"# {args.name}",
        "",
        f"- source: {args.url or args.mirror}",
        f"- commit: {commit}",
        f"- file: `{args.urdf}`",
        f"- license: `{args.license}` of that repository, copied to `LICENSE`",
        f"- vendored by `examples/zoo/gather.py`: {boxed} meshes replaced by their bounding boxes",
    ]
    if dropped:
        lines += ["- meshes dropped (not found or not readable):", *[f"  - {d}" for d in dropped]]
    (out / "SOURCE.md").write_text("\n".join(lines) + "\n")
    print(f"{args.name}: {boxed} meshes boxed, {len(dropped)} dropped -> {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
