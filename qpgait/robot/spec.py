"""Robot spec files: the small YAML that turns any humanoid URDF into a qpgait robot.

Format (all keys but ``home``, ``locked`` and ``extra_frames`` required)::

    name: talos
    urdf: example-robot-data:talos_data/robots/talos_reduced.urdf   # or a path relative to the spec
    limbs:                       # joint names, hip to ankle for legs; lists may be empty
      left_leg: [...]
      right_leg: [...]
      left_arm: [...]
      right_arm: [...]
      torso: [...]
      head: [...]
    frames:                      # frame names of the URDF (or of extra_frames)
      left_foot: left_sole_link
      right_foot: right_sole_link
      left_hand: gripper_left_base_link
      right_hand: gripper_right_base_link
      head: rgbd_link
      base: base_link            # must be the URDF's root link
    home: {leg_left_4_joint: 0.86, ...}   # rad; joints not named are 0
    locked: [gripper_left_joint]         # held at home and removed from the model
    extra_frames:                        # optional operational frames added to the model
      head_point: {parent: head_link, xyz: [0.0, 0.0, 0.1], rpy: [0, 0, 0]}
    limits: {leg_left_4_joint: [0.0, 2.6]}   # rad: joint limits replacing the URDF's (checked with home)
    feet:                                # optional: the soles (else found in the URDF's collisions)
      sole_offset: [0.035, 0.0, -0.035]  # left sole centre in the left foot frame [m]
      length: 0.2                        # [m]
      width: 0.08                        # [m]
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from qpgait.errors import InputError, RobotSpecError

LIMB_KEYS = ("left_leg", "right_leg", "left_arm", "right_arm", "torso", "head")
FRAME_KEYS = ("left_foot", "right_foot", "left_hand", "right_hand", "head", "base")

class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

class Limbs(_Strict):
    """Joint names of each limb (legs hip→ankle, 6 joints each)."""

    left_leg: list[str]
    right_leg: list[str]
    left_arm: list[str] = Field(default_factory=list)
    right_arm: list[str] = Field(default_factory=list)
    torso: list[str] = Field(default_factory=list)
    head: list[str] = Field(default_factory=list)

    @field_validator("left_leg", "right_leg")
    @classmethod
    def _six(cls, v: list[str]) -> list[str]:
        if len(v) < 3:
            raise ValueError(f"a leg needs at least 3 joints (hip to ankle), got {len(v)}")
        return v

class Frames(_Strict):
    """Operational frames: feet (sole or ankle), hands, head point, base."""

    left_foot: str
    right_foot: str
    left_hand: str | None = None
    right_hand: str | None = None
    head: str | None = None
    base: str

#: A finite offset of an added frame from its parent [m or rad] (NaN, infinity and > 100 rejected).
_Offset = Annotated[float, Field(allow_inf_nan=False, ge=-100.0, le=100.0)]

#: A finite home joint position [rad, or m for a prismatic joint].
_Home = Annotated[float, Field(allow_inf_nan=False, ge=-1e3, le=1e3)]

class ExtraFrame(_Strict):
    """A frame added to the model, rigidly attached to an existing frame."""

    parent: str
    xyz: tuple[_Offset, _Offset, _Offset] = (0.0, 0.0, 0.0)
    rpy: tuple[_Offset, _Offset, _Offset] = (0.0, 0.0, 0.0)

#: largest sole length or width [m] and sole offset from the foot frame [m] (feet of 1e300 m
#: overflow the support polygon's arithmetic)
MAX_SOLE_SIZE = 10.0
_SoleOffset = Annotated[float, Field(allow_inf_nan=False, ge=-MAX_SOLE_SIZE, le=MAX_SOLE_SIZE)]

class Feet(_Strict):
    """The soles (see :mod:`qpgait.robot.soles`); every field optional, the rest found in the URDF.

    Attributes:
        sole_offset: centre of the left sole in the left foot frame [m]; the right foot uses
            ``[x, -y, z]``.
        length: sole length along the foot's x axis [m], in (0, 10].
        width: sole width along its y axis [m], in (0, 10].
    """

    sole_offset: tuple[_SoleOffset, _SoleOffset, _SoleOffset] | None = None
    length: float | None = Field(None, gt=0, le=MAX_SOLE_SIZE, allow_inf_nan=False)
    width: float | None = Field(None, gt=0, le=MAX_SOLE_SIZE, allow_inf_nan=False)

class RobotSpec(_Strict):
    """A validated robot spec (see the module docstring for the YAML format)."""

    name: str
    urdf: str
    limbs: Limbs
    frames: Frames
    home: dict[str, _Home] = Field(default_factory=dict)
    locked: list[str] = Field(default_factory=list)
    extra_frames: dict[str, ExtraFrame] = Field(default_factory=dict)
    feet: Feet = Field(default_factory=Feet)
    limits: dict[str, tuple[_Home, _Home]] = Field(default_factory=dict)
    description: str = ""

def _format_validation_error(err: ValidationError, source: str) -> RobotSpecError:
    """One line as for scenario files: the field, the given value, what is allowed (an unknown
    field with the nearest valid name and the section's fields)."""
    from qpgait.messages import format_validation_error

    return format_validation_error(err, RobotSpec, source, error_class=RobotSpecError)

def load_spec(path: str | Path) -> tuple[RobotSpec, Path]:
    """Read and validate a robot spec YAML file; returns the spec and its resolved path."""
    path = Path(path)
    src = str(path)
    if not path.is_file():
        raise RobotSpecError("robot spec file not found", source=src)
    from qpgait.yamlio import load_yaml_file

    try:  # bounded: size, UTF-8, nesting, aliases, duplicate keys
        doc: Any = load_yaml_file(path, what="robot spec")
    except RobotSpecError:
        raise
    except InputError as exc:
        raise RobotSpecError(str(exc)) from None
    if not isinstance(doc, dict):
        raise RobotSpecError(
            f"the document must be a mapping, got {type(doc).__name__}", source=src
        )
    try:
        spec = RobotSpec.model_validate(doc)
    except ValidationError as exc:
        raise _format_validation_error(exc, src) from None
    return spec, path.resolve()
