"""From a validated scenario to a ready-to-walk run: robot, gait plan, task stack and settings.

:func:`prepare_run` builds everything a walk needs (inspectable, nothing solved yet);
:func:`execute` makes the solver and walks the knot loop.
"""

from __future__ import annotations

import difflib
import logging
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from qpgait import limits
from qpgait.errors import InputError, UnknownNameError
from qpgait.gait import (
    Foothold,
    GaitParameters,
    GaitPlan,
    PreviewController,
    build_gait_plan,
    plan_footsteps,
)
from qpgait.gait.plan import default_clearance
from qpgait.ik import TaskStack, available_solvers, load_task_stack, make_solver
from qpgait.robot import Robot, builtin_robot_names, load_robot
from qpgait.scenario.schema import AUTO_STACK, FROM_HOME, Scenario, auto_stack
from qpgait.scenario.stacks import check_frames, check_stack_doc, stack_file, with_base
from qpgait.walk import KnotRecord, WalkResult, WalkSettings, home_com_offset, initial_footholds, walk

log = logging.getLogger(__name__)

__all__ = [
    "CHAPTER_OVERRIDES",
    "JACOBIANS",
    "RunCache",
    "RunSetup",
    "chapter_scenario",
    "execute",
    "prepare_run",
]

JACOBIANS = ("fjacobian", "conventional")
_clock = time.perf_counter


@dataclass
class RunSetup:
    """Everything a walk needs, built from a scenario (see :func:`prepare_run`).

    Attributes:
        scenario: the validated scenario.
        robot: the robot (joint-limit overrides applied).
        plan: the gait plan (knots with their targets).
        stack: the task stack, Jacobian kind applied.
        settings: tolerance [m], update budget, strictness.
        solver_name: solver name as given (``qp``, ``rdls``, ``qp:proxsuite``, ...).
        solver_options: keyword options of the solver.
        plan_time_s: time to plan the gait (footsteps, preview control, knots) [s].
        name: scenario name.
        robot_source: built-in robot name or absolute spec path.
        limits_overrides: ``{joint: [lower, upper]}`` [rad] applied to the robot.
        tasks_source: name of ``tasks/``, absolute path, or ``inline``.
        z_c: CoM height used by the preview control [m].
        com_offset: ``(x, y)`` CoM offset from the feet midpoint [m].
        preview: the preview controller of the plan (the second preview stage reuses it).
    """

    scenario: Scenario
    robot: Robot
    plan: GaitPlan
    stack: TaskStack
    settings: WalkSettings
    solver_name: str
    solver_options: dict[str, Any]
    plan_time_s: float
    name: str
    robot_source: str = ""
    limits_overrides: dict[str, list[float]] = field(default_factory=dict)
    tasks_source: str = ""
    z_c: float = 0.0
    com_offset: tuple[float, float] = (0.0, 0.0)
    preview: PreviewController | None = None

    @property
    def jacobian(self) -> str:
        """Jacobian kind of the stack (``fjacobian`` or ``conventional``)."""
        return self.stack.jacobian

    @property
    def default_out_dir(self) -> Path:
        """``runs/<scenario>-<solver>-<jacobian>/`` relative to the current directory (the name
        made safe for a path: see :func:`qpgait.outdir.safe_component`)."""
        from qpgait.outdir import default_run_dir

        return default_run_dir(self.name, self.solver_name, self.jacobian)


def _source(scenario: Scenario) -> str:
    return scenario.label


def _rewrap(exc: InputError, source: str, field_name: str) -> InputError:
    """The same error, naming the scenario file and field if it names no file itself."""
    if exc.source:
        return exc
    text = str(exc)
    if exc.field and text.startswith(f"{exc.field}: "):
        text = text[len(exc.field) + 2 :]
    return type(exc)(text, source=source, field=field_name)


def _strip_prefix(exc: InputError) -> str:
    """The message of ``exc`` without its ``source: field:`` prefix."""
    text = str(exc)
    for part in (exc.source, exc.field):
        if part and text.startswith(f"{part}: "):
            text = text[len(part) + 2 :]
    return text


def _resolve_path(value: str, base: Path) -> Path | None:
    """``value`` as an existing file, next to the scenario first, then from the current dir."""
    p = Path(value).expanduser()
    for candidate in [p] if p.is_absolute() else [base / p, p]:
        if candidate.is_file():
            return candidate.resolve()
    return None


class RunCache:
    """Where :func:`prepare_run` gets its robot and preview controller: built afresh here; a
    caller that runs many scenarios (a sweep worker) passes its own, which keeps them between runs.
    Cached objects must not be mutated by a run (qpgait's runs do not)."""

    def robot(self, ref: str | Path, limits, limits_source: str | None) -> Robot:
        return load_robot(ref, limits=limits, limits_source=limits_source)

    def preview(self, dt: float, z_c: float, g: float, preview_time: float, Qe: float, R: float):
        return PreviewController(dt, z_c, g=g, preview_time=preview_time, Qe=Qe, R=R)


def _looks_like_path(value: str) -> bool:
    """A robot spec path rather than a robot name: a ``.yaml``/``.yml`` file or a path separator."""
    seps = {"/", os.sep, *([os.altsep] if os.altsep else [])}
    return Path(value).suffix.lower() in (".yaml", ".yml") or any(sep in value for sep in seps)


def _robot_not_found(name: str, base: Path, src: str) -> InputError:
    """The message for a robot that is neither built in nor an existing spec file."""
    builtin = builtin_robot_names()
    if _looks_like_path(name):
        p = Path(name).expanduser()
        candidates = [p] if p.is_absolute() else [base / p, p]
        other = next((c for c in candidates if c.exists()), None)
        if other is not None:
            what = f"robot spec path {other.resolve()} is not a file"
        elif p.is_absolute():
            what = f"robot spec file not found: no file {p}"
        else:
            here, cwd = (base / p).resolve(), p.resolve()
            where = f"{here} (next to the scenario file)"
            where += f", nor {cwd} (from the current directory)" if cwd != here else ""
            what = f"robot spec file not found: no file {where}"
        return InputError(f"got {name!r}; {what}; built-in robots: {', '.join(builtin)}",
                          source=src, field="robot.name")
    near = difflib.get_close_matches(name, builtin, n=1)
    hint = f"; did you mean {near[0]!r}?" if near else ""
    return UnknownNameError(
        f"got {name!r}; unknown robot{hint} (built-in robots: {', '.join(builtin)}, "
        "or the path of a robot spec .yaml)",
        source=src,
        field="robot.name",
    )


def _load_robot(scenario: Scenario, cache: RunCache) -> tuple[Robot, str]:
    src = _source(scenario)
    name = scenario.robot.name
    if name in builtin_robot_names():
        ref: str | Path = name
    else:
        path = _resolve_path(name, scenario.base_dir)
        if path is None:
            raise _robot_not_found(name, scenario.base_dir, src)
        ref = path
    limits = scenario.robot.limits
    try:  # the scenario's limits replace the URDF's before the home posture is checked
        robot = cache.robot(ref, dict(limits) or None, src)
    except InputError as exc:
        if exc.source == src and exc.field and exc.field.startswith("limits."):  # the scenario's own
            raise type(exc)(_strip_prefix(exc), source=src, field=f"robot.{exc.field}") from None
        raise _rewrap(exc, src, "robot.name") from None
    return robot, str(ref)


def _stack_file_error(exc: InputError) -> InputError:
    """A task stack file's validation error, re-found by :func:`check_stack_doc` (which names the
    task's own field and what is allowed); ``exc`` itself when that finds nothing."""
    from qpgait.yamlio import load_yaml_file

    if not exc.source or not exc.field or not Path(exc.source).is_file():
        return exc
    try:
        check_stack_doc(load_yaml_file(exc.source, what="task stack"), exc.source)
    except InputError as better:
        return better
    return exc


def _load_stack(
    scenario: Scenario, jacobian: str | None, robot: Robot | None = None
) -> tuple[TaskStack, str]:
    """The task stack and where it came from; with ``robot``, its frame tasks' frames checked."""
    src = _source(scenario)
    tasks = scenario.tasks
    auto = tasks == AUTO_STACK
    if auto:
        tasks = auto_stack(scenario.robot.name)
    if isinstance(tasks, dict):
        base = tasks.get("base")
        tasks = with_base(tasks, scenario.base_dir, src)
        stack = check_stack_doc(tasks, src, prefix=("tasks",))
        stack = stack.model_copy(update={"name": stack.name or "inline"})
        where = f"inline on {base}" if isinstance(base, str) else "inline"
        if robot is not None:
            check_frames(stack, robot, src, prefix=("tasks",))
    else:
        path = _resolve_path(tasks, scenario.base_dir) if Path(tasks).suffix else None
        try:
            stack = load_task_stack(path or tasks)
        except InputError as exc:
            raise _rewrap(_stack_file_error(exc), src, "tasks") from None
        where = str(path) if path is not None else (f"auto: {tasks}" if auto else tasks)
        if robot is not None:
            check_frames(stack, robot, str(stack_file(tasks, path)))
    if jacobian is not None:
        if jacobian not in JACOBIANS:
            raise InputError(
                f"got {jacobian!r}; allowed: {', '.join(JACOBIANS)}", source=src, field="jacobian"
            )
        stack = stack.with_jacobian(jacobian)
    return stack, where


def _check_solver(name: str, src: str) -> None:
    names = available_solvers()
    if name not in names:
        near = difflib.get_close_matches(name, names, n=1)
        hint = f"; did you mean {near[0]!r}?" if near else ""
        raise UnknownNameError(
            f"got {name!r}; unknown solver{hint} (available: {', '.join(names)})",
            source=src,
            field="solver.name",
        )


CHAPTER_OVERRIDES: dict[str, dict[str, Any]] = {
    "gait": {"swing_timing": "linear", "standing_knots": False},
    "com": {"mode": "shifted"},
    "balance": {"second_stage": False, "velocity_limits": False},
    "": {"min_updates_per_knot": 0, "predict": False, "posture_weight": 0.0},
}
"""What ``--chapter`` changes in a scenario: the chapter's plan and update count (the balance of
the result is still analysed and reported)."""


def chapter_scenario(scenario: Scenario) -> Scenario:
    """The scenario in the chapter's mode (see :data:`CHAPTER_OVERRIDES`); keeps its source."""
    update: dict[str, Any] = dict(CHAPTER_OVERRIDES[""])
    for section in ("gait", "com", "balance"):
        update[section] = getattr(scenario, section).model_copy(update=CHAPTER_OVERRIDES[section])
    return scenario.model_copy(update=update)


def _plan(
    scenario: Scenario, robot: Robot, max_steps: int | None, cache: RunCache
) -> tuple[GaitPlan, float, tuple, PreviewController]:
    """The gait plan; returns (plan, z_c [m], com offset (x, y) [m], the preview controller)."""
    g, c = scenario.gait, scenario.com
    q0 = robot.q_home
    left0, right0 = initial_footholds(robot, q0)
    offset_home, z_home = home_com_offset(robot, q0)
    z_c = z_home if c.z_c == FROM_HOME else float(c.z_c)
    offset = tuple(float(v) for v in (offset_home if c.offset == FROM_HOME else c.offset))
    width = float(np.hypot(left0.x - right0.x, left0.y - right0.y))
    width = width if g.step_width == FROM_HOME else float(g.step_width)
    steps = g.steps if max_steps is None else max(1, min(g.steps, int(max_steps)))
    footholds = None
    if g.footholds is not None:
        footholds = tuple(Foothold(f.side, f.x, f.y, f.yaw) for f in g.footholds[:steps])
    params = GaitParameters(
        steps=steps,
        step_length=g.step_length,
        step_width=width,
        lift=g.lift,
        single_support=g.single_support,
        double_support=g.double_support,
        knots_per_step=g.knots_per_step,
        hold_knots=g.hold_knots,
        yaw_per_step=g.yaw_per_step,
        first_swing=g.first_swing,
        start_standing=g.start_standing,
        end_standing=g.end_standing,
        footholds=footholds,
    )
    preview = cache.preview(c.dt, z_c, c.g, c.horizon, c.weights.zmp, c.weights.jerk)
    plan = build_gait_plan(
        plan_footsteps(params, left0, right0),
        preview,
        tension=g.tension,
        com_offset=offset,
        swing_timing=g.swing_timing,
        standing_knots=g.standing_knots,
        com_mode=c.mode,
        clearance=default_clearance(g.lift, robot.leg_length) if g.clearance is None else g.clearance,
        clearance_phase=g.clearance_phase,
    )
    return plan, z_c, offset, preview


def prepare_run(
    scenario: Scenario,
    *,
    solver: str | None = None,
    jacobian: str | None = None,
    tolerance_mm: float | None = None,
    max_steps: int | None = None,
    chapter: bool = False,
    cache: RunCache | None = None,
) -> RunSetup:
    """Load the robot, plan the gait and set up the task stack and loop settings.

    Args:
        scenario: the validated scenario.
        solver: solver name overriding ``scenario.solver.name`` (its options are then dropped).
        jacobian: ``fjacobian`` or ``conventional``, overriding the stack's kind.
        tolerance_mm: acceptable position error [mm] overriding ``scenario.tolerance_mm``, > 0.
        max_steps: walk only the first ``max_steps`` steps (a shortened walk, for tests).
        chapter: the chapter's mode (:func:`chapter_scenario`): its plan and update count, no
            second preview stage and no velocity bounds.
        cache: where the robot and the preview controller come from (:class:`RunCache`).

    Returns:
        The :class:`RunSetup`.

    Raises:
        InputError: unknown robot, solver, task stack or joint; bad override values; gait
            parameters the planner rejects (named with the scenario file).
    """
    if chapter:
        scenario = chapter_scenario(scenario)
    src = _source(scenario)
    tol_mm = scenario.tolerance_mm if tolerance_mm is None else tolerance_mm
    if not limits.in_range("tolerance_mm", tol_mm):  # the scenario field's bounds, for the flag too
        raise InputError(
            f"got {tol_mm!r}; must be a number {limits.describe_range('tolerance_mm')}",
            source=src, field="tolerance_mm",
        )
    if max_steps is not None and (
        isinstance(max_steps, bool) or int(max_steps) != max_steps or max_steps < 1
    ):
        raise InputError(f"got {max_steps!r}; must be an integer >= 1", source=src, field="max_steps")
    solver_name = scenario.solver.name if solver is None else solver
    options = dict(scenario.solver.options) if solver is None or solver == scenario.solver.name else {}
    _check_solver(solver_name, src)
    cache = cache or RunCache()
    robot, robot_source = _load_robot(scenario, cache)
    stack, tasks_source = _load_stack(scenario, jacobian, robot)
    t0 = _clock()
    try:
        plan, z_c, offset, preview = _plan(scenario, robot, max_steps, cache)
    except InputError as exc:
        raise _rewrap(exc, src, f"gait.{exc.field}" if exc.field else "gait") from None
    plan_time = _clock() - t0
    b = scenario.balance
    v_limits = None
    if b.velocity_limits:
        v = np.asarray(robot.model.velocityLimit, dtype=float)
        v_limits = np.where(v > 0, b.velocity_margin * v, np.inf)  # a URDF without limits: none
    settings = WalkSettings(
        tolerance_m=float(tol_mm) * 1e-3,
        max_updates_per_knot=scenario.max_updates_per_knot,
        strict=scenario.strict,
        min_updates_per_knot=scenario.min_updates_per_knot,
        joint_velocity_limits=v_limits,
        predict=scenario.predict,
        posture_weight=scenario.posture_weight,
    )
    log.info(
        "%s: %s, %d knots (%d moving), solver %s, %s, tolerance %.3g mm, planned in %.1f ms",
        scenario.name,
        robot.name,
        len(plan),
        plan.n_moving,
        solver_name,
        stack.jacobian,
        tol_mm,
        plan_time * 1e3,
    )
    return RunSetup(
        scenario=scenario,
        robot=robot,
        plan=plan,
        stack=stack,
        settings=settings,
        solver_name=solver_name,
        solver_options=options,
        plan_time_s=plan_time,
        name=scenario.name,
        robot_source=robot_source,
        limits_overrides={j: [float(lo), float(hi)] for j, (lo, hi) in scenario.robot.limits.items()},
        tasks_source=tasks_source,
        z_c=float(z_c),
        com_offset=(float(offset[0]), float(offset[1])),
        preview=preview,
    )


def _make_solver(setup: RunSetup):
    try:
        return make_solver(setup.solver_name, setup.robot, setup.stack, setup.solver_options)
    except InputError as exc:
        raise _rewrap(exc, _source(setup.scenario), "solver.options") from None
    except TypeError as exc:  # an option the solver does not take
        raise InputError(
            f"{exc}; options given: {sorted(setup.solver_options)}",
            source=_source(setup.scenario),
            field="solver.options",
        ) from None


def execute(setup: RunSetup, *, progress: Callable[[KnotRecord, int], None] | None = None) -> WalkResult:
    """Make the solver, walk every knot of the plan, and judge (and correct) its balance.

    With ``balance.analyse`` the solved walk's whole-body dynamics are analysed
    (:mod:`qpgait.dynamics`); with ``balance.second_stage`` as well, Kajita's second preview stage
    corrects the CoM and the walk is solved again, up to ``balance.passes`` times, and
    ``setup.plan`` becomes the corrected plan that was walked. The result carries the balance
    figures (``result.balance``, ``result.balance_report``, ``result.second_stage``).

    Args:
        setup: from :func:`prepare_run`.
        progress: called after each knot of the first pass with (record, number of planned knots).

    Returns:
        The :class:`~qpgait.walk.WalkResult` (partial if interrupted or strict-stopped; see its
        ``stopped``), with ``plan_time_s`` set.
    """
    ik = _make_solver(setup)
    robot = setup.robot
    first = [True]

    def solve(plan: GaitPlan) -> WalkResult:
        solver = ik if first[0] else _make_solver(setup)
        res = walk(
            plan,
            solver,
            robot,
            stack=setup.stack,
            settings=setup.settings,
            progress=progress if first[0] else None,
        )
        first[0] = False
        if res.stopped == "interrupted":
            raise _WalkInterruptedError(res)
        return res

    try:
        result = _walk_and_balance(setup, solve)
    except _WalkInterruptedError as stop:
        result = stop.result
        if stop.plan is not None:
            setup.plan = stop.plan
    result.plan_time_s = setup.plan_time_s
    log.info(
        "%s: %d/%d knots, %d updates, %d failed%s",
        setup.name,
        len(result.knots),
        result.n_planned,
        result.iterations_total,
        len(result.failed_knots),
        f", stopped: {result.stopped}" if result.stopped else "",
    )
    if result.balance is not None:
        bal = result.balance
        log.info(
            "%s: multibody ZMP within %.1f mm of the reference, margin %.1f mm (%d second-stage passes)",
            setup.name,
            1e3 * (bal.get("zmp_error_max_m") or float("nan")),
            1e3 * (bal.get("zmp_margin_min_m") or float("nan")),
            max(0, len(result.second_stage) - 1),
        )
    return result


class _TooShortError(Exception):
    """Fewer than two knots solved: no motion to analyse."""

    def __init__(self, result: WalkResult) -> None:
        self.result = result


class _WalkInterruptedError(Exception):
    """Ctrl-C or SIGTERM during a walk: the result to keep (and its plan, when not setup.plan)."""

    def __init__(self, result: WalkResult, plan: GaitPlan | None = None) -> None:
        self.result = result
        self.plan = plan


def _walk_and_balance(setup: RunSetup, solve: Callable[[GaitPlan], WalkResult]) -> WalkResult:
    from qpgait.dynamics import analyse_walk, second_preview_stage

    robot, b = setup.robot, setup.scenario.balance
    if not b.analyse:
        return solve(setup.plan)
    model = robot.floating_model()
    dt = b.dt

    def analyse(plan: GaitPlan, res: WalkResult, zmp_only: bool = True):
        return analyse_walk(robot, plan, res, dt=dt, model=model, zmp_only=zmp_only)

    if b.second_stage and b.passes > 0 and setup.preview is not None and len(setup.plan) >= 2:

        def analyse_some(plan: GaitPlan, res: WalkResult):
            if len(res.knots) < 2:  # nothing to interpolate: stop here, the walk is what it is
                raise _TooShortError(res)
            return analyse(plan, res)

        try:
            stage = second_preview_stage(
                setup.plan, setup.preview, solve, analyse_some, passes=b.passes, target_m=b.target_mm * 1e-3
            )
        except _TooShortError as short:
            return short.result
        except _WalkInterruptedError as stop:
            kept = getattr(stop, "second_stage_best", None)
            if kept is None:  # the first pass: what was solved is all there is
                raise
            plan, res = kept  # a later pass: the best complete pass, marked stopped
            res.stopped = "interrupted"
            res.second_stage_note = "interrupted during the second preview stage; the best pass is kept"
            raise _WalkInterruptedError(res, plan) from None
        setup.plan, result, motion = stage.plan, stage.result, stage.motion
        result.second_stage = [p.as_dict() for p in stage.passes]
        if len(stage.passes) == 1 and result.failed_knots:
            result.second_stage_note = (
                "second preview stage not applied: the first pass's IK failed knots (a walk the IK does "
                "not follow is not corrected)"
            )
    else:
        result, motion = solve(setup.plan), None
        if not result.knots or len(result.knots) < 2:
            return result
    _, report = analyse_walk(robot, setup.plan, result, dt=dt, model=model, motion=motion)
    result.balance_report = report
    result.balance = report.summary()
    result.balance["thin_margin_m"] = b.thin_margin_mm * 1e-3
    return result
