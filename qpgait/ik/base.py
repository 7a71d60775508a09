"""The interface every walking IK solver implements (qpgait's own and the placo peer)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from qpgait.ik.targets import Targets


class UpdateInfo(NamedTuple):
    """Timing and status of one IK update.

    Attributes:
        build_time_s: kinematics + building the problem [s].
        solve_time_s: solving it and integrating [s].
        status: "ok", "reused" (a step that reused an earlier update's Jacobian and factorisation)
            or a short solver status.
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


#: the optional parts of :class:`WalkingIK` a solver declares in its ``capabilities``: the knot
#: loop and the online walker call a part only when the solver declares it
MOTION_BOUNDS = "motion_bounds"  # set_motion_bounds: hard posture bounds (joint velocity limits)
POSTURE_PULL = "posture_pull"  # set_posture_pull: a pull towards a reference posture
WARM_START = "warm_start"  # warm_start: continue from an initial guess
ERROR_RECORD = "error_record"  # error_record: the per-task norms of the last check, kept
STANCE_KINEMATICS = "stance_kinematics"  # kin: the StanceKinematics of the last check
CAPABILITIES = frozenset({MOTION_BOUNDS, POSTURE_PULL, WARM_START, ERROR_RECORD, STANCE_KINEMATICS})


def capabilities_of(ik) -> frozenset[str]:
    """The optional parts a solver declares (:attr:`WalkingIK.capabilities`; none for an object
    that is not a :class:`WalkingIK` and declares nothing)."""
    return frozenset(getattr(ik, "capabilities", ()))


class WalkingIK(ABC):
    """A solver the knot loop can drive: start, switch stance, measure errors, update.

    Errors are ``target − current`` in the world frame, per task name: ``base_orientation`` (3,
    rad), ``swing_foot`` (6: m then rad), ``com`` (3, m), ``left_hand``/``right_hand``/``head`` (3,
    m), ``posture`` (nq, rad) — only the tasks the solver has.

    Besides the required methods, the protocol has optional parts, each declared by name in
    :attr:`capabilities` (:data:`CAPABILITIES`): :meth:`set_motion_bounds`,
    :meth:`set_posture_pull`, :meth:`warm_start`, :meth:`error_record` and ``kin`` (the
    :class:`~qpgait.kinematics.StanceKinematics` of the last check, for the online ZMP learner).
    Callers test ``X in ik.capabilities`` instead of probing for attributes; an undeclared part
    raises :class:`NotImplementedError` (``error_record``: returns None). :meth:`error_norms`,
    :meth:`set_tolerance` and :meth:`T_world_stance_now` have working defaults.
    """

    name: str = "?"
    jacobian: str = "?"
    #: the optional parts this solver implements (names from :data:`CAPABILITIES`)
    capabilities: frozenset[str] = frozenset()
    #: user tasks and constraints (:mod:`qpgait.ik.contract`) the solver takes besides its stack
    extra_tasks: tuple = ()

    @abstractmethod
    def start(self, q0: np.ndarray, stance: str, T_world_stance: np.ndarray) -> None:
        """Place the robot at posture ``q0`` [rad], ``stance`` foot at ``T_world_stance`` (4×4)."""

    @abstractmethod
    def set_stance(self, stance: str) -> None:
        """Make ``stance`` the root foot, at its actual world pose (support switch)."""

    @abstractmethod
    def measure(self, targets: Targets) -> dict[str, np.ndarray]:
        """Task errors (target − current) for the current posture."""

    def error_norms(self, targets: Targets) -> tuple[tuple[str, ...], np.ndarray] | None:
        """Optional vectorised check: (block names, error norms [m or rad]) or None.

        The knot loop uses it instead of :meth:`measure` when a solver offers it (qpgait's own
        does; names as ``StanceIK.error_norms``). None, the default, means "use measure()".
        """
        return None

    def set_tolerance(self, tolerance_m: float | None) -> None:  # noqa: B027 - optional hook
        """Optional hint: the acceptable position error [m] the caller checks (default: ignored)."""

    def set_motion_bounds(self, q_lo: np.ndarray | None, q_hi: np.ndarray | None) -> None:
        """Optional (:data:`MOTION_BOUNDS`): hard bounds [rad] on the posture for the next updates,
        inside the joint limits; ``(None, None)`` restores the joint limits."""
        raise NotImplementedError(f"{self.name} has no motion bounds")

    def set_posture_pull(self, weight: float, q_ref: np.ndarray | None = None) -> None:
        """Optional (:data:`POSTURE_PULL`): a pull of weight ``weight`` >= 0 of every joint towards
        ``q_ref`` [rad] in every update (0 removes it)."""
        raise NotImplementedError(f"{self.name} has no posture pull")

    def warm_start(self, q: np.ndarray) -> None:
        """Optional (:data:`WARM_START`): continue from posture ``q`` [rad], same stance foot pose."""
        raise NotImplementedError(f"{self.name} has no warm start")

    def error_record(self, targets: Targets) -> dict[str, float] | None:
        """Optional (:data:`ERROR_RECORD`): the per-task error norms [m or rad] of the last check
        if it was for ``targets`` at the current posture, else None (the default: always None,
        the caller measures)."""
        return None

    def T_world_stance_now(self) -> np.ndarray:
        """The stance foot's world pose (4×4) at the current posture; default from :meth:`pose`."""
        return self.pose().T_world_stance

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


@dataclass(frozen=True)
class WorldFrames:
    """How a floating-base peer reads its own world-frame kinematics (for its errors).

    Attributes:
        T_world_frame: callable frame handle → 4×4 world pose.
        base_frame: handle of the base frame.
        feet: ``{"left": handle, "right": handle}`` of the sole frames.
        p_world_com: callable → CoM position [m].
        point_frames: task key (``left_hand``, ``right_hand``, ``head``) → frame handle.
    """

    T_world_frame: Callable[[Any], np.ndarray]
    base_frame: Any
    feet: dict
    p_world_com: Callable[[], np.ndarray]
    point_frames: dict


def _world_error_blocks(tasks, targets: Targets, frames: WorldFrames, swing: str):
    """``(block name, target − current)`` of every task with a target, from world-frame kinematics.

    Blocks as :func:`block_names` (the swing foot as ``swing_foot`` position and ``swing_foot_rot``);
    orientations as ``log3(R* Rᵀ)`` [rad], positions [m].
    """
    import pinocchio as pin

    pose = frames.T_world_frame
    if "base_orientation" in tasks and targets.R_world_base is not None:
        yield "base_orientation", pin.log3(targets.R_world_base @ pose(frames.base_frame)[:3, :3].T)
    if "swing_foot" in tasks and targets.T_world_swing is not None:
        T = pose(frames.feet[swing])
        Ts = targets.T_world_swing
        yield "swing_foot", Ts[:3, 3] - T[:3, 3]
        yield "swing_foot_rot", pin.log3(Ts[:3, :3] @ T[:3, :3].T)
    if "com" in tasks and targets.p_world_com is not None:
        yield "com", targets.p_world_com - frames.p_world_com()
    for key, frame in frames.point_frames.items():
        target = targets.points.get(key)
        if key in tasks and target is not None:
            yield key, target - pose(frame)[:3, 3]


def world_errors(
    tasks, targets: Targets, frames: WorldFrames, swing: str, q: np.ndarray
) -> dict[str, np.ndarray]:
    """Task errors ``target − current`` from a solver's own world-frame forward kinematics.

    Shared by the floating-base peers (placo, pink), whose kinematics differ but whose errors
    must be measured exactly as qpgait's: orientations as ``log3(R* Rᵀ)`` [rad], positions [m].

    Args:
        tasks: the stack's task names (a mapping or set).
        targets: the targets.
        frames: the peer's kinematics accessors.
        swing: the swinging foot, "left" or "right".
        q: current joint positions [rad] (posture task).
    """
    out = dict(_world_error_blocks(tasks, targets, frames, swing))
    if "swing_foot" in out:  # the 6-row swing foot task: position then orientation
        out["swing_foot"] = np.concatenate([out["swing_foot"], out.pop("swing_foot_rot")])
    if "posture" in tasks and targets.q_posture is not None:
        out["posture"] = targets.q_posture - q
    return out


def block_names(point_keys) -> tuple[str, ...]:
    """Names of the blocks of a vectorised check (:meth:`WalkingIK.error_norms`), in order."""
    return ("swing_foot", *point_keys, "com", "base_orientation", "swing_foot_rot")


def world_error_norms(tasks, targets: Targets, frames: WorldFrames, swing: str) -> np.ndarray:
    """The norms of :func:`world_errors`' errors as one array, in :func:`block_names` order.

    For the floating-base peers' ``error_norms``: the same errors (a task without a target or not
    in ``tasks`` has norm 0, masks are not applied), without building the dictionary, so that
    the knot loop's check costs the peers what it costs qpgait. Positions [m], angles [rad].
    """
    index = {name: i for i, name in enumerate(block_names(frames.point_frames))}
    sq = np.zeros(len(index))
    for name, e in _world_error_blocks(tasks, targets, frames, swing):
        sq[index[name]] = e @ e
    return np.sqrt(sq)
