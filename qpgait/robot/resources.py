"""Locating robot description files: project data, spec-relative paths, example-robot-data."""

from __future__ import annotations

import os
from importlib import metadata
from pathlib import Path

from qpgait.errors import RobotSpecError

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
    except (ImportError, AttributeError):
        pass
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
