"""``qpgait simulate --stiffness-bound K``: servo stiffness capped at K × mass × leg length,
kd = 20 ms × kp (ModelSettings.stiffness_bound, damping_time)."""

from __future__ import annotations

import numpy as np
import pytest

from qpgait.errors import ParameterError
from qpgait.robot import load_robot
from qpgait.sim import ModelSettings, servo_gains


def test_stiffness_bound_caps_the_gains_rule():
    robot = load_robot("paper24")
    rule = servo_gains(robot, ModelSettings())
    bounded = servo_gains(robot, ModelSettings(stiffness_bound=200.0))
    cap = 200.0 * robot.mass * robot.leg_length
    assert rule.kp.max() > 2 * cap  # the rule is stiffer than the bound on the loaded joints
    np.testing.assert_allclose(bounded.kp, np.minimum(rule.kp, cap))
    np.testing.assert_allclose(bounded.kd, 0.02 * bounded.kp)
    faster = servo_gains(robot, ModelSettings(stiffness_bound=200.0, damping_time=0.01))
    np.testing.assert_allclose(faster.kd, 0.01 * faster.kp)


@pytest.mark.parametrize("value", [0.0, -5.0, float("nan"), float("inf")])
def test_bad_stiffness_bound(value):
    with pytest.raises(ParameterError, match="stiffness_bound"):
        ModelSettings(stiffness_bound=value)
