"""The perturbation benchmark (``qpgait robustness``): seeded MuJoCo trials of a walk under
pushes, model and actuator errors, other floors and sensor noise, the plan and the controller's
feedforward nominal; survival per category, the largest push per direction and gait phase.

:mod:`~qpgait.robustness.perturb` (the plant-side modifiers), :mod:`~qpgait.robustness.trials`
(what each trial perturbs, the controllers, the push search), :mod:`~qpgait.robustness.worker`
(one trial), :mod:`~qpgait.robustness.runner` (on Ray, journal and resume),
:mod:`~qpgait.robustness.report` (tables, JSON, the polar figure). Needs ``mujoco``, and ``ray``
and ``pyarrow`` (``pip install "qpgait[sim,sweep]"``); importing this package needs neither.
"""

from qpgait.robustness.perturb import Perturbation, PerturbedPlant, perturbed_model
from qpgait.robustness.runner import BenchmarkSpec, run_benchmark
from qpgait.robustness.trials import (
    CONTROLLERS,
    Controller,
    PushSettings,
    Ranges,
    bisect_push,
    register_controller,
)

__all__ = [
    "CONTROLLERS",
    "BenchmarkSpec",
    "Controller",
    "Perturbation",
    "PerturbedPlant",
    "PushSettings",
    "Ranges",
    "bisect_push",
    "perturbed_model",
    "register_controller",
    "run_benchmark",
]
