"""The run-directory reader under its old name: :mod:`qpgait.rundir` (shared by the viewer, the
MuJoCo replay and the sweep)."""

from qpgait.rundir import SIM_BASE_COLUMNS, Foothold, RunData, check_run_dir, check_run_robot, load_run

__all__ = ["SIM_BASE_COLUMNS", "Foothold", "RunData", "check_run_dir", "check_run_robot", "load_run"]
