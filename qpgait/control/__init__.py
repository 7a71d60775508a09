"""Closed-loop walking: the controller a robot runs once per control period, from the measured
state (base orientation and angular velocity, joints, foot forces) to joint targets and
feedforward torques, around the online walker (:mod:`qpgait.online`).

- :class:`Controller` — ``step(measured_state) -> ControlOutput``; the walker, the per-tick
  inverse dynamics, and the balance feedback.
- :mod:`qpgait.control.estimator` — leg odometry: CoM, CoM velocity, feet, DCM.
- :mod:`qpgait.control.stabilizer` — the ankle strategy: DCM feedback on the ZMP through the
  contact moments, saturated at the soles.
- :mod:`qpgait.control.step_adjust` — step adjustment: the landing moved by the DCM error the
  ankle cannot take back, within reach.
- :mod:`qpgait.control.trial` — one closed-loop MuJoCo walk with a pelvis push
  (:func:`run_walk`), the largest push survived (:func:`largest_push`).

See ``docs/control.md``.
"""

from qpgait.control.controller import Controller, ControllerSettings, ControlOutput, Reference
from qpgait.control.estimator import Estimate, MeasuredState, StateEstimator
from qpgait.control.stabilizer import BalanceReference, Contact, DcmStabilizer, StabilizerSettings
from qpgait.control.step_adjust import StepAdjustSettings, StepReach

__all__ = [
    "BalanceReference",
    "Contact",
    "ControlOutput",
    "Controller",
    "ControllerSettings",
    "DcmStabilizer",
    "Estimate",
    "MeasuredState",
    "Reference",
    "StabilizerSettings",
    "StateEstimator",
    "StepAdjustSettings",
    "StepReach",
]
