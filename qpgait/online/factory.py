"""Online walkers built from a scenario: the scenario layer's robot, task stack, gait, preview,
solver, tolerance and joint velocity limits handed to :class:`~qpgait.online.Walker`.

The walker itself is a library object that knows nothing of scenario files; this factory, used
by ``qpgait stream``, the benchmark and the MuJoCo loop, is where the two meet.

Example::

    walker, setup = walker_from_scenario("scenarios/paper24.yaml")
"""

from __future__ import annotations

from dataclasses import replace

from qpgait.online.walker import Walker, WalkerSettings
from qpgait.scenario import Scenario, load_scenario, prepare_run

__all__ = ["walker_from_scenario"]


def walker_from_scenario(
    scenario, *, settings: WalkerSettings | None = None, solver: str | None = None, cls: type = Walker
):
    """A walker for a scenario (path or :class:`~qpgait.scenario.Scenario`): its robot, task
    stack, gait timing, preview controller, solver, tolerance and joint velocity limits.

    Args:
        scenario: a scenario file's path, or a parsed scenario.
        settings: the walker's settings (its tolerance is the scenario's; its velocity limits the
            scenario's unless given).
        solver: a solver name instead of the scenario's.
        cls: the walker class (a subclass of :class:`~qpgait.online.Walker`).

    Returns:
        ``(walker, setup)``: the walker and the scenario's :class:`~qpgait.scenario.RunSetup`
        (whose ``plan`` is the offline plan of the scenario's own walk).
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    setup = prepare_run(scenario, solver=solver)
    s = settings or WalkerSettings()
    if s.velocity_limits is None and setup.settings.joint_velocity_limits is not None:
        s = replace(s, velocity_limits=setup.settings.joint_velocity_limits)
    s = replace(s, tolerance_m=setup.settings.tolerance_m)
    walker = cls(
        setup.robot,
        setup.stack,
        setup.plan.footsteps.params,
        setup.preview,
        com_offset=setup.com_offset,
        tension=scenario.gait.tension,
        swing_timing=scenario.gait.swing_timing,
        clearance=setup.plan.swing_plans[0].clearance if setup.plan.swing_plans else None,
        clearance_phase=scenario.gait.clearance_phase,
        solver=setup.solver_name,
        solver_options=setup.solver_options,
        settings=s,
        posture_weight=setup.settings.posture_weight,
    )
    return walker, setup
