"""The knot loop that ties a gait plan to an IK solver and records the results."""

from qpgait.walk.loop import (
    HomeReference,
    WalkSettings,
    home_com_offset,
    initial_footholds,
    knot_targets,
    walk,
)
from qpgait.walk.records import KnotRecord, WalkResult

__all__ = [
    "HomeReference",
    "KnotRecord",
    "WalkResult",
    "WalkSettings",
    "home_com_offset",
    "initial_footholds",
    "knot_targets",
    "walk",
]
