"""Frame lookup by name when a URDF gives a joint and a link the same name.

pinocchio's ``model.getFrameId(name)`` refuses a name that several frames carry ("Several frames
match the filter"): a URDF may name a joint and its child link alike (ANYmal's ``LF_HAA``), and
pinocchio makes a frame of each. A spec's frame names a place on the robot, so the link wins.
"""

from __future__ import annotations

import pinocchio as pin

#: which frame a shared name means, first match wins: the link, a frame added on it, the joint
_PREFERENCE = (
    pin.FrameType.BODY,
    pin.FrameType.OP_FRAME,
    pin.FrameType.JOINT,
    pin.FrameType.FIXED_JOINT,
    pin.FrameType.SENSOR,
)


def frame_id(model: pin.Model, name: str) -> int:
    """The id of the frame called ``name``: the link's frame where a joint shares its name.

    Raises:
        ValueError: no frame has that name (``model.getFrameId`` would return ``model.nframes``).
    """
    for kind in _PREFERENCE:
        if model.existFrame(name, kind):
            return model.getFrameId(name, kind)
    if not model.existFrame(name):
        raise ValueError(f"no frame named {name!r} in the model")
    return model.getFrameId(name)


def reduced_model(full: pin.Model, joint_ids: list[int], q_ref, source: str) -> pin.Model:
    """``pin.buildReducedModel(full, joint_ids, q_ref)``, its refusal as one line naming ``source``.

    pinocchio cannot lock joints of a model whose joint and link frames share names (it looks the
    joints' frames up by name): that is a property of the URDF, said as such.

    Raises:
        RobotSpecError: pinocchio refused.
    """
    from qpgait.errors import RobotSpecError

    try:
        return pin.buildReducedModel(full, joint_ids, q_ref)
    except ValueError as exc:
        shared = sorted({f.name for f in full.frames if sum(g.name == f.name for g in full.frames) > 1})
        listed = ", ".join(shared[:4]) + (" ..." if len(shared) > 4 else "")
        why = f" (names shared by a joint and a link: {listed})" if shared else ""
        msg = f"pinocchio cannot lock joints of this model: {exc}{why}"
        raise RobotSpecError(msg, source=source) from None
