"""When an IK target counts as reached: the one convergence check.

The knot loop (:mod:`qpgait.walk.loop`), the solver's reused-step prediction
(:class:`~qpgait.ik.StanceIK`) and the online walker all decide with :class:`ConvergenceCheck`:
which errors are checked (a task's ``converge``; a user task's too), which rows of them (a task's
``mask``: a task that controls x and y of a point is not failed by its z), which are angles
(against the angular tolerance, positions against the position tolerance), for the stack's block
tasks, its ``frames:`` tasks and user tasks alike. A solver's vectorised block norms
(:meth:`~qpgait.ik.WalkingIK.error_norms`) and its error dictionary
(:meth:`~qpgait.ik.WalkingIK.measure`) give the same verdict.

Example::

    check = ConvergenceCheck(stack, tolerance_m=2e-4, angular_tolerance_rad=2e-4 / robot.leg_length)
    ok, worst_m = check.evaluate(ik, targets)
"""

from __future__ import annotations

from collections.abc import Iterable
from math import sqrt

import numpy as np

from qpgait.ik.stack import ANGULAR_BLOCKS, TaskStack

__all__ = ["ANGULAR_BLOCKS", "ConvergenceCheck", "angular_blocks"]


def angular_blocks(stack: TaskStack | None = None, tasks: Iterable = ()) -> frozenset[str]:
    """Names of the error norms that are angles [rad]: the built-in blocks' (base orientation and
    the swing foot's rotation), a stack's orientation frame tasks and the ``<name>_rot`` part of
    its unmasked pose tasks, and user tasks with ``angular`` set."""
    out = set(ANGULAR_BLOCKS)
    if stack is not None:
        for name, spec in stack.frames.items():
            if spec.type == "orientation":
                out.add(name)
            elif spec.type == "pose" and spec.mask is None:
                out.add(f"{name}_rot")
    out.update(t.name for t in tasks if getattr(t, "angular", False))
    return frozenset(out)


class ConvergenceCheck:
    """Which errors must be under the tolerance, with which threshold (see the module docstring).

    Args:
        stack: the task stack (None: every error is checked).
        tolerance_m: acceptable position error [m], > 0.
        angular_tolerance_rad: acceptable orientation error [rad], > 0.
        tasks: user tasks (:class:`~qpgait.ik.contract.Task`): checked when ``converge``.
    """

    def __init__(
        self, stack: TaskStack | None, tolerance_m: float, angular_tolerance_rad: float, tasks: Iterable = ()
    ):
        tasks = tuple(tasks)
        self.tol, self.ang_tol = float(tolerance_m), float(angular_tolerance_rad)
        self.names: set[str] | None = None  # None: all checked
        self.unchecked: set[str] = set()  # user tasks that do not converge (when all are checked)
        self._rows: dict[str, np.ndarray] = {}
        self._swing_rows = (slice(0, 3), slice(3, 6))
        self._split: set[str] = set()  # 6-row tasks reported as <name> (position) and <name>_rot
        self._thr_cache: dict[tuple[str, ...], tuple[tuple[float, ...], tuple[bool, ...]]] = {}
        self._last_names: tuple[str, ...] | None = None
        self._last_thr: tuple[tuple[float, ...], tuple[bool, ...]] | None = None
        self.angular = set(angular_blocks(stack, tasks))
        if stack is not None:
            self.names = {n for n, s in stack.tasks.items() if s.converge}
            self.names |= {n for n, s in stack.frames.items() if s.converge}
            for name, spec in stack.frames.items():
                if spec.type == "pose" and spec.mask is None:
                    self._split.add(name)
            for name, spec in stack.tasks.items():
                if spec.mask is None:
                    continue
                rows = np.asarray(spec.mask, dtype=int)
                if name == "swing_foot":
                    self._swing_rows = (rows[rows < 3], rows[rows >= 3])
                else:
                    self._rows[name] = rows
        for task in tasks:
            if task.converge:
                if self.names is not None:
                    self.names.add(task.name)
            elif self.names is None:
                self.unchecked.add(task.name)

    @classmethod
    def for_solver(
        cls, ik, stack: TaskStack | None, tolerance_m: float, angular_tolerance_rad: float
    ) -> ConvergenceCheck:
        """The check of solver ``ik`` under ``stack``: its user tasks (``ik.extra_tasks``, if
        any) checked as the stack's are. What the knot loop and the online walker call."""
        return cls(stack, tolerance_m, angular_tolerance_rad, getattr(ik, "extra_tasks", ()))

    # ------------------------------------------------------------------ what is checked
    def is_checked(self, name: str) -> bool:
        """Whether the norm called ``name`` (``swing_foot_rot`` and ``<pose task>_rot`` included)
        must be under its tolerance."""
        base = name[:-4] if name.endswith("_rot") and name[:-4] in self._split | {"swing_foot"} else name
        if base in self.unchecked:
            return False
        return self.names is None or base in self.names

    def threshold(self, name: str) -> float:
        """The tolerance of the norm ``name`` [m or rad]; infinite when it is not checked."""
        if not self.is_checked(name):
            return float("inf")
        return self.ang_tol if name in self.angular else self.tol

    def thresholds(self, names: tuple[str, ...]) -> tuple[tuple[float, ...], tuple[bool, ...]]:
        """Per block name: its tolerance, and whether it is a checked position (for the largest
        checked position error). Cached per names tuple."""
        cached = self._thr_cache.get(names)
        if cached is None:
            thr = tuple(self.threshold(n) for n in names)
            pos = tuple(t < float("inf") and n not in self.angular for n, t in zip(names, thr))
            cached = self._thr_cache[names] = (thr, pos)
        return cached

    def position_blocks(self, names: tuple[str, ...]) -> list[int]:
        """Indices of the checked position blocks among ``names``."""
        return [i for i, p in enumerate(self.thresholds(tuple(names))[1]) if p]

    # ------------------------------------------------------------------ norms and verdicts
    def norms(self, errors: dict[str, np.ndarray]) -> dict[str, float]:
        """Error norms of a :meth:`~qpgait.ik.WalkingIK.measure` dictionary, masked rows only
        (the 6-row swing foot and unmasked pose tasks as position and ``_rot`` norms)."""
        out = {}
        rows = self._rows
        for name, e in errors.items():
            if name == "posture":
                continue
            if name == "swing_foot":
                p, r = e[self._swing_rows[0]], e[self._swing_rows[1]]
                out["swing_foot"] = sqrt(p.dot(p))
                out["swing_foot_rot"] = sqrt(r.dot(r))
            elif name in self._split:
                p, r = e[:3], e[3:]
                out[name] = sqrt(p.dot(p))
                out[f"{name}_rot"] = sqrt(r.dot(r))
            else:
                if name in rows:
                    e = e[rows[name]]
                out[name] = sqrt(e.dot(e))
        return out

    def check(self, norms: dict[str, float]) -> tuple[bool, float]:
        """(all checked norms under their tolerance, largest checked position error [m]); a
        non-finite norm fails, and makes the error NaN (diverged)."""
        names = tuple(norms)
        return self.check_values(names, list(norms.values()))

    def check_values(self, names: tuple[str, ...], values: list[float]) -> tuple[bool, float]:
        """:meth:`check` of norms given as a names tuple and a list of floats."""
        if names is not self._last_names:
            self._last_names = names
            self._last_thr = self.thresholds(names)
        thr, pos = self._last_thr
        ok, worst = True, 0.0
        for v, t, p in zip(values, thr, pos):  # a handful of blocks: Python floats beat NumPy
            if not v <= t:  # NaN fails too
                ok = False
            if p and v > worst:
                worst = v
        if not ok and any(v != v for v in values):
            worst = float("nan")  # diverged: the loop stops on a non-finite error
        return ok, worst

    def evaluate(self, ik, targets) -> tuple[bool, float]:
        """(converged, largest checked position error [m]) of solver ``ik`` at ``targets``: its
        vectorised ``error_norms`` when it has them, else its ``measure()`` dictionary."""
        fast = getattr(ik, "error_norms", None)
        result = None if fast is None else fast(targets)
        if result is None:
            return self.check(self.norms(ik.measure(targets)))
        names, norms = result
        return self.check_values(names, norms.tolist())

    def off(self, norms: dict[str, float]) -> list[str]:
        """The checked norms over their tolerance, largest first (``swing_foot 0.35 mm``)."""
        out = []
        for name, v in sorted(norms.items(), key=lambda kv: -kv[1]):
            if not self.is_checked(name) or v <= self.threshold(name):
                continue
            out.append(f"{name} {v * 1e3:.3g} {'mrad' if name in self.angular else 'mm'}")
        return out
