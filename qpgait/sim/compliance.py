"""Joint-compliance (sag) compensation of position-servo targets.

A position servo ``τ = kp (q_target − q) + kd (q̇_ref − q̇)`` holding a joint under a load torque
``τ_load`` settles ``τ_load / kp`` away from its target: the joint *sags*. A position-controlled
humanoid that knows its servos' stiffness moves the targets by that deflection so that the
joints land where the plan wants them under the plan's loads:

    q_target = q_plan + τ_plan / kp                                   (per joint)

(:func:`compensated_targets`). This is a correction of the position targets, not a torque
command: the servo still closes its loop on position, and the compensation is only as good as
the stiffness ``kp`` it assumes (a real servo's stiffness, gear compliance included, must be
known; a 20 % error in ``kp`` leaves 20 % of the sag).

Which torques ``τ_plan``: :func:`static_torques` gives the quasi-static ones, what the joints hold
at each planned posture with the robot at rest there: gravity, balanced by the soles on the
floor (in double support shared by the centre of mass's position between them, the
multibody-ZMP rule of :mod:`qpgait.dynamics.balance` with no acceleration). They need the robot's
mass model and the plan's postures and stance sides only — no velocities or accelerations. With
the plan's full inverse-dynamics torques instead (``torques.csv``), the offset ``τ_plan / kp`` on
an ideal PD servo is, term for term, the torque feedforward of :mod:`qpgait.sim.replay` (a
MuJoCo position actuator with the offset on its target produces ``τ_plan`` on top of its PD
law): that is not sag compensation but the feedforward, and the replay offers it as such.
"""

from __future__ import annotations

import numpy as np

__all__ = ["COMPENSATIONS", "compensated_targets", "static_torques"]

#: values of ``SimSettings.compliance_compensation``: ``static`` (the quasi-static torques of
#: :func:`static_torques`; what the flag ``qpgait simulate --compliance-compensation`` sets) or ``none``
COMPENSATIONS = ("none", "static")


def compensated_targets(q_plan: np.ndarray, tau_plan: np.ndarray, kp: np.ndarray) -> np.ndarray:
    """Servo targets that put each joint at ``q_plan`` under the torque ``tau_plan`` at steady state.

    Args:
        q_plan: planned joint positions [rad] (..., nq).
        tau_plan: the torques the joints must produce there [N·m] (..., nq), same shape.
        kp: the servos' stiffness [N·m/rad] (nq,) (> 0).

    Returns:
        ``q_plan + tau_plan / kp`` [rad]: a joint held at its target ``q_t`` by ``kp`` produces
        ``kp (q_t − q)``, which equals ``tau_plan`` at ``q = q_plan``.

    Raises:
        ValueError: shapes differ or a stiffness is not positive and finite.
    """
    q_plan = np.asarray(q_plan, dtype=float)
    tau_plan = np.asarray(tau_plan, dtype=float)
    kp = np.asarray(kp, dtype=float)
    if q_plan.shape != tau_plan.shape or q_plan.shape[-1:] != kp.shape:
        raise ValueError(f"shapes: q_plan {q_plan.shape}, tau_plan {tau_plan.shape}, kp {kp.shape}")
    if not np.all(np.isfinite(kp) & (kp > 0)):
        raise ValueError("every servo stiffness kp must be finite and > 0 [N·m/rad]")
    return q_plan + tau_plan / kp


def static_torques(robot, run, Q: np.ndarray, times: np.ndarray, t: np.ndarray, period: float = 0.005):
    """Quasi-static joint torques of a plan at times ``t`` [N·m], shape (len(t), nq).

    The plan's joint postures ``Q`` (knots at ``times``, robot joint order) are resampled every
    ``period`` seconds (cubic, as the replay's targets); at each sample the robot is placed by its
    stance sole (held where it landed, as :class:`~qpgait.sim.feedforward.TickFeedforward` does)
    and at rest: ``τ = g(q) − J_cᵀ λ`` with the contact wrenches ``λ`` balancing the base's
    gravity wrench (in double support shared by where the centre of mass is between the soles).
    Linear between the samples, held outside them.
    """
    from qpgait.sim.feedforward import TickFeedforward
    from qpgait.sim.replay import joint_targets
    from qpgait.viewer.motion import initial_stance_pose

    times = np.asarray(times, dtype=float)
    n_s = int(np.floor((times[-1] - times[0]) / period + 1e-9)) + 1
    ts = times[0] + period * np.arange(max(n_s, 1))
    q_s, _ = joint_targets(times, Q, ts)
    idx = np.clip(np.searchsorted(times, ts, side="right") - 1, 0, len(times) - 1)
    ff = TickFeedforward(robot, period, initial_stance_pose(robot, run, Q[0]), balance=False)
    tau_s = np.empty((len(ts), robot.nq))
    for k in range(len(ts)):
        tau_s[k] = ff.at_rest(q_s[k], run.stance[idx[k]])
    if len(ts) == 1:
        return np.tile(tau_s[0], (len(t), 1))
    return np.column_stack([np.interp(t, ts, tau_s[:, j]) for j in range(robot.nq)])
