"""One-line messages for pydantic validation errors: the field, the given value, what is allowed.

Unknown fields get the nearest valid name (difflib) and the list of valid names of their section.
A field whose ``json_schema_extra`` holds ``accepts`` (text, or a function returning text) says
that instead of pydantic's type message when its value has the wrong type; a section given as
something else than a mapping lists its fields (pydantic's message would name its class).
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


_PLAIN_KEY = re.compile(r"^[A-Za-z0-9_.:+-]+$")


def _fmt_loc(loc: tuple) -> str:
    out = ""
    for part in loc:
        if not isinstance(part, int) and not _PLAIN_KEY.match(str(part)):
            part = repr(str(part))  # a key with spaces, newlines or quotes: shown as typed, on one line
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "<document>"


def _given(value: Any) -> str:
    if isinstance(value, dict):
        return "a mapping"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


#: location parts pydantic adds for union members / validators (not field names)
_TYPE_TAG = re.compile(r"^(literal\[.*\]|float|int|str|bool|(tuple|dict|list)\[.*\]|function-.*)$")


def _field_info(model: type[BaseModel], loc: tuple) -> Any:
    """The ``FieldInfo`` of the last element of ``loc`` (None if ``loc`` ends inside a dict/list)."""
    owner = _model_at(model, loc)
    if owner is None or not loc or not isinstance(loc[-1], str):
        return None
    return owner.model_fields.get(loc[-1])


def _accepts(model: type[BaseModel], loc: tuple) -> str | None:
    """What the field at ``loc`` accepts, in user terms (its ``json_schema_extra['accepts']``)."""
    info = _field_info(model, loc)
    extra = getattr(info, "json_schema_extra", None)
    accepts = extra.get("accepts") if isinstance(extra, dict) else None
    return accepts() if callable(accepts) else accepts


def _section_fields(model: type[BaseModel], loc: tuple) -> list[str]:
    """The field names of the model expected at ``loc`` itself (empty if not a model)."""
    owner = _model_at(model, (*loc, ""))
    return list(owner.model_fields) if owner is not None else []


#: pydantic's wording -> the user's (YAML: mappings and lists, not dictionaries and tuples)
#: pydantic's error kinds of a value of the right type outside its range
_RANGE_KINDS = {"greater_than", "greater_than_equal", "less_than", "less_than_equal", "finite_number"}

_WORDS = (
    ("Input should be ", "must be "),
    ("a valid dictionary", "a mapping"),
    ("a valid tuple", "a list"),
    ("a valid list", "a list"),
    ("a valid string", "text (a string)"),
    ("a valid boolean", "true or false"),
    ("a valid number", "a number"),
    ("a valid integer", "an integer"),
)


def _user_words(msg: str) -> str:
    for lead in ("Value error, ", "Assertion failed, "):
        if msg.startswith(lead):
            msg = msg[len(lead) :]
    for old, new in _WORDS:
        msg = msg.replace(old, new)
    return msg


def format_validation_error(
    exc: ValidationError,
    model: type[BaseModel],
    source: str,
    prefix: tuple = (),
    error_class: type[InputError] = InputError,
) -> InputError:
    """One :class:`InputError` (or ``error_class``) from the first error of a pydantic
    ``ValidationError``.

    An unknown field is reported first, with the nearest valid name (difflib) and the list of
    valid ones; a wrong type says what the field accepts (its ``accepts``, or the fields of the
    section expected).
    """
    errors = exc.errors()
    # an unknown field (a typo) explains more than the "missing" it causes
    first = next((e for e in errors if e["type"] == "extra_forbidden"), errors[0])
    loc = tuple(first["loc"])
    # errors of tagged unions / before-validators may carry the type name in the location
    loc = tuple(p for p in loc if not (isinstance(p, str) and _TYPE_TAG.match(p)))
    field = _fmt_loc(prefix + loc)
    kind = first["type"]
    if kind == "extra_forbidden":
        owner = _model_at(model, loc)
        valid = sorted(owner.model_fields) if owner is not None else []
        name = str(loc[-1]) if loc else "?"
        near = difflib.get_close_matches(name, valid, n=1, cutoff=0.5)
        hint = f"; did you mean {near[0]!r}?" if near else ""
        allowed = f" (allowed: {', '.join(valid)})" if valid else ""
        return error_class(f"unknown field {name!r}{hint}{allowed}", source=source, field=field)
    if kind == "missing":
        return error_class("required field is missing", source=source, field=field)
    given = _given(first.get("input"))
    if kind in _RANGE_KINDS:  # a field that says what it accepts says so here too (1e-12, not 0.000000000001)
        accepts = _accepts(model, loc)
        if accepts:
            return error_class(f"got {given}; must be {accepts}", source=source, field=field)
    if kind.endswith("_type") or kind == "none_required":
        accepts = _accepts(model, loc)
        if accepts:
            return error_class(f"got {given}; must be {accepts}", source=source, field=field)
        if kind in ("model_type", "model_attributes_type"):
            fields = _section_fields(model, loc)
            what = f"a mapping with the fields {', '.join(fields)}" if fields else "a mapping"
            return error_class(f"got {given}; must be {what}", source=source, field=field)
    return error_class(f"got {given}; {_user_words(str(first['msg']))}", source=source, field=field)
