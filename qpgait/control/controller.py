"""The closed-loop walking controller: the online walker, its feedforward, and the balance
feedback — one :meth:`Controller.step` per control period, from the measured state to joint
targets and feedforward torques.

Per period:

1. **Reference.** The walker (:class:`qpgait.online.Walker`) ticks; its posture goes through the
   per-tick inverse dynamics (:class:`qpgait.sim.feedforward.TickFeedforward`: base placed from
   the stance foot, RNEA, contact wrenches), which needs the tick after the one it completes:
   the controller runs the walker two ticks ahead of the period it serves.
2. **Estimate.** Leg odometry on the measured state (:mod:`qpgait.control.estimator`): CoM, CoM
   velocity, the feet.
3. **Ankle strategy.** The DCM error relative to the support moves the ZMP inside the support
   polygon through the contact moments (:mod:`qpgait.control.stabilizer`); its joint torques
   are added to the feedforward.
4. **Step adjustment** (:mod:`qpgait.control.step_adjust`): the error predicted at the next
   touchdown moves that landing, within reach, through the walker's footstep replanning
   (:meth:`~qpgait.online.Walker.retarget_landing`); the walker's ZMP reference, CoM and next
   steps follow.

The output is the servo reference of the period ``[t, t + dt]``: joint targets and velocities at
both ends (drives interpolate set points) and the feedforward torque.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

from qpgait.control.estimator import Estimate, MeasuredState, StateEstimator
from qpgait.control.stabilizer import BalanceReference, DcmStabilizer, StabilizerSettings
from qpgait.control.step_adjust import (
    StepAdjustSettings,
    StepReach,
    clamp_to_reach,
    excess,
    keep_direction,
    landing_correction,
    still_diverging,
)
from qpgait.gait import Foothold

__all__ = ["ControlOutput", "Controller", "ControllerSettings", "Reference"]

log = logging.getLogger(__name__)

#: gravity [m/s²]
G = 9.81


@dataclass(frozen=True)
class ControllerSettings:
    """Settings of :class:`Controller`.

    Attributes:
        stabilizer: the ankle strategy (:class:`~qpgait.control.stabilizer.StabilizerSettings`);
            ``enabled=False``: the walker's motion open loop.
        step_adjustment: the step adjustment (:class:`~qpgait.control.step_adjust.StepAdjustSettings`);
            ``enabled=False``: the ankle strategy alone.
        feedforward: add the reference's inverse-dynamics torques.
        sole_polygon: saturate the ZMP at the soles (else at ``max_shift`` only, the earlier
            stabilizer's rule).
    """

    stabilizer: StabilizerSettings = field(default_factory=StabilizerSettings)
    step_adjustment: StepAdjustSettings = field(default_factory=lambda: StepAdjustSettings(enabled=False))
    feedforward: bool = True
    sole_polygon: bool = True

    #: the named controllers' ``max_shift`` [m]: large, the soles bound the ZMP
    POLYGON_MAX_SHIFT = 1.0
    #: … and their soles' edge margin [-]: the ZMP asked for stays this far inside the edge
    #: (commanded at the very edge, the foot starts to roll about it)
    POLYGON_EDGE_MARGIN = 0.3

    @classmethod
    def named(cls, name: str) -> ControllerSettings:
        """``open`` (no feedback), ``ankle`` (the stabilizer, its ZMP bounded by the soles only)
        or ``step`` (that and the step adjustment)."""
        from qpgait.errors import InputError

        if name == "open":
            return cls(stabilizer=StabilizerSettings(enabled=False))
        polygon = StabilizerSettings(max_shift=cls.POLYGON_MAX_SHIFT, edge_margin=cls.POLYGON_EDGE_MARGIN)
        if name == "ankle":
            return cls(stabilizer=polygon)
        if name == "step":
            return cls(stabilizer=polygon, step_adjustment=StepAdjustSettings())
        raise InputError(f"got controller {name!r}; must be one of open, ankle, step", field="controller")


class Reference(NamedTuple):
    """One tick's reference: time [s], joint targets [rad], velocities [rad/s], feedforward
    torques [N·m] (or None), the base's planned pose (4×4), the stance side, the stabilizer's
    reference (:class:`~qpgait.control.stabilizer.BalanceReference`, or None)."""

    t: float
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray | None
    T_world_base: np.ndarray
    stance: str
    balance: BalanceReference | None = None


class ControlOutput(NamedTuple):
    """The servo reference of one period ``[t, t + dt]``: joint targets [rad] and velocities
    [rad/s] at its start and end, the feedforward torque [N·m] (reference + feedback), and the
    references themselves."""

    t: float
    q_target: np.ndarray
    qd_target: np.ndarray
    tau_ff: np.ndarray
    q_target_end: np.ndarray
    qd_target_end: np.ndarray
    reference: Reference
    reference_end: Reference


class Controller:
    """Closed-loop walking: see the module's text.

    Args:
        walker: a fresh :class:`~qpgait.online.Walker` (its time is the controller's); give it
            commands (``command``, ``start``, ``stop``, ``queue``) as usual.
        settings: :class:`ControllerSettings`.
        soles: side → (length, width) of the sole rectangles [m]; default from the robot
            (:func:`qpgait.sim.model.sole_geometry`).
        jump_acceleration: the feedforward's reference-jump threshold [m/s²]
            (:class:`~qpgait.sim.feedforward.TickFeedforward`).

    Attributes:
        adjustments: every landing moved: ``(t [s], step index, "current" | "next", Foothold,
            distance from the planned landing [m])``.
        last_estimate: the last :class:`~qpgait.control.estimator.Estimate`.
    """

    def __init__(
        self,
        walker,
        settings: ControllerSettings | None = None,
        *,
        soles=None,
        jump_acceleration: float = 9.81,
    ) -> None:
        from qpgait.sim.feedforward import TickFeedforward

        self.walker = walker
        self.settings = s = settings or ControllerSettings()
        robot = self.robot = walker.robot
        stance0 = walker._stance
        self.feedforward = TickFeedforward(
            robot, walker.dt, walker.plan.feet[stance0].T, balance=s.stabilizer.enabled,
            jump_acceleration=jump_acceleration,
        )  # fmt: skip
        if soles is None and s.sole_polygon:
            from qpgait.sim.model import sole_geometry

            soles = {side: (b.length, b.width) for side, b in sole_geometry(robot).items()}
        self.soles = soles
        self.stabilizer = DcmStabilizer(robot.mass, G, s.stabilizer, soles if s.sole_polygon else None)
        self.estimator = StateEstimator(
            robot, walker.plan.feet[stance0].position, stance0, model=self.feedforward.model
        )
        adj = s.step_adjustment
        leg = float(robot.leg_length)
        self.reach = adj.reach or StepReach.for_robot(leg, walker.params.step_width)
        self.threshold = adj.threshold if adj.threshold is not None else adj.threshold_per_leg * leg
        self.min_change = adj.min_change if adj.min_change is not None else adj.min_change_per_leg * leg
        self.adjustments: list[tuple] = []
        self._planned: dict[int, object] = {}  # step index → its landing before any adjustment
        self._moves: dict[int, tuple] = {}  # step index → (t [s], dx, dy [m]) of its last move
        self._first_move: dict[int, np.ndarray] = {}  # step index → its first move (dx, dy) [m]
        # the excesses since the last move or step change: (t [s], step index, excess [m] (2,))
        self._excess: list[tuple[float, int, np.ndarray]] = []
        self.last_estimate: Estimate | None = None
        self._pending: tuple[float, np.ndarray, str] | None = None  # the tick push() completes next
        self._refs: list[Reference] = []
        self.track_rest()

    @classmethod
    def from_scenario(cls, scenario, settings: ControllerSettings | None = None, *, walker_settings=None):
        """A controller on a fresh walker of ``scenario`` (path or Scenario); ``(controller, setup)``."""
        from qpgait.online import Walker

        walker, setup = Walker.from_scenario(scenario, settings=walker_settings)
        return cls(walker, settings), setup

    # ------------------------------------------------------------------ the reference
    def track_rest(self) -> Reference:
        """The reference of standing at rest in the walker's posture (its time 0)."""
        w = self.walker
        T_b, qd, tau = self.feedforward.push(w.q0, w._stance)
        ref = Reference(0.0, w.q0, qd, tau if self.settings.feedforward else None, T_b, w._stance,
                        self.feedforward.last_balance)  # fmt: skip
        self._pending = (0.0, w.q0, w._stance)
        self._refs = [ref]
        return ref

    def track(self, o) -> Reference:
        """Take the walker's tick ``o`` (:class:`~qpgait.online.TickOutput`); returns the
        reference of the tick before it, which it completes."""
        T_b, qd, tau = self.feedforward.push(o.q, o.stance)
        t_p, q_p, s_p = self._pending
        ref = Reference(t_p, q_p, qd, tau if self.settings.feedforward else None, T_b, s_p,
                        self.feedforward.last_balance)  # fmt: skip
        self._pending = (o.t, o.q, o.stance)
        self._refs.append(ref)
        del self._refs[:-3]
        return ref

    # ------------------------------------------------------------------ feedback
    def feedback(self, state: MeasuredState, ref: Reference) -> np.ndarray | None:
        """The balance feedback torques [N·m] (nq,) for the period starting at ``state.t``
        against its reference ``ref`` (None: nothing to add); moves the walker's next landing
        when the step adjustment is on."""
        est = self.last_estimate = self.estimator.estimate(state)
        if ref.balance is None or not self.settings.stabilizer.enabled:
            return None
        tau = self.stabilizer.torques(
            ref.balance, est.p_world_com, est.v_world_com, est.p_world_feet, 0.0, est.yaw_world_feet
        )
        if tau is not None and self.settings.step_adjustment.enabled:
            self._adjust(ref, state.t)
        return tau

    def shift_bounds(self, ref: BalanceReference) -> tuple[np.ndarray, np.ndarray]:
        """Per world axis, the least and largest ZMP shift the ankle strategy can make [m] (2,),
        (2,): the support polygon around the support point, within ``max_shift``."""
        m = self.settings.stabilizer.max_shift
        lo, hi = np.full(2, -m), np.full(2, m)
        if self.stabilizer.soles is not None and ref.contacts:
            corners, support = self.stabilizer.support_polygon(ref)
            lo = np.maximum(lo, corners.min(axis=0) - support)
            hi = np.minimum(hi, corners.max(axis=0) - support)
        return np.minimum(lo, 0.0), np.maximum(hi, 0.0)

    def _adjust(self, ref: Reference, t: float) -> None:
        """The step adjustment of one period (see :mod:`qpgait.control.step_adjust`)."""
        w = self.walker
        which = w.adjustable_step()
        if which is None:
            return
        step, kind, _t0 = which
        if kind != "current" and not self.settings.step_adjustment.next_step:
            return
        if t < step.t_liftoff:  # in the double support the error is the weight transfer's too
            return
        st = self.stabilizer
        adj = self.settings.step_adjustment
        lo, hi = self.shift_bounds(ref.balance)
        x_now = excess(st.last_error, lo, hi)
        hist = self._excess
        if hist and hist[-1][1] != step.index:
            hist.clear()
        hist.append((t, step.index, x_now))
        e_td = landing_correction(st.last_error, st.last_omega, step.t_touchdown - t, lo, hi)
        if adj.growth_window > 0.0:  # only along an axis whose excess still grows
            old = [h for h in hist if h[0] <= t - adj.growth_window + 1e-9]
            if not old:
                return
            t_b, _, x_b = old[-1]
            grows = still_diverging(x_b, x_now, t - t_b, st.last_omega, adj.growth_fraction)
            e_td = np.where(grows, e_td, 0.0)
            del hist[: len(old) - 1]
        size = math.hypot(*e_td)
        if not np.all(np.isfinite(e_td)) or size < self.threshold:
            return
        planned = self._planned.setdefault(step.index, step.swing_to)
        # from the landing as it is now: the walker's CoM reacts to a moved landing, so the error
        # left is what the landing still lacks; never back past the planned place on an axis the
        # first move went along
        offset = np.array([step.swing_to.x - planned.x, step.swing_to.y - planned.y]) + e_td
        offset = keep_direction(offset, self._first_move.get(step.index))
        landing = clamp_to_reach(
            Foothold(planned.side, planned.x + float(offset[0]), planned.y + float(offset[1]), planned.yaw),
            step.stance_foot, self.reach,
        )  # fmt: skip
        if math.hypot(landing.x - step.swing_to.x, landing.y - step.swing_to.y) < self.min_change:
            return
        log.debug("t %.3f %s step %d tau %.3f e %s e_td %s lo %s hi %s", t, kind, step.index,
                  step.t_touchdown - t, st.last_error, e_td, lo, hi)  # fmt: skip
        done = w.retarget_landing(landing)
        if done is not None:
            move = math.hypot(landing.x - planned.x, landing.y - planned.y)
            self.adjustments.append((t, step.index, done, landing, move))
            self._moves[step.index] = (t, landing.x - planned.x, landing.y - planned.y)
            self._first_move.setdefault(step.index, np.array([landing.x - planned.x, landing.y - planned.y]))
            hist.clear()  # the reference moved with the landing: growth is measured afresh
            log.debug("t = %.3f s: step %d (%s) lands at (%.3f, %.3f) m, %+.3f %+.3f m from the plan's",
                     t, step.index, done, landing.x, landing.y, landing.x - planned.x,
                     landing.y - planned.y)  # fmt: skip

    # ------------------------------------------------------------------ one period
    def step(self, state: MeasuredState) -> ControlOutput:
        """One control period from the measured state at its start ``state.t`` [s] (a multiple
        of the walker's ``dt``, from 0): the servo reference of ``[t, t + dt]``."""
        w = self.walker
        while self._refs[-1].t < state.t + w.dt - 1e-9:  # the walker two ticks ahead
            self.track(w.tick())
        r0 = next(r for r in reversed(self._refs) if abs(r.t - state.t) < 1e-9)
        r1 = self._refs[-1]
        tau = self.feedback(state, r0)
        base = r0.tau if r0.tau is not None else np.zeros_like(r0.q)
        tau_ff = base if tau is None else base + tau
        return ControlOutput(state.t, r0.q, r0.qd, tau_ff, r1.q, r1.qd, r0, r1)

    def summary(self) -> dict[str, Any]:
        """What the feedback did: the stabilizer's summary, the landings moved."""
        out = {"stabilizer": self.stabilizer.summary()}
        out["step_adjustment"] = {
            "enabled": self.settings.step_adjustment.enabled,
            "threshold_m": self.threshold,
            "reach_m": {"forward": self.reach.forward, "backward": self.reach.backward,
                        "min_width": self.reach.min_width, "max_width": self.reach.max_width},
            "landings_moved": len({a[1] for a in self.adjustments}),
            "retargets": len(self.adjustments),
            "largest_move_m": max((a[4] for a in self.adjustments), default=None),
            "moves": [{"step": i, "t_s": m[0], "dx_m": m[1], "dy_m": m[2]}
                      for i, m in sorted(self._moves.items())],
        }  # fmt: skip
        return out
