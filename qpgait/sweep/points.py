"""The points of a sweep: axes expanded (grid × draws), applied to the base scenario document.

Enumerated axes (a list, ``range``, ``linspace``) form a grid, in the order the axes are written
(the last axis varies fastest). Sampled axes (``uniform``, ``loguniform``, ``integers``,
``choice``) are drawn ``samples`` times *jointly* — a Latin hypercube (each axis's unit interval cut
into ``samples`` strata, one draw in each, strata shuffled per axis) or plain random — from one
``numpy.random.Generator(PCG64(seed))``, and every draw is crossed with every grid cell. The same
file and seed always give the same points, in the same order.

A point is identified by its values (:func:`point_id`: a hash of them), so ``--resume`` matches the
rows already written to the points still to run whatever their order.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from qpgait.errors import InputError
from qpgait.scenario.schema import AUTO_STACK, auto_stack
from qpgait.sweep.schema import MAX_POINTS, AxisSpec, range_count

__all__ = ["Point", "apply_params", "axis_values", "expand_points", "materialize_paths", "point_id"]


@dataclass(frozen=True)
class Point:
    """One point of a sweep.

    Attributes:
        index: position in the sweep's expansion order (0-based).
        point_id: stable identifier of its values (12 hex digits).
        params: axis name -> value.
    """

    index: int
    point_id: str
    params: dict[str, Any]


def point_id(params: dict[str, Any]) -> str:
    """A stable 12-hex-digit identifier of a point's values (independent of the axes' order)."""
    text = json.dumps(params, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha1(text.encode()).hexdigest()[:12]


def _clean(v: float, digits: int | None) -> float:
    """A generated float without the binary noise of repeated additions (12 significant
    digits), or rounded to ``digits`` decimals."""
    if digits is not None:
        return round(float(v), digits)
    return float(f"{float(v):.12g}")


def axis_values(axis: AxisSpec) -> list[Any]:
    """The values of an enumerated axis (list, ``range``, ``linspace``), in order."""
    kind = axis.kind
    if kind == "values":
        return list(axis.values)
    if kind == "range":
        start, stop, step = axis.range
        n = range_count(start, stop, step)
        vals = [_clean(_nth(start, step, i), axis.digits) for i in range(n)]
        if all(float(v).is_integer() for v in (start, stop, step)) and axis.digits is None:
            return [int(v) for v in vals]
        return vals
    if kind == "linspace":
        start, stop, n = axis.linspace
        if n == 1:
            return [_clean(start, axis.digits)]
        return [_clean(_between(start, stop, i / (n - 1)), axis.digits) for i in range(n)]
    raise ValueError(f"axis of kind {kind!r} is sampled, not enumerated")


def _unit_draws(n: int, d: int, method: str, seed: int) -> np.ndarray:
    """``n`` points in the unit cube ``[0, 1)^d``: Latin hypercube or plain random."""
    rng = np.random.Generator(np.random.PCG64(seed))
    if method == "random":
        return rng.random((n, d))
    u = np.empty((n, d))
    for j in range(d):
        u[:, j] = (rng.permutation(n) + rng.random(n)) / n
    return u


def _nth(start: float, step: float, i: int) -> float:
    """``start + i step``; where ``i step`` overflows (a range spanning ±1e308), halved and doubled."""
    v = start + i * step
    return v if math.isfinite(v) else 2.0 * (0.5 * start + i * (0.5 * step))


def _between(lo: float, hi: float, f: float) -> float:
    """``lo + f (hi - lo)`` for f in [0, 1]; where ``hi - lo`` overflows (±1e308), each end weighted."""
    v = lo + f * (hi - lo)
    return float(v) if math.isfinite(v) else float(lo * (1.0 - f) + hi * f)


def _from_unit(axis: AxisSpec, u: float) -> Any:
    kind = axis.kind
    if kind == "uniform":
        lo, hi = axis.uniform
        v = _between(lo, hi, u)
        return _clean(v, axis.digits) if axis.digits is not None else v
    if kind == "loguniform":
        lo, hi = axis.loguniform
        v = math.exp(math.log(lo) + u * (math.log(hi) - math.log(lo)))
        return _clean(v, axis.digits) if axis.digits is not None else float(v)
    if kind == "integers":
        lo, hi = axis.integers
        return int(min(hi, lo + math.floor(u * (hi - lo + 1))))
    if kind == "choice":
        return axis.choice[min(len(axis.choice) - 1, int(u * len(axis.choice)))]
    raise ValueError(f"axis of kind {kind!r} is enumerated, not sampled")


def expand_points(
    axes: dict[str, AxisSpec],
    *,
    samples: int | None = None,
    sampling: str = "lhs",
    seed: int = 0,
    source: str = "<sweep>",
) -> list[Point]:
    """Every point of a sweep (see the module docstring).

    Raises:
        InputError: more than :data:`~qpgait.sweep.schema.MAX_POINTS` points, or two points with
            the same values (an axis listing a value twice).
    """
    grid_names = [k for k, a in axes.items() if not a.sampled]
    drawn_names = [k for k, a in axes.items() if a.sampled]
    grid_values = [axis_values(axes[k]) for k in grid_names]
    n_grid = math.prod(len(v) for v in grid_values)
    n_draws = samples if drawn_names else 1
    total = n_grid * (n_draws or 1)
    if total > MAX_POINTS:
        raise InputError(
            f"{total} points ({' x '.join(str(len(v)) for v in grid_values) or '1'} grid"
            f"{f' x {n_draws} samples' if drawn_names else ''}); at most {MAX_POINTS} "
            "(the points, their checks and their rows are kept in memory; split the sweep)",
            source=source,
            field="axes",
        )
    draws: list[dict[str, Any]] = [{}]
    if drawn_names:
        u = _unit_draws(int(n_draws), len(drawn_names), sampling, seed)
        draws = [
            {name: _from_unit(axes[name], float(u[i, j])) for j, name in enumerate(drawn_names)}
            for i in range(u.shape[0])
        ]
    points: list[Point] = []
    seen: dict[str, int] = {}
    order = list(axes)
    for cell in itertools.product(*grid_values):
        for draw in draws:
            values = dict(zip(grid_names, cell))
            values.update(draw)
            params = {k: values[k] for k in order}
            pid = point_id(params)
            if pid in seen:
                raise InputError(
                    f"points {seen[pid]} and {len(points)} have the same values ({_short(params)}); "
                    "an axis lists a value twice",
                    source=source,
                    field="axes",
                )
            seen[pid] = len(points)
            points.append(Point(len(points), pid, params))
    return points


def _short(params: dict[str, Any], limit: int = 200) -> str:
    text = ", ".join(f"{k}={v!r}" for k, v in params.items())
    return text if len(text) <= limit else text[: limit - 3] + "..."


# ----------------------------------------------------------------------------- documents
def _tasks_document(value: str, base_dir: Path, source: str) -> dict[str, Any]:
    """The mapping of a task stack named in a scenario (``tasks: fjacobian`` or a path)."""
    from qpgait.ik.stack import TASKS_DIR
    from qpgait.yamlio import load_yaml_file

    p = Path(value).expanduser()
    candidates = []
    if not p.suffix:
        candidates.append(TASKS_DIR / f"{value}.yaml")
    else:
        candidates += [p] if p.is_absolute() else [base_dir / p, p, TASKS_DIR / p.name]
    for c in candidates:
        if c.is_file():
            doc = load_yaml_file(c, what="task stack")
            if not isinstance(doc, dict):
                raise InputError("a task stack must be a mapping", source=str(c))
            return doc
    raise InputError(
        f"task stack {value!r} not found (an axis sets one of its fields)", source=source, field="tasks"
    )


def _robot_name(doc: dict[str, Any]) -> str:
    """The scenario document's robot name (``robot: NAME`` or ``robot: {name: NAME}``)."""
    robot = doc.get("robot")
    return str(robot.get("name", "")) if isinstance(robot, dict) else str(robot or "")


def materialize_paths(doc: dict[str, Any], paths: list[str], base_dir: Path, source: str) -> dict[str, Any]:
    """A copy of the scenario document in which every axis path leads through mappings.

    Short forms on the way are expanded: ``robot: g1`` → ``{name: g1}``, ``solver: qp`` →
    ``{name: qp}``, ``output: DIR`` → ``{dir: DIR}``, and ``tasks: NAME`` (or a path) → the task
    stack's own mapping, so that ``tasks.tasks.com.weight`` or ``tasks.jacobian`` can be swept;
    ``tasks: auto`` or no ``tasks`` → the mapping of the stack ``auto`` stands for on the robot.

    Raises:
        InputError: a path that goes through a value that is neither a mapping nor a short form.
    """
    doc = copy.deepcopy(doc)
    for path in paths:
        parts = path.split(".")
        node: Any = doc
        for depth, part in enumerate(parts[:-1]):
            child = node.get(part) if isinstance(node, dict) else None
            if depth == 0 and part == "tasks" and (child is None or child == AUTO_STACK):
                # the stack the scenario would walk with (tasks: auto, the default), as a mapping
                child = node[part] = _tasks_document(auto_stack(_robot_name(doc)), base_dir, source)
            elif child is None:
                child = node[part] = {}
            elif isinstance(child, str) and depth == 0 and part in ("robot", "solver"):
                child = node[part] = {"name": child}
            elif isinstance(child, str) and depth == 0 and part == "output":
                child = node[part] = {"dir": child}
            elif isinstance(child, str) and depth == 0 and part == "tasks":
                child = node[part] = _tasks_document(child, base_dir, source)
            elif not isinstance(child, dict):
                where = ".".join(parts[: depth + 1])
                raise InputError(
                    f"axis {path!r}: the scenario's {where} is {child!r}, not a mapping of fields",
                    source=source,
                    field=f"axes.{path}",
                )
            node = child
    return doc


def apply_params(doc: dict[str, Any], params: dict[str, Any]) -> dict[str, Any]:
    """A copy of ``doc`` (from :func:`materialize_paths`) with each dotted field set to its value."""
    out = copy.deepcopy(doc)
    for path, value in params.items():
        parts = path.split(".")
        node = out
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        node[parts[-1]] = copy.deepcopy(value)
    return out
