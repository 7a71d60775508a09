"""The scenario file format: validated pydantic models (unknown fields are errors).

A scenario says which robot walks which gait, with which IK tasks, solver and tolerance::

    robot: paper24                 # built-in name or robot spec path, or {name: ..., limits: ...}
    gait: {steps: 9, step_length: -0.05, lift: 0.02}
    com: {z_c: from_home}
    tasks: auto                    # fjacobian on paper24, humanoid elsewhere; or a stack, path, mapping
    solver: qp                     # or {name: rdls, options: {alpha0: 1.0e-3}}
    tolerance_mm: 0.2

Units are SI (m, s, rad) except ``tolerance_mm`` [mm], the one field given at the user's scale.
:func:`load_scenario` turns every problem into one :class:`~qpgait.errors.InputError` line naming
the file, the field, the given value and what is allowed.
"""

from __future__ import annotations

import logging
import math
from functools import partial
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    PrivateAttr,
    StrictBool,
    StrictInt,
    ValidationError,
    field_validator,
)

from qpgait.errors import InputError
from qpgait.limits import SIZES, check_range
from qpgait.messages import format_validation_error
from qpgait.scenario.stacks import check_stack_doc, shipped_stacks, with_base

log = logging.getLogger(__name__)

__all__ = [
    "BalanceSection",
    "ComSection",
    "FootholdEntry",
    "GaitSection",
    "OutputSection",
    "RobotSection",
    "Scenario",
    "SolverSection",
    "load_scenario",
    "parse_scenario",
]

FROM_HOME = "from_home"

#: A finite float (ints accepted, strings, booleans, NaN and infinity rejected).
Real = Annotated[float, Field(strict=True, allow_inf_nan=False)]
PositiveReal = Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0)]
NonNegativeReal = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0)]


def _bounded(name: str) -> Any:
    """A finite float inside :data:`qpgait.limits.RANGES` ``[name]`` (the message says the range
    and why it is bounded)."""
    check = AfterValidator(partial(check_range, name))
    return Annotated[float, Field(strict=True, allow_inf_nan=False), check]


def _bounded_int(name: str, low: int) -> Any:
    """An integer from ``low`` to :data:`qpgait.limits.SIZES` ``[name]`` (message: bound and why)."""
    high, why = SIZES[name]

    def check(v: int) -> int:
        if not low <= v <= high:
            raise ValueError(f"must be an integer from {low} to {high} ({why})")
        return v

    return Annotated[int, Field(strict=True), AfterValidator(check)]


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _in_range(value: Any, name: str) -> Any:
    """``from_home`` as is; a number checked against :data:`qpgait.limits.RANGES` ``[name]``."""
    return value if value == FROM_HOME else check_range(name, value)


def _from_home_or_number(value: Any, field: str, unit: str, positive: bool) -> Any:
    """Accept ``from_home`` or a finite number (> 0 if ``positive``); explain otherwise."""
    if value == FROM_HOME:
        return value
    bad = isinstance(value, bool) or not isinstance(value, (int, float))
    if not bad:
        bad = not math.isfinite(value) or (positive and value <= 0)
    if bad:
        allowed = "a number > 0" if positive else "a finite number"
        raise ValueError(f"must be 'from_home' or {allowed} [{unit}] (field {field})")
    return float(value)


def _robot_accepts() -> str:
    from qpgait.robot import builtin_robot_names

    return (f"a built-in robot name ({', '.join(builtin_robot_names())}), the path of a robot spec "
            ".yaml, or a mapping with the fields name and limits")


def _solver_name_accepts() -> str:
    from qpgait.ik.registry import available_solvers

    return f"a solver name ({', '.join(available_solvers())})"


def _solver_accepts() -> str:
    return f"{_solver_name_accepts()} or a mapping with the fields name and options"


#: ``tasks: auto`` (the default): the chapter's stack on the chapter's robot, ``humanoid`` on any other
AUTO_STACK = "auto"


def auto_stack(robot_name: str) -> str:
    """The stack ``tasks: auto`` stands for: ``fjacobian`` (the chapter's tasks and weights) on
    ``paper24``, ``humanoid`` (light, unchecked hand and head tasks) on every other robot — on a big
    robot the chapter's weight-1 hands and head make joints chatter (docs/guide.md, *Task stacks*)."""
    return "fjacobian" if robot_name == "paper24" else "humanoid"


def _tasks_accepts() -> str:
    return (f"auto, a shipped task stack name ({', '.join(shipped_stacks())}), the path of a task stack "
            ".yaml, or an inline stack: a mapping with the fields jacobian, regularization, tasks, frames")


def _accepts(text: Any) -> Any:
    """``json_schema_extra`` saying what a field accepts, for messages (see :mod:`.messages`)."""
    return {"accepts": text}


class RobotSection(_Section):
    """The robot and optional joint-limit overrides.

    Attributes:
        name: built-in robot (``paper24``, ``talos``, ``g1``) or the path of a robot spec YAML
            (relative paths are tried next to the scenario file first).
        limits: ``{joint: [lower, upper]}`` [rad] replacing the URDF limits of some joints.
    """

    name: str = Field(min_length=1, json_schema_extra=_accepts(
        "a built-in robot name or the path of a robot spec .yaml (text)"))
    limits: dict[str, tuple[_bounded("joint_limit"), _bounded("joint_limit")]] = Field(
        default_factory=dict, json_schema_extra=_accepts("a mapping of joint: [lower, upper] [rad]"))

    @field_validator("limits")
    @classmethod
    def _ordered(cls, limits: dict[str, tuple[float, float]]) -> dict[str, tuple[float, float]]:
        for joint, (lo, hi) in limits.items():
            if not lo < hi:
                raise ValueError(f"limits of {joint!r} must satisfy lower < upper, got [{lo}, {hi}]")
        return limits


class FootholdEntry(_Section):
    """A landing foothold of one step (sole frame on the ground z = 0).

    Attributes:
        side: ``left`` or ``right`` (sides alternate, starting with ``gait.first_swing``).
        x, y: position [m]; yaw: heading [rad].
    """

    side: Literal["left", "right"]
    x: _bounded("position")
    y: _bounded("position")
    yaw: _bounded("yaw") = 0.0


class GaitSection(_Section):
    """Footsteps, timing and knots (see :class:`qpgait.gait.GaitParameters`).

    Attributes:
        steps: number of steps (first and last are half steps).
        step_length: signed advance per step [m] (negative walks backwards in x).
        step_width: lateral distance of the feet [m], or ``from_home`` (the home posture's feet).
        lift: swing apex height [m].
        single_support, double_support: durations [s].
        knots_per_step: IK knots per step; hold_knots: stationary knots at each end of a step.
        tension: normalised tension σh of the swing spline [-].
        yaw_per_step: heading change per step [rad] (turning walks).
        first_swing: side that swings first.
        start_standing, end_standing: standing time before / after the steps [s].
        footholds: optional explicit landing footholds, one per step.
        swing_timing: ``clearance`` (the default: the sole leaves and approaches the floor steeply,
            velocity and acceleration zero at lift-off and touch-down; docs/gait.md §5),
            ``smooth`` (velocity and acceleration zero at both ends, but slow off the floor) or
            ``linear`` (the chapter's: the spline in plain time).
        clearance: ``clearance`` timing: height the swing sole keeps in mid-swing [m], below
            ``lift``; None (the default): 0.0085 × the robot's leg length, at least 5 mm
            (at most half the lift).
        clearance_phase: ``clearance`` timing: the sole is at least ``clearance`` high from this
            fraction of the single support after lift-off to the same before touch-down.
        standing_knots: also solve knots while standing, so the run starts at home at rest.
    """

    steps: _bounded_int("steps", 1) = 9
    step_length: _bounded("step_length") = -0.05
    step_width: PositiveReal | Literal["from_home"] = FROM_HOME
    lift: _bounded("lift") = 0.02
    single_support: _bounded("single_support") = 0.42
    double_support: _bounded("double_support") = 0.12
    knots_per_step: _bounded_int("knots_per_step", 3) = 27
    hold_knots: StrictInt = Field(3, ge=0)
    tension: _bounded("tension") = 2.0
    yaw_per_step: Real = Field(0.0, gt=-math.pi / 2, lt=math.pi / 2)
    first_swing: Literal["left", "right"] = "right"
    start_standing: _bounded("standing") = 1.0
    end_standing: _bounded("standing") = 1.0
    footholds: list[FootholdEntry] | None = Field(None, max_length=SIZES["footholds"][0])
    swing_timing: Literal["clearance", "smooth", "linear"] = "clearance"
    clearance: PositiveReal | None = None
    clearance_phase: Real = Field(0.075, gt=0.0, lt=0.25)
    standing_knots: StrictBool = True

    @field_validator("step_width", mode="before")
    @classmethod
    def _width(cls, v: Any) -> Any:
        return _in_range(_from_home_or_number(v, "step_width", "m", positive=True), "step_width")


class PreviewWeights(_Section):
    """Preview-control cost weights.

    Attributes:
        zmp: weight Qe of the squared ZMP error [1/m²].
        jerk: weight R of the squared jerk increment [s⁶/m²].
    """

    zmp: _bounded("zmp_weight") = 1.0
    jerk: _bounded("jerk_weight") = 1e-6


class ComSection(_Section):
    """Centre of mass by ZMP preview control (cart-table model).

    Attributes:
        z_c: CoM height above the soles [m], or ``from_home`` (the home posture's CoM height).
        offset: ``[x, y]`` CoM offset from the feet midpoint [m], or ``from_home``.
        dt: preview-control sample period [s].
        horizon: preview horizon [s].
        g: gravity [m/s²].
        weights: ZMP-error and jerk weights.
        mode: ``balanced`` (the ZMP reference starts and ends at the home CoM; the CoM commanded
            is the preview control's) or ``shifted`` (the chapter-era plan: the offset added to
            every CoM knot, which moves the real ZMP by it).
    """

    z_c: PositiveReal | Literal["from_home"] = FROM_HOME
    offset: tuple[Real, Real] | Literal["from_home"] = FROM_HOME
    dt: _bounded("dt") = 0.005
    horizon: _bounded("horizon") = 1.6
    g: _bounded("g") = 9.81
    weights: PreviewWeights = Field(default_factory=PreviewWeights)
    mode: Literal["balanced", "shifted"] = "balanced"

    @field_validator("z_c", mode="before")
    @classmethod
    def _zc(cls, v: Any) -> Any:
        return _in_range(_from_home_or_number(v, "z_c", "m", positive=True), "z_c")

    @field_validator("offset", mode="before")
    @classmethod
    def _offset(cls, v: Any) -> Any:
        if v == FROM_HOME:
            return v
        ok = isinstance(v, (list, tuple)) and len(v) == 2
        ok = ok and all(
            isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in v
        )
        if not ok:
            raise ValueError("must be 'from_home' or [x, y], two finite numbers [m]")
        return tuple(_in_range(float(x), "offset") for x in v)


class BalanceSection(_Section):
    """Whole-body balance: analysis of every run, Kajita's second preview stage, velocity limits.

    Attributes:
        analyse: compute the multibody ZMP, support margins, contact forces and joint
            velocity/torque ratios of the solved walk (summary.json, balance.csv, a figure).
        second_stage: correct the CoM by a second preview controller fed with the multibody ZMP
            error, and re-solve (needs ``analyse``).
        passes: at most this many second-stage corrections.
        target_mm: stop correcting once the largest ZMP error is under this [mm].
        velocity_limits: the URDF's joint velocity limits as hard bounds of every IK update
            (``|Δq| <= velocity_margin × limit × knot period`` from the previous knot).
        velocity_margin: fraction of the URDF limit used (the time interpolation of the knots
            overshoots their finite differences slightly), in (0, 1].
        thin_margin_mm: the run's verdict warns when the ZMP comes closer than this to the edge
            of its support polygon [mm].
        dt: analysis sample period [s]; default the preview-control period.
    """

    analyse: StrictBool = True
    second_stage: StrictBool = True
    passes: StrictInt = Field(4, ge=0, le=20)
    target_mm: PositiveReal = 2.0
    velocity_limits: StrictBool = True
    velocity_margin: Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0, le=1)] = 0.95
    thin_margin_mm: NonNegativeReal = 10.0
    dt: Annotated[float, Field(strict=True, allow_inf_nan=False, ge=1e-4, le=0.1)] | None = None


class SolverSection(_Section):
    """The IK solver.

    Attributes:
        name: ``qp`` (= ``qp:daqp``), ``qp:<backend>``, ``pinv``, ``dls``, ``rdls``, ``wln``,
            ``rwln``, ``placo`` or ``pink`` (see ``qpgait.ik.available_solvers()``).
        options: keyword options of the solver (backend settings, ``step_limit`` [rad], RDLS
            ``alpha0``, ``h_s``, ``schedule``, ...).
    """

    name: str = Field("qp", min_length=1, json_schema_extra=_accepts(_solver_name_accepts))
    options: dict[str, Any] = Field(default_factory=dict, json_schema_extra=_accepts(
        "a mapping of option: value (see docs/guide.md, Solvers)"))


class OutputSection(_Section):
    """Where and what to write.

    Attributes:
        dir: output directory (relative to the current directory); default
            ``runs/<scenario>-<solver>-<jacobian>/``.
        figures: write the PNG figures.
    """

    dir: str | None = Field(None, json_schema_extra=_accepts("a directory (text) or null (the default)"))
    figures: StrictBool = True


class Scenario(_Section):
    """A validated scenario (see the module docstring; every field has a default but ``robot``).

    Attributes:
        name: scenario name (default: the file name without ``.yaml``).
        description: free text.
        robot: the robot (a string is short for ``{name: ...}``).
        gait: footsteps, timing and knots.
        com: centre-of-mass planning.
        tasks: a task stack: ``auto`` (the default: :func:`auto_stack`), a name of ``tasks/``
            (``fjacobian``, ``conventional``, ``humanoid``), a path, or an inline mapping in the
            ``tasks/*.yaml`` format.
        solver: the IK solver (a string is short for ``{name: ...}``).
        tolerance_mm: acceptable position error [mm] (angles: this divided by the leg length).
        max_updates_per_knot: give up on a knot after this many IK updates.
        min_updates_per_knot: update every knot at least this often (0: the chapter's count,
            where a knot already under the tolerance takes none; 1: a solution smooth in time).
        posture_weight: a light pull of every joint towards home in every QP update (redundant
            joints keep to home; an unmeetable task does not drive the others onto their limits);
            0 = none (the chapter's).
        predict: start each knot from the posture extrapolated from the last two converged
            knots (default; with ``min_updates_per_knot: 1`` every knot then takes exactly one
            update on the built-in scenarios, and ends closer to its targets); false: from the
            last knot's posture, as the chapter does.
        balance: whole-body balance analysis, second preview stage, joint velocity limits.
        strict: stop at the first failed knot.
        output: output directory and figures.
    """

    name: str = Field("", max_length=1000)
    description: str = Field("", max_length=100_000)
    robot: RobotSection = Field(json_schema_extra=_accepts(_robot_accepts))
    gait: GaitSection = Field(default_factory=GaitSection)
    com: ComSection = Field(default_factory=ComSection)
    tasks: str | dict[str, Any] = Field(AUTO_STACK, json_schema_extra=_accepts(_tasks_accepts))
    solver: SolverSection = Field(default_factory=SolverSection, json_schema_extra=_accepts(_solver_accepts))
    tolerance_mm: _bounded("tolerance_mm") = 0.2
    max_updates_per_knot: _bounded_int("max_updates_per_knot", 1) = 50
    min_updates_per_knot: StrictInt = Field(1, ge=0, le=1)
    strict: StrictBool = False
    predict: StrictBool = True
    posture_weight: Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0, le=1.0)] = 1e-4
    balance: BalanceSection = Field(default_factory=BalanceSection)
    output: OutputSection = Field(default_factory=OutputSection, json_schema_extra=_accepts(
        "an output directory (text) or a mapping with the fields dir and figures"))

    _source: Path | None = PrivateAttr(default=None)
    _label: str = PrivateAttr(default="<scenario>")

    @field_validator("robot", "solver", mode="before")
    @classmethod
    def _short_form(cls, v: Any) -> Any:
        return {"name": v} if isinstance(v, str) else v

    @field_validator("output", mode="before")
    @classmethod
    def _output_short(cls, v: Any) -> Any:
        return {"dir": v} if isinstance(v, str) else v

    @property
    def source(self) -> Path | None:
        """The file this scenario was read from (None when built in memory)."""
        return self._source

    @property
    def label(self) -> str:
        """The file as the user named it (for messages), or ``<scenario>``."""
        return self._label

    @property
    def base_dir(self) -> Path:
        """Directory against which relative paths of the scenario are resolved."""
        return self._source.parent if self._source is not None else Path.cwd()

    @property
    def tolerance_m(self) -> float:
        """Acceptable position error [m]."""
        return self.tolerance_mm * 1e-3


# ----------------------------------------------------------------------------- loading
def _read_yaml(path: Path) -> Any:
    """The scenario file's document, read by the bounded loader of :mod:`qpgait.yamlio`."""
    from qpgait.yamlio import load_yaml_file

    return load_yaml_file(path, what="scenario file")


def _check_solver_options(scenario: Scenario, source: str) -> None:
    """``solver.options`` against the solver's schema (:mod:`qpgait.ik.options`), before any work;
    an unknown solver name is reported later, with the names available on this machine."""
    from qpgait.ik.options import validate_options
    from qpgait.ik.registry import available_solvers

    if scenario.solver.name in available_solvers():
        validate_options(scenario.solver.name, scenario.solver.options, source=source)


def _check_phases(scenario: Scenario, source: str) -> None:
    """Each support phase lasts at least one preview-control sample ``com.dt``: a shorter phase
    falls between the samples of the ZMP reference (and its knots between the preview's)."""
    g, dt = scenario.gait, scenario.com.dt
    short = [name for name in ("single_support", "double_support") if getattr(g, name) < dt]
    if not short:
        return
    name = short[0]
    also = (f"; gait.{short[1]} = {getattr(g, short[1]):g} s is shorter than that too"
            if len(short) > 1 else "")
    raise InputError(
        f"got {getattr(g, name):g} s; must be at least com.dt = {dt:g} s, one preview-control sample "
        f"(a shorter support phase falls between the samples of the ZMP reference){also}",
        source=source,
        field=f"gait.{name}",
    )


def _check_clearance(scenario: Scenario, source: str) -> None:
    """The swing clearance lies below the apex (``gait.clearance < gait.lift``)."""
    g = scenario.gait
    if g.clearance is not None and not g.clearance < g.lift:
        raise InputError(
            f"got {g.clearance:g} m; must be below gait.lift = {g.lift:g} m (the sole keeps this "
            "height in mid-swing, under its apex)",
            source=source,
            field="gait.clearance",
        )


def _knots_culprit(g: GaitSection, moving: int, standing: int) -> str:
    """The gait field that makes the knot count large: the factor furthest above its default.

    Standing knots are ``(start_standing + end_standing) x knots_per_step / (single_support +
    double_support)``; moving ones ``steps x knots_per_step``.
    """
    d = {name: GaitSection.model_fields[name].default for name in GaitSection.model_fields}
    if standing <= moving:
        return "knots_per_step" if g.knots_per_step > g.steps else "steps"
    stand = max(g.start_standing + g.end_standing, 1e-12)
    shorter = ("single_support" if g.single_support / d["single_support"]
               <= g.double_support / d["double_support"] else "double_support")
    ratios = {
        "start_standing" if g.start_standing >= g.end_standing else "end_standing":
            stand / (d["start_standing"] + d["end_standing"]),
        "knots_per_step": g.knots_per_step / d["knots_per_step"],
        shorter: (d["single_support"] + d["double_support"]) / (g.single_support + g.double_support),
    }
    return max(ratios, key=ratios.__getitem__)


def _check_sizes(scenario: Scenario, source: str) -> None:
    """Bounds across fields: knots, updates and preview-control samples of the whole walk.

    The knot count is that of the steps plus the standing knots at the same spacing (an upper
    bound of what the planner makes); each bound is checked before anything is planned.
    """
    _check_phases(scenario, source)
    _check_clearance(scenario, source)
    g, c = scenario.gait, scenario.com
    period = g.single_support + g.double_support
    standing = math.ceil((g.start_standing + g.end_standing) * g.knots_per_step / period)
    moving = g.steps * g.knots_per_step
    knots = moving + standing
    bound, why = SIZES["knots"]
    if knots > bound:
        name = _knots_culprit(g, moving, standing)
        value = getattr(g, name)
        spacing = period / g.knots_per_step
        raise InputError(
            f"got {value:g}{'' if isinstance(value, int) else ' s'}: {g.steps} steps x {g.knots_per_step} "
            f"knots_per_step = {moving} knots, plus {standing} standing knots "
            f"({g.start_standing + g.end_standing:g} s of start_standing + end_standing at the steps' knot "
            f"spacing (single_support + double_support) / knots_per_step = {spacing * 1e3:.3g} ms) = "
            f"{knots} knots; at most {bound} ({why})",
            source=source,
            field=f"gait.{name}",
        )
    bound, why = SIZES["updates"]
    if knots * scenario.max_updates_per_knot > bound:
        raise InputError(
            f"got {scenario.max_updates_per_knot} with {knots} knots; knots x max_updates_per_knot "
            f"must be at most {bound} ({why})",
            source=source,
            field="max_updates_per_knot",
        )
    bound, why = SIZES["preview_samples"]
    n_preview = c.horizon / c.dt
    if n_preview > bound:
        raise InputError(
            f"got horizon {c.horizon:g} s with dt {c.dt:g} s = {n_preview:.0f} preview samples; at most "
            f"{bound} ({why})",
            source=source,
            field="com.horizon",
        )
    if c.horizon < c.dt:
        raise InputError(f"got {c.horizon:g} s; must be >= com.dt = {c.dt:g} s (one preview sample)",
                         source=source, field="com.horizon")
    duration = g.start_standing + g.steps * period + g.end_standing
    bound, why = SIZES["samples"]
    n_samples = (duration + c.horizon) / c.dt
    if n_samples > bound:
        raise InputError(
            f"got dt {c.dt:g} s for a walk of {duration:g} s (standing + steps x (single + double "
            f"support)) = {n_samples:.0f} preview-control samples; at most {bound} ({why})",
            source=source,
            field="com.dt",
        )


def parse_scenario(doc: Any, source: str = "<scenario>", path: Path | None = None) -> Scenario:
    """Validate a scenario mapping (already parsed from YAML).

    Args:
        doc: the mapping.
        source: name used in error messages (the file).
        path: the file, used to resolve relative paths and as the default name.

    Raises:
        InputError: the first problem found, as one line.
    """
    if not isinstance(doc, dict):
        kind = "an empty document" if doc is None else f"a {type(doc).__name__}"
        raise InputError(
            f"a scenario must be a mapping of fields (robot, gait, com, tasks, solver, ...), got {kind}",
            source=source,
        )
    try:
        scenario = Scenario.model_validate(doc)
    except ValidationError as exc:
        raise format_validation_error(exc, Scenario, source) from None
    _check_solver_options(scenario, source)
    if isinstance(scenario.tasks, dict):
        check_stack_doc(with_base(scenario.tasks, scenario.base_dir, source), source, prefix=("tasks",))
    g = scenario.gait
    if 2 * g.hold_knots >= g.knots_per_step:
        raise InputError(
            f"got {g.hold_knots}; must satisfy 2 * hold_knots < knots_per_step = {g.knots_per_step}",
            source=source,
            field="gait.hold_knots",
        )
    if g.footholds is not None and len(g.footholds) != g.steps:
        raise InputError(
            f"got {len(g.footholds)} footholds; must be one per step (gait.steps = {g.steps})",
            source=source,
            field="gait.footholds",
        )
    _check_sizes(scenario, source)
    if path is not None:
        scenario._source = path.resolve()
    scenario._label = source
    if not scenario.name:
        name = path.stem if path is not None else "scenario"
        scenario = scenario.model_copy(update={"name": name})  # private _source is copied
    log.debug("scenario %s validated from %s", scenario.name, source)
    return scenario


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario YAML file.

    Raises:
        InputError: missing file, YAML syntax error (with its line), a document that is not a
            mapping, an unknown field (with the nearest valid one), a wrong type or an out-of-range
            value (with what is allowed), NaN or infinity.
    """
    path = Path(path)
    return parse_scenario(_read_yaml(path), source=str(path), path=path)
