"""Robots as a user brings them: a rotated root link, limits that exclude the URDF's home, mimic
joints, the leg length from geometry; and failures that stay local."""

from __future__ import annotations

import logging
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

import qpgait
from qpgait.errors import RobotSpecError
from qpgait.scenario import execute, parse_scenario, prepare_run
from tests.conftest import robot_by_name

DATA = Path(qpgait.robot.__file__).parent / "data"
URDF = (DATA / "paper24.urdf").read_text()


def _spec(tmp_path: Path, name: str, urdf_text: str | None = None, **changes) -> Path:
    spec = yaml.safe_load((DATA / "paper24.yaml").read_text())
    urdf = tmp_path / f"{name}.urdf"
    urdf.write_text(urdf_text if urdf_text is not None else URDF)
    spec.update(name=name, urdf=str(urdf), **changes)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(spec))
    return path


def _walk(robot_path: Path, steps: int = 3, **top):
    doc = {"robot": str(robot_path), "gait": {"steps": steps}, **top}
    setup = prepare_run(parse_scenario(doc, "walk"))
    return setup, execute(setup)


def test_a_root_link_facing_backwards_walks(tmp_path):
    """The URDF's root frame turned by π about the vertical (its x points backwards): targets are
    relative to the home posture's own base pose, so the walk is the same as paper24's."""
    rotated = URDF.replace(
        '<link name="pelvis">',
        '<link name="base_rot"/>\n  <joint name="base_rot_fixed" type="fixed"><parent link="base_rot"/>'
        '<child link="pelvis"/><origin xyz="0 0 0" rpy="0 0 3.141592653589793"/></joint>\n'
        '  <link name="pelvis">',
        1,
    )
    assert rotated != URDF
    frames = {**yaml.safe_load((DATA / "paper24.yaml").read_text())["frames"], "base": "base_rot"}
    path = _spec(tmp_path, "p24_rot", rotated, frames=frames)
    robot = qpgait.load_robot(path)
    setup, result = _walk(path)
    assert result.failed_knots == [] and result.ok
    R = setup.plan.knots[0].R_world_base  # the plan's heading is the feet's
    base = np.array([k.q for k in result.knots])
    ref_setup, ref = _walk(DATA / "paper24.yaml")
    np.testing.assert_allclose(base, np.array([k.q for k in ref.knots]), atol=1e-6)  # same joints
    assert np.allclose(R, np.eye(3)) and robot.nq == 24


def test_spec_and_scenario_limits_apply_before_the_home_check(tmp_path):
    # the URDF's knee limit excludes home (0.7 rad): the spec's limits make it loadable
    urdf = re.sub(
        r'(<joint name="l_knee".*?<limit[^>]*?upper=")[^"]+', r"\g<1>0.5", URDF, count=1, flags=re.S
    )
    assert urdf != URDF
    bad = _spec(tmp_path, "p24_tight", urdf)
    with pytest.raises(RobotSpecError, match=r"l_knee = \+0\.7000 rad not in \[[-+0-9.]+, \+0\.5000\]"):
        qpgait.load_robot(bad)
    fixed = _spec(tmp_path, "p24_fixed", urdf, limits={"l_knee": [0.0, 2.0]})
    robot = qpgait.load_robot(fixed)
    i = robot.joint_names.index("l_knee")
    assert (robot.q_min[i], robot.q_max[i]) == (0.0, 2.0)
    # the scenario's robot.limits also apply before the check, and are named when they exclude home
    setup = prepare_run(
        parse_scenario({"robot": {"name": str(bad), "limits": {"l_knee": [0.0, 2.0]}}}, "s.yaml")
    )
    assert setup.robot.q_max[i] == 2.0
    with pytest.raises(
        qpgait.errors.InputError, match=r"s\.yaml: robot\.limits\.l_knee: .*l_knee = \+0\.7000"
    ):
        prepare_run(
            parse_scenario({"robot": {"name": "paper24", "limits": {"l_knee": [0.0, 0.5]}}}, "s.yaml")
        )
    with pytest.raises(RobotSpecError, match="limits.l_kne: unknown joint 'l_kne'; did you mean 'l_knee'"):
        qpgait.load_robot(_spec(tmp_path, "p24_typo", limits={"l_kne": [0.0, 1.0]}))


def test_mimic_joints_are_locked_with_a_warning(tmp_path, caplog):
    """A finger that mimics another: locked at home and named, never an extra free DOF."""
    finger = (
        '<link name="l_finger1"><inertial><mass value="0.01"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" '
        'ixy="0" ixz="0" iyz="0"/></inertial></link>\n'
        '<link name="l_finger2"><inertial><mass value="0.01"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" '
        'ixy="0" ixz="0" iyz="0"/></inertial></link>\n'
        '<joint name="l_finger1_joint" type="revolute"><parent link="l_hand"/><child link="l_finger1"/>'
        '<axis xyz="0 1 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>\n'
        '<joint name="l_finger2_joint" type="revolute"><parent link="l_finger1"/><child link="l_finger2"/>'
        '<axis xyz="0 1 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>'
        '<mimic joint="l_finger1_joint" multiplier="1"/></joint>\n'
    )
    urdf = URDF.replace("</robot>", finger + "</robot>")
    path = _spec(tmp_path, "p24_fingers", urdf, locked=["l_finger1_joint"])
    with caplog.at_level(logging.WARNING):
        robot = qpgait.load_robot(path)
    assert "l_finger2_joint" in robot.locked_joints and robot.nq == 24
    assert "mimic joints locked at home: l_finger2_joint (follows l_finger1_joint)" in caplog.text
    spec = yaml.safe_load(path.read_text())
    spec["limbs"]["left_arm"].append("l_finger2_joint")
    spec["locked"] = []
    path.write_text(yaml.safe_dump(spec))
    with pytest.raises(RobotSpecError, match="mimic joints in a limb: l_finger2_joint"):
        qpgait.load_robot(path)


def test_leg_length_from_the_hip_centre_to_the_sole():
    assert robot_by_name("paper24").leg_length == pytest.approx(0.281, abs=1e-6)
    assert robot_by_name("talos").leg_length == pytest.approx(0.812, abs=2e-3)
    # the G1's hip axes meet above its hip-pitch joint and its sole is 35 mm below its ankle
    assert robot_by_name("g1").leg_length == pytest.approx(0.676, abs=2e-3)


def test_leg_length_does_not_depend_on_joint_axis_conventions(tmp_path):
    """Every leg joint an RZ in its own frame (the axes turned by the joint origins' rpy)."""
    from qpgait.robot.model import hip_centre

    robot = robot_by_name("paper24")
    import pinocchio as pin

    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, pin.neutral(robot.model))
    c = hip_centre(robot.model, data, robot.limbs["left_leg"])
    pitch = data.oMi[robot.model.getJointId("l_hip_pitch")].translation
    assert np.linalg.norm(c - pitch) < 0.02  # the point the three hip axes pass through


def test_an_infeasible_swing_target_fails_only_its_knots_and_says_which_limit_binds(tmp_path):
    """The right knee may bend to 1.0 rad only; the first right swing asks for 1.09 rad: the knots
    near its apex fail, no double-support knot does, the hands stay near their targets, and each
    failed knot's record names the task that is off and the joint on its limit."""
    doc = {
        "robot": {"name": "paper24", "limits": {"r_knee": [0.0, 1.0]}},
        "gait": {"swing_timing": "smooth"},  # (the clearance swing stays near its apex longer)
        "balance": {"second_stage": False},
    }
    setup = prepare_run(parse_scenario(doc, "knee.yaml"))
    result = execute(setup)
    failed = [k for k in result.knots if not k.converged]
    assert 0 < len(failed) < 0.1 * len(result.knots)
    assert all(not k.stationary for k in failed)  # no double-support or standing knot fails
    for k in failed:
        assert "off: swing_foot" in k.failure and "r_knee (upper, +1.000 rad)" in k.failure
    assert max(max(k.errors["left_hand"], k.errors["right_hand"]) for k in result.knots) < 0.03
    s = result.summary()
    assert [f["index"] for f in s["failures"]] == [k.index for k in failed]
