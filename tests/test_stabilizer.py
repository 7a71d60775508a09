"""The MuJoCo loop's balance stabilizer (qpgait.sim.stabilizer): DCM feedback through the
contact moments — its law, its limits, its frame (relative to the support), and the feedforward's
contacts it relies on."""

from __future__ import annotations

import numpy as np
import pytest

from qpgait.errors import InputError
from qpgait.sim.stabilizer import BalanceReference, Contact, DcmStabilizer, StabilizerSettings

MASS, G = 30.0, 9.81


def _reference(contacts):
    return BalanceReference(np.array([0.0, 0.0, 0.6]), np.zeros(3), tuple(contacts))


def _contact(side, J, share, xy):
    return Contact(side, J, share, np.array([xy[0], xy[1], 0.0]))


def test_law_signs_and_split_over_the_contacts():
    """A DCM ahead of and left of the reference asks for the ZMP ahead and left, k times the
    error: the ground's moment (m g Δp_y, −m g Δp_x) at each sole by its share, through −Jᵀ."""
    rng = np.random.default_rng(0)
    Ja, Jb = rng.normal(size=(6, 7)), rng.normal(size=(6, 7))
    ref = _reference([_contact("left", Ja, 0.25, (0.0, 0.1)), _contact("right", Jb, 0.75, (0.0, -0.1))])
    stab = DcmStabilizer(MASS, G, StabilizerSettings(dcm_gain=3.0, max_shift=1.0))
    feet = {"left": np.array([0.0, 0.1, 0.0]), "right": np.array([0.0, -0.1, 0.0])}
    omega = np.sqrt(G / 0.6)
    v = np.array([0.002, 0.001, 0.0]) * omega  # a DCM error of (2, 1) mm from the velocity alone
    tau = stab.torques(ref, ref.p_world_com, v, feet)
    shift = stab.last_shift
    np.testing.assert_allclose(shift, [0.006, 0.003], atol=1e-12)
    moment = np.array([0, 0, 0, MASS * G * shift[1], -MASS * G * shift[0], 0.0])
    np.testing.assert_allclose(tau, -(Ja.T @ (0.25 * moment) + Jb.T @ (0.75 * moment)), atol=1e-9)


def test_no_error_no_torque_and_a_slipped_support_is_not_an_error():
    """On the reference, nothing; a robot whose sole slipped 5 mm and whose CoM moved with it
    (the body is where it should be over its support) is not corrected either."""
    J = np.eye(6, 8)
    ref = _reference([_contact("left", J, 1.0, (0.02, 0.1))])
    stab = DcmStabilizer(MASS, G)
    foot = ref.contacts[0].p_world_foot
    assert np.abs(stab.torques(ref, ref.p_world_com, ref.v_world_com, {"left": foot})).max() == 0
    slip = np.array([0.005, -0.003, 0.0])
    tau = stab.torques(ref, ref.p_world_com + slip, ref.v_world_com, {"left": foot + slip})
    assert np.abs(tau).max() < 1e-9


def test_the_shift_is_clamped_and_it_can_be_turned_off():
    J = np.eye(6, 8)
    ref = _reference([_contact("right", J, 1.0, (0.0, -0.1))])
    feet = {"right": ref.contacts[0].p_world_foot}
    stab = DcmStabilizer(MASS, G, StabilizerSettings(max_shift=0.01))
    stab.torques(ref, ref.p_world_com + [0.2, 0.2, 0.0], ref.v_world_com, feet)
    assert np.hypot(*stab.last_shift) == pytest.approx(0.01)
    off = DcmStabilizer(MASS, G, StabilizerSettings(enabled=False))
    assert off.torques(ref, ref.p_world_com + 0.1, ref.v_world_com, feet) is None
    assert DcmStabilizer(MASS, G).torques(_reference([]), np.zeros(3), np.zeros(3), {}) is None


@pytest.mark.parametrize("field", ["dcm_gain", "max_shift"])
def test_settings_are_checked(field):
    with pytest.raises(InputError, match=field):
        StabilizerSettings(**{field: -1.0})


def test_the_feedforward_sees_the_swing_foot_leave_the_floor():
    """The per-tick reference lists the soles on the floor in the world: one in single support
    (the stance sole), two in double support — not both feet always (the contacts are found from
    the placement at the tick's posture, not from whatever pinocchio computed last)."""
    pytest.importorskip("mujoco")
    from qpgait.online import Walker
    from qpgait.online.sim import TickFeedforward

    walker, setup = Walker.from_scenario("scenarios/paper24.yaml")
    stance0 = walker._stance
    ff = TickFeedforward(setup.robot, walker.dt, walker.plan.feet[stance0].T)
    ff.push(walker.q0, stance0)
    walker.command(0.09)
    walker.start()
    seen = {}
    for _ in range(600):
        o = walker.tick()
        ff.push(o.q, o.stance)
        if o.phase == "step" and walker.t > 1.5:
            sides = tuple(c.side for c in ff.last_balance.contacts)
            seen[sides] = seen.get(sides, 0) + 1
    single = [k for k in seen if len(k) == 1]
    assert single and seen.get(("left", "right"), 0) + sum(seen[k] for k in single) == sum(seen.values())
    assert sum(seen[k] for k in single) > 0.5 * sum(seen.values())  # mostly single support in a step


def test_a_sole_that_turned_is_not_an_error_either():
    """The robot turned 0.2 rad about its stance sole (a yaw slip) with its CoM over that sole as in
    the reference: measured in the reference's frame, no correction; measured without the
    headings, the same state looks like an error."""
    J = np.eye(6, 8)
    foot = np.array([0.0, 0.1, 0.0])
    ref = BalanceReference(np.array([0.03, 0.08, 0.6]), np.array([0.1, -0.05, 0.0]),
                           (Contact("left", J, 1.0, foot, 0.3),))  # fmt: skip
    turn = 0.2
    c, s = np.cos(turn), np.sin(turn)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    com = foot + R @ (ref.p_world_com - foot)
    vel = R @ ref.v_world_com
    stab = DcmStabilizer(MASS, G)
    tau = stab.torques(ref, com, vel, {"left": foot}, yaw_world_feet={"left": 0.3 + turn})
    assert np.abs(tau).max() < 1e-9
    stab.torques(ref, com, vel, {"left": foot})
    assert np.hypot(*stab.last_shift) > 1e-3
