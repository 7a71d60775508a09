"""placo's walk pattern generator and its IK as an online walker: the peer of
:class:`~qpgait.online.Walker` in ``qpgait bench --online`` (:mod:`qpgait.online.bench`).

:class:`PlacoWalker` drives placo's ``HumanoidRobot`` (the robot's URDF with massless
``left_foot``/``right_foot``/``trunk`` links added on qpgait's soles and base), a
``FootstepsPlannerRepetitive`` configured from the command, ``WalkPatternGenerator.plan`` at the
start and ``replan_supports`` + ``replan`` at every single-support start and after a command
(whenever placo allows it: ``can_replan_supports``), and ``WalkTasks`` (feet, CoM, trunk
orientation) plus a joints task holding the upper body at home on a ``KinematicsSolver`` with
joint and velocity limits, solved once per tick. It needs the ``placo`` package (the ``[peers]``
extra); importing this module does not.
"""

from __future__ import annotations

import logging
import math
import time
import xml.etree.ElementTree as ET
from typing import Any

import numpy as np

from qpgait.errors import InputError
from qpgait.timing import TimeRecord

__all__ = ["PLACO_LIPM_DT", "PlacoWalker", "placo_available", "placo_urdf"]

log = logging.getLogger(__name__)
_clock = time.perf_counter

#: placo's LIPM time step [s] (single_support_timesteps = single support / this).
PLACO_LIPM_DT = 0.05


def placo_available() -> str | None:
    """None if placo can be imported, else the reason (one line)."""
    try:
        import placo  # noqa: F401
    except ImportError as exc:
        return f"placo cannot be imported ({exc}); install it with pip install placo"
    return None


def placo_urdf(robot: Any) -> str:
    """The robot's URDF text for placo's ``HumanoidRobot``: :func:`~qpgait.peers.common.kinematic_urdf`
    plus massless links ``left_foot``, ``right_foot`` (on qpgait's sole frames) and ``trunk`` (on
    its base frame), the frame names ``HumanoidRobot`` and ``WalkTasks`` look up.

    Raises:
        InputError: the URDF already has a link of one of those names elsewhere.
    """
    from qpgait.peers.common import kinematic_urdf

    root = ET.fromstring(kinematic_urdf(robot))
    links = {link.get("name") for link in root.findall("link")}
    wanted = {"left_foot": robot.frames["left_foot"], "right_foot": robot.frames["right_foot"]}
    wanted["trunk"] = robot.frames["base"]
    for name, parent in wanted.items():
        if name == parent:
            continue
        if name in links:
            raise InputError(
                f"the URDF of {robot.name} has a link {name!r} that is not qpgait's {parent!r}; "
                "placo's HumanoidRobot would use it",
                source=str(robot.urdf_path),
            )
        ET.SubElement(root, "link", name=name)
        joint = ET.SubElement(root, "joint", name=f"{name}_placo_fixed_joint", type="fixed")
        ET.SubElement(joint, "parent", link=parent)
        ET.SubElement(joint, "child", link=name)
        ET.SubElement(joint, "origin", xyz="0 0 0", rpy="0 0 0")
    return ET.tostring(root, encoding="unicode")


def _pose2d(T: np.ndarray) -> tuple[float, float, float]:
    """``(x, y, yaw)`` of a 4×4 transform [m, m, rad]."""
    return float(T[0, 3]), float(T[1, 3]), math.atan2(T[1, 0], T[0, 0])


class PlacoWalker:
    """placo's walk pattern generator and its IK behind the walker interface of qpgait's benchmark.

    ``command(vx, vy, yaw_rate)``, ``start()``, ``stop()`` and ``tick()`` as
    :class:`~qpgait.online.Walker`; ``t`` [s], ``dt`` [s], ``walking``.

    Args:
        setup: the scenario's :class:`~qpgait.scenario.RunSetup` (robot, gait timing, preview
            height, joint velocity limits).
        dt: control period [s].
        limits: per-step command clamps (:class:`~qpgait.online.CommandLimits`), given to placo
            as its ``walk_max_*`` (placo clips the step inside their ellipsoid).
        steps_ahead: footsteps planned at each (re)plan (placo's ``nb_steps``, the last one the
            closing step); default enough to cover ``horizon_s``.
        horizon_s: look-ahead to cover [s] (qpgait's preview horizon plus one step).
        lipm_dt: placo's LIPM time step [s].

    placo's timing is the scenario's: single support, double support (``double_support_ratio``),
    start and end double supports of the gait's ``start_standing`` (placo has one value for
    both). The CoM height is the preview's ``z_c``, the swing lift the gait's ``lift``, the feet
    spacing its ``step_width``, the foot size qpgait's sole; the trunk (qpgait's base frame) is
    kept upright.
    """

    name = "placo"

    def __init__(
        self,
        setup: Any,
        *,
        dt: float,
        limits: Any,
        steps_ahead: int | None = None,
        horizon_s: float = 2.6,
        lipm_dt: float = PLACO_LIPM_DT,
    ) -> None:
        import placo

        self._placo = placo
        robot = setup.robot
        gait = setup.plan.footsteps.params
        self.robot, self.dt, self.t = robot, float(dt), 0.0
        self.i = 0
        self.period = float(gait.step_period)
        ss, ds = float(gait.single_support), float(gait.double_support)
        n_ss = max(1, int(round(ss / lipm_dt)))
        P = self.parameters = placo.HumanoidParameters()
        P.single_support_duration = ss
        P.single_support_timesteps = n_ss
        P.double_support_ratio = ds / ss
        P.startend_double_support_ratio = float(gait.start_standing) / ss
        if (
            abs(P.double_support_duration() - ds) > 1e-9
            or abs(P.startend_double_support_duration() - gait.start_standing) > 1e-9
        ):
            log.warning(
                "placo's double supports are %.3f s and %.3f s (LIPM step %.3f s), not %.3f s and %.3f s",
                P.double_support_duration(),
                P.startend_double_support_duration(),
                P.dt(),
                ds,
                gait.start_standing,
            )
        P.walk_com_height = float(setup.preview.z_c)
        P.walk_foot_height = float(gait.lift)
        P.walk_trunk_pitch = 0.0
        P.feet_spacing = float(gait.step_width)
        sole = robot.soles["left"]
        P.foot_length, P.foot_width = float(sole.length), float(sole.width)
        # placo clips a step's (dx, dy, dθ) jointly, inside an ellipsoid of these semi-axes;
        # qpgait clips each on its own, inside a box: the ellipsoid through the box's corners
        # (√3 × each) lets placo take every step qpgait takes, so both follow the same commands
        corner = math.sqrt(3.0)
        P.walk_max_dx_forward = P.walk_max_dx_backward = corner * float(limits.step_length)
        P.walk_max_dy = corner * max(float(limits.lateral), 1e-6)
        P.walk_max_dtheta = corner * max(float(limits.yaw), 1e-6)
        self.steps_ahead = (
            int(steps_ahead) if steps_ahead is not None else int(math.ceil(horizon_s / self.period)) + 1
        )
        self._first_swing = (
            placo.HumanoidRobot_Side.left if gait.first_swing == "left" else placo.HumanoidRobot_Side.right
        )

        self.hr = hr = placo.HumanoidRobot(
            str(robot.urdf_path), placo.Flags.ignore_collisions, placo_urdf(robot)
        )
        for j, v, lo, hi in zip(robot.joint_names, robot.q_home, robot.q_min, robot.q_max):
            hr.set_joint(j, float(v))
            hr.set_joint_limits(j, float(lo), float(hi))
        v_max = setup.settings.joint_velocity_limits
        if v_max is not None:
            for j, v in zip(robot.joint_names, v_max):
                hr.set_velocity_limit(j, float(v))
        hr.update_kinematics()
        hr.ensure_on_floor()
        self.solver = solver = placo.KinematicsSolver(hr)
        solver.enable_joint_limits(True)
        solver.enable_velocity_limits(True)
        solver.dt = self.dt
        self.tasks = placo.WalkTasks()
        self.tasks.initialize_tasks(solver, hr)
        legs = set(robot.limbs["left_leg"]) | set(robot.limbs["right_leg"])
        upper = {j: float(v) for j, v in zip(robot.joint_names, robot.q_home) if j not in legs}
        if upper:
            self._joints_task = solver.add_joints_task()
            self._joints_task.set_joints(upper)
            self._joints_task.configure("upper_body", "soft", 1.0)
        self.planner = placo.FootstepsPlannerRepetitive(P)
        self.wpg = placo.WalkPatternGenerator(hr, P)
        # the standing targets
        self.T_left0 = placo.flatten_on_floor(hr.get_T_world_left())
        self.T_right0 = placo.flatten_on_floor(hr.get_T_world_right())
        self._stand = (self.T_left0, self.T_right0, hr.com_world().copy(), np.eye(3))
        self.traj = None
        self._command = (0.0, 0.0, 0.0)
        self._dirty = self._start = self._stop = self._closing = False
        self._last_replan = 0.0
        self._replanned_in: float | None = None  # t_start of the support last replanned in
        self._supports_seen: set[float] = set()
        self.steps = 0
        self.replan_times_s = TimeRecord()
        self.replanned = False

    # ------------------------------------------------------------------ commands
    @property
    def walking(self) -> bool:
        """A walk is under way (planned and not yet at its end)."""
        return self._start or (self.traj is not None and self.t < self.traj.t_end - 1e-9)

    def command(self, vx: float, vy: float = 0.0, yaw_rate: float = 0.0) -> None:
        """Velocity command [m/s, m/s, rad/s] → placo's per-step (d_x, d_y, d_θ) = v × step period."""
        cmd = (float(vx) * self.period, float(vy) * self.period, float(yaw_rate) * self.period)
        if cmd != self._command:
            self._command = cmd
            self._dirty = True

    def start(self) -> None:
        """Walk off at the next tick (placo's ``plan`` from the standing feet)."""
        if not self.walking:
            self._start = True
            self._stop = self._closing = False

    def stop(self) -> None:
        """At the next replan, plan one closing step (placo's ``nb_steps = 1``) and the end."""
        self._stop = True
        self._dirty = True

    # ------------------------------------------------------------------ the control period
    def _configure(self) -> None:
        n = 1 if self._stop else self.steps_ahead
        self.planner.configure(*self._command, n)

    def _plan(self, t: float) -> None:
        placo = self._placo
        c0 = _clock()
        self._configure()
        if self.traj is None:
            T_left, T_right = self.T_left0, self.T_right0
        else:  # a walk after a walk: from where the last one ended
            end = self.traj.t_end
            T_left, T_right = self.traj.get_T_world_left(end), self.traj.get_T_world_right(end)
        feet = self.planner.plan(self._first_swing, T_left, T_right)
        supports = placo.FootstepsPlanner.make_supports(
            feet, t, True, self.parameters.has_double_support(), True
        )
        self.traj = self.wpg.plan(supports, self.hr.com_world(), t)
        self.replan_times_s.append(_clock() - c0)
        self._last_replan = t
        self._closing = self._stop
        self._dirty = False

    def _replan(self, t: float) -> None:
        c0 = _clock()
        self._configure()
        supports = self.wpg.replan_supports(self.planner, self.traj, t, self._last_replan)
        self.traj = self.wpg.replan(supports, self.traj, t)
        self.replan_times_s.append(_clock() - c0)
        self._last_replan = t
        self._closing = self._stop
        self._dirty = False

    def tick(self) -> PlacoWalker:
        """One control period: task targets from the trajectory at ``t``, one IK solve, the
        support foot put back on the floor, then (at a new single support or after a command,
        when placo can) a replan. Returns self (``replanned`` tells whether it replanned)."""
        self.replanned = False
        self.i += 1
        self.t = t = self.i * self.dt
        hr, traj = self.hr, self.traj
        if self._start:
            self._start = False
            self._plan(t)
            self.replanned = True
            traj = self.traj
        if traj is None:
            self.tasks.update_tasks(*self._stand)
        else:
            self.tasks.update_tasks_from_trajectory(traj, min(t, traj.t_end))
        hr.update_kinematics()
        self.solver.solve(True)
        if traj is not None and t < traj.t_end and not traj.support_is_both(t):
            hr.update_support_side(str(traj.support_side(t)))
            hr.ensure_on_floor()
            t0 = round(float(traj.get_support(t).t_start), 9)
            if t0 not in self._supports_seen:
                self._supports_seen.add(t0)
                self.steps += 1
            new_support = t0 != self._replanned_in
            if (new_support or self._dirty) and not self._closing and self.wpg.can_replan_supports(traj, t):
                self._replan(t)
                self._replanned_in = t0
                self.replanned = True
        return self

    # ------------------------------------------------------------------ reports
    def error_m(self) -> float:
        """Largest position error of the feet and CoM to the trajectory's targets now [m]."""
        traj = self.traj
        hr = self.hr
        if traj is None:
            T_l, T_r, com, _ = self._stand
        else:
            s = min(self.t, traj.t_end)
            T_l, T_r, com = traj.get_T_world_left(s), traj.get_T_world_right(s), traj.get_p_world_CoM(s)
        return max(
            float(np.linalg.norm(hr.get_T_world_left()[:3, 3] - T_l[:3, 3])),
            float(np.linalg.norm(hr.get_T_world_right()[:3, 3] - T_r[:3, 3])),
            float(np.linalg.norm(hr.com_world()[:2] - np.asarray(com)[:2])),
        )

    def feet(self) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        """Planned (left, right) feet now, or at the end of the walk [m, m, rad]."""
        if self.traj is None:
            return _pose2d(self.T_left0), _pose2d(self.T_right0)
        s = min(self.t, self.traj.t_end)
        return _pose2d(self.traj.get_T_world_left(s)), _pose2d(self.traj.get_T_world_right(s))
