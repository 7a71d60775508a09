"""The sweep file format: validated pydantic models (unknown fields are errors).

A sweep names a base scenario, the axes to vary and what to measure::

    name: g1_fastest
    scenario: ../../scenarios/g1_walk.yaml     # a path (relative to this file) or an inline mapping
    max_steps: 4                               # walk only the first 4 steps of every point
    simulate: true                             # replay every point in MuJoCo (qpgait[sim])
    axes:
      gait.step_length: [0.10, 0.12, 0.14]     # a list of values
      gait.single_support: {range: [0.5, 0.8, 0.1]}      # start, stop (inclusive), step
      gait.lift: {linspace: [0.03, 0.06, 4]}             # start, stop, count
      gait.tension: {uniform: [1.0, 4.0], digits: 2}     # sampled (see samples / sampling)
    samples: 8                                 # draws of the sampled axes, crossed with the grid
    sampling: lhs                              # lhs (Latin hypercube) or random
    seed: 0
    metrics: [speed_m_s, zmp_margin_single_support_min_m, upright, distance_ratio]
    objective: {maximize: speed_m_s}
    constraints: {upright: true, zmp_margin_single_support_min_m: {min: 0.02}}
    pareto: [speed_m_s, zmp_margin_single_support_min_m]

Axis names are dotted scenario fields (``docs/guide.md``); the values of every point are checked
by the scenario schema before anything runs. Units are those of the scenario (SI, except
``tolerance_mm``).
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    StrictBool,
    StrictInt,
    field_validator,
    model_validator,
)

__all__ = [
    "MAX_AXES",
    "MAX_POINTS",
    "MAX_VALUES",
    "range_count",
    "AxisSpec",
    "Bounds",
    "Objective",
    "UNSWEPT",
    "SweepFile",
]

#: Most axes of a sweep (a grid of more is unreadable; sample instead).
MAX_AXES = 32
#: Most values of one list / range / linspace axis.
MAX_VALUES = 10_000
#: Most points of a sweep (the point table, its checks and the results are kept in memory).
MAX_POINTS = 100_000

Real = Annotated[float, Field(strict=True, allow_inf_nan=False)]
"""A finite number (integers accepted; strings, booleans, NaN and infinity refused)."""

#: Fields of a scenario that are not swept: they name or place a run, they do not change it.
UNSWEPT = ("name", "description", "output", "strict")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


def range_count(start: float, stop: float, step: float) -> int:
    """How many values ``range: [start, stop, step]`` gives (stop included to 1e-9 of the step).

    Raises:
        ValueError: a zero step, no value, or more than :data:`MAX_VALUES` (a step so small, or a
            span so wide, that the count overflows included).
    """
    if step == 0:
        raise ValueError("range: the step must not be 0")
    q = (stop - start) / step
    if not math.isfinite(q):  # stop - start overflowed (±1e308), or the step is subnormal
        q = stop / step - start / step
    if not math.isfinite(q) or q > MAX_VALUES:
        raise ValueError(f"range: from {start:g} to {stop:g} by {step:g} gives more than {MAX_VALUES} "
                         f"values; at most {MAX_VALUES}")
    n = math.floor(q + 1e-9) + 1
    if n < 1:
        raise ValueError(f"range: no value from {start:g} to {stop:g} by {step:g}")
    return n


class AxisSpec(_Strict):
    """One axis given as a mapping: exactly one of the generators below.

    Attributes:
        values: explicit values (the same as giving the list itself).
        range: ``[start, stop, step]``: start, start + step, ... up to stop (inclusive, to 1e-9
            of the step); step > 0 counts up, < 0 down.
        linspace: ``[start, stop, count]``: ``count`` evenly spaced values, both ends included.
        uniform: ``[low, high]``: sampled uniformly.
        loguniform: ``[low, high]``, 0 < low: sampled uniformly in log.
        integers: ``[low, high]``: integers sampled uniformly, both ends included.
        choice: values sampled with equal probability.
        digits: round sampled (``uniform``, ``loguniform``) and generated (``range``,
            ``linspace``) values to this many decimals.
    """

    values: list[Any] | None = Field(None, min_length=1, max_length=MAX_VALUES)
    range: tuple[Real, Real, Real] | None = None
    linspace: tuple[Real, Real, StrictInt] | None = None
    uniform: tuple[Real, Real] | None = None
    loguniform: tuple[Real, Real] | None = None
    integers: tuple[StrictInt, StrictInt] | None = None
    choice: list[Any] | None = Field(None, min_length=1, max_length=MAX_VALUES)
    digits: StrictInt | None = Field(None, ge=0, le=15)

    @model_validator(mode="after")
    def _one(self) -> AxisSpec:
        given = [k for k in self.kinds() if getattr(self, k) is not None]
        if len(given) != 1:
            names = ", ".join(self.kinds())
            raise ValueError(f"an axis mapping takes exactly one of {names} (got {given or 'none'})")
        kind = given[0]
        if kind == "range":
            range_count(*self.range)
        elif kind == "linspace":
            if not 1 <= self.linspace[2] <= MAX_VALUES:
                raise ValueError(f"linspace: the count must be 1 to {MAX_VALUES}")
        elif kind in ("uniform", "loguniform", "integers"):
            low, high = getattr(self, kind)
            if low > high:
                raise ValueError(f"{kind}: low must be <= high")
            if kind == "loguniform" and low <= 0:
                raise ValueError("loguniform: low must be > 0")
        return self

    @staticmethod
    def kinds() -> tuple[str, ...]:
        """The generator names."""
        return ("values", "range", "linspace", "uniform", "loguniform", "integers", "choice")

    @property
    def kind(self) -> str:
        """Which generator this axis uses."""
        return next(k for k in self.kinds() if getattr(self, k) is not None)

    @property
    def sampled(self) -> bool:
        """Whether the axis is drawn (``samples`` times) rather than enumerated."""
        return self.kind in ("uniform", "loguniform", "integers", "choice")


class Bounds(_Strict):
    """A constraint on a metric: ``min <= value <= max`` (either may be omitted) for a number,
    ``equals`` for a boolean (``upright: true`` in a sweep file is short for ``{equals: true}``)."""

    min: Real | None = None
    max: Real | None = None
    equals: StrictBool | None = None

    @model_validator(mode="after")
    def _some(self) -> Bounds:
        if self.equals is not None and (self.min is not None or self.max is not None):
            raise ValueError("give either equals (a boolean metric) or min/max (a number)")
        if self.min is None and self.max is None and self.equals is None:
            raise ValueError("give min, max or both (or true/false for a boolean metric)")
        if self.min is not None and self.max is not None and self.min > self.max:
            raise ValueError("min must be <= max")
        return self


class Objective(_Strict):
    """What the best feasible point is: ``{maximize: METRIC}`` or ``{minimize: METRIC}``."""

    maximize: str | None = None
    minimize: str | None = None

    @model_validator(mode="after")
    def _one(self) -> Objective:
        if (self.maximize is None) == (self.minimize is None):
            raise ValueError("give exactly one of maximize, minimize")
        return self

    @property
    def metric(self) -> str:
        """The metric optimised."""
        return self.maximize or self.minimize or ""

    @property
    def goal(self) -> str:
        """``max`` or ``min``."""
        return "max" if self.maximize else "min"


class SweepFile(_Strict):
    """A validated sweep file (see the module docstring).

    Attributes:
        name: sweep name (default: the file name without ``.yaml``); the default output
            directory is ``sweeps/<name>/``.
        description: free text.
        scenario: the base scenario: a path (relative to the sweep file first, then to the current
            directory) or an inline scenario mapping.
        axes: dotted scenario field -> a list of values or an :class:`AxisSpec`.
        samples: how many times the sampled axes are drawn (jointly; crossed with the grid of the
            enumerated axes); required when some axis is sampled.
        sampling: ``lhs`` (Latin hypercube: each sampled axis's range cut in ``samples`` strata,
            one draw in each) or ``random``.
        seed: seed of the draws (the same seed gives the same points).
        max_steps: walk only the first ``max_steps`` steps of every point (``qpgait run
            --max-steps``); the best point's scenario then has ``gait.steps`` cut to it.
        simulate: also replay every point in MuJoCo (``qpgait simulate``; needs ``qpgait[sim]``).
        keep_runs: keep every point's run directory (``runs/<point_id>/`` in the output
            directory; on a cluster the output directory must be shared with the workers).
        metrics: metric names to keep (``all``: every metric; default: a compact set).
        objective: the best feasible point's metric and goal (default: maximize
            ``zmp_margin_single_support_min_m``).
        constraints: metric -> ``true``/``false`` (booleans) or ``{min, max}``: a point is
            feasible when it ran and meets them all (default: ``ok: true``, and ``upright: true``
            with ``simulate``).
        pareto: two metrics whose Pareto front the report draws (default: ``speed_m_s`` and
            ``zmp_margin_single_support_min_m``).
        timeout_s: a point still running after this long [s] is stopped and recorded as a timeout.
        retries: how many times Ray re-runs a point whose worker died (a crash, a killed process,
            a lost node) before recording it as ``worker_died``.
    """

    name: str = Field("", max_length=200)
    description: str = Field("", max_length=100_000)
    scenario: str | dict[str, Any]
    axes: dict[str, AxisSpec] = Field(min_length=1, max_length=MAX_AXES)
    samples: StrictInt | None = Field(None, ge=1, le=MAX_POINTS)
    sampling: Literal["lhs", "random"] = "lhs"
    seed: StrictInt = Field(0, ge=0, le=2**63 - 1)
    max_steps: StrictInt | None = Field(None, ge=1, le=1000)
    simulate: StrictBool = False
    keep_runs: StrictBool = False
    metrics: list[str] | Literal["all"] | None = None
    objective: Objective | None = None
    constraints: dict[str, Bounds] | None = None
    pareto: tuple[str, str] | None = None
    timeout_s: Annotated[float, Field(strict=True, allow_inf_nan=False, ge=1.0, le=7 * 86400)] = 1800.0
    retries: StrictInt = Field(1, ge=0, le=10)

    @field_validator("axes", mode="before")
    @classmethod
    def _axes(cls, v: Any) -> Any:
        if isinstance(v, dict):
            for key, axis in v.items():
                if not isinstance(key, str) or not key:
                    raise ValueError(f"axis names are dotted scenario fields, got {key!r}")
                if isinstance(axis, list) and not axis:
                    raise ValueError(f"axis {key!r}: an empty list of values")
                if isinstance(axis, list) and len(axis) > MAX_VALUES:
                    raise ValueError(f"axis {key!r}: {len(axis)} values; at most {MAX_VALUES}")
                if not isinstance(axis, (list, dict)):
                    raise ValueError(
                        f"axis {key!r}: got {axis!r}; give a list of values or a mapping "
                        f"({', '.join(AxisSpec.kinds())})"
                    )
            return {k: {"values": a} if isinstance(a, list) else a for k, a in v.items()}
        return v

    @field_validator("constraints", mode="before")
    @classmethod
    def _constraints(cls, v: Any) -> Any:
        if isinstance(v, dict):
            return {k: {"equals": c} if isinstance(c, bool) else c for k, c in v.items()}
        return v

    @model_validator(mode="after")
    def _samples(self) -> SweepFile:
        sampled = [k for k, a in self.axes.items() if a.sampled]
        if sampled and self.samples is None:
            raise ValueError(f"the sampled axes ({', '.join(sampled)}) need 'samples: N'")
        if not sampled and self.samples is not None:
            raise ValueError("'samples' is only for sampled axes (uniform, loguniform, integers, choice)")
        return self
