"""See a walk: one self-contained HTML file that animates a solved run in 3D.

``write_html(run_dir)`` reads a run directory written by ``qpgait run`` and writes ``walk.html``
next to it: meshcat's JavaScript viewer (three.js) inline, the robot's visual geometry (meshes
embedded as data, decimated to a triangle budget), the planned and solved swing-foot paths, the
CoM and ZMP traces and the footholds, with play/pause and a time slider. The page fetches nothing.

Example::

    from qpgait.viewer import write_html
    path = write_html("runs/paper24")      # -> runs/paper24/walk.html
"""

from __future__ import annotations

from qpgait.rundir import RunData, load_run
from qpgait.viewer.core import DEFAULT_MAX_TRIANGLES, HTML_NAME, write_html
from qpgait.viewer.page import MissingViewerError

__all__ = ["DEFAULT_MAX_TRIANGLES", "HTML_NAME", "MissingViewerError", "RunData", "load_run", "write_html"]
