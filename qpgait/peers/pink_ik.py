r"""The pink peer (benchmark only): the same walking targets solved by pink on a floating base.

pink (Stéphane Caron) is a Python IK library on top of pinocchio and qpsolvers; it is an optional
dependency (``pip install 'qpgait[bench]'``), imported only when :class:`PinkIK` is built.

Mapping of the stack (pink's costs are square roots of weights: pink minimises
``½ Σ ‖c ⊙ (J Δq + e)‖² + ½ damping ‖Δq‖²``, so ``c = √w`` and ``damping = μ`` reproduce
qpgait's ``Σ w ‖J Δq − e‖² + μ ‖Δq‖²`` up to the factor ½):

=====================  =====================================================================
qpgait                 pink
=====================  =====================================================================
stance foot            ``FrameTask`` with costs ``√stance_weight`` (or, with
                       ``stance_priority="hard"``, the same task passed as an equality
                       ``constraints=[...]``)
``base_orientation``   ``FrameTask`` on the base frame, position cost 0
``swing_foot``         ``FrameTask`` on the swing foot (position and orientation cost ``√w``)
``com``                ``ComTask``
hands, ``head``        ``FrameTask`` with orientation cost 0
``posture``            ``PostureTask``
joint limits           ``ConfigurationLimit`` (pink's default gain 0.5: a joint moves at most
                       half its remaining range per update) on ``robot.q_min/q_max``
=====================  =====================================================================

pink's ``FrameTask`` error is the body twist ``log6(T⁻¹ T*)`` in the frame's own axes; for
isotropic costs this ranks solutions like qpgait's world-frame errors near the target, but a
world-axis ``mask`` cannot be written as per-axis costs there. Masked tasks therefore use
:class:`WorldRowsTask`, a small pink-compatible task with qpgait's world-frame rows.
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
from qpgait.peers.common import (
    POINT_KEYS,
    _check_stance,
    _check_stance_args,
    _other,
    kinematic_urdf,
)
from qpgait.robot import Robot

log = logging.getLogger(__name__)
_SIDES = ("left", "right")


def pink_available() -> bool:
    """Whether ``pink`` (pip package ``pin-pink``) can be imported here."""
    try:
        import pink  # noqa: F401
    except ImportError:
        return False
    return True


def _import_pink() -> Any:
    try:
        import pink
    except ImportError as exc:
        raise UnknownNameError(
            f"IK solver 'pink' is not available: the package pin-pink cannot be imported ({exc}); "
            "install the peers with pip install 'qpgait[peers]' (or pip install pin-pink)"
        ) from None
    return pink


class WorldRowsTask:
    """A pink-compatible task on chosen world-frame rows of a frame's pose (qpgait's rows).

    Rows 0–2 are the frame origin's position, 3–5 its orientation (``log3(R R*ᵀ)``, the
    opposite of qpgait's ``log3(R* Rᵀ)``: pink's errors are ``current − target``). The Jacobian
    rows are pinocchio's ``LOCAL_WORLD_ALIGNED`` frame Jacobian, as in qpgait and placo.

    Args:
        model: the floating-base model.
        frame: frame name.
        rows: rows kept, among 0..5.
        cost: pink cost per row (√weight) [1/m or 1/rad].
    """

    def __init__(self, model: pin.Model, frame: str, rows: list[int], cost: float):
        self.frame_id = model.getFrameId(frame)
        self.frame = frame
        self.rows = np.asarray(rows, dtype=int)
        self.cost = float(cost)
        self.gain = 1.0
        self.lm_damping = 0.0
        self.target = np.eye(4)
        self._model = model

    def set_target(self, T_world_target: np.ndarray) -> None:
        self.target = np.array(T_world_target, dtype=float)

    def compute_error(self, configuration) -> np.ndarray:
        M = configuration.data.oMf[self.frame_id]
        e = np.concatenate([M.translation - self.target[:3, 3], pin.log3(M.rotation @ self.target[:3, :3].T)])
        return e[self.rows]

    def compute_jacobian(self, configuration) -> np.ndarray:
        J = pin.getFrameJacobian(self._model, configuration.data, self.frame_id, pin.LOCAL_WORLD_ALIGNED)
        return J[self.rows]

    def compute_qp_objective(self, configuration) -> tuple[np.ndarray, np.ndarray]:
        J = self.cost * self.compute_jacobian(configuration)
        e = -self.gain * self.cost * self.compute_error(configuration)
        return J.T @ J, -(e @ J)

    def __repr__(self) -> str:
        return f"WorldRowsTask(frame={self.frame}, rows={self.rows.tolist()}, cost={self.cost})"


class PinkIK(WalkingIK):
    """qpgait's walking IK interface on top of pink (floating base, one QP per update).

    Args:
        robot: the robot (its URDF is reloaded with a free-flyer root joint).
        stack: the task stack to mirror.
        qp_solver: a qpsolvers backend name (``daqp``, ``quadprog``, ``proxqp``, ``osqp``, ...).
        dt: pink's integration step [s] (> 0); the update integrates ``v · dt = Δq``, so any value
            gives the same Δq; 1.0 makes velocities equal to displacements.
        stance_weight: weight of the stance foot task (> 0).
        stance_priority: "soft" (a heavily weighted task, pink's usual practice) or "hard" (pink's
            equality ``constraints``).
        config_limit_gain: ``ConfigurationLimit`` gain in (0, 1] (pink's default 0.5).
    """

    name = "pink"
    jacobian = "floating"

    def __init__(
        self,
        robot: Robot,
        stack: TaskStack,
        *,
        qp_solver: str = "daqp",
        dt: float = 1.0,
        stance_weight: float = 1e3,
        stance_priority: str = "soft",
        config_limit_gain: float = 0.5,
    ):
        pink = _import_pink()
        import qpsolvers

        _check_stance_args(stance_priority, stance_weight)
        check_finite("dt", dt)
        if dt <= 0:
            raise ParameterError(f"got {dt!r}; must be > 0", field="dt")
        if not 0.0 < config_limit_gain <= 1.0:
            raise ParameterError(f"got {config_limit_gain!r}; must be in (0, 1]", field="config_limit_gain")
        if qp_solver not in qpsolvers.available_solvers:
            raise UnknownNameError(
                f"unknown or unavailable QP solver {qp_solver!r} for pink; available here: "
                f"{', '.join(sorted(qpsolvers.available_solvers))} "
                "(pip install qpsolvers[open_source_solvers])"
            )
        self._pink = pink
        self._qpsolvers = qpsolvers
        self.robot = robot
        self.stack = stack
        self.qp_solver = qp_solver
        self.dt = float(dt)
        self.stance_weight = float(stance_weight)
        self.stance_priority = stance_priority
        self.damping = float(stack.regularization)

        model = pin.buildModelFromXML(kinematic_urdf(robot), pin.JointModelFreeFlyer())
        missing = [j for j in robot.joint_names if not model.existJointName(j)]
        if missing or model.nq != robot.nq + 7:
            raise RobotSpecError(
                f"pink's model of {robot.name} does not have qpgait's joints "
                f"(missing {missing}, nq {model.nq} vs {robot.nq} + 7)",
                source=str(robot.urdf_path),
            )
        self._iq = np.array([model.idx_qs[model.getJointId(j)] for j in robot.joint_names], dtype=int)
        self._iv = np.array([model.idx_vs[model.getJointId(j)] for j in robot.joint_names], dtype=int)
        model.lowerPositionLimit[self._iq] = robot.q_min
        model.upperPositionLimit[self._iq] = robot.q_max
        self.model = model
        self.data = model.createData()
        self.limits = [pink.limits.ConfigurationLimit(model, config_limit_gain=config_limit_gain)]
        q = pin.neutral(model)
        q[self._iq] = robot.q_home
        self.configuration = pink.Configuration(model, self.data, q, copy_data=False)

        self._foot = {s: robot.frames[f"{s}_foot"] for s in _SIDES}
        self._base_frame = robot.frames["base"]
        self._point_frames = {k: robot.frames[k] for k in POINT_KEYS if robot.frames.get(k)}
        self._block_names = block_names(self._point_frames)
        self._masked = any(spec.mask is not None for spec in stack.tasks.values())
        self._frames = WorldFrames(self._T, self._base_frame, self._foot, self._com, self._point_frames)
        self._fid = {
            f: model.getFrameId(f)
            for f in [*self._foot.values(), self._base_frame, *self._point_frames.values()]
        }
        self.skipped = [k for k in stack.tasks if k in POINT_KEYS and k not in self._point_frames]
        self._hard_names = {n for n, s in stack.tasks.items() if s.priority == "hard"}

        specs = stack.tasks
        self._tasks: dict[str, Any] = {}
        if "base_orientation" in specs:
            self._tasks["base_orientation"] = self._frame_task(
                self._base_frame, specs["base_orientation"], "angular"
            )
        for key, frame in self._point_frames.items():
            if key in specs:
                self._tasks[key] = self._frame_task(frame, specs[key], "linear")
        if "com" in specs:
            spec = specs["com"]
            cost = np.zeros(3)
            cost[list(range(3)) if spec.mask is None else list(spec.mask)] = np.sqrt(spec.weight)
            self._tasks["com"] = pink.tasks.ComTask(cost=cost)
        self._posture_rows: np.ndarray | None = None
        if "posture" in specs:
            spec = specs["posture"]
            rows = np.arange(robot.nq) if spec.mask is None else np.asarray(spec.mask, dtype=int)
            cost = np.zeros(model.nv - 6)
            cost[self._iv[rows] - 6] = np.sqrt(spec.weight)
            self._tasks["posture"] = pink.tasks.PostureTask(cost=cost)
        self._swing_spec = specs.get("swing_foot")
        self._stance_task = self._swing_task = None
        self.stance = "left"
        self.T_stance_ref = np.eye(4)
        self._soft: list[Any] = []
        self._hard: list[Any] = []
        self._started = False

    # ------------------------------------------------------------------ setup helpers
    def _frame_task(self, frame: str, spec: TaskSpec, part: str) -> Any:
        """A pink FrameTask for an unmasked task, else a :class:`WorldRowsTask`."""
        c = float(np.sqrt(spec.weight))
        offset = {"linear": 0, "angular": 3, "both": 0}[part]
        if spec.mask is not None:
            return WorldRowsTask(self.model, frame, [r + offset for r in spec.mask], c)
        pos = c if part in ("linear", "both") else 0.0
        ori = c if part in ("angular", "both") else 0.0
        return self._pink.tasks.FrameTask(frame, position_cost=pos, orientation_cost=ori)

    def _set_frame_target(self, task: Any, T: np.ndarray) -> None:
        if isinstance(task, WorldRowsTask):
            task.set_target(T)
        else:
            task.transform_target_to_world = pin.SE3(T[:3, :3], T[:3, 3])

    def _make_foot_tasks(self) -> None:
        c = float(np.sqrt(self.stance_weight))
        self._stance_task = self._pink.tasks.FrameTask(
            self._foot[self.stance], position_cost=c, orientation_cost=c
        )
        self._set_frame_target(self._stance_task, self.T_stance_ref)
        self._swing_task = None
        if self._swing_spec is not None:
            self._swing_task = self._frame_task(self._foot[_other(self.stance)], self._swing_spec, "both")
            self._set_frame_target(self._swing_task, self._T(self._foot[_other(self.stance)]))
        tasks = dict(self._tasks)
        if self._swing_task is not None:
            tasks["swing_foot"] = self._swing_task
        self._soft = [t for n, t in tasks.items() if n not in self._hard_names]
        self._hard = [t for n, t in tasks.items() if n in self._hard_names]
        (self._hard if self.stance_priority == "hard" else self._soft).insert(0, self._stance_task)

    def _T(self, frame: str) -> np.ndarray:
        return self.data.oMf[self._fid[frame]].homogeneous

    def _com(self) -> np.ndarray:
        return np.array(pin.centerOfMass(self.model, self.data, self.configuration.q, False))

    def _require(self) -> None:
        if not self._started:
            raise RuntimeError("call start(q0, stance, T_world_stance) first")

    # ------------------------------------------------------------------ WalkingIK
    def start(self, q0: np.ndarray, stance: str, T_world_stance: np.ndarray) -> None:
        """Place the robot at ``q0`` [rad], the ``stance`` foot at ``T_world_stance`` (4×4)."""
        _check_stance(stance)
        q0 = np.asarray(q0, dtype=float)
        if q0.shape != (self.robot.nq,):
            raise ParameterError(f"got shape {q0.shape}; must be ({self.robot.nq},)", field="q0")
        check_finite("q0", q0)
        T_ws = np.asarray(T_world_stance, dtype=float)
        if T_ws.shape != (4, 4):
            raise ParameterError(f"got shape {T_ws.shape}; must be (4, 4)", field="T_world_stance")
        check_finite("T_world_stance", T_ws)
        q = pin.neutral(self.model)
        q[self._iq] = q0
        self.configuration.update(q)  # base at identity: T_world_stance(q) = T_base_stance(q0)
        T_wb = T_ws @ np.linalg.inv(self._T(self._foot[stance]))
        q[:3] = T_wb[:3, 3]
        q[3:7] = pin.Quaternion(T_wb[:3, :3]).coeffs()
        self.configuration.update(q)
        self.stance = stance
        self.T_stance_ref = T_ws.copy()
        self._make_foot_tasks()
        self._started = True

    def set_stance(self, stance: str) -> None:
        """Make ``stance`` the stance foot at its actual world pose; the other foot swings."""
        _check_stance(stance)
        self._require()
        self.stance = stance
        self.T_stance_ref = self._T(self._foot[stance]).copy()
        self._make_foot_tasks()

    def measure(self, targets: Targets) -> dict[str, np.ndarray]:
        """Errors ``target − current`` (world frame) of the stack's tasks that have a target."""
        self._require()
        return world_errors(self.stack.tasks, targets, self._frames, _other(self.stance), self.q)

    def error_norms(self, targets: Targets) -> tuple[tuple[str, ...], np.ndarray] | None:
        """The knot loop's vectorised check from pink's kinematics (see ``PlacoIK.error_norms``)."""
        if self._masked:
            return None
        self._require()
        norms = world_error_norms(self.stack.tasks, targets, self._frames, _other(self.stance))
        return self._block_names, norms

    def update(self, targets: Targets) -> UpdateInfo:
        """Set the targets, build pink's QP, solve it and integrate (one pink tick).

        ``build_time_s`` covers the targets and ``pink.build_ik`` (what ``solve_ik`` does before
        calling the QP solver); ``solve_time_s`` the QP solve and the integration, which updates
        the kinematics (``Configuration.update``) for the next update. A task whose target is
        None keeps its current value.

        Raises:
            SolverError: the QP solver found no solution, or the posture is outside the limits.
        """
        self._require()
        t0 = time.perf_counter()
        config = self.configuration  # its kinematics are those of the last integration
        tasks = self._tasks
        t = tasks.get("base_orientation")
        if t is not None:
            R = targets.R_world_base
            T = self._T(self._base_frame).copy()
            if R is not None:
                T[:3, :3] = R
            self._set_frame_target(t, T)
        if self._swing_task is not None:
            T = targets.T_world_swing
            self._set_frame_target(
                self._swing_task, T if T is not None else self._T(self._foot[_other(self.stance)])
            )
        t = tasks.get("com")
        if t is not None:
            p = targets.p_world_com
            t.set_target(p if p is not None else self._com())
        for key, frame in self._point_frames.items():
            t = tasks.get(key)
            if t is not None:
                T = self._T(frame).copy()
                p = targets.points.get(key)
                if p is not None:
                    T[:3, 3] = p
                self._set_frame_target(t, T)
        t = tasks.get("posture")
        if t is not None:
            q_target = config.q.copy()
            if targets.q_posture is not None:
                q_target[self._iq] = targets.q_posture
            t.set_target(q_target)
        try:
            config.check_limits(safety_break=True)
            problem = self._pink.build_ik(
                config,
                self._soft,
                self.dt,
                damping=self.damping,
                limits=self.limits,
                constraints=self._hard or None,
            )
        except self._pink.exceptions.PinkError as exc:
            raise SolverError(f"pink failed: {exc}", output=str(exc)) from None
        t1 = time.perf_counter()
        result = self._qpsolvers.solve_problem(problem, solver=self.qp_solver)
        if not result.found or result.x is None:
            raise SolverError(
                f"pink: QP solver {self.qp_solver} found no solution",
                problem=problem,
                output=result,
            )
        q = pin.integrate(self.model, config.q, result.x)
        config.update(q)
        t2 = time.perf_counter()
        return UpdateInfo(build_time_s=t1 - t0, solve_time_s=t2 - t1)

    def pose(self) -> Pose:
        """Actual world poses after the last update."""
        self._require()
        return Pose(
            q=self.q,
            T_world_base=self._T(self._base_frame).copy(),
            T_world_stance=self._T(self._foot[self.stance]).copy(),
            T_world_swing=self._T(self._foot[_other(self.stance)]).copy(),
            p_world_com=self._com(),
        )

    @property
    def q(self) -> np.ndarray:
        """Current joint positions [rad] in ``robot.joint_names`` order, (nq,)."""
        return self.configuration.q[self._iq].copy()

    def stance_drift(self) -> float:
        """Distance [m] of the stance foot from where it was at the last start / set_stance."""
        self._require()
        return float(np.linalg.norm(self._T(self._foot[self.stance])[:3, 3] - self.T_stance_ref[:3, 3]))
