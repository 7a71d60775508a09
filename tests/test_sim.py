"""MuJoCo replay (``qpgait simulate``): the model matches the robot (mimic joints held at home as in
pinocchio), standing stays up, a thrown torso falls, a short walk of the chapter's robot stays up,
the settings' bounds, and the CLI's files and exit statuses.

Run directories are written here in the ``qpgait run`` layout (``summary.json``, ``joints.csv``,
``plan.json``) or by ``qpgait.scenario`` itself; each replay takes well under a few seconds.
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import qpgait
from qpgait.errors import InputError, ParameterError
from tests.conftest import ROBOTS, robot_by_name

pytestmark = pytest.mark.heavy  # MuJoCo: skipped by default, run with QPGAIT_FULL=1 (.ci/run)


mujoco = pytest.importorskip("mujoco", reason='qpgait simulate needs MuJoCo (pip install "qpgait[sim]")')

from qpgait.cli import main  # noqa: E402
from qpgait.sim import (  # noqa: E402
    SIM_CSV,
    SIM_JSON,
    SIM_PNG,
    MujocoMissingError,
    SimSettings,
    build_sim_model,
    joint_targets,
    require_mujoco,
    simulate_run,
)
from qpgait.sim.model import MAX_DURATION, TIMESTEP_RANGE, ModelSettings, SimModelError  # noqa: E402
from qpgait.sim.outputs import BASE_COLUMNS  # noqa: E402

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"
SHORT = SimSettings(settle=0.2, hold=0.3)


# ------------------------------------------------------------------------------ making runs
def write_run(out: Path, name: str, knots: list[tuple[float, np.ndarray]], stance: str = "left") -> Path:
    """A run directory with the given (time [s], posture) knots, all on one stance foot."""
    from qpgait.walk import initial_footholds

    robot = robot_by_name(name)
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.json").write_text(json.dumps({"robot_source": name, "complete": True}))
    with (out / "joints.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["index", "step", "knot", "time", "stance", *robot.joint_names])
        for i, (t, q) in enumerate(knots):
            w.writerow([i, 0, i, t, stance, *map(float, q)])
    left, right = initial_footholds(robot, robot.q_home)
    doc = {"footholds": [{"side": f.side, "x": f.x, "y": f.y, "yaw": f.yaw} for f in (left, right)]}
    (out / "plan.json").write_text(json.dumps(doc))
    return out


def standing_run(out: Path, name: str, duration: float = 2.0) -> Path:
    """Home posture held for ``duration`` seconds."""
    q = robot_by_name(name).q_home
    return write_run(out, name, [(0.0, q), (duration, q)])


def throw_torso_run(out: Path, name: str = "paper24") -> Path:
    """Both hips flexed by 1.2 rad in 0.3 s: the torso is thrown forward, the robot must fall."""
    robot = robot_by_name(name)
    q = robot.q_home.copy()
    for leg in ("left_leg", "right_leg"):
        (i,) = [k for k, j in zip(robot.limb_index[leg], robot.limbs[leg]) if "hip_pitch" in j]
        q[i] = max(robot.q_min[i], q[i] - 1.2)
    return write_run(out, name, [(0.0, robot.q_home), (0.3, q), (1.0, q)])


PAPER24_URDF = Path(qpgait.__file__).resolve().parent / "robot" / "data" / "paper24.urdf"
HAND = """
  <link name="{name}_link">
    <inertial>
      <origin xyz="0.04 0 -0.03" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
  </link>
  <joint name="{name}" type="revolute">
    <parent link="{parent}"/>
    <child link="{name}_link"/>
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="6"/>
    {mimic}
  </joint>
"""


def hand_robot(tmp_path: Path, edit=lambda urdf: urdf) -> qpgait.Robot:
    """paper24 with a left hand of mimic joints: ``l_finger`` follows ``l_elbow_pitch`` (a robot
    joint), ``l_finger_tip`` follows ``l_finger``, ``l_grip_follower`` follows ``l_grip`` (locked in
    the spec, home 0.3 rad). ``edit`` rewrites the URDF text first."""
    links = [
        ("l_finger", "l_hand", '<mimic joint="l_elbow_pitch" multiplier="-1" offset="0.2"/>'),
        ("l_finger_tip", "l_finger_link", '<mimic joint="l_finger" multiplier="1" offset="0"/>'),
        ("l_grip", "l_hand", ""),
        ("l_grip_follower", "l_grip_link", '<mimic joint="l_grip" multiplier="1" offset="0"/>'),
    ]
    hand = "".join(HAND.format(name=n, parent=p, mimic=m) for n, p, m in links)
    urdf = PAPER24_URDF.read_text().replace("</robot>", hand + "</robot>")
    tmp_path.mkdir(parents=True, exist_ok=True)
    (tmp_path / "hand.urdf").write_text(edit(urdf))
    spec = (PAPER24_URDF.parent / "paper24.yaml").read_text()
    spec = spec.replace("urdf: paper24.urdf", "urdf: hand.urdf\nlocked: [l_grip]")
    spec = spec.replace("name: paper24", "name: paper24_hand").replace("home:", "home:\n  l_grip: 0.3", 1)
    (tmp_path / "hand.yaml").write_text(spec)
    return robot_by_name(str(tmp_path / "hand.yaml"))


@pytest.fixture(scope="module")
def models():
    return {name: build_sim_model(robot_by_name(name)) for name in ROBOTS}


# ------------------------------------------------------------------------------ the model
@pytest.mark.parametrize("name", ROBOTS)
def test_model_joints_map_to_the_robot_by_name(models, name):
    robot, sim = robot_by_name(name), models[name]
    m = sim.model
    assert m.njnt == robot.nq + 1 and m.nu == robot.nq  # the robot's joints and the free base
    for i, joint in enumerate(robot.joint_names):
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, joint)
        assert m.jnt_qposadr[jid] == sim.qpos_adr[i] and m.jnt_dofadr[jid] == sim.dof_adr[i]
        assert m.actuator(int(sim.actuator[i])).name == joint
        assert m.actuator_trnid[sim.actuator[i], 0] == jid
    for joint in robot.locked_joints:
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, joint) == -1
    assert sum(m.body_mass) == pytest.approx(robot.mass, rel=1e-5)
    # only the soles collide, and only with the floor
    colliding = [g for g in range(m.ngeom) if m.geom_contype[g] or m.geom_conaffinity[g]]
    assert sorted(m.geom(g).name for g in colliding) == ["floor", "left_sole", "right_sole"]


@pytest.mark.parametrize("name", ROBOTS)
def test_model_kinematics_equal_pinocchio(models, name):
    """Same posture and base pose: feet, soles and CoM where pinocchio puts them."""
    robot, sim = robot_by_name(name), models[name]
    rng = np.random.default_rng(3)
    q = np.clip(robot.q_home + 0.2 * rng.standard_normal(robot.nq), robot.q_min, robot.q_max)
    T = np.eye(4)
    T[:3, :3] = pin.rpy.rpyToMatrix(0.1, -0.2, 0.7)
    T[:3, 3] = (0.3, -0.1, 0.9)
    data = mujoco.MjData(sim.model)
    sim.set_state(data, T, q)
    mujoco.mj_forward(sim.model, data)
    pd = robot.model.createData()
    pin.framesForwardKinematics(robot.model, pd, q)
    for side in ("left", "right"):
        T_foot = T @ pd.oMf[robot.frame_ids[f"{side}_foot"]].homogeneous
        np.testing.assert_allclose(data.site_xpos[sim.foot_site[side]], T_foot[:3, 3], atol=1e-9)
        np.testing.assert_allclose(
            data.site_xmat[sim.foot_site[side]].reshape(3, 3), T_foot[:3, :3], atol=1e-9
        )
        T_sole = (
            T
            @ pd.oMi[robot.model.getJointId(sim.soles[side].joint)].homogeneous
            @ sim.soles[side].T_joint_sole
        )
        np.testing.assert_allclose(data.site_xpos[sim.sole_site[side]], T_sole[:3, 3], atol=1e-9)
    masses = [I.mass for I in robot.model.inertias]
    p_com = sum(m * pd.oMi[i].act(I.lever) for i, (m, I) in enumerate(zip(masses, robot.model.inertias)))
    p_world_com = T[:3, :3] @ (p_com / sum(masses)) + T[:3, 3]
    np.testing.assert_allclose(data.subtree_com[sim.base_body], p_world_com, atol=1e-5)
    np.testing.assert_allclose(np.array(sim.joint_positions(data)), q, atol=1e-12)


@pytest.mark.parametrize("name", ROBOTS)
def test_gains_rule(models, name):
    robot, sim = robot_by_name(name), models[name]
    g = sim.gains
    s = sim.settings
    assert np.all(g.kp >= g.inertia * g.omega**2 * (1 - 1e-12))
    assert np.all(g.kp * s.gravity_deflection >= g.gravity_load * (1 - 1e-12))
    np.testing.assert_allclose(g.kd, 2 * s.damping_ratio * np.sqrt(g.kp * g.inertia))
    np.testing.assert_allclose(g.omega, s.bandwidth_ratio * np.sqrt(s.gravity / robot.leg_length))
    assert np.all(g.inertia >= g.inertia_min) and np.all(g.inertia_min > 0)
    # force range: the URDF's effort limits
    for i in range(robot.nq):
        lo, hi = sim.model.actuator_forcerange[sim.actuator[i]]
        assert hi == pytest.approx(robot.model.effortLimit[i]) and lo == -hi
    # the stance ankle moves the whole robot: far heavier than the foot it swings
    ankle = robot.limb_index["left_leg"][-2]
    assert g.inertia[ankle] > 100 * g.inertia_min[ankle]
    assert np.all(g.armature == 0.0)  # the discrete integrator needs none


def test_soles_come_from_the_robot(models):
    for name in ROBOTS:
        robot, sim = robot_by_name(name), models[name]
        for side, box in sim.soles.items():
            sole = robot.soles[side]
            assert (box.length, box.width) == (sole.length, sole.width)
            np.testing.assert_allclose(box.T_joint_sole, box.T_joint_foot)  # the foot frame is the sole
        geom = sim.model.geom("left_sole")
        np.testing.assert_allclose(2 * geom.size[:2], (sim.soles["left"].length, sim.soles["left"].width))


def test_mimic_joints_are_held_at_home_as_in_pinocchio(tmp_path):
    """URDF ``<mimic>`` joints: pinocchio's robot locks them at home (the plan never moves them), so
    the MuJoCo model does too: it compiles (no equality constraint naming a removed joint), every
    robot joint has its servo, and the mass sits where pinocchio puts it whatever the leaders do."""
    robot = hand_robot(tmp_path)
    held = {"l_finger": 0.0, "l_finger_tip": 0.0, "l_grip": 0.3, "l_grip_follower": 0.0}
    assert set(held) <= set(robot.locked_joints) and "l_elbow_pitch" in robot.joint_names
    sim = build_sim_model(robot)
    m = sim.model
    assert m.neq == 0 and m.njnt == robot.nq + 1 and m.nu == robot.nq
    for i, joint in enumerate(robot.joint_names):
        assert m.actuator_trnid[sim.actuator[i], 0] == mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, joint)
    assert {j: sim.locked[j] for j in held} == pytest.approx(held)
    assert sum(m.body_mass) == pytest.approx(robot.mass, rel=1e-5)
    # the elbow (the finger's leader) far from home: the finger stays where pinocchio holds it
    q = robot.q_home.copy()
    q[robot.joint_names.index("l_elbow_pitch")] = -1.5
    data = mujoco.MjData(m)
    sim.set_state(data, np.eye(4), q)
    mujoco.mj_forward(m, data)
    pd = robot.model.createData()
    pin.forwardKinematics(robot.model, pd, q)
    inertias = robot.model.inertias  # with the universe's (the base link's): pin.centerOfMass skips it
    p_com = sum(I.mass * pd.oMi[i].act(I.lever) for i, I in enumerate(inertias)) / robot.mass
    np.testing.assert_allclose(data.subtree_com[sim.base_body], p_com, atol=1e-6)  # a finger moved: mm


def test_compile_failures_name_whose_fault(tmp_path, monkeypatch, capsys):
    """A URDF MuJoCo does not compile is bad input; a model of a good URDF that does not compile is
    qpgait's fault (:class:`SimModelError`, not an :class:`InputError`); both one line."""
    # an inertia with a negative principal moment: no rigid body has it (one that only breaks the
    # triangle inequality, as Romeo's shoulders, is balanced by MuJoCo: compiler.balanceinertia)
    bad_inertia = hand_robot(tmp_path / "inertia", lambda urdf: urdf.replace(
        'ixx="0.001293333333"', 'ixx="-0.001293333333"', 1,
    ))  # fmt: skip
    with pytest.raises(InputError, match=r"cannot compile the URDF: .*positive eigenvalues.*pelvis") as exc:
        build_sim_model(bad_inertia)
    assert "\n" not in str(exc.value)
    unbalanced = hand_robot(tmp_path / "triangle", lambda urdf: urdf.replace(
        'ixx="0.001293333333" ixy="0" ixz="0" iyy="0.0004933333333" iyz="0" izz="0.001453333333"',
        'ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.01"', 1,
    ))  # fmt: skip
    assert build_sim_model(unbalanced).model.nbody > 1  # A + B < C: balanced, compiled
    # the mimic tags left in (the bug this guards): an equality constraint names a removed joint
    monkeypatch.setattr("qpgait.sim.urdf_import._STRIPPED_JOINT_TAGS", ())
    robot = hand_robot(tmp_path / "mimic")
    with pytest.raises(SimModelError, match=r"unknown element 'l_finger'.*qpgait bug") as exc:
        build_sim_model(robot)
    assert not isinstance(exc.value, InputError) and "\n" not in str(exc.value)
    run = write_run(tmp_path / "run", str(tmp_path / "mimic" / "hand.yaml"), [(0.0, robot.q_home)])
    assert main(["simulate", str(run), "--no-figures"]) == 3  # not 2: an internal failure, one line
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("qpgait: internal error:") and "qpgait bug" in err[0]
    assert not (run / SIM_JSON).exists()


def test_settings_bounds():
    """The time step within the range the servos and contacts are designed for, the settle / hold
    / after-fall times finite and at most a minute, in the library API (the CLI's options too)."""
    from qpgait.online.sim import OnlineSimSettings

    lo, hi = TIMESTEP_RANGE
    assert lo <= ModelSettings().timestep <= hi
    for ok in (lo, hi):
        assert ModelSettings(timestep=ok).timestep == ok
    for bad in (1.0, 1e-3, 1e-5, 0.0, -1e-3, float("nan"), float("inf"), "0.0005", True):
        with pytest.raises(ParameterError, match=r"timestep: got .*\[0\.0001, 0\.0006\] s"):
            ModelSettings(timestep=bad)
    for cls in (SimSettings, OnlineSimSettings):
        for name in ("settle", "hold", "after_fall"):
            assert getattr(cls(**{name: MAX_DURATION}), name) == MAX_DURATION
            for bad in (MAX_DURATION + 1, 1e9, -0.1, float("nan")):
                with pytest.raises(ParameterError, match=rf"{name}: got .*\[0, 60\] s"):
                    cls(**{name: bad})


# ------------------------------------------------------------------------------ targets
def test_joint_targets_hold_and_interpolate():
    times = np.array([1.0, 1.5, 2.0, 3.0])
    Q = np.array([[0.0, 1.0], [0.5, 1.0], [0.2, 2.0], [1.0, 0.0]])
    t = np.linspace(0.0, 4.0, 4001)
    for kind in ("cubic", "pchip"):
        q, dq = joint_targets(times, Q, t, kind)
        np.testing.assert_allclose(q[t <= 1.0], np.broadcast_to(Q[0], q[t <= 1.0].shape))
        np.testing.assert_allclose(q[t >= 3.0], np.broadcast_to(Q[-1], q[t >= 3.0].shape))
        assert np.all(dq[(t < 1.0) | (t > 3.0)] == 0.0)
        for tk, qk in zip(times, Q):
            np.testing.assert_allclose(q[np.argmin(np.abs(t - tk))], qk, atol=1e-12)
        # zero velocity at the ends: no velocity step when the holds begin and end
        np.testing.assert_allclose(dq[np.argmin(np.abs(t - 1.0))], 0.0, atol=1e-9)
        np.testing.assert_allclose(dq[np.argmin(np.abs(t - 3.0))], 0.0, atol=1e-9)
        # the velocity is the derivative of the position
        np.testing.assert_allclose(np.gradient(q, t, axis=0)[1:-1], dq[1:-1], atol=2e-2)
    q, _ = joint_targets(times, Q, t, "pchip")
    assert q[:, 1].max() <= 2.0 + 1e-12 and q[:, 1].min() >= -1e-12  # PCHIP: no overshoot
    with pytest.raises(InputError, match="increase strictly"):
        joint_targets(np.array([0.0, 1.0, 1.0]), np.zeros((3, 2)), t)


# ------------------------------------------------------------------------------ replays
@pytest.mark.parametrize("name", ["paper24", "talos"])
def test_standing_stays_upright_without_slip(tmp_path, models, name):
    result = simulate_run(standing_run(tmp_path / name, name), SHORT, sim_model=models[name])
    m = result.metrics
    assert result.upright and m["fall_time_s"] is None and m["status"] == "upright"
    assert m["tilt_max_rad"] < 0.01 and m["tilt_error_max_rad"] < 0.01
    assert m["foot_slip_max_m"] < 5e-4 and m["stance_sole_tilt_max_rad"] < 0.01
    assert m["distance_ratio"] is None and abs(m["lateral_drift_m"]) < 5e-4
    assert m["base_height_min_ratio"] > 0.98
    assert m["torque_limit_ratio_max"] < 0.5 and m["torque_saturated_fraction"] == 0.0
    # the floor carries the robot's weight on both soles, its centre of pressure between them
    robot = robot_by_name(name)
    settled = result.t_cop > 0.0
    assert np.all(result.soles_in_contact[settled] == 3)
    np.testing.assert_allclose(result.force_z[settled], robot.mass * 9.81, rtol=0.01)
    mid = 0.5 * (result.p_world_sole["left"][0, :2] + result.p_world_sole["right"][0, :2])
    assert np.all(np.linalg.norm(result.p_world_cop[settled] - mid, axis=1) < 0.05 * robot.leg_length)
    assert m["cop_margin_min_m"] is None and m["stance_sole_off_floor_s"] == 0.0  # never on one sole
    # the timeline: the first posture held from t_first - settle, the last until t_last + hold
    assert result.t[0] == pytest.approx(-SHORT.settle) and result.t[-1] == pytest.approx(2.0 + SHORT.hold)
    np.testing.assert_allclose(result.q, result.q_ref, atol=0.02)


def test_joint_columns_are_read_by_name(tmp_path, models):
    """joints.csv's columns in another order (and a first knot later than 0) replay the same."""
    robot = robot_by_name("paper24")
    q1 = robot.q_home.copy()
    q1[robot.limb_index["left_arm"]] += 0.3
    knots = [(1.0, robot.q_home), (1.4, q1), (1.8, q1)]
    a = simulate_run(write_run(tmp_path / "a", "paper24", knots), SHORT, sim_model=models["paper24"])
    run = write_run(tmp_path / "b", "paper24", knots)
    with (run / "joints.csv").open() as f:
        rows = list(csv.reader(f))
    order = list(range(5)) + list(range(len(rows[0]) - 1, 4, -1))  # joint columns reversed
    with (run / "joints.csv").open("w", newline="") as f:
        csv.writer(f).writerows([[r[i] for i in order] for r in rows])
    b = simulate_run(run, SHORT, sim_model=models["paper24"])
    assert a.t[0] == pytest.approx(1.0 - SHORT.settle)
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_allclose(a.q_ref[-1], q1)


def test_thrown_torso_falls(tmp_path, models):
    """The detector can fail: a torso thrown forward is a fall, and the replay stops after it."""
    settings = SimSettings(settle=0.2, hold=0.3, after_fall=0.2)
    result = simulate_run(throw_torso_run(tmp_path / "throw"), settings, sim_model=models["paper24"])
    m = result.metrics
    assert not result.upright and m["status"] == "fallen"
    assert 0.0 < m["fall_time_s"] < 1.0 and "tilt" in m["fall_reason"]
    assert m["tilt_error_max_rad"] >= settings.tilt_limit
    assert result.t[-1] == pytest.approx(m["fall_time_s"] + settings.after_fall, abs=2e-3)


def test_short_walk_of_the_chapter_robot_stays_upright(tmp_path, models):
    """paper24, the chapter's gait cut to 3 steps: upright, walking the planned distance."""
    from qpgait.scenario import execute, load_scenario, prepare_run, write_outputs

    setup = prepare_run(load_scenario(SCENARIOS / "paper24.yaml"), max_steps=3)
    run = tmp_path / "walk"
    write_outputs(setup, execute(setup), run, figures=False)
    result = simulate_run(run, SimSettings(settle=0.3, hold=0.5), sim_model=models["paper24"])
    m = result.metrics
    assert result.upright, m["fall_reason"]
    assert m["distance_planned_m"][0] == pytest.approx(-0.10, abs=1e-3)
    assert 0.9 <= m["distance_ratio"] <= 1.1
    assert abs(m["lateral_drift_m"]) < 0.01 and m["foot_slip_max_m"] < 0.005
    assert m["tilt_max_rad"] < 0.1
    assert m["single_contact_s"] > 0.5 and m["cop_on_edge_s"] < 0.1 * m["single_contact_s"]
    assert m["stabilizer"]["enabled"] is False  # the replay checks the plan open loop
    # closed loop (the stabilizer): the same walk, upright as well, with small ZMP shifts
    from qpgait.sim.stabilizer import StabilizerSettings

    closed = simulate_run(
        run, SimSettings(settle=0.3, hold=0.5, stabilizer=StabilizerSettings()), sim_model=models["paper24"]
    )
    mc = closed.metrics
    assert closed.upright and 0.9 <= mc["distance_ratio"] <= 1.1 and mc["foot_slip_max_m"] < 0.005
    assert mc["stabilizer"]["enabled"] and 0 < mc["stabilizer"]["shift_rms_m"] < 0.02


# ------------------------------------------------------------------------------ the CLI
def test_cli_writes_everything_and_exits_0_upright(tmp_path, capsys):
    run = standing_run(tmp_path / "stand", "paper24", duration=1.0)
    out = tmp_path / "out"
    assert main(["simulate", str(run), "--out", str(out), "--settle", "0.2", "--hold", "0.3"]) == 0
    line = capsys.readouterr().out.strip()
    assert line.startswith("UPRIGHT: paper24") and str(out) in line and "\n" not in line
    doc = json.loads((out / SIM_JSON).read_text())
    assert doc["upright"] is True and doc["fall_time_s"] is None
    for key in (
        "tilt_max_rad",
        "distance_walked_m",
        "distance_planned_m",
        "lateral_drift_m",
        "foot_slip_max_m",
    ):
        assert key in doc
    assert doc["versions"]["mujoco"] == mujoco.__version__
    settings = doc["settings"]
    assert settings["settle_s"] == 0.2 and settings["hold_s"] == 0.3
    assert settings["model"]["timestep"] == 2.5e-4 and "kp = max(I w^2" in settings["model"]["servo"]["rule"]
    assert (out / SIM_PNG).stat().st_size > 10_000
    with (out / SIM_CSV).open() as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["time", *BASE_COLUMNS, *robot_by_name("paper24").joint_names]
    t = np.array([float(r[0]) for r in rows[1:]])
    assert t[0] == pytest.approx(-0.2) and t[-1] == pytest.approx(1.3) and np.allclose(np.diff(t)[:-1], 0.01)
    assert doc["stabilizer"]["enabled"] is False
    # closed loop on request: standing, the stabilizer has next to nothing to do
    closed = tmp_path / "closed"
    args = ["simulate", str(run), "--out", str(closed), "--settle", "0.2", "--hold", "0.3", "--no-figures"]
    assert main([*args, "--stabilizer"]) == 0
    capsys.readouterr()
    stab = json.loads((closed / SIM_JSON).read_text())["stabilizer"]
    assert stab["enabled"] is True and stab["shift_max_m"] < 0.005


def test_cli_fallen_exits_1_with_everything_written(tmp_path, capsys):
    run = throw_torso_run(tmp_path / "throw")
    assert main(["simulate", str(run), "--settle", "0.2", "--hold", "0.2", "--no-figures"]) == 1
    assert capsys.readouterr().out.startswith("FALLEN at t = ")
    assert json.loads((run / SIM_JSON).read_text())["upright"] is False
    assert (run / SIM_CSV).is_file() and not (run / SIM_PNG).exists()


def test_cli_bad_input_exits_2(tmp_path, capsys):
    assert main(["simulate", str(tmp_path / "nowhere")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "run directory not found" in err
    assert main(["simulate", str(tmp_path)]) == 2  # a directory, but not a run
    assert "summary.json" in capsys.readouterr().err
    run = standing_run(tmp_path / "stand", "paper24")
    assert main(["simulate", str(run), "--settle", "-1"]) == 2
    assert "settle" in capsys.readouterr().err
    (tmp_path / "file").write_text("")
    assert main(["simulate", str(run), "--out", str(tmp_path / "file")]) == 2
    assert "not a directory" in capsys.readouterr().err
    # numbers out of their bounds (--timestep 1 made MuJoCo diverge and the verdict meaningless)
    bad = (("--timestep", "1"), ("--timestep", "1e-6"), ("--settle", "1e9"), ("--hold", "nan"))
    for option, value in bad:
        assert main(["simulate", str(run), option, value]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and option[2:] in err and "must be a finite number in [" in err
    assert not (run / SIM_JSON).exists()


def test_without_mujoco_one_line_naming_the_extra(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco now raises ImportError
    with pytest.raises(MujocoMissingError, match=r'pip install "qpgait\[sim\]"'):
        require_mujoco()
    run = standing_run(tmp_path / "stand", "paper24")
    assert main(["simulate", str(run)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and 'pip install "qpgait[sim]"' in err
    assert not (run / SIM_JSON).exists()


def test_contacts_are_as_stiff_as_the_time_step_resolves(models):
    """The soles' and the floor's contact time constant is 7 ms by default at every allowed step
    (MuJoCo's own 20 ms lets a narrow-soled robot rock on its stance foot), and a value under 4
    steps is refused."""
    import mujoco

    settings = ModelSettings()
    assert settings.contact_time() == pytest.approx(7e-3)
    assert ModelSettings(timestep=6e-4).contact_time() == pytest.approx(7e-3)
    assert ModelSettings(timestep=1e-4).contact_time() == pytest.approx(7e-3)
    assert ModelSettings(contact_timeconst=0.02).contact_time() == 0.02
    with pytest.raises(ParameterError, match=r"contact_timeconst: got 0.0009"):
        ModelSettings(contact_timeconst=0.0009)  # under 4 steps of 0.25 ms
    model = models["paper24"].model
    for name in ("floor", "left_sole", "right_sole"):
        gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
        assert model.geom_solref[gid][0] == pytest.approx(settings.contact_time())


def test_a_fall_with_saturated_servos_names_the_joint():
    from qpgait.sim.cli import fall_head

    why = "trunk tilt 0.50 rad off the plan > 0.5 rad"
    base = {"upright": False, "fall_time_s": 1.36, "fall_reason": why}
    quiet = fall_head({**base, "torque_saturated_fraction": 0.009, "torque_limit_ratio_max_joint": "WAIST_P"})
    assert quiet == "FALLEN at t = 1.36 s (trunk tilt 0.50 rad off the plan > 0.5 rad)"
    loud = fall_head({**base, "torque_saturated_fraction": 0.99, "torque_limit_ratio_max_joint": "WAIST_P"})
    assert "on its effort limit 99 % of the time, the worst WAIST_P" in loud
    assert fall_head({"upright": True}) == "UPRIGHT"
    # saturated although the plan needs half the limits: the time step, not the plan
    sat = {**base, "torque_saturated_fraction": 0.36, "torque_limit_ratio_max_joint": "hip"}
    step = fall_head({**sat, "planned_torque_limit_ratio_max": 0.47})
    assert "the plan needs at most 0.47x the limits: try a shorter --timestep" in step
    plan = fall_head({**sat, "planned_torque_limit_ratio_max": 2.9})
    assert "--timestep" not in plan


def test_verdict_says_marginal_partial_and_whether_a_shorter_step_can_help():
    """From a physics review: an upright replay with servos on their limits says 'marginal'; the
    time-step advice is not given at a step already short; a run that stopped early says that only
    its solved knots were replayed."""
    from pathlib import Path

    from qpgait.sim.cli import fall_head, verdict_line

    sat = {"torque_saturated_fraction": 0.05, "torque_limit_ratio_max_joint": "left_ankle_pitch_joint",
           "torque_saturated_joint_fraction": 0.04, "joint_tracking_error_max_rad": 0.121,
           "planned_torque_limit_ratio_max": 0.5}  # fmt: skip
    marginal = fall_head({"upright": True, **sat, "timestep_s": 5e-4})
    assert marginal.startswith("UPRIGHT, marginal (a servo on its effort limit 5 % of the time")
    assert "left_ankle_pitch_joint (4 % for it)" in marginal and "121 mrad" in marginal
    assert "try a shorter --timestep" in marginal
    fallen_short = {"upright": False, "fall_time_s": 2.88, "fall_reason": "tilt", **sat,
                    "torque_saturated_fraction": 0.3, "timestep_s": 2e-4}  # fmt: skip
    assert "--timestep" not in fall_head(fallen_short)  # already short: the plan or the servos, not the step
    assert fall_head({"upright": True, "torque_saturated_fraction": 0.001}) == "UPRIGHT"
    m = {"upright": True, "robot": "paper24", "versions": {"mujoco": "x"}, "distance_ratio": 1.0,
         "distance_planned_m": [0.097, 0.0], "lateral_drift_m": 0.0, "tilt_max_rad": 0.01,
         "foot_slip_max_m": 0.0, "run_knots_solved": 96, "run_knots_planned": 506,
         "run_stopped": "strict: knot 95 failed"}  # fmt: skip
    line = verdict_line(m, Path("out"))
    assert "the run stopped after 96 of 506 knots (strict: knot 95 failed): only those were replayed" in line
    # the share walked to one decimal, as sim.json has it (0.9952 printed as 100 % beside 0.403 of 0.405 m)
    m.update(distance_ratio=0.9952, distance_planned_m=[0.405, 0.0])
    assert "walked 0.403 of 0.405 m (99.5 %)" in verdict_line(m, Path("out"))
