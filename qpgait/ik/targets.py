"""Task targets of one IK knot, in the world frame (SI units)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Targets:
    """World-frame targets of the chapter's row blocks; a None field means "no target".

    Attributes:
        R_world_base: base (pelvis) orientation target, 3×3.
        T_world_swing: swing foot frame pose target, 4×4.
        p_world_com: centre-of-mass position target [m], (3,).
        points: frame-origin position targets [m] by key (``left_hand``, ``right_hand``, ``head``).
        q_posture: posture regularisation target [rad], (nq,).
        frames: targets of the stack's frame tasks by task name: (3,) position [m], 3×3
            orientation or 4×4 pose, as the task's ``type``.
    """

    R_world_base: np.ndarray | None = None
    T_world_swing: np.ndarray | None = None
    p_world_com: np.ndarray | None = None
    points: dict[str, np.ndarray] = field(default_factory=dict)
    q_posture: np.ndarray | None = None
    frames: dict[str, np.ndarray] = field(default_factory=dict)
