"""Solvers by name: ``qp``, ``qp:<backend>``, the pinv family, ``placo`` and ``pink``."""

from __future__ import annotations

import importlib
from collections.abc import Sequence
from typing import Any

from qpgait.errors import InputError, UnknownNameError
from qpgait.ik.base import WalkingIK
from qpgait.ik.pinv import METHODS, PinvStep
from qpgait.ik.qp import BoxFirstBackend, make_backend, qp_backend_names
from qpgait.ik.stack import TaskStack
from qpgait.robot import Robot

DEFAULT_QP = "daqp"  # the fastest exact backend measured here (see docs/results.md)

#: the peers' solvers: name → (package they need, "module:class" of their WalkingIK). The peers
#: sit above this layer (they build on ik.base and ik.stack), so the registry names them and loads
#: them on demand instead of importing them: a plugin table, the one late binding of the layers
#: (tests/test_layers.py)
PEER_SOLVERS = {
    "placo": ("placo", "qpgait.peers.placo_ik:PlacoIK"),
    "pink": ("pink", "qpgait.peers.pink_ik:PinkIK"),
}


def _peer_class(name: str):
    module, cls = PEER_SOLVERS[name][1].split(":")
    return getattr(importlib.import_module(module), cls)


def _peer_available(module: str) -> bool:
    try:
        __import__(module)
    except ImportError:
        return False
    return True


def available_solvers() -> list[str]:
    """Every solver name usable on this machine."""
    names = ["qp"] + [f"qp:{b}" for b in qp_backend_names()] + list(METHODS)
    names += [name for name, (package, _where) in PEER_SOLVERS.items() if _peer_available(package)]
    return names


def make_solver(
    name: str,
    robot: Robot,
    stack: TaskStack,
    options: dict[str, Any] | None = None,
    *,
    tasks: Sequence[Any] = (),
    constraints: Sequence[Any] = (),
) -> WalkingIK:
    """Build the walking IK solver called ``name`` for ``robot`` and ``stack``.

    Args:
        name: ``qp`` (= ``qp:daqp``), ``qp:<backend>``, a validation method, ``placo`` or ``pink``.
        robot: the robot.
        stack: the task stack (Jacobian kind inside; ignored by the floating-base peers).
        options: solver options (backend settings; ``step_limit`` [rad]; RDLS ``alpha0``, ``h_s``,
            ``schedule``; for plain ``qp``, ``reuse_jacobian`` (default True: the further updates
            of a knot reuse its first update's Jacobian and factorisation); ...), checked against
            the solver's schema (:func:`qpgait.ik.options.allowed_options`).
        tasks, constraints: user :class:`~qpgait.ik.contract.Task` s and
            :class:`~qpgait.ik.contract.Constraint` s added to every update (QP solvers only).

    Raises:
        UnknownNameError: an unknown solver name.
        InputError: an unknown option (the allowed ones listed), a wrong type or range.
    """
    from qpgait.ik.options import validate_options
    from qpgait.ik.solver import StanceIK

    if name in PEER_SOLVERS and not _peer_available(PEER_SOLVERS[name][0]):
        raise UnknownNameError(
            f"solver {name!r} needs the package {PEER_SOLVERS[name][0]}, which is not installed: "
            "pip install 'qpgait[peers]'"
        )
    if name not in available_solvers():
        raise UnknownNameError(f"unknown solver {name!r}; available: {', '.join(available_solvers())}")
    opts = validate_options(name, options)  # InputError: unknown option, wrong type or range
    step_limit = opts.pop("step_limit", None)
    if name == "qp" or name.startswith("qp:"):
        backend = DEFAULT_QP if name == "qp" else name.split(":", 1)[1]
        if backend not in qp_backend_names():
            raise UnknownNameError(f"unknown solver {name!r}; available: {', '.join(available_solvers())}")
        reuse = opts.pop("reuse_jacobian", True) if name == "qp" else False
        qp = make_backend(backend, **opts)
        if name == "qp":  # exact fast path: unconstrained Cholesky step when no bound is active
            qp = BoxFirstBackend(qp)
        label = "qp" if name == "qp" else f"qp:{backend}"
        return StanceIK(
            robot, stack, qp, name=label, step_limit=step_limit, reuse_jacobian=reuse, tasks=tasks,
            constraints=constraints,
        )  # fmt: skip
    if tasks or constraints:
        raise InputError(f"got {name!r}; user tasks and constraints need a QP solver (qp, qp:<backend>)")
    if name in METHODS:
        return StanceIK(
            robot,
            stack,
            PinvStep(name, robot.q_min, robot.q_max, **opts),
            name=name,
            step_limit=step_limit,
        )
    if name in PEER_SOLVERS and _peer_available(PEER_SOLVERS[name][0]):
        return _peer_class(name)(robot, stack, **opts)
    raise UnknownNameError(f"unknown solver {name!r}; available: {', '.join(available_solvers())}")
