"""The chapter's row blocks as :class:`~qpgait.ik.contract.Task` objects.

A task stack's ``tasks:`` (base orientation, swing foot, CoM, hands, head, posture) and
``frames:`` are data, which :class:`~qpgait.ik.problem.ProblemBuilder` compiles into the stacked
layout of the fused fast path and the compiled kernel. :func:`stack_tasks` gives the same terms
as task objects — a :class:`BlockTask` per block, a :class:`~qpgait.ik.contract.FrameTask` per
frame task, a :class:`~qpgait.ik.contract.PostureTask` for ``posture`` — with the same errors,
stance-rooted Jacobians, masks, weights and priorities, so that :func:`qpgait.ik.solve_ik` on them
takes the walking solver's step (tested), and a user can mix them with tasks of their own.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from qpgait.errors import UnknownNameError
from qpgait.ik.contract import Configuration, FrameTask, PostureTask, Task
from qpgait.ik.stack import TASK_ROWS, TaskStack
from qpgait.ik.targets import Targets

__all__ = ["BlockTask", "stack_tasks"]


class BlockTask(Task):
    """One of the chapter's blocks: ``base_orientation`` (3 rows, rad), ``swing_foot`` (6: m then
    rad), ``com`` (3, m), ``left_hand`` / ``right_hand`` / ``head`` (3, m), world frame, rooted at
    the stance foot. ``target``: a rotation (3×3) for the base, a pose (4×4) for the swing foot, a
    point (3,) otherwise; None keeps the quantity still (zero error), as the stack does."""

    def __init__(
        self,
        name: str,
        target: np.ndarray | None = None,
        weight: float = 1.0,
        *,
        mask: Sequence[int] | None = None,
        priority: str = "soft",
        converge: bool = True,
    ) -> None:
        if name not in TASK_ROWS:
            raise UnknownNameError(f"got {name!r}; the blocks are {', '.join(TASK_ROWS)}", field="name")
        super().__init__(name, weight, converge=converge, angular=name == "base_orientation", mask=mask,
                         priority=priority)  # fmt: skip
        self.target = None if target is None else np.asarray(target, dtype=float)

    def compute_error(self, cfg: Configuration) -> np.ndarray:
        if self.target is None:
            return np.zeros(TASK_ROWS[self.name])
        ws = cfg.world_state()
        if self.name == "base_orientation":
            return pin.log3(self.target @ ws.T_world_base[:3, :3].T)
        if self.name == "swing_foot":
            T, T_star = ws.T_world_swing, self.target
            return np.concatenate([T_star[:3, 3] - T[:3, 3], pin.log3(T_star[:3, :3] @ T[:3, :3].T)])
        if self.name == "com":
            return self.target - ws.p_world_com
        return self.target - ws.points[self.name]

    def compute_jacobian(self, cfg: Configuration) -> np.ndarray:
        return cfg.row_block(self.name)


def _block_target(name: str, targets: Targets):
    if name == "base_orientation":
        return targets.R_world_base
    if name == "swing_foot":
        return targets.T_world_swing
    if name == "com":
        return targets.p_world_com
    return targets.points.get(name)


def stack_tasks(stack: TaskStack, targets: Targets, *, point_keys: Sequence[str] | None = None) -> list[Task]:
    """The stack's terms for ``targets`` as task objects (see the module docstring).

    Args:
        stack: the task stack.
        targets: the update's targets (a block without one keeps its quantity still, a frame task
            without one is left out, as in the stack's problem).
        point_keys: the hand/head points the robot has (``StanceKinematics.point_keys``; None:
            every one the stack names); a block the robot lacks is left out, as the builder does.
    """
    out: list[Task] = []
    for name, spec in stack.tasks.items():
        if name == "posture":
            if targets.q_posture is not None:
                out.append(PostureTask(targets.q_posture, spec.weight, name="posture", priority=spec.priority,
                                       mask=spec.mask))  # fmt: skip
            continue
        if point_keys is not None and name in ("left_hand", "right_hand", "head") and name not in point_keys:
            continue
        out.append(BlockTask(name, _block_target(name, targets), spec.weight, mask=spec.mask,
                             priority=spec.priority, converge=spec.converge))  # fmt: skip
    for name, spec in stack.frames.items():
        target = targets.frames.get(name) if targets.frames else None
        if target is not None:
            task = FrameTask.from_spec(name, spec)
            task.target = np.asarray(target, dtype=float)
            out.append(task)
    return out
