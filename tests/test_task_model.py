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


# ------------------------------------------------------------------------------ priorities
def _walk_summary(scenario: str, posture_weight: float, steps: int) -> dict:
    from qpgait.scenario import execute, load_scenario, prepare_run

    base = load_scenario(scenario)
    setup = prepare_run(base.model_copy(update={"posture_weight": posture_weight}), max_steps=steps)
    return execute(setup).summary()


@pytest.mark.parametrize(
    ("scenario", "steps"), [("scenarios/paper24.yaml", 3), ("scenarios/talos_walk.yaml", 2)]
)
def test_a_posture_pull_100_times_the_default_leaves_the_checked_tasks_converged(scenario, steps):
    from qpgait.scenario.schema import Scenario

    default = Scenario.model_fields["posture_weight"].default
    s = _walk_summary(scenario, 100 * default, steps)
    assert s["failed_knots"] == [], s["failures"][:2]


def test_the_pull_acts_in_the_tasks_null_space(paper24):
    """One update with the pull moves the tasks' quantities as one without it does (their
    linearised change J Δq is the same, to the damped projector's leak, here < 1e-7 m), while the
    posture moves; the same pull as a soft term of the tasks' cost moves them 10³ times more."""
    robot, stack, targets = paper24
    ik = make_solver("qp", robot, stack)
    plain = _step(ik, robot, targets, 0.0)
    pulled = _step(ik, robot, targets, 1.0)  # 10⁴ × the default weight
    J = ik.last_problem.J if ik.last_problem is not None else None
    if J is None:  # (the fused path keeps no problem: build the same rows)
        ik.start(robot.q_home, "left", np.eye(4))
        J = ik.build(targets).J
        w = ik.build(targets).w
    rows = w > 0
    assert np.abs(pulled - plain).max() > 1e-3  # the pull does move the joints
    leak = np.abs(J[rows] @ (pulled - plain)).max()
    assert leak < 1e-7
    # the old form: w ‖Δq − v‖² in the tasks' cost
    H = (J * w[:, None]).T @ J + (stack.regularization + 1.0) * np.eye(robot.nv)
    problem = ik.build(targets)
    soft = np.linalg.solve(H, (J * w[:, None]).T @ problem.e + 1.0 * 0.05 * np.ones(robot.nv))
    assert np.abs(J[rows] @ (soft - plain)).max() > 1e3 * leak
