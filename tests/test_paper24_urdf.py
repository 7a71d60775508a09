"""Checks of the generated 24-DOF kid-size humanoid ``paper24.urdf``."""

from __future__ import annotations

import importlib.util
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

DATA = Path(__file__).resolve().parents[1] / "qpgait" / "robot" / "data"
URDF = DATA / "paper24.urdf"
GENERATOR = DATA / "make_paper24.py"

LEG = ["hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"]
ARM = ["shoulder_pitch", "shoulder_roll", "elbow_yaw", "elbow_pitch"]
LEG_JOINTS = [f"l_{j}" for j in LEG] + [f"r_{j}" for j in LEG]
ALL_JOINTS = (
    LEG_JOINTS
    + ["torso_yaw", "torso_pitch"]
    + [f"{p}{j}" for p in ("l_", "r_") for j in ARM]
    + ["neck_yaw", "neck_pitch"]
)
AXIS = {"yaw": "Z", "roll": "X", "pitch": "Y", "knee": "Y"}

LIMITS = {
    "l_hip_yaw": (-0.8, 0.8), "r_hip_yaw": (-0.8, 0.8),
    "l_hip_roll": (-0.4, 0.8), "r_hip_roll": (-0.8, 0.4),
    "l_hip_pitch": (-1.8, 0.8), "r_hip_pitch": (-1.8, 0.8),
    "l_knee": (0.0, 2.3), "r_knee": (0.0, 2.3),
    "l_ankle_pitch": (-1.2, 1.0), "r_ankle_pitch": (-1.2, 1.0),
    "l_ankle_roll": (-0.6, 0.6), "r_ankle_roll": (-0.6, 0.6),
    "torso_yaw": (-1.0, 1.0), "torso_pitch": (-0.5, 0.8),
    "l_shoulder_pitch": (-3.0, 3.0), "r_shoulder_pitch": (-3.0, 3.0),
    "l_shoulder_roll": (-0.3, 2.0), "r_shoulder_roll": (-2.0, 0.3),
    "l_elbow_yaw": (-1.6, 1.6), "r_elbow_yaw": (-1.6, 1.6),
    "l_elbow_pitch": (-2.2, 0.0), "r_elbow_pitch": (-2.2, 0.0),
    "neck_yaw": (-1.5, 1.5), "neck_pitch": (-0.7, 0.9),
}  # fmt: skip

LEG_LENGTH = 0.281


@pytest.fixture(scope="module")
def model():
    return pin.buildModelFromUrdf(str(URDF))


@pytest.fixture(scope="module")
def model_ff():
    return pin.buildModelFromUrdf(str(URDF), pin.JointModelFreeFlyer())


def _load_generator():
    spec = importlib.util.spec_from_file_location("make_paper24", GENERATOR)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _q(model, **angles):
    q = pin.neutral(model)
    for name, value in angles.items():
        q[model.idx_qs[model.getJointId(name)]] = value
    return q


def _frames(model, q):
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    return data


def _frame(model, data, name):
    return data.oMf[model.getFrameId(name)]


def _hip_point(model, data, p):
    return data.oMi[model.getJointId(f"{p}hip_yaw")].translation


def test_dimensions_and_joint_order(model):
    assert model.name == "paper24"
    assert model.nq == model.nv == 24
    names = list(model.names)[1:]
    assert names[:12] == LEG_JOINTS
    assert names[12:14] == ["torso_yaw", "torso_pitch"]
    assert sorted(names) == sorted(ALL_JOINTS)
    assert len(set(names)) == 24
    # arms: each chain in proximal-to-distal order
    for p in ("l_", "r_"):
        idx = [names.index(f"{p}{j}") for j in ARM]
        assert idx == sorted(idx)
    for f in [
        "pelvis",
        "chest",
        "head",
        "head_link",
        "l_sole",
        "r_sole",
        "l_hand",
        "r_hand",
        "l_foot",
        "r_foot",
        "l_thigh",
        "r_shank",
        "l_forearm",
        "r_upper_arm",
    ]:
        assert model.existFrame(f), f


def test_joint_axes_and_identity_frames(model):
    for jid in range(1, model.njoints):
        name = model.names[jid]
        key = "knee" if name.endswith("knee") else name.rsplit("_", 1)[-1]
        assert model.joints[jid].shortname() == f"JointModelR{AXIS[key]}", name
        assert np.allclose(model.jointPlacements[jid].rotation, np.eye(3), atol=0.0), name


def test_limits(model):
    for jid in range(1, model.njoints):
        name = model.names[jid]
        i = model.idx_qs[jid]
        lo, hi = model.lowerPositionLimit[i], model.upperPositionLimit[i]
        assert lo < hi, name
        assert (lo, hi) == pytest.approx(LIMITS[name], abs=1e-12), name
        assert model.effortLimit[model.idx_vs[jid]] > 0.0
        assert model.velocityLimit[model.idx_vs[jid]] > 0.0


def test_hip_axes_intersect(model):
    rng = np.random.default_rng(0)
    configs = [pin.neutral(model)] + [
        rng.uniform(model.lowerPositionLimit, model.upperPositionLimit) for _ in range(5)
    ]
    for q in configs:
        data = _frames(model, q)
        for p, y in (("l_", 0.04), ("r_", -0.04)):
            ids = [model.getJointId(f"{p}{j}") for j in ("hip_yaw", "hip_roll", "hip_pitch")]
            pts = [data.oMi[i].translation for i in ids]
            assert np.allclose(pts[0], [0.0, y, 0.0], atol=1e-15)
            for pt in pts[1:]:
                assert np.allclose(pt, pts[0], atol=1e-15)


def test_straight_leg_length(model):
    data = _frames(model, pin.neutral(model))
    for p in ("l_", "r_"):
        d = _frame(model, data, f"{p}sole").translation - _hip_point(model, data, p)
        assert d == pytest.approx([0.0, 0.0, -LEG_LENGTH], abs=1e-12)
        assert np.allclose(_frame(model, data, f"{p}sole").rotation, np.eye(3), atol=1e-15)


def test_knee_bends_forward(model):
    """Positive knee: rotation about +y of the hanging shank moves the foot to -x."""
    for p in ("l_", "r_"):
        data = _frames(model, _q(model, **{f"{p}knee": 0.5}))
        knee = data.oMi[model.getJointId(f"{p}knee")].translation
        sole = _frame(model, data, f"{p}sole").translation
        assert sole[0] - knee[0] < -0.05
        assert sole[0] - _hip_point(model, data, p)[0] < -0.05
        # negative hip pitch swings the thigh (the knee) forward
        data = _frames(model, _q(model, **{f"{p}hip_pitch": -0.5}))
        knee = data.oMi[model.getJointId(f"{p}knee")].translation
        assert knee[0] > 0.05
        # negative elbow pitch brings the hand forward
        data = _frames(model, _q(model, **{f"{p}elbow_pitch": -0.5}))
        hand = _frame(model, data, f"{p}hand").translation
        elbow = data.oMi[model.getJointId(f"{p}elbow_pitch")].translation
        assert hand[0] - elbow[0] > 0.04
        # positive roll moves a hanging segment to +y (outward for the left side)
        data = _frames(model, _q(model, **{f"{p}hip_roll": 0.3}))
        assert _frame(model, data, f"{p}sole").translation[1] - _hip_point(model, data, p)[1] > 0


@pytest.mark.parametrize("a", [0.1, 0.35, 0.8])
def test_squat_keeps_sole_under_hip_and_flat(model, a):
    angles = {}
    for p in ("l_", "r_"):
        angles.update({f"{p}hip_pitch": -a, f"{p}knee": 2 * a, f"{p}ankle_pitch": -a})
    data = _frames(model, _q(model, **angles))
    for p in ("l_", "r_"):
        sole = _frame(model, data, f"{p}sole")
        d = sole.translation - _hip_point(model, data, p)
        assert d[0] == pytest.approx(0.0, abs=1e-12)
        assert d[1] == pytest.approx(0.0, abs=1e-12)
        assert d[2] == pytest.approx(-(0.24 * np.cos(a) + 0.041), abs=1e-12)
        assert d[2] > -LEG_LENGTH + 1e-3  # raised
        assert np.allclose(sole.rotation, np.eye(3), atol=1e-12)  # flat


def test_head_frame_moves_with_both_head_joints(model):
    data0 = _frames(model, pin.neutral(model))
    h0 = _frame(model, data0, "head").translation.copy()
    for name in ("neck_yaw", "neck_pitch"):
        data = _frames(model, _q(model, **{name: 0.3}))
        assert np.linalg.norm(_frame(model, data, "head").translation - h0) > 5e-3, name


def test_masses_and_inertias(model, model_ff):
    # With a fixed base pinocchio folds the root link (pelvis, 0.8 kg) into the universe
    # inertia, which computeTotalMass / centerOfMass ignore; the free-flyer model has it all.
    total = pin.computeTotalMass(model_ff)
    assert 4.5 <= total <= 5.5
    assert sum(inertia.mass for inertia in model.inertias) == pytest.approx(total)
    assert model.inertias[0].mass == pytest.approx(0.8)
    assert pin.computeTotalMass(model) == pytest.approx(total - 0.8)
    for jid in range(model.njoints):
        inertia = model.inertias[jid]
        if inertia.mass == 0.0:
            continue
        ev = np.linalg.eigvalsh(inertia.inertia)
        assert ev.min() > 0.0, model.names[jid]
        a, b, c = ev
        assert a + b >= c - 1e-15 and a + c >= b - 1e-15 and b + c >= a - 1e-15
    for name in ("l_thigh", "r_shank", "chest", "head_link", "l_foot", "r_forearm"):
        jid = model.frames[model.getFrameId(name)].parentJoint
        assert model.inertias[jid].mass > 0.0, name


def test_urdf_inertials_at_geometric_centre():
    root = ET.parse(URDF).getroot()
    links = {lk.get("name"): lk for lk in root.findall("link")}
    for name in ("l_sole", "r_sole", "l_hand", "r_hand", "head"):
        assert links[name].find("inertial") is None, name
        assert links[name].find("visual") is None, name
    for name, lk in links.items():
        inertial = lk.find("inertial")
        if inertial is None:
            continue
        visual = lk.find("visual")
        assert visual is not None and visual.find("material") is not None, name
        assert inertial.find("origin").get("xyz") == visual.find("origin").get("xyz"), name
        assert inertial.find("origin").get("rpy") == "0 0 0"
        inertia = inertial.find("inertia").attrib
        assert all(float(inertia[k]) == 0.0 for k in ("ixy", "ixz", "iyz")), name
        assert float(inertial.find("mass").get("value")) > 0.0


@pytest.mark.parametrize("base", ["fixed", "free_flyer"])
def test_home_posture_com_over_feet(model, model_ff, base):
    m = model if base == "fixed" else model_ff
    angles = {}
    for p in ("l_", "r_"):
        angles.update(
            {
                f"{p}hip_pitch": -0.35,
                f"{p}knee": 0.7,
                f"{p}ankle_pitch": -0.35,
                f"{p}elbow_pitch": -0.5,
            }
        )
    q = _q(m, **angles)
    data = _frames(m, q)
    com = pin.centerOfMass(m, data, q)
    ls = _frame(m, data, "l_sole").translation
    rs = _frame(m, data, "r_sole").translation
    assert ls[1] == pytest.approx(-rs[1]) and ls[2] == pytest.approx(rs[2])
    assert ls[0] == pytest.approx(rs[0])
    assert abs(com[1]) < 1e-3
    assert abs(com[0] - ls[0]) < 0.03
    assert 0.2 < com[2] - ls[2] < 0.35


def test_free_flyer_model(model_ff):
    assert model_ff.nq == 31 and model_ff.nv == 30
    assert list(model_ff.names)[2:14] == LEG_JOINTS


def test_generator_reproduces_committed_urdf(tmp_path):
    gen = _load_generator()
    out = tmp_path / "paper24.urdf"
    assert gen.main([str(out)]) == 0
    assert out.read_bytes() == URDF.read_bytes()
