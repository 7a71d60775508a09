"""The task model: user tasks join the same problem as the stack's (posture pull included), the
chosen backend solves it, and the regularisation level (posture pull, damping) does not bias the
checked tasks."""

from __future__ import annotations

import numpy as np
import pytest

from qpgait.ik import Targets, load_task_stack, make_solver
from qpgait.ik.contract import Configuration, FrameBoxConstraint, Task
from qpgait.ik.qp import ProxsuiteBackend, qp_backend_names
from qpgait.kinematics import world_state
from tests.conftest import robot_by_name


class _Nothing(Task):
    """A task whose error and Jacobian are zero: adding it must not change any update."""

    def __init__(self, nv: int):
        super().__init__("nothing", 1.0)
        self.nv = nv

    def compute_error(self, cfg: Configuration) -> np.ndarray:
        return np.zeros(3)

    def compute_jacobian(self, cfg: Configuration) -> np.ndarray:
        return np.zeros((3, self.nv))


@pytest.fixture
def paper24():
    robot = robot_by_name("paper24")
    ws = world_state(robot, robot.q_home, "left")
    T_swing = ws.T_world_swing.copy()
    T_swing[:3, 3] += [0.02, 0.0, 0.01]  # a reachable swing-foot target off home
    targets = Targets(R_world_base=ws.R_world_base, T_world_swing=T_swing, p_world_com=ws.p_world_com,
                      points=ws.points)  # fmt: skip
    return robot, load_task_stack("fjacobian"), targets


def _step(ik, robot, targets, pull: float) -> np.ndarray:
    ik.start(robot.q_home, "left", np.eye(4))
    q_ref = robot.q_home + 0.05  # a reference off home: the pull does something
    ik.set_posture_pull(pull, q_ref)
    ik.update(targets)
    return ik.q - robot.q_home


@pytest.mark.parametrize("solver", ["qp", "qp:daqp"])
def test_a_user_task_that_does_nothing_does_not_change_the_step(paper24, solver):
    robot, stack, targets = paper24
    plain = _step(make_solver(solver, robot, stack), robot, targets, 10.0)
    with_task = _step(make_solver(solver, robot, stack, tasks=[_Nothing(robot.nv)]), robot, targets, 10.0)
    assert np.abs(plain).max() > 1e-3  # (a real step)
    np.testing.assert_allclose(with_task, plain, atol=1e-9)


@pytest.mark.skipif("proxsuite" not in qp_backend_names(), reason="proxsuite is not installed")
def test_qp_proxsuite_with_a_user_constraint_runs_proxsuite(paper24, monkeypatch):
    robot, stack, targets = paper24
    calls = []
    solve = ProxsuiteBackend.solve

    def counted(self, problem):
        calls.append(problem.n_inequalities())
        return solve(self, problem)

    monkeypatch.setattr(ProxsuiteBackend, "solve", counted)
    p = world_state(robot, robot.q_home, "left").points["right_hand"]
    box = FrameBoxConstraint("right_hand", p - 0.05, p + 0.05)
    ik = make_solver("qp:proxsuite", robot, stack, constraints=[box])
    ik.start(robot.q_home, "left", np.eye(4))
    ik.update(targets)
    assert calls == [6]  # proxsuite solved it, with the box's six inequalities
    # and its answer is daqp's (the same QP: the same optimum; the joints may differ along the
    # tasks' null space, where the Hessian is only μ = 1e-6 and proxsuite's tolerance 1e-8)
    problem, dq = ik.last_problem, ik.q - robot.q_home
    ref = make_solver("qp:daqp", robot, stack, constraints=[box])
    ref.start(robot.q_home, "left", np.eye(4))
    ref.update(targets)
    assert problem.objective(dq) == pytest.approx(problem.objective(ref.q - robot.q_home), rel=1e-4)
    assert (problem.G @ dq <= problem.h + 1e-9).all()
