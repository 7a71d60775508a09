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


@pytest.fixture(scope="module")
def romeo(tmp_path_factory):
    """Romeo (example-robot-data) drafted as docs/robots.md advises (``--crouch 0.03``)."""
    from qpgait.robot import example_robot_data_dir
    from qpgait.robot.draft import draft_spec, spec_yaml, urdf_reference

    erd = example_robot_data_dir()
    urdf = None if erd is None else erd / "romeo_description" / "urdf" / "romeo.urdf"
    if urdf is None or not urdf.is_file():
        pytest.skip("example-robot-data's romeo is not installed")
    out = tmp_path_factory.mktemp("romeo") / "romeo.yaml"
    draft = draft_spec(urdf, name="romeo", urdf_ref=urdf_reference(urdf, out.parent), crouch=0.03)
    out.write_text(spec_yaml(draft), encoding="utf-8")
    return out


def _romeo_walk(spec, steps: int, **fields) -> dict:
    import qpgait
    from qpgait.scenario import execute, parse_scenario, prepare_run
    from tests.test_robot_init import scaled_walk

    doc = scaled_walk(spec, qpgait.load_robot(spec).leg_length)
    doc["gait"]["steps"] = steps
    doc.update(fields)
    return execute(prepare_run(parse_scenario(doc, source="romeo"))).summary()


@pytest.mark.slow
def test_a_drafted_romeo_has_no_knot_stalled_by_the_posture_pull(romeo):
    """A drafted Romeo walking its scaled walk: with the default posture pull, and with 100× it,
    no knot fails (velocity bounds off); with its URDF's velocity limits as bounds, the knots
    that fail are those that fail without any pull, each at a joint velocity bound (the swing
    foot cannot keep up: no posture weight is the cause)."""
    from qpgait.scenario.schema import Scenario

    default = Scenario.model_fields["posture_weight"].default
    free = {"balance": {"velocity_limits": False, "analyse": False}}
    for weight in (default, 100 * default):
        s = _romeo_walk(romeo, 4, posture_weight=weight, **free)
        assert s["failed_knots"] == [], (weight, s["failures"][:2])
    bounded = _romeo_walk(romeo, 4, balance={"analyse": False})
    unpulled = _romeo_walk(romeo, 4, posture_weight=0.0, balance={"analyse": False})
    assert all("joint velocity limit reached" in f["reason"] for f in bounded["failures"])
    assert len(bounded["failed_knots"]) <= len(unpulled["failed_knots"])


# ------------------------------------------------------------------------------ one check
def test_the_check_gives_the_same_verdict_from_norms_and_from_the_dictionary(paper24):
    """The vectorised block norms and measure()'s dictionary, through the one check, agree; a
    masked task is not failed by the rows it does not keep; a checked user task is checked."""
    from qpgait.ik.convergence import ConvergenceCheck
    from qpgait.ik.stack import parse_task_stack

    robot, _stack, targets = paper24
    doc = {"tasks": {"base_orientation": {"weight": 1e3}, "com": {"weight": 1e3},
                     "swing_foot": {"weight": 1e2, "mask": [0, 1, 3, 4, 5]}}}  # fmt: skip
    stack = parse_task_stack(doc)
    ik = make_solver("qp", robot, stack)
    ik.start(robot.q_home, "left", np.eye(4))
    far = targets.T_world_swing.copy()
    far[2, 3] += 0.05  # 50 mm off in z only: the masked row
    t = targets.replace(T_world_swing=far)
    check = ConvergenceCheck.for_solver(ik, stack, 2e-4, 1e-3)
    for _ in range(6):
        ik.update(t)
    by_norms = check.evaluate(ik, t)
    by_dict = check.check(check.norms(ik.measure(t)))
    assert by_norms[0] and by_dict[0]
    assert by_norms[1] == pytest.approx(by_dict[1], abs=1e-12)
    # a user task marked converge is part of it
    ik2 = make_solver("qp", robot, stack, tasks=[_Far(robot.nv)])
    ik2.start(robot.q_home, "left", np.eye(4))
    check2 = ConvergenceCheck.for_solver(ik2, stack, 2e-4, 1e-3)
    assert not check2.evaluate(ik2, t)[0] and check2.off(check2.norms(ik2.measure(t)))[0].startswith("far ")


class _Far(Task):
    """A checked task whose error (1 m) no update can remove (its Jacobian is zero)."""

    def __init__(self, nv: int):
        super().__init__("far", 1e-6, converge=True)
        self.nv = nv

    def compute_error(self, cfg: Configuration) -> np.ndarray:
        return np.ones(1)

    def compute_jacobian(self, cfg: Configuration) -> np.ndarray:
        return np.zeros((1, self.nv))


# ------------------------------------------------------------------------------ one task model
def test_a_yaml_frame_task_and_a_user_frame_task_are_one(paper24):
    """``frames: {type: position}`` in a stack and a user :class:`FrameTask` (or the older
    FramePositionTask) with the same target give the same update."""
    from qpgait.ik.contract import FramePositionTask, FrameTask
    from qpgait.ik.stack import parse_task_stack

    robot, stack, targets = paper24
    ik0 = make_solver("qp", robot, stack)
    ik0.start(robot.q_home, "left", np.eye(4))
    target = ik0.configuration().frame_pose("l_forearm")[:3, 3] + [0.0, 0.01, 0.01]
    doc = stack.model_dump(exclude={"name"})
    doc["frames"] = {"elbow": {"frame": "l_forearm", "type": "position", "weight": 10.0, "mask": [1, 2]}}
    yaml_ik = make_solver("qp:daqp", robot, parse_task_stack(doc))
    yaml_ik.start(robot.q_home, "left", np.eye(4))
    yaml_ik.update(targets.replace(frames={"elbow": target}))
    for task in (FrameTask("elbow", "l_forearm", target, 10.0, mask=[1, 2]),
                 FramePositionTask("elbow", "l_forearm", target, 10.0, axes=(1, 2))):  # fmt: skip
        user = make_solver("qp:daqp", robot, stack, tasks=[task])
        user.start(robot.q_home, "left", np.eye(4))
        user.update(targets)
        np.testing.assert_allclose(user.q, yaml_ik.q, atol=1e-9)


def test_a_hard_user_task_holds_exactly_and_a_mask_drops_rows(paper24):
    from qpgait.ik.contract import FrameTask

    robot, stack, targets = paper24
    ik = make_solver("qp", robot, stack)
    ik.start(robot.q_home, "left", np.eye(4))
    p0 = ik.configuration().frame_pose("r_forearm")[:3, 3]
    # hard: the elbow's height exactly 20 mm up after the update (linearised), whatever the weights
    hard = FrameTask("elbow", "r_forearm", p0 + [0.03, 0.0, 0.02], mask=[2], priority="hard")
    ik = make_solver("qp", robot, stack, tasks=[hard])
    ik.start(robot.q_home, "left", np.eye(4))
    cfg0 = ik.configuration()
    ik.update(targets)
    problem = ik.last_problem
    dq = ik.q - robot.q_home
    sl = problem.slices["elbow"]
    assert "elbow" in problem.hard and problem.J_eq[sl].shape == (1, robot.nv)
    np.testing.assert_allclose(problem.J_eq[sl] @ dq, 0.02, atol=1e-9)
    assert ik.measure(targets)["elbow"].shape == (1,)  # the kept row only
    # the x row, masked out, is not pursued: the elbow's x barely moves
    assert abs(ik.configuration().frame_pose("r_forearm")[0, 3] - cfg0.frame_pose("r_forearm")[0, 3]) < 0.01


def test_solve_ik_takes_tasks_of_every_level_and_the_limits(paper24):
    from qpgait.ik import compile_tasks, solve_ik
    from qpgait.ik.contract import ConfigurationLimit, FrameTask, PostureTask, VelocityLimit

    robot = paper24[0]
    cfg = Configuration.at(robot, robot.q_home)
    p = cfg.frame_pose("left_hand")[:3, 3]
    hand = FrameTask("hand", "left_hand", p + [0.05, 0.0, 0.05], 10.0)
    height = FrameTask("rh", "right_hand", cfg.frame_pose("right_hand")[:3, 3] + [0, 0, 0.01], mask=[2],
                       priority="hard")  # fmt: skip
    posture = PostureTask(robot.q_home + 0.1)
    dt, v_max = 0.01, np.full(robot.nv, 2.0)
    limits = [ConfigurationLimit(), VelocityLimit(v_max)]
    v = solve_ik(cfg, [hand, height, posture], dt, constraints=limits)
    dq = v * dt
    assert np.abs(dq).max() <= 2.0 * dt + 1e-9 and np.abs(dq).max() > 0.5 * 2.0 * dt  # the bound binds
    problem = compile_tasks(cfg, [hand, height, posture], dt=dt, constraints=limits)
    np.testing.assert_allclose(problem.J_eq @ dq, 0.01, atol=1e-9)  # the hard row exactly
    # the posture (regularisation level) does not move the tasks' rows: same J Δq without it
    v0 = solve_ik(cfg, [hand, height], dt, constraints=limits)
    assert np.abs(problem.J @ (dq - v0 * dt)).max() < 1e-6
    with pytest.raises(Exception, match="dt"):
        solve_ik(cfg, [hand], 0.0)


@pytest.mark.parametrize("jacobian", ["fjacobian", "conventional"])
def test_the_stacks_blocks_as_task_objects_take_the_walking_solvers_step(paper24, jacobian):
    """stack_tasks: the chapter's blocks as Task objects; solve_ik on them (plus the limits) is the
    fused fast path's update, and measure()'s errors are theirs."""
    from qpgait.ik import solve_ik, stack_tasks

    robot, stack, targets = paper24
    stack = stack.with_jacobian(jacobian)
    ik = make_solver("qp", robot, stack)
    ik.start(robot.q_home, "left", np.eye(4))
    tasks = stack_tasks(stack, targets, point_keys=ik.kin.point_keys)
    cfg = ik.configuration()
    errors = ik.measure(targets)
    for task in tasks:
        np.testing.assert_allclose(task.compute_error(cfg), errors[task.name], atol=1e-12)
    v = solve_ik(cfg, tasks, 1.0, damping=stack.regularization)
    ik.update(targets)
    np.testing.assert_allclose(robot.q_home + v, ik.q, atol=1e-8)


@pytest.mark.parametrize("name", ["paper24", "talos"])
def test_the_fused_path_and_the_general_path_take_the_same_pulled_step(name):
    """With a posture pull, plain `qp` (fused: the pull from the task step's factor) and
    `qp:daqp` (general: regularisation_step) give the same posture, with bounds active too."""
    from tests.test_ik import shifted_targets

    robot = robot_by_name(name)
    stack = load_task_stack("fjacobian")
    s = robot.leg_length / 0.281
    q_ref = np.clip(robot.q_home + 0.2, robot.q_min, robot.q_max)
    near = shifted_targets(robot, dx=0.02 * s, dcom=0.01 * s)
    far = shifted_targets(robot, dx=0.3 * s, dcom=0.1 * s)  # bounds active
    for tg in (near, far):
        fast = make_solver("qp", robot, stack, {"reuse_jacobian": False})
        ref = make_solver("qp:daqp", robot, stack)
        for ik in (fast, ref):
            ik.start(robot.q_home, "left", np.eye(4))
            ik.set_posture_pull(1e-2, q_ref)
        for _ in range(6):
            fast.update(tg)
            ref.update(tg)
            np.testing.assert_allclose(fast.q, ref.q, atol=1e-8)
            fast.warm_start(ref.q)
    assert fast.step.active_set_solves + fast.step.fallback_solves > 0  # (the far targets' bounds)


def test_the_walking_solver_takes_the_limit_constraints_as_bounds(paper24):
    """ConfigurationLimit given to the walking solver is its bounds (the same step as without);
    a VelocityLimit, which needs a period, is refused with what to use instead."""
    from qpgait.errors import ParameterError
    from qpgait.ik.contract import ConfigurationLimit, VelocityLimit

    robot, stack, targets = paper24
    steps = []
    for constraints in ((), (ConfigurationLimit(),)):
        ik = make_solver("qp:daqp", robot, stack, tasks=[_Nothing(robot.nv)], constraints=constraints)
        ik.start(robot.q_home, "left", np.eye(4))
        ik.update(targets)
        steps.append(ik.q.copy())
    np.testing.assert_allclose(steps[1], steps[0], atol=1e-9)
    with pytest.raises(ParameterError, match="set_motion_bounds"):
        make_solver("qp", robot, stack, constraints=[VelocityLimit()])
