"""``write_html``: run directory in, one self-contained HTML file out."""

from __future__ import annotations

import logging
from pathlib import Path

from qpgait.errors import InputError
from qpgait.rundir import RunData, load_run
from qpgait.viewer.motion import compute_motion
from qpgait.viewer.page import meshcat_assets, render_page, write_page
from qpgait.viewer.robot_visuals import load_visuals
from qpgait.viewer.scene import build_scene

log = logging.getLogger(__name__)

HTML_NAME = "walk.html"
"""File name of the page inside the run directory when no output path is given."""

DEFAULT_MAX_TRIANGLES = 80_000
"""Triangle budget of the robot's meshes (Talos and G1 meshes are decimated to it)."""


def _load_robot(run: RunData):
    from qpgait.robot import load_robot
    from qpgait.rundir import check_run_robot

    robot = load_robot(run.robot_source)
    check_run_robot(run, robot)  # another robot's joints would be shown at home: refused
    return robot


def write_html(
    run_dir: str | Path,
    out: str | Path | None = None,
    *,
    max_triangles: int = DEFAULT_MAX_TRIANGLES,
    title_name: str | None = None,
) -> Path:
    """Write the 3D animation of a solved walk as one self-contained HTML file.

    Args:
        run_dir: run directory (``summary.json`` and ``joints.csv`` required; ``plan.json`` and
            ``knots.csv`` used when present).
        out: output file; default ``run_dir / "walk.html"``. A directory means ``out / "walk.html"``.
        max_triangles: triangle budget for the robot's meshes (0: keep every triangle).
        title_name: the run's name in the page title (default: ``run_dir``'s name; ``qpgait run
            --html`` passes its output directory's, the page being made in its staging directory).

    Returns:
        The path of the written file.

    Raises:
        InputError: missing or malformed run directory, unknown robot.
        MissingViewerError: meshcat is not installed (an :class:`InputError` too).
    """
    meshcat_assets()  # fail early, before any kinematics, if the viewer script is missing
    run = load_run(run_dir)
    robot = _load_robot(run)
    motion = compute_motion(robot, run)
    visuals = load_visuals(robot, max_triangles=max_triangles)
    scene = build_scene(robot, run, motion, visuals)
    path = Path(out) if out is not None else run.run_dir / HTML_NAME
    if path.is_dir():
        path = path / HTML_NAME
    if path.suffix.lower() not in (".html", ".htm"):
        raise InputError(f"output must be an .html file, got {path}")
    s = run.summary
    subtitle = " · ".join(
        str(x)
        for x in (
            f"{robot.nq} DOF",
            f"solver {s.get('solver', '?')}",
            f"jacobian {s.get('jacobian', '?')}",
            f"{run.n_knots} knots",
            f"{int(max(run.steps) + 1) if len(run.steps) else 0} steps",
        )
    )
    meta = {
        "robot": robot.name,
        "duration": scene.duration,
        "camera_target": scene.camera_target,
        "toggles": {k: {"paths": v[0], "visible": v[1]} for k, v in scene.toggles.items()},
        "times": [float(t) for t in run.times],
        "steps": [int(v) for v in run.steps],
        "stance": list(run.stance),
        "index": [int(i) for i in run.index],
        "failed_knots": [int(i) for i in s.get("failed_knots", []) if isinstance(i, (int, float))],
        "triangles": visuals.triangles_out,
    }
    text = render_page(
        title=f"qpgait · {robot.name} · {title_name or run.run_dir.name}",
        subtitle=subtitle,
        commands=scene.commands,
        meta=meta,
        legend=scene.legend,
    )
    return write_page(path, text)
