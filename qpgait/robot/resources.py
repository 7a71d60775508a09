"""Locating robot description files: project data, spec-relative paths, example-robot-data."""

from __future__ import annotations

import contextlib
import logging
import os
import re
import sys
import tempfile
from collections.abc import Iterator
from importlib import metadata
from pathlib import Path

import numpy as np

from qpgait.errors import RobotSpecError

log = logging.getLogger(__name__)

ERD_PREFIX = "example-robot-data:"
DATA_DIR = Path(__file__).resolve().parent / "data"


def example_robot_data_dir() -> Path | None:
    """Return the ``robots/`` folder of the installed ``example-robot-data`` package, or None.

    Looks, in order, at the ``EXAMPLE_ROBOT_DATA_DIR`` environment variable, the pip (cmeel)
    distribution ``example-robot-data`` and the legacy ``example_robot_data`` Python module.
    """
    env = os.environ.get("EXAMPLE_ROBOT_DATA_DIR")
    if env and Path(env).is_dir():
        return Path(env)
    try:
        dist = metadata.distribution("example-robot-data")
        path = Path(str(dist.locate_file("cmeel.prefix/share/example-robot-data/robots")))
        if path.is_dir():
            return path
    except metadata.PackageNotFoundError:
        pass
    try:  # older releases shipped a Python module
        import example_robot_data  # type: ignore[import-not-found]

        path = Path(example_robot_data.EXAMPLE_ROBOT_DATA_MODEL_DIR)
        if path.is_dir():
            return path
    except (ImportError, AttributeError) as exc:
        if isinstance(exc.__cause__, KeyboardInterrupt):  # a signal during the import: not a missing module
            raise exc.__cause__ from None
    return None


def resolve_urdf(urdf: str, spec_dir: Path, *, source: str | None = None) -> Path:
    """Turn the ``urdf`` field of a robot spec into an existing file path.

    Args:
        urdf: ``example-robot-data:<path inside its robots/ folder>`` or a path, relative to the
            spec's folder or absolute.
        spec_dir: folder of the spec file.
        source: name of the spec file, for error messages.
    """
    if urdf.startswith(ERD_PREFIX):
        root = example_robot_data_dir()
        if root is None:
            raise RobotSpecError(
                f"'{urdf}' needs the package example-robot-data, which is not installed "
                "(pip install 'qpgait[robots]' or pip install example-robot-data)",
                source=source,
                field="urdf",
            )
        path = root / urdf[len(ERD_PREFIX) :]
    else:
        path = Path(urdf)
        if not path.is_absolute():
            path = spec_dir / path
    if not path.is_file():
        raise RobotSpecError(f"URDF file not found: {path}", source=source, field="urdf")
    return path


def package_dirs_for(urdf_path: Path) -> list[str]:
    """Folders where ``package://`` mesh URIs of ``urdf_path`` may be resolved."""
    dirs = [str(urdf_path.parent), str(urdf_path.parent.parent)]
    root = example_robot_data_dir()
    if root is not None:
        # example-robot-data meshes are written package://example-robot-data/robots/...
        dirs += [str(root), str(root.parent), str(root.parent.parent)]
    return dirs


class NativeOutput:
    """What native code wrote to the process's stderr inside :func:`native_stderr_captured`."""

    text: str = ""


@contextlib.contextmanager
def native_stderr_captured() -> Iterator[NativeOutput]:
    """Capture what C/C++ code (urdfdom, called by pinocchio's URDF parser) prints on file
    descriptor 2, so that a bad URDF gives qpgait's one-line error and not extra native lines.

    The captured text is on the yielded object (for the caller's message) and logged at debug
    level; Python's own ``sys.stderr`` is flushed first and keeps working.
    """
    out = NativeOutput()
    fd = 2  # native code writes to the descriptor, whatever Python's sys.stderr is now
    try:
        os.fstat(fd)
    except OSError:  # no stderr at all: nothing to capture
        yield out
        return
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        with contextlib.suppress(AttributeError, OSError, ValueError):
            sys.stderr.flush()
        saved = os.dup(fd)
        os.dup2(tmp.fileno(), fd)
        try:
            yield out
        finally:
            os.dup2(saved, fd)
            os.close(saved)
            tmp.seek(0)
            out.text = tmp.read().decode("utf-8", "replace")
            if out.text.strip():
                log.debug("native output: %s", out.text.strip())


def urdf_model(path: str | Path, root_joint=None):
    """``pinocchio.buildModelFromUrdf`` without urdfdom's own lines on stderr, its error one line.

    Args:
        path: the URDF file.
        root_joint: a pinocchio joint model for the root (e.g. ``JointModelFreeFlyer()``), or None.

    Raises:
        ValueError, RuntimeError: as pinocchio does, the message on one line without the parser's
            source location.
    """
    import pinocchio as pin

    args = (str(path),) if root_joint is None else (str(path), root_joint)
    failure = None
    with native_stderr_captured() as native:
        try:
            return pin.buildModelFromUrdf(*args)
        except (RuntimeError, ValueError) as exc:
            failure = exc
    said = " ".join(f"{failure} {native.text}".split())  # the parser's own words, on one line
    said = re.sub(r"\s*at line \d+ in \S+", "", said).replace(".Error:", ". Error:")
    raise type(failure)(said) from None


#: largest mass of one link a URDF may give [kg] (a hundred tonnes: past it the number is a mistake)
MAX_LINK_MASS = 1e5
#: most moving joints of a URDF: humanoids have 20 to 70; pinocchio's data grows with their cube
#: (measured: 100 joints 0.14 GB, 200 0.6 GB, 300 1.8 GB; 500 took 8 GB)
MAX_URDF_JOINTS = 150


def check_urdf_physics(root, source: str) -> None:
    """Refuse URDF numbers the kinematics and dynamics cannot use (before pinocchio builds on them).

    Args:
        root: the parsed ``<robot>`` element (``xml.etree.ElementTree``).
        source: the file, for messages.

    Raises:
        RobotSpecError: more than :data:`MAX_URDF_JOINTS` moving joints; a link that is the child
            of two joints (a loop: urdfdom keeps one of them silently); a link mass that is
            negative, not finite or over :data:`MAX_LINK_MASS`
            (pinocchio takes them, and a negative mass makes the CoM meaningless); no mass at all
            (every link massless: no CoM); a revolute or prismatic joint whose axis is zero or not
            finite (pinocchio turns it into NaN motion).
    """
    import math

    joints = root.findall("joint")  # the <robot>'s own (a <transmission> names joints too)
    moving = sum(1 for j in joints if j.get("type") not in (None, "fixed"))
    if moving > MAX_URDF_JOINTS:
        raise RobotSpecError(
            f"{moving} moving joints; at most {MAX_URDF_JOINTS} (humanoids have 20 to 70, and the "
            "kinematics' memory grows with the cube of the count: 500 joints took 8 GB)",
            source=source,
        )
    parents: dict[str, str] = {}
    for joint in joints:
        child = joint.find("child")
        name = None if child is None else child.get("link")
        if name is None:
            continue  # urdfdom refuses it
        if name in parents:
            raise RobotSpecError(
                f"link {name!r} is the child of joints {parents[name]!r} and {joint.get('name')!r}: a "
                "kinematic loop; a URDF is a tree (each link has one parent joint)",
                source=source,
            )
        parents[name] = joint.get("name", "?")
    total = 0.0
    for link in root.findall("link"):
        mass = link.find("inertial/mass")
        if mass is None:
            continue
        text = mass.get("value", "0")
        try:
            m = float(text)
        except ValueError:
            raise RobotSpecError(f"link {link.get('name')!r}: mass {text!r} is not a number",
                                 source=source) from None
        if not (math.isfinite(m) and 0.0 <= m <= MAX_LINK_MASS):
            raise RobotSpecError(
                f"link {link.get('name')!r}: mass {text} kg; must be in [0, {MAX_LINK_MASS:g}] kg",
                source=source,
            )
        total += m
    if total <= 0.0:
        raise RobotSpecError("every link has zero mass: the robot has no centre of mass to balance",
                             source=source)
    for joint in joints:
        if joint.get("type") not in ("revolute", "continuous", "prismatic"):
            continue
        axis = joint.find("axis")
        text = "1 0 0" if axis is None else axis.get("xyz", "1 0 0")
        try:
            xyz = [float(v) for v in text.split()]
        except ValueError:
            xyz = []
        if len(xyz) != 3 or not all(math.isfinite(v) for v in xyz) or math.hypot(*xyz) < 1e-9:
            raise RobotSpecError(
                f"joint {joint.get('name')!r}: axis {text!r}; must be three finite numbers, not all zero",
                source=source,
            )


def check_moved_mass(model, source: str) -> None:
    """Refuse a model whose joints move no mass (every link but the root massless): its CoM
    cannot be computed from the joints (pinocchio's is 0/0) nor moved by them.

    Raises:
        RobotSpecError: the moving links' total mass is zero.
    """
    if sum(float(model.inertias[i].mass) for i in range(1, model.njoints)) <= 0.0:
        raise RobotSpecError(
            "every link the joints move has zero mass: the joints cannot move the centre of mass "
            "(give the links their <inertial> masses)",
            source=source,
        )


def resolve_mesh(uri: str, urdf_path: Path) -> tuple[Path | None, list[str]]:
    """The file a URDF ``<mesh filename>`` names, and the places looked at.

    ``package://PKG/REST`` is looked for as ``DIR/PKG/REST`` and ``DIR/REST`` in each folder of
    :func:`package_dirs_for`; ``file://`` and plain paths relative to the URDF's folder.

    Returns:
        (the file or None, the candidate paths tried, in order).
    """
    tried: list[str] = []
    if uri.startswith("package://"):
        rest = uri[len("package://") :]
        tail = rest.split("/", 1)[1] if "/" in rest else rest
        candidates = [Path(d) / rest for d in package_dirs_for(urdf_path)]
        candidates += [Path(d) / tail for d in package_dirs_for(urdf_path)]
    else:
        plain = Path(uri[len("file://") :] if uri.startswith("file://") else uri)
        candidates = [plain if plain.is_absolute() else urdf_path.parent / plain]
    for candidate in candidates:
        tried.append(str(candidate))
        if candidate.is_file():
            return candidate.resolve(), tried
    return None, tried


def _mesh_readable(path: Path, scale: str | None) -> bool:
    """Whether coal (pinocchio's geometry library) can load the mesh file."""
    try:
        import coal

        values = [float(v) for v in (scale or "1 1 1").split()]
        coal.MeshLoader().load(str(path), np.array(values if len(values) == 3 else values * 3))
    except Exception:  # noqa: BLE001 - any failure of the native loader means "not readable"
        return False
    return True


#: (file, what) warned of once per process: a URDF is read for the model, its soles and its visuals
_WARNED: set[tuple[str, str]] = set()


def urdf_geometry(model, path: str | Path, kind, *, source: str | None = None):
    """``pinocchio.buildGeomFromUrdf`` that never prints native lines and never half-reads silently.

    The URDF is read with Python's XML parser first and repaired where urdfdom would drop more
    than the faulty element: a ``<material>`` without a name (urdfdom then drops the link's whole
    geometry, and with it the file's) gets one; a ``<mesh>`` whose file cannot be found is removed
    with its ``<visual>``/``<collision>`` element, one warning naming it and the places looked
    at; a mesh found but not readable is removed the same way when the whole file fails. What
    urdfdom still prints on file descriptor 2 becomes one warning line.

    Args:
        model: the pinocchio model built from the same URDF.
        path: the URDF file.
        kind: ``pin.GeometryType.COLLISION`` or ``VISUAL``.
        source: the file named in messages (default ``path``).

    Raises:
        RuntimeError, ValueError: urdfdom refuses the repaired file (message on one line).
    """
    import xml.etree.ElementTree as ET

    import pinocchio as pin

    path = Path(path)
    src = source or str(path)
    tag = "collision" if kind == pin.GeometryType.COLLISION else "visual"
    root = ET.parse(path).getroot()
    unnamed = 0
    for material in root.iter("material"):
        if not material.get("name"):
            unnamed += 1
            material.set("name", f"qpgait_unnamed_material_{unnamed}")
    if unnamed and (str(path.resolve()), "material") not in _WARNED:
        _WARNED.add((str(path.resolve()), "material"))
        log.warning("%s: %d <material> element(s) without a name (urdfdom would drop their links' "
                    "geometry); read as named", src, unnamed)
    meshes: list[tuple[ET.Element, ET.Element, ET.Element, Path]] = []
    for link in root.findall("link"):
        for element in list(link.findall(tag)):
            mesh = element.find("geometry/mesh")
            if mesh is None:
                continue
            uri = mesh.get("filename", "")
            found, tried = resolve_mesh(uri, path)
            if found is None:
                log.warning("%s: link %r: %s mesh %r not found (looked at %s); that %s is left out",
                            src, link.get("name"), tag, uri, ", ".join(tried), tag)
                link.remove(element)
                continue
            mesh.set("filename", str(found))
            meshes.append((link, element, mesh, found))
    dirs = package_dirs_for(path)

    def build():
        with native_stderr_captured() as native:
            try:
                geom = pin.buildGeomFromUrdfString(model, ET.tostring(root, encoding="unicode"), kind,
                                                   package_dirs=dirs)
            except (RuntimeError, ValueError) as exc:
                return None, exc, native
        return geom, None, native

    geom, failure, native = build()
    if failure is not None and meshes:
        for link, element, mesh, found in meshes:
            if not _mesh_readable(found, mesh.get("scale")):
                log.warning("%s: link %r: %s mesh %s cannot be read; that %s is left out",
                            src, link.get("name"), tag, found, tag)
                link.remove(element)
        geom, failure, native = build()
    said = re.sub(r"\s*at line \d+ in \S+", "", " ".join(native.text.split()))
    if failure is not None:
        raise type(failure)(" ".join(f"{failure} {said}".split())) from None
    if said:
        log.warning("%s: the URDF parser said (%s geometry): %s", src, tag,
                    said if len(said) <= 300 else said[:300] + " …")
    return geom
