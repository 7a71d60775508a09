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


def test_the_command_line_names_the_option_not_the_settings_field(tmp_path, capsys):
    """`simulate --stiffness-bound -5` / `--timestep 1` say which option is off (the settings
    field's name, stiffness_bound, is not what the user typed)."""
    from qpgait.cli import main

    cases = ((["--stiffness-bound", "-5"], "--stiffness-bound"), (["--timestep", "1"], "--timestep"))
    for args, flag in cases:
        assert main(["simulate", str(tmp_path), *args]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith(f"qpgait: error: {flag}: got "), err
