"""One differential-IK step from a list of tasks, pink-style: :func:`solve_ik`.

Every term is a :class:`~qpgait.ik.contract.Task` (error, stance-rooted Jacobian, mask, weight or
per-row cost, priority) and every limit a :class:`~qpgait.ik.contract.Constraint` returning
``(G, h)`` (with ``dt`` for velocity limits); those that are boxes on Δq (joint and velocity
limits) are given to the backend as simple bounds. The priorities are those of
:mod:`qpgait.ik.priorities`: hard tasks and constraints, then the soft tasks, then the
regularisation level (posture tasks) in their null space.

Example::

    from qpgait.ik import solve_ik
    from qpgait.ik.contract import Configuration, FrameTask, PostureTask

    cfg = Configuration.at(robot, robot.q_home)
    hand = FrameTask("hand", "left_hand", cfg.frame_pose("left_hand")[:3, 3] + [0.0, 0.0, 0.02])
    v = solve_ik(cfg, [hand, PostureTask(robot.q_home)], dt=0.01)   # [rad/s]
    q_next = robot.q_home + v * 0.01
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from qpgait.errors import ParameterError
from qpgait.ik.contract import Configuration, ConfigurationLimit, Constraint, Task, constraint_rows
from qpgait.ik.priorities import combine_pulls, regularisation_step
from qpgait.ik.problem import IKProblem
from qpgait.ik.qp import QPBackend, make_backend

__all__ = ["compile_tasks", "solve_ik"]

#: the bounds of a Δq no constraint bounds [rad] (finite: every backend takes them)
_FREE = 1e10


def compile_tasks(
    cfg: Configuration,
    tasks: Sequence[Task],
    *,
    dt: float | None = None,
    constraints: Sequence[Constraint] = (),
    damping: float = 1e-6,
) -> IKProblem:
    """The :class:`~qpgait.ik.problem.IKProblem` of ``tasks`` and ``constraints`` at ``cfg``:
    soft rows, hard rows, the regularisation level's pull, simple bounds from the box constraints
    (their :meth:`bounds`) and the other constraints' ``(G, h)``."""
    nv = cfg.q.size
    J, e, w, J_eq, e_eq, pulls, slices, hard = [], [], [], [], [], [], {}, []
    m = p = 0
    for i, task in enumerate(tasks):
        if not hasattr(task, "compute_error") or not hasattr(task, "compute_jacobian"):
            raise ParameterError(f"got {task!r}; must be a qpgait.ik.contract.Task", field=f"tasks[{i}]")
        Jt, et = Task.rows(task, cfg, nv)
        priority = getattr(task, "priority", "soft")
        if priority == "regularisation":
            pulls.append((task.weight, et))
        elif priority == "hard":
            J_eq.append(Jt)
            e_eq.append(et)
            slices[task.name] = slice(p, p + et.size)
            hard.append(task.name)
            p += et.size
        else:
            J.append(Jt)
            e.append(et)
            w.append(Task.row_weights(task, et.size))
            slices[task.name] = slice(m, m + et.size)
            m += et.size
    lb, ub = np.full(nv, -_FREE), np.full(nv, _FREE)
    G, h = [], []
    for con in constraints:
        bounds = getattr(con, "bounds", None)
        if bounds is not None:  # a box on Δq: simple bounds
            lo, hi = bounds(cfg, dt)
            np.maximum(lb, lo, out=lb)
            np.minimum(ub, hi, out=ub)
        else:
            Gc, hc = constraint_rows(con, cfg, nv, dt)
            G.append(Gc)
            h.append(hc)
    return IKProblem(
        q=cfg.q.copy(), J=np.vstack(J) if J else np.zeros((0, nv)), e=np.concatenate(e) if e else np.zeros(0),
        w=np.concatenate(w) if w else np.zeros(0), J_eq=np.vstack(J_eq) if J_eq else np.zeros((0, nv)),
        e_eq=np.concatenate(e_eq) if e_eq else np.zeros(0), lb=lb, ub=ub, mu=float(damping), slices=slices,
        hard=tuple(hard), pull=combine_pulls(pulls), G=np.vstack(G) if G else None,
        h=np.concatenate(h) if h else None,
    )  # fmt: skip


def solve_ik(
    configuration: Configuration,
    tasks: Sequence[Task],
    dt: float,
    solver: str | QPBackend = "daqp",
    constraints: Sequence[Constraint] | None = None,
    *,
    damping: float = 1e-6,
) -> np.ndarray:
    """The joint velocity [rad/s], (nv,), of one IK step of period ``dt`` [s] towards ``tasks``.

    Args:
        configuration: where the robot is (:meth:`Configuration.at`).
        tasks: the tasks (any priority).
        dt: the step's period [s], > 0 (velocity limits use it; the step is ``v dt``).
        solver: a QP backend name (``daqp``, ``proxsuite``, ``osqp``, ...) or a backend object.
        constraints: the limits and user constraints (default: the joint limits,
            :class:`~qpgait.ik.contract.ConfigurationLimit`).
        damping: μ of the task level's ``μ ‖Δq‖²``.

    Raises:
        ParameterError: a bad ``dt``, task or constraint; SolverError: the QP has no solution.
    """
    if not (isinstance(dt, (int, float)) and np.isfinite(dt) and dt > 0):
        raise ParameterError(f"got {dt!r}; must be a number > 0 [s]", field="dt")
    if constraints is None:
        constraints = (ConfigurationLimit(),)
    problem = compile_tasks(configuration, tasks, dt=dt, constraints=constraints, damping=damping)
    backend = make_backend(solver) if isinstance(solver, str) else solver
    if problem.J.shape[0] == 0 and problem.J_eq.shape[0] == 0:
        dq = np.zeros(configuration.q.size)
    else:
        dq = np.asarray(backend.solve(problem), dtype=float)
    if problem.pull is not None:
        dq = regularisation_step(problem, dq, *problem.pull)
    return dq / dt
