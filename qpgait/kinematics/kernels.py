"""qpgait's optional compiled kernels for the knot check and update, and whether they are in use.

A knot check (forward kinematics, task errors, their norms) is, after pinocchio's pass over the
tree, some twenty small NumPy operations on 3-vectors and 3×3 matrices, each costing about a
microsecond of call overhead for a few dozen flops. ``qpgait/kinematics/_kernels.c`` does the
same arithmetic in one C call per step, on the same arrays:

* ``PoseKernel``: the base pose from the stance foot, the task points in base and world
  coordinates, the swing foot's rotation (:meth:`StanceKinematics.update`);
* ``ErrorKernel``: the stacked task errors (positions, two matrix logarithms) and their block
  norms (:meth:`qpgait.ik.problem.ProblemBuilder.fill_errors`);
* ``StackKernel``: the stacked F-Jacobian or conventional row blocks of an update
  (:meth:`StanceKinematics.stacked`).

They are built with the package when a C compiler is present (``pip install`` compiles them; a
failure to compile is not an error). Without them, or with the environment variable
``QPGAIT_NO_KERNELS=1`` set when a solver is made, qpgait computes the same with NumPy; the tests
check that both give the same numbers.
"""

from __future__ import annotations

import importlib
import logging
import os

log = logging.getLogger(__name__)

#: the interface of _kernels.c this module calls (its ABI constant); bump both together
_ABI = 2

_NOT_BUILT = "not built: no C compiler at install, or a checkout not installed with pip"
try:  # (importlib: a from-import inside the half-initialised package would hide a missing module)
    _kernels = importlib.import_module("qpgait.kinematics._kernels")
except ImportError as exc:  # built without a C compiler (or a build that does not load): NumPy
    _kernels = None
    absent = isinstance(exc, ModuleNotFoundError) and exc.name == "qpgait.kinematics._kernels"
    _missing = _NOT_BUILT if absent else f"not loaded: {exc}"
else:
    _missing = None
    if getattr(_kernels, "ABI", None) != _ABI:  # an older in-place build (pip install -e . not rerun)
        _missing = f"stale build (ABI {getattr(_kernels, 'ABI', None)}, need {_ABI}): pip install -e . again"
        log.warning("qpgait/kinematics/_kernels: %s; using NumPy", _missing)
        _kernels = None

#: set (to anything but "" or "0") to use the NumPy path even where the kernels are built
DISABLE_VARIABLE = "QPGAIT_NO_KERNELS"


def available() -> bool:
    """Whether the compiled kernels were built with this installation."""
    return _kernels is not None


def enabled() -> bool:
    """Whether new kinematics and problem builders use the compiled kernels: built, and not
    switched off by :data:`DISABLE_VARIABLE`."""
    return _kernels is not None and os.environ.get(DISABLE_VARIABLE, "") in ("", "0")


def status() -> str:
    """One line for reports: ``compiled``, or ``numpy (<why>)`` — not built (no C compiler at
    install), a build that does not load, a stale build, or ``QPGAIT_NO_KERNELS set``."""
    if _kernels is None:
        return f"numpy ({_missing})"
    return "compiled" if enabled() else f"numpy ({DISABLE_VARIABLE} set)"


def pose_kernel(*args):
    """A ``PoseKernel`` bound to the given arrays (see ``_kernels.c``), or None if not enabled."""
    return _kernels.PoseKernel(*args) if enabled() else None


def stack_kernel(*args):
    """A ``StackKernel`` bound to the given arrays (see ``_kernels.c``), or None if not enabled."""
    return _kernels.StackKernel(*args) if enabled() else None


def error_kernel(*args):
    """An ``ErrorKernel`` bound to the given arrays (see ``_kernels.c``), or None if not enabled."""
    return _kernels.ErrorKernel(*args) if enabled() else None
