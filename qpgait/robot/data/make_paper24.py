"""Generate ``paper24.urdf``: the chapter's 24-DOF kid-size humanoid.

Pure Python, no dependencies. Run ``python make_paper24.py [OUTPUT]``; without an
argument it (re)writes ``paper24.urdf`` next to this script. The output is
deterministic, so the committed URDF can be checked byte for byte.

Conventions
-----------
* Root link ``pelvis`` (no floating joint in the file); its origin is the mid-hip point.
* Every joint frame has identity rotation at q = 0 (x forward, y left, z up); axes are
  unit x (roll), y (pitch) or z (yaw).
* Pitch joints rotate about +y, so for a segment hanging down (-z) a positive angle moves
  its distal end towards -x (backwards):
  - ``knee`` in [0, 2.3]: 0 = straight, positive = bent with the knee pointing forward
    (the foot moves backward relative to the knee);
  - ``hip_pitch`` negative = thigh swung forward;
  - ``elbow_pitch`` in [-2.2, 0]: negative bends the forearm forward.
* Roll joints rotate about +x: a positive angle moves a hanging segment towards +y, i.e.
  outward for the left side; hence the left/right mirrored roll limits.
* Squat identity: hip_pitch = -a, knee = 2a, ankle_pitch = -a keeps the sole under the
  hip, flat, at height -(0.24 cos a + 0.041).
* Massive links carry solid box / cylinder / sphere inertias about their geometric
  centre; ``*_sole``, ``*_hand`` and ``head`` are massless frames (no ``<inertial>``).
* Every massive link has a primitive ``<visual>``; only shanks and feet (the parts that can
  hit each other while walking) get an identical ``<collision>``: the other primitives
  touch or overlap at their joints at q = 0, which self-collision checkers (placo warns on
  load) would report as permanent collisions.

Joint numbering: pinocchio numbers joints depth first, but urdfdom keeps joints in a
name-sorted map, so siblings come out in *alphabetical* order of their joint names, not
in file order. Children of ``pelvis`` (l_hip_yaw < r_hip_yaw < torso_yaw) give: left leg,
right leg, torso_yaw, torso_pitch; children of ``chest`` (l_shoulder_pitch < neck_yaw <
r_shoulder_pitch) give: left arm, neck_yaw, neck_pitch, right arm. Renaming a joint can
therefore reorder q. The file lists them left leg, right leg, torso, left arm, right arm,
head.

Note: with a fixed base, pinocchio folds the root link (pelvis, 0.8 kg) into the universe
inertia, which ``computeTotalMass`` / ``centerOfMass`` ignore; load with
``JointModelFreeFlyer()`` for the whole-robot mass and CoM.
"""

from __future__ import annotations

import argparse
from pathlib import Path

ROBOT_NAME = "paper24"
DEFAULT_OUTPUT = Path(__file__).with_name("paper24.urdf")

# ---------------------------------------------------------------- dimensions (m)
HIP_Y = 0.04  # lateral offset of each hip point from the mid-hip point
THIGH = 0.120
SHANK = 0.120
ANKLE_TO_SOLE = 0.041
LEG_LENGTH = THIGH + SHANK + ANKLE_TO_SOLE  # 0.281
TORSO_Z = 0.03  # torso joint above the mid-hip point
SHOULDER_Y = 0.085
SHOULDER_Z = 0.13  # above the torso joint
UPPER_ARM = 0.09
FOREARM = 0.09
NECK_Z = 0.17  # above the torso joint
NECK_PITCH_Z = 0.02
HEAD_FRAME = (0.03, 0.0, 0.05)  # from neck_pitch
FOOT_SIZE = (0.10, 0.06, 0.02)

# ---------------------------------------------------------------- actuator limits
LEG_EFFORT, ARM_EFFORT, TORSO_EFFORT, HEAD_EFFORT = 8.0, 4.0, 6.0, 2.0
VELOCITY = 6.0

AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}

MATERIALS = {
    "grey": (0.6, 0.6, 0.62, 1.0),
    "dark_grey": (0.3, 0.3, 0.32, 1.0),
    "blue": (0.15, 0.3, 0.85, 1.0),
    "red": (0.85, 0.2, 0.15, 1.0),
    "white": (0.92, 0.92, 0.92, 1.0),
}


def fmt(x: float) -> str:
    """Deterministic short float formatting (no '-0')."""
    s = f"{float(x):.10g}"
    return "0" if s in ("-0", "0") else s


def vec(v) -> str:
    return " ".join(fmt(c) for c in v)


# ---------------------------------------------------------------- shapes and inertias
def box(size, origin=(0.0, 0.0, 0.0)):
    return {"type": "box", "size": tuple(size), "origin": tuple(origin)}


def cylinder(radius, length, origin=(0.0, 0.0, 0.0)):
    """Cylinder with its axis along the link's z."""
    return {"type": "cylinder", "radius": radius, "length": length, "origin": tuple(origin)}


def sphere(radius, origin=(0.0, 0.0, 0.0)):
    return {"type": "sphere", "radius": radius, "origin": tuple(origin)}


def solid_inertia(shape, mass):
    """Principal moments (ixx, iyy, izz) of a homogeneous solid about its centre."""
    if shape["type"] == "box":
        a, b, c = shape["size"]
        k = mass / 12.0
        return (k * (b * b + c * c), k * (a * a + c * c), k * (a * a + b * b))
    if shape["type"] == "cylinder":
        r, h = shape["radius"], shape["length"]
        i_side = mass * (3.0 * r * r + h * h) / 12.0
        return (i_side, i_side, 0.5 * mass * r * r)
    if shape["type"] == "sphere":
        i = 0.4 * mass * shape["radius"] ** 2
        return (i, i, i)
    raise ValueError(shape["type"])


def link(name, shape=None, mass=0.0, material="grey", collision=False):
    return {
        "name": name,
        "shape": shape,
        "mass": mass,
        "material": material,
        "collision": collision,
    }


def joint(name, parent, child, axis=None, origin=(0.0, 0.0, 0.0), limit=None, effort=0.0):
    kind = "fixed" if axis is None else "revolute"
    return {
        "name": name,
        "type": kind,
        "parent": parent,
        "child": child,
        "axis": axis,
        "origin": tuple(origin),
        "limit": limit,
        "effort": effort,
    }


# ---------------------------------------------------------------- robot description
def leg(p: str, side: float):
    """Links and joints of one leg; side = +1 (left) or -1 (right)."""
    foot_colour = "blue" if side > 0 else "red"
    hip_roll = (-0.4, 0.8) if side > 0 else (-0.8, 0.4)
    links = [
        link(f"{p}hip_yaw_link", cylinder(0.015, 0.03, (0.0, 0.0, 0.015)), 0.06, "dark_grey"),
        link(f"{p}hip_roll_link", box((0.04, 0.03, 0.03)), 0.06, "dark_grey"),
        link(f"{p}thigh", cylinder(0.022, THIGH, (0.0, 0.0, -THIGH / 2)), 0.35),
        link(f"{p}shank", cylinder(0.020, SHANK, (0.0, 0.0, -SHANK / 2)), 0.25, collision=True),
        link(f"{p}ankle_link", box((0.04, 0.03, 0.03)), 0.06, "dark_grey"),
        link(
            f"{p}foot",
            box(FOOT_SIZE, (0.0, 0.0, -ANKLE_TO_SOLE + FOOT_SIZE[2] / 2)),
            0.15,
            foot_colour,
            collision=True,
        ),
        link(f"{p}sole"),
    ]
    e = LEG_EFFORT
    joints = [
        joint(
            f"{p}hip_yaw",
            "pelvis",
            f"{p}hip_yaw_link",
            "z",
            (0.0, side * HIP_Y, 0.0),
            (-0.8, 0.8),
            e,
        ),
        joint(
            f"{p}hip_roll", f"{p}hip_yaw_link", f"{p}hip_roll_link", "x", limit=hip_roll, effort=e
        ),
        joint(f"{p}hip_pitch", f"{p}hip_roll_link", f"{p}thigh", "y", limit=(-1.8, 0.8), effort=e),
        joint(f"{p}knee", f"{p}thigh", f"{p}shank", "y", (0.0, 0.0, -THIGH), (0.0, 2.3), e),
        joint(
            f"{p}ankle_pitch",
            f"{p}shank",
            f"{p}ankle_link",
            "y",
            (0.0, 0.0, -SHANK),
            (-1.2, 1.0),
            e,
        ),
        joint(f"{p}ankle_roll", f"{p}ankle_link", f"{p}foot", "x", limit=(-0.6, 0.6), effort=e),
        joint(f"{p}sole_fixed", f"{p}foot", f"{p}sole", origin=(0.0, 0.0, -ANKLE_TO_SOLE)),
    ]
    return links, joints


def arm(p: str, side: float):
    shoulder_roll = (-0.3, 2.0) if side > 0 else (-2.0, 0.3)
    links = [
        link(f"{p}shoulder_link", box((0.03, 0.03, 0.03)), 0.05, "dark_grey"),
        link(f"{p}upper_arm", cylinder(0.018, UPPER_ARM, (0.0, 0.0, -UPPER_ARM / 2)), 0.12),
        link(f"{p}elbow_link", sphere(0.015), 0.04, "dark_grey"),
        link(f"{p}forearm", cylinder(0.016, FOREARM, (0.0, 0.0, -FOREARM / 2)), 0.10),
        link(f"{p}hand"),
    ]
    e = ARM_EFFORT
    joints = [
        joint(
            f"{p}shoulder_pitch",
            "chest",
            f"{p}shoulder_link",
            "y",
            (0.0, side * SHOULDER_Y, SHOULDER_Z),
            (-3.0, 3.0),
            e,
        ),
        joint(
            f"{p}shoulder_roll",
            f"{p}shoulder_link",
            f"{p}upper_arm",
            "x",
            limit=shoulder_roll,
            effort=e,
        ),
        joint(
            f"{p}elbow_yaw",
            f"{p}upper_arm",
            f"{p}elbow_link",
            "z",
            (0.0, 0.0, -UPPER_ARM),
            (-1.6, 1.6),
            e,
        ),
        joint(f"{p}elbow_pitch", f"{p}elbow_link", f"{p}forearm", "y", limit=(-2.2, 0.0), effort=e),
        joint(f"{p}hand_fixed", f"{p}forearm", f"{p}hand", origin=(0.0, 0.0, -FOREARM)),
    ]
    return links, joints


def robot():
    """(links, joints) in URDF file order (see the module docstring for pinocchio's order)."""
    links = [link("pelvis", box((0.07, 0.13, 0.05), (0.0, 0.0, 0.005)), 0.8)]
    joints = []
    for p, side in (("l_", 1.0), ("r_", -1.0)):
        lk, jt = leg(p, side)
        links += lk
        joints += jt
    links += [
        link("torso_yaw_link", cylinder(0.025, 0.02, (0.0, 0.0, 0.01)), 0.08, "dark_grey"),
        link("chest", box((0.09, 0.14, 0.16), (0.0, 0.0, 0.08)), 1.2),
    ]
    joints += [
        joint(
            "torso_yaw",
            "pelvis",
            "torso_yaw_link",
            "z",
            (0.0, 0.0, TORSO_Z),
            (-1.0, 1.0),
            TORSO_EFFORT,
        ),
        joint(
            "torso_pitch", "torso_yaw_link", "chest", "y", limit=(-0.5, 0.8), effort=TORSO_EFFORT
        ),
    ]
    for p, side in (("l_", 1.0), ("r_", -1.0)):
        lk, jt = arm(p, side)
        links += lk
        joints += jt
    links += [
        link(
            "neck_link",
            cylinder(0.015, NECK_PITCH_Z, (0.0, 0.0, NECK_PITCH_Z / 2)),
            0.05,
            "dark_grey",
        ),
        link("head_link", sphere(0.05, (0.0, 0.0, 0.05)), 0.35, "white"),
        link("head"),
    ]
    joints += [
        joint("neck_yaw", "chest", "neck_link", "z", (0.0, 0.0, NECK_Z), (-1.5, 1.5), HEAD_EFFORT),
        joint(
            "neck_pitch",
            "neck_link",
            "head_link",
            "y",
            (0.0, 0.0, NECK_PITCH_Z),
            (-0.7, 0.9),
            HEAD_EFFORT,
        ),
        joint("head_fixed", "head_link", "head", origin=HEAD_FRAME),
    ]
    return links, joints


# ---------------------------------------------------------------- URDF writer
def _geometry_xml(shape, indent):
    t = shape["type"]
    if t == "box":
        g = f'<box size="{vec(shape["size"])}"/>'
    elif t == "cylinder":
        g = f'<cylinder radius="{fmt(shape["radius"])}" length="{fmt(shape["length"])}"/>'
    else:
        g = f'<sphere radius="{fmt(shape["radius"])}"/>'
    return [f"{indent}<geometry>", f"{indent}  {g}", f"{indent}</geometry>"]


def _link_xml(lk):
    out = [f'  <link name="{lk["name"]}">']
    shape = lk["shape"]
    if lk["mass"] > 0.0:
        ixx, iyy, izz = solid_inertia(shape, lk["mass"])
        out += [
            "    <inertial>",
            f'      <origin xyz="{vec(shape["origin"])}" rpy="0 0 0"/>',
            f'      <mass value="{fmt(lk["mass"])}"/>',
            f'      <inertia ixx="{fmt(ixx)}" ixy="0" ixz="0" iyy="{fmt(iyy)}" iyz="0"'
            f' izz="{fmt(izz)}"/>',
            "    </inertial>",
        ]
    if shape is not None:
        for tag in ("visual", "collision") if lk["collision"] else ("visual",):
            out += [f"    <{tag}>", f'      <origin xyz="{vec(shape["origin"])}" rpy="0 0 0"/>']
            out += _geometry_xml(shape, "      ")
            if tag == "visual":
                out.append(f'      <material name="{lk["material"]}"/>')
            out.append(f"    </{tag}>")
    out.append("  </link>")
    return out


def _joint_xml(jt):
    out = [
        f'  <joint name="{jt["name"]}" type="{jt["type"]}">',
        f'    <parent link="{jt["parent"]}"/>',
        f'    <child link="{jt["child"]}"/>',
        f'    <origin xyz="{vec(jt["origin"])}" rpy="0 0 0"/>',
    ]
    if jt["type"] == "revolute":
        lo, hi = jt["limit"]
        out += [
            f'    <axis xyz="{vec(AXES[jt["axis"]])}"/>',
            f'    <limit lower="{fmt(lo)}" upper="{fmt(hi)}" effort="{fmt(jt["effort"])}"'
            f' velocity="{fmt(VELOCITY)}"/>',
            '    <dynamics damping="0" friction="0"/>',
        ]
    out.append("  </joint>")
    return out


def build_urdf() -> str:
    links, joints = robot()
    out = [
        '<?xml version="1.0"?>',
        "<!-- Generated by qpgait/robot/data/make_paper24.py; do not edit by hand. -->",
        f'<robot name="{ROBOT_NAME}">',
    ]
    for name, rgba in MATERIALS.items():
        out += [f'  <material name="{name}">', f'    <color rgba="{vec(rgba)}"/>', "  </material>"]
    for lk in links:
        out += _link_xml(lk)
    for jt in joints:
        out += _joint_xml(jt)
    out.append("</robot>")
    return "\n".join(out) + "\n"


def write_urdf(path=DEFAULT_OUTPUT) -> Path:
    path = Path(path)
    path.write_text(build_urdf(), encoding="utf-8", newline="\n")
    return path


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "output",
        nargs="?",
        default=str(DEFAULT_OUTPUT),
        help="URDF file to write (default: paper24.urdf next to this script)",
    )
    args = parser.parse_args(argv)
    print(write_urdf(args.output))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
