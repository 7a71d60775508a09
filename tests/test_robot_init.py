"""``qpgait robot init`` / ``robot check``: specs drafted from URDFs alone load, stand and walk.

For the built-in robots' URDFs (paper24, Talos, G1) and the examples drafted from
example-robot-data (iCub, whose root's x axis points backwards; Alexander, legs only, soles from
its visual meshes): the draft loads, its limbs are the built-in spec's, its home is strictly
inside the limits with the CoM over the soles, and a 6-step walk scaled to its leg runs with 0
failed knots, 0 limit violations and at most 1.1 updates per moving knot (the chapter's counting).
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import qpgait
from qpgait.cli import main
from qpgait.robot import example_robot_data_dir
from qpgait.robot.check import check_robot, check_spec
from qpgait.robot.draft import draft_spec, spec_yaml, urdf_reference
from qpgait.robot.spec import LIMB_KEYS
from qpgait.scenario import execute, load_scenario, prepare_run
from qpgait.scenario.schema import parse_scenario

ROOT = Path(__file__).resolve().parents[1]
ERD = example_robot_data_dir()
needs_erd = pytest.mark.skipif(ERD is None, reason="example-robot-data is not installed")

#: robot → URDF (``erd:`` inside example-robot-data's robots/ folder)
URDFS = {
    "paper24": str(ROOT / "qpgait/robot/data/paper24.urdf"),
    "talos": "erd:talos_data/robots/talos_reduced.urdf",
    "g1": "erd:g1_description/urdf/g1_29dof_rev_1_0.urdf",
    "icub": "erd:icub_description/robots/icub_reduced.urdf",
    "alexander": "erd:alexander_description/urdf/alexander_v1.lowerBodyOnly.urdf",
}
BUILTIN = ("paper24", "talos", "g1")
EXAMPLES = ("icub", "alexander")


def _urdf(name: str) -> Path:
    ref = URDFS[name]
    if ref.startswith("erd:"):
        if ERD is None:
            pytest.skip("example-robot-data is not installed")
        return ERD / ref[4:]
    return Path(ref)


@functools.cache
def _drafted(name: str, folder: str) -> Path:
    """Draft ``name``'s URDF into ``folder`` once per session; returns the spec path."""
    urdf = _urdf(name)
    out = Path(folder) / f"{name}.yaml"
    draft = draft_spec(urdf, name=name, urdf_ref=urdf_reference(urdf, out.parent))
    out.write_text(spec_yaml(draft), encoding="utf-8")
    return out


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> str:
    return str(tmp_path_factory.mktemp("drafts"))


def scaled_walk(spec: Path | str, leg: float) -> dict:
    """The 6-step walk scaled to a leg of ``leg`` [m]: step 0.18 × leg, lift 0.05 × leg; durations
    by sqrt(leg / 0.281 m) and knots by leg / 0.281 m from the defaults (paper24's scale), hold
    knots filling half the double support."""
    k = leg / 0.281
    single, double = round(0.42 * math.sqrt(k), 3), round(0.12 * math.sqrt(k), 3)
    knots = round(27 * k)
    return {
        "robot": str(spec),
        # the shipped stack for full-size humanoids (light hand and head tasks): with the default
        # stack's weight-1 hands and head, Talos takes 1.12 updates per moving knot
        "tasks": "humanoid",
        "gait": {
            "steps": 6,
            "step_length": round(0.18 * leg, 4),
            "lift": round(0.05 * leg, 4),
            "single_support": single,
            "double_support": double,
            "knots_per_step": knots,
            # as many as fit in half the double support (3 at the default 27 knots)
            "hold_knots": math.floor(0.5 * double * knots / (single + double) + 1e-9),
        },
    }


def _assert_walks(setup) -> dict:
    s = execute(setup).summary()
    assert s["failed_knots"] == [], s["failures"][:3]
    assert s["joint_limit_violations"] == 0
    assert s["iterations_per_moving_knot"] <= 1.1
    return s


# ------------------------------------------------------------------------------ drafts of URDFs


@pytest.mark.parametrize("name", BUILTIN + EXAMPLES)
def test_draft_loads_with_home_inside_limits_and_com_over_the_soles(name, folder):
    robot = qpgait.load_robot(_drafted(name, folder))
    assert np.all(robot.q_home > robot.q_min) and np.all(robot.q_home < robot.q_max)
    report = check_robot(robot)
    facts = dict(report.facts)
    margin_mm = float(facts["home CoM"].split(" mm inside")[0].rsplit(" ", 1)[-1])
    assert margin_mm > 10.0
    # soles level and flat, the CoM over their midpoint (in the left sole's frame)
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.q_home)
    T_l = data.oMf[robot.frame_ids["left_foot"]]
    T_lr = T_l.inverse() * data.oMf[robot.frame_ids["right_foot"]]
    assert np.linalg.norm(pin.log3(T_lr.rotation)) < 1e-4
    assert abs(T_lr.translation[2]) < 1e-4
    c = pin.centerOfMass(robot.model, data, robot.q_home)
    root = robot.model.inertias[0]
    m = float(data.mass[0])
    com = T_l.inverse().act((m * c + root.mass * root.lever) / (m + root.mass))
    assert np.linalg.norm(com[:2] - 0.5 * T_lr.translation[:2]) < 2e-3
    # knees bent: the leg shorter than straight
    assert not [w for w in report.warnings if "straight" in w or "limits exclude" in w]


@pytest.mark.parametrize("name", BUILTIN)
def test_draft_finds_the_builtin_limbs(name, folder):
    drafted = qpgait.load_robot(_drafted(name, folder))
    builtin = qpgait.load_robot(name)
    for key in LIMB_KEYS:
        assert drafted.limbs[key] == builtin.limbs[key], key
    assert drafted.nq == builtin.nq
    assert set(drafted.locked_joints) == set(builtin.locked_joints)


@pytest.mark.parametrize("name", BUILTIN + EXAMPLES)
def test_drafted_robot_walks_six_steps_scaled_to_its_leg(name, folder):
    spec = _drafted(name, folder)
    robot = qpgait.load_robot(spec)
    setup = prepare_run(parse_scenario(scaled_walk(spec, robot.leg_length), source=name), chapter=True)
    _assert_walks(setup)


@needs_erd
@pytest.mark.parametrize("name", EXAMPLES)
def test_example_spec_is_the_unedited_draft_and_its_scenario_walks(name, folder):
    kept = ROOT / "examples" / "robots" / f"{name}.yaml"
    fresh = qpgait.load_robot(_drafted(name, folder))
    robot = qpgait.load_robot(kept)
    assert robot.limbs == fresh.limbs
    np.testing.assert_allclose(robot.q_home, fresh.q_home, atol=2e-4)
    scenario = load_scenario(ROOT / "examples" / "scenarios" / f"{name}_walk.yaml")
    assert scenario.gait.steps == 6
    assert scenario.gait.step_length == pytest.approx(0.18 * robot.leg_length, abs=2e-3)
    assert scenario.gait.lift == pytest.approx(0.05 * robot.leg_length, abs=1e-3)
    _assert_walks(prepare_run(scenario, chapter=True))


@needs_erd
def test_icub_forward_is_its_roots_minus_x(folder):
    """iCub's root x points backwards: forward comes from the knees, left from up × forward."""
    urdf = _urdf("icub")
    draft = draft_spec(urdf)
    assert any(d.startswith("forward = root -x") for d in draft.decisions)
    assert draft.doc["limbs"]["left_leg"][0] == "l_hip_pitch"


@needs_erd
def test_mimic_joints_are_locked():
    """Romeo's fingers mimic one another: all of them locked, none left free."""
    urdf = ERD / "romeo_description/urdf/romeo.urdf"
    draft = draft_spec(urdf)
    spec = draft.spec()
    mimic = {"LFinger12", "LFinger13", "RThumb2", "RThumb3"}
    assert mimic <= set(spec.locked)
    limbs = {j for key in LIMB_KEYS for j in getattr(spec.limbs, key)}
    assert not limbs & mimic
    assert spec.limbs.left_arm[-1] == "LWristPitch"
    assert any("mimic" in d for d in draft.decisions)


# --------------------------------------------------------------------------------------- check


def _paper24_spec(tmp_path: Path, **changes) -> Path:
    from qpgait.robot.spec import load_spec

    spec, _ = load_spec(ROOT / "qpgait/robot/data/paper24.yaml")
    doc = spec.model_dump(exclude_defaults=True)
    doc["urdf"] = str(ROOT / "qpgait/robot/data/paper24.urdf")
    for key, value in changes.items():
        doc[key] = {**doc.get(key, {}), **value} if isinstance(value, dict) else value
    import yaml

    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return path


def test_check_warns_of_a_hand_frame_on_the_elbow_axis(tmp_path):
    # l_elbow_pitch turns about its y axis: a point 40 mm along that axis is one it cannot move
    path = _paper24_spec(
        tmp_path,
        extra_frames={"l_hand_on_elbow": {"parent": "l_forearm", "xyz": [0.0, 0.04, 0.0]}},
        frames={"left_hand": "l_hand_on_elbow"},
    )
    report = check_spec(path)
    hits = [w for w in report.warnings if "l_hand_on_elbow" in w and "axis of l_elbow_pitch" in w]
    assert len(hits) == 1, report.warnings
    assert not [w for w in check_robot(qpgait.load_robot("paper24")).warnings if "axis" in w]


def test_check_warns_of_limits_excluding_home(tmp_path):
    path = _paper24_spec(tmp_path, home={"l_knee": 3.5})
    report = check_spec(path)
    hits = [w for w in report.warnings if w.startswith("limits exclude home: l_knee")]
    assert len(hits) == 1, report.warnings
    assert "+3.5000" in hits[0]


def test_check_warns_of_a_straight_leg(tmp_path):
    home = {j: 0.0 for j in ("l_hip_pitch", "l_knee", "l_ankle_pitch")}
    report = check_spec(_paper24_spec(tmp_path, home=home))
    assert [w for w in report.warnings if w.startswith("left leg nearly straight")]


# ----------------------------------------------------------------------------------------- CLI


def test_cli_init_writes_a_spec_that_loads(tmp_path, capsys):
    out = tmp_path / "p.yaml"
    assert main(["robot", "init", URDFS["paper24"], "--out", str(out), "--name", "mine"]) == 0
    text = capsys.readouterr().out
    assert "forward = root +x" in text and f"wrote {out}" in text
    robot = qpgait.load_robot(out)
    assert robot.name == "mine" and robot.nq == 24
    assert main(["robot", "init", URDFS["paper24"], "--out", str(out)]) == 2  # exists: no --force
    assert main(["robot", "check", str(out)]) == 0
    assert "home CoM" in capsys.readouterr().out


def test_cli_robot_summary_still_works(capsys):
    assert main(["robot", "paper24"]) == 0
    assert capsys.readouterr().out.startswith("robot paper24: 24 DOF")
    assert main(["robot"]) == 0


@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (["robot", "init", "missing.urdf"], "missing.urdf: URDF file not found"),
        (["robot", "init", "README.md"], "README.md: not a URDF"),
        (["robot", "init", "pyproject.toml"], "pyproject.toml: not a URDF"),
        (["robot", "check", "missing.yaml"], "missing.yaml: robot spec file not found"),
        (["robot", "init"], "qpgait robot init: the following arguments are required: urdf"),
    ],
)
def test_cli_bad_input_is_one_line_and_exit_2(argv, expected, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and expected in err and "Traceback" not in err


def test_cli_init_of_an_xml_that_is_not_a_urdf(tmp_path, capsys):
    bad = tmp_path / "x.urdf"
    bad.write_text("<sdf version='1.6'><model name='m'/></sdf>", encoding="utf-8")
    assert main(["robot", "init", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "not a URDF: the root element is <sdf>" in err and err.count("\n") == 1


@needs_erd
def test_cli_init_refuses_a_point_footed_biped(tmp_path, capsys):
    """A point-footed biped (Bolt: 3-joint legs, no ankle) cannot walk with flat feet: `robot init`
    refuses it before any walking, one line naming the leg and what it lacks, exit 2, no file."""
    urdf = ERD / "bolt_description/robots/bolt.urdf"
    if not urdf.is_file():
        pytest.skip("no Bolt in this example-robot-data")
    out = tmp_path / "bolt.yaml"
    assert main(["robot", "init", str(urdf), "--out", str(out), "--name", "bolt"]) == 2
    err = capsys.readouterr().err
    assert not out.is_file()
    assert err.count("\n") == 1 and "3 joints) has no ankle roll" in err


@needs_erd
def test_cli_init_takes_the_example_robot_data_prefix(tmp_path, capsys):
    """`robot init example-robot-data:<path>` reads the URDF where a spec's urdf field would."""
    out = tmp_path / "t.yaml"
    ref = "example-robot-data:talos_data/robots/talos_reduced.urdf"
    assert main(["robot", "init", ref, "--out", str(out), "--name", "t"]) == 0
    assert qpgait.load_robot(out).nq >= 30
    assert main(["robot", "init", "example-robot-data:no/such.urdf", "--out", str(tmp_path / "u.yaml")]) == 2
    assert "URDF file not found" in capsys.readouterr().err


@needs_erd
def test_init_names_knee_limits_that_are_not_mirrored(tmp_path, capsys):
    """example-robot-data's simple humanoid has its knees' limits unmirrored (the left bends one
    way, the right the other): the draft says that, not that the knees do not move the ankles."""
    urdf = ERD / "simple_humanoid_description/urdf/simple_humanoid.urdf"
    if not urdf.is_file():
        pytest.skip("no simple humanoid in this example-robot-data")
    assert main(["robot", "init", str(urdf), "--out", str(tmp_path / "s.yaml")]) == 2
    err = capsys.readouterr().err
    assert "bend the two legs in opposite directions" in err and "LLEG_KNEE [" in err


def test_frame_lookup_prefers_the_link_where_a_joint_shares_its_name():
    """ANYmal's URDF names joints and links alike (LF_HAA): pinocchio's getFrameId(name) refuses
    such a name; qpgait means the link."""
    from qpgait.robot.frames import frame_id

    model = pin.buildModelFromUrdf(str(ERD / "anymal_c_simple_description/urdf/anymal.urdf"))
    with pytest.raises(ValueError, match="Several frames"):
        model.getFrameId("LF_HAA")
    fid = frame_id(model, "LF_HAA")
    assert model.frames[fid].type == pin.FrameType.BODY and model.frames[fid].name == "LF_HAA"
    with pytest.raises(ValueError):
        frame_id(model, "no_such_frame")


@pytest.mark.parametrize(
    "urdf, expected",
    [
        # a quadruped's 3-joint legs (it also broke pinocchio's joint locking: joint and link
        # frames share names) are refused first, for what they lack
        ("anymal_c_simple_description/urdf/anymal.urdf", "3 joints) has no ankle"),
        # a leg joint with an empty range (wheels): the draft's home search must not crash on it
        ("centauro_description/urdf/centauro.urdf", None),
    ],
)
def test_cli_init_of_urdfs_that_broke_the_draft_is_one_line(urdf, expected, tmp_path, capsys):
    code = main(["robot", "init", str(ERD / urdf), "--out", str(tmp_path / "spec.yaml")])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    if expected is not None:
        assert code == 2 and expected in err and len(err.strip().splitlines()) == 1
    else:
        assert code in (0, 1, 2)
        assert "lower bound must be strictly less" not in err


def test_scaled_meshes_are_not_scaled_twice(tmp_path):
    """pinocchio loads a mesh with the URDF's scale applied: the human's feet (scale 0.0067) are
    271 x 121 mm soles, not 2 mm ones replaced by a default rectangle 76 mm above the real sole."""
    out = tmp_path / "human.yaml"
    urdf = "example-robot-data:human_description/robots/human.urdf"
    assert main(["robot", "init", urdf, "--name", "human", "--out", str(out)]) == 0
    robot = qpgait.load_robot(str(out))
    sole = robot.soles["left"]
    assert sole.length == pytest.approx(0.271, abs=0.003) and sole.width == pytest.approx(0.121, abs=0.003)
    assert robot.leg_length == pytest.approx(0.958, abs=0.01)


def test_check_warns_of_inertias_mujoco_refuses(tmp_path):
    """romeo_laas_small's body and hip-pitch links have negative principal moments: the IK does not
    mind, MuJoCo refuses the model; robot check says so before a replay fails. Zero or round-off
    moments (iCub's, Talos's sensor links) MuJoCo accepts: no warning."""
    out = tmp_path / "romeo_laas_small.yaml"
    urdf = "example-robot-data:romeo_description/urdf/romeo_laas_small.urdf"
    main(["robot", "init", urdf, "--out", str(out)])
    warnings = check_robot(qpgait.load_robot(str(out))).warnings
    assert any("negative principal moment of inertia" in w and "LHipPitch_link" in w for w in warnings)
    assert not any("principal moment" in w for w in check_robot(qpgait.load_robot("talos")).warnings)


def test_check_warns_of_an_ankle_drafted_near_its_limit(tmp_path):
    """Romeo drafted with the default crouch has its ankle pitch 0.18 rad from its -0.524 rad limit:
    its walks fail knots there (a review); the check says so and names the way out (a smaller
    crouch, which clears it). The shipped robots have 0.39 rad or more."""
    urdf = "example-robot-data:romeo_description/urdf/romeo.urdf"
    for crouch, warned in ((None, True), ("0.03", False)):
        out = tmp_path / f"romeo_{crouch}.yaml"
        main(["robot", "init", urdf, "--out", str(out), *(["--crouch", crouch] if crouch else [])])
        warnings = check_robot(qpgait.load_robot(str(out))).warnings
        assert any("LAnklePitch" in w and "--crouch" in w for w in warnings) == warned
    for name in ("paper24", "talos", "g1"):
        assert not any("swing ankle" in w for w in check_robot(qpgait.load_robot(name)).warnings)
