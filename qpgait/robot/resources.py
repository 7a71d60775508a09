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
