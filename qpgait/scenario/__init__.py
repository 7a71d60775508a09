"""Scenario files in, results and figures out: what ``qpgait run`` does.

Typical use::

    from qpgait.scenario import execute, load_scenario, prepare_run, write_outputs

    setup = prepare_run(load_scenario("scenarios/paper24.yaml"), solver="rdls")
    result = execute(setup)
    write_outputs(setup, result, "runs/paper24-rdls-fjacobian")
"""

from __future__ import annotations

from qpgait.scenario.build import JACOBIANS, RunSetup, execute, prepare_run
from qpgait.scenario.outputs import (
    distance_walked,
    plan_document,
    summary_document,
    versions,
    write_outputs,
)
from qpgait.scenario.schema import Scenario, load_scenario, parse_scenario

__all__ = [
    "JACOBIANS",
    "RunSetup",
    "Scenario",
    "distance_walked",
    "execute",
    "load_scenario",
    "parse_scenario",
    "plan_document",
    "prepare_run",
    "summary_document",
    "versions",
    "write_outputs",
]
