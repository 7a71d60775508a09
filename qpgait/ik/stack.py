"""Task stacks as data: which row blocks, their weights, priorities, masks and the Jacobian kind.

A stack is read from YAML (the top-level ``tasks/`` folder, packaged with qpgait, ships ``fjacobian.yaml`` and
``conventional.yaml``, the chapter's comparison)::

    jacobian: fjacobian        # or conventional
    regularization: 1.0e-6     # μ of the QP's μ‖Δq‖² term [dimensionless]
    tasks:
      base_orientation: {weight: 1000.0}
      swing_foot: {weight: 100.0}
      com: {weight: 1000.0, priority: soft}
      left_hand: {weight: 1.0}
      right_hand: {weight: 1.0}
      head: {weight: 1.0, mask: [0, 1]}      # rows kept (here x and y)
      posture: {weight: 1.0e-4}
    frames:                                  # optional: tasks on any model frame
      left_elbow: {frame: arm_left_4_link, type: position, weight: 1.0, converge: false}

Weights multiply squared errors in SI units (m for positions, rad for angles).
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from qpgait.errors import InputError, UnknownNameError
from qpgait.kinematics.stance import BLOCK_ROWS
from qpgait.messages import _fmt_loc, _given, format_validation_error

TASK_NAMES = ("base_orientation", "swing_foot", "com", "left_hand", "right_hand", "head", "posture")
TASK_ROWS = BLOCK_ROWS
"""Rows of each block task (the stacked Jacobian's blocks: one table, the kinematics')."""
ANGULAR_BLOCKS = frozenset({"base_orientation", "swing_foot_rot"})
"""The error norms of the block tasks that are angles [rad] (the one place that says it; frame
and user tasks add theirs: :func:`qpgait.ik.convergence.angular_blocks`)."""


def _tasks_dir() -> Path:
    """The shipped task stacks: ``qpgait/data/tasks/`` in an installed wheel (copied there from the
    top-level ``tasks/`` at build time), else the checkout's ``tasks/`` (a source tree, ``pip
    install -e``)."""
    package = Path(__file__).resolve().parents[1]
    installed = package / "data" / "tasks"
    return installed if installed.is_dir() else package.parent / "tasks"


TASKS_DIR = _tasks_dir()
"""The shipped task stacks (the top-level ``tasks/`` folder; inside the package in a wheel)."""


class TaskSpec(BaseModel):
    """One task of the stack.

    Attributes:
        weight: cost weight w_k of ``w_k ‖J_k Δq − e_k‖²`` (> 0).
        priority: ``soft`` (weighted term) or ``hard`` (equality constraint ``J_k Δq = e_k``).
        mask: rows of the block that are kept (None = all).
        converge: whether this task's error must be under the acceptable error for a knot to
            count as solved (positions against the acceptable error, angles against the acceptable
            error divided by the leg length).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    # (beyond these: a singular Hessian)
    weight: float = Field(
        1.0, ge=1e-12, le=1e12, allow_inf_nan=False,
        json_schema_extra={"accepts": "a number from 1e-12 to 1e12"},
    )  # fmt: skip
    priority: Literal["soft", "hard"] = "soft"
    mask: tuple[int, ...] | None = None
    converge: bool = True


FRAME_TASK_ROWS = {"position": 3, "orientation": 3, "pose": 6}


def _check_mask(label: str, mask: tuple[int, ...] | None, rows: int) -> None:
    """A mask must list distinct row indices of a task with ``rows`` rows (None = all rows)."""
    if mask is not None and (not mask or any(not 0 <= r < rows for r in mask) or len(set(mask)) != len(mask)):
        raise ValueError(f"{label}: mask must list distinct rows in 0..{rows - 1}, got {list(mask)}")


class FrameTaskSpec(TaskSpec):
    """A task on any frame of the model (for task-space control beyond the chapter's blocks).

    Attributes:
        frame: frame name in the robot model.
        type: ``position`` (3 rows, m), ``orientation`` (3 rows, rad) or ``pose`` (6: position then
            orientation), all in the world frame with the stance foot as root.
    """

    frame: str
    type: Literal["position", "orientation", "pose"] = "position"


class TaskStack(BaseModel):
    """A validated task stack (see the module docstring)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    jacobian: Literal["fjacobian", "conventional"] = "fjacobian"
    regularization: float = Field(1e-6, ge=0, le=1e3, allow_inf_nan=False)
    tasks: dict[str, TaskSpec] = Field(default_factory=dict)
    frames: dict[str, FrameTaskSpec] = Field(default_factory=dict)
    name: str = ""

    @field_validator("frames")
    @classmethod
    def _frames(cls, frames: dict[str, FrameTaskSpec]) -> dict[str, FrameTaskSpec]:
        for name, spec in frames.items():
            if name in TASK_NAMES:
                raise ValueError(f"frame task {name!r} clashes with a block task; pick another name")
            _check_mask(f"frame task {name}", spec.mask, FRAME_TASK_ROWS[spec.type])
        return frames

    @field_validator("tasks")
    @classmethod
    def _known(cls, tasks: dict[str, TaskSpec]) -> dict[str, TaskSpec]:
        for name, spec in tasks.items():
            if name not in TASK_NAMES:
                raise ValueError(f"unknown task {name!r}; allowed: {', '.join(TASK_NAMES)}")
            if name in TASK_ROWS:
                _check_mask(f"task {name}", spec.mask, TASK_ROWS[name])
        return tasks

    @model_validator(mode="after")
    def _not_empty(self) -> TaskStack:
        if not self.tasks and not self.frames:
            raise ValueError("a task stack needs at least one task")
        return self

    def with_jacobian(self, kind: str) -> TaskStack:
        """Same stack with another Jacobian kind."""
        return self.model_copy(update={"jacobian": kind})


def _rows_text(rows: int) -> str:
    return f"a non-empty list of distinct row indices from 0 to {rows - 1}"


def _locate(doc: dict, section: str, source: str, prefix: tuple) -> InputError | None:
    """The error of the one entry of ``doc[section]`` that the whole-mapping validator refused."""
    entries = doc.get(section)
    if not isinstance(entries, dict):
        return None
    for name, spec in entries.items():
        where = (*prefix, section, name)
        if section == "tasks" and name not in TASK_NAMES:
            near = difflib.get_close_matches(str(name), TASK_NAMES, n=1, cutoff=0.5)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            return UnknownNameError(
                f"unknown task {name!r}{hint} (allowed: {', '.join(TASK_NAMES)}; tasks on other frames "
                "go under frames:)",
                source=source,
                field=_fmt_loc(where),
            )
        if section == "frames" and name in TASK_NAMES:
            return InputError(
                f"frame task name {name!r} is the name of a block task ({', '.join(TASK_NAMES)}); "
                "pick another name",
                source=source,
                field=_fmt_loc(where),
            )
        try:
            TaskStack.model_validate({section: {name: spec}})
        except ValidationError:
            pass
        else:
            continue
        mask = spec.get("mask") if isinstance(spec, dict) else None
        if section == "tasks":
            rows, what = TASK_ROWS[name], f"the {name} task has {TASK_ROWS[name]} rows"
        else:
            kind = spec.get("type", "position") if isinstance(spec, dict) else "position"
            rows = FRAME_TASK_ROWS.get(kind, 3)
            what = f"a {kind} task has {rows} rows"
        return InputError(
            f"got {_given(mask)}; must be {_rows_text(rows)} ({what})",
            source=source,
            field=_fmt_loc((*where, "mask")),
        )
    return None


def check_stack_doc(doc: Any, source: str, prefix: tuple = ()) -> TaskStack:
    """Validate a task-stack mapping; every problem one :class:`InputError` naming its field.

    Args:
        doc: the mapping (inline under ``tasks:`` or read from a stack file).
        source: the file named in messages.
        prefix: location of the stack in that file (``("tasks",)`` for an inline stack).
    """
    if not isinstance(doc, dict):
        raise InputError(
            f"got {_given(doc)}; a task stack must be a mapping with the fields jacobian, "
            "regularization, tasks, frames", source=source, field=_fmt_loc(prefix) if prefix else None,
        )
    try:
        return TaskStack.model_validate(doc)
    except ValidationError as exc:
        first = exc.errors()[0]
        loc = tuple(first["loc"])
        if first["type"] == "value_error" and loc in (("tasks",), ("frames",)):
            located = _locate(doc, loc[0], source, prefix)
            if located is not None:
                raise located from None
        raise format_validation_error(exc, TaskStack, source, prefix=prefix) from None


def parse_task_stack(doc: object, source: str = "<tasks>") -> TaskStack:
    """Validate a task-stack mapping (already parsed from YAML); a problem is one
    :class:`~qpgait.errors.InputError` naming its field (:func:`check_stack_doc`)."""
    return check_stack_doc(doc, source)


def load_task_stack(name_or_path: str | Path) -> TaskStack:
    """Load a task stack: a name of ``tasks/`` (``fjacobian``, ``conventional``) or a YAML path."""
    path = Path(name_or_path)
    if not path.suffix and (TASKS_DIR / f"{path}.yaml").is_file():
        path = TASKS_DIR / f"{path}.yaml"
    elif not path.is_file() and (TASKS_DIR / path.name).is_file() and not path.is_absolute():
        path = TASKS_DIR / path.name
    if not path.is_file():
        shipped = sorted(p.stem for p in TASKS_DIR.glob("*.yaml"))
        raise UnknownNameError(f"task stack not found: {name_or_path} (shipped: {', '.join(shipped)})")
    from qpgait.yamlio import load_yaml_file

    doc = load_yaml_file(path, what="task stack")  # bounded: size, UTF-8, depth, aliases, duplicates
    stack = parse_task_stack(doc, str(path))
    return stack.model_copy(update={"name": stack.name or path.stem})
