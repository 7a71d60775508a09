"""The interface every walking IK solver implements (qpgait's own and the placo peer)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from qpgait.ik.targets import Targets


@dataclass(frozen=True)
class UpdateInfo:
    """Timing and status of one IK update.

    Attributes:
        build_time_s: kinematics + building the problem [s].
        solve_time_s: solving it and integrating [s].
        status: "ok" or a short solver status.
    """

    build_time_s: float
    solve_time_s: float
    status: str = "ok"


@dataclass(frozen=True)
class Pose:
    """Actual world-frame state of the robot after an update (what a knot records)."""

    q: np.ndarray
    T_world_base: np.ndarray
    T_world_stance: np.ndarray
    T_world_swing: np.ndarray
    p_world_com: np.ndarray


class WalkingIK(ABC):
    """A solver the knot loop can drive: start, switch stance, measure errors, update.

    Errors are ``target − current`` in the world frame, per task name: ``base_orientation`` (3,
    rad), ``swing_foot`` (6: m then rad), ``com`` (3, m), ``left_hand``/``right_hand``/``head`` (3,
    m), ``posture`` (nq, rad) — only the tasks the solver has.
    """

    name: str = "?"
    jacobian: str = "?"

    @abstractmethod
    def start(self, q0: np.ndarray, stance: str, T_world_stance: np.ndarray) -> None:
        """Place the robot at posture ``q0`` [rad], ``stance`` foot at ``T_world_stance`` (4×4)."""

    @abstractmethod
    def set_stance(self, stance: str) -> None:
        """Make ``stance`` the root foot, at its actual world pose (support switch)."""

    @abstractmethod
    def measure(self, targets: Targets) -> dict[str, np.ndarray]:
        """Task errors (target − current) for the current posture."""

    @abstractmethod
    def update(self, targets: Targets) -> UpdateInfo:
        """One IK update towards ``targets``; changes the posture."""

    @abstractmethod
    def pose(self) -> Pose:
        """The current posture and world poses."""

    @property
    @abstractmethod
    def q(self) -> np.ndarray:
        """Current joint positions [rad], (nq,)."""
