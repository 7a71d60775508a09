"""The robot zoo (examples/zoo): public humanoid URDFs drafted unedited, refused for a true reason
or walked; and the defects the zoo showed, each on the zoo's copy of the robot that showed it."""

from __future__ import annotations

import importlib.util
import logging
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from qpgait.cli import main
from qpgait.robot.resources import urdf_geometry, urdf_model

ROOT = Path(__file__).resolve().parents[1]
ZOO = ROOT / "examples" / "zoo"


def _walk_zoo():
    spec = importlib.util.spec_from_file_location("walk_zoo", ZOO / "walk_zoo.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["walk_zoo"] = module
    spec.loader.exec_module(module)
    return module


def test_every_zoo_robot_keeps_its_license_and_source_commit():
    robots = [p for p in ZOO.iterdir() if p.is_dir()]
    assert len(robots) >= 20
    for folder in robots:
        assert (folder / f"{folder.name}.urdf").is_file(), folder
        assert (folder / "LICENSE").stat().st_size > 100, folder
        source = (folder / "SOURCE.md").read_text()
        assert "- commit: " in source and "- source: https://github.com/" in source, folder
    size = sum(f.stat().st_size for f in ZOO.rglob("*") if f.is_file())
    assert size < 3e6, f"the zoo is {size / 1e6:.1f} MB"


def test_nameless_materials_do_not_leak_native_lines_nor_drop_the_geometry(caplog):
    """Defect 4 (Unitree H1-2: every `<material>` without a name): urdfdom printed two lines per
    link on the terminal and read no geometry at all, so the feet got a default sole. Now the
    geometry is read, one warning says what was repaired, and nothing reaches file descriptor 2."""
    urdf = ZOO / "unitree_h1_2" / "unitree_h1_2.urdf"
    code = (
        "import pinocchio as pin, logging; logging.basicConfig();"
        "from qpgait.robot.resources import urdf_geometry, urdf_model;"
        f"m = urdf_model({str(urdf)!r});"
        f"g = urdf_geometry(m, {str(urdf)!r}, pin.GeometryType.COLLISION);"
        "print(g.ngeoms)"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert int(done.stdout.strip()) > 20
    assert "link.cpp" not in done.stderr and "Error:" not in done.stderr
    assert done.stderr.count("\n") == 1 and "<material> element(s) without a name" in done.stderr


def test_one_missing_mesh_costs_only_that_mesh_and_is_named(tmp_path, caplog):
    """Defect 4 (OP3's body mesh): one unresolvable mesh dropped all the collision geometry, feet
    included, silently. Now that element alone is left out, with a warning naming the file and
    where it was looked for."""
    text = (ZOO / "robotis_op3" / "robotis_op3.urdf").read_text()
    marker = '<link name="body_link">'
    assert marker in text
    broken = text.replace(
        marker,
        marker + '<collision><geometry><mesh filename="package://op3_description/meshes/body.stl"/>'
        "</geometry></collision>",
    )
    urdf = tmp_path / "op3.urdf"
    urdf.write_text(broken)
    model = urdf_model(urdf)
    clean = urdf_geometry(model, ZOO / "robotis_op3" / "robotis_op3.urdf", pin.GeometryType.COLLISION)
    with caplog.at_level(logging.WARNING):
        geom = urdf_geometry(model, urdf, pin.GeometryType.COLLISION)
    assert geom.ngeoms == clean.ngeoms > 2
    said = caplog.text
    assert "body_link" in said and "body.stl" in said and "looked at" in said
    assert str(tmp_path / "op3_description" / "meshes" / "body.stl") in said


@pytest.mark.parametrize(
    "name, expected",
    [
        ("unitree_h1", "(left_hip_yaw_joint, left_hip_roll_joint, left_hip_pitch_joint, left_knee_joint, "
         "left_ankle_joint: 5 joints) has no ankle roll"),
        # Cassie: the knee cue (its shin or tarsus pitch) points one way, its names the other
        ("agility_cassie", "the cues disagree: the knees (Left"),
        # SigmaBan's <limit> elements have no lower and upper: every joint's range is [0, 0]
        ("sigmaban", "12 leg joints have no range"),
    ],
)
def test_legs_that_cannot_walk_flat_footed_are_refused_by_init(name, expected, tmp_path, capsys):
    """Defect 2 (Unitree H1: 5-joint legs, no ankle roll) was drafted silently and 472 of 599 knots
    failed, the first naming a shoulder. Now `robot init` refuses it: one line, exit 2, naming the
    leg and the missing ankle roll."""
    out = tmp_path / f"{name}.yaml"
    assert main(["robot", "init", str(ZOO / name / f"{name}.urdf"), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and expected in err
    assert not out.exists()


def test_op3_is_drafted_the_right_way_round(tmp_path, capsys):
    """Defect 1 (ROBOTIS OP3): symmetric knee limits and mirrored knee axes made the knees' votes
    cancel, and noise chose forward = root -x: legs swapped, one knee bent backwards. Now the
    legs' names decide, the draft says so, and the left leg is the l_ one."""
    out = tmp_path / "op3.yaml"
    assert main(["robot", "init", str(ZOO / "robotis_op3" / "robotis_op3.urdf"), "--out", str(out)]) == 0
    said = capsys.readouterr().out
    assert "votes nearly cancel" in said and "forward = root +x" in said
    assert "left leg = l_hip_yaw" in said
    import yaml

    spec = yaml.safe_load(out.read_text())
    assert spec["limbs"]["left_leg"][0] == "l_hip_yaw" and spec["frames"]["left_foot"].startswith("l_")


@pytest.mark.parametrize("name", ["unitree_h2", "bxi_elf2", "nasa_valkyrie"])
def test_drafted_hand_frames_are_ones_the_check_accepts(name, tmp_path, capsys):
    """Defect 5: the draft put hands on the elbow or wrist-roll axis and its own check rejected
    them. A hand link on an arm axis now gets a point off those axes; `robot check` is quiet."""
    out = tmp_path / f"{name}.yaml"
    assert main(["robot", "init", str(ZOO / name / f"{name}.urdf"), "--out", str(out)]) == 0
    said = capsys.readouterr().out
    assert "hand_point: 40 mm off" in said
    assert main(["robot", "check", str(out)]) == 0
    report = capsys.readouterr().out
    assert "_hand" not in "".join(ln for ln in report.splitlines() if "warning:" in ln)


def test_feet_without_geometry_are_refused(tmp_path, capsys):
    """Defect 4's end: feet with no geometry were walked on a default sole the robot does not
    have. `robot init` now refuses them, naming the feet."""
    import xml.etree.ElementTree as ET

    root = ET.parse(ZOO / "unitree_g1_23dof" / "unitree_g1_23dof.urdf").getroot()
    for link in root.findall("link"):
        if "ankle_roll" in link.get("name", ""):
            for element in link.findall("collision") + link.findall("visual"):
                link.remove(element)
    urdf = tmp_path / "g1_bare_feet.urdf"
    urdf.write_text(ET.tostring(root, encoding="unicode"))
    assert main(["robot", "init", str(urdf), "--out", str(tmp_path / "g1.yaml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "have no collision or visual geometry" in err and "ankle_roll" in err


def test_no_zmp_figures_where_the_floor_would_have_to_pull():
    """Defect 6: summary.json wrote a 1 560 m ZMP error and a -1 560 m margin while the verdict said
    "no ZMP there". The samples without support are left out of the ZMP figures, and a note says so."""
    from qpgait.dynamics.balance import UNSUPPORTED_RATIO, BalanceReport

    n = 6
    zmp = np.zeros((n, 2))
    zmp[3] = [1560.0, 0.0]  # the formula's number where the vertical reaction is near zero
    margin = np.full(n, 0.03)
    margin[3] = -1560.0
    report = BalanceReport(
        t=np.arange(n) * 0.1, zmp=zmp, zmp_point_mass=zmp.copy(), zmp_ref=np.zeros((n, 2)),
        com=np.zeros((n, 3)), com_velocity=np.zeros((n, 3)), margin=margin, contacts=np.full(n, 2),
        polygons=[np.zeros((4, 2))] * n, friction=np.zeros(n), velocity_ratio=np.zeros(n),
        torque_ratio=np.zeros(n), acceleration_max=0.0, worst_velocity_joint="a", worst_torque_joint="a",
        step_of_sample=np.full(n, -1), support_ratio=np.array([1, 1, 1, UNSUPPORTED_RATIO / 2, 1, 1]),
    )
    s = report.summary()
    assert s["zmp_error_max_m"] == 0.0 and s["zmp_margin_min_m"] == pytest.approx(0.03)
    assert s["zmp_angular_momentum_max_m"] == 0.0
    assert "no ZMP at 1 of 6 samples" in s["zmp_note"]
    report.support_ratio[:] = 0.0
    s = report.summary()
    assert s["zmp_error_max_m"] is None and s["zmp_margin_min_m"] is None
    from qpgait.dynamics.outputs import balance_verdict

    assert balance_verdict(s, 0.01) == "TIPS: the planned motion leaves the floor"


def test_zoo_fast_two_robots_drafted_and_walked(tmp_path):
    """The zoo's harness on two robots: Unitree H1 refused at init, Fourier GR2 drafted and walked
    5 leg-scaled steps with no failed knot (no MuJoCo replay here: see the heavy test)."""
    zoo = _walk_zoo()
    h1 = zoo.walk(ZOO / "unitree_h1" / "unitree_h1.urdf", tmp_path, simulate=False)
    assert h1.refused and "has no ankle roll" in h1.reason
    gr2 = zoo.walk(ZOO / "fourier_gr2" / "fourier_gr2.urdf", tmp_path, simulate=False)
    assert gr2.init_rc == 0 and gr2.check_rc == 0, gr2.init_out[-400:]
    assert gr2.summary["failed_knots"] == []
    assert gr2.walks


def test_a_walk_that_tips_names_the_joint_on_its_limit_and_when(tmp_path):
    """Defect 3 (Fourier GR1T2): left_hip_roll_joint reaches its -0.090 rad limit at the first
    lift-off and the ZMP leaves the sole; the verdict said "not balanced" and named no joint."""
    zoo = _walk_zoo()
    o = zoo.walk(ZOO / "fourier_gr1t2" / "fourier_gr1t2.urdf", tmp_path, simulate=False)
    assert o.summary and not o.walks
    line = next(d for d in o.summary["verdict_details"] if d.startswith("joint on its limit"))
    assert "left_hip_roll_joint reaches its lower limit -0.090 at knot" in line and "step 0" in line


def test_drafted_timing_stays_off_the_hold_knots_bound(tmp_path, caplog):
    """Defect 7: the documented hold (3/27 of a step, scaled) sat exactly on the planner's bound
    and rounding made the swing foot jump at its first moving knot on half the robots. The zoo's
    timing keeps the holds half a knot inside the double support, for any leg."""
    zoo = _walk_zoo()
    for leg in np.linspace(0.2, 1.2, 41):
        g = zoo.scenario(tmp_path / "x.yaml", float(leg))["gait"]
        spacing = (g["single_support"] + g["double_support"]) / g["knots_per_step"]
        assert 1 <= g["hold_knots"] <= 0.5 * g["double_support"] / spacing - 0.5 + 1e-9, leg


#: what each zoo robot does today (docs/robots.md's table): "walks" (no failed knot, balanced,
#: upright in MuJoCo), "refused" (robot init or check, exit 2) or "fails" (drafted but the walk or
#: the replay fails: an open defect, listed in docs/robots.md)
ZOO_EXPECTED: dict[str, str] = {
    "agility_cassie": "refused",
    "atlas_v4": "fails",
    "berkeley_humanoid": "fails",
    "booster_t1": "refused",
    "bxi_elf2": "walks",
    "bxi_elf2_dof12": "walks",
    "draco3": "fails",
    "fourier_gr1t1": "fails",
    "fourier_gr1t2": "fails",
    "fourier_gr1t2_legacy": "fails",
    "fourier_gr2": "walks",
    "fourier_gr3": "walks",
    "jvrc1": "walks",
    "nasa_valkyrie": "fails",
    "robotis_op3": "walks",
    "sigmaban": "refused",
    "simple_humanoid": "refused",
    "unitree_g1_23dof": "walks",
    "unitree_h1": "refused",
    "unitree_h1_2": "walks",
    "unitree_h1_2_hands": "walks",
    "unitree_h2": "walks",
    "unitree_r1": "walks",
}


@pytest.mark.heavy
def test_zoo_every_robot_walks_or_is_refused(tmp_path):
    """Every zoo robot is drafted, checked, walked (5 leg-scaled steps) and replayed in MuJoCo; its
    outcome is the one docs/robots.md's table records (a robot moving from "fails" to "walks" or
    "refused" updates both)."""
    zoo = _walk_zoo()
    got = {}
    for urdf in zoo.urdfs():
        o = zoo.walk(urdf, tmp_path)
        got[o.name] = "refused" if o.refused else ("walks" if o.walks and o.upright else "fails")
        if o.refused:
            assert o.reason.count("\n") == 0 and o.reason, o.name
    assert got == ZOO_EXPECTED
