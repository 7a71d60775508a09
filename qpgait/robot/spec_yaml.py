"""A drafted robot spec written as YAML, with comments for the user to check (``qpgait robot init``)."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from qpgait.robot.spec import LIMB_KEYS

if TYPE_CHECKING:
    from qpgait.robot.draft import Draft

__all__ = ["spec_yaml"]

_PLAIN = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-/:]*$")
_RESERVED = {"true", "false", "yes", "no", "on", "off", "null", "y", "n", "~"}


def _s(value: str) -> str:
    if _PLAIN.match(value) and value.lower() not in _RESERVED and not value.endswith(":"):
        return value
    import json

    return json.dumps(value)


def _num(v: float) -> str:
    txt = f"{v:.6g}"
    return txt if ("." in txt or "e" in txt) else txt + ".0"


def _flow(items: list[str]) -> str:
    return "[" + ", ".join(_s(i) for i in items) + "]"


def spec_yaml(draft: Draft, *, header: str = "") -> str:
    """The drafted spec as YAML with comments for the user to check and edit."""
    d = draft.doc
    lines = []
    if header:
        lines += [f"# {h}" if h else "#" for h in header.splitlines()]
    lines += [
        "# Drafted by `qpgait robot init`: check every guess (see docs/robots.md), then",
        "# `qpgait robot check THIS_FILE`. Units: m, rad.",
        f"name: {_s(d['name'])}",
        f"description: {_s(d['description'])}",
        f"urdf: {_s(d['urdf'])}",
        "limbs:                 # joint names; legs hip → ankle (from the kinematic tree)",
    ]
    for key in LIMB_KEYS:
        lines.append(f"  {key}: {_flow(d['limbs'][key])}")
    lines.append("frames:                # links of the URDF or extra_frames below")
    notes = {
        "left_foot": "the lowest link of the left leg (the sole is found from its collision geometry)",
        "right_foot": "the lowest link of the right leg",
        "left_hand": "end of the left arm",
        "right_hand": "end of the right arm",
        "head": "a point at the head",
        "base": "the URDF's root link (required)",
    }
    for key in ("left_foot", "right_foot", "left_hand", "right_hand", "head", "base"):
        v = d["frames"].get(key)
        if v is None and key == "head" and "head_point" in d["extra_frames"]:
            lines.append(
                "  # head: head_point    # no neck joints: no head task (uncomment to track the point)"
            )
        elif v is None:
            lines.append(f"  # {key}: none found")
        else:
            lines.append(f"  {key}: {_s(v)}    # {notes[key]}")
    lines.append(f"home:                  # {draft.comments.get('home', 'rad')}")
    for jn, v in d["home"].items():
        lines.append(f"  {_s(jn)}: {_num(v)}")
    if not d["home"]:
        lines[-1] = "home: {}"
    if d["locked"]:
        lines.append(
            "locked:                # held at home, removed from the model (grippers, fingers, mimic joints)"
        )
        for jn in d["locked"]:
            lines.append(f"  - {_s(jn)}")
    else:
        lines.append("locked: []")
    if d["extra_frames"]:
        lines.append("extra_frames:          # frames added by qpgait robot init")
        for fn, e in d["extra_frames"].items():
            xyz = ", ".join(_num(v) for v in e["xyz"])
            rpy = ", ".join(_num(v) for v in e["rpy"])
            lines.append(f"  {_s(fn)}: {{parent: {_s(e['parent'])}, xyz: [{xyz}], rpy: [{rpy}]}}")
    if d.get("feet"):
        f = d["feet"]
        lines.append("feet:                  # the soles: no collision geometry on the feet; check these")
        if f.get("sole_offset") is not None:
            lines.append(
                f"  sole_offset: [{', '.join(_num(v) for v in f['sole_offset'])}]"
                "   # left sole centre in the left foot frame"
            )
        for k in ("length", "width"):
            if f.get(k) is not None:
                lines.append(f"  {k}: {_num(f[k])}")
    else:
        lines.append(
            "# feet: {sole_offset: [x, y, z], length: L, width: W}"
            "   # optional: the soles, else found in the URDF"
        )
    return "\n".join(lines) + "\n"
