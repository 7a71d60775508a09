"""IK layer: QP backends keep hard limits, validation rules match their closed forms."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize

from qpgait.errors import InputError, SolverError, UnknownNameError
from qpgait.ik import (
    PinvStep,
    Targets,
    load_task_stack,
    make_solver,
    parse_task_stack,
    qp_backend_names,
    rdls_damping,
)
from qpgait.ik.pinv import joint_limit_criterion, joint_limit_gradient
from qpgait.ik.problem import IKProblem
from qpgait.kinematics import world_state
from tests.conftest import robot_by_name

QP_SOLVERS = ["qp"] + [f"qp:{b}" for b in qp_backend_names()]


def shifted_targets(robot, dx=0.005, dcom=0.002, stance="left"):
    ws = world_state(robot, robot.q_home, stance)
    T = ws.T_world_swing.copy()
    T[0, 3] += dx
    return Targets(
        R_world_base=ws.R_world_base,
        T_world_swing=T,
        p_world_com=ws.p_world_com + np.array([dcom, 0.0, 0.0]),
        points=dict(ws.points),
    )


def max_position_error(errors):
    return max(np.abs(errors["swing_foot"][:3]).max(), np.abs(errors["com"]).max())


@pytest.mark.parametrize("solver", QP_SOLVERS + ["pinv", "rdls", "wln", "rwln"])
@pytest.mark.parametrize("name", ["paper24", "talos", "g1"])
def test_updates_converge_quadratically(name, solver):
    robot = robot_by_name(name)
    stack = load_task_stack("fjacobian")
    options = {"reuse_jacobian": False} if solver == "qp" else None  # full Newton steps
    ik = make_solver(solver, robot, stack, options)
    ik.start(robot.q_home, "left", np.eye(4))
    tg = shifted_targets(robot)
    errs = []
    for _ in range(3):
        errs.append(max_position_error(ik.measure(tg)))
        ik.update(tg)
    errs.append(max_position_error(ik.measure(tg)))
    assert errs[0] == pytest.approx(0.005)
    assert errs[1] < 1e-4  # one Newton step on the coupled system: second-order residual
    assert errs[2] < 1e-7
    assert errs[3] < 1e-9


@pytest.mark.parametrize("name", ["paper24", "talos", "g1"])
def test_reused_jacobian_steps_contract_and_rebuild_when_they_stop(name):
    """`qp`'s simplified-Newton steps: cheap, contracting, never used across targets or stances."""
    robot = robot_by_name(name)
    stack = load_task_stack("fjacobian")
    ik = make_solver("qp", robot, stack)
    newton = make_solver("qp", robot, stack, {"reuse_jacobian": False})
    for solver in (ik, newton):
        solver.start(robot.q_home, "left", np.eye(4))
    tg = shifted_targets(robot)
    errs = [max_position_error(ik.measure(tg))]
    for _ in range(4):
        ik.update(tg)
        newton.update(tg)
        errs.append(max_position_error(ik.measure(tg)))
    assert ik.reused_updates >= 2  # the steps after the first one reused its Jacobian
    assert errs[1] < 1e-4  # the first step is the full Newton step
    # linear convergence, but fast: every reused step shrinks the error at least 4×
    assert all(b < 0.25 * a for a, b in zip(errs[1:4], errs[2:5]))
    assert errs[-1] < 1e-8
    # the same checked-task solution as full Newton steps (postures may differ by ~1e-6 rad along
    # directions only the light, conflicting tasks see: the least-squares fixed points J₀ᵀWe = 0
    # and J(q)ᵀWe = 0 differ by O(‖J − J₀‖·‖residual‖))
    assert max_position_error(newton.measure(tg)) < 1e-8
    # new targets (a new knot): a full step again, never the old factorisation
    before = ik.reused_updates
    tg2 = shifted_targets(robot, dx=0.004)
    ik.update(tg2)
    assert ik.reused_updates == before
    ik.set_stance("right")
    ik.update(tg2)
    assert ik.reused_updates == before


@pytest.mark.parametrize("solver", QP_SOLVERS)
@pytest.mark.parametrize("name", ["paper24", "talos", "g1"])
def test_hard_limits_never_exceeded(name, solver):
    """A target far out of reach drives joints into their limits: they stay inside to 1e-9."""
    robot = robot_by_name(name)
    stack = load_task_stack("fjacobian")
    ik = make_solver(solver, robot, stack)
    ik.start(robot.q_home, "left", np.eye(4))
    s = robot.leg_length / 0.281
    tg = shifted_targets(robot, dx=0.3 * s, dcom=0.1 * s)
    for _ in range(15):
        ik.update(tg)
        q = ik.q
        assert np.all(q >= robot.q_min - 1e-9) and np.all(q <= robot.q_max + 1e-9)
    # some joint is at a limit: the bound was active, not merely unreached
    assert np.min(np.minimum(ik.q - robot.q_min, robot.q_max - ik.q)) < 1e-6


def test_start_outside_limits_recovers():
    robot = robot_by_name("paper24")
    stack = load_task_stack("fjacobian")
    ik = make_solver("qp", robot, stack)
    q0 = robot.q_home.copy()
    knee = robot.limb_index["left_leg"][3]
    q0[knee] = robot.q_min[knee] - 0.05  # hyper-extended: outside
    ik.start(q0, "left", np.eye(4))
    ik.update(shifted_targets(robot, 0.0, 0.0))
    assert robot.q_min[knee] - 1e-9 <= ik.q[knee]


def test_step_limit_bounds_each_update():
    robot = robot_by_name("paper24")
    ik = make_solver("qp", robot, load_task_stack("fjacobian"), {"step_limit": 0.01})
    ik.start(robot.q_home, "left", np.eye(4))
    q_before = ik.q.copy()
    ik.update(shifted_targets(robot, dx=0.05))
    assert np.abs(ik.q - q_before).max() <= 0.01 + 1e-9


def _problem(rng, m=12, n=20):
    J = rng.normal(size=(m, n))
    e = rng.normal(size=m)
    return IKProblem(
        q=np.zeros(n),
        J=J,
        e=e,
        w=np.ones(m),
        J_eq=np.zeros((0, n)),
        e_eq=np.zeros(0),
        lb=-np.full(n, 1e3),
        ub=np.full(n, 1e3),
        mu=0.0,
        slices={"t": slice(0, m)},
        hard=(),
    )


def test_pinv_is_minimum_norm():
    rng = np.random.default_rng(0)
    p = _problem(rng)
    dq = PinvStep("pinv", -np.ones(20), np.ones(20))(p)
    np.testing.assert_allclose(p.J @ dq, p.e, atol=1e-12)
    np.testing.assert_allclose(dq, np.linalg.pinv(p.J) @ p.e, atol=1e-12)
    # any null-space perturbation is longer
    N = np.linalg.svd(p.J)[2][12:].T
    for _ in range(5):
        assert np.linalg.norm(dq + N @ rng.normal(size=8)) > np.linalg.norm(dq)


def test_wln_is_weighted_least_norm_and_corrected_eq12():
    rng = np.random.default_rng(1)
    p = _problem(rng)
    q_min, q_max = -np.ones(20), np.ones(20)
    step = PinvStep("wln", q_min, q_max)
    p.q = rng.uniform(-0.9, 0.9, 20)
    step.weights(p.q - 0.01 * np.sign(p.q))  # previous posture: moving towards the limits
    W = None
    dq = step(p)
    W = 1.0 + np.abs(joint_limit_gradient(p.q, q_min, q_max))  # all joints moved outwards
    np.testing.assert_allclose(p.J @ dq, p.e, atol=1e-10)
    Winv = np.diag(1.0 / W)
    np.testing.assert_allclose(dq, Winv @ p.J.T @ np.linalg.solve(p.J @ Winv @ p.J.T, p.e), atol=1e-10)
    # corrected eq. 12: the homogeneous term lies in the null space of J
    Jp = np.linalg.pinv(p.J)
    Wh = np.diag(W**-0.5)
    homogeneous = (Wh @ np.linalg.pinv(p.J @ Wh) - Jp) @ p.e
    assert np.abs(p.J @ homogeneous).max() < 1e-12
    np.testing.assert_allclose(Jp @ p.e + homogeneous, dq, atol=1e-10)
    # no random null-space perturbation has a smaller weighted norm
    N = np.linalg.svd(p.J)[2][12:].T
    for _ in range(5):
        d2 = dq + N @ rng.normal(size=8) * 0.1
        assert d2 @ (W * d2) > dq @ (W * dq)


def test_wln_weight_rule_only_when_moving_towards_limit():
    q_min, q_max = -np.ones(3), np.ones(3)
    step = PinvStep("wln", q_min, q_max)
    step.weights(np.array([0.5, 0.5, 0.0]))
    w = step.weights(np.array([0.6, 0.4, 0.0]))  # joint 0 towards its limit, joint 1 away
    assert w[0] > 1.0 and w[1] == 1.0


def test_joint_limit_gradient_matches_finite_differences():
    rng = np.random.default_rng(2)
    q_min, q_max = -rng.uniform(0.5, 2, 6), rng.uniform(0.5, 2, 6)
    q = rng.uniform(q_min * 0.9, q_max * 0.9)
    g = joint_limit_gradient(q, q_min, q_max)
    for i in range(6):
        d = np.zeros(6)
        d[i] = 1e-7
        fd = (joint_limit_criterion(q + d, q_min, q_max) - joint_limit_criterion(q - d, q_min, q_max)) / 2e-7
        assert g[i] == pytest.approx(fd, rel=1e-5, abs=1e-7)
    mid = 0.5 * (q_min + q_max)
    assert joint_limit_criterion(mid, q_min, q_max) == pytest.approx(6.0)
    np.testing.assert_allclose(joint_limit_gradient(mid, q_min, q_max), 0.0, atol=1e-12)


def test_rdls_schedule():
    assert rdls_damping(2.0, 1.0, 1e-3) == 0.0
    assert rdls_damping(0.0, 1.0, 1e-3) == 1e-3
    eps = 1e-6  # squared schedule: zero slope at h_s
    assert (rdls_damping(1.0 - eps, 1.0, 1e-3) - rdls_damping(1.0, 1.0, 1e-3)) / eps < 1e-8
    assert rdls_damping(0.5, 1.0, 1e-3, "linear") == pytest.approx(5e-4)


@pytest.mark.parametrize("backend", QP_SOLVERS)
def test_qp_with_unit_weights_equals_rwln_step(backend):
    """derivations.md, QP mode: unit weights, no active bound → QP step = (JᵀJ + α W)⁻¹ Jᵀ d (RWLN)."""
    robot = robot_by_name("paper24")
    doc = {
        "jacobian": "fjacobian",
        "regularization": 1e-4,
        "tasks": {
            k: {"weight": 1.0}
            for k in ("base_orientation", "swing_foot", "com", "left_hand", "right_hand", "head")
        },
    }
    stack = parse_task_stack(doc)
    ik = make_solver(backend, robot, stack)
    ik.start(robot.q_home, "left", np.eye(4))
    tg = shifted_targets(robot)
    p = ik.build(tg)
    J, e = p.J.copy(), p.e.copy()
    ik.update(tg)
    dq_qp = ik.q - robot.q_home
    dq_closed = np.linalg.solve(J.T @ J + 1e-4 * np.eye(robot.nv), J.T @ e)
    # exact active-set backends to round-off; iterative ones to their tolerance / μ
    atol = 1e-10 if backend in ("qp", "qp:daqp", "qp:quadprog") else 1e-6
    np.testing.assert_allclose(dq_qp, dq_closed, atol=atol)
    dq_lsq = scipy.optimize.lsq_linear(
        np.vstack([J, 1e-2 * np.eye(robot.nv)]), np.r_[e, np.zeros(robot.nv)]
    ).x
    np.testing.assert_allclose(dq_closed, dq_lsq, atol=1e-8)
    # and the RWLN closed form with W = I and α_W = μ: W⁻¹Jᵀ(JW⁻¹Jᵀ + αI)⁻¹ d
    np.testing.assert_allclose(
        dq_closed, J.T @ np.linalg.solve(J @ J.T + 1e-4 * np.eye(J.shape[0]), e), atol=1e-8
    )


def test_hard_task_is_met_exactly():
    robot = robot_by_name("paper24")
    doc = {
        "tasks": {
            "com": {"weight": 1.0, "priority": "hard"},
            "swing_foot": {"weight": 1.0},
            "base_orientation": {"weight": 1.0},
        }
    }
    ik = make_solver("qp:daqp", robot, parse_task_stack(doc))
    ik.start(robot.q_home, "left", np.eye(4))
    tg = shifted_targets(robot)
    p = ik.build(tg)
    J_eq, e_eq = p.J_eq.copy(), p.e_eq.copy()
    q0 = ik.q.copy()
    ik.update(tg)
    np.testing.assert_allclose(J_eq @ (ik.q - q0), e_eq, atol=1e-9)


def test_failed_qp_raises_solver_error_with_evidence():
    robot = robot_by_name("paper24")
    doc = {
        "tasks": {
            "com": {"weight": 1.0, "priority": "hard"},
            "swing_foot": {"weight": 1.0, "priority": "hard"},
        }
    }
    ik = make_solver("qp:daqp", robot, parse_task_stack(doc))
    ik.start(robot.q_home, "left", np.eye(4))
    tg = shifted_targets(robot, dx=0.4, dcom=0.2)  # hard tasks beyond the joint limits' reach
    with pytest.raises(SolverError) as exc:
        for _ in range(20):
            ik.update(tg)
    assert exc.value.problem is not None and exc.value.tasks


def test_unknown_solver_lists_available():
    robot = robot_by_name("paper24")
    with pytest.raises(UnknownNameError, match="qp:daqp"):
        make_solver("qp:gurobi9", robot, load_task_stack("fjacobian"))
    with pytest.raises(UnknownNameError, match="rdls"):
        make_solver("newton", robot, load_task_stack("fjacobian"))


def test_task_stack_validation(tmp_path):
    with pytest.raises(InputError, match="unknown task"):
        parse_task_stack({"tasks": {"left_elbow": {"weight": 1}}})
    with pytest.raises(InputError, match="weight"):
        parse_task_stack({"tasks": {"com": {"weight": -1}}})
    with pytest.raises(InputError, match="mask"):
        parse_task_stack({"tasks": {"head": {"mask": [0, 5]}}})
    with pytest.raises(UnknownNameError, match="fjacobian"):
        load_task_stack("nonexistent_stack")
    bad = tmp_path / "s.yaml"
    bad.write_text("tasks: {com: {weight: 1}\n")
    with pytest.raises(InputError, match="line"):
        load_task_stack(bad)
    assert load_task_stack("conventional").jacobian == "conventional"


def test_masked_task_uses_only_its_rows():
    robot = robot_by_name("paper24")
    stack = parse_task_stack({"tasks": {"com": {"weight": 1.0, "mask": [0, 1]}, "base_orientation": {}}})
    ik = make_solver("qp", robot, stack)
    ik.start(robot.q_home, "left", np.eye(4))
    p = ik.build(shifted_targets(robot, 0.0, 0.002))
    assert p.J.shape == (5, robot.nv)


def test_general_frame_tasks_for_task_space_control():
    """Library use without walking: position, orientation and pose tasks on arbitrary frames."""
    robot = robot_by_name("talos")
    stack = parse_task_stack(
        {
            "tasks": {
                "com": {"weight": 1e3},
                "base_orientation": {"weight": 1e3},
                "posture": {"weight": 1e-4},
            },
            "frames": {
                "elbow": {"frame": "arm_left_4_link", "type": "position", "weight": 10.0},
                "gaze": {"frame": "head_2_link", "type": "orientation", "weight": 1.0},
                "right_wrist": {"frame": "arm_right_7_link", "type": "pose", "weight": 10.0},
            },
        }
    )
    ik = make_solver("qp", robot, stack)
    ik.start(robot.q_home, "left", np.eye(4))
    ws = world_state(robot, robot.q_home, "left")
    kin = ik.kin
    kin.update(robot.q_home, "left", np.eye(4))
    T_elbow = kin.frame_pose(robot.model.getFrameId("arm_left_4_link"))
    T_head = kin.frame_pose(robot.model.getFrameId("head_2_link"))
    T_wrist = kin.frame_pose(robot.model.getFrameId("arm_right_7_link"))
    import pinocchio as pin

    T_wrist_target = T_wrist.copy()
    T_wrist_target[:3, 3] += [0.03, 0.0, 0.02]
    T_wrist_target[:3, :3] = pin.rpy.rpyToMatrix(0.0, 0.1, 0.0) @ T_wrist[:3, :3]
    targets = Targets(
        R_world_base=ws.R_world_base,
        p_world_com=ws.p_world_com,
        q_posture=robot.q_home,
        frames={
            "elbow": T_elbow[:3, 3] + [0.0, 0.02, 0.0],
            "gaze": pin.rpy.rpyToMatrix(0.0, 0.0, 0.15) @ T_head[:3, :3],
            "right_wrist": T_wrist_target,
        },
    )
    first = ik.measure(targets)
    assert set(first) >= {"elbow", "gaze", "right_wrist", "com"} and first["right_wrist"].shape == (6,)
    for _ in range(6):
        ik.update(targets)
    err = ik.measure(targets)
    assert np.linalg.norm(err["elbow"]) < 1e-4 < np.linalg.norm(first["elbow"])
    assert np.linalg.norm(err["gaze"]) < 1e-3 < np.linalg.norm(first["gaze"])
    assert np.linalg.norm(err["right_wrist"]) < 1e-3
    assert np.linalg.norm(err["com"]) < 1e-4  # the stance leg keeps the CoM while the arms move


def test_frame_task_validation():
    robot = robot_by_name("paper24")
    stack = parse_task_stack({"frames": {"x": {"frame": "no_such_frame"}}})
    with pytest.raises(UnknownNameError, match="no_such_frame"):
        make_solver("qp", robot, stack)
    with pytest.raises(InputError, match="mask"):
        parse_task_stack({"frames": {"x": {"frame": "l_hand", "type": "position", "mask": [4]}}})
    with pytest.raises(InputError, match="frames.com: frame task name 'com' is the name of a block task"):
        parse_task_stack({"frames": {"com": {"frame": "l_hand"}}})
    # the library's messages are the scenario's: the field, what was given, what is allowed
    with pytest.raises(InputError, match=r"tasks\.com\.mask: got \[0, 5\]; must be a non-empty list"):
        parse_task_stack({"tasks": {"com": {"mask": [0, 5]}}})
    with pytest.raises(UnknownNameError, match="did you mean 'com'"):
        parse_task_stack({"tasks": {"cmo": {}}})
    with pytest.raises(InputError, match=r"tasks\.com\.weight: got 0; must be a number from 1e-12 to 1e12"):
        parse_task_stack({"tasks": {"com": {"weight": 0}}})


def march_with_daqp(robot, stack, targets, updates: int):
    """Plain `qp` (no reused Jacobian) and `qp:daqp` from home towards ``targets``, ``updates``
    times, each update from the same posture (daqp's last); asserts after every update that both
    give the same posture, inside the joint limits. Returns the `qp` solver."""
    fast = make_solver("qp", robot, stack, {"reuse_jacobian": False})
    ref = make_solver("qp:daqp", robot, stack)
    for ik in (fast, ref):
        ik.start(robot.q_home, "left", np.eye(4))
    for _ in range(updates):
        fast.update(targets)
        ref.update(targets)
        np.testing.assert_allclose(fast.q, ref.q, atol=1e-9)
        assert np.all(fast.q >= robot.q_min) and np.all(fast.q <= robot.q_max)
        fast.warm_start(ref.q)  # the next update from the same posture
    return fast


@pytest.mark.parametrize("name", ["paper24", "talos"])
def test_plain_qp_fast_path_equals_daqp_with_and_without_active_bounds(name):
    """`qp` (fused unconstrained step; with a bound hit, the active-set step checked against the
    KKT conditions, else daqp) gives daqp's solution, update after update (both start each
    update from the same posture: a far target's problem is ill-conditioned, and chained
    updates would amplify the two solvers' round-off)."""
    robot = robot_by_name(name)
    stack = load_task_stack("fjacobian")
    s = robot.leg_length / 0.281
    counts = []
    for dx in (0.005 * s, 0.3 * s):  # reachable (no bound active), then far (bounds active)
        tg = shifted_targets(robot, dx=dx, dcom=dx / 3)
        step = march_with_daqp(robot, stack, tg, 6).step
        counts.append((step.fast_solves, step.fallback_solves + step.active_set_solves))
    assert counts[0] == (6, 0)  # nothing active: the unconstrained step every time
    assert counts[1][1] > 0  # a bound active: the QP with its active bounds solved


def test_targets_are_immutable_copies():
    """A Targets cannot change under a solver that cached its errors: its arrays are read-only
    copies, its fields frozen; replace() makes a new one, whose errors are measured anew."""
    import dataclasses

    from qpgait.ik import Targets, load_task_stack, make_solver
    from qpgait.kinematics import world_state
    from tests.conftest import robot_by_name

    robot = robot_by_name("paper24")
    ws = world_state(robot, robot.q_home, "left")
    p = ws.p_world_com + [0.1, 0.0, 0.0]
    tg = Targets(
        R_world_base=ws.R_world_base, T_world_swing=ws.T_world_swing, p_world_com=p, points=ws.points
    )
    p[0] += 1.0  # the caller's array is not the target's
    assert tg.p_world_com[0] == pytest.approx(ws.p_world_com[0] + 0.1)
    with pytest.raises(dataclasses.FrozenInstanceError):
        tg.p_world_com = ws.p_world_com
    with pytest.raises(ValueError):
        tg.p_world_com[0] = 0.0
    with pytest.raises(TypeError):
        tg.points["head"] = np.zeros(3)
    ik = make_solver("qp", robot, load_task_stack("fjacobian"))
    ik.start(robot.q_home, "left", np.eye(4))
    assert np.linalg.norm(ik.measure(tg)["com"]) == pytest.approx(0.1, abs=1e-9)
    moved = tg.replace(p_world_com=ws.p_world_com + [0.5, 0.0, 0.0])
    assert np.linalg.norm(ik.measure(moved)["com"]) == pytest.approx(0.5, abs=1e-9)
    from qpgait.errors import ParameterError

    with pytest.raises(ParameterError, match="p_world_com"):
        Targets(p_world_com=np.zeros(2))


def test_posture_pull_is_the_same_on_the_fused_and_the_generic_path():
    """set_posture_pull adds w‖q + Δq − q_ref‖²: the fused Cholesky step and the QP backend agree,
    and the pull moves an unconstrained redundant posture towards q_ref."""
    from qpgait.ik import Targets, load_task_stack, make_solver
    from qpgait.kinematics import world_state
    from tests.conftest import robot_by_name

    robot = robot_by_name("paper24")
    stack = load_task_stack("fjacobian")
    ws = world_state(robot, robot.q_home, "left")
    targets = Targets(R_world_base=ws.R_world_base, T_world_swing=ws.T_world_swing,
                      p_world_com=ws.p_world_com + [0.01, 0.0, 0.0], points=ws.points)  # fmt: skip
    q_ref = robot.q_home + 0.05
    steps = {}
    for name in ("qp", "qp:daqp"):
        ik = make_solver(name, robot, stack)
        ik.start(robot.q_home, "left", np.eye(4))
        ik.set_posture_pull(1e-2, q_ref)
        ik.update(targets)
        steps[name] = ik.q - robot.q_home
    np.testing.assert_allclose(steps["qp"], steps["qp:daqp"], atol=1e-9)
    plain = make_solver("qp", robot, stack)
    plain.start(robot.q_home, "left", np.eye(4))
    plain.update(targets)
    d_pull = np.linalg.norm(robot.q_home + steps["qp"] - q_ref)
    d_plain = np.linalg.norm(plain.q - q_ref)
    assert d_pull < d_plain  # pulled towards q_ref


@pytest.mark.parametrize("name", ["paper24", "talos"])
def test_error_record_and_pose_agree_with_measuring_again(name):
    """The knot loop's record of the last check (``error_record``) equals the per-task norms of a
    fresh ``measure``, masked rows and missing targets included, and is None once the posture
    moved; ``pose()`` equals the kinematics' world state."""
    from qpgait.walk.loop import _Checker

    robot = robot_by_name(name)
    base = load_task_stack("fjacobian")
    masked = parse_task_stack(
        {"tasks": {"swing_foot": {"weight": 1000, "mask": [0, 1, 2, 5]}, "com": {"weight": 100},
                   "base_orientation": {"weight": 10}, "left_hand": {"weight": 1}}},
        "<test>",
    )  # fmt: skip
    for stack in (base, masked):
        ik = make_solver("qp", robot, stack)
        T = np.eye(4)
        T[:3, 3] = [0.05, -0.02, 0.0]
        ik.start(robot.q_home, "right", T)
        targets = shifted_targets(robot, stance="right").replace(points={})  # no hand/head targets
        checker = _Checker(stack, 2e-4, 1e-3)
        ik.update(targets)
        assert ik.error_record(targets) is None  # not checked at this posture yet
        checker.evaluate(ik, targets)
        record = ik.error_record(targets)
        fresh = checker.norms(ik.measure(targets))
        assert record.keys() == fresh.keys()
        assert all(abs(record[k] - fresh[k]) <= 1e-15 for k in fresh)
        assert ik.error_record(targets.replace(p_world_com=targets.p_world_com)) is None  # other targets
        pose, ws = ik.pose(), ik.kin.world_state()
        for a, b in ((pose.T_world_base, ws.T_world_base), (pose.T_world_stance, ws.T_world_stance),
                     (pose.T_world_swing, ws.T_world_swing), (pose.p_world_com, ws.p_world_com)):  # fmt: skip
            assert np.allclose(a, b, atol=1e-14)


@pytest.mark.parametrize("name", ["paper24", "talos"])
def test_stance_switch_keeps_the_landing_foot_where_it_is(name):
    """Re-rooting at the swing foot roots the IK at that foot's world pose (the kinematics' own),
    and the posture's world state does not move; a side that is not left/right is refused."""
    robot = robot_by_name(name)
    ik = make_solver("qp", robot, load_task_stack("fjacobian"))
    T = np.eye(4)
    T[:3, 3] = [0.1, -0.3, 0.0]
    ik.start(robot.q_home + 0.02, "left", T)
    before = ik.pose()
    ik.set_stance("right")
    after = ik.pose()
    np.testing.assert_allclose(ik.T_world_stance, before.T_world_swing, atol=1e-14)
    np.testing.assert_allclose(after.T_world_base, before.T_world_base, atol=1e-12)
    np.testing.assert_allclose(after.p_world_com, before.p_world_com, atol=1e-12)
    with pytest.raises(InputError, match="stance"):
        ik.set_stance("middle")


def test_misused_targets_and_solvers_say_what_is_wrong():
    """The library's own errors, each naming the field, for targets that cannot be meant: a
    'rotation' that is not one, a posture target of the wrong length, a frame target for a task
    the stack lacks or of the wrong shape, a user task that is not one, a negative tolerance."""
    from qpgait.errors import ParameterError
    from qpgait.ik import parse_task_stack

    with pytest.raises(ParameterError, match=r"R_world_base: not a rotation matrix"):
        Targets(R_world_base=np.ones((3, 3)))
    T = np.eye(4)
    T[3, 0] = 1.0
    with pytest.raises(ParameterError, match=r"T_world_swing: got bottom row"):
        Targets(T_world_swing=T)
    robot = robot_by_name("paper24")
    stack = parse_task_stack({
        "tasks": {"com": {"weight": 1.0}},
        "frames": {"wrist": {"frame": "l_hand", "type": "position", "weight": 1.0}},
    })  # fmt: skip
    ik = make_solver("qp", robot, stack)
    ik.start(robot.q_home, "left", np.eye(4))
    p_com = ik.pose().p_world_com
    with pytest.raises(ParameterError, match=rf"q_posture: got shape \(3,\); must be \({robot.nq},\)"):
        ik.update(Targets(p_world_com=p_com, q_posture=np.zeros(3)))
    with pytest.raises(UnknownNameError, match=r"frames: no frame task 'wirst'; did you mean 'wrist'"):
        ik.update(Targets(p_world_com=p_com, frames={"wirst": np.zeros(3)}))
    with pytest.raises(ParameterError, match=r"frames.wrist: got shape \(4, 4\); a position task"):
        ik.update(Targets(p_world_com=p_com, frames={"wrist": np.eye(4)}))
    ik.update(Targets(p_world_com=p_com, frames={"wrist": ik.pose().T_world_base[:3, 3]}))  # fine
    with pytest.raises(ParameterError, match=r"tasks\[0\]: got 'hello'; must be a task"):
        make_solver("qp", robot, stack, tasks=["hello"])
    with pytest.raises(ParameterError, match=r"tolerance_m: got -1"):
        ik.set_tolerance(-1)
