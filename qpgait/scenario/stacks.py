"""Task stacks as the scenario sees them: one-line messages naming the task's own field.

:func:`qpgait.ik.stack.check_stack_doc` validates a stack's mapping with one line per problem,
at the entry's own field (``tasks.tasks.left_hand.mask``, ``tasks.tasks.<name>``,
``tasks.frames.<name>.mask``) and with what is allowed; here, after the robot is loaded,
:func:`check_frames` names ``tasks.frames.<name>.frame`` for a frame the robot lacks, and
:func:`with_base` lays an inline stack over a shipped one.
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Any

from qpgait.errors import InputError, UnknownNameError
from qpgait.ik.stack import TASKS_DIR, TaskStack, check_stack_doc
from qpgait.messages import _fmt_loc, _given

__all__ = ["check_frames", "check_stack_doc", "shipped_stacks", "stack_file", "with_base"]


def shipped_stacks() -> list[str]:
    """Names of the shipped task stacks (the top-level ``tasks/`` folder, packaged with qpgait)."""
    return sorted(p.stem for p in TASKS_DIR.glob("*.yaml"))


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
