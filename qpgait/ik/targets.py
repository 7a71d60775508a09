"""Task targets of one IK knot, in the world frame (SI units)."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from qpgait.errors import ParameterError
from qpgait.kinematics.stance import POINT_KEYS

_NO_FRAMES: Mapping[str, np.ndarray] = MappingProxyType({})
_SHAPES = {"R_world_base": (3, 3), "T_world_swing": (4, 4), "p_world_com": (3,), "q_posture": None}


def _frozen(name: str, value, shape: tuple[int, ...] | None) -> np.ndarray:
    if type(value) is np.ndarray and value.dtype == np.float64:
        a = value.copy()  # always a copy: the caller's array is never aliased
    else:
        try:
            a = np.array(value, dtype=float)
        except (TypeError, ValueError):
            raise ParameterError(f"got {value!r}; must be an array of numbers", field=name) from None
    if shape is not None and a.shape != shape:
        raise ParameterError(f"got shape {a.shape}; must be {shape}", field=name)
    if shape is None and a.ndim != 1:
        raise ParameterError(f"got shape {a.shape}; must be a vector (nq,)", field=name)
    return _locked(a)


def _locked(a: np.ndarray) -> np.ndarray:
    """A read-only view of ``a`` (made read-only too): numpy refuses to make the view writeable
    again (``flags.writeable = True``) while its base is read-only, as it would for ``a`` itself."""
    a.flags.writeable = False
    return a.view()


#: how far from orthonormal (‖RᵀR − I‖, max entry) a rotation target may be: round-off, not a mistake
ROTATION_TOLERANCE = 1e-6


def _check_rotation(name: str, R: np.ndarray) -> None:
    """A rotation matrix (orthonormal, determinant +1), else a ParameterError naming ``name``
    (NaN or infinite entries are left to the solver's update, which refuses them)."""
    if not np.all(np.isfinite(R)):
        return
    off = float(np.max(np.abs(R.T @ R - np.eye(3))))
    if off > ROTATION_TOLERANCE or np.linalg.det(R) < 0.0:
        raise ParameterError(
            f"not a rotation matrix (|RᵀR − I| up to {off:.2g}, det {np.linalg.det(R):+.3g}); must be "
            "orthonormal with determinant +1",
            field=name,
        )


def _check_transform(name: str, T: np.ndarray) -> None:
    """A rigid transform: rotation block, bottom row [0, 0, 0, 1]."""
    if np.all(np.isfinite(T)) and not np.array_equal(T[3], [0.0, 0.0, 0.0, 1.0]):
        raise ParameterError(f"got bottom row {T[3].tolist()}; must be [0, 0, 0, 1]", field=name)
    _check_rotation(name, T[:3, :3])


@dataclass(frozen=True, eq=False)
class Targets:
    """World-frame targets of the chapter's row blocks; a None field means "no target".

    Immutable: every array is copied on construction and read-only, so a target cannot change
    under a solver that cached what it computed from it. Make a changed copy with
    :meth:`replace` (``targets.replace(p_world_com=p)``).

    Attributes:
        R_world_base: base (pelvis) orientation target, 3×3.
        T_world_swing: swing foot frame pose target, 4×4.
        p_world_com: centre-of-mass position target [m], (3,).
        points: frame-origin position targets [m] by key (``left_hand``, ``right_hand``, ``head``).
        q_posture: posture regularisation target [rad], (nq,).
        frames: targets of the stack's frame tasks by task name: (3,) position [m], 3×3
            orientation or 4×4 pose, as the task's ``type``.

    Raises:
        ParameterError: a target of the wrong shape or not numbers, a rotation that is not one,
            or a ``points`` key other than ``left_hand``, ``right_hand``, ``head`` (non-finite
            targets are refused by the solver's update, which leaves the posture unchanged).
    """

    R_world_base: np.ndarray | None = None
    T_world_swing: np.ndarray | None = None
    p_world_com: np.ndarray | None = None
    points: Mapping[str, np.ndarray] = field(default_factory=dict)
    q_posture: np.ndarray | None = None
    frames: Mapping[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name, shape in _SHAPES.items():
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, _frozen(name, value, shape))
        if self.R_world_base is not None:
            _check_rotation("R_world_base", self.R_world_base)
        if self.T_world_swing is not None:
            _check_transform("T_world_swing", self.T_world_swing)
        for name in ("points", "frames"):
            table = getattr(self, name)
            if not isinstance(table, Mapping):
                raise ParameterError(f"got {type(table).__name__}; must be a mapping of arrays", field=name)
            if name == "points":
                unknown = [k for k in table if k not in POINT_KEYS]
                if unknown:
                    raise ParameterError(
                        f"got key {unknown[0]!r}; must be one of {', '.join(POINT_KEYS)}", field=name
                    )
            copied = {
                str(k): _frozen(f"{name}.{k}", v, (3,) if name == "points" else np.shape(v))
                for k, v in table.items()
            }
            object.__setattr__(self, name, MappingProxyType(copied))

    def __reduce__(self):
        # (a mapping proxy cannot be pickled or deep-copied: rebuild from plain dictionaries,
        # without checking again what was checked, or made by the knot loop, already)
        fields = (self.R_world_base, self.T_world_swing, self.p_world_com, dict(self.points), self.q_posture)
        return (type(self)._owned, (*fields, dict(self.frames)))

    @classmethod
    def _owned(
        cls,
        R_world_base: np.ndarray,
        T_world_swing: np.ndarray,
        p_world_com: np.ndarray,
        points: dict[str, np.ndarray],
        q_posture: np.ndarray | None = None,
        frames: dict[str, np.ndarray] | None = None,
    ) -> Targets:
        """Targets from float64 arrays of the right shapes that nothing else refers to (the
        knot loops' fresh results, an unpickled copy's): made read-only in place instead of
        copied and checked."""
        obj = object.__new__(cls)
        for name, value in (
            ("R_world_base", R_world_base),
            ("T_world_swing", T_world_swing),
            ("p_world_com", p_world_com),
            ("q_posture", q_posture),
        ):
            object.__setattr__(obj, name, None if value is None else _locked(value))
        points = {k: _locked(v) for k, v in points.items()}
        frames = {k: _locked(v) for k, v in (frames or {}).items()}
        object.__setattr__(obj, "points", MappingProxyType(points))
        object.__setattr__(obj, "frames", MappingProxyType(frames) if frames else _NO_FRAMES)
        return obj

    def replace(self, **changes) -> Targets:
        """A copy with some targets changed (the others shared: they are read-only)."""
        return dataclasses.replace(self, **changes)

