"""The robots of ``qpgait bench --scaling`` (:data:`SCALING_ROBOTS`, 13 to 55 DOF) and how each is
loaded: the built-in robots, the example specs, and variants with more joints free (Talos with
its grippers, Talos and Romeo with every finger joint, the G1 with its hands, the iCub with its
neck), built in a temporary folder from the built-in or example specs. Where the URDF couples the
fingers by ``<mimic>`` (Talos, Romeo), the couplings are dropped from a copy of the URDF, so that
each finger joint is a DOF of its own: a probe of the cost per DOF, not a model of those hands.
"""

from __future__ import annotations

import copy
import logging
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from qpgait.errors import InputError, UnknownNameError

log = logging.getLogger(__name__)

__all__ = [
    "NOT_LOADED",
    "SCALING_ROBOTS",
    "ScalingRobot",
    "load_scaling_robot",
    "scaling_robot_names",
    "select_robots",
]

NOT_LOADED = "not loaded"
_ROOT = Path(__file__).resolve().parents[2]  # the project's top folder in a checkout


@dataclass(frozen=True)
class ScalingRobot:
    """One point of the scaling figure.

    Attributes:
        key: the name in the figure, the table and ``--robots``.
        scenario: the scenario walked (path relative to the project's top folder), or
            ``romeo`` for the built-in scaled walk of Romeo (:func:`_romeo_scenario`).
        variant: how the scenario's robot is changed (None = the scenario's own robot).
        family: robots of one family differ only by the joints freed (one hardware, one task set).
        note: what the point is, for the table and the JSON.
    """

    key: str
    scenario: str
    variant: str | None
    family: str
    note: str


SCALING_ROBOTS: tuple[ScalingRobot, ...] = (
    ScalingRobot(
        "alexander",
        "examples/scenarios/alexander_walk.yaml",
        None,
        "alexander",
        "example spec: legs and a spine joint, no arms or head",
    ),
    ScalingRobot("paper24", "scenarios/paper24.yaml", None, "paper24", "built-in, the chapter's robot"),
    ScalingRobot("g1", "scenarios/g1_walk.yaml", None, "g1", "built-in"),
    ScalingRobot("icub", "examples/scenarios/icub_walk.yaml", None, "icub", "example spec (icub_reduced)"),
    ScalingRobot("talos", "scenarios/talos_walk.yaml", None, "talos", "built-in (grippers locked)"),
    ScalingRobot(
        "romeo",
        "romeo",
        "romeo",
        "romeo",
        "romeo.urdf, spec drafted by qpgait robot init (fingers locked), steps 0.09 × leg",
    ),
    ScalingRobot(
        "icub_neck",
        "examples/scenarios/icub_walk.yaml",
        "icub_neck",
        "icub",
        "icub.urdf: the example spec with the 3 neck joints free",
    ),
    ScalingRobot(
        "talos_grippers",
        "scenarios/talos_walk.yaml",
        "talos_grippers",
        "talos",
        "talos_reduced with both grippers unlocked",
    ),
    ScalingRobot(
        "g1_hands", "scenarios/g1_walk.yaml", "g1_hands", "g1", "g1_29dof_with_hand: the 14 hand joints free"
    ),
    ScalingRobot(
        "talos_fingers",
        "scenarios/talos_walk.yaml",
        "talos_fingers",
        "talos",
        "talos_full_v2, grippers unlocked, <mimic> dropped: every finger joint free",
    ),
    ScalingRobot(
        "romeo_fingers",
        "romeo",
        "romeo_fingers",
        "romeo",
        "romeo.urdf, <mimic> dropped: every finger joint free, steps 0.09 × leg",
    ),
)

#: Romeo's hand joints (each side's, prefixed L/R): at home 0.05 rad (the thumb's first, −0.05)
_ROMEO_HAND = (
    "Finger21", "Finger22", "Finger23", "Finger31", "Finger32", "Finger33", "Hand", "Finger12",
    "Finger13", "Thumb1", "Thumb2", "Thumb3",
)  # fmt: skip
#: Romeo (example-robot-data romeo.urdf), drafted by ``qpgait robot init`` (unedited but for the
#: URDF reference): 31 DOF with its 24 finger joints locked.
_ROMEO_SPEC: dict[str, Any] = {
    "name": "romeo",
    "urdf": "example-robot-data:romeo_description/urdf/romeo.urdf",
    "limbs": {
        "left_leg": ["LHipYaw", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll"],
        "right_leg": ["RHipYaw", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll"],
        "left_arm": [
            "LShoulderPitch",
            "LShoulderYaw",
            "LElbowRoll",
            "LElbowYaw",
            "LWristRoll",
            "LWristYaw",
            "LWristPitch",
        ],
        "right_arm": [
            "RShoulderPitch",
            "RShoulderYaw",
            "RElbowRoll",
            "RElbowYaw",
            "RWristRoll",
            "RWristYaw",
            "RWristPitch",
        ],
        "torso": ["TrunkYaw"],
        "head": ["NeckYaw", "NeckPitch", "HeadPitch", "HeadRoll"],
    },
    "frames": {
        "left_foot": "l_sole",
        "right_foot": "r_sole",
        "left_hand": "l_wrist",
        "right_hand": "r_wrist",
        "head": "head_point",
        "base": "base_link",
    },
    "home": {
        "LHipPitch": -0.3864,
        "LKneePitch": 0.7316,
        "LAnklePitch": -0.3452,
        "RHipPitch": -0.3864,
        "RKneePitch": 0.7316,
        "RAnklePitch": -0.3452,
        "LElbowYaw": -0.35,
        "RElbowYaw": 0.35,
        **{f"{s}{j}": 0.05 for s in "LR" for j in _ROMEO_HAND if j != "Thumb1"},
        "LThumb1": -0.05,
        "RThumb1": -0.05,
    },
    "locked": [f"{s}{j}" for s in "LR" for j in _ROMEO_HAND],
    "extra_frames": {
        "head_point": {"parent": "HeadRollLink", "xyz": [0.1342, 0.0, 0.0273], "rpy": [0.0, 0.0, 0.0]}
    },
}
_ROMEO_LEG_M = 0.678  # hip centre to sole, as qpgait measures it


def _romeo_scenario(spec_path: Path) -> dict[str, Any]:
    """Romeo's walk, scaled from the defaults as the example walks are (``docs/robots.md``: lift
    0.05 × leg, durations × √(leg / 0.281 m), knots × leg / 0.281 m) but with steps of 0.09 × leg:
    at the examples' 0.18 × leg its ankle pitch limit (−0.52 rad) leaves knots unsolved."""
    s = _ROMEO_LEG_M / 0.281
    return {
        "name": "romeo_walk",
        "description": "Romeo walks forward, steps scaled to its legs (qpgait bench --scaling)",
        "robot": str(spec_path),
        "gait": {
            "steps": 6,
            "step_length": round(0.09 * _ROMEO_LEG_M, 4),
            "lift": round(0.05 * _ROMEO_LEG_M, 4),
            "single_support": round(0.42 * math.sqrt(s), 3),
            "double_support": round(0.12 * math.sqrt(s), 3),
            "knots_per_step": round(27 * s),
            "hold_knots": round(3 * s),
        },
    }


def _find(rel: str) -> Path:
    """A project file, from the current folder first, then from the project's top folder."""
    for p in (Path(rel), _ROOT / rel):
        if p.is_file():
            return p.resolve()
    raise InputError(f"{rel} not found (run from the project's top folder)", field="--scaling")


def _read(path: Path) -> dict[str, Any]:
    return yaml.safe_load(path.read_text(encoding="utf-8"))


def _without_mimic(urdf: str, out: Path) -> Path:
    """A copy of an example-robot-data URDF without its ``<mimic>`` couplings."""
    from qpgait.robot.resources import resolve_urdf

    text = resolve_urdf(urdf, out).read_text(encoding="utf-8")
    out.mkdir(parents=True, exist_ok=True)
    path = out / Path(urdf.split(":", 1)[-1]).name.replace(".urdf", "_nomimic.urdf")
    path.write_text(re.sub(r"<mimic\b[^>]*/>", "", text), encoding="utf-8")
    return path


def _free_homes(spec: dict[str, Any], spec_dir: Path) -> dict[str, Any]:
    """Homes of joints in no limb and not locked (grippers, fingers, a neck the spec leaves out):
    the middle of their range where the spec's home (default 0) is within 5 % of a limit."""
    import pinocchio as pin

    from qpgait.robot.resources import resolve_urdf

    model = pin.buildModelFromUrdf(str(resolve_urdf(spec["urdf"], spec_dir)))
    limbs = {j for joints in spec["limbs"].values() for j in joints}
    home = dict(spec.get("home") or {})
    for jid in range(1, model.njoints):
        name = model.names[jid]
        if name in limbs or name in spec.get("locked", []) or model.nqs[jid] != 1:
            continue
        i = model.idx_qs[jid]
        lo, hi = float(model.lowerPositionLimit[i]), float(model.upperPositionLimit[i])
        q = float(home.get(name, 0.0))
        if (
            np.isfinite(lo)
            and np.isfinite(hi)
            and hi > lo
            and not (lo + 0.05 * (hi - lo) <= q <= hi - 0.05 * (hi - lo))
        ):
            home[name] = round(0.5 * (lo + hi), 4)
    return home


def _variant_spec(variant: str, scenario_path: Path | None, tmp: Path) -> dict[str, Any]:
    """The robot spec (a mapping) of a variant; URDF copies go to ``tmp``."""
    from qpgait.robot.resources import DATA_DIR

    if variant in ("romeo", "romeo_fingers"):
        spec = copy.deepcopy(_ROMEO_SPEC)
        if variant == "romeo_fingers":
            spec["urdf"] = str(_without_mimic(spec["urdf"], tmp))
            spec["locked"] = []
    elif variant in ("talos_grippers", "talos_fingers"):
        spec = _read(DATA_DIR / "talos.yaml")
        spec["locked"] = []
        if variant == "talos_fingers":
            spec["urdf"] = str(_without_mimic("example-robot-data:talos_data/robots/talos_full_v2.urdf", tmp))
    elif variant == "g1_hands":
        spec = _read(DATA_DIR / "g1.yaml")
        spec["urdf"] = "example-robot-data:g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf"
        # left_rubber_hand of the 29-DOF URDF is left_hand_palm_link here (same placement)
        spec["frames"].update(left_hand="left_hand_palm_link", right_hand="right_hand_palm_link")
    elif variant == "icub_neck":
        assert scenario_path is not None
        spec = _read(scenario_path.parent / str(_read(scenario_path)["robot"]))
        spec["urdf"] = "example-robot-data:icub_description/robots/icub.urdf"
    else:  # pragma: no cover - SCALING_ROBOTS names only the variants above
        raise ValueError(variant)
    spec["name"] = variant
    spec["description"] = f"qpgait bench --scaling variant {variant}"
    spec["home"] = _free_homes(spec, tmp)
    return spec


def load_scaling_robot(
    entry: ScalingRobot, tmp: Path, *, max_steps: int, chapter: bool
) -> tuple[Any, dict | None]:
    """The run setup of one point, and the variant's spec (None for a robot as it ships)."""
    from qpgait.scenario import load_scenario, prepare_run
    from qpgait.scenario.schema import parse_scenario

    spec = None
    if entry.scenario == "romeo":
        spec = _variant_spec(entry.variant or "romeo", None, tmp)
        spec_path = tmp / f"{entry.key}.yaml"
        spec_path.write_text(yaml.safe_dump(spec, sort_keys=False), encoding="utf-8")
        doc = _romeo_scenario(spec_path)
        doc["name"] = f"romeo_walk+{entry.key}" if entry.key != "romeo" else "romeo_walk"
        scenario = parse_scenario(doc, source=f"romeo_walk ({entry.key})", path=tmp / "romeo_walk.yaml")
    else:
        path = _find(entry.scenario)
        if entry.variant is None:
            scenario = load_scenario(path)
        else:
            spec = _variant_spec(entry.variant, path, tmp)
            spec_path = tmp / f"{entry.key}.yaml"
            spec_path.write_text(yaml.safe_dump(spec, sort_keys=False), encoding="utf-8")
            doc = _read(path)
            doc["robot"] = str(spec_path)
            doc["name"] = f"{doc.get('name') or path.stem}+{entry.key}"
            scenario = parse_scenario(doc, source=f"{path} (robot {entry.key})", path=path)
    return prepare_run(scenario, max_steps=max_steps, chapter=chapter), spec


def scaling_robot_names() -> list[str]:
    return [r.key for r in SCALING_ROBOTS]


def select_robots(names: Sequence[str] | None) -> list[ScalingRobot]:
    """The entries of :data:`SCALING_ROBOTS` named (all when ``names`` is empty), in their order.

    Raises:
        UnknownNameError: a name that is not a scaling robot.
    """
    if not names:
        return list(SCALING_ROBOTS)
    known = {r.key: r for r in SCALING_ROBOTS}
    bad = [n for n in names if n not in known]
    if bad:
        raise UnknownNameError(
            f"unknown robot(s) {', '.join(bad)}; allowed: {', '.join(known)}", field="--robots"
        )
    return [r for r in SCALING_ROBOTS if r.key in set(names)]
