"""Joint-compliance (sag) compensation (:mod:`qpgait.sim.compliance`, ``qpgait simulate
--compliance-compensation``): its sign and size, a standing robot's joints landing where planned
under their weight in MuJoCo, the option's CLI, and the G1's default walk standing open loop at
the stiffness bound with it (heavy)."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from qpgait.cli import main
from qpgait.errors import InputError
from qpgait.sim.compliance import compensated_targets


def test_compensation_adds_the_static_deflection():
    kp = np.array([100.0, 400.0, 50.0])
    q = np.array([0.1, -0.2, 0.0])
    tau = np.array([5.0, -8.0, 0.0])
    q_t = compensated_targets(q, tau, kp)
    np.testing.assert_allclose(q_t, [0.15, -0.22, 0.0])
    # the servo's torque at the planned posture is the planned torque
    np.testing.assert_allclose(kp * (q_t - q), tau)
    # per sample: (n, nq) rows, one stiffness per joint
    np.testing.assert_allclose(compensated_targets(np.tile(q, (4, 1)), np.tile(tau, (4, 1)), kp)[3], q_t)
    with pytest.raises(ValueError, match="kp"):
        compensated_targets(q, tau, np.array([100.0, 0.0, 50.0]))
    with pytest.raises(ValueError, match="shapes"):
        compensated_targets(q, tau[:2], kp)


def test_the_option_needs_the_feedforward_off(tmp_path, capsys):
    from qpgait.sim import SimSettings

    with pytest.raises(InputError, match="compliance_compensation"):
        SimSettings(compliance_compensation="static")  # feedforward on by default
    with pytest.raises(InputError, match="allowed: none, static"):
        SimSettings(feedforward=False, compliance_compensation="dynamic")
    on = SimSettings(feedforward=False, compliance_compensation="static")
    assert on.compliance_compensation == "static"
    pytest.importorskip("mujoco")
    run = str(tmp_path / "nowhere")  # the options are checked before the run is read
    assert main(["simulate", run, "--compliance-compensation"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--compliance-compensation" in err and "--no-feedforward" in err
    assert main(["simulate", run, "--online", "--compliance-compensation", "--no-feedforward"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not with --online" in err


def test_online_takes_the_stiffness_bound():
    from qpgait.online.sim_cli import _settings

    args = argparse.Namespace(
        timestep=None, stiffness_bound=200.0, no_feedforward=True, no_stabilizer=False, stabilizer=False,
        controller=None, mode=None, push=None, settle=None, hold=None,
    )  # fmt: skip
    assert _settings(args).model.stiffness_bound == 200.0
    rule = argparse.Namespace(**{**vars(args), "stiffness_bound": None})
    assert _settings(rule).model.stiffness_bound is None


@pytest.mark.heavy
def test_standing_joints_land_where_planned_under_their_weight(tmp_path):
    """paper24 standing at home on soft servos (the bound 200): without feedforward its loaded
    joints sag by τ / kp; with the static compensation they hold the planned posture."""
    pytest.importorskip("mujoco")
    from qpgait.sim import ModelSettings, SimSettings, build_sim_model, simulate_run
    from tests.conftest import robot_by_name
    from tests.test_sim import standing_run

    robot = robot_by_name("paper24")
    sim = build_sim_model(robot, ModelSettings(stiffness_bound=200.0))
    run = standing_run(tmp_path / "stand", "paper24", duration=1.0)
    errors = {}
    for mode in ("none", "static"):
        settings = SimSettings(settle=0.5, hold=0.2, feedforward=False, compliance_compensation=mode)
        r = simulate_run(run, settings, sim_model=sim)
        assert r.upright and r.metrics["settings"]["compliance_compensation"] == mode
        late = r.t > 0.5  # at steady state
        errors[mode] = np.abs(r.q[late] - r.q_ref[late]).max(axis=0)
        if mode == "none":  # the sag is the servo's torque over its stiffness, towards the load
            sag = (r.q_ref[late] - r.q[late]).mean(axis=0)
            np.testing.assert_allclose(sag, r.tau[late].mean(axis=0) / sim.gains.kp, atol=2e-4)
    loaded = errors["none"] > 2e-3
    assert loaded.sum() >= 4  # hips, knees, ankles carry the weight
    assert np.all(errors["static"][loaded] < 0.2 * errors["none"][loaded])
    assert errors["static"].max() < 1e-3


@pytest.mark.heavy  # (~30 s: the G1 plan and its 12 s replay at 0.25 ms)
def test_g1_default_walk_stands_open_loop_at_the_bound_with_compensation(tmp_path):
    """The G1's default walk, open loop, position servos only (kp <= 200 mass leg, kd = 20 ms kp,
    0.25 ms): it falls without the compensation (docs/simulate.md), and walks with it."""
    pytest.importorskip("mujoco")
    run = tmp_path / "g1"
    assert main(["run", "scenarios/g1_walk.yaml", "--out", str(run), "--no-figures"]) == 0
    out = tmp_path / "sim"
    argv = ["simulate", str(run), "--out", str(out), "--no-figures", "--no-feedforward"]
    argv += ["--stiffness-bound", "200", "--timestep", "0.00025", "--compliance-compensation"]
    assert main(argv) == 0
    m = json.loads((out / "sim.json").read_text())
    assert m["upright"] and m["distance_ratio"] >= 0.9
    assert abs(m["lateral_drift_m"]) < 0.03 and m["tilt_max_rad"] < 0.05
    assert m["stance_sole_off_floor_s"] < 0.05 and m["foot_slip_max_m"] < 0.005
    assert m["settings"]["compliance_compensation"] == "static" and not m["settings"]["feedforward"]


@pytest.mark.heavy
def test_online_replay_at_the_stiffness_bound(tmp_path, capsys):
    """``simulate --online --stiffness-bound 200``: the walker's stream on the bounded servos."""
    pytest.importorskip("mujoco")
    cmd = tmp_path / "cmd.yaml"
    cmd.write_text("events:\n  - {t: 0.0, start: true, vx: 0.09}\n  - {t: 1.2, stop: true}\n")
    out = tmp_path / "out"
    argv = ["simulate", "--online", "scenarios/paper24.yaml", "--commands", str(cmd), "--out", str(out)]
    assert main([*argv, "--no-figures", "--settle", "0.2", "--hold", "0.3", "--stiffness-bound", "200"]) == 0
    capsys.readouterr()
    m = json.loads((out / "sim.json").read_text())
    model = m["settings"]["model"]
    assert model["stiffness_bound"] == 200.0 and "stiffness_bound * mass" in model["servo"]["rule"]
    from qpgait.robot import load_robot

    robot = load_robot("paper24")
    cap = 200.0 * robot.mass * robot.leg_length
    kp, kd = model["servo"]["kp"], model["servo"]["kd"]
    assert max(kp.values()) == pytest.approx(cap)
    assert all(kd[j] == pytest.approx(0.02 * kp[j]) for j in kp)
    assert m["settings"]["compliance_compensation"] == "none"
