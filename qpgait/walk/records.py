"""What a walk records: one :class:`KnotRecord` per knot and the :class:`WalkResult` summary."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class KnotRecord:
    """Result of solving one knot.

    Attributes:
        index, step, knot_in_step, time [s], stance, stationary: from the gait knot.
        updates: IK updates spent on this knot.
        reused_updates: of those, simplified-Newton steps that reused an earlier update's
            Jacobian (plain ``qp``'s ``reuse_jacobian``; status "reused").
        converged: all checked errors under the acceptable error after the last update.
        failure: None, or why the knot failed ("max updates", a solver error message).
        errors: per task, the error norm after the last update [m for positions, rad for angles];
            the swing foot is split into ``swing_foot`` (position) and ``swing_foot_rot``.
        error_history: largest checked position error [m] before the first update and after each.
        build_time_s, solve_time_s, measure_time_s: summed over the knot's updates [s].
        update_times_s: build + solve of each update [s].
        q: joint positions after the knot [rad].
        limit_violation_rad: how far the worst joint is outside its limits (0 if inside).
        p_world_swing, p_world_com: actual positions after the knot [m].
        p_world_swing_target, p_world_com_target: the knot's targets [m].
        stance_drift_m: distance of the stance foot from where it was rooted at this step.
    """

    index: int
    step: int
    knot_in_step: int
    time: float
    stance: str
    stationary: bool
    updates: int = 0
    reused_updates: int = 0
    converged: bool = False
    failure: str | None = None
    errors: dict[str, float] = field(default_factory=dict)
    error_history: list[float] = field(default_factory=list)
    build_time_s: float = 0.0
    solve_time_s: float = 0.0
    measure_time_s: float = 0.0
    update_times_s: list[float] = field(default_factory=list)
    q: np.ndarray | None = None
    limit_violation_rad: float = 0.0
    p_world_swing: np.ndarray | None = None
    p_world_com: np.ndarray | None = None
    p_world_swing_target: np.ndarray | None = None
    p_world_com_target: np.ndarray | None = None
    stance_drift_m: float = 0.0

    @property
    def compute_time_s(self) -> float:
        """IK time of this knot: measuring errors, building and solving [s]."""
        return self.build_time_s + self.solve_time_s + self.measure_time_s


@dataclass
class WalkResult:
    """Everything a walk computed (complete or not: see ``stopped``).

    Attributes:
        robot: robot name; dof: its DOF.
        solver, jacobian: solver name and Jacobian kind (``fjacobian``, ``conventional``, ``floating``).
        tolerance_m: acceptable position error [m]; angular tolerance is ``tolerance_m / leg_length``.
        knots: the records, in order.
        n_planned: number of knots of the plan (``len(knots)`` is smaller if the walk stopped).
        steps: number of steps of the plan.
        stopped: None, or why the walk stopped early ("interrupted", "strict: ...").
        q0: starting posture [rad].
        plan_time_s: time to plan the gait [s] (set by the caller).
        balance: the whole-body balance figures (:meth:`qpgait.dynamics.BalanceReport.summary`),
            or None when not analysed; balance_report: the report itself.
        second_stage: one dict per pass of the second preview stage (pass 0 = the first stage).
        joint_names: the robot's joint names, in ``q``'s order (for :meth:`chattering_joints`).
    """

    robot: str
    dof: int
    solver: str
    jacobian: str
    tolerance_m: float
    knots: list[KnotRecord]
    n_planned: int
    steps: int
    stopped: str | None = None
    q0: np.ndarray | None = None
    plan_time_s: float = 0.0
    leg_length: float = 0.0
    max_updates_per_knot: int = 50
    balance: dict | None = None
    balance_report: object | None = None
    second_stage: list[dict] = field(default_factory=list)
    second_stage_note: str | None = None
    joint_names: tuple[str, ...] = ()

    #: :meth:`chattering_joints`: a knot-to-knot change below this [rad] is not a reversal
    CHATTER_FLOOR = 1e-4
    #: ... and a joint chatters at a knot where its change has reversed this many knots in a row
    CHATTER_RUN = 3

    # ------------------------------------------------------------ aggregates
    @property
    def iterations_total(self) -> int:
        return int(sum(k.updates for k in self.knots))

    def per_step(self, attr: str) -> list[float]:
        out = [0.0] * self.steps
        for k in self.knots:
            v = k.compute_time_s if attr == "compute_time_s" else getattr(k, attr)
            out[k.step] += v
        return out

    @property
    def failed_knots(self) -> list[int]:
        return [k.index for k in self.knots if not k.converged]

    @property
    def compute_time_s(self) -> float:
        return float(sum(k.compute_time_s for k in self.knots))

    @property
    def update_times(self) -> np.ndarray:
        return np.array([t for k in self.knots for t in k.update_times_s])

    @property
    def complete(self) -> bool:
        return self.stopped is None and len(self.knots) == self.n_planned

    @property
    def tipping_steps(self) -> list[int]:
        """Steps during which the multibody ZMP leaves its support polygon (balance analysed)."""
        return list(self.balance.get("tipping_steps", [])) if self.balance else []

    @property
    def ok(self) -> bool:
        """Every planned knot solved within the tolerance, and (if analysed) the walk stays balanced."""
        return self.complete and not self.failed_knots and not self.tipping_steps

    def chattering_joints(self) -> dict[str, int]:
        """Joints whose solution chatters from knot to knot: name → number of knots at which its
        change has reversed direction :attr:`CHATTER_RUN` knots in a row (each change over
        :attr:`CHATTER_FLOOR`), most first; empty for a smooth walk.

        A smooth joint reverses at one knot when its velocity crosses zero; a chattering one
        reverses at every knot — a two-cycle of the IK in a weakly determined direction (a
        non-converging task with a large weight, a near-singular point), often at its velocity
        bound. Its accelerations, and the walk's multibody ZMP, are then meaningless.
        """
        qs = [k.q for k in self.knots if k.q is not None]
        if len(qs) < self.CHATTER_RUN + 2:
            return {}
        d = np.diff(np.asarray(qs), axis=0)
        big = np.abs(d) > self.CHATTER_FLOOR
        rev = (d[1:] * d[:-1] < 0) & big[1:] & big[:-1]  # (knots - 2, nq)
        run = np.zeros(rev.shape[1], dtype=int)
        count = np.zeros(rev.shape[1], dtype=int)
        for row in rev:
            run = np.where(row, run + 1, 0)
            count += run >= self.CHATTER_RUN
        names = self.joint_names or tuple(f"joint {i}" for i in range(rev.shape[1]))
        order = np.argsort(-count, kind="stable")
        return {names[i]: int(count[i]) for i in order if count[i]}

    def max_errors(self) -> dict[str, float]:
        out: dict[str, float] = {}
        for k in self.knots:
            for name, v in k.errors.items():
                out[name] = max(out.get(name, 0.0), float(v))
        return out

    def summary(self) -> dict:
        """The figures of ``summary.json`` (JSON-ready)."""
        times = self.update_times
        moving = [k for k in self.knots if not k.stationary]
        drift = [k.stance_drift_m for k in self.knots]
        viol = [k.limit_violation_rad for k in self.knots]
        swing_final = [k.p_world_com for k in self.knots if k.p_world_com is not None]
        walked = (swing_final[-1][:2] - swing_final[0][:2]).tolist() if len(swing_final) > 1 else [0.0, 0.0]
        return {
            "robot": self.robot,
            "dof": self.dof,
            "solver": self.solver,
            "jacobian": self.jacobian,
            "tolerance_m": self.tolerance_m,
            "steps": self.steps,
            "knots": self.n_planned,
            "knots_solved": len(self.knots),
            "moving_knots": len(moving),
            "iterations_total": self.iterations_total,
            "iterations_reused": int(sum(k.reused_updates for k in self.knots)),
            "iterations_moving_knots": int(sum(k.updates for k in moving)),
            "iterations_per_moving_knot": (sum(k.updates for k in moving) / len(moving)) if moving else 0.0,
            "iterations_per_step": [int(v) for v in self.per_step("updates")],
            "iterations_per_knot_max": max((k.updates for k in self.knots), default=0),
            "compute_time_s": self.compute_time_s,
            "compute_time_per_step_s": self.per_step("compute_time_s"),
            "time_per_update_s": float(np.median(times)) if times.size else 0.0,
            "time_per_update_p95_s": float(np.percentile(times, 95)) if times.size else 0.0,
            "build_time_s": float(sum(k.build_time_s for k in self.knots)),
            "solve_time_s": float(sum(k.solve_time_s for k in self.knots)),
            "plan_time_s": self.plan_time_s,
            "max_error_m": self.max_errors(),
            "failed_knots": self.failed_knots,
            "failures": [  # why, for the first 50 failed knots (tasks off, joints on a limit)
                {
                    "index": k.index,
                    "step": k.step,
                    "knot": k.knot_in_step,
                    "time": k.time,
                    "reason": k.failure,
                }
                for k in self.knots
                if not k.converged
            ][:50],
            "joint_limit_violations": int(sum(v > 1e-9 for v in viol)),
            "max_limit_violation_rad": float(max(viol, default=0.0)),
            "stance_drift_max_m": float(max(drift, default=0.0)),
            "chattering_joints": self.chattering_joints(),
            "com_distance_walked_m": walked,
            "stopped": self.stopped,
            "complete": self.complete,
            **(self.balance or {}),
            "balanced": None if self.balance is None else not self.tipping_steps,
            "second_stage_passes": self.second_stage,
            **({"second_stage_note": self.second_stage_note} if self.second_stage_note else {}),
        }
