"""The compiled knot-check kernels give what the NumPy path gives (qpgait.kinematics.kernels)."""

from __future__ import annotations

import copy
import os
import pickle

import numpy as np
import pinocchio as pin
import pytest

from qpgait.ik import load_task_stack, parse_task_stack
from qpgait.ik.problem import ProblemBuilder
from qpgait.ik.targets import Targets
from qpgait.kinematics import StanceKinematics, kernels
from tests.conftest import robot_by_name
from tests.test_kinematics import random_posture

needs_kernels = pytest.mark.skipif(not kernels.available(), reason="compiled kernels not built here")


def test_kernels_are_built_where_expected():
    """CI (QPGAIT_EXPECT_KERNELS=1, set by .ci/run) has a compiler, so the kernels must be built
    there: the build treats a failed compile as optional, and CI would otherwise lose them silently.
    Elsewhere the status must say why they are not in use."""
    if os.environ.get("QPGAIT_EXPECT_KERNELS", "") not in ("", "0"):
        assert kernels.available(), f"qpgait/kinematics/_kernels.c is not in use: {kernels.status()}"
    elif not kernels.available():
        assert kernels.status().startswith("numpy (") and kernels.status() != "numpy ()"


def test_environment_variable_switches_to_numpy(monkeypatch):
    monkeypatch.setenv(kernels.DISABLE_VARIABLE, "1")
    assert not kernels.enabled()
    assert StanceKinematics(robot_by_name("paper24"))._kernel is None
    assert "numpy" in kernels.status()
    monkeypatch.setenv(kernels.DISABLE_VARIABLE, "0")
    assert kernels.enabled() == kernels.available()


def _pair(robot, monkeypatch):
    """(kinematics with the kernel, kinematics on the NumPy path)."""
    compiled = StanceKinematics(robot)
    monkeypatch.setenv(kernels.DISABLE_VARIABLE, "1")
    plain = StanceKinematics(robot)
    monkeypatch.delenv(kernels.DISABLE_VARIABLE)
    assert compiled._kernel is not None and plain._kernel is None
    return compiled, plain


@needs_kernels
def test_log3_equals_pinocchio_from_zero_to_pi():
    from qpgait.kinematics._kernels import log3

    rng = np.random.default_rng(0)
    angles = [0.0, 1e-12, 1e-9, 1e-6, 1e-3, 0.5, 2.0, 2.9, 3.0, 3.1, np.pi - 1e-4, np.pi - 1e-7]
    for angle in angles + list(rng.uniform(0.0, np.pi, 200)):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        R = pin.exp3(angle * axis)
        strided = np.zeros((6, 6))
        strided[::2, ::2] = R
        for layout in (R, np.asfortranarray(R), strided[::2, ::2]):  # C order, Fortran (pinocchio's), strided
            w = np.array(log3(layout))
            expected = pin.log3(R)
            tol = 1e-12 if angle < 3.0 else 1e-9  # near π the rotation vector is ill-conditioned
            np.testing.assert_allclose(w, expected, atol=tol, err_msg=f"angle {angle}")
    # exactly π: the axis up to its sign
    R = pin.exp3(np.pi * np.array([0.0, 0.6, 0.8]))
    w = np.array(log3(R))
    assert np.isclose(np.linalg.norm(w), np.pi) and abs(abs(w @ [0.0, 0.6, 0.8]) - np.pi) < 1e-9


@needs_kernels
@pytest.mark.parametrize("name", ["paper24", "talos", "g1"])
def test_pose_kernel_equals_numpy_path(name, monkeypatch):
    robot = robot_by_name(name)
    compiled, plain = _pair(robot, monkeypatch)
    rng = np.random.default_rng(7)
    for i in range(20):
        q = random_posture(robot, rng)
        stance = ("left", "right")[i % 2]
        T = pin.SE3(pin.rpy.rpyToMatrix(*rng.uniform(-0.3, 0.3, 3)), rng.uniform(-1, 1, 3)).homogeneous
        T = (T, np.asfortranarray(T), None, np.eye(4, dtype=int))[i % 4]  # any layout and dtype
        for kin in (compiled, plain):
            kin.update(q, stance, T)
        for attr in ("W", "X", "R_world_base", "p_world_base", "R_world_swing", "T_world_base", "p_base_com"):
            a, b = getattr(compiled, attr), getattr(plain, attr)
            np.testing.assert_allclose(a, b, atol=1e-13, err_msg=attr)
        for kind in ("fjacobian", "conventional"):
            np.testing.assert_allclose(compiled.stacked(kind), plain.stacked(kind), atol=1e-13)


def _targets_around(kin, rng, *, swing=True, base=True, com=True, points=("left_hand",)):
    ws = kin.world_state()
    T_sw = ws.T_world_swing.copy()
    T_sw[:3, :3] = pin.exp3(rng.normal(scale=0.2, size=3)) @ T_sw[:3, :3]
    T_sw[:3, 3] += rng.normal(scale=0.02, size=3)
    return Targets(
        R_world_base=pin.exp3(rng.normal(scale=0.1, size=3)) @ ws.R_world_base if base else None,
        T_world_swing=T_sw if swing else None,
        p_world_com=ws.p_world_com + rng.normal(scale=0.01, size=3) if com else None,
        points={k: ws.points[k] + rng.normal(scale=0.01, size=3) for k in points if k in ws.points},
    )


@needs_kernels
@pytest.mark.parametrize("stack_name", ["fjacobian", "humanoid", "masked"])
def test_error_kernel_equals_numpy_path(stack_name, monkeypatch):
    """Errors and block norms, with every combination of given targets and masked task rows."""
    robot = robot_by_name("talos")
    if stack_name == "masked":
        stack = parse_task_stack({
            "jacobian": "fjacobian",
            "tasks": {
                "base_orientation": {"weight": 1000.0},
                "com": {"weight": 1000.0, "mask": [0, 1]},
                "swing_foot": {"weight": 100.0, "mask": [0, 1, 2, 5]},
                "left_hand": {"weight": 1.0, "mask": [2]},
            },
        })  # fmt: skip
    else:
        stack = load_task_stack(stack_name)
    compiled, plain = _pair(robot, monkeypatch)
    b_compiled = ProblemBuilder(compiled, stack)
    monkeypatch.setenv(kernels.DISABLE_VARIABLE, "1")
    b_plain = ProblemBuilder(plain, stack)
    monkeypatch.delenv(kernels.DISABLE_VARIABLE)
    rng = np.random.default_rng(3)
    combos = [dict(), dict(swing=False), dict(base=False), dict(com=False), dict(points=()),
              dict(points=("left_hand", "right_hand", "head")), dict(swing=False, base=False)]  # fmt: skip
    for i, combo in enumerate(combos * 3):
        q = random_posture(robot, rng)
        stance = ("left", "right")[i % 2]
        for kin in (compiled, plain):
            kin.update(q, stance)
        targets = _targets_around(compiled, rng, **combo)
        E_c = b_compiled.fill_errors(targets).copy()
        E_p = b_plain.fill_errors(targets).copy()
        np.testing.assert_allclose(E_c, E_p, atol=1e-12, err_msg=str(combo))
        np.testing.assert_allclose(b_compiled.block_norms(), b_plain.block_norms(), atol=1e-12)
        assert b_compiled._kernel is not None and b_plain._kernel is None
    # the norms returned are the caller's: the next fill does not rewrite them
    kept = b_compiled.block_norms()
    before = kept.copy()
    b_compiled.fill_errors(_targets_around(compiled, rng))
    np.testing.assert_array_equal(kept, before)


@needs_kernels
def test_copies_bind_their_own_kernels():
    """A deep copy or pickle of the kinematics and its builder computes into its own arrays; so
    does a copy of a knot's targets (unchecked knot-loop targets included)."""
    robot = robot_by_name("talos")
    kin = StanceKinematics(robot)
    builder = ProblemBuilder(kin, load_task_stack("fjacobian"))
    rng = np.random.default_rng(2)
    kin.update(random_posture(robot, rng), "left")
    targets = _targets_around(kin, rng)
    E = builder.fill_errors(targets).copy()
    W = kin.W.copy()
    for twin in (copy.deepcopy(builder), pickle.loads(pickle.dumps(builder))):
        assert twin.kin is not kin
        assert twin.kin._kernel is not None and twin.kin._stack_kernel is not None
        twin._E[:] = np.nan  # a copy that does not write its own _E fails below
        twin.kin.update(random_posture(robot, rng), "right")  # moves the copy only
        np.testing.assert_array_equal(kin.W, W)
        twin.fill_errors(targets)  # at another posture: an aliased kernel would change builder._E
        assert twin._kernel is not None
        np.testing.assert_array_equal(builder._E, E)
        twin.kin.update(kin.q, "left")
        np.testing.assert_allclose(twin.fill_errors(targets), E, atol=1e-15)


@needs_kernels
def test_kernel_refuses_arrays_of_the_wrong_shape():
    from qpgait.kinematics._kernels import ErrorKernel, PoseKernel, StackKernel

    z = np.zeros
    with pytest.raises(ValueError, match="float64"):
        ErrorKernel(z((3, 3)), z((3, 3)), z((3, 3)), z((3, 3)), z(15), z(9), z(15), z(4))  # norms: 5
    with pytest.raises(ValueError, match="float64"):
        ErrorKernel(z((3, 3), dtype=np.float32), z((3, 3)), z((3, 3)), z((3, 3)), z(15), z(9), z(15), z(5))
    side = (z(3), [z(3)], z((3, 3)), z(3), z((3, 3)))
    with pytest.raises(ValueError, match="same number of points"):
        PoseKernel(side, (z(3), [], z((3, 3)), z(3), z((3, 3))), z((4, 3)), z((3, 4)), z((4, 3)), z((2, 3)),
                   z((3, 3)))  # fmt: skip
    kernel = PoseKernel(side, side, z((4, 3)), z((3, 4)), z((4, 3)), z((2, 3)), z((3, 3)))
    with pytest.raises(ValueError, match="side"):
        kernel.run(2, np.eye(4))
    with pytest.raises(ValueError, match="shape"):
        kernel.run(0, np.eye(3))
    coef = (z((12, 5)),) * 4  # npos 2: 3 · (2 + 2) rows, 5 joints
    with pytest.raises(ValueError, match="4 arrays"):
        StackKernel(z((3, 4)), z((4, 3)), z((6, 5)), z((3, 5)), z((12, 5)), coef[:3], 1.0)
    with pytest.raises(ValueError, match="shape"):
        StackKernel(z((3, 4)), z((4, 3)), z((6, 5)), z((3, 5)), z((12, 4)), coef, 1.0)
    many = (z((3 * 36, 5)),) * 4  # 34 rows of points: more than the kernel holds
    with pytest.raises(ValueError, match="npos <= 33"):
        StackKernel(z((35, 4)), z((4, 3)), z((6, 5)), z((3, 5)), many[0], many, 1.0)
    with pytest.raises(TypeError, match="keyword"):
        StackKernel(z((3, 4)), z((4, 3)), z((6, 5)), z((3, 5)), z((12, 5)), coef, com_scale=1.0)
    stack = StackKernel(z((3, 4)), z((4, 3)), z((6, 5)), z((3, 5)), z((12, 5)), coef, 1.0)
    with pytest.raises(ValueError, match="0..3"):
        stack.run(4)


@needs_kernels
def test_walk_with_kernels_equals_walk_without(monkeypatch):
    """The same knots, update counts and postures (to round-off) either way."""
    from qpgait.report.bench import Method, run_method
    from qpgait.report.cli import load_setup

    setup = load_setup("scenarios/talos_walk.yaml", max_steps=2)
    runs = []
    for off in ("0", "1"):
        monkeypatch.setenv(kernels.DISABLE_VARIABLE, off)
        assert (StanceKinematics(setup.robot)._kernel is None) == (off == "1")  # the path each walk takes
        runs.append(run_method(setup, Method("qp", "fjacobian"), tolerance_m=2e-4).result)
    a, b = runs
    assert [k.updates for k in a.knots] == [k.updates for k in b.knots]
    np.testing.assert_allclose(np.array([k.q for k in a.knots]), np.array([k.q for k in b.knots]), atol=1e-9)


@pytest.mark.parametrize("solver", ["qp", "qp:daqp", "qp:quadprog", "qp:proxsuite", "rdls"])
def test_solvers_copy_and_pickle_after_a_walk(solver):
    """A solver that has walked (its kernels bound, its backend's module and LAPACK routines held)
    deep-copies and pickles; the copy walks on as the original does (proxsuite's copy starts cold:
    the same knots to within the tolerance)."""
    from qpgait.report.bench import make_ik
    from qpgait.report.cli import load_setup
    from qpgait.walk import walk

    setup = load_setup("scenarios/paper24.yaml", max_steps=2)  # (the pinv family is not for Talos)
    ik = make_ik(solver, setup.robot, setup.stack, {})
    walk(setup.plan, ik, setup.robot, stack=setup.stack, settings=setup.settings)
    copies = [copy.deepcopy(ik), pickle.loads(pickle.dumps(ik))]
    again = walk(setup.plan, ik, setup.robot, stack=setup.stack, settings=setup.settings)
    q = np.array([k.q for k in again.knots])
    for twin in copies:
        res = walk(setup.plan, twin, setup.robot, stack=setup.stack, settings=setup.settings)
        assert not res.failed_knots
        tol = 2e-3 if solver == "qp:proxsuite" else 1e-12
        np.testing.assert_allclose(np.array([k.q for k in res.knots]), q, atol=tol)


@needs_kernels
def test_kernels_propagate_non_finite_values(monkeypatch):
    """The walk loop stops on a NaN error norm: the kernels must not turn NaN or inf into numbers."""
    from qpgait.kinematics._kernels import log3

    for bad in (np.nan, np.inf, -np.inf):
        for i in range(9):
            R = np.eye(3)
            R.flat[i] = bad
            assert np.isnan(log3(R)).any(), (bad, i)
    robot = robot_by_name("talos")
    compiled, plain = _pair(robot, monkeypatch)
    stack = load_task_stack("fjacobian")
    b_c = ProblemBuilder(compiled, stack)
    monkeypatch.setenv(kernels.DISABLE_VARIABLE, "1")
    b_p = ProblemBuilder(plain, stack)
    monkeypatch.delenv(kernels.DISABLE_VARIABLE)
    rng = np.random.default_rng(4)
    q = random_posture(robot, rng)
    compiled.update(q, "left")
    targets = _targets_around(compiled, rng)
    q[3] = np.nan
    for kin, b in ((compiled, b_c), (plain, b_p)):
        kin.update(q, "left")
        b.fill_errors(targets)
        assert np.isnan(b.block_norms()).any()


def test_targets_copy_without_checking_again():
    """The knot loop's targets skip the checks (Targets._owned); a copy of them must not refuse a
    rotation a hair off orthonormal that the loop produced (round-off of its products)."""
    R = pin.exp3(np.array([0.1, -0.2, 0.3]))
    R_off = R * (1 + 2e-6)  # beyond ROTATION_TOLERANCE: Targets() would refuse it
    T = np.eye(4)
    t = Targets._owned(R_off.copy(), T.copy(), np.zeros(3), {"head": np.ones(3)})
    for twin in (copy.deepcopy(t), pickle.loads(pickle.dumps(t))):
        assert type(twin) is Targets
        np.testing.assert_array_equal(twin.R_world_base, R_off)
        assert not twin.R_world_base.flags.writeable and dict(twin.points).keys() == {"head"}


def test_status_says_not_built_when_the_extension_is_missing():
    """Without the compiled module (no compiler at install), the status names that, not an import
    error of the half-initialised package."""
    import subprocess
    import sys

    code = (
        "import sys, importlib.abc\n"
        "class Block(importlib.abc.MetaPathFinder):\n"
        "    def find_spec(self, name, path, target=None):\n"
        "        if name == 'qpgait.kinematics._kernels':\n"
        "            raise ModuleNotFoundError(name=name)\n"
        "sys.meta_path.insert(0, Block())\n"
        "from qpgait.kinematics import kernels, StanceKinematics\n"
        "print(kernels.status()); print(kernels.available())\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    status, available = out.splitlines()
    assert status.startswith("numpy (not built: no C compiler at install") and available == "False"
