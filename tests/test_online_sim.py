"""The online walker in the loop with MuJoCo (``qpgait simulate --online``): the per-tick
feedforward equals the offline inverse dynamics of the same motion, paper24 walks, turns and stops
upright and at rest, Talos walks and stops, the CLI's files and exit statuses.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.heavy  # MuJoCo: skipped by default, run with QPGAIT_FULL=1 (.ci/run)


mujoco = pytest.importorskip("mujoco", reason='qpgait simulate needs MuJoCo (pip install "qpgait[sim]")')

from qpgait.cli import main  # noqa: E402
from qpgait.online import Walker  # noqa: E402
from qpgait.online.commands import parse_commands  # noqa: E402
from qpgait.online.sim import OnlineSimSettings, TickFeedforward, simulate_online  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"
EXAMPLES = ROOT / "examples" / "online"

WALK_TURN_STOP = parse_commands(
    {
        "events": [
            {"t": 0.0, "start": True, "vx": 0.09},
            {"t": 2.0, "vx": 0.05, "yaw_rate": 0.29},
            {"t": 3.6, "stop": True},
        ]
    }
)


@pytest.fixture(scope="module")
def paper24_turn():
    from qpgait.online.sim import write_online_outputs  # noqa: F401 - import checked here too

    return simulate_online(SCENARIOS / "paper24.yaml", WALK_TURN_STOP, OnlineSimSettings(hold=0.5))


def test_feedforward_matches_the_offline_inverse_dynamics():
    """On the walker's own ticks, the per-tick feedforward equals analyse_balance's torques of the
    same motion (whole_body_motion through the ticks), to 1 % of the effort limits (measured: 0.08 %)."""
    from qpgait.dynamics import analyse_balance, whole_body_motion

    walker, setup = Walker.from_scenario(SCENARIOS / "paper24.yaml")
    robot = setup.robot
    stance0 = walker._stance
    T0 = walker.plan.feet[stance0].T
    ff = TickFeedforward(robot, walker.dt, T0)
    _, _, tau_rest = ff.push(walker.q0, stance0)
    walker.command(0.09)
    walker.start()
    ticks, taus = [(0.0, walker.q0, stance0)], []
    for _ in range(500):  # 2.5 s: standing, the first steps
        o = walker.tick()
        ticks.append((o.t, o.q, o.stance))
        taus.append(ff.push(o.q, o.stance)[2])  # the previous tick's
    assert ff.jumps == 0
    times = np.array([t for t, _, _ in ticks])
    motion = whole_body_motion(
        robot, times, np.array([q for _, q, _ in ticks]), [s for _, _, s in ticks], T0, dt=walker.dt
    )
    report = analyse_balance(robot, motion, torques=True)
    limit = np.asarray(robot.model.effortLimit, dtype=float)
    # at rest: the static torques
    rest = whole_body_motion(robot, np.array([0.0, 0.1]), np.array([walker.q0] * 2), [stance0] * 2, T0)
    np.testing.assert_allclose(tau_rest, analyse_balance(robot, rest).tau[0], atol=1e-6 * limit.max())
    # moving: sample k of the motion is tick k; taus[j] is tick j (central differences of both)
    err = np.abs(np.array(taus[2:-3]) - report.tau[2 : len(taus) - 3]) / limit
    assert err.max() < 0.01, err.max()


def test_a_jump_of_the_reference_is_a_position_step():
    walker, setup = Walker.from_scenario(SCENARIOS / "paper24.yaml")
    stance = walker._stance
    ff = TickFeedforward(setup.robot, walker.dt, walker.plan.feet[stance].T, jump_acceleration=9.81)
    q = walker.q0.copy()
    _, _, tau_rest = ff.push(q, stance)
    knee = [i for i, n in enumerate(setup.robot.joint_names) if "knee" in n]
    q2 = q.copy()
    q2[knee] += 0.05  # the base moves by centimetres in one tick
    ff.push(q2, stance)
    _, qd, _ = ff.push(q2, stance)
    assert ff.jumps >= 1
    assert np.all(qd == 0.0)


def test_paper24_walks_turns_and_stops_upright(paper24_turn):
    m = paper24_turn.metrics
    o = m["online"]
    assert m["upright"], m["fall_reason"]
    assert o["at_rest_at_end"] and not o["stopped_by_fall"]
    assert o["steps"] >= 5
    assert o["reference_jumps"] == 0
    # the walker's footholds turned left and the simulated feet followed them
    assert m["heading_planned_rad"] > 0.3
    assert abs(m["heading_error_rad"]) < 0.02
    assert 0.95 < m["distance_ratio"] < 1.05
    assert abs(m["lateral_drift_m"]) < 0.01
    assert m["foot_slip_max_m"] < 0.003
    # and the commands: within about one step of turn and the plan's lead (a command reaches the
    # footsteps 0.18 s later, and acts in whole steps of 0.54 s), at the 0.29 rad/s commanded
    assert abs(o["heading_walked_rad"] - o["heading_commanded_rad"]) < 0.29 * (0.54 + 0.18) + 0.02
    # ends at rest: the last 0.3 s the base does not move
    t = paper24_turn.t
    tail = paper24_turn.p_world_base[t > t[-1] - 0.3]
    assert np.ptp(tail[:, :2], axis=0).max() < 1e-3
    # the cost is measured
    timing = o["timing"]
    for key in ("walker_tick", "feedforward_tick", "walker_plus_feedforward_tick", "physics_tick"):
        assert timing[key]["count"] > 100 and timing[key]["p50_s"] > 0
    assert m["settings"]["feedforward"] and m["settings"]["pipeline_ticks"] == 2


def test_outputs_as_the_offline_replay(paper24_turn, tmp_path):
    from qpgait.online.sim import write_online_outputs
    from qpgait.sim.outputs import BASE_COLUMNS

    paths = write_online_outputs(paper24_turn, tmp_path, figures=False)
    assert [p.name for p in paths] == ["sim.json", "sim.csv"]
    doc = json.loads((tmp_path / "sim.json").read_text())
    assert doc["status"] == "upright" and doc["online"]["steps"] >= 5
    header = (tmp_path / "sim.csv").read_text().splitlines()[0].split(",")
    assert header[: 1 + len(BASE_COLUMNS)] == ["time", *BASE_COLUMNS]


def test_talos_walks_and_stops_upright():
    script = parse_commands({"events": [{"t": 0.0, "start": True, "vx": 0.146}, {"t": 2.5, "stop": True}]})
    r = simulate_online(SCENARIOS / "talos_walk.yaml", script, OnlineSimSettings(settle=0.3, hold=0.3))
    m = r.metrics
    assert m["upright"], m["fall_reason"]
    assert m["online"]["at_rest_at_end"]
    # knots mode interpolates from the standing knots: no jump at the start (tick mode's first
    # tick jumps by the CoM target's pre-roll offset, which the replay's guard absorbs)
    assert m["online"]["reference_jumps"] == 0
    assert 0.95 < m["distance_ratio"] < 1.05
    assert m["foot_slip_max_m"] < 0.005
    assert m["torque_limit_ratio_max"] < 0.9


def test_g1_walks_upright_with_the_online_second_stage():
    """The G1's 60 mm-wide soles leave no room for the cart-table model's multibody ZMP error
    (about 15 mm rms): the walker learns it from its own knots (ZmpLearner) and the walk stands;
    the error it measures falls from the first steps to the last."""
    from qpgait.online import WalkerSettings

    script = parse_commands({"events": [{"t": 0.0, "start": True, "vx": 0.118}, {"t": 6.9, "stop": True}]})
    r = simulate_online(SCENARIOS / "g1_walk.yaml", script, OnlineSimSettings(settle=0.3, hold=0.5))
    m = r.metrics
    assert m["upright"], m["fall_reason"]
    assert m["distance_ratio"] > 0.95 and m["foot_slip_max_m"] < 0.005
    # the learner's measured error (walker alone, same commands): late steps well under the first
    walker, _ = Walker.from_scenario(SCENARIOS / "g1_walk.yaml", settings=WalkerSettings())
    learner, errors = walker.zmp_learner, []
    learn = learner.learn

    def record(p_mb, r, side, tau, yaw):
        errors.append((walker.t, float(np.linalg.norm(np.asarray(p_mb) - r))))
        learn(p_mb, r, side, tau, yaw)

    learner.learn = record
    from qpgait.online.commands import play

    play(walker, script, settle=0.3)
    e = np.array(errors)
    early = np.sqrt(np.mean(e[(e[:, 0] > 1.0) & (e[:, 0] < 3.0), 1] ** 2))
    late = np.sqrt(np.mean(e[(e[:, 0] > 5.0) & (e[:, 0] < 7.0), 1] ** 2))
    assert late < 0.5 * early, (early, late)


def test_g1_turns_upright_with_the_stabilizer():
    """The G1 turning 90° (the example command file, 0.26 rad per step) on its 60 mm soles: with
    the stabilizer's DCM feedback it stays upright and its feet follow the walker's footholds
    (open loop it tipped over its sole's edge in the seventh step; not asserted, a marginal case)."""
    r = simulate_online(SCENARIOS / "g1_walk.yaml", EXAMPLES / "g1_walk_turn_stop.yaml", OnlineSimSettings())
    m = r.metrics
    assert m["upright"], m["fall_reason"]
    assert m["distance_ratio"] > 0.95 and abs(m["heading_error_rad"]) < 0.05
    assert m["heading_planned_rad"] > 1.2 and m["foot_slip_max_m"] < 0.005
    stab = m["online"]["stabilizer"]
    assert stab["enabled"] and 0 < stab["shift_max_m"] <= stab["max_shift_m"] + 1e-12


def test_an_example_robot_walks_turns_and_stops_online():
    """iCub (drafted from its URDF by qpgait robot init, its root facing backwards): the default
    walker walks, turns and stops upright in MuJoCo."""
    events = [{"t": 0.0, "start": True, "vx": 0.08}, {"t": 2.7, "vx": 0.06, "yaw_rate": 0.15},
              {"t": 5.7, "stop": True}]  # fmt: skip
    script = parse_commands({"events": events})
    r = simulate_online(ROOT / "examples" / "scenarios" / "icub_walk.yaml", script,
                        OnlineSimSettings(settle=0.3, hold=0.3))  # fmt: skip
    m = r.metrics
    assert m["upright"], m["fall_reason"]
    assert m["online"]["at_rest_at_end"] and m["online"]["reference_jumps"] == 0
    assert m["distance_ratio"] > 0.95 and m["foot_slip_max_m"] < 0.005
    assert m["online"]["heading_walked_rad"] > 0.3


def test_cli(tmp_path, capsys):
    cmd = tmp_path / "cmd.yaml"
    cmd.write_text("events:\n  - {t: 0.0, start: true, vx: 0.09}\n  - {t: 1.2, stop: true}\n")
    out = tmp_path / "out"
    args = ["simulate", "--online", str(SCENARIOS / "paper24.yaml"), "--commands", str(cmd)]
    assert main([*args, "--out", str(out), "--no-figures", "--settle", "0.2", "--hold", "0.3"]) == 0
    line = capsys.readouterr().out
    assert line.startswith("UPRIGHT: paper24 online in MuJoCo") and "per tick" in line
    assert (out / "sim.json").is_file() and (out / "sim.csv").is_file()
    stab = json.loads((out / "sim.json").read_text())["online"]["stabilizer"]
    assert stab["enabled"] and stab["shift_rms_m"] > 0
    # open loop on request
    assert main([*args, "--out", str(out), "--no-figures", "--settle", "0.2", "--hold", "0.3",
                 "--no-stabilizer"]) == 0  # fmt: skip
    capsys.readouterr()
    assert json.loads((out / "sim.json").read_text())["online"]["stabilizer"]["enabled"] is False
    # bad input: one line, exit 2
    for bad in (
        ["simulate", "--online", str(SCENARIOS / "paper24.yaml")],  # no --commands
        ["simulate", str(tmp_path), "--commands", str(cmd)],  # --commands without --online
        ["simulate", str(tmp_path), "--no-stabilizer"],  # (an --online option)
        ["simulate", "--online", str(tmp_path / "nope.yaml"), "--commands", str(cmd)],
        ["simulate", "--online", str(SCENARIOS / "paper24.yaml"), "--commands", str(tmp_path / "x.yaml")],
    ):
        assert main([*bad, "--out", str(tmp_path / "bad")]) == 2
        err = capsys.readouterr().err
        assert err.startswith("qpgait: error:") and err.count("\n") == 1


def test_example_command_files_parse():
    from qpgait.online.commands import load_commands

    for path in sorted(EXAMPLES.glob("*.yaml")):
        script = load_commands(path)
        assert script.events[0].start and script.events[-1].stop
