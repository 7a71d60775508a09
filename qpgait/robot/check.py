"""Checking a robot spec (``qpgait robot check``): figures and warnings about a loaded robot.

:func:`check_spec` loads a spec (tolerating a home posture outside the limits, which it reports)
and :func:`check_robot` measures what a walk depends on: DOF, mass, leg length, sole size, the home
CoM over the support polygon of both soles (its margin), and warns about

- operational frames (hands, head) that a joint of their limb cannot move because they lie on its
  axis (e.g. a hand frame on the elbow axis), or that their limb cannot move in some direction;
- home joints outside or near their limits;
- legs nearly straight at home (the knee singularity);
- joints without effort or velocity limits;
- mimic joints (locked at home, never free).

Units are SI (m, rad, kg).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin

from qpgait.robot.model import Robot, build_robot
from qpgait.robot.resources import DATA_DIR, resolve_urdf, urdf_model
from qpgait.robot.spec import RobotSpec, load_spec

log = logging.getLogger(__name__)

__all__ = ["CheckReport", "check_robot", "check_spec", "format_report"]

ON_AXIS = 0.005
"""A frame closer than this [m] to a joint's axis is on it (the joint cannot move it)."""
NEAR_LIMIT = 0.02
"""A home joint closer than this fraction of its range to a limit is near it."""
STRAIGHT_KNEE = 0.15
"""A knee bent less than this [rad] at home leaves the leg nearly straight (singular)."""


@dataclass
class CheckReport:
    """What ``robot check`` found.

    Attributes:
        facts: name → value lines (DOF, mass, leg length, soles, CoM margin).
        warnings: one line each.
        robot: the loaded robot (home clamped into the limits when it was outside them).
    """

    facts: list[tuple[str, str]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    robot: Robot | None = None


def check_spec(path: str | Path) -> CheckReport:
    """Load the spec at ``path`` and check it (see the module docstring).

    A home posture outside the joint limits is a warning here (each joint with its value and
    limits), and the rest is checked with the home clamped into them.

    Raises:
        RobotSpecError: a spec that cannot be read or loaded for another reason.
    """
    spec, spec_path = load_spec(path)
    warnings = _home_outside(spec, spec_path)
    if warnings:
        spec = _clamped(spec, spec_path)
    robot = build_robot(spec, spec_path)
    report = check_robot(robot)
    report.warnings[:0] = warnings
    return report


def _limits(spec: RobotSpec, spec_path: Path) -> tuple[pin.Model, dict[str, tuple[float, float]]]:
    """The URDF's model and each joint's limits after the spec's ``limits`` (if the spec has them)."""
    urdf = resolve_urdf(spec.urdf, spec_path.parent if spec_path else DATA_DIR, source=str(spec_path))
    full = urdf_model(urdf)
    out = {}
    for j in range(1, full.njoints):
        if full.nqs[j] == 1:
            i = full.idx_qs[j]
            out[full.names[j]] = (float(full.lowerPositionLimit[i]), float(full.upperPositionLimit[i]))
    out.update({k: (float(a), float(b)) for k, (a, b) in (getattr(spec, "limits", None) or {}).items()})
    return full, out


def _home_outside(spec: RobotSpec, spec_path: Path) -> list[str]:
    try:
        _, limits = _limits(spec, spec_path)
    except (RuntimeError, ValueError):
        return []  # build_robot reports the URDF itself
    locked = set(spec.locked)
    out = []
    home = dict(spec.home)
    for j, (lo, hi) in limits.items():
        if j in locked:
            continue
        v = home.get(j, 0.0)
        if not lo <= v <= hi:
            what = "home" if j in home else "home (not given: 0)"
            out.append(f"limits exclude home: {j} {what} = {v:+.4f} rad not in [{lo:+.4f}, {hi:+.4f}]")
    return out


def _clamped(spec: RobotSpec, spec_path: Path) -> RobotSpec:
    _, limits = _limits(spec, spec_path)
    home = dict(spec.home)
    for j, (lo, hi) in limits.items():
        if j in spec.locked:
            continue
        v = home.get(j, 0.0)
        if not lo <= v <= hi:
            m = min(0.01, 0.05 * (hi - lo))
            home[j] = float(np.clip(v, lo + m, hi - m))
    return spec.model_copy(update={"home": home})


def _com(robot: Robot, data: pin.Data, q: np.ndarray) -> np.ndarray:
    """Whole-robot CoM [m] in the base frame, the root link's inertia included."""
    c = pin.centerOfMass(robot.model, data, q, False)
    m = float(data.mass[0])
    root = robot.model.inertias[0]
    if m <= 0.0:  # every moving link massless (pinocchio's CoM is then 0/0): the root's
        return np.array(root.lever, dtype=float)
    return (m * c + root.mass * np.asarray(root.lever)) / (m + root.mass)


def _hull_margin(points: np.ndarray, p: np.ndarray) -> float:
    """Signed distance [m] of ``p`` to the convex hull of 2-D ``points``: > 0 inside."""
    from scipy.spatial import ConvexHull

    hull = ConvexHull(points)
    # equations: n·x + b <= 0 inside, n unit
    return float(-(hull.equations[:, :2] @ p + hull.equations[:, 2]).max())


def check_robot(robot: Robot) -> CheckReport:
    """Figures and warnings of a loaded robot (see the module docstring)."""
    rep = CheckReport(robot=robot)
    model = robot.model
    data = model.createData()
    q = robot.q_home
    pin.framesForwardKinematics(model, data, q)
    limbs = ", ".join(f"{k} {len(v)}" for k, v in robot.limbs.items())
    rep.facts.append(("DOF", f"{robot.nq} ({limbs})"))
    rep.facts.append(("mass", f"{robot.mass:.3f} kg"))
    rep.facts.append(("leg length", f"{robot.leg_length * 1000:.1f} mm"))
    for side, sole in robot.soles.items():
        rep.facts.append(
            (f"{side} sole", f"{sole.length * 1000:.0f} x {sole.width * 1000:.0f} mm ({sole.source})")
        )
    # support polygon of both soles at home, in the left sole's frame (its z is the vertical)
    T_l = data.oMf[robot.frame_ids["left_foot"]]
    corners = []
    for side, sole in robot.soles.items():
        T = T_l.inverse() * data.oMf[robot.frame_ids[f"{side}_foot"]]
        for x, y in sole.corners():
            corners.append(T.act(np.array([x, y, 0.0]))[:2])
    com = T_l.inverse().act(_com(robot, data, q))
    margin = _hull_margin(np.array(corners), com[:2])
    mid = 0.5 * (np.zeros(2) + (T_l.inverse() * data.oMf[robot.frame_ids["right_foot"]]).translation[:2])
    rep.facts.append(
        (
            "home CoM",
            f"{com[2] * 1000:.1f} mm above the soles, ({(com[0] - mid[0]) * 1000:+.1f}, "
            f"{(com[1] - mid[1]) * 1000:+.1f}) mm from their midpoint, {margin * 1000:.1f} mm inside the "
            "support polygon of both soles",
        )
    )
    if margin <= 0:
        rep.warnings.append(
            f"home CoM outside the support polygon of both soles by {-margin * 1000:.1f} mm: the robot "
            "falls at home"
        )
    right = T_l.inverse() * data.oMf[robot.frame_ids["right_foot"]]
    tilt = float(np.linalg.norm(pin.log3(right.rotation)))
    if tilt > 1e-3 or abs(right.translation[2]) > 1e-3:
        rep.warnings.append(
            "soles not level at home: the right sole is "
            f"{right.translation[2] * 1000:+.1f} mm above the left "
            f"and turned {tilt:.3f} rad from it"
        )
    rep.warnings += _frame_axis_warnings(robot, data)
    rep.warnings += _limit_warnings(robot)
    rep.warnings += _knee_warnings(robot, data)
    rep.warnings += _effort_warnings(robot)
    urdf = _urdf_root(robot)
    if urdf is not None:
        rep.warnings += _mimic_warnings(robot, urdf)
        rep.warnings += _inertia_warnings(urdf)
    rep.warnings += _ankle_warnings(robot, data)
    return rep


def _axis(model: pin.Model, data: pin.Data, jid: int) -> tuple[np.ndarray, np.ndarray] | None:
    """A revolute joint's (point, unit axis) in the base frame, None for others."""
    import re

    short = model.joints[jid].shortname()
    m = re.fullmatch(r"JointModelR(?:UB)?([XYZ])", short)
    if m:
        local = np.eye(3)["XYZ".index(m.group(1))]
    elif "Revolute" in short and hasattr(model.joints[jid].extract(), "axis"):
        local = np.asarray(model.joints[jid].extract().axis, dtype=float)
    else:
        return None
    T = data.oMi[jid]
    a = T.rotation @ local
    return T.translation.copy(), a / np.linalg.norm(a)


def _frame_axis_warnings(robot: Robot, data: pin.Data) -> list[str]:
    """Hands and head on the axis of a joint of their limb that is not at them (a wrist's axes
    through a hand frame at the wrist are fine), or that their limb cannot move in some direction."""
    model = robot.model
    out = []
    for key, limb_keys in (
        ("left_hand", ("left_arm",)),
        ("right_hand", ("right_arm",)),
        ("head", ("torso", "head")),
    ):
        fid = robot.frame_ids.get(key)
        if fid is None:
            continue
        name = robot.frames[key]
        p = data.oMf[fid].translation
        chain = [j for lk in limb_keys for j in robot.limbs[lk]]
        supports = set(model.supports[model.frames[fid].parentJoint])
        on_axis = []
        moving = [jn for jn in chain if model.getJointId(jn) in supports]
        origins = [data.oMi[model.getJointId(jn)].translation.copy() for jn in moving]
        for k, jn in enumerate(moving):
            ax = _axis(model, data, model.getJointId(jn))
            if ax is None:
                continue
            c, a = ax

            def off_axis(x: np.ndarray, c=c, a=a) -> float:
                r = x - c
                return float(np.linalg.norm(r - (r @ a) * a))

            # the limb next to the joint (the next joint not at it, else the previous one): a roll
            # joint runs along it and cannot move a frame on its axis either, which is fine
            near = [o for o in origins[k + 1 :] if np.linalg.norm(o - c) > ON_AXIS]
            near = near or [o for o in origins[:k][::-1] if np.linalg.norm(o - c) > ON_AXIS]
            if not near:
                continue
            dist = off_axis(p)
            if dist < ON_AXIS and np.linalg.norm(p - c) > ON_AXIS and off_axis(near[0]) > ON_AXIS:
                on_axis.append((jn, dist, float(np.linalg.norm(p - c))))
        for jn, dist, along in on_axis:
            out.append(
                f"frame {name} ({key}) lies on the axis of {jn} ({dist * 1000:.1f} mm from it, "
                f"{along * 1000:.0f} "
                f"mm from the joint): {jn} cannot move it; put the frame off that axis (extra_frames)"
            )
        if chain:
            cols = [model.idx_vs[model.getJointId(j)] for j in chain]
            J = pin.computeFrameJacobian(model, data, robot.q_home, fid, pin.LOCAL_WORLD_ALIGNED)[:3, cols]
            s = np.linalg.svd(J, compute_uv=False)
            if len(s) < 3 or s[-1] < 0.01 * robot.leg_length:
                low = s[-1] if len(s) >= 3 else 0.0
                out.append(
                    f"frame {name} ({key}): its limbs ({', '.join(limb_keys)}) cannot move it in some "
                    "direction at "
                    f"home (smallest singular value {low:.4f} m/rad); its position task will not converge"
                )
    return out


#: an ankle pitch joint this close to a limit at home [rad] leaves a walk no room: the swing ankle
#: bends about as much again as the leg swings (Romeo drafted with the default crouch: 0.18 rad)
ANKLE_ROOM = 0.25


def _ankle_warnings(robot: Robot, data: pin.Data) -> list[str]:
    """An ankle pitch joint (of the leg's last two, the one whose axis is along the line between
    the soles) within :data:`ANKLE_ROOM` of a limit at home."""
    model = robot.model
    feet = [data.oMf[robot.frame_ids[f"{side}_foot"]].translation for side in ("left", "right")]
    lateral = feet[0] - feet[1]
    norm = float(np.linalg.norm(lateral))
    if norm < 1e-6:
        return []
    lateral /= norm
    out = []
    for side in ("left", "right"):
        for jn in robot.limbs[f"{side}_leg"][-2:]:
            jid = model.getJointId(jn)
            if model.joints[jid].nv != 1:
                continue
            S = np.asarray(data.joints[jid].S).reshape(6, -1)
            axis = data.oMi[jid].rotation @ S[3:, 0]
            if np.linalg.norm(axis) < 0.5 or abs(axis @ lateral) < 0.9:  # a prismatic or a roll joint
                continue
            i = robot.joint_names.index(jn)
            lo, hi, v = robot.q_min[i], robot.q_max[i], robot.q_home[i]
            room = min(v - lo, hi - v)
            if room < ANKLE_ROOM:
                which, limit = ("lower", lo) if v - lo < hi - v else ("upper", hi)
                out.append(
                    f"home {jn} = {v:+.3f} rad is {room:.3f} rad from its {which} limit ({limit:+.3f}): "
                    "a walk bends the swing ankle about as much again and will reach it; draft with a "
                    "smaller --crouch (or shorter, slower steps)"
                )
    return out


def _limit_warnings(robot: Robot) -> list[str]:
    out = []
    for i, jn in enumerate(robot.joint_names):
        lo, hi, v = robot.q_min[i], robot.q_max[i], robot.q_home[i]
        room = min(v - lo, hi - v)
        if room < NEAR_LIMIT * (hi - lo):
            out.append(
                f"home {jn} = {v:+.4f} rad is {room:.4f} rad from its limits [{lo:+.4f}, {hi:+.4f}]: "
                "little room to move"
            )
    return out


def _knee_warnings(robot: Robot, data: pin.Data) -> list[str]:
    """A leg nearly straight at home: the hip-to-sole distance within 1 % of the straight leg's."""
    out = []
    model = robot.model
    d0 = model.createData()
    pin.framesForwardKinematics(model, d0, pin.neutral(model))
    for side in ("left", "right"):
        leg = robot.limbs[f"{side}_leg"]
        fid = robot.frame_ids[f"{side}_foot"]
        hip = model.getJointId(leg[0])
        home = np.linalg.norm(data.oMf[fid].translation - data.oMi[hip].translation)
        straight = np.linalg.norm(d0.oMf[fid].translation - d0.oMi[hip].translation)
        cols = [model.idx_vs[model.getJointId(j)] for j in leg]
        J = pin.computeFrameJacobian(model, model.createData(), robot.q_home, fid, pin.LOCAL_WORLD_ALIGNED)[
            :, cols
        ]
        s = np.linalg.svd(J, compute_uv=False)
        if home > 0.99 * straight or s[-1] < 1e-3:
            out.append(
                f"{side} leg nearly straight at home ({home * 1000:.1f} of {straight * 1000:.1f} mm, "
                "smallest "
                f"singular value {s[-1]:.2e}): bend the knee (the straight leg is singular)"
            )
    return out


def _effort_warnings(robot: Robot) -> list[str]:
    model = robot.model
    eff = [robot.joint_names[i] for i in range(model.nv) if not model.effortLimit[i] > 0]
    vel = [robot.joint_names[i] for i in range(model.nv) if not model.velocityLimit[i] > 0]
    out = []
    if eff:
        out.append(
            f"no effort limit (0) for {len(eff)} joints: {', '.join(eff[:8])}{' …' if len(eff) > 8 else ''}"
        )
    if vel:
        out.append(
            f"no velocity limit (0) for {len(vel)} joints: {', '.join(vel[:8])}"
            f"{' …' if len(vel) > 8 else ''} "
            "(the walk's velocity bounds skip them)"
        )
    return out


def _urdf_root(robot: Robot):
    """The robot's URDF as an XML tree (its root element), or None if it cannot be read again."""
    import xml.etree.ElementTree as ET

    try:
        return ET.parse(robot.urdf_path).getroot()
    except (ET.ParseError, OSError):
        return None


def _mimic_warnings(robot: Robot, root) -> list[str]:
    mimic = {
        j.get("name"): j.find("mimic").get("joint") for j in root.iter("joint") if j.find("mimic") is not None
    }
    free = [j for j in mimic if j in robot.joint_names]
    locked = [j for j in mimic if j in robot.locked_joints]
    out = []
    if free:
        out.append(f"mimic joints moving on their own: {', '.join(free)} (lock them)")
    if locked:
        out.append(
            f"{len(locked)} mimic joints locked at home: {', '.join(locked[:6])}"
            f"{' …' if len(locked) > 6 else ''}"
        )
    return out


def format_report(report: CheckReport, source: str) -> str:
    """The report as text lines (``robot check``'s output)."""
    lines = [f"robot {report.robot.name if report.robot else '?'} ({source})"]
    w = max((len(k) for k, _ in report.facts), default=0)
    lines += [f"  {k:<{w}}  {v}" for k, v in report.facts]
    if report.warnings:
        lines.append(f"{len(report.warnings)} warning(s):")
        lines += [f"  warning: {x}" for x in report.warnings]
    else:
        lines.append("no warnings")
    return "\n".join(lines)


def _inertia_warnings(root) -> list[str]:
    """Links whose URDF inertia tensor has a negative principal moment (with a positive mass):
    pinocchio loads them, MuJoCo refuses the model (``qpgait simulate``: "inertia must have
    positive eigenvalues")."""
    bad = []
    for link in root.iter("link"):
        inertial = link.find("inertial")
        if inertial is None:
            continue
        mass, inertia = inertial.find("mass"), inertial.find("inertia")
        if mass is None or inertia is None:
            continue
        try:
            m = float(mass.get("value", "0"))
            c = {k: float(inertia.get(k, "0")) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
        except ValueError:
            continue
        if m <= 0:
            continue
        tensor = np.array([[c["ixx"], c["ixy"], c["ixz"]], [c["ixy"], c["iyy"], c["iyz"]],
                           [c["ixz"], c["iyz"], c["izz"]]])  # fmt: skip
        eig = np.linalg.eigvalsh(tensor)
        smallest = float(eig.min())
        # (a zero moment, or a negative one of round-off size, MuJoCo accepts: a negative one it does not)
        if not smallest >= -1e-6 * max(float(np.abs(eig).max()), 1e-12):
            bad.append(f"{link.get('name')} ({smallest:.2g} kg m^2)")
    if not bad:
        return []
    return [
        f"{len(bad)} links with a negative principal moment of inertia (the smallest): "
        f"{', '.join(bad[:4])}{' …' if len(bad) > 4 else ''}: the IK and the plan do not mind, "
        "MuJoCo refuses the model (qpgait simulate); fix their <inertia> in the URDF"
    ]

