"""Stance-rooted kinematics: every row block against finite differences and pinocchio."""

from __future__ import annotations

import zlib
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from qpgait.kinematics import BLOCK_ROWS, StanceKinematics, row_blocks, world_state
from tests.conftest import robot_by_name

EPS = 1e-6


def random_posture(robot, rng, spread=0.4):
    q = robot.q_home + rng.uniform(-spread, spread, robot.nq)
    return np.clip(q, robot.q_min + 1e-3, robot.q_max - 1e-3)


def world_quantities(robot, q, stance, T_ws):
    ws = world_state(robot, q, stance, T_ws)
    return ws


def finite_difference_blocks(robot, q, stance, T_ws=None):
    """Central differences of world quantities with the stance foot held at T_ws."""
    cols = {k: [] for k in ("base_orientation", "swing_foot", "com", "left_hand", "right_hand", "head")}
    for i in range(robot.nv):
        dq = np.zeros(robot.nv)
        dq[i] = EPS
        a = world_quantities(robot, q + dq, stance, T_ws)
        b = world_quantities(robot, q - dq, stance, T_ws)
        cols["base_orientation"].append(pin.log3(a.R_world_base @ b.R_world_base.T) / (2 * EPS))
        cols["swing_foot"].append(
            np.r_[
                (a.p_world_swing - b.p_world_swing) / (2 * EPS),
                pin.log3(a.R_world_swing @ b.R_world_swing.T) / (2 * EPS),
            ]
        )
        cols["com"].append((a.p_world_com - b.p_world_com) / (2 * EPS))
        for k in a.points:
            cols[k].append((a.points[k] - b.points[k]) / (2 * EPS))
    return {k: np.array(v).T for k, v in cols.items() if v}


EXAMPLE_DIR = Path(__file__).resolve().parents[1] / "examples" / "robots"
EXAMPLES = [str(p) for p in sorted(EXAMPLE_DIR.glob("*.yaml"))]  # robots drafted by `robot init`


@pytest.mark.parametrize("name", ["paper24", "talos", "g1", *EXAMPLES])
@pytest.mark.parametrize("stance", ["left", "right"])
def test_fjacobian_matches_finite_differences(name, stance):
    robot = robot_by_name(name)
    rng = np.random.default_rng(zlib.crc32(f"{name}-{stance}".encode()))  # the same seed in every process
    for trial in range(2):
        q = random_posture(robot, rng)
        # a non-trivial world pose of the stance foot too
        T_ws = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, rng.uniform(-1, 1)), rng.uniform(-1, 1, 3)).homogeneous
        T = None if trial == 0 else T_ws
        blocks = {k: v.copy() for k, v in row_blocks(robot, q, stance, "fjacobian", T).items()}
        fd = finite_difference_blocks(robot, q, stance, T)
        assert set(blocks) == set(fd)
        for key, J in blocks.items():
            assert J.shape == (BLOCK_ROWS[key], robot.nv)
            np.testing.assert_allclose(J, fd[key], atol=1e-6, err_msg=f"{name} {stance} {key}")


@pytest.mark.parametrize("name", ["paper24", "talos", "g1", *EXAMPLES])
def test_matches_floating_base_elimination(name):
    """J~ = J_x,θ − J_x,b J_c,b⁻¹ J_c,θ computed with a free-flyer pinocchio model."""
    robot = robot_by_name(name)
    fb = robot.floating_model()
    assert [fb.names[i] for i in range(2, fb.njoints)] == list(robot.joint_names)
    data = fb.createData()
    rng = np.random.default_rng(7)
    q = random_posture(robot, rng)
    stance, swing = "right", "left"
    ws = world_state(robot, q, stance)
    q_fb = np.r_[pin.SE3ToXYZQUAT(pin.SE3(ws.T_world_base)), q]
    pin.computeJointJacobians(fb, data, q_fb)
    pin.updateFramePlacements(fb, data)
    Jc = pin.getFrameJacobian(fb, data, fb.getFrameId(robot.frames[f"{stance}_foot"]), pin.LOCAL)
    # the stance foot is at the identity in this world
    np.testing.assert_allclose(
        data.oMf[fb.getFrameId(robot.frames[f"{stance}_foot"])].homogeneous, np.eye(4), atol=1e-12
    )

    def reduce(Jx):
        return Jx[:, 6:] - Jx[:, :6] @ np.linalg.solve(Jc[:, :6], Jc[:, 6:])

    blocks = row_blocks(robot, q, stance)
    Jsw = pin.getFrameJacobian(
        fb, data, fb.getFrameId(robot.frames[f"{swing}_foot"]), pin.LOCAL_WORLD_ALIGNED
    )
    np.testing.assert_allclose(blocks["swing_foot"], reduce(Jsw), atol=1e-9)
    Jcom = pin.jacobianCenterOfMass(fb, data, q_fb)
    np.testing.assert_allclose(blocks["com"], reduce(Jcom), atol=1e-9)
    Jb = pin.getFrameJacobian(fb, data, fb.getFrameId(robot.frames["base"]), pin.LOCAL_WORLD_ALIGNED)
    np.testing.assert_allclose(blocks["base_orientation"], reduce(Jb)[3:], atol=1e-9)
    for key in [k for k in ("left_hand", "right_hand", "head") if robot.frames.get(k)]:
        Jp = pin.getFrameJacobian(fb, data, fb.getFrameId(robot.frames[key]), pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(blocks[key], reduce(Jp)[:3], atol=1e-9)
    # and the whole-robot CoM (root link included) agrees with the free-flyer model's
    np.testing.assert_allclose(ws.p_world_com, pin.centerOfMass(fb, data, q_fb), atol=1e-12)


def test_conventional_zeroes_stance_columns_of_other_limbs(any_robot):
    robot = any_robot
    q = robot.q_home
    fj = {k: v.copy() for k, v in row_blocks(robot, q, "left", "fjacobian").items()}
    cv = {k: v.copy() for k, v in row_blocks(robot, q, "left", "conventional").items()}
    stance = robot.limb_index["left_leg"]
    other = np.setdiff1d(np.arange(robot.nv), stance)
    for key in ("swing_foot", "left_hand", "right_hand", "head"):
        if key not in fj:
            continue
        assert np.all(cv[key][:, stance] == 0.0)
        np.testing.assert_allclose(cv[key][:, other], fj[key][:, other], atol=0)
        assert np.abs(fj[key][:, stance]).max() > 1e-3  # the F-Jacobian couples them
    np.testing.assert_allclose(cv["com"], fj["com"])
    np.testing.assert_allclose(cv["base_orientation"], fj["base_orientation"])


def test_block_structure_zeros(paper24):
    """Corrected eq. 36: swing rows see stance+swing legs only; arm rows no swing leg or head."""
    robot = paper24
    b = row_blocks(robot, robot.q_home, "left")
    idx = robot.limb_index
    assert np.all(
        b["swing_foot"][:, np.r_[idx["left_arm"], idx["right_arm"], idx["head"], idx["torso"]]] == 0
    )
    assert np.all(b["left_hand"][:, np.r_[idx["right_leg"], idx["right_arm"], idx["head"]]] == 0)
    assert np.abs(b["left_hand"][:, idx["torso"]]).max() > 1e-3  # torso columns (erratum 17)
    assert np.all(b["base_orientation"][:, np.setdiff1d(np.arange(robot.nv), idx["left_leg"])] == 0)
    # stance columns of the base orientation are the negated joint axes (eq. 23): unit norm
    np.testing.assert_allclose(np.linalg.norm(b["base_orientation"][:, idx["left_leg"]], axis=0), 1.0)


def test_com_grouped_form_eq33_35(paper24):
    """J_COG column = ±(M_a/M) ω_j × (c_a − p_j) with the affected parts of eqs. 33 and 35."""
    robot = paper24
    model = robot.model
    data = model.createData()
    rng = np.random.default_rng(3)
    q = random_posture(robot, rng)
    stance = "left"
    J = row_blocks(robot, q, stance)["com"]
    ws = world_state(robot, q, stance)
    R, p = ws.T_world_base[:3, :3], ws.T_world_base[:3, 3]
    pin.forwardKinematics(model, data, q)
    # per-link masses/CoMs in the world, root link included
    masses = np.array([I.mass for I in model.inertias])
    coms = np.array([R @ (data.oMi[i].act(model.inertias[i].lever)) + p for i in range(model.njoints)])
    M = masses.sum()
    stance_joints = [model.getJointId(j) for j in robot.limbs["left_leg"]]
    for col in range(robot.nv):
        j = col + 1  # one DOF per joint, joint index = column + 1
        axis = (
            R
            @ data.oMi[j].rotation
            @ np.array(
                model.joints[j].shortname()[-1] == "X"
                and [1, 0, 0]
                or model.joints[j].shortname()[-1] == "Y"
                and [0, 1, 0]
                or [0, 0, 1],
                dtype=float,
            )
        )
        p_j = R @ data.oMi[j].translation + p
        subtree = set(model.subtrees[j])
        if j in stance_joints:
            affected = [i for i in range(model.njoints) if i not in subtree]  # base side of j
            sign = -1.0
        else:
            affected = sorted(subtree)
            sign = 1.0
        Ma = masses[affected].sum()
        ca = (masses[affected, None] * coms[affected]).sum(0) / Ma
        expected = sign * Ma / M * np.cross(axis, ca - p_j)
        np.testing.assert_allclose(J[:, col], expected, atol=1e-12)


def test_two_equal_masses_com_is_midpoint():
    """Erratum 13: eq. 28 without 1/n. Two equal masses at 0 and 1 have their CoM at 0.5."""
    masses = np.array([1.0, 1.0])
    r = np.array([0.0, 1.0])
    assert (masses * r).sum() / masses.sum() == 0.5
    assert (masses * r).sum() / masses.sum() / len(masses) != 0.5  # the chapter's printed form


def test_literal_eq20_without_lever_arm_fails(paper24):
    """Erratum 11: subtracting the stance foot's velocity without its lever arm is wrong."""
    robot = paper24
    kin = StanceKinematics(robot)
    q = random_posture(robot, np.random.default_rng(11))
    kin.update(q, "left")
    J_correct = kin.row_blocks()["swing_foot"][:3]
    data = kin.data
    R = kin.T_world_base[:3, :3]
    J_sw = pin.getFrameJacobian(robot.model, data, robot.frame_ids["right_foot"], pin.LOCAL_WORLD_ALIGNED)
    J_st = pin.getFrameJacobian(robot.model, data, robot.frame_ids["left_foot"], pin.LOCAL_WORLD_ALIGNED)
    J_literal = R @ (J_sw[:3] - J_st[:3])  # V_world = V_local − V_fixed,local (eq. 20 as printed)
    fd = finite_difference_blocks(robot, q, "left")["swing_foot"][:3]
    assert np.abs(J_correct - fd).max() < 1e-6
    assert np.abs(J_literal - fd).max() > 1e-2


def test_stance_foot_is_fixed_and_base_follows(any_robot):
    robot = any_robot
    rng = np.random.default_rng(5)
    T_ws = pin.SE3(pin.rpy.rpyToMatrix(0, 0, 0.3), np.array([0.2, -0.1, 0.0])).homogeneous
    for _ in range(3):
        ws = world_state(robot, random_posture(robot, rng), "right", T_ws)
        np.testing.assert_allclose(ws.T_world_stance, T_ws, atol=1e-12)


def test_bad_arguments(paper24):
    from qpgait.errors import UnknownNameError

    with pytest.raises(UnknownNameError, match="stance"):
        row_blocks(paper24, paper24.q_home, "middle")
    with pytest.raises(UnknownNameError, match="fjacobian"):
        row_blocks(paper24, paper24.q_home, "left", kind="floating")


@pytest.mark.parametrize("name", ["paper24", "talos"])
def test_frame_jacobian_of_any_frame_matches_finite_differences(name):
    """General frames, the stance leg's own included (its knee), with the stance foot fixed."""
    robot = robot_by_name(name)
    kin = StanceKinematics(robot)
    rng = np.random.default_rng(21)
    q = random_posture(robot, rng)
    T_ws = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, 0.4), np.array([0.1, 0.2, 0.0])).homogeneous
    knee = robot.limbs["left_leg"][3]
    frames = [
        robot.model.frames[i].name for i in range(1, robot.model.nframes, max(1, robot.model.nframes // 6))
    ]
    for frame in {*frames, knee}:
        fid = robot.model.getFrameId(frame)
        kin.update(q, "left", T_ws)
        J = kin.frame_jacobian(fid).copy()
        fd = np.zeros_like(J)
        for i in range(robot.nv):
            dq = np.zeros(robot.nv)
            dq[i] = EPS
            kin.update(q + dq, "left", T_ws)
            A = kin.frame_pose(fid)
            kin.update(q - dq, "left", T_ws)
            B = kin.frame_pose(fid)
            fd[:3, i] = (A[:3, 3] - B[:3, 3]) / (2 * EPS)
            fd[3:, i] = pin.log3(A[:3, :3] @ B[:3, :3].T) / (2 * EPS)
        np.testing.assert_allclose(J, fd, atol=1e-6, err_msg=frame)
    # the conventional Jacobian of a frame off the stance leg has no stance-leg columns
    kin.update(q, "left", T_ws)
    J_cv = kin.frame_jacobian(robot.frame_ids["left_hand"], "conventional")
    assert np.all(J_cv[:, robot.limb_index["left_leg"]] == 0.0)


@pytest.mark.parametrize("name", ["paper24", "talos", "g1"])
def test_pinocchio_arrays_read_in_place_equal_fresh_reads(name):
    """StanceKinematics reads pinocchio's arrays through views fetched once (they are live on this
    install); the path that fetches them at every update gives bit-identical results."""
    robot = robot_by_name(name)
    live, fetched = StanceKinematics(robot), StanceKinematics(robot)
    assert live._live
    fetched._live = False
    for kin in (live, fetched):  # the NumPy path (tests/test_kernels.py: the compiled one)
        kin._kernel = kin._stack_kernel = None
    rng = np.random.default_rng(3)
    T_ws = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, 0.4), np.array([0.3, -0.1, 0.0])).homogeneous
    for _ in range(20):
        q = random_posture(robot, rng)
        stance = str(rng.choice(["left", "right"]))
        for kin in (live, fetched):
            kin.update(q, stance, T_ws)
        for attr in ("W", "R_world_base", "p_world_base", "R_world_swing", "T_world_base"):
            np.testing.assert_array_equal(getattr(live, attr), getattr(fetched, attr))
        np.testing.assert_array_equal(live.stacked("fjacobian"), fetched.stacked("fjacobian"))
        # and both agree with pinocchio's accessors read now
        ws = live.world_state()
        np.testing.assert_allclose(ws.T_world_stance, T_ws, atol=1e-12)
        fid = robot.frame_ids[f"{live.swing}_foot"]
        np.testing.assert_allclose(live.W[0], (live.T_world_base @ live.data.oMf[fid].homogeneous)[:3, 3])


@pytest.mark.parametrize("name", ["paper24", "talos", "g1", *EXAMPLES[:1]])
def test_one_pass_kinematics_equal_two_passes(name):
    """On this pinocchio the CoM Jacobian pass alone fills the joint Jacobians too, and
    StanceKinematics then makes one pass over the tree per update; the two-pass path gives
    bit-identical results."""
    robot = robot_by_name(name)
    one, two = StanceKinematics(robot), StanceKinematics(robot)
    assert one._one_call
    two._one_call = False
    rng = np.random.default_rng(11)
    for _ in range(10):
        q = random_posture(robot, rng)
        stance = str(rng.choice(["left", "right"]))
        for kin in (one, two):
            kin.update(q, stance)
        np.testing.assert_array_equal(one.data.J, two.data.J)
        np.testing.assert_array_equal(one.W, two.W)
        for kind in ("fjacobian", "conventional"):
            np.testing.assert_array_equal(one.stacked(kind), two.stacked(kind))


def test_copies_compute_with_their_own_pinocchio_data():
    """A deep copy (or pickle) of StanceKinematics binds its own views: it computes what a fresh
    object computes, from the copied posture on, and leaves the original alone."""
    import copy
    import pickle

    from qpgait.ik import load_task_stack
    from qpgait.ik.problem import ProblemBuilder
    from qpgait.ik.targets import Targets

    robot = robot_by_name("talos")
    rng = np.random.default_rng(5)
    kin = StanceKinematics(robot)
    q0 = random_posture(robot, rng)
    kin.update(q0, "right")
    for clone in (copy.deepcopy(kin), pickle.loads(pickle.dumps(kin))):
        np.testing.assert_array_equal(clone.W, kin.W)  # the copied posture
        q1 = random_posture(robot, rng)
        clone.update(q1, "left")
        fresh = StanceKinematics(robot)
        fresh.update(q1, "left")
        np.testing.assert_array_equal(clone.W, fresh.W)
        np.testing.assert_array_equal(clone.stacked(), fresh.stacked())
        assert kin.q is q0 and kin.stance == "right"
    # the problem builder's error views too (errors away from zero, so a detached view shows)
    builder = ProblemBuilder(kin, load_task_stack("fjacobian"))
    twin = copy.deepcopy(builder)
    ws = kin.world_state()
    T_swing = ws.T_world_swing.copy()
    T_swing[:3, 3] += [0.01, -0.02, 0.03]
    targets = Targets(R_world_base=np.eye(3), T_world_swing=T_swing, p_world_com=ws.p_world_com + 0.01)
    expected = builder.fill_errors(targets).copy()
    assert np.abs(expected).max() > 1e-3
    np.testing.assert_array_equal(twin.fill_errors(targets), expected)
