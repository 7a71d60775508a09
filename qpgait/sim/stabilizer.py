"""The balance stabilizer of the MuJoCo loops: now :mod:`qpgait.control.stabilizer` (the ankle
strategy of the closed-loop controller, :mod:`qpgait.control`); re-exported here, with
:func:`measured_feet`, the MuJoCo state's foot frames."""

from __future__ import annotations

import math

import numpy as np

from qpgait.control.stabilizer import BalanceReference, Contact, DcmStabilizer, StabilizerSettings

__all__ = ["BalanceReference", "Contact", "DcmStabilizer", "StabilizerSettings", "measured_feet"]


def measured_feet(data, sim) -> tuple[dict[str, np.ndarray], dict[str, float]]:
    """The MuJoCo state's foot frames: side → world position [m] (3,), side → heading [rad]."""
    pos, yaw = {}, {}
    for side, site in sim.foot_site.items():
        pos[side] = data.site_xpos[site]
        R = data.site_xmat[site]
        yaw[side] = math.atan2(R[3], R[0])
    return pos, yaw
