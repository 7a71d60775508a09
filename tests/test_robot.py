"""Robot loading: built-in robots, spec files, bad input."""

from __future__ import annotations

import numpy as np
import pytest

import qpgait
from qpgait.errors import RobotSpecError, UnknownNameError
from qpgait.robot import LIMB_KEYS, load_robot
from qpgait.robot.resources import DATA_DIR


@pytest.mark.parametrize(
    ("name", "dof", "leg"),
    [("paper24", 24, 0.281), ("talos", 30, 0.812), ("g1", 29, 0.676)],
)
def test_builtin_robots(name, dof, leg):
    robot = load_robot(name)
    assert robot.nq == robot.nv == dof
    assert len(robot.joint_names) == dof
    assert robot.leg_length == pytest.approx(leg, abs=1e-3)
    assert np.all(robot.q_min < robot.q_max)
    assert np.all((robot.q_home >= robot.q_min) & (robot.q_home <= robot.q_max))
    for key in LIMB_KEYS:
        assert [robot.joint_names[i] for i in robot.limb_index[key]] == list(robot.limbs[key])
    # home has bent knees: away from the straight-leg singularity
    knee = robot.limb_index["left_leg"][3]
    assert robot.q_home[knee] > 0.3
    assert robot.mass > 1.0
    assert name in robot.summary()


def test_paper24_layout():
    robot = load_robot("paper24")
    sizes = {k: len(v) for k, v in robot.limbs.items()}
    assert sizes == {
        "left_leg": 6,
        "right_leg": 6,
        "left_arm": 4,
        "right_arm": 4,
        "torso": 2,
        "head": 2,
    }
    # 0.2 mm is 0.0712 % of the leg length, as in the chapter
    assert 0.0002 / robot.leg_length == pytest.approx(0.000712, rel=1e-3)
    assert 4.0 < robot.mass < 6.0


def test_unknown_name_lists_builtins():
    with pytest.raises(UnknownNameError, match="paper24, talos") as exc:
        load_robot("asimo")
    assert "g1" in str(exc.value)


def _write_spec(tmp_path, **changes):
    text = (
        (DATA_DIR / "paper24.yaml")
        .read_text()
        .replace("urdf: paper24.urdf", f"urdf: {DATA_DIR / 'paper24.urdf'}")
    )
    for old, new in changes.items():
        assert old in text
        text = text.replace(old, new)
    path = tmp_path / "robot.yaml"
    path.write_text(text)
    return path


def test_spec_file_loads(tmp_path):
    robot = load_robot(_write_spec(tmp_path))
    assert robot.nq == 24


def test_spec_unknown_joint(tmp_path):
    with pytest.raises(RobotSpecError, match="l_knee_typo") as exc:
        load_robot(_write_spec(tmp_path, **{"l_knee, l_ankle_pitch": "l_knee_typo, l_ankle_pitch"}))
    assert "limbs.left_leg" in str(exc.value)


def test_spec_unknown_frame(tmp_path):
    with pytest.raises(RobotSpecError, match="frames.left_hand") as exc:
        load_robot(_write_spec(tmp_path, **{"left_hand: l_hand": "left_hand: l_palm"}))
    assert "l_palm" in str(exc.value)


def test_spec_missing_urdf(tmp_path):
    with pytest.raises(RobotSpecError, match="not found") as exc:
        load_robot(_write_spec(tmp_path, **{str(DATA_DIR / "paper24.urdf"): "missing/robot.urdf"}))
    assert "missing/robot.urdf" in str(exc.value)


def test_spec_unknown_field_and_yaml_error(tmp_path):
    with pytest.raises(RobotSpecError, match="unknown field"):
        load_robot(_write_spec(tmp_path, **{"name: paper24": "name: paper24\ncolour: red"}))
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(RobotSpecError, match="line"):
        load_robot(bad)


def test_locked_joints_are_removed(tmp_path):
    path = _write_spec(
        tmp_path,
        **{
            "home:": "locked: [neck_yaw, neck_pitch]\nhome:",
            "head: [neck_yaw, neck_pitch]": "head: []",
        },
    )
    robot = load_robot(path)
    assert robot.nq == 22
    assert "neck_yaw" not in robot.joint_names


def test_with_limits():
    robot = load_robot("paper24")
    r2 = robot.with_limits({"l_knee": (0.1, 1.5)})
    i = robot.joint_names.index("l_knee")
    assert (r2.q_min[i], r2.q_max[i]) == (0.1, 1.5)
    assert robot.q_min[i] == 0.0
    with pytest.raises(RobotSpecError, match="unknown joint"):
        robot.with_limits({"nope": (0, 1)})
    with pytest.raises(RobotSpecError, match="lower < upper"):
        robot.with_limits({"l_knee": (1.0, 0.5)})


def test_top_level_api():
    assert qpgait.load_robot is load_robot


def test_a_spec_whose_urdf_is_not_one_is_one_line_without_native_output(tmp_path, capfd):
    """urdfdom prints its own lines on the process's stderr when it cannot parse a file; loading a
    robot keeps them out of the terminal and puts the parser's words into the one-line error."""
    spec = (DATA_DIR / "paper24.yaml").read_text()
    not_urdf = tmp_path / "notes.txt"
    not_urdf.write_text("just some text\n")
    path = tmp_path / "bad.yaml"
    path.write_text("\n".join(
        f"urdf: {not_urdf}" if line.startswith("urdf:") else line for line in spec.splitlines()
    ))  # fmt: skip
    with pytest.raises(RobotSpecError, match=r"cannot parse URDF .*notes\.txt.*XML_ERROR") as exc:
        load_robot(path)
    assert "\n" not in str(exc.value)
    captured = capfd.readouterr()
    assert "XML_ERROR" not in captured.err and "model.cpp" not in captured.err
