"""A balance stabilizer for the MuJoCo loop: divergent-component-of-motion (DCM) feedback
through the contact moments.

The walker's reference is dynamically consistent (its multibody ZMP sits on the ZMP reference),
but replayed open loop a real robot drifts from it: the soles slip a little, the servos lag, the
model of the contacts is not the plan's. On narrow soles (the G1's are 60 mm wide) that drift
builds up until the centre of pressure reaches an edge and the robot tips. The stabilizer closes
the loop the way LIPM stabilizers of position-controlled humanoids do:

* the measured **DCM** ``ξ = c + ċ / ω`` (``ω = √(g / z_c)``, ``c`` the CoM from the physics) is
  compared with the reference's, both taken relative to the support — the soles in contact,
  weighted by their share of the load — so that a sole that slipped does not count as an error
  of the body;
* the **ZMP** is moved by ``Δp = k (ξ − ξ_ref)`` (clamped to ``max_shift``): with ``k > 1`` the
  DCM error obeys ``ė = ω (1 − k) e`` and dies out instead of growing;
* that shift is made by the **contact moments**: ``Δλ = (0, 0, 0, m g Δp_y, −m g Δp_x, 0)`` at each
  sole in contact (by its share), turned into joint torques through the soles' Jacobians,
  ``Δτ = −Jᵀ Δλ`` — the same map that turns the reference's contact wrenches into its
  feedforward torques. The stance ankle carries most of it; the rest of the leg the moment's
  lever.

It changes neither the walker nor its plan (no feedback into the preview): it acts in the
servos' torque, as a robot's low-level balance controller would.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from qpgait.sim.model import check_numbers

__all__ = ["BalanceReference", "Contact", "DcmStabilizer", "StabilizerSettings", "measured_feet"]


class Contact(NamedTuple):
    """A sole in contact in the reference: side, its Jacobian's joint columns (6 × nq,
    LOCAL_WORLD_ALIGNED at the foot frame), its share of the load, the foot frame's world
    position [m] (3,) and heading [rad]."""

    side: str
    J_joints: np.ndarray
    share: float
    p_world_foot: np.ndarray
    yaw: float = 0.0


class BalanceReference(NamedTuple):
    """What the stabilizer compares the physics with at one tick: the reference's CoM [m] and CoM
    velocity [m/s] (world), the contacts."""

    p_world_com: np.ndarray
    v_world_com: np.ndarray
    contacts: tuple[Contact, ...]


@dataclass(frozen=True)
class StabilizerSettings:
    """Settings of :class:`DcmStabilizer` (SI units).

    Attributes:
        enabled: apply it (off: the open-loop replay).
        dcm_gain: ``k`` of ``Δp = k (ξ − ξ_ref)``; above 1 the DCM error decays at ``ω (k − 1)``.
        max_shift: the largest ZMP shift it asks for [m].
        every_step: recompute it at every physics step (else once per control period, as a
            controller at the control rate would).
    """

    enabled: bool = True
    dcm_gain: float = 4.0
    max_shift: float = 0.03
    every_step: bool = False

    def __post_init__(self) -> None:
        check_numbers(self, positive=("dcm_gain", "max_shift"))


class DcmStabilizer:
    """DCM feedback on the contact moments (see the module's text).

    Args:
        mass: the robot's mass [kg].
        gravity: g [m/s²].
        settings: :class:`StabilizerSettings`.

    Attributes:
        last_shift: the last ZMP shift it applied [m] (2,).
        shifts: every shift applied, for the records [m] (list of (2,) arrays).
    """

    def __init__(self, mass: float, gravity: float, settings: StabilizerSettings | None = None):
        self.mass, self.g = float(mass), float(gravity)
        self.settings = settings or StabilizerSettings()
        self.last_shift = np.zeros(2)
        self.shifts: list[np.ndarray] = []

    def torques(
        self,
        ref: BalanceReference,
        p_world_com: np.ndarray,
        v_world_com: np.ndarray,
        p_world_feet: dict[str, np.ndarray],
        floor_z: float = 0.0,
        yaw_world_feet: dict[str, float] | None = None,
    ) -> np.ndarray | None:
        """Joint torques [N·m] (nq,) to add to the feedforward, from the measured CoM [m], CoM
        velocity [m/s], foot-frame positions [m] (side → (3,)) and headings [rad] (side → yaw;
        None: as the reference's); None when it does nothing (disabled, or the reference has no
        contact). The measured DCM relative to the support is turned by the heading the main
        support sole slipped by, into the reference's frame, before it is compared."""
        s = self.settings
        if not s.enabled or not ref.contacts:
            return None
        z_c = float(ref.p_world_com[2]) - floor_z
        omega = math.sqrt(self.g / max(z_c, 1e-3))
        # the support's point, in the reference and measured, by the contacts' load shares
        support_ref = sum(c.share * c.p_world_foot[:2] for c in ref.contacts)
        support = sum(c.share * np.asarray(p_world_feet[c.side])[:2] for c in ref.contacts)
        xi_ref = ref.p_world_com[:2] + ref.v_world_com[:2] / omega - support_ref
        xi = np.asarray(p_world_com)[:2] + np.asarray(v_world_com)[:2] / omega - support
        if yaw_world_feet is not None:
            main = max(ref.contacts, key=lambda c: c.share)
            turn = main.yaw - yaw_world_feet[main.side]
            turn = math.atan2(math.sin(turn), math.cos(turn))
            c, s_ = math.cos(turn), math.sin(turn)
            xi = np.array([c * xi[0] - s_ * xi[1], s_ * xi[0] + c * xi[1]])
        shift = s.dcm_gain * (xi - xi_ref)
        norm = float(np.hypot(shift[0], shift[1]))
        if norm > s.max_shift:
            shift *= s.max_shift / norm
        self.last_shift = shift
        self.shifts.append(shift)
        mg = self.mass * self.g
        tau = np.zeros(ref.contacts[0].J_joints.shape[1])
        for c in ref.contacts:
            # the ground's extra moment at this sole's frame: Δp × (0, 0, m g), by its share
            wrench = np.array([0.0, 0.0, 0.0, mg * shift[1], -mg * shift[0], 0.0]) * c.share
            tau -= c.J_joints.T @ wrench
        return tau

    def summary(self) -> dict:
        """What it did (for ``sim.json``): its settings, the ZMP shifts' rms and largest [m], the
        fraction of its periods at ``max_shift``."""
        norms = np.array([math.hypot(s[0], s[1]) for s in self.shifts])
        st = self.settings
        return {
            "enabled": st.enabled,
            "dcm_gain": st.dcm_gain,
            "max_shift_m": st.max_shift,
            "shift_rms_m": float(np.sqrt(np.mean(norms**2))) if norms.size else None,
            "shift_max_m": float(norms.max()) if norms.size else None,
            "at_max_shift_fraction": (
                float(np.mean(norms >= st.max_shift * (1 - 1e-9))) if norms.size else None
            ),
        }


def measured_feet(data, sim) -> tuple[dict[str, np.ndarray], dict[str, float]]:
    """The MuJoCo state's foot frames: side → world position [m] (3,), side → heading [rad]."""
    pos, yaw = {}, {}
    for side, site in sim.foot_site.items():
        pos[side] = data.site_xpos[site]
        R = data.site_xmat[site]
        yaw[side] = math.atan2(R[3], R[0])
    return pos, yaw
