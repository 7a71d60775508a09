"""Task stacks as the scenario sees them: one-line messages naming the task's own field.

The stack model (:class:`qpgait.ik.stack.TaskStack`) checks task names and masks in validators of
the whole ``tasks`` / ``frames`` mapping, so pydantic reports them at that mapping. Here the entry
at fault is found and reported at its own field (``tasks.tasks.left_hand.mask``,
``tasks.tasks.<name>``, ``tasks.frames.<name>.mask``), with what is allowed; and after the robot
is loaded, :func:`check_frames` names ``tasks.frames.<name>.frame`` for a frame the robot lacks.
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from qpgait.errors import InputError, UnknownNameError
from qpgait.ik.stack import FRAME_TASK_ROWS, TASK_NAMES, TASK_ROWS, TASKS_DIR, TaskStack
from qpgait.scenario.messages import _fmt_loc, _given, format_validation_error

__all__ = ["check_frames", "check_stack_doc", "shipped_stacks", "stack_file", "with_base"]


def shipped_stacks() -> list[str]:
    """Names of the task stacks shipped in the package (``qpgait/data/tasks/``)."""
    return sorted(p.stem for p in TASKS_DIR.glob("*.yaml"))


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


def check_frames(stack: TaskStack, robot: Any, source: str, prefix: tuple = ()) -> None:
    """Every frame task's ``frame`` is a frame of ``robot``; else one line naming
    ``<prefix>.frames.<name>.frame`` with the nearest frame name, else the robot's links."""
    import pinocchio as pin

    model = robot.model
    for name, spec in stack.frames.items():
        if model.existFrame(spec.frame):
            continue
        frames = [f.name for f in model.frames if f.name != "universe"]
        links = [f.name for f in model.frames if f.type in (pin.FrameType.BODY, pin.FrameType.OP_FRAME)]
        near = difflib.get_close_matches(spec.frame, frames, n=1, cutoff=0.6)
        if near:
            hint = f"did you mean {near[0]!r}?"
        else:
            shown = ", ".join(links[:40]) + (f", ... ({len(links) - 40} more)" if len(links) > 40 else "")
            hint = f"its links and added frames: {shown} (joint frames are accepted too)"
        raise UnknownNameError(
            f"got {spec.frame!r}; not a frame of robot {robot.name}; {hint}",
            source=source,
            field=_fmt_loc((*prefix, "frames", name, "frame")),
        )


def stack_file(tasks: str, resolved: Path | None) -> Path:
    """The file a non-inline stack was read from (for messages)."""
    if resolved is not None:
        return resolved
    shipped = TASKS_DIR / f"{tasks}.yaml"
    return shipped if shipped.is_file() else Path(tasks)


def with_base(doc: Any, base_dir: Path, source: str, prefix: tuple = ("tasks",)) -> Any:
    """An inline stack with ``base: <shipped stack or .yaml path>``: that stack's mapping with the
    other fields laid over it — ``regularization``/``jacobian`` replaced, each entry of ``tasks``
    and ``frames`` merged field by field (``head: {weight: 0.1}`` keeps the head's other fields),
    an entry set to null removed. Any other mapping is returned as it is.

    Raises:
        InputError: ``base`` that is not a shipped stack's name nor a readable stack file.
    """
    if not isinstance(doc, dict) or "base" not in doc:
        return doc
    from qpgait.yamlio import load_yaml_file

    base = doc["base"]
    field = _fmt_loc((*prefix, "base"))
    if not isinstance(base, str) or not base:
        raise InputError(
            f"got {_given(base)}; must be a shipped task stack ({', '.join(shipped_stacks())}) or the "
            "path of a task stack .yaml",
            source=source,
            field=field,
        )
    p = Path(base).expanduser()
    path = TASKS_DIR / f"{base}.yaml" if not p.suffix else (p if p.is_absolute() else base_dir / p)
    if not path.is_file():
        near = difflib.get_close_matches(base, shipped_stacks(), n=1)
        hint = f"; did you mean {near[0]!r}?" if near else ""
        raise InputError(
            f"got {base!r}: no such task stack{hint} (shipped: {', '.join(shipped_stacks())}; "
            "or a .yaml path)",
            source=source,
            field=field,
        )
    merged = load_yaml_file(path, what="task stack")
    if not isinstance(merged, dict):
        raise InputError("a task stack must be a mapping", source=str(path))
    merged = {k: (dict(v) if isinstance(v, dict) else v) for k, v in merged.items()}
    for key, value in doc.items():
        if key == "base":
            continue
        if key in ("tasks", "frames") and isinstance(value, dict):
            entries = dict(merged.get(key) or {})
            for name, spec in value.items():
                if spec is None:
                    entries.pop(name, None)
                elif isinstance(spec, dict) and isinstance(entries.get(name), dict):
                    entries[name] = {**entries[name], **spec}
                else:
                    entries[name] = spec
            merged[key] = entries
        else:
            merged[key] = value
    merged.setdefault("name", f"{base}, changed")
    return merged
