"""Task-space IK: tasks as data, one QP per update with hard joint limits, the chapter's
pseudo-inverse family, and placo/pink as peers. Usable on its own (no walking needed)."""

from qpgait.ik.base import Pose, UpdateInfo, WalkingIK
from qpgait.ik.blocks import BlockTask, stack_tasks
from qpgait.ik.pinv import METHODS, PinvStep, rdls_damping
from qpgait.ik.problem import IKProblem, ProblemBuilder, copy_problem
from qpgait.ik.qp import (
    DaqpBackend,
    ProxsuiteBackend,
    QPBackend,
    QpsolversBackend,
    make_backend,
    qp_backend_names,
)
from qpgait.ik.registry import available_solvers, make_solver
from qpgait.ik.solve import compile_tasks, solve_ik
from qpgait.ik.solver import StanceIK
from qpgait.ik.stack import TaskSpec, TaskStack, load_task_stack, parse_task_stack
from qpgait.ik.targets import Targets

__all__ = [
    "METHODS",
    "BlockTask",
    "DaqpBackend",
    "IKProblem",
    "PinvStep",
    "Pose",
    "ProblemBuilder",
    "ProxsuiteBackend",
    "QPBackend",
    "QpsolversBackend",
    "StanceIK",
    "Targets",
    "TaskSpec",
    "TaskStack",
    "UpdateInfo",
    "WalkingIK",
    "available_solvers",
    "compile_tasks",
    "copy_problem",
    "load_task_stack",
    "make_backend",
    "make_solver",
    "parse_task_stack",
    "qp_backend_names",
    "rdls_damping",
    "solve_ik",
    "stack_tasks",
]
