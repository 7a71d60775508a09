"""Timing IK methods on a gait plan, and ``qpgait bench``: qpgait's QP backends vs placo vs pink.

:func:`run_method` is the one way every report times a method: a throw-away warm-up walk on the
first knots, then a fresh solver walks the whole plan with Python's garbage collector paused
(timeit's convention) while :class:`TimedIK` records each update. A *full update* is the solver's
``update`` call plus the error measurement that follows it: the solvers refresh their kinematics
in one or the other (qpgait and placo in the measurement, pink in ``update``), so only the sum
compares solvers fairly. The total IK time to
tolerance is the walk's ``compute_time_s`` (every measurement, build and solve).

:func:`bench` measures, in one run, each solver on each scenario ``repeat`` times (rounds
interleaved, so that drift of a shared machine hits every solver alike), keeps the median of the
runs, and reports ratios against placo and pink + daqp, against qpgait's speed goals.
"""

from __future__ import annotations

import gc
import logging
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from qpgait.errors import InputError, UnknownNameError
from qpgait.ik import METHODS, make_solver, qp_backend_names
from qpgait.ik.base import Pose, UpdateInfo, WalkingIK, capabilities_of
from qpgait.report.environment import collect_environment, known_qp_backends, not_installed_reason
from qpgait.walk import WalkResult, walk

log = logging.getLogger(__name__)
_clock = time.perf_counter

JACOBIANS = ("fjacobian", "conventional")
FLOATING = "floating"
PEERS = ("placo", "pink")
OK, FAILED, ERROR, NOT_INSTALLED, STOPPED = "ok", "failed knots", "error", "not installed", "stopped"
DEFAULT_BENCH_SCENARIOS = ("scenarios/paper24.yaml", "scenarios/talos_walk.yaml", "scenarios/g1_walk.yaml")
#: Speed targets on Talos (key, limit, le|ge): full update ≤ 0.8× placo, total IK time to
#: tolerance ≤ 0.6× placo's, full update ≥ 5× faster than pink + daqp.
TARGETS = (
    ("time_per_update_vs_placo", 0.8, "le"),
    ("compute_time_vs_placo", 0.6, "le"),
    ("speedup_vs_pink_daqp", 5.0, "ge"),
)


def canonical_solver(name: str) -> str:
    """``pink`` → ``pink:daqp``, ``qp:proxqp`` → ``qp:proxsuite``; others unchanged once checked.

    ``qp`` stays ``qp``: qpgait's default QP path, which need not equal any one ``qp:<backend>``.

    Raises:
        UnknownNameError: a name that is not a solver (installed or not) of qpgait.
    """
    name = name.strip()
    if name == "qp":  # qpgait's default: box-first fast path over daqp (see qpgait.ik.registry)
        return "qp"
    if name == "pink":
        return "pink:daqp"
    kind, _, backend = name.partition(":")
    known = known_qp_backends()
    if kind == "qp" and backend:
        backend = "proxsuite" if backend == "proxqp" else backend
        if backend in known:
            return f"qp:{backend}"
    if kind == "pink" and backend:
        backend = "proxqp" if backend == "proxsuite" else backend  # qpsolvers' name
        if backend in known | {"proxqp"}:
            return f"pink:{backend}"
    if name in METHODS or name == "placo":
        return name
    raise UnknownNameError(
        f"unknown solver {name!r}; allowed: qp, qp:<backend> ({', '.join(sorted(known))}), "
        f"{', '.join(METHODS)}, placo, pink, pink:<backend>"
    )


def is_peer(solver: str) -> bool:
    """Whether ``solver`` is a floating-base peer (placo, pink)."""
    return solver.split(":", 1)[0] in PEERS


def check_jacobians(kinds: Sequence[str]) -> tuple[str, ...]:
    """Validate Jacobian kinds (``fjacobian``, ``conventional``)."""
    bad = [k for k in kinds if k not in JACOBIANS]
    if bad or not kinds:
        raise InputError(
            f"unknown Jacobian kind(s) {bad or list(kinds)}; allowed: {', '.join(JACOBIANS)}",
            field="jacobians",
        )
    return tuple(kinds)


def make_ik(solver: str, robot: Any, stack: Any, options: dict[str, Any] | None = None) -> WalkingIK:
    """Build a solver from a canonical name (``pink:<backend>`` passes the backend to pink)."""
    opts = dict(options or {})
    if solver.startswith("pink:"):
        opts.setdefault("qp_solver", solver.split(":", 1)[1])
        solver = "pink"
    return make_solver(solver, robot, stack, opts)


@dataclass(frozen=True)
class Method:
    """One row of a report: a solver (canonical name) and a Jacobian kind (``floating`` for peers)."""

    solver: str
    jacobian: str

    @property
    def label(self) -> str:
        return f"{self.solver} / {self.jacobian}"


class TimedIK(WalkingIK):
    """Wraps a solver; records the time of each full update (``update`` + the next ``measure``) [s].

    With ``trace=True`` it also records, after every update, a row ``[x, y, z, swinging, x*, y*,
    z*]``: the left ankle's world position [m], 1 if the left foot swings, and its target [m] (an
    extra ``pose()`` call: for figures, not for timing).
    """

    def __init__(self, inner: WalkingIK, *, trace: bool = False):
        self.inner = inner
        self.name = getattr(inner, "name", "?")
        self.jacobian = getattr(inner, "jacobian", "?")
        self.trace = trace
        self.ticks_s: list[float] = []
        self.calls_s: list[float] = []
        self.trace_rows: list[np.ndarray] = []
        self.failed_s: list[float] = []
        self._pending: float | None = None
        self._stance = "left"

    def start(self, q0: np.ndarray, stance: str, T_world_stance: np.ndarray) -> None:
        self._stance = stance
        self.inner.start(q0, stance, T_world_stance)

    def set_stance(self, stance: str) -> None:
        self._stance = stance
        self.inner.set_stance(stance)

    def set_tolerance(self, tolerance_m: float | None) -> None:
        self.inner.set_tolerance(tolerance_m)

    def update(self, targets) -> UpdateInfo:
        self._pending = None
        t0 = _clock()
        try:
            info = self.inner.update(targets)
        except Exception:
            self.failed_s.append(_clock() - t0)  # the walk does not count a failed update's time
            raise
        self._pending = _clock() - t0
        self.calls_s.append(self._pending)
        if self.trace:
            pose, swinging = self.inner.pose(), self._stance == "right"
            p = (pose.T_world_swing if swinging else pose.T_world_stance)[:3, 3]
            target = targets.T_world_swing[:3, 3] if swinging else p
            self.trace_rows.append(np.concatenate([p, [float(swinging)], target]))
        return info

    def measure(self, targets) -> dict[str, np.ndarray]:
        t0 = _clock()
        out = self.inner.measure(targets)
        self._close_tick(t0)
        return out

    def error_norms(self, targets):
        """The inner solver's vectorised check (the knot loop's fast path), timed like measure()."""
        t0 = _clock()
        out = self.inner.error_norms(targets)
        if out is not None:
            self._close_tick(t0)
        return out

    def _close_tick(self, t0: float) -> None:
        if self._pending is not None:
            self.ticks_s.append(self._pending + _clock() - t0)
            self._pending = None

    def pose(self) -> Pose:
        return self.inner.pose()

    @property
    def q(self) -> np.ndarray:
        return self.inner.q

    # the inner solver's optional parts (WalkingIK.capabilities), so that a timed walk runs
    # with the settings of an untimed one
    @property
    def capabilities(self) -> frozenset[str]:  # type: ignore[override]
        return capabilities_of(self.inner)

    @property
    def extra_tasks(self) -> tuple:  # type: ignore[override]
        return tuple(getattr(self.inner, "extra_tasks", ()))

    def set_motion_bounds(self, q_lo, q_hi) -> None:
        self.inner.set_motion_bounds(q_lo, q_hi)

    def set_posture_pull(self, weight: float, q_ref=None) -> None:
        self.inner.set_posture_pull(weight, q_ref)

    def warm_start(self, q) -> None:
        self.inner.warm_start(q)

    def error_record(self, targets):
        return self.inner.error_record(targets)

    def T_world_stance_now(self) -> np.ndarray:
        return self.inner.T_world_stance_now()

    def __getattr__(self, name: str) -> Any:
        """The inner solver's other attributes (``kin``, ``reused_updates``, ...)."""
        if name == "inner":
            raise AttributeError(name)
        return getattr(self.inner, name)


@dataclass
class MethodRun:
    """One timed walk of one method (``result`` is None when it could not run)."""

    method: Method
    status: str
    message: str = ""
    result: WalkResult | None = None
    ticks_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    calls_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    trace: np.ndarray | None = None  # (updates, 7) rows of TimedIK's trace (traced runs only)
    failed_update_time_s: float = 0.0  # time of updates that raised (not in compute_time_s)

    def max_error_after_update_m(self) -> float | None:
        """Largest checked position error measured right after an update [m] (Figs. 13–14)."""
        if self.result is None:
            return None
        after = [e for k in self.result.knots for e in k.error_history[1:]]
        return float(max(after)) if after else 0.0

    def row(self) -> dict[str, Any]:
        """The JSON row (numbers None when the method did not run)."""
        row: dict[str, Any] = {
            "solver": self.method.solver,
            "jacobian": self.method.jacobian,
            "status": self.status,
            "message": self.message,
        }
        keys = (
            "knots_solved",
            "iterations_total",
            "iterations_reused",
            "iterations_per_moving_knot",
            "iterations_per_step",
            "iterations_per_knot_max",
            "compute_time_s",
            "compute_time_per_step_s",
            "build_time_s",
            "solve_time_s",
            "failed_knots",
            "max_error_m",
            "joint_limit_violations",
            "max_limit_violation_rad",
            "stance_drift_max_m",
            "stopped",
        )
        s = self.result.summary() if self.result is not None else {}
        row.update({k: s.get(k) for k in keys})
        t, c = self.ticks_s, self.calls_s
        row["time_per_update_s"] = float(np.median(t)) if t.size else None
        row["time_per_update_p95_s"] = float(np.percentile(t, 95)) if t.size else None
        row["update_call_s"] = float(np.median(c)) if c.size else None
        row["max_error_after_update_m"] = self.max_error_after_update_m()
        row["failed_update_time_s"] = self.failed_update_time_s if self.result is not None else None
        return row

    def one_line(self) -> str:
        if self.result is None:
            return f"{self.method.label}: {self.status} ({self.message})"
        r = self.row()
        per = f"{r['time_per_update_s'] * 1e6:.1f} µs/update" if r["time_per_update_s"] else "no update"
        return (
            f"{self.method.label}: {self.status}, {r['iterations_total']} updates, "
            f"{r['compute_time_s'] * 1e3:.1f} ms, {per}, {len(r['failed_knots'])} failed knots"
        )


def _options_for(setup: Any, solver: str) -> dict[str, Any]:
    """The scenario's solver options apply to the scenario's own solver only."""
    try:
        same = canonical_solver(getattr(setup, "solver_name", None) or "") == solver
    except UnknownNameError:
        same = False
    return dict(getattr(setup, "solver_options", None) or {}) if same else {}


def _reraise_interrupt(result: Any) -> None:
    """The knot loop turns Ctrl-C (and the CLI's SIGTERM) into a stopped walk; a comparison or a
    benchmark stops as a whole instead of going on with the next method."""
    if result.stopped == "interrupted":
        raise KeyboardInterrupt


def run_method(
    setup: Any,
    method: Method,
    *,
    tolerance_m: float,
    warmup_knots: int = 10,
    trace: bool = False,
) -> MethodRun:
    """Warm up, then walk ``setup.plan`` with a fresh solver and time every update.

    Args:
        setup: a run setup (``robot``, ``plan``, ``stack``, ``settings``, ``solver_name``).
        method: solver and Jacobian kind.
        tolerance_m: acceptable position error [m].
        warmup_knots: knots solved once with a throw-away solver first (0 = no warm-up).
        trace: also record the left ankle after every update (see :class:`TimedIK`).

    Returns:
        The run; never raises for a solver failure (status ``error``) or a missing package
        (status ``not installed``).
    """
    method = Method(canonical_solver(method.solver), method.jacobian)
    reason = not_installed_reason(method.solver)
    if reason:
        return MethodRun(method, NOT_INSTALLED, reason)
    robot = setup.robot
    stack = setup.stack if method.jacobian == FLOATING else setup.stack.with_jacobian(method.jacobian)
    settings = replace(setup.settings, tolerance_m=float(tolerance_m), strict=False)
    options = _options_for(setup, method.solver)
    try:
        if warmup_knots > 0:
            knots = list(setup.plan)[:warmup_knots]
            warm = walk(
                knots, make_ik(method.solver, robot, stack, options), robot, stack=stack, settings=settings
            )
            _reraise_interrupt(warm)
        ik = TimedIK(make_ik(method.solver, robot, stack, options), trace=trace)
        gc.collect()
        was_enabled = gc.isenabled()
        gc.disable()
        try:
            result = walk(setup.plan, ik, robot, stack=stack, settings=settings)
        finally:
            if was_enabled:
                gc.enable()
    except Exception as exc:  # noqa: BLE001 - a failing method gets a row, never aborts the report
        log.warning("%s failed: %s: %s", method.label, type(exc).__name__, exc)
        return MethodRun(method, ERROR, f"{type(exc).__name__}: {exc}")
    _reraise_interrupt(result)
    if result.stopped:
        status, message = STOPPED, result.stopped
    elif result.failed_knots:
        status, message = FAILED, f"{len(result.failed_knots)} knots over the tolerance"
        excess = max((k.limit_violation_rad for k in result.knots), default=0.0)
        if excess > math.pi or any(k.failure and "diverged" in k.failure for k in result.knots):
            message += (
                f"; diverged: joints up to {excess:.3g} rad outside their limits (a method without "
                "hard limits whose steps grew without bound)"
            )
    else:
        status, message = OK, ""
    return MethodRun(
        method,
        status,
        message,
        result,
        np.array(ik.ticks_s),
        np.array(ik.calls_s),
        np.array(ik.trace_rows).reshape(-1, 7) if trace else None,
        float(sum(ik.failed_s)),
    )


def run_rounds(
    setup: Any,
    methods: Sequence[Method],
    *,
    tolerance_m: float,
    repeat: int,
    warmup_knots: int,
    progress: Callable[[str], None] | None = None,
) -> dict[Method, list[MethodRun]]:
    """``repeat`` timed walks of each method, rounds interleaved (drift of a shared machine hits
    every method alike); a method that could not run is not retried."""
    if int(repeat) < 1:
        raise InputError(f"got {repeat!r}; must be >= 1", field="repeat")
    runs: dict[Method, list[MethodRun]] = {m: [] for m in methods}
    for rnd in range(int(repeat)):
        for i, m in enumerate(methods, 1):
            if runs[m] and runs[m][-1].result is None:
                continue
            run = run_method(setup, m, tolerance_m=tolerance_m, warmup_knots=warmup_knots)
            runs[m].append(run)
            if progress is not None:
                progress(f"round {rnd + 1}/{repeat} [{i}/{len(methods)}] {run.one_line()}")
    return runs


def median_run(runs: Sequence[MethodRun]) -> MethodRun:
    """Of repeated runs, the one of median total IK time (the last run if none ran)."""
    ran = sorted((r for r in runs if r.result is not None), key=lambda r: r.result.compute_time_s)
    return ran[(len(ran) - 1) // 2] if ran else runs[-1]


# ---------------------------------------------------------------------------------- the bench
def default_bench_solvers() -> list[str]:
    """qpgait's default ``qp``, its installed QP backends, placo and pink + daqp."""
    return ["qp"] + [f"qp:{b}" for b in qp_backend_names()] + ["placo", "pink:daqp"]


def _median(values: list[float | None]) -> float | None:
    vals = [v for v in values if v is not None]
    return float(np.median(vals)) if vals else None


def _bench_row(method: Method, runs: list[MethodRun]) -> dict[str, Any]:
    ran = [r for r in runs if r.result is not None]
    last = runs[-1]
    rows = [r.row() for r in ran]
    row: dict[str, Any] = {
        "solver": method.solver,
        "jacobian": method.jacobian,
        "status": last.status,
        "message": last.message,
        "runs": len(ran),
    }
    if not rows:
        return row | dict.fromkeys(
            (
                "iterations_total",
                "iterations_reused",
                "failed_knots",
                "time_per_update_s",
                "time_per_update_p95_s",
                "update_call_s",
                "compute_time_s",
            )
        )
    row["status"] = rows[-1]["status"]
    row["iterations_total"] = rows[0]["iterations_total"]
    row["iterations_reused"] = rows[0]["iterations_reused"]
    row["failed_knots"] = len(rows[0]["failed_knots"])
    for key in (
        "time_per_update_s",
        "time_per_update_p95_s",
        "update_call_s",
        "compute_time_s",
        "build_time_s",
        "solve_time_s",
    ):
        row[key] = _median([r[key] for r in rows])
    row["compute_time_runs_s"] = [r["compute_time_s"] for r in rows]
    row["time_per_update_runs_s"] = [r["time_per_update_s"] for r in rows]
    for key in ("time_per_update_s", "compute_time_s"):  # the spread over rounds
        vals = [r[key] for r in rows if r[key] is not None]
        row[f"{key[:-2]}_min_s"] = min(vals) if vals else None
        row[f"{key[:-2]}_max_s"] = max(vals) if vals else None
    row["failed_update_time_s"] = _median([r["failed_update_time_s"] for r in rows])
    row["max_error_m"] = rows[0]["max_error_m"]
    row["joint_limit_violations"] = rows[0]["joint_limit_violations"]
    return row


def _ratio(a: float | None, b: float | None) -> float | None:
    return float(a / b) if a is not None and b else None


def add_bench_ratios(rows: list[dict[str, Any]]) -> None:
    """Ratios of each row against placo and pink + daqp (None where either is missing)."""
    placo = next((r for r in rows if r["solver"] == "placo"), {})
    pink = next((r for r in rows if r["solver"] == "pink:daqp"), {})
    for r in rows:
        r["time_per_update_vs_placo"] = _ratio(r.get("time_per_update_s"), placo.get("time_per_update_s"))
        r["compute_time_vs_placo"] = _ratio(r.get("compute_time_s"), placo.get("compute_time_s"))
        r["speedup_vs_pink_daqp"] = _ratio(pink.get("time_per_update_s"), r.get("time_per_update_s"))
        # round by round (methods are interleaved within a round): min / median / max of the ratios
        for key, runs in (("time_per_update_vs_placo", "time_per_update_runs_s"),
                          ("compute_time_vs_placo", "compute_time_runs_s")):  # fmt: skip
            ratios = [a / b for a, b in zip(r.get(runs) or [], placo.get(runs) or []) if a is not None and b]
            r[f"{key}_rounds"] = (
                {"min": min(ratios), "median": float(np.median(ratios)), "max": max(ratios)}
                if ratios
                else None
            )


def check_targets(robots: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Speed targets, evaluated on the Talos rows of qpgait's QP backends."""
    out = []
    for rob in robots:
        if rob["robot"] != "talos":
            continue
        for r in rob["rows"]:
            if r["solver"].split(":", 1)[0] != "qp" or r["time_per_update_s"] is None:
                continue
            for key, limit, better in TARGETS:
                value = r.get(key)
                met = None if value is None else (value <= limit if better == "le" else value >= limit)
                out.append(
                    {
                        "robot": rob["robot"],
                        "scenario": rob["scenario"],
                        "solver": r["solver"],
                        "target": key,
                        "limit": limit,
                        "sense": better,
                        "value": value,
                        "met": met,
                    }
                )
    return out


def bench(
    setups: Sequence[Any],
    solvers: Sequence[str],
    *,
    jacobian: str = "fjacobian",
    repeat: int = 3,
    tolerance_m: float | None = None,
    warmup_knots: int = 10,
    progress: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Per-update and total IK times of ``solvers`` on each setup, with ratios (JSON-ready).

    Args:
        setups: run setups (one per scenario: paper24, Talos, G1).
        solvers: solver names (``qp:<backend>``, ``placo``, ``pink[:<backend>]``, pinv family).
        jacobian: Jacobian kind of qpgait's own solvers (peers are ``floating``).
        repeat: runs per solver (>= 1); the report keeps their medians.
        tolerance_m: acceptable error [m]; None = each scenario's.
        warmup_knots: warm-up knots before each timed walk.
        progress: called with one line per finished walk.
    """
    check_jacobians([jacobian])
    say = progress or (lambda _msg: None)
    names = [canonical_solver(s) for s in solvers]
    methods = list(dict.fromkeys(Method(s, FLOATING if is_peer(s) else jacobian) for s in names))
    robots = []
    for setup in setups:
        tol = float(tolerance_m if tolerance_m is not None else setup.settings.tolerance_m)
        runs = run_rounds(
            setup,
            methods,
            tolerance_m=tol,
            repeat=repeat,
            warmup_knots=warmup_knots,
            progress=lambda msg, name=setup.robot.name: say(f"{name} {msg}"),
        )
        rows = [_bench_row(m, runs[m]) for m in methods]
        add_bench_ratios(rows)
        robots.append(
            {
                "scenario": getattr(setup, "name", "?"),
                "robot": setup.robot.name,
                "dof": setup.robot.nq,
                "knots": len(setup.plan),
                "tolerance_m": tol,
                "rows": rows,
            }
        )
    settings = {
        "scenarios": [getattr(s, "name", "?") for s in setups],
        "solvers": names,
        "jacobian": jacobian,
        "repeat": int(repeat),
        "warmup_knots": warmup_knots,
        "tolerance_m": tolerance_m,
        "timing": "median of full updates (update + error measurement), gc paused",
    }
    return {
        "robots": robots,
        "targets": check_targets(robots),
        "settings": settings,
        "environment": collect_environment(settings),
    }
