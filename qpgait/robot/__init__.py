"""Robot models: URDF + robot spec → pinocchio model, limbs, frames, limits, home posture."""

from qpgait.robot.model import BUILTIN_ROBOTS, Robot, build_robot, builtin_robot_names, load_robot
from qpgait.robot.resources import example_robot_data_dir
from qpgait.robot.spec import FRAME_KEYS, LIMB_KEYS, RobotSpec, load_spec

__all__ = [
    "BUILTIN_ROBOTS",
    "FRAME_KEYS",
    "LIMB_KEYS",
    "Robot",
    "RobotSpec",
    "build_robot",
    "builtin_robot_names",
    "example_robot_data_dir",
    "load_robot",
    "load_spec",
]
