r"""Stance-rooted kinematics: the robot re-rooted at its stance foot (the chapter's F-Jacobian).

The robot's model is fixed-base, rooted at its base (pelvis) frame ``B``. While a foot is flat
on the ground it is the root: the stance foot frame ``S`` is fixed in the world ``W``, and the base
pose follows from the stance leg,

.. math:: T_{WB}(q) = T_{WS}\, T_{BS}(q)^{-1}.

A point ``x`` of any other limb is at :math:`p_W = T_{WB}\, p_B(q)`. Its Jacobian has two parts
(the chapter's eqs. 22–25 with its errata corrected: docs/derivations.md):

* columns of the joints that are not in the stance leg: :math:`R_{WB} J_x` — the ordinary
  base-frame Jacobian rotated to the world (the diagonal blocks of eq. 25, torso columns included);
* columns of stance-leg joint ``j`` (unit axis :math:`\omega_j` through point :math:`p_j`, in the
  world): :math:`-\omega_j \times (x - p_j)` for linear rows and :math:`-\omega_j` for angular rows —
  rotating a stance joint by +δ rotates everything on its base side by −δ, since the foot cannot
  move (eqs. 23–24, with the lever arm :math:`x - p_j` that eqs. 20–21 omit).

The CoM Jacobian (eqs. 28–35, without the spurious 1/n of eq. 28) is grouped the same way: for a
stance joint the affected mass is the whole robot minus the links between ``j`` and the foot, so
:math:`J_{COG,j} = -(M_{a,j}/M)\,\omega_j \times (c_{a,j} - p_j)`. Since
:math:`M_{a,j} c_{a,j} = M c - M_{sub,j} c_{sub,j}`, that column equals
:math:`J^{B}_{com,j} - \omega_j \times (c - p_j)`, i.e. the fixed-base CoM Jacobian column (subtree
below ``j``) plus the re-rooting term of the point ``c``; this is how it is computed here, with
pinocchio's subtree CoMs, and the tests check it against the literal grouped form.

The conventional Jacobian of the chapter's eq. 18 is the same set of row blocks with the stance-leg
columns of the swing foot, hands and head rows set to zero (the base orientation and CoM rows keep
them: they are the stance leg's own task).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from qpgait.errors import UnknownNameError
from qpgait.kinematics import kernels
from qpgait.robot import Robot

BLOCK_ROWS: dict[str, int] = {
    "base_orientation": 3,
    "swing_foot": 6,
    "left_hand": 3,
    "right_hand": 3,
    "head": 3,
    "com": 3,
}
"""Row blocks of the stacked Jacobian (chapter eq. 36, corrected) and their sizes."""

KINDS = ("fjacobian", "conventional")
_SIDES = ("left", "right")
_SIDE_INDEX = {"left": 0, "right": 1}  # the compiled kernels' side argument
_STACK_INDEX = {("left", "fjacobian"): 0, ("left", "conventional"): 1,
                ("right", "fjacobian"): 2, ("right", "conventional"): 3}  # fmt: skip
_OTHER = {"left": "right", "right": "left"}
_EYE4 = np.eye(4)
# Levi-Civita tensor as a (3, 9) matrix: (x @ _LEVI).reshape(3, 3) is the skew matrix [x]×
_LEVI = np.zeros((3, 3, 3))
_LEVI[0, 2, 1], _LEVI[0, 1, 2] = 1.0, -1.0
_LEVI[1, 0, 2], _LEVI[1, 2, 0] = 1.0, -1.0
_LEVI[2, 1, 0], _LEVI[2, 0, 1] = 1.0, -1.0
_LEVI = _LEVI.reshape(3, 9)
# [x, 1] @ _POINT_OP, reshaped (3, 6), is [I | −[x]×]: the velocity of point x is [I | −[x]×] of a
# joint twist [v at the origin; ω] (v + ω × x = v − [x]× ω)
_POINT_OP = np.zeros((4, 3, 6))
_POINT_OP[3, :, :3] = np.eye(3)
_POINT_OP[:3, :, 3:] = -_LEVI.reshape(3, 3, 3)
_POINT_OP = _POINT_OP.reshape(4, 18)
_ONE = np.ones(1)  # the homogeneous coordinate of the points (see StanceKinematics._fetch_views)
POINT_KEYS = ("left_hand", "right_hand", "head")


def other_side(side: str) -> str:
    """ "left" → "right" and back."""
    return "right" if side == "left" else "left"


def _check_side(stance: str) -> None:
    if stance not in ("left", "right"):
        raise UnknownNameError(f"stance must be 'left' or 'right', got {stance!r}")


def _check_kind(kind: str) -> None:
    if kind not in KINDS:
        raise UnknownNameError(f"unknown Jacobian kind {kind!r}; allowed: {', '.join(KINDS)}")


@dataclass(frozen=True)
class WorldState:
    """World-frame quantities of one posture, the stance foot fixed at ``T_world_stance``.

    All positions in m, rotations as 3×3 matrices, transforms 4×4 homogeneous.
    """

    stance: str
    T_world_stance: np.ndarray
    T_world_base: np.ndarray
    T_world_swing: np.ndarray
    p_world_com: np.ndarray
    points: dict[str, np.ndarray]
    """World positions of the hand and head frames that the robot has (keys of POINT_KEYS)."""

    @property
    def R_world_base(self) -> np.ndarray:
        return self.T_world_base[:3, :3]

    @property
    def p_world_swing(self) -> np.ndarray:
        return self.T_world_swing[:3, 3]

    @property
    def R_world_swing(self) -> np.ndarray:
        return self.T_world_swing[:3, :3]


def _arrays(views: dict) -> list[np.ndarray]:
    """Every array of :meth:`StanceKinematics._fetch_views`' dictionary, in a fixed order."""
    out = [views["J"], views["Jcom"]]
    for s in _SIDES:
        homogeneous, *rest = views[s]
        out += [*homogeneous, *rest]
    return out


class StanceKinematics:
    """Stance-rooted forward kinematics and row-block Jacobians of one robot, reusable.

    Holds its own ``pinocchio.Data`` and the index arrays that do not change between updates, so
    that one :meth:`update` plus :meth:`row_blocks` costs a few tens of microseconds.

    After :meth:`update`: ``W`` (world) and ``X`` (base coordinates) hold the task points — swing
    foot origin, hands/head (``point_keys``), then the CoM — as rows [m]; ``R_world_base`` (3×3),
    ``p_world_base`` [m] and ``R_world_swing`` (3×3) the base pose and the swing foot's orientation.
    ``W``, ``X``, ``R_world_base``, ``p_world_base`` and ``R_world_swing`` are views into the
    object's own buffers, rewritten by the next update (copy them to keep them).

    Example::

        kin = StanceKinematics(robot)
        kin.update(robot.q_home, "left")
        J = kin.row_blocks("fjacobian")["swing_foot"]   # (6, nv)
    """

    def __init__(self, robot: Robot):
        self.robot = robot
        self.model = robot.model
        self.data = robot.new_data()
        nv = robot.nv
        self._foot_id = {s: robot.frame_ids[f"{s}_foot"] for s in ("left", "right")}
        self._leg_cols = {s: np.asarray(robot.limb_index[f"{s}_leg"], dtype=int) for s in ("left", "right")}
        # every joint between the base and the stance foot is a stance joint (not only the limb list)
        self._support_cols = {}
        for s in ("left", "right"):
            fid = self._foot_id[s]
            jid = self.model.frames[fid].parentJoint
            support = [self.model.idx_vs[j] for j in self.model.supports[jid] if j > 0]
            self._support_cols[s] = np.array(sorted(support), dtype=int)
        # A fixed-base pinocchio model hangs the root link's inertia on the universe joint, where
        # centerOfMass ignores it: add it back (it is rigidly attached to the base).
        root = self.model.inertias[0]
        self._m_root = float(root.mass)
        self._c_root = np.array(root.lever, dtype=float)
        self._m_rest = float(sum(I.mass for I in self.model.inertias[1:]))
        self._com_scale = self._m_rest / (self._m_rest + self._m_root)
        self._com_root_term = (1.0 - self._com_scale) * self._c_root
        self.point_keys = tuple(k for k in POINT_KEYS if k in robot.frame_ids)
        self._point_ids = [robot.frame_ids[k] for k in self.point_keys]
        self._mask_stance = {}
        for s in ("left", "right"):
            m = np.zeros(nv, dtype=bool)
            m[self._support_cols[s]] = True
            self._mask_stance[s] = m
        # frames whose origin is a task point, per stance: swing foot first, then hands/head
        self._pt_ids = {s: [self._foot_id[other_side(s)], *self._point_ids] for s in ("left", "right")}
        self._coef_cache: dict[tuple[str, str], np.ndarray] = {}
        npos = len(self._point_ids) + 2  # task points (swing foot, hands/head), then the CoM
        self._npos = npos
        # homogeneous base coordinates [x, 1] [m]: row 0 pinocchio's CoM of joints 1.., then the
        # task points, then the whole-robot CoM (rows 1.. are X)
        self._Xh = np.ones((npos + 1, 4))
        # [c, 1] @ _com_affine = the whole-robot CoM from pinocchio's one (root link added)
        self._com_affine = np.vstack([self._com_scale * np.eye(3), self._com_root_term])
        # [R_WBᵀ; p_WB]: [x, 1] @ _M is the world position R_WB x + p_WB of base point x
        self._M = np.zeros((4, 3))
        self._M[:3] = np.eye(3)
        self.W = np.zeros((npos, 3))  # the task points in the world [m]
        self._Rsw = np.eye(3)  # R_world_swing
        self._coef = {st: {kd: self._coefficients(st, kd) for kd in KINDS} for st in _SIDES}
        # per 3-row block of stacked(): the operator mapping a joint twist [v at the base origin;
        # ω] (base axes) to the block's quantity, before rotation to the world — [I | −[x]×] for
        # the points, [0 | I] for the two orientations; then R_WB times them (world axes). A last
        # block [s I | 0] gives s R_WB, the CoM Jacobian's rotation (s: mass fraction of joints 1..)
        self._A = np.zeros((npos + 3, 3, 6))
        self._A[npos : npos + 2, :, 3:] = np.eye(3)
        self._A[npos + 2, :, :3] = self._com_scale * np.eye(3)
        self._Op = np.zeros_like(self._A)
        self._S = np.zeros((3 * (npos + 2), nv))
        self._com_term = np.zeros((3, nv))  # the CoM rows' own columns: s R_WB J_com
        self._bind_views()
        self.stance = "left"
        self.T_world_stance = _EYE4
        self.q = None
        self._valid = False
        self._views = self._fetch_views()
        self._live = self._views_are_live(robot.q_home)
        self._one_call = self._com_jacobian_fills_J(robot.q_home)
        self._kernel, self._stack_kernel = self._make_kernels()

    _BOUND = ("_views", "X", "_Xh_read", "_Xh_pts", "_Xh_com", "R_world_base", "p_world_base",
              "_Rt", "_A_pts", "_Op_rows", "_sR", "_S_com", "_T_parts", "R_world_swing",
              "_kernel", "_stack_kernel")  # fmt: skip

    def _bind_views(self) -> None:
        """Views into this object's own buffers (a copy must bind its own: see __setstate__)."""
        npos = self._npos
        Xh = self._Xh
        self._Xh_read = Xh[:npos].reshape(-1)  # pinocchio's CoM and the task points, flat
        self._Xh_pts = Xh[1:]  # the task points and the whole-robot CoM, homogeneous
        self._Xh_com = Xh[npos, :3]
        self.X = Xh[1:, :3]
        self._Rt = self._M[:3]  # R_WBᵀ
        self.R_world_base = self._Rt.T
        self.p_world_base = self._M[3]
        self._A_pts = self._A[:npos].reshape(npos, 18)
        self._Op_rows = self._Op[: npos + 2].reshape(-1, 6)
        self._sR = self._Op[npos + 2, :, :3]
        self._S_com = self._S[3 * npos - 3 : 3 * npos]
        self._T_parts = None  # (T_world_stance, its R_WSᵀ and p_WS views, it as float64) of the last update
        self.R_world_swing = self._Rsw

    def __getstate__(self) -> dict:
        # views into this object's buffers and pinocchio.Data are not copied: a copy binds its own
        state = self.__dict__.copy()
        for key in self._BOUND:
            state.pop(key, None)
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._bind_views()
        self._views = self._fetch_views()
        self._live = self._views_are_live(self.robot.q_home)
        self._kernel, self._stack_kernel = self._make_kernels()
        if self._valid:  # the liveness check ran the algorithms: recompute the copied posture
            self.update(self.q, self.stance, self.T_world_stance)

    # ------------------------------------------------------------------ pinocchio's arrays
    def _fetch_views(self) -> dict:
        """The arrays of ``self.data`` that :meth:`update` reads, as pinocchio's bindings give them.

        Per stance: the CoM of joints 1.. and the task points' translations (swing foot,
        hands/head), each followed by ``_ONE`` (the rows of ``_Xh``: one concatenation), the stance
        foot's rotation and translation, the swing foot's rotation (all base coordinates); plus
        the joint and CoM Jacobians.
        """
        oMf = self.data.oMf
        com = self.data.com[0]
        views = {"J": self.data.J, "Jcom": self.data.Jcom}
        for s in _SIDES:
            homogeneous = [com, _ONE]
            for i in self._pt_ids[s]:
                homogeneous += [oMf[i].translation, _ONE]
            views[s] = (
                homogeneous,
                oMf[self._foot_id[s]].rotation,
                oMf[self._foot_id[s]].translation,
                oMf[self._foot_id[_OTHER[s]]].rotation,
            )
        return views

    def _make_kernels(self) -> tuple:
        """The compiled :meth:`update` glue and :meth:`stacked`, bound to pinocchio's arrays and this
        object's buffers (:mod:`qpgait.kinematics.kernels`), or (None, None): not built, switched
        off, or the views are not live (then there is nothing fixed to bind)."""
        if not self._live or not kernels.enabled():
            return None, None
        sides = []
        for s in _SIDES:
            homogeneous, R_bs, p_bs, R_bsw = self._views[s]
            sides.append((homogeneous[0], list(homogeneous[2::2]), R_bs, p_bs, R_bsw))
        pose = kernels.pose_kernel(*sides, self._com_affine, self._Xh, self._M, self.W, self._Rsw)
        coef = tuple(self._coef[side][kind] for side, kind in sorted(_STACK_INDEX, key=_STACK_INDEX.get))
        J, Jcom = self._views["J"], self._views["Jcom"]
        stack = kernels.stack_kernel(self._Xh, self._M, J, Jcom, self._S, coef, self._com_scale)
        return pose, stack

    def _views_are_live(self, q: np.ndarray) -> bool:
        """Whether the fetched arrays are views that pinocchio's algorithms rewrite in place.

        pinocchio's Python bindings (eigenpy) map ``data.oMf[i].translation``, ``data.J``, ... to
        the C++ memory, so they can be fetched once instead of at every update (a few µs per
        update). Checked here at two postures; if a binding returns copies, :meth:`update` fetches
        them again each time instead.
        """
        views = self._views
        rng = np.random.default_rng(0)
        for dq in (np.zeros_like(q), rng.uniform(-0.1, 0.1, size=q.shape)):
            pin.computeJointJacobians(self.model, self.data, q + dq)
            pin.updateFramePlacements(self.model, self.data)
            pin.jacobianCenterOfMass(self.model, self.data, False)
            pairs = zip(_arrays(views), _arrays(self._fetch_views()), strict=True)
            if not all(np.array_equal(kept, fresh) for kept, fresh in pairs):
                return False
        return True

    def _com_jacobian_fills_J(self, q: np.ndarray) -> bool:
        """Whether ``jacobianCenterOfMass(model, data, q)`` alone leaves the same ``data.J``,
        placements and CoM as ``computeJointJacobians`` followed by it (pinocchio's CoM Jacobian
        pass writes every joint's column of ``J`` on its way): then :meth:`update` makes one
        pass over the tree instead of two. Checked here at two postures, else two passes."""
        model, data = self.model, self.data
        fresh = model.createData()
        rng = np.random.default_rng(1)
        for dq in (np.zeros_like(q), rng.uniform(-0.3, 0.3, size=q.shape)):
            pin.computeJointJacobians(model, fresh, q + dq)
            pin.jacobianCenterOfMass(model, fresh, False)
            data.J[:] = 0.0
            pin.jacobianCenterOfMass(model, data, q + dq, False)
            same = (
                np.array_equal(data.J, fresh.J)
                and np.array_equal(data.Jcom, fresh.Jcom)
                and np.array_equal(data.com[0], fresh.com[0])
                and all(np.array_equal(a.homogeneous, b.homogeneous) for a, b in zip(data.oMi, fresh.oMi))
            )
            if not same:
                return False
        return True

    # ------------------------------------------------------------------ kinematics
    def update(self, q: np.ndarray, stance: str, T_world_stance: np.ndarray | None = None) -> None:
        """Compute forward kinematics, joint Jacobians and CoM for posture ``q`` [rad].

        Args:
            q: joint positions, shape (nq,).
            stance: the stance (root) foot, "left" or "right".
            T_world_stance: world pose of the stance foot frame (4×4); identity if None, i.e. the
                world is the stance foot's frame.
        """
        if stance not in _SIDES:
            _check_side(stance)
        model, data = self.model, self.data
        self.q = q
        self.stance = stance
        if T_world_stance is None:
            T_world_stance = _EYE4
        parts = self._T_parts
        if parts is None or parts[0] is not T_world_stance:  # (views: the same array, read anew)
            T = T_world_stance
            T64 = T if isinstance(T, np.ndarray) and T.dtype == np.float64 else None  # (else: below)
            parts = self._T_parts = (T, T[:3, :3].T, T[:3, 3], T64)
        self.T_world_stance = T_world_stance
        if self._one_call:  # forward kinematics (oMi), data.J, data.com[0] and data.Jcom: one pass
            pin.jacobianCenterOfMass(model, data, q, False)
        else:
            pin.computeJointJacobians(model, data, q)  # forward kinematics (oMi) + data.J
            pin.jacobianCenterOfMass(model, data, False)  # data.com[0] and data.Jcom from the above
        pin.updateFramePlacements(model, data)
        if self._kernel is not None:  # the lines below in one C call, same arrays
            T64 = parts[3] if parts[3] is not None else np.asarray(T_world_stance, dtype=float)
            self._kernel.run(_SIDE_INDEX[stance], T64)
            self._valid = True
            return
        views = self._views if self._live else self._fetch_views()
        homogeneous, R_base_stance, p_base_stance, R_base_swing = views[stance]
        # base pose from the stance leg: T_WB = T_WS T_BS⁻¹, kept as _M = [R_WBᵀ; p_WB]
        Rt, p = self._Rt, self.p_world_base
        np.dot(R_base_stance, parts[1], out=Rt)  # R_BS R_WSᵀ = R_WBᵀ
        np.dot(p_base_stance, Rt, out=p)  # R_WB p_BS
        np.subtract(parts[2], p, out=p)
        # task points (swing foot origin, hands/head) and CoM: base and world coordinates, once
        np.concatenate(homogeneous, out=self._Xh_read)
        np.dot(self._Xh[0], self._com_affine, out=self._Xh_com)  # whole-robot CoM, root link in
        np.dot(self._Xh_pts, self._M, out=self.W)
        np.dot(Rt.T, R_base_swing, out=self._Rsw)
        self._valid = True

    @property
    def T_world_base(self) -> np.ndarray:
        """World pose (4×4) of the base for the last :meth:`update` (a fresh array)."""
        T = np.eye(4)
        T[:3, :3] = self.R_world_base
        T[:3, 3] = self.p_world_base
        return T

    @property
    def p_base_com(self) -> np.ndarray:
        """Whole-robot CoM [m] in base coordinates for the last :meth:`update` (a fresh array)."""
        return self._Xh_com.copy()

    def _require(self) -> None:
        if not self._valid:
            raise RuntimeError("call update(q, stance) first")

    @property
    def swing(self) -> str:
        return other_side(self.stance)

    def world_state(self) -> WorldState:
        """World-frame poses and positions for the last :meth:`update`."""
        self._require()
        data = self.data
        T_wb = self.T_world_base
        R, p = self.R_world_base, self.p_world_base
        T_world_swing = T_wb @ data.oMf[self._foot_id[self.swing]].homogeneous
        points = {k: R @ data.oMf[i].translation + p for k, i in zip(self.point_keys, self._point_ids)}
        return WorldState(
            stance=self.stance,
            T_world_stance=T_wb @ data.oMf[self._foot_id[self.stance]].homogeneous,
            T_world_base=T_wb,
            T_world_swing=T_world_swing,
            p_world_com=R @ self.p_base_com + p,
            points=points,
        )

    # ------------------------------------------------------------------ jacobians
    def _coefficients(self, stance: str, kind: str) -> np.ndarray:
        """Column coefficients (+1 own chain, −1 stance re-rooting, 0 none) of the stacked rows.

        Block order (see :meth:`stacked`): swing-foot position, hand/head points, CoM (its
        re-rooting term; its own columns come from pinocchio's CoM Jacobian), base orientation,
        swing-foot orientation. Returns C of shape (3 · n_blocks, nv), one row per stacked row.
        """
        key = (stance, kind)
        if key in self._coef_cache:
            return self._coef_cache[key]
        nv = self.model.nv
        stance_mask = self._mask_stance[stance]
        swing = other_side(stance)

        def own(frame_id: int) -> np.ndarray:
            jid = self.model.frames[frame_id].parentJoint
            m = np.zeros(nv)
            m[[self.model.idx_vs[j] for j in self.model.supports[jid] if j > 0]] = 1.0
            return m

        reroot = -1.0 if kind == "fjacobian" else 0.0
        rows = []
        for fid in self._pt_ids[stance]:  # swing foot (position), then hands/head
            c = own(fid)
            c[stance_mask] = reroot
            rows.append(c)
        rows.append(np.where(stance_mask, -1.0, 0.0))  # CoM re-rooting term (both kinds)
        rows.append(np.where(stance_mask, -1.0, 0.0))  # base orientation: -ω_j on stance columns
        c = own(self._foot_id[swing])
        c[stance_mask] = reroot
        rows.append(c)  # swing orientation
        C = np.repeat(np.array(rows), 3, axis=0)
        self._coef_cache[key] = C
        return C

    def stacked(self, kind: str = "fjacobian") -> np.ndarray:
        """All row blocks for the last update as one array of shape (3 · n_blocks, nv).

        Block order (3 rows each): swing-foot position, the ``point_keys`` (hands, head), CoM,
        base orientation, swing-foot orientation — the same order as :attr:`W` for the
        positions. The array is the object's own, overwritten by the next call (copy it to keep it);
        :meth:`row_blocks` gives fresh blocks by name.
        """
        if kind not in KINDS:
            _check_kind(kind)
        self._require()
        # joint twists J (WORLD convention, base coordinates: [v at the base origin; ω], one column
        # per joint): a point x rigidly moved by joint j has the velocity v_j − x × ω_j, i.e.
        # [I | −[x]×] J; in the world R_WB [I | −[x]×] J, the orientations R_WB [0 | I] J. One
        # product for all the blocks, then own-chain columns count +1, stance columns −1:
        # −ω_j × (x − p_j) (eq. 24, lever arm included)
        if self._stack_kernel is not None:  # the lines below in one C call, same arrays
            self._stack_kernel.run(_STACK_INDEX[self.stance, kind])
            return self._S
        views = self._views if self._live else self._fetch_views()
        np.dot(self._Xh_pts, _POINT_OP, out=self._A_pts)  # [I | −[x]×] per point (base axes)
        np.matmul(self.R_world_base, self._A, out=self._Op)
        out = self._S
        np.dot(self._Op_rows, views["J"], out=out)
        np.multiply(out, self._coef[self.stance][kind], out=out)
        # the CoM rows' own columns: the fixed-base CoM Jacobian, root link included, in the world
        np.dot(self._sR, views["Jcom"], out=self._com_term)
        np.add(self._S_com, self._com_term, out=self._S_com)
        return out

    def frame_pose(self, frame_id: int) -> np.ndarray:
        """World pose (4×4) of any model frame for the last update."""
        self._require()
        return self.T_world_base @ self.data.oMf[frame_id].homogeneous

    def frame_jacobian(self, frame_id: int, kind: str = "fjacobian") -> np.ndarray:
        """World-frame Jacobian (6, nv) of any model frame: origin velocity, then angular velocity.

        With the stance foot ``S`` fixed, ``v = R_WB [v_x − v_S − ω_S × (x − p_S)]`` and
        ``ω = R_WB (ω_x − ω_S)`` — the floating-base elimination, valid for every frame, the stance
        leg's own included. ``kind="conventional"`` drops the stance-leg columns (eq. 18) unless
        the frame itself is on the stance leg (its own chain).
        """
        if kind not in KINDS:
            _check_kind(kind)
        self._require()
        model, data = self.model, self.data
        J_x = pin.getFrameJacobian(model, data, frame_id, pin.LOCAL_WORLD_ALIGNED)
        cols = self._support_cols[self.stance]
        on_stance_leg = (
            self._mask_stance[self.stance][
                [model.idx_vs[j] for j in model.supports[model.frames[frame_id].parentJoint] if j > 0]
            ].any()
            if model.frames[frame_id].parentJoint > 0
            else False
        )
        if kind == "fjacobian" or on_stance_leg:
            J_s = pin.getFrameJacobian(model, data, self._foot_id[self.stance], pin.LOCAL_WORLD_ALIGNED)
            lever = data.oMf[frame_id].translation - data.oMf[self._foot_id[self.stance]].translation
            J = J_x - J_s
            J[:3] += (lever @ _LEVI).reshape(3, 3) @ J_s[3:]  # −ω_S × (x − p_S) = [x − p_S]× ω_S
        else:
            J = J_x.copy()
            J[:, cols] = 0.0
        return (self.R_world_base @ J.reshape(2, 3, -1)).reshape(6, -1)

    def row_blocks(self, kind: str = "fjacobian") -> dict[str, np.ndarray]:
        """The chapter's row blocks (world-frame Jacobians, each (rows, nv)) for the last update.

        Keys: ``base_orientation`` (3, base angular velocity), ``swing_foot`` (6: linear then
        angular velocity of the swing foot frame), ``left_hand``, ``right_hand``, ``head`` (3 each,
        frame origin velocity; only those the robot has) and ``com`` (3). Fresh arrays.
        """
        S = self.stacked(kind)
        k = len(self.point_keys)
        blocks = {
            "base_orientation": S[3 * (k + 2) : 3 * (k + 3)].copy(),
            "swing_foot": np.vstack([S[0:3], S[3 * (k + 3) :]]),
        }
        for n, key in enumerate(self.point_keys):
            blocks[key] = S[3 * (n + 1) : 3 * (n + 2)].copy()
        blocks["com"] = S[3 * (k + 1) : 3 * (k + 2)].copy()
        return blocks


# ---------------------------------------------------------------------- functional API
_CACHE: dict[int, StanceKinematics] = {}


def _kin(robot: Robot) -> StanceKinematics:
    kin = _CACHE.get(id(robot))
    if kin is None or kin.robot is not robot:
        kin = StanceKinematics(robot)
        _CACHE[id(robot)] = kin
    return kin


def row_blocks(
    robot: Robot,
    q: np.ndarray,
    stance: str,
    kind: str = "fjacobian",
    T_world_stance: np.ndarray | None = None,
) -> dict[str, np.ndarray]:
    """Row-block Jacobians of world-frame quantities, the robot rooted at its ``stance`` foot.

    Args:
        robot: the robot.
        q: joint positions [rad], shape (nq,).
        stance: "left" or "right".
        kind: "fjacobian" (the chapter's F-Jacobian) or "conventional" (its eq. 18 baseline).
        T_world_stance: world pose of the stance foot (4×4); None = world is the stance foot frame.

    Returns:
        dict block name → array (rows, nv); see :data:`BLOCK_ROWS`.
    """
    kin = _kin(robot)
    kin.update(np.asarray(q, dtype=float), stance, T_world_stance)
    return kin.row_blocks(kind)


def base_and_swing_poses(
    robot: Robot, q: np.ndarray, stance: str, T_world_stance: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """``(T_world_base, T_world_swing)`` (4×4) of :func:`world_state`, without its other points."""
    kin = _kin(robot)
    kin.update(np.asarray(q, dtype=float), stance, T_world_stance)
    T_wb = kin.T_world_base
    return T_wb, T_wb @ kin.data.oMf[kin._foot_id[kin.swing]].homogeneous


def world_state(
    robot: Robot, q: np.ndarray, stance: str, T_world_stance: np.ndarray | None = None
) -> WorldState:
    """World poses of base, swing foot, hands, head and CoM with the stance foot held fixed."""
    kin = _kin(robot)
    kin.update(np.asarray(q, dtype=float), stance, T_world_stance)
    return kin.world_state()
