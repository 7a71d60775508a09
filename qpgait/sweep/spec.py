"""A sweep file read, checked and expanded: :func:`load_sweep` → :class:`SweepSpec`.

Everything that can be checked before a point runs is checked here, so that a mistaken sweep
fails at once (one :class:`~qpgait.errors.InputError` line, exit status 2) instead of filling a
table with errors: the sweep schema, the axis names, the base scenario, every point's scenario
(the scenario schema and its bounds, :mod:`qpgait.limits`), the solver names, the metric names,
and the first point's robot, task stack and plan (:func:`qpgait.scenario.prepare_run`).
"""

from __future__ import annotations

import difflib
import hashlib
import json
import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from qpgait.errors import InputError
from qpgait.sweep.metrics import DEFAULT_METRICS, DEFAULT_SIM_METRICS, METRICS, check_metric_names
from qpgait.sweep.points import Point, apply_params, expand_points, materialize_paths
from qpgait.sweep.schema import UNSWEPT, Bounds, Objective, SweepFile

log = logging.getLogger(__name__)

__all__ = ["SweepSpec", "load_sweep", "parse_sweep"]

DEFAULT_OBJECTIVE = Objective(maximize="zmp_margin_single_support_min_m")
DEFAULT_PARETO = ("speed_m_s", "zmp_margin_single_support_min_m")


@dataclass
class SweepSpec:
    """A checked, expanded sweep.

    Attributes:
        file: the validated sweep file.
        source: the sweep file as the user named it (for messages).
        path: the sweep file (None when built in memory).
        name: the sweep's name.
        base_doc: the base scenario's document, short forms expanded along the axes' paths.
        base_path: the file relative paths of the base scenario are resolved against.
        base_label: the base scenario as named (for messages and the best point's YAML).
        points: every point, in order.
        metrics: the metrics kept (objective, constraints and Pareto metrics included).
        constraints: metric -> bounds a feasible point meets.
        objective: the best point's metric and goal.
        pareto: the two metrics of the Pareto front.
        param_types: axis -> ``bool``, ``int``, ``float`` or ``str`` (the column types).
        fingerprint: hash of everything that changes the points' results (for ``--resume``).
    """

    file: SweepFile
    source: str
    path: Path | None
    name: str
    base_doc: dict[str, Any]
    base_path: Path | None
    base_label: str
    points: list[Point]
    metrics: list[str]
    constraints: dict[str, Bounds]
    objective: Objective
    pareto: tuple[str, str]
    param_types: dict[str, str] = field(default_factory=dict)
    fingerprint: str = ""

    @property
    def axes(self) -> list[str]:
        """The axis names, in order."""
        return list(self.file.axes)

    def point_document(self, point: Point) -> dict[str, Any]:
        """The scenario document of ``point`` (named ``<sweep>-<index>``)."""
        doc = apply_params(self.base_doc, point.params)
        doc["name"] = f"{self.name}-{point.index}"
        return doc

    def point_label(self, point: Point) -> str:
        """How messages name ``point``."""
        return f"{self.source}: point {point.index}"


def _format(exc: ValidationError, source: str) -> InputError:
    from qpgait.messages import format_validation_error

    class _Ordered:  # an unknown field (a typo) explains more than the "missing" it causes
        def errors(self) -> list:
            return sorted(exc.errors(), key=lambda e: e["type"] != "extra_forbidden")

    err = format_validation_error(_Ordered(), SweepFile, source)  # type: ignore[arg-type]
    text = str(err).replace("<document>: got a mapping; ", "").replace(": got a mapping; ", ": ")
    return InputError(text)


def _column_type(values: list[Any]) -> str:
    if all(isinstance(v, bool) for v in values):
        return "bool"
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return "int"
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return "float"
    return "str"


def _base_scenario(file: SweepFile, path: Path | None, source: str) -> tuple[dict, Path | None, str]:
    from qpgait.yamlio import load_yaml_file

    if isinstance(file.scenario, dict):
        return dict(file.scenario), path, f"{source}: scenario"
    p = Path(file.scenario).expanduser()
    here = path.parent if path is not None else Path.cwd()
    candidates = [p] if p.is_absolute() else [here / p, p]
    found = next((c for c in candidates if c.is_file()), None)
    if found is None:
        raise InputError(
            f"base scenario {file.scenario!r} not found (relative paths are tried next to the "
            "sweep file, then from the current directory)",
            source=source,
            field="scenario",
        )
    doc = load_yaml_file(found, what="scenario file")
    if not isinstance(doc, dict):
        raise InputError("a scenario must be a mapping of fields", source=str(found))
    return doc, found.resolve(), file.scenario


def _check_axis_names(file: SweepFile, source: str) -> None:
    from qpgait.scenario.schema import Scenario

    fields = [f for f in Scenario.model_fields if f not in UNSWEPT]
    for name in file.axes:
        parts = name.split(".")
        if any(not p for p in parts):
            raise InputError(f"axis {name!r}: not a dotted field name", source=source, field="axes")
        if parts[0] in UNSWEPT:
            raise InputError(
                f"axis {name!r}: {parts[0]} names or places a run; it is not swept "
                f"(sweepable: {', '.join(fields)})",
                source=source,
                field="axes",
            )
        if parts[0] not in fields:
            near = difflib.get_close_matches(parts[0], fields, n=1, cutoff=0.5)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            raise InputError(
                f"axis {name!r}: {parts[0]!r} is not a scenario field{hint} (fields: {', '.join(fields)})",
                source=source,
                field="axes",
            )
    names = list(file.axes)
    for a in names:
        for b in names:
            if a != b and b.startswith(a + "."):
                raise InputError(
                    f"axes {a!r} and {b!r} overlap (one sets a part of the other)",
                    source=source,
                    field="axes",
                )


def _kept_metrics(
    file: SweepFile, objective: Objective, constraints: dict, pareto: tuple, source: str
) -> list:
    if file.metrics == "all":
        kept = [m for m, spec in METRICS.items() if file.simulate or not spec.sim]
    elif file.metrics is None:
        kept = list(DEFAULT_METRICS) + (list(DEFAULT_SIM_METRICS) if file.simulate else [])
    else:
        check_metric_names(file.metrics, simulate=file.simulate, source=source, field="metrics")
        kept = list(dict.fromkeys(file.metrics))
    check_metric_names([objective.metric], simulate=file.simulate, source=source, field="objective")
    check_metric_names(list(constraints), simulate=file.simulate, source=source, field="constraints")
    check_metric_names(list(pareto), simulate=file.simulate, source=source, field="pareto")
    for name, c in constraints.items():
        boolean = METRICS[name].dtype == "bool"
        if boolean != (c.equals is not None):
            want = "true or false" if boolean else "{min: X, max: Y}"
            raise InputError(
                f"{name} is a {METRICS[name].dtype}: give {want}", source=source, field=f"constraints.{name}"
            )
    for name in (objective.metric, *pareto):
        if METRICS[name].dtype == "bool":
            raise InputError(
                f"{name} is a boolean; an objective or a Pareto metric must be a number",
                source=source,
                field="objective" if name == objective.metric else "pareto",
            )
    extra = [objective.metric, *constraints, *pareto]
    return kept + [m for m in dict.fromkeys(extra) if m not in kept]


def parse_sweep(
    doc: Any, source: str = "<sweep>", path: Path | None = None, *, check_first: bool = True
) -> SweepSpec:
    """Validate and expand a sweep document (already parsed from YAML); see the module docstring.

    Args:
        doc: the mapping.
        source: name used in messages (the file).
        path: the sweep file (relative paths are resolved against its directory).
        check_first: also prepare the first point's run (robot, tasks, plan), so that a wrong robot
            or task stack fails here rather than in every point.

    Raises:
        InputError: the first problem found, as one line.
    """
    from qpgait.ik import available_solvers
    from qpgait.scenario.schema import parse_scenario

    if not isinstance(doc, dict):
        kind = "an empty document" if doc is None else f"a {type(doc).__name__}"
        raise InputError(f"a sweep file must be a mapping (scenario, axes, ...), got {kind}", source=source)
    try:
        file = SweepFile.model_validate(doc)
    except ValidationError as exc:
        raise _format(exc, source) from None
    _check_axis_names(file, source)
    objective = file.objective or DEFAULT_OBJECTIVE
    if file.constraints is not None:
        constraints = dict(file.constraints)
    else:
        constraints = {"ok": Bounds(equals=True)}
        if file.simulate:
            constraints["upright"] = Bounds(equals=True)
    pareto = tuple(file.pareto) if file.pareto is not None else DEFAULT_PARETO
    metrics = _kept_metrics(file, objective, constraints, pareto, source)
    if file.simulate:
        from qpgait.sim import require_mujoco

        try:
            require_mujoco()
        except InputError as exc:
            raise InputError(f"simulate: true: {exc}", source=source) from None
    name = file.name or (path.stem if path is not None else "sweep")
    base, base_path, base_label = _base_scenario(file, path, source)
    base_dir = base_path.parent if base_path is not None else Path.cwd()
    base = materialize_paths(base, list(file.axes), base_dir, source)
    points = expand_points(
        file.axes, samples=file.samples, sampling=file.sampling, seed=file.seed, source=source
    )
    spec = SweepSpec(
        file=file,
        source=source,
        path=path.resolve() if path is not None else None,
        name=name,
        base_doc=base,
        base_path=base_path,
        base_label=base_label,
        points=points,
        metrics=metrics,
        constraints=constraints,
        objective=objective,
        pareto=pareto,  # type: ignore[arg-type]
    )
    solvers = set(available_solvers())
    for point in points:  # every point's scenario, by the scenario schema and its bounds
        label = spec.point_label(point)
        scenario = parse_scenario(spec.point_document(point), source=label, path=base_path)
        if scenario.solver.name not in solvers:
            near = difflib.get_close_matches(scenario.solver.name, sorted(solvers), n=1)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            raise InputError(
                f"got {scenario.solver.name!r}; unknown solver{hint} (available: "
                f"{', '.join(sorted(solvers))})",
                source=label,
                field="solver.name",
            )
    if check_first and points:
        from qpgait.scenario import prepare_run

        first = points[0]
        prepare_run(
            parse_scenario(spec.point_document(first), spec.point_label(first), base_path),
            max_steps=file.max_steps,
        )
    spec.param_types = {a: _column_type([p.params[a] for p in points]) for a in file.axes}
    key = {
        "base": base,
        "axes": {k: a.model_dump(exclude_none=True) for k, a in file.axes.items()},
        "samples": file.samples,
        "sampling": file.sampling,
        "seed": file.seed,
        "max_steps": file.max_steps,
        "simulate": file.simulate,
        "metrics": metrics,
    }
    spec.fingerprint = hashlib.sha1(json.dumps(key, sort_keys=True, default=str).encode()).hexdigest()[:16]
    log.info("sweep %s: %d points over %d axes", name, len(points), len(file.axes))
    return spec


def load_sweep(path: str | Path, *, check_first: bool = True) -> SweepSpec:
    """Read, validate and expand a sweep YAML file (see :func:`parse_sweep`).

    Raises:
        InputError: a missing file, a YAML problem, or anything :func:`parse_sweep` refuses.
    """
    from qpgait.yamlio import load_yaml_file

    p = Path(path)
    return parse_sweep(load_yaml_file(p, what="sweep file"), source=str(p), path=p, check_first=check_first)
