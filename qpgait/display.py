"""How the command-line tools print a path: relative to the current directory when it lies inside
it, absolute otherwise (the same rule for every command's "results in" and "wrote")."""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["display_path"]


def display_path(path: str | os.PathLike) -> str:
    """``path`` relative to the current directory if inside it (``runs/x``), else absolute."""
    absolute = Path(os.path.abspath(path))
    try:
        relative = absolute.relative_to(Path.cwd())
    except ValueError:
        return str(absolute)
    return str(relative) if relative.parts else "."
