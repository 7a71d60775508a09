"""The online walker (qpgait.online): offline reproduction, commands, stop at rest, continuity, CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from qpgait.errors import InputError
from qpgait.gait import Foothold
from qpgait.kinematics import world_state
from qpgait.online import Walker, WalkerSettings
from qpgait.online.commands import load_commands, parse_commands, play

SCENARIO = "scenarios/paper24.yaml"


@pytest.fixture(scope="module", params=["tick", "knots"])
def offline_walk(request):
    """A 3-step constant-command walk (each mode) and the scenario's offline plan of the same 3
    steps (its first preview stage: the walker's ZMP learning is off). Smooth swing timing: the
    default clearance swing rises 5 mm in 32 ms, which the knots mode's 45 ms knots interpolate
    only to ~1 mm at the sole (tick mode follows it to the tolerance)."""
    from qpgait.scenario import load_scenario, prepare_run

    settings = WalkerSettings(mode=request.param, zmp_learning=False)
    scenario = load_scenario(SCENARIO)
    smooth = scenario.gait.model_copy(update={"swing_timing": "smooth"})
    scenario = scenario.model_copy(update={"gait": smooth})
    walker, setup = Walker.from_scenario(scenario, settings=settings)
    p = setup.plan.footsteps.params
    walker.command(p.step_length / p.step_period)
    walker.start()
    walker.stop(after_steps=3)
    out = []
    while walker.walking or walker.t < 1.0:
        out.append(walker.tick())
    offline = prepare_run(scenario, max_steps=3).plan
    return walker, setup, out, offline


def test_constant_command_reproduces_the_offline_plan(offline_walk):
    walker, setup, out, plan = offline_walk
    steps = [s for _, s in walker.log_steps]
    assert len(steps) == len(plan.footsteps.steps) == 3
    for a, b in zip(steps, plan.footsteps.steps):
        assert a.swing == b.swing and abs(a.t_start - b.t_start) < 1e-9
        assert np.allclose(
            [a.swing_to.x, a.swing_to.y, a.swing_to.yaw],
            [b.swing_to.x, b.swing_to.y, b.swing_to.yaw],
            atol=1e-12,
        )
    # tick mode solves every period to the tolerance; knots mode interpolates 45 ms knots (each
    # solved to it) with fourth-order tangents, whose chord error adds up to ~0.1 mm at the sole
    bound = setup.settings.tolerance_m * (1.0 if walker.settings.mode == "tick" else 1.5)
    checked, sole = 0, []
    for knot in plan:
        i = int(round(knot.time / walker.dt)) - 1
        if i < 0 or abs(out[i].t - knot.time) > 1e-9:
            continue
        ws = world_state(setup.robot, out[i].q, knot.stance, knot.T_world_stance)
        assert np.linalg.norm(ws.p_world_com - knot.p_world_com) < bound
        sole.append(np.linalg.norm(ws.T_world_swing[:3, 3] - knot.T_world_swing[:3, 3]))
        checked += 1
    assert checked > 0.9 * len(plan)
    assert max(sole) < bound and np.percentile(sole, 95) < setup.settings.tolerance_m


def test_targets_equal_offline_knots():
    """The walker's targets at the knot times are the offline knots' (re-expressed from the
    actual stance foot, as the knot loop does: off by the IK residual at the support switch).
    Tick mode: its targets are those of the output's time."""
    from qpgait.scenario import load_scenario, prepare_run

    walker, setup = Walker.from_scenario(SCENARIO, settings=WalkerSettings(mode="tick"))
    p = setup.plan.footsteps.params
    walker.command(p.step_length / p.step_period)
    walker.start()
    walker.stop(after_steps=2)
    plan = prepare_run(load_scenario(SCENARIO), max_steps=2).plan
    times = {round(k.time / walker.dt): k for k in plan}
    worst_com = worst_swing = fade = 0.0
    while walker.walking:
        o = walker.tick()
        k = times.get(round(o.t / walker.dt))
        if k is not None and walker.ik.stance == k.stance:
            tg = walker.last_targets
            if o.t < walker.FADE_IN_S:  # the start's fade-in from rest into the pre-roll
                fade = max(fade, np.abs(tg.p_world_com - k.p_world_com).max())
                continue
            worst_com = max(worst_com, np.abs(tg.p_world_com - k.p_world_com).max())
            worst_swing = max(worst_swing, np.abs(tg.T_world_swing - k.T_world_swing).max())
    assert worst_com < 1e-5 and worst_swing < 1e-5
    assert fade < 1e-3  # (paper24's pre-roll offset: 0.05 mm)


def _midline(step, width: float) -> tuple[np.ndarray, float]:
    """Midline point and heading after a regular step (its landing minus half the width sideways)."""
    f = step.swing_to
    sign = 1.0 if f.side == "left" else -1.0
    return np.array([f.x, f.y]) - sign * (width / 2) * np.array([-math.sin(f.yaw), math.cos(f.yaw)]), f.yaw


def test_commands_followed_limits_kept_and_rest_at_the_end():
    walker, setup = Walker.from_scenario(SCENARIO)
    robot = setup.robot
    p = walker.params
    T = p.step_period
    events = [
        (0.0, (0.06, 0.0, 0.0), "start"),
        (2.5, (0.1, 0.0, 0.0), None),
        (4.0, (0.08, 0.0, 0.3), None),
        (5.5, (-0.06, 0.0, 0.0), None),
        (7.0, None, "stop"),
    ]
    script = parse_commands(
        [
            dict(
                t=t,
                **({} if v is None else dict(vx=v[0], vy=v[1], yaw_rate=v[2])),
                **({} if e is None else {e: True}),
            )
            for t, v, e in events
        ]
    )
    out = play(walker, script, settle=0.3)
    q = np.array([o.q for o in out])
    qd = np.array([o.qd for o in out])
    assert max(o.error_m for o in out) <= walker.settings.tolerance_m
    assert np.all(q >= robot.q_min - 1e-9) and np.all(q <= robot.q_max + 1e-9)
    v_max = walker.settings.velocity_limits
    assert v_max is not None and np.all(np.abs(qd) <= v_max * (1 + 1e-6))
    # footsteps: each regular step's chord is the command in force before it started (a command
    # reaches the footsteps within one step: the next step to start is replanned with it)
    steps = [s for _, s in walker.log_steps]
    lead = walker.lead_s  # (the plan runs this far ahead of the output)
    cmd_at = lambda t: [v for te, v, _ in events if v is not None and te + lead < t - 1e-9][-1]  # noqa: E731
    for prev, step in zip(steps[1:-2], steps[2:-1]):
        (m0, th0), (m1, th1) = _midline(prev, p.step_width), _midline(step, p.step_width)
        vx, vy, w = cmd_at(step.t_start)
        psi = th1 - th0
        a = th0 + psi / 2
        chord = np.array([[math.cos(a), math.sin(a)], [-math.sin(a), math.cos(a)]]) @ (m1 - m0)
        assert np.allclose([chord[0], chord[1], psi], [vx * T, vy * T, w * T], atol=1e-9), step
    # the last step brings the feet alongside; the walk ends at rest in double support
    last = steps[-1]
    _, y_rel, yaw_rel = last.swing_to.in_frame_of(last.stance_foot)
    assert abs(abs(y_rel) - p.step_width) < 1e-9 and abs(yaw_rel) < 1e-9
    assert out[-1].phase == "stand" and not walker.walking
    assert np.abs(qd[-10:]).max() < 0.02
    com_v = np.linalg.norm(walker.pv.state()[1])
    assert com_v < 5e-3


def test_velocity_and_acceleration_continuous_across_command_changes():
    walker, _ = Walker.from_scenario(SCENARIO)
    walker.command(0.05)
    walker.start()
    out = [walker.tick() for _ in range(700)]  # 3.5 s: into the second step
    change = len(out)
    walker.command(0.12, 0.0, 0.25)  # speed up and turn mid-step
    out += [walker.tick() for _ in range(200)]
    walker.command(-0.05)  # reverse
    out += [walker.tick() for _ in range(200)]
    qd = np.array([o.qd for o in out])
    dqd = np.abs(np.diff(qd, axis=0)).max(axis=1)  # per-tick velocity change [rad/s]
    ddqd = np.abs(np.diff(qd, n=2, axis=0)).max(axis=1)
    before = slice(change - 150, change - 2)
    for c in (change, change + 200):
        around = slice(c - 2, c + 4)
        assert dqd[around].max() <= 2.0 * dqd[before].max() + 1e-3
        assert ddqd[around].max() <= 2.0 * ddqd[before].max() + 1e-3
    # the command is replanned at once (tick mode) or with the next knot's plan (knots mode)
    within = 1 if walker.settings.mode == "tick" else int(round(walker.knot_spacing / walker.dt))
    for c in (change, change + 200):
        assert any(o.replanned for o in out[c : c + within])


def test_stop_before_the_first_step_cancels_and_queue_is_used():
    walker, _ = Walker.from_scenario(SCENARIO)
    walker.start()
    [walker.tick() for _ in range(40)]
    walker.stop()
    [walker.tick() for _ in range(5)]
    assert not walker.walking and walker.log_steps == []
    # a queued foothold is the first step's landing
    walker2, _ = Walker.from_scenario(SCENARIO)
    right = walker2.plan.feet["right"]
    target = Foothold("right", right.x + 0.03, right.y - 0.01, 0.05)
    walker2.queue([target])
    walker2.start()
    walker2.stop(after_steps=2)
    while walker2.walking:
        walker2.tick()
    assert walker2.log_steps[0][1].swing_to == target


def test_knots_mode_interpolates_within_a_millimetre():
    walker, _ = Walker.from_scenario(SCENARIO, settings=WalkerSettings(mode="knots"))
    walker.command(-0.05)
    walker.start()
    walker.stop(after_steps=2)
    out = []
    while walker.walking:
        out.append(walker.tick())
    qd = np.array([o.qd for o in out])
    assert np.all(np.isfinite(qd)) and max(o.error_m for o in out if o.updates) <= 2e-4
    assert np.abs(np.diff(qd, axis=0)).max() < 1.0  # C¹ interpolation (largest at the start)


def test_command_files_and_bad_input(tmp_path):
    y = tmp_path / "c.yaml"
    y.write_text("duration: 2.0\nevents:\n  - {t: 0.0, start: true, vx: 0.1}\n  - {t: 1.0, yaw_rate: 0.2}\n")
    s = load_commands(y)
    assert s.duration == 2.0 and s.events[1].velocity == (0.1, 0.0, 0.2)
    c = tmp_path / "c.csv"
    c.write_text("t,vx,vy,yaw_rate,event\n0,0.1,0,0,start\n1.5,,,,stop\n")
    s = load_commands(c)
    assert s.events[0].start and s.events[1].stop and s.events[1].velocity is None
    for bad in (
        [{"t": 1.0}, {"t": 0.5}],
        [{"t": 0, "speed": 1}],
        [{"t": 0, "vx": "fast"}],
        [{"t": 0, "start": True, "stop": True}],
        [{"t": float("nan")}],
        {"events": []},
    ):
        with pytest.raises(InputError):
            parse_commands(bad)
    with pytest.raises(InputError):
        load_commands(tmp_path / "missing.yaml")
    with pytest.raises(InputError):
        Walker.from_scenario(SCENARIO, settings=WalkerSettings(dt=0.003))


def test_stream_cli(tmp_path, capsys):
    from qpgait.cli import main

    cmds = tmp_path / "c.yaml"
    cmds.write_text("events:\n  - {t: 0.0, start: true, vx: -0.05}\n  - {t: 1.3, stop: true}\n")
    out = tmp_path / "out"
    assert main(["stream", SCENARIO, "--commands", str(cmds), "--out", str(out), "--no-figures"]) == 0
    lat = json.loads((out / "latency.json").read_text())
    assert lat["tick"]["count"] > 100 and lat["replan"]["count"] >= 2 and lat["tick"]["p50_s"] > 0
    lines = (out / "stream.csv").read_text().splitlines()
    assert lines[0].startswith("t,phase,step,stance,error_m") and len(lines) == lat["tick"]["count"] + 1
    assert "ticks of 5.0 ms" in capsys.readouterr().out
    assert main(["stream", SCENARIO, "--commands", str(cmds), "--out", str(out), "--rate", "1"]) == 2
    assert main(["stream", SCENARIO, "--commands", str(tmp_path / "nope.yaml"), "--out", str(out)]) == 2


def test_stream_figure_colours_and_units(tmp_path, monkeypatch):
    """stream.png: left footholds blue and right red as in every qpgait figure, the CoM in neither
    colour, the tick time in µs with the replanning ticks marked."""
    import matplotlib
    import matplotlib.pyplot as plt
    from matplotlib.colors import to_hex

    from qpgait.cli import main
    from qpgait.gait.figures import SIDE_COLORS

    drawn = []
    close = plt.close
    monkeypatch.setattr(plt, "close", lambda fig=None: (drawn.append(fig), close(fig)))
    cmds = tmp_path / "c.yaml"
    cmds.write_text("events:\n  - {t: 0.0, start: true, vx: -0.05}\n  - {t: 1.3, stop: true}\n")
    assert main(["stream", SCENARIO, "--commands", str(cmds), "--out", str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "stream.png").is_file()
    (fig,) = [f for f in drawn if isinstance(f, matplotlib.figure.Figure)]
    top, ticks = fig.axes
    colours = {line.get_label(): to_hex(line.get_color()) for line in top.get_lines()}
    for side in ("left", "right"):
        assert colours[f"{side} footholds"] == SIDE_COLORS[side]
    assert colours["CoM target"] not in SIDE_COLORS.values()
    assert ticks.get_ylabel() == "tick wall time [µs]"
    assert any(line.get_label().startswith("replanning ticks (") for line in ticks.get_lines())


def test_docs_paper24_stream_figures(tmp_path, capsys):
    """docs/online.md's paper24 stream: its tick and replan counts, and why its raw p99 is a
    replan's time (the replans are nearly 1 % of the ticks)."""
    import re
    from pathlib import Path

    from qpgait.cli import main

    text = (Path(__file__).resolve().parents[1] / "docs" / "online.md").read_text()
    found = re.search(r"\((\d+) ticks, (\d+) steps, (\d+) replans\)", text)
    ticks, steps, replans = map(int, found.groups())
    cmds = "examples/online/paper24_walk_turn_stop.yaml"
    out = tmp_path / "s"
    assert main(["stream", SCENARIO, "--commands", cmds, "--out", str(out), "--no-figures"]) == 0
    lat = json.loads((out / "latency.json").read_text())
    assert (lat["tick"]["count"], lat["replan"]["count"]) == (ticks, replans)
    assert f", {steps} steps;" in capsys.readouterr().out
    assert 0.008 < replans / ticks < 0.01  # nearly all of the slowest 1 %


@pytest.mark.parametrize("mode", ["knots", "tick"])
def test_smooth_start_from_rest(mode):
    """The standing posture is the IK's own solution (the first period does not step by a
    residual), and the CoM target fades from rest into the pre-rolled preview: the start's joint
    accelerations are no larger than the walk's."""
    walker, _ = Walker.from_scenario("scenarios/talos_walk.yaml", settings=WalkerSettings(mode=mode))
    walker.command(0.1)
    walker.start()
    q_prev, out = walker.q0, []
    for _ in range(700):  # 3.5 s: the start, the first step and part of the second
        out.append(walker.tick())
    first = np.abs(out[0].q - q_prev).max()
    assert first < 1e-5  # [rad] in 5 ms: no step at the first period
    q = np.array([walker.q0, *[o.q for o in out]])
    acc = np.abs(np.diff(q, n=2, axis=0)).max(axis=1) / walker.dt**2  # [rad/s²]
    start, walk = acc[: int(0.5 / walker.dt)].max(), acc[int(1.5 / walker.dt) :].max()
    assert start <= walk


def test_knots_mode_spreads_each_knot_over_its_periods():
    """Time slicing: after the start, a tick carries at most one slice of knot work, except the
    rare tick that finishes a late knot (one that took a second update); and the work that comes
    once per step (the next swing spline, its samples) is built with the replan, not in a slice."""
    walker, _setup = Walker.from_scenario("scenarios/talos_walk.yaml")
    worked: list[int] = []
    stage, replan, swing_plan = walker._stage, walker._replan, walker._swing_plan
    in_replan = [False]
    outside = []

    def counting_stage(job, s):
        code = stage(job, s)
        if code:
            worked[-1] += 1
        return code

    def flagged_replan(t):
        in_replan[0] = True
        try:
            replan(t)
        finally:
            in_replan[0] = False

    def watched_swing_plan(step):
        key = (step.index, step.t_start, step.swing_to)
        if key not in walker._swing_plans and not in_replan[0]:
            outside.append(key)
        return swing_plan(step)

    walker.command(0.1)
    walker.start()  # (builds the first step's swing: part of the start's replan)
    walker._stage, walker._replan, walker._swing_plan = counting_stage, flagged_replan, watched_swing_plan
    walker.stop(after_steps=4)
    while walker.walking or walker.t < 1.0:
        worked.append(0)
        walker.tick()
    after_start = worked[1:]  # the first tick solves the first knots at once
    busy = sum(1 for n in after_start if n > 1)
    assert max(after_start) <= 3
    assert busy <= 0.01 * len(after_start), busy
    assert sum(1 for n in after_start if n == 1) >= 0.8 * len(after_start)  # eight of nine periods
    assert outside == []


def test_the_learned_zmp_correction_covers_the_closing_step():
    """Once the ZMP learner has observations, the preview's reference is corrected on every step
    to come — the closing step of a stop too (it is not learned from, but corrected)."""
    walker, _setup = Walker.from_scenario("scenarios/g1_walk.yaml")
    walker.command(0.118)
    walker.start()
    while walker.t < 4.0:
        walker.tick()
    walker.stop()
    closing = None
    while walker.walking and closing is None:
        walker.tick()
        closing = next((p.step for p in walker.plan.planned if p.closing), None)
    assert closing is not None and walker.zmp_learner.observations > 0
    walker._refresh_reference(walker._k)
    times = (walker._ref_k0 + np.arange(len(walker._ref))) * walker.dt_p
    inside = (times > closing.t_start) & (times < closing.t_end)
    assert inside.any()
    assert np.abs(walker._ref - walker._ref_raw)[inside].max() > 1e-4


def test_default_command_limits_scale_with_the_leg():
    """A command beyond the robot (0.3 m steps on paper24's 0.28 m leg) is clamped to a quarter of
    its leg per step by default, so the walker's IK keeps up (a review found 31 mm IK errors and a
    fall on paper24 with the former fixed 0.3 m)."""
    from qpgait.online import CommandLimits
    from qpgait.online.cli import ik_miss

    for name in ("scenarios/paper24.yaml", "scenarios/g1_walk.yaml"):
        walker, setup = Walker.from_scenario(name)
        limits = walker.plan.limits
        assert limits.step_length == pytest.approx(0.25 * setup.robot.leg_length)
        assert limits == CommandLimits.for_robot(setup.robot.leg_length, walker.params.step_width)
    walker, setup = Walker.from_scenario("scenarios/paper24.yaml")
    script = parse_commands({"events": [{"t": 0.0, "start": True, "vx": 0.4}, {"t": 3.0, "stop": True}]}, "c")
    outputs = play(walker, script)
    worst = max(o.error_m for o in outputs if math.isfinite(o.error_m))
    assert worst < 5 * walker.settings.tolerance_m
    assert ik_miss({"ik_error_max_m": worst, "ik_tolerance_m": walker.settings.tolerance_m}) == ""
    assert "missed its targets by up to 31.0 mm" in ik_miss({"ik_error_max_m": 0.031, "ik_tolerance_m": 2e-4})


def test_commanded_heading_stops_at_a_stop():
    """The commands' integral (what a simulated walk is compared with) ends at a stop, whatever yaw
    rate was commanded before it."""
    from qpgait.online.sim import _command_displacement

    walker, _ = Walker.from_scenario(SCENARIO)
    script = parse_commands({"events": [{"t": 0.0, "start": True, "vx": 0.1, "yaw_rate": 0.2},
                                        {"t": 2.0, "stop": True}]}, "c")  # fmt: skip
    _, yaw = _command_displacement(script, walker, 0.0, 5.0)
    assert yaw == pytest.approx(0.4, abs=1e-9)


@pytest.mark.parametrize("converge", [True, False])
def test_the_walker_and_the_knot_loop_judge_masked_and_frame_tasks_alike(converge):
    """One convergence check: with a frame task in the stack (qpgait's solver then measures
    through ``measure()``'s dictionary), the walker's check ignores the swing foot's masked-out
    row, checks the frame task exactly when it is marked ``converge``, and gives the knot loop's
    verdict and error on the same posture and targets."""
    from qpgait.ik.convergence import ConvergenceCheck
    from qpgait.ik.stack import parse_task_stack
    from qpgait.scenario import load_scenario, prepare_run
    from qpgait.walk import WalkSettings
    from qpgait.walk.loop import _solve_knot
    from qpgait.walk.records import KnotRecord

    setup = prepare_run(load_scenario(SCENARIO))
    doc = setup.stack.model_dump(exclude={"name"})
    doc["tasks"]["swing_foot"]["mask"] = [0, 1, 3, 4, 5]  # z of the swing foot not controlled
    doc["frames"] = {"elbow": {"frame": "l_forearm", "type": "position", "weight": 1e-9, "mask": [2],
                               "converge": converge}}  # fmt: skip
    stack = parse_task_stack(doc)
    walker = Walker(setup.robot, stack, setup.plan.footsteps.params, setup.preview,
                    com_offset=setup.com_offset, settings=WalkerSettings(zmp_learning=False))  # fmt: skip
    base = walker.targets_at(0.0)[0]
    T_swing = base.T_world_swing.copy()
    T_swing[2, 3] += 0.05  # 50 mm off in the masked row only
    elbow = walker.ik.configuration().frame_pose("l_forearm")[:3, 3]
    near = base.replace(T_world_swing=T_swing, frames={"elbow": elbow + [0.0, 0.0, 1e-5]})
    far = base.replace(T_world_swing=T_swing, frames={"elbow": elbow + [0.0, 0.0, 0.02]})
    assert walker.ik.error_norms(near) is None  # the measure() path
    ok_near, worst_near = walker._check(near)
    assert ok_near and worst_near < 1e-4  # neither the masked 50 mm nor a 10 µm elbow fails
    ok_far, worst_far = walker._check(far)
    assert ok_far is (not converge)  # a 20 mm elbow (weight ~0: no update removes it)
    assert worst_far == pytest.approx(0.02 if converge else worst_near, rel=1e-6, abs=1e-12)
    # the knot loop, on the walker's solver at the same posture: one update, then both judge
    for targets in (near, far):
        rec = KnotRecord(index=0, step=0, knot_in_step=0, time=0.0, stance=walker._stance, stationary=True)
        settings = WalkSettings(max_updates_per_knot=1, tolerance_m=walker.settings.tolerance_m)
        checker = ConvergenceCheck.for_solver(  # as walk() builds its check
            walker.ik, stack, settings.tolerance_m, settings.tolerance_m / setup.robot.leg_length
        )
        _solve_knot(walker.ik, targets, checker, settings, rec)
        ok, worst = walker._check(targets)
        assert ok is rec.converged and worst == pytest.approx(rec.error_history[-1], rel=1e-12, abs=1e-15)
