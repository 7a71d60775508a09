"""The ankle strategy: divergent-component-of-motion (DCM) feedback on the ZMP, made by the
contact moments and saturated at the soles.

The walker's reference is dynamically consistent (its multibody ZMP sits on the ZMP reference),
but played on a real robot the body drifts from it: the soles slip a little, the servos lag, the
contacts are not the plan's, something pushes. On narrow soles (the G1's are 60 mm wide) that
drift builds up until the centre of pressure reaches an edge and the robot tips. The stabilizer
closes the loop the way LIPM stabilizers of position-controlled humanoids do:

* the measured **DCM** ``ξ = c + ċ / ω`` (``ω = √(g / z_c)``, ``c`` the measured CoM,
  :mod:`qpgait.control.estimator`) is compared with the reference's, both taken relative to the
  support — the soles in contact, weighted by their share of the load — so that a sole that
  slipped does not count as an error of the body;
* the **ZMP** is moved by ``Δp = k (ξ − ξ_ref)``: with ``k > 1`` the DCM error obeys
  ``ė = ω (1 − k) e`` and dies out instead of growing. The shift is clamped to ``max_shift`` and,
  when the soles are known, the desired ZMP (the support point plus ``Δp``) to the **support
  polygon** (the soles in contact, each rectangle shrunk by ``edge_margin``): the ground cannot push
  outside it. The part of ``Δp`` cut off there is :attr:`DcmStabilizer.last_excess` — what the
  ankle cannot do, for the step adjustment (:mod:`qpgait.control.step_adjust`) to take over;
* that shift is made by the **contact moments**: ``Δλ = (0, 0, 0, m g Δp_y, −m g Δp_x, 0)`` at each
  sole in contact (by its share), turned into joint torques through the soles' Jacobians,
  ``Δτ = −Jᵀ Δλ`` — the same map that turns the reference's contact wrenches into its
  feedforward torques. The stance ankle carries most of it; the rest of the leg the moment's
  lever.

With a robot's error ``e`` beyond the ZMP margin ``d`` (sole edge to the reference ZMP, in the
error's direction) no ankle torque brings it back: ``ė = ω (e − d) > 0``. That is the ankle
strategy's bound (``docs/control.md``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from qpgait.errors import ParameterError

__all__ = [
    "BalanceReference",
    "Contact",
    "DcmStabilizer",
    "StabilizerSettings",
    "clamp_to_polygon",
    "sole_corners",
]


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
        edge_margin: the support polygon's soles shrunk by this fraction of their half length
            and half width (the ZMP is kept off the very edge) [-]; only when the stabilizer
            knows the soles.
    """

    enabled: bool = True
    dcm_gain: float = 4.0
    max_shift: float = 0.03
    every_step: bool = False
    edge_margin: float = 0.1

    def __post_init__(self) -> None:
        for name in ("dcm_gain", "max_shift"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ParameterError(f"got {v!r}; must be a finite number > 0", field=name)
        if not (isinstance(self.edge_margin, (int, float)) and 0 <= self.edge_margin < 1):
            raise ParameterError(f"got {self.edge_margin!r}; must be in [0, 1)", field="edge_margin")


def sole_corners(p_world_foot: np.ndarray, yaw: float, length: float, width: float) -> np.ndarray:
    """The four corners [m] (4, 2) of a ``length`` × ``width`` sole [m] centred at the foot
    frame's ground point, heading ``yaw`` [rad]."""
    c, s = math.cos(yaw), math.sin(yaw)
    half = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]]) * (0.5 * length, 0.5 * width)
    return np.asarray(p_world_foot, dtype=float)[:2] + half @ np.array([[c, s], [-s, c]])


def clamp_to_polygon(p: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """The point of the convex hull of ``corners`` (n, 2) nearest to ``p`` (2,) [m] (``p`` itself
    when inside)."""
    pts = np.asarray(corners, dtype=float)
    p = np.asarray(p, dtype=float)
    if len(pts) >= 3:
        from scipy.spatial import ConvexHull

        hull = ConvexHull(pts)
        if np.all(hull.equations[:, :2] @ p + hull.equations[:, 2] <= 1e-12):
            return p.copy()
        pts = pts[hull.vertices]
    best, d_best = pts[0], math.inf
    for a, b in zip(pts, np.roll(pts, -1, axis=0)):
        ab = b - a
        u = float(np.clip((p - a) @ ab / max(ab @ ab, 1e-18), 0.0, 1.0))
        q = a + u * ab
        d = float((p - q) @ (p - q))
        if d < d_best:
            best, d_best = q, d
    return best.copy()


class DcmStabilizer:
    """DCM feedback on the ZMP through the contact moments (see the module's text).

    Args:
        mass: the robot's mass [kg].
        gravity: g [m/s²].
        settings: :class:`StabilizerSettings`.
        soles: side → (length, width) of its sole rectangle [m], centred at the foot frame; with
            them the desired ZMP is kept inside the support polygon (None: the shift's norm is
            clamped to ``max_shift`` only).

    Attributes:
        last_shift: the last ZMP shift it applied [m] (2,).
        last_excess: the part of the last shift asked for that the support polygon or
            ``max_shift`` cut off [m] (2,): zero while the ankle strategy is enough.
        last_error: the last DCM error ``ξ − ξ_ref`` relative to the support [m] (2,).
        last_omega: the LIPM's ``ω`` of the last call [1/s].
        shifts: every shift applied, for the records [m] (list of (2,) arrays).
        saturated: per call, whether the shift was cut off.
    """

    def __init__(
        self,
        mass: float,
        gravity: float,
        settings: StabilizerSettings | None = None,
        soles: dict[str, tuple[float, float]] | None = None,
    ):
        self.mass, self.g = float(mass), float(gravity)
        self.settings = settings or StabilizerSettings()
        self.soles = dict(soles) if soles else None
        self.last_shift = np.zeros(2)
        self.last_excess = np.zeros(2)
        self.last_error = np.zeros(2)
        self.last_omega = 0.0
        self.shifts: list[np.ndarray] = []
        self.saturated: list[bool] = []

    def dcm_error(
        self,
        ref: BalanceReference,
        p_world_com: np.ndarray,
        v_world_com: np.ndarray,
        p_world_feet: dict[str, np.ndarray],
        floor_z: float = 0.0,
        yaw_world_feet: dict[str, float] | None = None,
    ) -> tuple[np.ndarray, float]:
        """The DCM error ``ξ − ξ_ref`` relative to the support [m] (2,) (world axes of the
        reference) and ``ω`` [1/s]; arguments as :meth:`torques`."""
        z_c = float(ref.p_world_com[2]) - floor_z
        omega = math.sqrt(self.g / max(z_c, 1e-3))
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
        return xi - xi_ref, omega

    def support_polygon(self, ref: BalanceReference) -> tuple[np.ndarray, np.ndarray]:
        """The corners [m] (n, 2) of the reference's soles in contact, each shrunk by
        ``edge_margin``, and the support point [m] (2,) (needs ``soles``)."""
        keep = 1.0 - self.settings.edge_margin
        corners = np.vstack([
            sole_corners(c.p_world_foot, c.yaw, keep * self.soles[c.side][0], keep * self.soles[c.side][1])
            for c in ref.contacts
        ])  # fmt: skip
        return corners, sum(c.share * c.p_world_foot[:2] for c in ref.contacts)

    def zmp_shift(self, ref: BalanceReference, error: np.ndarray) -> np.ndarray:
        """The ZMP shift [m] (2,) for a DCM error [m] (2,): ``k e``, clamped to ``max_shift``
        and (soles known) the support polygon of the reference's contacts around their
        share-weighted support point; sets :attr:`last_excess`."""
        s = self.settings
        want = s.dcm_gain * np.asarray(error, dtype=float)
        shift = want.copy()
        norm = float(np.hypot(shift[0], shift[1]))
        if norm > s.max_shift:
            shift *= s.max_shift / norm
        if self.soles is not None and ref.contacts:
            corners, support = self.support_polygon(ref)
            shift = clamp_to_polygon(support + shift, corners) - support
        self.last_excess = want - shift
        return shift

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
        error, omega = self.dcm_error(ref, p_world_com, v_world_com, p_world_feet, floor_z, yaw_world_feet)
        shift = self.zmp_shift(ref, error)
        self.last_error, self.last_omega = error, omega
        self.last_shift = shift
        self.shifts.append(shift)
        self.saturated.append(bool(np.hypot(*self.last_excess) > 1e-9))
        return self.contact_torques(ref, shift)

    def contact_torques(self, ref: BalanceReference, shift: np.ndarray) -> np.ndarray:
        """``Δτ = −Σ Jᵀ Δλ`` [N·m] (nq,) that moves the ZMP by ``shift`` [m] (2,)."""
        mg = self.mass * self.g
        tau = np.zeros(ref.contacts[0].J_joints.shape[1])
        for c in ref.contacts:
            # the ground's extra moment at this sole's frame: Δp × (0, 0, m g), by its share
            wrench = np.array([0.0, 0.0, 0.0, mg * shift[1], -mg * shift[0], 0.0]) * c.share
            tau -= c.J_joints.T @ wrench
        return tau

    def summary(self) -> dict:
        """What it did (for ``sim.json``): its settings, the ZMP shifts' rms and largest [m], the
        fraction of its periods at ``max_shift`` or the support polygon's edge."""
        norms = np.array([math.hypot(s[0], s[1]) for s in self.shifts])
        st = self.settings
        return {
            "enabled": st.enabled,
            "dcm_gain": st.dcm_gain,
            "max_shift_m": st.max_shift,
            "sole_polygon": self.soles is not None,
            "shift_rms_m": float(np.sqrt(np.mean(norms**2))) if norms.size else None,
            "shift_max_m": float(norms.max()) if norms.size else None,
            "at_max_shift_fraction": (
                float(np.mean(norms >= st.max_shift * (1 - 1e-9))) if norms.size else None
            ),
            "saturated_fraction": float(np.mean(self.saturated)) if self.saturated else None,
        }
