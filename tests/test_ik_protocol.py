"""The declared optional parts of WalkingIK (capabilities): the knot loop and the online walker
call a part only when the solver declares it, and a declared part is implemented."""

from __future__ import annotations

import numpy as np
import pytest

from qpgait.ik import StanceIK, load_task_stack, make_solver
from qpgait.ik.base import CAPABILITIES, MOTION_BOUNDS, WalkingIK, capabilities_of
from tests.conftest import robot_by_name


def test_qpgaits_solver_declares_every_part_and_implements_them():
    robot = robot_by_name("paper24")
    ik = make_solver("qp", robot, load_task_stack("fjacobian"))
    assert isinstance(ik, StanceIK) and capabilities_of(ik) == CAPABILITIES
    ik.start(robot.q_home, "left", np.eye(4))
    ik.set_motion_bounds(robot.q_home - 0.1, robot.q_home + 0.1)
    ik.set_posture_pull(1e-3, robot.q_home)
    ik.warm_start(robot.q_home)
    assert ik.kin is not None
    np.testing.assert_array_equal(ik.T_world_stance_now(), ik.pose().T_world_stance)


def test_an_undeclared_part_raises_and_an_object_that_declares_nothing_has_none():
    class Bare(WalkingIK):
        name = "bare"

        def start(self, q0, stance, T_world_stance): ...
        def set_stance(self, stance): ...
        def measure(self, targets):
            return {}

        def update(self, targets): ...
        def pose(self): ...

        q = property(lambda self: np.zeros(1))

    bare = Bare()
    assert capabilities_of(bare) == frozenset() and capabilities_of(object()) == frozenset()
    assert bare.error_record(None) is None and bare.extra_tasks == ()
    for call in (lambda: bare.set_motion_bounds(None, None), lambda: bare.warm_start(np.zeros(1)),
                 lambda: bare.set_posture_pull(1.0)):  # fmt: skip
        with pytest.raises(NotImplementedError, match="bare has no"):
            call()


class _Undeclared(StanceIK):
    """qpgait's solver declaring no optional part; records any call of one."""

    capabilities = frozenset()
    calls: list[str]

    def set_motion_bounds(self, q_lo, q_hi):
        self.calls.append("set_motion_bounds")
        super().set_motion_bounds(q_lo, q_hi)

    def warm_start(self, q):
        self.calls.append("warm_start")
        super().warm_start(q)

    def set_posture_pull(self, weight, q_ref=None):
        self.calls.append("set_posture_pull")
        super().set_posture_pull(weight, q_ref)


def _undeclared(robot, stack):
    ik = make_solver("qp", robot, stack)
    ik.__class__ = _Undeclared
    ik.calls = []
    return ik


def test_the_walker_and_the_knot_loop_call_only_declared_parts(caplog):
    from qpgait.online import Walker, WalkerSettings
    from qpgait.scenario import load_scenario, prepare_run
    from qpgait.walk import WalkSettings, walk

    setup = prepare_run(load_scenario("scenarios/paper24.yaml"), max_steps=1)
    ik = _undeclared(setup.robot, setup.stack)
    v_max = np.full(setup.robot.nq, 5.0)
    settings = WalkSettings(tolerance_m=2e-4, joint_velocity_limits=v_max, posture_weight=1e-3)
    result = walk(setup.plan, ik, setup.robot, stack=setup.stack, settings=settings)
    assert result.knots and ik.calls == []
    assert "has no set_motion_bounds" in caplog.text
    ik = _undeclared(setup.robot, setup.stack)
    walker = Walker(setup.robot, setup.stack, setup.plan.footsteps.params, setup.preview, solver=ik,
                    com_offset=setup.com_offset, settings=WalkerSettings(velocity_limits=v_max),
                    posture_weight=1e-3)  # fmt: skip
    walker.command(0.1)
    walker.start()
    for _ in range(60):
        walker.tick()
    assert ik.calls == [] and walker.zmp_learner is None  # (no declared kinematics: no learner)
    assert MOTION_BOUNDS not in capabilities_of(ik)
