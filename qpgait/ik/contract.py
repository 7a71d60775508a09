"""User tasks and constraints: the contract, a stance-rooted configuration, and built-ins.

A **task** is a weighted least-squares term ``w ‖J Δq − e‖²`` of the update: it says its error
``e`` (target minus current, [m] or [rad]) and its Jacobian ``J`` (rows × nv) at a
:class:`Configuration` — the robot rooted at its stance foot, so ``J`` already holds the effect of
the stance leg's joints on the point (the F-Jacobian). A **constraint** says ``G Δq ≤ h`` at a
configuration (linearised there; re-linearised every update). Write a new one by subclassing::

    class HandHeight(Task):
        def __init__(self, z, weight=1.0):
            super().__init__("hand_height", weight)
            self.z = z

        def compute_error(self, cfg):
            return np.array([self.z - cfg.frame_pose("l_hand")[2, 3]])

        def compute_jacobian(self, cfg):
            return cfg.frame_jacobian("l_hand")[2:3]

and give it to the solver: ``make_solver("qp", robot, stack, tasks=[HandHeight(0.3)],
constraints=[FrameBoxConstraint("r_hand", lo, hi)])``. The built-in stack keeps its fused fast
path; an update with user tasks or constraints is one QP through qpsolvers (:meth:`to_problem`),
with the joint limits as bounds.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence

import numpy as np

from qpgait.errors import ParameterError, check_finite
from qpgait.robot.frames import frame_id

__all__ = [
    "CoMSupportConstraint",
    "Configuration",
    "Constraint",
    "FrameBoxConstraint",
    "FramePositionTask",
    "MinDistanceConstraint",
    "Task",
]


class Configuration:
    """Read-only view of a stance-rooted posture for tasks and constraints (SI units).

    Attributes:
        robot: the robot; q: joint positions [rad], (nq,); stance: the stance side;
        T_world_stance, T_world_base: poses (4×4); jacobian: ``fjacobian`` or ``conventional``.
    """

    def __init__(self, robot, kin, jacobian: str = "fjacobian") -> None:
        self.robot, self._kin, self.jacobian = robot, kin, jacobian
        self.q = kin.q.copy()
        self.stance = kin.stance
        self.T_world_base = kin.T_world_base.copy()
        self.T_world_stance = (
            self.T_world_base @ kin.data.oMf[robot.frame_ids[f"{kin.stance}_foot"]].homogeneous
        )

    def _frame_id(self, frame: str | int) -> int:
        if isinstance(frame, (int, np.integer)):
            return int(frame)
        model = self.robot.model
        if frame in self.robot.frame_ids:  # a key of the robot's layout: left_hand, head, ...
            return self.robot.frame_ids[frame]
        if not model.existFrame(frame):
            raise ParameterError(f"got {frame!r}; not a frame of {self.robot.name}", field="frame")
        return frame_id(model, frame)

    def frame_pose(self, frame: str | int) -> np.ndarray:
        """World pose (4×4) of a frame (a model frame name, a layout key such as ``left_hand``, or an id)."""
        return self._kin.frame_pose(self._frame_id(frame))

    def frame_jacobian(self, frame: str | int) -> np.ndarray:
        """Stance-rooted world Jacobian (6, nv) of a frame: origin velocity [m/s], then angular [rad/s]."""
        return self._kin.frame_jacobian(self._frame_id(frame), self.jacobian)

    def com(self) -> np.ndarray:
        """World CoM [m], (3,)."""
        return self._kin.world_state().p_world_com

    def com_jacobian(self) -> np.ndarray:
        """Stance-rooted CoM Jacobian (3, nv)."""
        return self._kin.row_blocks(self.jacobian)["com"]


class Task(ABC):
    """A weighted least-squares term of the update (see the module docstring).

    Args:
        name: unique name (the error's key in ``measure()`` and ``knots.csv``).
        weight: cost weight w > 0 (relative to the stack's: CoM and base 1e3, swing foot 1e2).
        converge: whether the knot loop requires this task's error under the tolerance.
        angular: its error is an angle [rad] (checked against the angular tolerance).
    """

    def __init__(self, name: str, weight: float = 1.0, *, converge: bool = False, angular: bool = False):
        if not isinstance(name, str) or not name:
            raise ParameterError(f"got {name!r}; must be a non-empty string", field="name")
        check_finite("weight", weight)
        if not 0 < weight <= 1e12:
            raise ParameterError(f"got {weight!r}; must be in (0, 1e12]", field="weight")
        self.name, self.weight, self.converge, self.angular = (
            name,
            float(weight),
            bool(converge),
            bool(angular),
        )

    @abstractmethod
    def compute_error(self, cfg: Configuration) -> np.ndarray:
        """Target minus current, (m,) [m or rad]."""

    @abstractmethod
    def compute_jacobian(self, cfg: Configuration) -> np.ndarray:
        """(m, nv): how the error's quantity moves with Δq (the error falls by ``J Δq``)."""


class Constraint(ABC):
    """A linear inequality ``G Δq ≤ h`` of the update, at the current configuration."""

    def __init__(self, name: str) -> None:
        if not isinstance(name, str) or not name:
            raise ParameterError(f"got {name!r}; must be a non-empty string", field="name")
        self.name = name

    @abstractmethod
    def compute(self, cfg: Configuration) -> tuple[np.ndarray, np.ndarray]:
        """``(G, h)``: (k, nv) and (k,)."""


def checked_rows(
    owner: str, names: tuple[str, str], nv: int, matrix, vector
) -> tuple[np.ndarray, np.ndarray]:
    """A task's ``(J, e)`` or a constraint's ``(G, h)`` as float arrays (m, nv) and (m,), checked.

    Args:
        owner: who returned them, for the message (``constraint 'hand_box'``).
        names: the two arrays' names (``("G", "h")``).
        nv: the robot's velocity dimension.

    Raises:
        ParameterError: not numbers, shapes that disagree (or not ``nv`` columns), NaN or infinity.
    """
    try:
        M = np.atleast_2d(np.asarray(matrix, dtype=float))
        v = np.atleast_1d(np.asarray(vector, dtype=float))
    except (TypeError, ValueError):
        raise ParameterError(f"{names[0]} and {names[1]} must be arrays of numbers", field=owner) from None
    if M.ndim != 2 or v.ndim != 1 or M.shape != (v.size, nv):
        raise ParameterError(
            f"{names[0]} has shape {M.shape} and {names[1]} {v.shape}; must be (m, nv={nv}) and (m,)",
            field=owner,
        )
    for name, a in zip(names, (M, v)):
        if not np.isfinite(a).all():
            raise ParameterError(f"{name} has NaN or infinite entries; must be finite", field=owner)
    return M, v


# ------------------------------------------------------------------------------ built-ins
class FramePositionTask(Task):
    """Keep a frame's origin at a world position ``target`` [m] (rows ``axes`` of x, y, z)."""

    def __init__(self, name: str, frame: str, target: Sequence[float], weight: float = 1.0, *,
                 axes: Sequence[int] = (0, 1, 2), converge: bool = False) -> None:  # fmt: skip
        super().__init__(name, weight, converge=converge)
        self.frame = frame
        self.target = np.array(target, dtype=float).reshape(3)
        check_finite("target", self.target)
        self.axes = np.asarray(axes, dtype=int)

    def compute_error(self, cfg: Configuration) -> np.ndarray:
        return (self.target - cfg.frame_pose(self.frame)[:3, 3])[self.axes]

    def compute_jacobian(self, cfg: Configuration) -> np.ndarray:
        return cfg.frame_jacobian(self.frame)[self.axes]


class FrameBoxConstraint(Constraint):
    """Keep a frame's origin inside the world box ``lo ≤ p ≤ hi`` [m] (both (3,))."""

    def __init__(self, frame: str, lo: Sequence[float], hi: Sequence[float], name: str = "") -> None:
        super().__init__(name or f"{frame}_box")
        self.frame = frame
        self.lo, self.hi = np.array(lo, dtype=float).reshape(3), np.array(hi, dtype=float).reshape(3)
        check_finite("lo", self.lo)
        check_finite("hi", self.hi)
        if np.any(self.lo >= self.hi):
            raise ParameterError(f"got lo {self.lo} and hi {self.hi}; must have lo < hi", field="lo")

    def compute(self, cfg: Configuration) -> tuple[np.ndarray, np.ndarray]:
        p = cfg.frame_pose(self.frame)[:3, 3]
        J = cfg.frame_jacobian(self.frame)[:3]
        return np.vstack([J, -J]), np.concatenate([self.hi - p, p - self.lo])


class CoMSupportConstraint(Constraint):
    """Keep the CoM's ground projection inside the stance sole, shrunk by ``margin`` [m]
    (a static balance constraint, linearised: ``n_iᵀ (c + J_c Δq) ≤ d_i`` per edge)."""

    def __init__(self, margin: float = 0.01, name: str = "com_support") -> None:
        super().__init__(name)
        check_finite("margin", margin)
        self.margin = float(margin)

    def compute(self, cfg: Configuration) -> tuple[np.ndarray, np.ndarray]:
        sole = cfg.robot.soles[cfg.stance]
        a, b = 0.5 * sole.length - self.margin, 0.5 * sole.width - self.margin
        if a <= 0 or b <= 0:
            raise ParameterError(f"got {self.margin!r} m; larger than half the sole", field="margin")
        T = cfg.T_world_stance
        R, o = T[:2, :2], T[:2, 3]
        normals = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]]) @ R.T  # world
        d = np.array([a, a, b, b]) + normals @ o
        c, Jc = cfg.com()[:2], cfg.com_jacobian()[:2]
        return normals @ Jc, d - normals @ c


class MinDistanceConstraint(Constraint):
    """Keep two frames' origins at least ``distance`` [m] apart (linearised along their line)."""

    def __init__(self, frame_a: str, frame_b: str, distance: float, name: str = "") -> None:
        super().__init__(name or f"{frame_a}_{frame_b}_distance")
        check_finite("distance", distance)
        if distance <= 0:
            raise ParameterError(f"got {distance!r} m; must be > 0 (a distance)", field="distance")
        self.frame_a, self.frame_b, self.distance = frame_a, frame_b, float(distance)

    def compute(self, cfg: Configuration) -> tuple[np.ndarray, np.ndarray]:
        d = cfg.frame_pose(self.frame_a)[:3, 3] - cfg.frame_pose(self.frame_b)[:3, 3]
        r = float(np.linalg.norm(d))
        n = d / r if r > 1e-9 else np.array([1.0, 0.0, 0.0])
        J = cfg.frame_jacobian(self.frame_a)[:3] - cfg.frame_jacobian(self.frame_b)[:3]
        return -(n @ J)[None, :], np.array([r - self.distance])
