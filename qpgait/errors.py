"""Exception hierarchy of qpgait.

Every error raised on purpose by the library derives from :class:`QpgaitError`; the CLI turns
:class:`InputError` (bad user input: files, fields, values) into a one-line message and exit
status 2. Errors carry their evidence as attributes so that callers can inspect what went wrong.
"""

from __future__ import annotations

from typing import Any


class QpgaitError(Exception):
    """Base class of all qpgait errors."""


class InputError(QpgaitError, ValueError):
    """Bad user input: a file, a field or a value that is not allowed.

    Args:
        message: one line saying what was given and what is allowed.
        source: file or object the input came from (optional, prefixed to the message).
        field: dotted name of the offending field (optional).
    """

    def __init__(self, message: str, *, source: str | None = None, field: str | None = None):
        self.source = source
        self.field = field
        self.message = message
        prefix = ""
        if source:
            prefix += f"{source}: "
        if field:
            prefix += f"{field}: "
        super().__init__(prefix + message)


def as_option(exc: InputError) -> InputError:
    """``exc`` (raised for a settings field such as ``stiffness_bound``) named by the command-line
    option that set it (``--stiffness-bound``), for a CLI that passed the option straight through."""
    if not exc.field or exc.field.startswith("-"):
        return exc
    named = type(exc)(exc.message, source=exc.source, field="--" + exc.field.replace("_", "-"))
    named.__cause__ = exc.__cause__
    return named


class ParameterError(InputError):
    """A numerical parameter out of its allowed range (non-positive duration, NaN, ...)."""


class RobotSpecError(InputError):
    """A robot spec names a joint, frame or file that does not exist, or is malformed."""


class UnknownNameError(InputError):
    """An unknown robot, solver, task or backend name; the message lists the valid ones."""


class SolverError(QpgaitError):
    """An IK update failed (infeasible or failed QP, singular system).

    Attributes:
        problem: the problem object that was being solved (inspectable), or None.
        output: raw solver output or status, or None.
        tasks: names of the tasks whose error could not be reduced, if known.
    """

    def __init__(
        self,
        message: str,
        *,
        problem: Any = None,
        output: Any = None,
        tasks: list[str] | None = None,
    ):
        super().__init__(message)
        self.problem = problem
        self.output = output
        self.tasks = list(tasks or [])


def check_finite(name: str, value: Any, *, source: str | None = None) -> None:
    """Raise :class:`ParameterError` if ``value`` (scalar or array) holds NaN or infinity."""
    import numpy as np

    if isinstance(value, (str, bytes, bool)) or value is None:
        raise ParameterError(f"got {value!r}; must be a finite number", source=source, field=name)
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        text = repr(value)
        text = text if len(text) <= 60 else text[:57] + "..."
        raise ParameterError(f"got {text}; must be a number (or an array of numbers)", source=source,
                             field=name) from None
    if not np.all(np.isfinite(arr)):
        raise ParameterError(
            f"got {value!r}; must be a finite number (no NaN or infinity)",
            source=source,
            field=name,
        )


def check_positive(
    name: str, value: float, *, source: str | None = None, allow_zero: bool = False
) -> None:
    """Raise :class:`ParameterError` unless ``value`` is finite and > 0 (or >= 0)."""
    check_finite(name, value, source=source)
    if value < 0 or (value == 0 and not allow_zero):
        allowed = ">= 0" if allow_zero else "> 0"
        raise ParameterError(f"got {value!r}; must be {allowed}", source=source, field=name)
