"""The online second preview stage's learner (qpgait.online.zmp_learning.ZmpLearner)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest

from qpgait.gait import Foothold
from qpgait.online.zmp_learning import ZmpLearner
from tests.conftest import robot_by_name


@pytest.fixture(scope="module")
def robot():
    return robot_by_name("paper24")


def _step(swing: str, t0: float, t1: float, yaw: float):
    stance = "left" if swing == "right" else "right"
    return SimpleNamespace(swing=swing, stance=stance, t_start=t0, t_end=t1,
                           stance_foot=Foothold(stance, 0.0, 0.0, yaw))  # fmt: skip


def test_a_repeated_error_is_learned_and_corrects_the_reference_in_the_stance_frame(robot):
    """The same error at every phase of every left swing: the correction converges to it
    (c ← c + γ e with e = the error left after the correction), expressed in the stance foot's
    frame, so a step turned by yaw gets it turned too; outside the steps it is 0."""
    learner = ZmpLearner(robot, 0.02, gain=0.8, mirror=0.0)
    e_local = np.array([0.004, -0.006])  # [m] in the stance foot's frame
    yaw = 0.3
    R = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    steps = [_step("left", 1.0, 2.0, yaw)]
    for _ in range(30):  # the error measured with the correction in force
        for tau in np.linspace(0.0, 1.0, 21):
            c = learner.correction(np.array([1.0 + tau]), steps)[0]
            learner.learn(R @ e_local - c, np.zeros(2), "left", float(tau), yaw)
    c = learner.correction(np.array([1.2, 1.5, 1.9]), steps)
    assert np.allclose(c, R @ e_local, atol=1e-5)
    assert np.allclose(learner.correction(np.array([0.5, 2.5]), steps), 0.0)
    # the right swing learned nothing (no mirror)
    assert np.allclose(learner.profiles["right"], 0.0)


def test_mirror_teaches_the_other_side_until_it_has_its_own_step(robot):
    learner = ZmpLearner(robot, 0.02, gain=1.0, mirror=0.5, bins=5)
    learner.learn((0.0, 0.01), (0.0, 0.0), "left", 0.5, 0.0)
    assert learner.profiles["right"][2, 1] == pytest.approx(-0.005)  # y flipped, half the gain
    for _ in range(5):  # the right swing walks a step of its own
        learner.learn((0.0, 0.0), (0.0, 0.0), "right", 0.5, 0.0)
    before = learner.profiles["right"].copy()
    learner.learn((0.0, 0.01), (0.0, 0.0), "left", 0.5, 0.0)
    assert np.array_equal(learner.profiles["right"], before)


def test_the_correction_is_bounded(robot):
    learner = ZmpLearner(robot, 0.02, gain=1.0, limit=0.01, mirror=0.0)
    for _ in range(10):
        learner.learn((0.5, -0.5), (0.0, 0.0), "left", 0.5, 0.0)
    assert np.abs(learner.profiles["left"]).max() <= 0.01


def test_multibody_zmp_at_rest_is_under_the_com(robot):
    """Three equal knots (at rest): the multibody ZMP is the CoM's ground projection."""
    learner = ZmpLearner(robot, 0.02)
    q = robot.q_home
    for k in range(3):
        done = learner.observe(0.02 * k, np.eye(3), np.array([0.0, 0.0, 0.3]), q)
    assert done
    t1, (x, y) = learner.pending
    data = learner.model.createData()
    qf = np.concatenate([[0.0, 0.0, 0.3, 0.0, 0.0, 0.0, 1.0], q])
    com = pin.centerOfMass(learner.model, data, qf)
    assert t1 == pytest.approx(0.02) and (x, y) == pytest.approx((com[0], com[1]), abs=1e-9)
