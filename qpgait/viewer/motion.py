"""World poses of a solved walk, knot by knot, from its joint positions (stance-rooted FK).

The robot is rooted at its stance foot. The first stance foot stands where the plan put it; at a
support switch the new stance foot is where the previous swing foot actually was (its
forward-kinematics pose at the previous knot), exactly as the knot loop re-roots the robot. From
the stance foot pose and ``q`` follow the base pose and the world pose of every joint frame.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from qpgait.kinematics import StanceKinematics, other_side
from qpgait.robot import Robot
from qpgait.rundir import RunData

log = logging.getLogger(__name__)


@dataclass
class Motion:
    """Per-knot world quantities of a walk (N knots).

    Attributes:
        times: knot times [s], (N,).
        T_joint: world pose of every joint frame of ``robot.model`` (index 0: the root link, i.e.
            the base), shape (N, njoints, 4, 4).
        T_base: world pose of the base, (N, 4, 4).
        swing: solved swing-foot position [m], (N, 3).
        com: solved CoM position [m], (N, 3).
        swing_side: swing side per knot.
    """

    times: np.ndarray
    T_joint: np.ndarray
    T_base: np.ndarray
    swing: np.ndarray
    com: np.ndarray
    swing_side: list[str]


def yaw_pose(x: float, y: float, yaw: float, z: float = 0.0) -> np.ndarray:
    """4×4 pose at (x, y, z) rotated by ``yaw`` about z."""
    c, s = np.cos(yaw), np.sin(yaw)
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    T[:3, 3] = (x, y, z)
    return T


def q_in_model_order(robot: Robot, run: RunData) -> np.ndarray:
    """``joints.csv`` columns reordered to ``robot.joint_names`` (missing joints at home)."""
    Q = np.tile(robot.q_home, (run.n_knots, 1))
    index = {n: i for i, n in enumerate(robot.joint_names)}
    missing = [n for n in robot.joint_names if n not in run.joint_names]
    extra = [n for n in run.joint_names if n not in index]
    if missing:
        log.warning("joints.csv lacks %d joints of %s, held at home: %s", len(missing), robot.name, missing)
    if extra:
        log.warning("joints.csv columns not in %s ignored: %s", robot.name, extra)
    for col, name in enumerate(run.joint_names):
        if name in index:
            Q[:, index[name]] = run.q[:, col]
    return Q


def initial_stance_pose(robot: Robot, run: RunData, q0: np.ndarray) -> np.ndarray:
    """World pose of the first knot's stance foot.

    Candidates: the plan's footholds on the stance side and the planner's default
    (:func:`qpgait.walk.initial_footholds` at home, feet midpoint at the origin). The one that puts
    the swing foot of the first knot (posture ``q0``) where the run says it was (solved position,
    else target) wins; without such a reference, the plan's first foothold on that side.
    """
    from qpgait.walk import initial_footholds

    side = run.stance[0]
    left, right = initial_footholds(robot, robot.q_home)
    default = left if side == "left" else right
    candidates = [yaw_pose(f.x, f.y, f.yaw) for f in run.footholds if f.side == side]
    candidates.append(yaw_pose(default.x, default.y, default.yaw))
    ref = run.actual_swing if run.actual_swing is not None else run.planned_swing
    if ref is None or len(candidates) == 1:
        return candidates[0]
    kin = StanceKinematics(robot)

    def miss(T: np.ndarray) -> float:
        kin.update(q0, side, T)
        return float(np.linalg.norm(kin.world_state().p_world_swing - ref[0]))

    errors = [miss(T) for T in candidates]
    best = int(np.argmin(errors))
    if errors[best] > 0.05 * robot.leg_length:
        log.warning(
            "no foothold puts the first swing foot where the run has it (off by %.3f m)", errors[best]
        )
    return candidates[best]


def compute_motion(robot: Robot, run: RunData) -> Motion:
    """Forward kinematics of every solved knot of ``run`` for ``robot``."""
    Q = q_in_model_order(robot, run)
    kin = StanceKinematics(robot)
    n, nj = run.n_knots, robot.model.njoints
    T_joint = np.empty((n, nj, 4, 4))
    T_base = np.empty((n, 4, 4))
    swing = np.empty((n, 3))
    com = np.empty((n, 3))
    T_stance = initial_stance_pose(robot, run, Q[0])
    stance = run.stance[0]
    T_prev_swing = None
    for i in range(n):
        if run.stance[i] != stance and T_prev_swing is not None:
            T_stance = T_prev_swing  # re-rooted where the swing foot actually landed
            stance = run.stance[i]
        kin.update(Q[i], stance, T_stance)
        ws = kin.world_state()
        T_base[i] = ws.T_world_base
        for j in range(nj):
            T_joint[i, j] = ws.T_world_base @ kin.data.oMi[j].homogeneous
        swing[i] = ws.p_world_swing
        com[i] = ws.p_world_com
        T_prev_swing = ws.T_world_swing
    return Motion(
        times=run.times.copy(),
        T_joint=T_joint,
        T_base=T_base,
        swing=swing,
        com=com,
        swing_side=[other_side(s) for s in run.stance],
    )


def sim_joint_poses(robot: Robot, run: RunData) -> tuple[np.ndarray, np.ndarray] | None:
    """World pose of every joint frame along the MuJoCo replay (``run.sim_*``): (times, (M, nj, 4, 4)),
    or None without a replay. The replay's base is free: ``T_world_joint = T_world_base · oMi(q)``."""
    if run.sim_times is None or run.sim_q is None or run.sim_base is None:
        return None
    import pinocchio as pin

    order = [run.joint_names.index(n) for n in robot.joint_names]
    model, data = robot.model, robot.new_data()
    out = np.empty((len(run.sim_times), model.njoints, 4, 4))
    for i, (T_base, q) in enumerate(zip(run.sim_base, run.sim_q[:, order])):
        pin.forwardKinematics(model, data, q)
        for j in range(model.njoints):
            out[i, j] = T_base @ data.oMi[j].homogeneous
    return run.sim_times, out
