"""Tasks and constraints: the contract, a stance-rooted configuration, and built-ins.

A **task** is a term of the update: it says its error ``e`` (target minus current, [m] or [rad])
and its Jacobian ``J`` (rows × nv) at a :class:`Configuration` — the robot rooted at its stance
foot, so ``J`` already holds the effect of the stance leg's joints on the point (the F-Jacobian)
— and carries the rows it keeps (``mask``), a weight or per-row ``cost``, and a ``priority``:
``soft`` (``w ‖J Δq − e‖²``), ``hard`` (``J Δq = e``) or, for a :class:`PostureTask`,
``regularisation`` (in the null space of the others: :mod:`qpgait.ik.priorities`). A
**constraint** says ``G Δq ≤ h`` at a configuration (linearised there; re-linearised every
update; :class:`VelocityLimit` also takes the period ``dt``). Write a new one by subclassing::

    class HandHeight(Task):
        def __init__(self, z, weight=1.0):
            super().__init__("hand_height", weight)
            self.z = z

        def compute_error(self, cfg):
            return np.array([self.z - cfg.frame_pose("l_hand")[2, 3]])

        def compute_jacobian(self, cfg):
            return cfg.frame_jacobian("l_hand")[2:3]

and give it to the solver: ``make_solver("qp", robot, stack, tasks=[HandHeight(0.3)],
constraints=[FrameBoxConstraint("r_hand", lo, hi)])``, or to :func:`qpgait.ik.solve_ik`. The
built-in stack keeps its fused fast path; an update with user tasks or constraints is one QP
through the solver's own backend, with the joint limits as bounds.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from qpgait.errors import ParameterError, SolverError, check_finite
from qpgait.kinematics import StanceKinematics
from qpgait.robot.frames import frame_id

__all__ = [
    "PRIORITIES",
    "CoMSupportConstraint",
    "Configuration",
    "ConfigurationLimit",
    "Constraint",
    "FrameBoxConstraint",
    "FramePositionTask",
    "FrameTask",
    "MinDistanceConstraint",
    "PostureTask",
    "Task",
    "VelocityLimit",
    "constraint_rows",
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

    @classmethod
    def at(
        cls,
        robot,
        q: np.ndarray,
        stance: str = "left",
        T_world_stance: np.ndarray | None = None,
        jacobian: str = "fjacobian",
    ) -> Configuration:
        """The configuration of ``robot`` at posture ``q`` [rad], rooted at the ``stance`` foot
        (at ``T_world_stance``, default the world origin): what :func:`qpgait.ik.solve_ik` takes."""
        kin = StanceKinematics(robot)
        T = np.eye(4) if T_world_stance is None else np.asarray(T_world_stance, dtype=float)
        kin.update(np.asarray(q, dtype=float), stance, T)
        return cls(robot, kin, jacobian)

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

    def world_state(self):
        """World poses of base, swing foot, hands, head and CoM
        (:class:`~qpgait.kinematics.WorldState`)."""
        return self._kin.world_state()

    def row_block(self, name: str) -> np.ndarray:
        """The stance-rooted Jacobian rows of one of the chapter's blocks (``com``, ``swing_foot``,
        ``base_orientation``, ``left_hand``, ...), as the stacked Jacobian has them."""
        return self._kin.row_blocks(self.jacobian)[name]

    def com(self) -> np.ndarray:
        """World CoM [m], (3,)."""
        return self._kin.world_state().p_world_com

    def com_jacobian(self) -> np.ndarray:
        """Stance-rooted CoM Jacobian (3, nv)."""
        return self._kin.row_blocks(self.jacobian)["com"]


class Task(ABC):
    """A term of the update (see the module docstring): an error, its stance-rooted Jacobian, the
    rows kept (``mask``), a weight and a priority.

    Args:
        name: unique name (the error's key in ``measure()`` and ``knots.csv``).
        weight: cost weight w > 0 of a soft task (relative to the stack's: CoM and base 1e3, swing
            foot 1e2); a hard task ignores it.
        converge: whether the knot loop requires this task's error under the tolerance.
        angular: its error is an angle [rad] (checked against the angular tolerance).
        mask: the rows of :meth:`compute_error` / :meth:`compute_jacobian` kept (None: all).
        priority: ``soft`` (the task level: ``w ‖J Δq − e‖²``), ``hard`` (an equality
            ``J Δq = e`` of the hard level) or ``regularisation`` (below the tasks, in their null
            space: posture tasks only, :class:`PostureTask`); :mod:`qpgait.ik.priorities`.
        cost: per-row weights of a soft task, one per row of :meth:`compute_error` (before the
            mask), each > 0; None: ``weight`` on every row.
    """

    def __init__(
        self,
        name: str,
        weight: float = 1.0,
        *,
        converge: bool = False,
        angular: bool = False,
        mask: Sequence[int] | None = None,
        priority: str = "soft",
        cost: Sequence[float] | None = None,
    ):
        if not isinstance(name, str) or not name:
            raise ParameterError(f"got {name!r}; must be a non-empty string", field="name")
        check_finite("weight", weight)
        if not 0 < weight <= 1e12:
            raise ParameterError(f"got {weight!r}; must be in (0, 1e12]", field="weight")
        if priority not in PRIORITIES:
            raise ParameterError(f"got {priority!r}; allowed: {', '.join(PRIORITIES)}", field="priority")
        if priority == "regularisation" and not isinstance(self, PostureTask):
            raise ParameterError(
                f"got {priority!r} for task {name!r}; the regularisation level holds posture tasks "
                "(PostureTask): other tasks are hard or soft", field="priority",
            )  # fmt: skip
        if cost is not None:
            cost = np.asarray(cost, dtype=float).reshape(-1)
            if not (np.isfinite(cost).all() and (cost > 0).all()):
                raise ParameterError("must be finite weights > 0, one per row", field="cost")
        rows = None
        if mask is not None:
            rows = np.asarray(mask, dtype=int).reshape(-1)
            if rows.size == 0 or (rows < 0).any() or np.unique(rows).size != rows.size:
                raise ParameterError(f"got {list(mask)!r}; must list distinct row indices >= 0", field="mask")
        self.name, self.weight, self.converge, self.angular = (
            name,
            float(weight),
            bool(converge),
            bool(angular),
        )
        self.mask, self.priority, self.cost = rows, priority, cost

    @abstractmethod
    def compute_error(self, cfg: Configuration) -> np.ndarray:
        """Target minus current, (m,) [m or rad] (all rows: the solver applies the mask)."""

    @abstractmethod
    def compute_jacobian(self, cfg: Configuration) -> np.ndarray:
        """(m, nv): how the error's quantity moves with Δq (the error falls by ``J Δq``)."""

    def rows(self, cfg: Configuration, nv: int) -> tuple[np.ndarray, np.ndarray]:
        """``(J, e)`` of the kept rows, checked: (k, nv) and (k,), finite; else a
        :class:`~qpgait.errors.ParameterError` naming the task."""
        J, e = checked_rows(f"task {self.name!r}", ("Jacobian", "error"), nv,
                            self.compute_jacobian(cfg), self.compute_error(cfg))
        mask = getattr(self, "mask", None)  # (duck-typed tasks: Task.rows(task, ...))
        if mask is not None:
            if mask.max() >= e.size:
                raise ParameterError(f"mask {mask.tolist()} for {e.size} rows", field=f"task {self.name!r}")
            J, e = J[mask], e[mask]
        return J, e

    def row_weights(self, k: int) -> np.ndarray:
        """The weights of the ``k`` kept rows (``cost`` masked, or ``weight`` on each)."""
        cost = getattr(self, "cost", None)
        if cost is None:
            return np.full(k, self.weight)
        mask = getattr(self, "mask", None)
        w = cost if mask is None else cost[mask]
        if w.size != k:
            raise SolverError(f"task {self.name!r}: {cost.size} costs for its rows; must be one per row")
        return w

    def error(self, cfg: Configuration) -> np.ndarray:
        """The kept rows of the error (what ``measure()`` reports and the knot loop checks)."""
        e = np.atleast_1d(np.asarray(self.compute_error(cfg), dtype=float))
        mask = getattr(self, "mask", None)
        return e if mask is None else e[mask]


class Constraint(ABC):
    """A linear inequality ``G Δq ≤ h`` of the update, at the current configuration (the hard
    level). ``compute`` may take the update's period ``dt`` [s] (velocity limits need it)."""

    def __init__(self, name: str) -> None:
        if not isinstance(name, str) or not name:
            raise ParameterError(f"got {name!r}; must be a non-empty string", field="name")
        self.name = name

    @abstractmethod
    def compute(self, cfg: Configuration) -> tuple[np.ndarray, np.ndarray]:
        """``(G, h)``: (k, nv) and (k,)."""


#: a task's priority levels, highest first (:mod:`qpgait.ik.priorities`)
PRIORITIES = ("hard", "soft", "regularisation")


def checked_rows(
    owner: str, names: tuple[str, str], nv: int, matrix, vector, *, upper_inf: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """A task's ``(J, e)`` or a constraint's ``(G, h)`` as float arrays (m, nv) and (m,), checked.

    Args:
        owner: who returned them, for the message (``constraint 'hand_box'``).
        names: the two arrays' names (``("G", "h")``).
        nv: the robot's velocity dimension.
        upper_inf: the vector may hold +inf (a constraint's ``h``: no bound on that row).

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
        finite = np.isfinite(a) | (upper_inf and a is v and np.isposinf(a))
        if not finite.all():
            raise ParameterError(f"{name} has NaN or infinite entries; must be finite", field=owner)
    return M, v



def constraint_rows(
    con, cfg: Configuration, nv: int, dt: float | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """``(G, h)`` of a constraint, checked ((k, nv), (k,), finite); ``dt`` [s] passed to those
    whose ``compute`` takes it (velocity limits)."""
    G, h = con.compute(cfg, dt) if getattr(con, "takes_dt", False) else con.compute(cfg)
    G, h = checked_rows(f"constraint {con.name!r}", ("G", "h"), nv, G, h, upper_inf=True)
    return G, h


# ------------------------------------------------------------------------------ built-ins
class PostureTask(Task):
    """Every joint towards ``q_ref`` [rad]: error ``q_ref − q``, Jacobian the identity. At the
    ``regularisation`` level (the default) it acts in the null space of the tasks above it, and
    cannot bias them; ``soft`` makes it a term of the task level, ``hard`` pins the joints."""

    def __init__(self, q_ref: Sequence[float], weight: float = 1e-4, *, name: str = "posture_pull",
                 priority: str = "regularisation", mask: Sequence[int] | None = None) -> None:  # fmt: skip
        if priority == "regularisation" and mask is not None:
            raise ParameterError(
                "a regularisation-level posture task pulls every joint; mask it at the soft level",
                field="mask",
            )
        super().__init__(name, weight, priority=priority, mask=mask)
        self.q_ref = np.asarray(q_ref, dtype=float).reshape(-1)
        check_finite("q_ref", self.q_ref)

    def compute_error(self, cfg: Configuration) -> np.ndarray:
        return self.q_ref - cfg.q

    def compute_jacobian(self, cfg: Configuration) -> np.ndarray:
        return np.eye(cfg.q.size)


class ConfigurationLimit(Constraint):
    """The joint limits: ``q_min ≤ q + Δq ≤ q_max`` (the robot's), as ``G Δq ≤ h`` or, for
    solvers that take simple bounds, as :meth:`bounds`."""

    def __init__(self, name: str = "configuration_limit") -> None:
        super().__init__(name)

    def bounds(self, cfg: Configuration, dt: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``(lb, ub)`` on Δq [rad]."""
        return cfg.robot.q_min - cfg.q, cfg.robot.q_max - cfg.q

    def compute(self, cfg: Configuration) -> tuple[np.ndarray, np.ndarray]:
        lb, ub = self.bounds(cfg)
        eye = np.eye(cfg.q.size)
        return np.vstack([eye, -eye]), np.concatenate([ub, -lb])


class VelocityLimit(Constraint):
    """``|Δq| ≤ v_max dt`` per joint (``v_max`` [rad/s], default the robot's URDF velocity limits;
    ``dt`` [s] the update's period, given by the caller: :func:`qpgait.ik.solve_ik`)."""

    takes_dt = True

    def __init__(self, v_max: Sequence[float] | None = None, name: str = "velocity_limit") -> None:
        super().__init__(name)
        self.v_max = None if v_max is None else np.asarray(v_max, dtype=float).reshape(-1)
        if self.v_max is not None and not (self.v_max > 0).all():
            raise ParameterError("must be one limit > 0 [rad/s] per joint", field="v_max")

    def _limit(self, cfg: Configuration, dt: float | None) -> np.ndarray:
        if dt is None or not dt > 0:
            raise ParameterError(f"got dt {dt!r}; a velocity limit needs the period dt > 0 [s]", field="dt")
        v = self.v_max if self.v_max is not None else cfg.robot.model.velocityLimit
        return np.asarray(v, dtype=float) * dt

    def bounds(self, cfg: Configuration, dt: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``(lb, ub)`` on Δq [rad]."""
        d = self._limit(cfg, dt)
        return -d, d

    def compute(self, cfg: Configuration, dt: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        d = self._limit(cfg, dt)
        eye = np.eye(cfg.q.size)
        return np.vstack([eye, -eye]), np.concatenate([d, d])


#: rows of a frame task's 6-row Jacobian (origin velocity, then angular), by type
FRAME_ROWS = {"position": np.arange(3), "orientation": np.arange(3, 6), "pose": np.arange(6)}


def frame_error(kind: str, T_world_frame: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Error ``target − current`` of a frame task of type ``kind`` (``position``: (3,) target [m];
    ``orientation``: 3×3 target, ``log3(R* Rᵀ)`` [rad]; ``pose``: 4×4 target, both, 6 rows)."""
    if kind == "position":
        return target - T_world_frame[:3, 3]
    rot = pin.log3(target[:3, :3] @ T_world_frame[:3, :3].T)
    if kind == "orientation":
        return rot
    return np.concatenate([target[:3, 3] - T_world_frame[:3, 3], rot])


class FrameTask(Task):
    """A task on any model frame: its world ``position`` (3 rows, m), ``orientation`` (3, rad) or
    ``pose`` (6: position then orientation), stance-rooted. The stack's ``frames:`` tasks are
    these (:meth:`from_spec`), their targets given per update (``Targets.frames``); as a user task
    its ``target`` is set here ((3,), 3×3 or 4×4 by type)."""

    def __init__(
        self,
        name: str,
        frame: str,
        target: Sequence | np.ndarray | None = None,
        weight: float = 1.0,
        *,
        type: str = "position",  # noqa: A002 (the YAML field's name)
        mask: Sequence[int] | None = None,
        priority: str = "soft",
        converge: bool = False,
    ) -> None:
        if type not in FRAME_ROWS:
            raise ParameterError(f"got {type!r}; allowed: {', '.join(FRAME_ROWS)}", field="type")
        super().__init__(name, weight, converge=converge, angular=type == "orientation", mask=mask,
                         priority=priority)  # fmt: skip
        self.frame, self.type = frame, type
        self.target = None if target is None else np.asarray(target, dtype=float)
        if self.target is not None:
            shape = {"position": (3,), "orientation": (3, 3), "pose": (4, 4)}[type]
            if self.target.size == 3 and shape == (3,):
                self.target = self.target.reshape(3)
            if self.target.shape != shape:
                raise ParameterError(
                    f"got shape {self.target.shape}; a {type} target is {shape}", field="target"
                )
            check_finite("target", self.target)

    @classmethod
    def from_spec(cls, name: str, spec) -> FrameTask:
        """The task of a stack's ``frames:`` entry (a :class:`~qpgait.ik.stack.FrameTaskSpec`)."""
        return cls(
            name, spec.frame, None, spec.weight, type=spec.type, mask=spec.mask,
            priority=spec.priority, converge=spec.converge,
        )  # fmt: skip

    def error_at(self, T_world_frame: np.ndarray, target: np.ndarray) -> np.ndarray:
        """All rows of the error at a frame pose, towards ``target``."""
        return frame_error(self.type, T_world_frame, target)

    def compute_error(self, cfg: Configuration) -> np.ndarray:
        if self.target is None:
            raise ParameterError(f"frame task {self.name!r} has no target", field="target")
        return self.error_at(cfg.frame_pose(self.frame), self.target)

    def compute_jacobian(self, cfg: Configuration) -> np.ndarray:
        return cfg.frame_jacobian(self.frame)[FRAME_ROWS[self.type]]


class FramePositionTask(FrameTask):
    """Keep a frame's origin at a world position ``target`` [m] (rows ``axes`` of x, y, z): a
    :class:`FrameTask` of type ``position`` with ``mask=axes``."""

    def __init__(
        self,
        name: str,
        frame: str,
        target: Sequence[float],
        weight: float = 1.0,
        *,
        axes: Sequence[int] = (0, 1, 2),
        converge: bool = False,
        priority: str = "soft",
    ) -> None:
        axes = tuple(int(a) for a in axes)
        mask = None if axes == (0, 1, 2) else axes
        super().__init__(name, frame, target, weight, type="position", mask=mask, priority=priority,
                         converge=converge)  # fmt: skip
        self.axes = np.asarray(axes, dtype=int)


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
