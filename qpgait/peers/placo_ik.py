r"""The placo peer: the same walking targets solved by placo's floating-base kinematics solver.

qpgait roots the robot at its stance foot; placo (Rhoban) keeps a free-flyer base and holds the
stance foot with a task. :class:`PlacoIK` drives a ``placo.KinematicsSolver`` through qpgait's
:class:`~qpgait.ik.base.WalkingIK` interface, so that both solve the same targets knot by knot.

How the stack maps onto placo (one placo task per stack task, same name):

=====================  =====================================================================
qpgait                 placo
=====================  =====================================================================
stance foot            position + orientation task on the stance foot frame (a frame task),
                       ``stance_priority`` "hard" (6 equalities) or "soft" with ``stance_weight``
``base_orientation``   orientation task on the base frame
``swing_foot``         position + orientation task on the swing foot frame (one weight)
``com``                CoM task
hands, ``head``        position tasks on their frames
``posture``            joints task (targets ``q_posture``)
``regularization`` μ   ``solver.problem.regularization`` (placo's built-in Tikhonov term)
joint limits           ``enable_joint_limits(True)`` with ``robot.q_min/q_max`` written into
                       placo's model (``RobotWrapper.set_joint_limits``)
locked joints          turned into fixed joints of the URDF at their home value (as
                       ``pinocchio.buildReducedModel`` does for qpgait's model)
masks                  ``task.mask.set_axises(..., "world")`` (world axes, as qpgait's rows)
=====================  =====================================================================

Weights: placo's QP adds ``w AᵀA`` and ``w Aᵀb`` per soft task and ``regularization · I``, i.e. it
minimises ``½(Σ w‖A Δq − b‖² + μ‖Δq‖²)`` — qpgait's objective up to the factor ½, so the same
numbers give the same minimiser. Errors are placo's own (``log3(R* Rᵀ)`` world-frame orientation
errors, ``p* − p`` positions), the ones qpgait uses.
"""

from __future__ import annotations

import logging
import time
from typing import Any

import numpy as np
import pinocchio as pin

from qpgait.errors import (
    ParameterError,
    RobotSpecError,
    SolverError,
    UnknownNameError,
    check_finite,
)
from qpgait.ik.base import (
    Pose,
    UpdateInfo,
    WalkingIK,
    WorldFrames,
    block_names,
    world_error_norms,
    world_errors,
)
from qpgait.ik.stack import TaskSpec, TaskStack
from qpgait.ik.targets import Targets
from qpgait.peers.common import POINT_KEYS, _check_stance, _check_stance_args, _other, kinematic_urdf
from qpgait.robot import Robot

log = logging.getLogger(__name__)

_SIDES = ("left", "right")
_AXES = "xyz"


def placo_available() -> bool:
    """Whether ``placo`` can be imported here."""
    try:
        import placo  # noqa: F401
    except ImportError:
        return False
    return True


def _import_placo() -> Any:
    try:
        import placo
    except ImportError as exc:
        raise UnknownNameError(
            f"IK solver 'placo' is not available: the package placo cannot be imported ({exc}); "
            "install the peers with pip install 'qpgait[peers]' (placo pins pin==3.8.0)"
        ) from None
    return placo


# ---------------------------------------------------------------------- URDF for the peers
def _split_mask(spec: TaskSpec | None, rows: int) -> tuple[str, str]:
    """Axes kept ("xyz" letters) of the linear and angular parts of a task with ``rows`` rows."""
    if spec is None or spec.mask is None:
        return ("xyz", "xyz") if rows == 6 else ("xyz", "")
    lin = "".join(_AXES[r] for r in sorted(spec.mask) if r < 3)
    ang = "".join(_AXES[r - 3] for r in sorted(spec.mask) if r >= 3)
    return lin, ang


# ---------------------------------------------------------------------- the peer
class PlacoIK(WalkingIK):
    """qpgait's walking IK interface on top of ``placo.KinematicsSolver`` (floating base).

    Args:
        robot: the robot (its URDF is loaded again by placo, with a free-flyer base).
        stack: the task stack to mirror (weights, priorities, masks, regularisation μ).
        stance_priority: "hard" (the stance foot pose is an equality, placo's usual choice) or
            "soft" (a weighted task).
        stance_weight: weight of the soft stance foot task [1/m², 1/rad²] (> 0).
        dt: placo's ``solver.dt`` [s] (only stored; no velocity limit is enabled). None keeps
            placo's default.

    Example::

        ik = PlacoIK(robot, load_task_stack("fjacobian"))
        ik.start(robot.q_home, "left", np.eye(4))
        info = ik.update(targets)
    """

    name = "placo"
    jacobian = "floating"

    def __init__(
        self,
        robot: Robot,
        stack: TaskStack,
        *,
        stance_priority: str = "hard",
        stance_weight: float = 1e3,
        dt: float | None = None,
    ):
        placo = _import_placo()
        _check_stance_args(stance_priority, stance_weight)
        if dt is not None:
            check_finite("dt", dt)
            if dt <= 0:
                raise ParameterError(f"got {dt!r}; must be > 0", field="dt")
        self.robot = robot
        self.stack = stack
        self.stance_priority = stance_priority
        self.stance_weight = float(stance_weight)
        self._placo = placo
        self.wrapper = placo.RobotWrapper(
            str(robot.urdf_path), placo.Flags.ignore_collisions, kinematic_urdf(robot)
        )
        self.solver = placo.KinematicsSolver(self.wrapper)
        self.solver.enable_joint_limits(True)
        self.solver.problem.regularization = float(stack.regularization)
        if dt is not None:
            self.solver.dt = float(dt)

        w = self.wrapper
        names = list(w.joint_names())
        missing = [j for j in robot.joint_names if j not in names]
        extra = [j for j in names if j not in robot.joint_names]
        if missing or extra:
            raise RobotSpecError(
                f"placo's model of {robot.name} does not have qpgait's joints "
                f"(missing {missing}, extra {extra})",
                source=str(robot.urdf_path),
            )
        self._iq = np.array([w.get_joint_offset(j) for j in robot.joint_names], dtype=int)
        contiguous = np.array_equal(self._iq, np.arange(7, 7 + robot.nq))
        self._q_index: slice | np.ndarray = slice(7, 7 + robot.nq) if contiguous else self._iq
        for j, lo, hi in zip(robot.joint_names, robot.q_min, robot.q_max):
            w.set_joint_limits(j, float(lo), float(hi))

        self._foot = {s: robot.frames[f"{s}_foot"] for s in _SIDES}
        self._base_frame = robot.frames["base"]
        self._point_frames = {k: robot.frames[k] for k in POINT_KEYS if robot.frames.get(k)}
        self.skipped = [k for k in stack.tasks if k in POINT_KEYS and k not in self._point_frames]
        if self.skipped:
            log.info("placo peer: robot %s has no frame for tasks %s; skipped", robot.name, self.skipped)

        # tasks of the stack, created once (feet are created at each support switch)
        self._tasks: dict[str, Any] = {}
        specs = stack.tasks
        if "base_orientation" in specs:
            t = self.solver.add_orientation_task(self._base_frame, np.eye(3))
            self._configure(t, "base_orientation", specs["base_orientation"])
            self._tasks["base_orientation"] = t
        if "com" in specs:
            t = self.solver.add_com_task(np.zeros(3))
            self._configure(t, "com", specs["com"])
            self._tasks["com"] = t
        for key, frame in self._point_frames.items():
            if key in specs:
                t = self.solver.add_position_task(frame, np.zeros(3))
                self._configure(t, key, specs[key])
                self._tasks[key] = t
        self._posture_joints: tuple[str, ...] = ()
        if "posture" in specs:
            spec = specs["posture"]
            rows = range(robot.nq) if spec.mask is None else sorted(spec.mask)
            self._posture_joints = tuple(robot.joint_names[i] for i in rows)
            self._posture_rows = np.array(list(rows), dtype=int)
            t = self.solver.add_joints_task()
            t.configure("posture", spec.priority, spec.weight)
            self._tasks["posture"] = t
        self._swing_spec = specs.get("swing_foot")
        # the vectorised check (error_norms): StanceIK's block names, masks through measure()
        self._block_names = block_names(self._point_frames)
        self._frames = WorldFrames(
            w.get_T_world_frame, self._base_frame, self._foot, w.com_world, self._point_frames
        )
        self._masked = any(spec.mask is not None for spec in specs.values())
        self._foot_tasks: list[Any] = []
        self._stance_pos = self._stance_ori = self._swing_pos = self._swing_ori = None
        self.stance = "left"
        self.T_stance_ref = np.eye(4)
        self._started = False
        self._dirty = True
        self._targets_set: Targets | None = None  # targets object placo's tasks hold (all given)

    # ------------------------------------------------------------------ setup helpers
    @staticmethod
    def _configure(task: Any, name: str, spec: TaskSpec) -> None:
        task.configure(name, spec.priority, spec.weight)
        if spec.mask is not None:
            task.mask.set_axises("".join(_AXES[r] for r in sorted(spec.mask)), "world")

    def _kinematics(self) -> None:
        if self._dirty:
            self.wrapper.update_kinematics()
            self._dirty = False

    def _make_foot_tasks(self) -> None:
        """(Re)create the stance and swing foot tasks for ``self.stance``."""
        solver = self.solver
        self._targets_set = None  # new foot tasks: the next update sets every target again
        for t in self._foot_tasks:
            solver.remove_task(t)
        self._foot_tasks = []
        stance_frame = self._foot[self.stance]
        swing_frame = self._foot[_other(self.stance)]
        T = self.T_stance_ref
        pos = solver.add_position_task(stance_frame, T[:3, 3])
        ori = solver.add_orientation_task(stance_frame, T[:3, :3])
        pos.configure("stance_foot_position", self.stance_priority, self.stance_weight)
        ori.configure("stance_foot_orientation", self.stance_priority, self.stance_weight)
        self._stance_pos, self._stance_ori = pos, ori
        self._foot_tasks += [pos, ori]
        self._swing_pos = self._swing_ori = None
        spec = self._swing_spec
        if spec is not None:
            lin, ang = _split_mask(spec, 6)
            T_sw = self.wrapper.get_T_world_frame(swing_frame)
            if lin:
                self._swing_pos = solver.add_position_task(swing_frame, T_sw[:3, 3])
                self._swing_pos.configure("swing_foot_position", spec.priority, spec.weight)
                if lin != "xyz":
                    self._swing_pos.mask.set_axises(lin, "world")
                self._foot_tasks.append(self._swing_pos)
            if ang:
                self._swing_ori = solver.add_orientation_task(swing_frame, T_sw[:3, :3])
                self._swing_ori.configure("swing_foot_orientation", spec.priority, spec.weight)
                if ang != "xyz":
                    self._swing_ori.mask.set_axises(ang, "world")
                self._foot_tasks.append(self._swing_ori)

    def _require(self) -> None:
        if not self._started:
            raise RuntimeError("call start(q0, stance, T_world_stance) first")

    # ------------------------------------------------------------------ WalkingIK
    def start(self, q0: np.ndarray, stance: str, T_world_stance: np.ndarray) -> None:
        """Place the robot at ``q0`` [rad] with the ``stance`` foot frame at ``T_world_stance``.

        The floating base is set to :math:`T_{WB} = T_{WS}\\, T_{BS}(q_0)^{-1}` (``T_BS`` from
        qpgait's fixed-base model), and the stance task's target is ``T_world_stance``.
        """
        _check_stance(stance)
        q0 = np.asarray(q0, dtype=float)
        if q0.shape != (self.robot.nq,):
            raise ParameterError(f"got shape {q0.shape}; must be ({self.robot.nq},)", field="q0")
        check_finite("q0", q0)
        T_ws = np.asarray(T_world_stance, dtype=float)
        if T_ws.shape != (4, 4):
            raise ParameterError(f"got shape {T_ws.shape}; must be (4, 4)", field="T_world_stance")
        check_finite("T_world_stance", T_ws)
        model = self.robot.model
        data = model.createData()
        pin.framesForwardKinematics(model, data, q0)
        T_bs = data.oMf[self.robot.frame_ids[f"{stance}_foot"]]
        T_wb = T_ws @ T_bs.inverse().homogeneous
        w = self.wrapper
        w.state.q[self._q_index] = q0
        w.state.qd[:] = 0.0
        w.set_T_world_fbase(T_wb)
        w.update_kinematics()
        self._dirty = False
        self.stance = stance
        self.T_stance_ref = T_ws.copy()
        self._make_foot_tasks()
        self._started = True

    def set_stance(self, stance: str) -> None:
        """Make ``stance`` the stance foot at its actual world pose; the other foot swings."""
        _check_stance(stance)
        self._require()
        self._kinematics()
        self.stance = stance
        self.T_stance_ref = np.array(self.wrapper.get_T_world_frame(self._foot[stance]))
        self._make_foot_tasks()

    def measure(self, targets: Targets) -> dict[str, np.ndarray]:
        """Errors ``target − current`` (world frame) of the stack's tasks that have a target.

        ``base_orientation`` and the angular part of ``swing_foot`` are ``log3(R* Rᵀ)`` [rad];
        positions in m; ``posture`` in rad. Errors are full (masks are not applied).
        """
        self._require()
        self._kinematics()
        return world_errors(self.stack.tasks, targets, self._frames, _other(self.stance), self.q)

    def error_norms(self, targets: Targets) -> tuple[tuple[str, ...], np.ndarray] | None:
        """The knot loop's vectorised check from placo's kinematics, as ``StanceIK.error_norms``.

        The errors of :meth:`measure` as block norms (:func:`~qpgait.ik.base.world_error_norms`);
        None (use :meth:`measure`) when a task has a mask.
        """
        if self._masked:
            return None
        self._require()
        self._kinematics()
        norms = world_error_norms(self.stack.tasks, targets, self._frames, _other(self.stance))
        return self._block_names, norms

    def update(self, targets: Targets) -> UpdateInfo:
        """Set the targets, update placo's kinematics, solve and integrate (one placo tick).

        A task whose target is None keeps its current value (its target is the current pose).

        Raises:
            SolverError: placo failed (infeasible hard constraints, NaN, ...).
        """
        self._require()
        t0 = time.perf_counter()
        self._kinematics()  # placo solves from up-to-date kinematics (skipped if measure just did)
        if targets is not self._targets_set:  # the same targets object: placo's tasks still hold it
            self._set_targets(targets)
        t1 = time.perf_counter()
        try:
            self.solver.solve(True)
        except Exception as exc:  # placo raises RuntimeError (QPError) from C++
            self._dirty = True
            hard = [n for n, sp in self.stack.tasks.items() if sp.priority == "hard"]
            if self.stance_priority == "hard":
                hard.insert(0, "stance_foot")
            raise SolverError(
                f"placo failed: {exc}", problem=self.solver.problem, output=str(exc), tasks=hard
            ) from None
        t2 = time.perf_counter()
        self._dirty = True
        return UpdateInfo(build_time_s=t1 - t0, solve_time_s=t2 - t1)

    def _set_targets(self, targets: Targets) -> None:
        """Write ``targets`` into placo's tasks (a missing one: the task's current value)."""
        w = self.wrapper
        tasks = self._tasks
        t = tasks.get("base_orientation")
        if t is not None:
            R = targets.R_world_base
            t.R_world_frame = R if R is not None else w.get_T_world_frame(self._base_frame)[:3, :3]
        if self._swing_pos is not None or self._swing_ori is not None:
            T = targets.T_world_swing
            if T is None:
                T = w.get_T_world_frame(self._foot[_other(self.stance)])
            if self._swing_pos is not None:
                self._swing_pos.target_world = T[:3, 3]
            if self._swing_ori is not None:
                self._swing_ori.R_world_frame = T[:3, :3]
        t = tasks.get("com")
        if t is not None:
            p = targets.p_world_com
            t.target_world = p if p is not None else w.com_world()
        for key, frame in self._point_frames.items():
            t = tasks.get(key)
            if t is not None:
                p = targets.points.get(key)
                t.target_world = p if p is not None else w.get_T_world_frame(frame)[:3, 3]
        posture = tasks.get("posture")
        if posture is not None:
            qp = targets.q_posture if targets.q_posture is not None else self.q
            posture.set_joints({j: float(qp[i]) for j, i in zip(self._posture_joints, self._posture_rows)})
        # a missing target means "the current value", which moves with every update: set it again
        static = (
            targets.R_world_base is not None
            and targets.T_world_swing is not None
            and targets.p_world_com is not None
            and all(targets.points.get(k) is not None for k in self._point_frames)
            and (posture is None or targets.q_posture is not None)
        )
        self._targets_set = targets if static else None

    def pose(self) -> Pose:
        """Actual world poses after the last update (placo's floating-base kinematics)."""
        self._require()
        self._kinematics()
        w = self.wrapper
        return Pose(
            q=self.q,
            T_world_base=np.array(w.get_T_world_fbase()),
            T_world_stance=np.array(w.get_T_world_frame(self._foot[self.stance])),
            T_world_swing=np.array(w.get_T_world_frame(self._foot[_other(self.stance)])),
            p_world_com=np.array(w.com_world()),
        )

    @property
    def q(self) -> np.ndarray:
        """Current joint positions [rad] in ``robot.joint_names`` order, (nq,) (a copy)."""
        return np.array(self.wrapper.state.q[self._q_index])

    def stance_drift(self) -> float:
        """Distance [m] of the stance foot from where it was at the last start / set_stance."""
        self._require()
        self._kinematics()
        p = self.wrapper.get_T_world_frame(self._foot[self.stance])[:3, 3]
        return float(np.linalg.norm(p - self.T_stance_ref[:3, 3]))

    def dump_status(self) -> None:
        """placo's own status dump (each task's name, priority, weight and error)."""
        self._kinematics()
        self.solver.dump_status()
