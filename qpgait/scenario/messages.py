"""One-line messages for pydantic validation errors: the field, the given value, what is allowed.

Unknown fields get the nearest valid name (difflib) and the list of valid names of their section.
"""

from __future__ import annotations

import difflib
import re
import typing
from typing import Any

from pydantic import BaseModel, ValidationError

from qpgait.errors import InputError

__all__ = ["format_validation_error"]


def _is_model(obj: Any) -> bool:
    return isinstance(obj, type) and issubclass(obj, BaseModel)


def _descend(annotation: Any, part: Any) -> Any:
    """Annotation of ``part`` inside ``annotation`` (a model field, a list item, a dict value)."""
    if _is_model(annotation):
        info = annotation.model_fields.get(part) if isinstance(part, str) else None
        return None if info is None else info.annotation
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is dict and len(args) == 2:
        return args[1]
    if origin in (list, tuple) and args and isinstance(part, int):
        return args[0]
    for arg in args:  # unions: the first member that knows this part
        if _is_model(arg) or typing.get_args(arg):
            found = _descend(arg, part)
            if found is not None:
                return found
    return None


def _model_at(model: type[BaseModel], loc: tuple) -> type[BaseModel] | None:
    """The model class that owns the last element of ``loc`` (None if not a model)."""
    current: Any = model
    for part in loc[:-1]:
        current = _descend(current, part)
        if current is None:
            return None
    if _is_model(current):
        return current
    for arg in typing.get_args(current):
        if _is_model(arg):
            return arg
    return None


def _fmt_loc(loc: tuple) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "<document>"


def _given(value: Any) -> str:
    if isinstance(value, dict):
        return "a mapping"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


#: location parts pydantic adds for union members / validators (not field names)
_TYPE_TAG = re.compile(r"^(literal\[.*\]|float|int|str|bool|(tuple|dict|list)\[.*\]|function-.*)$")


def format_validation_error(
    exc: ValidationError, model: type[BaseModel], source: str, prefix: tuple = ()
) -> InputError:
    """One :class:`InputError` from the first error of a pydantic ``ValidationError``.

    Unknown fields get the nearest valid name (difflib) and the list of valid ones.
    """
    first = exc.errors()[0]
    loc = tuple(first["loc"])
    # errors of tagged unions / before-validators may carry the type name in the location
    loc = tuple(p for p in loc if not (isinstance(p, str) and _TYPE_TAG.match(p)))
    field = _fmt_loc(prefix + loc)
    if first["type"] == "extra_forbidden":
        owner = _model_at(model, loc)
        valid = sorted(owner.model_fields) if owner is not None else []
        name = str(loc[-1]) if loc else "?"
        near = difflib.get_close_matches(name, valid, n=1, cutoff=0.5)
        hint = f"; did you mean {near[0]!r}?" if near else ""
        allowed = f" (allowed: {', '.join(valid)})" if valid else ""
        return InputError(f"unknown field {name!r}{hint}{allowed}", source=source, field=field)
    if first["type"] == "missing":
        return InputError("required field is missing", source=source, field=field)
    msg = str(first["msg"])
    for lead in ("Value error, ", "Assertion failed, "):
        if msg.startswith(lead):
            msg = msg[len(lead) :]
    return InputError(f"got {_given(first.get('input'))}; {msg}", source=source, field=field)
