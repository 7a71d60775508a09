"""Stance-rooted kinematics: world positions, F-Jacobian / conventional row blocks, CoM Jacobian."""

from qpgait.kinematics.stance import (
    BLOCK_ROWS,
    KINDS,
    StanceKinematics,
    WorldState,
    base_and_swing_poses,
    other_side,
    row_blocks,
    world_state,
)

__all__ = [
    "BLOCK_ROWS",
    "KINDS",
    "StanceKinematics",
    "WorldState",
    "base_and_swing_poses",
    "other_side",
    "row_blocks",
    "world_state",
]
