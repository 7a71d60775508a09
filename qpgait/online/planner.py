"""Rolling footstep plan: steps a few ahead from a velocity command, a queue or a stop request.

Pure numerics over :mod:`qpgait.gait` (its :class:`~qpgait.gait.Step`, :class:`~qpgait.gait.Foothold`,
:class:`~qpgait.gait.FootstepPlan` and :func:`~qpgait.gait.zmp_at`): the placement rule is the
offline one (``docs/gait.md``, *Placement*), applied one step at a time from the command:

    m_{k+1} = m_k + R(θ_k + ψ/2) (v_x T, v_y T),   θ_{k+1} = θ_k + ψ,   ψ = ω T

with ``T`` the step period; step k lands its swing foot at ``m_{k+1} ± (w/2)`` sideways with yaw
``θ_{k+1}``. The first step of a walk is a half step (from the standing midline), a stop brings
the trailing foot alongside (the closing half step), exactly as :func:`~qpgait.gait.plan_footsteps`
does, so a constant command walked for n steps is the offline walk of n steps.

Steps that have started are *committed*: a replan never changes them (nor their timing); only
:meth:`RollingPlan.retarget` (a balance controller's step adjustment) moves the landing of the
step under way.
"""

from __future__ import annotations

import logging
import math
from collections import deque
from dataclasses import dataclass, replace

import numpy as np

from qpgait.errors import InputError, ParameterError, check_finite
from qpgait.gait import Foothold, FootstepPlan, GaitParameters, Step
from qpgait.gait.footsteps import (
    advance_midline,
    make_step,
    mean_heading,
    midline_of,
    offset_foothold,
    zmp_at,
)

__all__ = ["Command", "CommandLimits", "RollingPlan"]

log = logging.getLogger(__name__)


def _other(side: str) -> str:
    return "right" if side == "left" else "left"


@dataclass(frozen=True)
class Command:
    """A walking velocity command in the walking frame (x along the feet's mean heading, y left).

    Attributes:
        vx: forward speed [m/s].
        vy: leftward speed [m/s].
        yaw_rate: turning rate [rad/s] (positive: counter-clockwise seen from above).
    """

    vx: float = 0.0
    vy: float = 0.0
    yaw_rate: float = 0.0

    def __post_init__(self) -> None:
        for name in ("vx", "vy", "yaw_rate"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
                raise InputError(f"got {value!r}; must be a number", field=name)
            check_finite(name, value)
            object.__setattr__(self, name, float(value))


#: the default largest advance per step, as a fraction of the leg length (hip to sole, legs
#: straight): a quarter of the leg, the longest steps the shipped robots' plans keep balanced
STEP_LENGTH_PER_LEG = 0.25
#: ... and the largest sideways advance, as a fraction of the step width
LATERAL_PER_STEP_WIDTH = 0.3


@dataclass(frozen=True)
class CommandLimits:
    """Per-step bounds a command is clamped to (so that feet never cross nor over-reach).

    The walker's default (:meth:`for_robot`) scales them to the robot: ``step_length`` a quarter
    of its leg, ``lateral`` 0.3 of its step width.

    Attributes:
        step_length: largest |v_x T| [m] (midline advance per step).
        lateral: largest |v_y T| [m]; at most half the step width (the feet keep w/2 apart).
        yaw: largest |ω T| [rad] per step (< π/2).
    """

    step_length: float = 0.3
    lateral: float = 0.05
    yaw: float = 0.35

    def __post_init__(self) -> None:
        for name in ("step_length", "lateral", "yaw"):
            value = getattr(self, name)
            check_finite(name, value)
            if value < 0:
                raise ParameterError(f"got {value!r}; must be >= 0", field=name)
        if self.yaw >= math.pi / 2:
            raise ParameterError(f"got {self.yaw!r} rad; must be < pi/2", field="yaw")

    @classmethod
    def for_robot(cls, leg_length: float, step_width: float) -> CommandLimits:
        """The default limits of a robot with this leg length and step width [m]."""
        return cls(step_length=STEP_LENGTH_PER_LEG * leg_length, lateral=LATERAL_PER_STEP_WIDTH * step_width)


@dataclass
class _Planned:
    step: Step
    feet_before: dict[str, Foothold]
    mid_after: np.ndarray  # midline point after the landing [m] (2,)
    theta_after: float  # midline heading after the landing [rad]
    closing: bool


class RollingPlan:
    """The steps of an online walk in walker time (committed + planned), and their ZMP reference.

    Args:
        params: gait parameters (timing, width, lift, first swing, standing times); ``steps``,
            ``step_length`` and ``yaw_per_step`` are not used (the command gives them).
        left0, right0: the standing feet [m, rad].
        zmp_offset: standing ZMP from the feet midpoint in the walking frame [m] (2,): the home
            CoM's projection (``balanced`` plan).
        limits: command clamps.
    """

    def __init__(
        self,
        params: GaitParameters,
        left0: Foothold,
        right0: Foothold,
        zmp_offset: np.ndarray,
        limits: CommandLimits | None = None,
    ) -> None:
        self.params = params
        self.limits = limits or CommandLimits(lateral=LATERAL_PER_STEP_WIDTH * params.step_width)
        self.zmp_offset = np.asarray(zmp_offset, dtype=float).reshape(2)
        self.feet = {"left": left0, "right": right0}  # after the committed steps
        self.planned: list[_Planned] = []
        self.walk_start: float | None = None  # walker time of the walk's t = 0 [s]
        self.n_committed = 0
        self.queue: deque[Foothold] = deque()
        self.stop_at: int | None = None  # index of the closing step, once a stop is asked
        self.next_swing = params.first_swing
        self.version = 0  # bumped at every replan that changed the steps

    # ------------------------------------------------------------ state
    @property
    def walking(self) -> bool:
        """A walk is under way (started, its last step not yet over)."""
        return self.walk_start is not None

    @property
    def steps(self) -> list[Step]:
        return [p.step for p in self.planned]

    def standing_point(self, feet: dict[str, Foothold] | None = None) -> np.ndarray:
        """ZMP of standing on ``feet`` (default the current ones): midpoint + offset [m] (2,)."""
        f = self.feet if feet is None else feet
        heading = mean_heading(f["left"].yaw, f["right"].yaw)
        c, s = math.cos(heading), math.sin(heading)
        o = self.zmp_offset
        mid = 0.5 * np.array([f["left"].x + f["right"].x, f["left"].y + f["right"].y])
        return mid + np.array([c * o[0] - s * o[1], s * o[0] + c * o[1]])

    def start(self, t_walk0: float) -> None:
        """Begin a walk whose t = 0 is walker time ``t_walk0`` [s] (first step after
        ``params.start_standing``)."""
        self.walk_start = float(t_walk0)
        self.planned = []
        self.n_committed = 0
        self.stop_at = None
        self.next_swing = self.params.first_swing

    def request_stop(self, after_steps: int | None, t_now: float) -> None:
        """Close the walk: the next step not yet started (or step ``after_steps - 1`` if later)
        brings the trailing foot alongside. Before the first step has started: no walk at all."""
        if not self.walking:
            return
        first_free = self.n_committed
        if after_steps is not None:
            self.stop_at = max(first_free, int(after_steps) - 1)
        elif first_free == 0:
            log.info("stop before the first step: the walk is cancelled")
            self.walk_start = None
            self.planned = []
        else:
            self.stop_at = first_free

    # ------------------------------------------------------------ planning
    def _clamped(self, cmd: Command) -> tuple[float, float, float]:
        T, lim = self.params.step_period, self.limits
        lx = float(np.clip(cmd.vx * T, -lim.step_length, lim.step_length))
        ly = float(np.clip(cmd.vy * T, -lim.lateral, lim.lateral))
        psi = float(np.clip(cmd.yaw_rate * T, -lim.yaw, lim.yaw))
        return lx, ly, psi

    def commit(self, t_now: float) -> bool:
        """Commit the steps that have started by ``t_now`` [s]; True if one more did."""
        changed = False
        while (
            self.n_committed < len(self.planned)
            and self.planned[self.n_committed].step.t_start <= t_now + 1e-9
        ):
            p = self.planned[self.n_committed]
            self.feet = dict(p.feet_before)
            self.feet[p.step.swing] = p.step.swing_to
            self.next_swing = p.step.stance
            self.n_committed += 1
            changed = True
        return changed

    def replan(self, t_now: float, cmd: Command, horizon: float) -> None:
        """Re-plan every step not yet started, until the plan covers ``t_now + horizon`` [s]
        (or ends with its closing step). Committed steps are kept as they are."""
        if not self.walking:
            return
        del self.planned[self.n_committed :]
        if self.planned:
            last = self.planned[-1]
            feet = dict(last.feet_before)
            feet[last.step.swing] = last.step.swing_to
            mid, theta, closed = last.mid_after, last.theta_after, last.closing
        else:
            feet = dict(self.feet)
            mid, theta = midline_of(feet["left"], feet["right"])
            closed = False
        queue = list(self.queue)
        w = self.params.step_width
        while not closed:
            k = len(self.planned)
            if k > 0 and self.planned[-1].step.t_touchdown >= t_now + horizon:
                break
            swing = self.params.first_swing if k == 0 else _other(self.planned[-1].step.swing)
            stance = _other(swing)
            closing = self.stop_at is not None and k >= self.stop_at
            if closing:
                target = offset_foothold(swing, mid, theta, w)
                mid_next, theta_next = mid, theta
            elif queue and queue[0].side == swing and _lateral_ok(feet[stance], queue[0]):
                target = queue.pop(0)
                mid_next, theta_next = midline_of(target, feet[stance])
            else:
                mid_next, theta_next = advance_midline(mid, theta, *self._clamped(cmd))
                target = offset_foothold(swing, mid_next, theta_next, w)
            step = make_step(self.params, k, swing, feet, target, self.walk_start)
            self.planned.append(_Planned(step, dict(feet), mid_next, theta_next, closing))
            feet[swing] = target
            mid, theta, closed = mid_next, theta_next, closing
        self.version += 1

    def retarget(self, foothold: Foothold) -> Step:
        """Move the landing of the last committed step (the one under way) to ``foothold`` (its
        swing side), the step's timing kept — a balance controller's step adjustment; the steps
        not yet started are re-planned from it at the next :meth:`replan`. Returns the new step."""
        index = self.n_committed - 1
        if index < 0:
            raise ParameterError("no step under way to retarget", field="foothold")
        p = self.planned[index]
        if foothold.side != p.step.swing:
            raise ParameterError(
                f"got a {foothold.side} foothold for step {index}, whose swing foot is {p.step.swing}",
                field="foothold",
            )
        stance = p.step.stance_foot
        step = replace(p.step, swing_to=foothold)
        p.step = step
        p.mid_after, p.theta_after = midline_of(foothold, stance)
        self.feet[step.swing] = foothold
        del self.planned[self.n_committed :]
        self.version += 1
        return step

    def consume_queue(self) -> None:
        """Drop the queued footholds that committed steps used."""
        used = [p.step.swing_to for p in self.planned[: self.n_committed]]
        while self.queue and self.queue[0] in used:
            self.queue.popleft()

    # ------------------------------------------------------------ queries
    def finished(self, t_now: float) -> bool:
        """The walk's last (closing) step is over and its standing time has passed."""
        if not self.walking or not self.planned or not self.planned[-1].closing:
            return False
        return (
            self.n_committed == len(self.planned)
            and t_now >= self.planned[-1].step.t_end + self.params.end_standing - 1e-9
        )

    def end_walk(self) -> None:
        """Back to standing on the current feet (the walk is over)."""
        if self.planned:
            last = self.planned[-1].step
            self.feet = dict(self.planned[-1].feet_before)
            self.feet[last.swing] = last.swing_to
        self.walk_start = None
        self.planned = []
        self.n_committed = 0
        self.stop_at = None

    def current(self, t: float) -> tuple[Step | None, str]:
        """The step at time t and the phase: ``start`` (t <= first step start), ``step``
        (``t_start < t <= t_end``), ``end`` (after the last step) or ``stand`` (no walk)."""
        if not self.walking or not self.planned:
            return None, "stand"
        steps = self.planned
        if t <= steps[0].step.t_start + 1e-12:
            return steps[0].step, "start"
        lo = max(0, self.n_committed - 2)
        for p in steps[lo:]:
            if p.step.t_start < t <= p.step.t_end + 1e-12:
                return p.step, "step"
        if t > steps[-1].step.t_end:
            return steps[-1].step, "end"
        for p in steps:
            if p.step.t_start < t <= p.step.t_end + 1e-12:
                return p.step, "step"
        return steps[-1].step, "end"

    def zmp(self, t: np.ndarray) -> np.ndarray:
        """ZMP reference at walker times ``t`` [s] (the offline rule of :func:`zmp_at`) [m]."""
        t = np.asarray(t, dtype=float)
        if not self.walking or not self.planned:
            return np.broadcast_to(self.standing_point(), t.shape + (2,)).copy()
        lo = max(0, self.n_committed - 2)
        window = self.planned[lo:]
        before = window[0].feet_before
        last = window[-1]
        after = dict(last.feet_before)
        after[last.step.swing] = last.step.swing_to
        plan = FootstepPlan(
            params=self.params,
            left0=before["left"],
            right0=before["right"],
            steps=[p.step for p in window],
            duration=last.step.t_end + self.params.end_standing,
            t_first_step=window[0].step.t_start,
            final_left=after["left"],
            final_right=after["right"],
        )
        # (before the window's first step the breakpoints hold its feet_before's standing point:
        # only the past, since the window starts one step before the current one)
        return zmp_at(plan, t, self.zmp_offset)


def _lateral_ok(stance: Foothold, swing: Foothold) -> bool:
    _, y_rel, _ = swing.in_frame_of(stance)
    ok = y_rel > 0 if swing.side == "left" else y_rel < 0
    if not ok:
        log.warning("queued %r would cross the %s foot: ignored", swing, stance.side)
    return ok
