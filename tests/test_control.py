"""The closed-loop controller (qpgait.control): the ankle strategy's signs and saturation, the
leg odometry, the step adjustment's prediction and reach, the walker's landing retarget, and
pushes recovered in MuJoCo by a step that the ankle strategy alone does not survive."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from qpgait.control.estimator import MeasuredState, StateEstimator
from qpgait.control.stabilizer import (
    BalanceReference,
    Contact,
    DcmStabilizer,
    StabilizerSettings,
    clamp_to_polygon,
)
from qpgait.control.step_adjust import (
    StepReach,
    adjusted_landing,
    clamp_to_reach,
    excess,
    keep_direction,
    landing_correction,
    predict_error,
    still_diverging,
)
from qpgait.gait import Foothold

MASS, G, Z = 30.0, 9.81, 0.6
SOLE = (0.2, 0.1)  # length, width [m]


def _single_support(J=None):
    J = np.eye(6, 8) if J is None else J
    c = Contact("left", J, 1.0, np.array([0.0, 0.1, 0.0]), 0.0)
    return BalanceReference(np.array([0.0, 0.1, Z]), np.zeros(3), (c,))


def test_a_dcm_ahead_of_the_sole_moves_the_zmp_forward():
    """A measured DCM ahead of (and left of) the reference's: the ZMP shifts ahead (and left) by
    k times the error, by the ground's moment about y negative (pitching the body back)."""
    ref = _single_support()
    stab = DcmStabilizer(MASS, G, StabilizerSettings(dcm_gain=3.0, max_shift=1.0), {"left": SOLE})
    feet = {"left": ref.contacts[0].p_world_foot}
    omega = math.sqrt(G / Z)
    v = np.array([0.002, 0.0, 0.0]) * omega
    tau = stab.torques(ref, ref.p_world_com + [0.004, 0.002, 0.0], v, feet)
    np.testing.assert_allclose(stab.last_error, [0.006, 0.002], atol=1e-12)
    np.testing.assert_allclose(stab.last_shift, [0.018, 0.006], atol=1e-12)
    assert not stab.saturated[-1] and np.abs(stab.last_excess).max() < 1e-12
    # −Jᵀ Δλ with J the identity on the first 6 joints: the moment's y component is −m g Δp_x
    assert tau[4] == pytest.approx(MASS * G * 0.018) and tau[3] == pytest.approx(-MASS * G * 0.006)
    # and behind: the other way
    stab.torques(ref, ref.p_world_com - [0.004, 0.0, 0.0], np.zeros(3), feet)
    assert stab.last_shift[0] == pytest.approx(-0.012)


def test_the_zmp_saturates_at_the_sole_edge():
    """A large error: the desired ZMP stops at the sole's edge shrunk by the margin, and the rest
    is the excess (what the ankle cannot do); without the soles only max_shift bounds it."""
    ref = _single_support()
    feet = {"left": ref.contacts[0].p_world_foot}
    settings = StabilizerSettings(dcm_gain=4.0, max_shift=1.0, edge_margin=0.2)
    stab = DcmStabilizer(MASS, G, settings, {"left": SOLE})
    stab.torques(ref, ref.p_world_com + [0.1, 0.0, 0.0], np.zeros(3), feet)
    assert stab.last_shift[0] == pytest.approx(0.5 * 0.2 * 0.8)  # 80 mm: the edge, margin off
    assert stab.last_shift[1] == pytest.approx(0.0, abs=1e-12)
    assert stab.last_excess[0] == pytest.approx(0.4 - 0.08) and stab.saturated[-1]
    stab.torques(ref, ref.p_world_com + [0.0, -0.1, 0.0], np.zeros(3), feet)
    assert stab.last_shift[1] == pytest.approx(-0.5 * 0.1 * 0.8)
    free = DcmStabilizer(MASS, G, settings)
    free.torques(ref, ref.p_world_com + [0.1, 0.0, 0.0], np.zeros(3), feet)
    assert free.last_shift[0] == pytest.approx(0.4)


def test_clamp_to_polygon():
    square = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])
    np.testing.assert_allclose(clamp_to_polygon(np.array([0.3, -0.2]), square), [0.3, -0.2])
    np.testing.assert_allclose(clamp_to_polygon(np.array([3.0, 0.5]), square), [1.0, 0.5])
    np.testing.assert_allclose(clamp_to_polygon(np.array([3.0, 3.0]), square), [1.0, 1.0])


def test_the_ankle_strategy_bound_in_the_prediction():
    """Within the ZMP bound the error dies out; beyond it, it grows as d + (e − d) e^{ωτ}; the
    landing correction is zero inside and continuous at the bound, with the error's sign."""
    omega, k, lo, hi = 4.0, 4.0, np.array([-0.05, -0.03]), np.array([0.05, 0.03])
    small = predict_error(np.array([0.01, -0.005]), omega, 0.3, k, lo, hi)
    assert np.all(np.abs(small) < np.array([0.01, 0.005]))
    mid = predict_error(np.array([0.03, 0.0]), omega, 2.0, k, lo, hi)  # saturated, still captured
    assert 0 < mid[0] < 0.03
    big = predict_error(np.array([0.06, -0.04]), omega, 0.3, k, lo, hi)
    np.testing.assert_allclose(big, [0.05 + 0.01 * math.exp(1.2), -0.03 - 0.01 * math.exp(1.2)])
    assert np.all(landing_correction(np.array([0.049, -0.029]), omega, 0.3, lo, hi) == 0)
    step = landing_correction(np.array([0.0501, -0.04]), omega, 0.3, lo, hi)
    assert 0 < step[0] < 1e-3 and step[1] == pytest.approx(-0.01 * math.exp(1.2))


def test_step_adjustment_moves_the_foothold_toward_the_error_within_reach():
    reach = StepReach.for_robot(leg_length=0.8, step_width=0.2)
    stance = Foothold("left", 0.0, 0.1, 0.3)
    c, s = math.cos(0.3), math.sin(0.3)
    landing = Foothold("right", 0.2 * c + 0.2 * s, 0.1 + 0.2 * s - 0.2 * c, 0.3)  # 0.2 ahead, 0.2 right
    moved = adjusted_landing(landing, stance, np.array([0.03, -0.02]), reach)
    assert moved.x - landing.x == pytest.approx(0.03) and moved.y - landing.y == pytest.approx(-0.02)
    far = adjusted_landing(landing, stance, np.array([1.0, 0.0]), reach)
    x, y, _ = far.in_frame_of(stance)
    assert x == pytest.approx(reach.forward) and reach.min_width <= -y <= reach.max_width
    assert far.x > landing.x  # still toward the error
    # never across the stance foot
    cross = clamp_to_reach(Foothold("right", 0.0, 0.3, 0.0), Foothold("left", 0.0, 0.1, 0.0), reach)
    assert cross.y == pytest.approx(0.1 - reach.min_width)
    wide = clamp_to_reach(Foothold("left", 0.0, 2.0, 0.0), Foothold("right", 0.0, -0.1, 0.0), reach)
    assert wide.y == pytest.approx(-0.1 + reach.max_width)


def test_leg_odometry_gives_the_com_velocity_of_a_fixed_foot(paper24):
    """The estimator's CoM velocity is the CoM's rate of change with the stance foot held still
    (finite differences of the free-flyer model, base placed from that foot)."""
    rng = np.random.default_rng(3)
    model = paper24.floating_model()
    data = model.createData()
    foot = model.getFrameId(paper24.frames["left_foot"])
    quat = pin.Quaternion(pin.rpy.rpyToMatrix(0.05, -0.08, 0.3))
    q = paper24.q_home.copy()
    qd = rng.normal(scale=0.3, size=q.size)
    omega = rng.normal(scale=0.2, size=3)
    est = StateEstimator(paper24, np.array([0.1, 0.2, 0.0]), "left", model=model)
    wxyz = np.array([quat.w, quat.x, quat.y, quat.z])
    state = MeasuredState(0.0, wxyz, omega, q, qd, {"left": 100.0, "right": 0.0})
    e = est.estimate(state)

    def com_with_foot_fixed(q_j, R):
        qf = np.concatenate([np.zeros(3), pin.Quaternion(R).coeffs(), q_j])
        pin.framesForwardKinematics(model, data, qf)
        return pin.centerOfMass(model, data, qf) - data.oMf[foot].translation

    h = 1e-6
    R0 = quat.matrix()
    dc = (com_with_foot_fixed(q + h * qd, R0 @ pin.exp3(h * omega)) - com_with_foot_fixed(q, R0)) / h
    np.testing.assert_allclose(e.v_world_com, dc, atol=1e-5)
    rel = e.p_world_com - e.p_world_feet["left"]
    np.testing.assert_allclose(rel, com_with_foot_fixed(q, R0), atol=1e-12)
    np.testing.assert_allclose(e.p_world_feet["left"], [0.1, 0.2, 0.0], atol=1e-12)
    # the other foot loaded: it becomes the stance, fixed where it was
    e2 = est.estimate(state._replace(force_z={"left": 10.0, "right": 90.0}))
    assert e2.stance == "right"
    np.testing.assert_allclose(e2.p_world_feet["right"], e.p_world_feet["right"], atol=1e-12)


def test_the_walker_retargets_the_landing_under_way():
    """In tick mode, mid swing: the swing sole's target ends on the new landing, moves without a
    jump, and the next steps are planned from it."""
    from qpgait.online import Walker, WalkerSettings

    walker, _ = Walker.from_scenario("scenarios/paper24.yaml", settings=WalkerSettings(mode="tick"))
    walker.command(vx=-0.09)
    walker.start()
    while True:
        walker.tick()
        step = walker.plan.planned[walker.plan.n_committed - 1].step if walker.plan.n_committed else None
        if step is not None and step.index == 1 and walker.t > step.t_liftoff + 0.1:
            break
    old = step.swing_to
    new = Foothold(old.side, old.x - 0.02, old.y + 0.01 * (1 if old.side == "left" else -1), old.yaw)
    assert walker.retarget_landing(new) == "current"
    assert walker.retarget_landing(Foothold(step.stance, 0.0, 0.0)) is None  # that foot stands
    swing = []
    while walker.t < step.t_touchdown + 0.05:
        walker.tick()
        swing.append((walker.t, walker.last_targets.T_world_swing[:2, 3].copy()))
    at_touchdown = min(swing, key=lambda s: abs(s[0] - step.t_touchdown))[1]
    np.testing.assert_allclose(at_touchdown, [new.x, new.y], atol=1e-3)
    jumps = np.linalg.norm(np.diff([p for _, p in swing], axis=0), axis=1)
    assert jumps.max() < 3e-3  # per 5 ms: no jump (the blend, C²)
    committed = [s for _, s in walker.log_steps if s.index == 1][0]
    assert committed.swing_to == new
    nxt = [p.step for p in walker.plan.planned if p.step.index == 2][0]
    assert nxt.stance_foot == new


def test_cli_bad_controller_options_are_one_line(tmp_path, capsys):
    from qpgait.cli import main

    cmd = tmp_path / "cmd.yaml"
    cmd.write_text("events:\n  - {t: 0.0, start: true, vx: 0.09}\n  - {t: 1.2, stop: true}\n")
    online = ["simulate", "--online", "scenarios/paper24.yaml", "--commands", str(cmd)]
    for bad in (
        [*online, "--push", "10,0"],  # no time
        [*online, "--push", "10,0,1,-0.1"],  # a negative duration
        [*online, "--push", "a,b,c"],
        [*online, "--controller", "step", "--no-stabilizer"],
        ["simulate", str(tmp_path), "--controller", "step"],  # an --online option
        ["simulate", str(tmp_path), "--push", "1,0,1"],
    ):
        assert main([*bad, "--out", str(tmp_path / "bad")]) == 2
        err = capsys.readouterr().err
        assert err.startswith("qpgait: error:") and err.count("\n") == 1


@pytest.mark.slow
def test_a_push_is_recovered_with_a_moved_landing_on_paper24():
    """paper24, a 20 N pelvis push for 0.1 s mid swing along the walk (−x), the largest the ankle
    strategy survives too (docs/control.md): the step adjustment moves the swing foot's landing
    along the push, within reach, and the walk goes on upright to its stop; 22.5 N, beyond the
    ankle's sole edge, still moves the landing the push's way (the ankle strategy alone falls)."""
    from qpgait.control.trial import run_walk
    from qpgait.online.sim import Push

    step = run_walk("scenarios/paper24.yaml", None, "step", Push((-20.0, 0.0, 0.0), 2.2, 0.1))
    assert step.survived and step.landings_moved >= 1
    _, dx, dy = step.moves[0]  # the first landing moved: along the push, within the reach
    assert -(0.35 * 0.281 + 0.05) - 1e-6 <= dx < -0.02 and abs(dy) < abs(dx)
    harder = run_walk("scenarios/paper24.yaml", None, "step", Push((-22.5, 0.0, 0.0), 2.2, 0.1))
    assert harder.moves[0][1] < -0.02


@pytest.mark.slow
def test_talos_recovers_a_push_by_a_step_that_it_does_not_survive_without():
    """Talos, 375 N on the pelvis for 0.1 s against the walk (−x) mid swing (docs/control.md: the
    ankle strategy survives 325 N, with the step adjustment 400 N): without the step adjustment
    it falls; with it the landing under way moves back, along the push (the size rule: the whole
    reach, 430 mm; with the growth test 120 mm), and it walks on to its stop."""
    from qpgait.control.trial import run_walk
    from qpgait.online.sim import Push

    push = Push((-375.0, 0.0, 0.0), 3.2, 0.1)
    ankle = run_walk("scenarios/talos_walk.yaml", None, "ankle", push)
    assert not ankle.survived
    step = run_walk("scenarios/talos_walk.yaml", None, "step", push)
    assert step.survived and step.landings_moved >= 1
    index, dx, dy = step.moves[0]
    assert index == 2 and -0.44 < dx < -0.05 and abs(dy) < 0.01  # the step under way at the push


class _Recording:
    """A plant that records what the online loop hands its hooks, around a benchmark plant."""

    def __init__(self, inner):
        self.inner, self.calls, self.commands, self.measured = inner, [], [], []
        self.sim = None

    def start(self, sim, data, floor_z):
        self.sim = sim
        self.calls.append("start")
        self.inner.start(sim, data, floor_z)

    def command(self, k, ctrl):
        out = self.inner.command(k, ctrl)
        self.commands.append((k, ctrl.copy(), out.copy()))
        return out

    def measure(self, k, state):
        out = self.inner.measure(k, state)
        self.measured.append((state, out))
        return out

    def before_step(self, k, t, data):
        self.inner.before_step(k, t, data)

    def stop(self, t):
        return t >= 0.3


@pytest.mark.heavy
def test_the_plant_hooks_take_effect_in_the_online_loop():
    """The benchmark's perturbations reach the online MuJoCo loop: the servo targets delayed by
    the latency, the friction in the model it steps, the IMU bias in what the controller reads,
    the stop hook ending the run."""
    from qpgait.control.trial import default_commands
    from qpgait.online import Walker
    from qpgait.online.sim import OnlineSimSettings, simulate_online
    from qpgait.robustness.perturb import Perturbation, PerturbedPlant, perturbed_model
    from qpgait.sim import build_sim_model

    scenario = "scenarios/paper24.yaml"
    sim = build_sim_model(Walker.from_scenario(scenario)[1].robot)
    p = Perturbation(seed=3, latency=0.004, friction=0.5, imu_bias=(0.01, 0.0))
    plant = _Recording(PerturbedPlant(p))
    slippery = perturbed_model(sim, p)
    result = simulate_online(scenario, default_commands(scenario, 2), OnlineSimSettings(), sim_model=slippery,
                             plant=plant)  # fmt: skip
    assert plant.calls == ["start"] and plant.sim.model is slippery.model
    assert plant.sim.model.geom_friction[plant.sim.floor_geom, 0] == 0.5
    assert result.t[-1] == pytest.approx(0.3, abs=0.01)  # stopped by the hook, settle from -0.5 s
    d = plant.inner.delay_steps
    assert d == 16
    ks = [k for k, _, _ in plant.commands]
    assert ks == list(range(len(ks)))  # every physics step, in order
    ins = np.array([c for _, c, _ in plant.commands])
    outs = np.array([o for _, _, o in plant.commands])
    assert np.allclose(outs[d:], ins[:-d]) and not np.allclose(outs[d:], ins[d:])
    assert len(plant.measured) >= 0.3 / 0.005  # every control period of the walk
    state, seen = plant.measured[-1]
    from qpgait.robustness.perturb import _rotation  # noqa: PLC0415

    def R(q):
        w, x, y, z = q
        return pin.Quaternion(w, x, y, z).toRotationMatrix()

    assert np.allclose(
        R(seen.quat_world_base), _rotation(np.array([1.0, 0, 0]), 0.01) @ R(state.quat_world_base)
    )
    assert np.array_equal(seen.q, state.q)  # no encoder noise asked


def test_a_landing_moves_only_on_an_excess_that_still_grows():
    """paper24 pushed to the right (docs/control.md): at the lift-off of step 5 the lateral error
    (57 → 49 mm over 25 ms, beyond the ankle's 21 mm) is shrinking — the ankle has turned it round
    — so no landing moves on it, though ``(e − d) exp(ω τ)`` says 0.3 m; one that grows at the
    model's rate does move; a sign change is not growth. A landing moved one way on an axis is
    never moved back past its planned place there."""
    omega, lo, hi = 5.91, np.array([-0.035, -0.021]), np.array([0.035, 0.021])
    x_before, x_now = excess(np.array([0.0, 0.0574]), lo, hi), excess(np.array([0.0, 0.0494]), lo, hi)
    assert landing_correction(np.array([0.0, 0.0494]), omega, 0.405, lo, hi)[1] > 0.25
    assert not still_diverging(x_before, x_now, 0.025, omega, 0.5).any()
    e0 = np.array([0.045, -0.03])
    grown = lo + (e0 - lo) * math.exp(omega * 0.03)
    grown[0] = hi[0] + (e0[0] - hi[0]) * math.exp(omega * 0.03)
    assert still_diverging(excess(e0, lo, hi), excess(grown, lo, hi), 0.03, omega, 0.5).all()
    slow = hi + (e0 - hi) * math.exp(0.3 * omega * 0.03)  # x: growing, but at 0.3 ω
    assert not still_diverging(excess(e0, lo, hi), excess(slow, lo, hi), 0.03, omega, 0.5)[0]
    flip = np.array([0.01, 0.0]), np.array([-0.02, 0.0])
    assert not still_diverging(*flip, 0.03, omega, 0.5).any()
    np.testing.assert_allclose(keep_direction(np.array([-0.03, 0.05]), np.array([0.02, 0.01])), [0.0, 0.05])
    np.testing.assert_allclose(keep_direction(np.array([-0.03, 0.05]), None), [-0.03, 0.05])


@pytest.mark.slow
def test_a_push_to_the_right_is_not_made_worse_by_the_step_adjustment():
    """The traced probe of docs/robustness.md: paper24 pushed to the right (−y) mid swing, 9.92 N
    for 0.1 s (0.2 m/s). The ankle strategy alone walks on; with the step adjustment acting on
    the extrapolated excess alone the landings swung from side to side (steps 4–6) and it fell
    (5.27 s); acting only on an excess that still grows it walks on, the landings moved at most
    once per step and never back past their planned place."""
    from qpgait.control.trial import run_walk
    from qpgait.online.sim import Push

    step = run_walk("scenarios/paper24.yaml", None, "step", Push((0.0, -9.92, 0.0), 2.89, 0.1))
    assert step.survived, step.fall_reason
    assert step.landings_moved <= 2
