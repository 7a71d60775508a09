"""The meshcat scene of a walk, as a list of meshcat commands (no server, no browser).

Scene tree (the page's check boxes and its ``#hide=``/``#show=`` options switch groups of it)::

    /qpgait/robot/<joint>                      one animated node per joint frame, holding
        visual/<geometry>                      the robot geometry
        skeleton                               links between joint origins (hidden if visuals)
    /qpgait/paths/planned_swing, solved_swing  swing-foot paths, one tube per step
    /qpgait/com_zmp/...                        planned and solved CoM, ZMP reference, markers
    /qpgait/footholds/<i>                      planned footholds, flat boxes on the ground
    /qpgait/ground/grid                        a ground grid sized to the walk

Commands are meshcat's own (``meshcat.commands``/``meshcat.geometry`` lowered to dicts), plus a
``set_animation`` whose key frames are typed arrays, which meshcat's msgpack decoder reads as is.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from qpgait.robot import Robot
from qpgait.rundir import RunData
from qpgait.viewer import mesh
from qpgait.viewer.motion import Motion, sim_joint_poses, yaw_pose
from qpgait.viewer.objects import f32, material, mesh_object, mg_module, part_object
from qpgait.viewer.robot_visuals import RX90, RobotVisuals, skeleton

log = logging.getLogger(__name__)

COLORS = {
    "planned_swing": 0xF28E2B,
    "solved_swing": 0x1F5FBF,
    "planned_com": 0x59A14F,
    "solved_com": 0x1B5E20,
    "zmp": 0xD62728,
    "left": 0x4E79A7,
    "right": 0xE15759,
    "skeleton": 0x333333,
    "simulated": 0xD08000,
}
"""Colours of the drawn items (the page's legend uses the same)."""


@dataclass
class Scene:
    """Lowered meshcat commands plus what the page shows besides the 3D view."""

    commands: list[dict[str, Any]] = field(default_factory=list)
    duration: float = 0.0
    legend: list[tuple[str, int]] = field(default_factory=list)
    camera_target: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    toggles: dict[str, tuple[list[str], bool]] = field(default_factory=dict)
    """Page check boxes: name -> (scene paths, visible at start)."""

    # -------------------------------------------------------------- command helpers
    def set_object(self, path: str, obj: Any) -> None:
        """``obj``: a meshcat ``Object`` (mesh, line segments) — lowered now."""
        self.commands.append({"type": "set_object", "object": obj.lower(), "path": path})

    def set_transform(self, path: str, T: np.ndarray) -> None:
        self.commands.append(
            {"type": "set_transform", "path": path, "matrix": [float(v) for v in np.asarray(T).T.ravel()]}
        )

    def set_property(self, path: str, key: str, value: Any) -> None:
        self.commands.append({"type": "set_property", "path": path, "property": key, "value": value})


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name) or "_"


def build_scene(robot: Robot, run: RunData, motion: Motion, visuals: RobotVisuals) -> Scene:
    """All commands of the page: robot, animation, paths, traces, footholds, camera, ground."""
    scene = Scene()
    L = robot.leg_length
    ground = float(np.mean(list(visuals.foot_min_z.values()))) if visuals.foot_min_z else 0.0
    joint_names = [_safe(n) for n in robot.model.names]

    # ---- robot: visual geometry and skeleton under one animated node per joint frame
    robot_root = "/qpgait/robot"
    for part in visuals.parts:
        path = f"{robot_root}/{joint_names[part.joint]}/visual/{_safe(part.name)}"
        scene.set_transform(path, part.placement)
        scene.set_object(path, part_object(part))
    bones = skeleton(robot, 0.012 * L)
    bone_mat = material(COLORS["skeleton"])
    mg = mg_module()
    for j, (V, F) in bones.items():
        scene.set_object(f"{robot_root}/{joint_names[j]}/skeleton/links", mesh_object(V, F, bone_mat))
        scene.set_object(f"{robot_root}/{joint_names[j]}/skeleton/frame", mg.triad(0.08 * L))
    with_visual = sorted({joint_names[p.joint] for p in visuals.parts})
    scene.toggles = {
        "robot": ([robot_root], True),
        "geometry": ([f"{robot_root}/{n}/visual" for n in with_visual], True),
        "skeleton": ([f"{robot_root}/{joint_names[j]}/skeleton" for j in bones], not visuals.parts),
        "paths": (["/qpgait/paths"], True),
        "com_zmp": (["/qpgait/com_zmp"], True),
        "footholds": (["/qpgait/footholds"], True),
        "ground": (["/qpgait/ground", "/Axes"], True),
    }
    if not visuals.parts:
        del scene.toggles["geometry"]
    for paths, visible in scene.toggles.values():
        if not visible:
            for path in paths:
                scene.set_property(path, "visible", False)

    # ---- paths (one tube per step: the swing foot changes side at each step)
    r_path = 0.006 * L
    steps = np.asarray(run.steps)
    planned_swing = run.planned_swing
    solved_swing = run.actual_swing if run.actual_swing is not None else motion.swing
    if run.swing_traces:  # the plan's dense swing paths, one per step
        tubes = [mesh.tube(mesh.simplify(P, 0.2 * r_path), r_path, sides=6) for P in run.swing_traces]
        merged = mesh.merge([t for t in tubes if t is not None])
        if merged is not None:
            scene.set_object(
                "/qpgait/paths/planned_swing",
                mesh_object(*merged, material(COLORS["planned_swing"], basic=True)),
            )
    else:
        _per_step_tubes(
            scene, "/qpgait/paths/planned_swing", planned_swing, steps, r_path, COLORS["planned_swing"]
        )

    _per_step_tubes(
        scene, "/qpgait/paths/solved_swing", solved_swing, steps, 0.8 * r_path, COLORS["solved_swing"]
    )

    # ---- CoM and ZMP
    com_z = float(np.median(motion.com[:, 2]))
    planned_com = run.com_trace if run.com_trace is not None else run.planned_com
    solved_com = run.actual_com if run.actual_com is not None else motion.com
    zmp = run.zmp_trace if run.zmp_trace is not None else run.planned_zmp
    _tube(scene, "/qpgait/com_zmp/planned_com", _lift(planned_com, com_z), r_path, COLORS["planned_com"])
    _tube(scene, "/qpgait/com_zmp/solved_com", solved_com, 0.8 * r_path, COLORS["solved_com"])
    _tube(
        scene,
        "/qpgait/com_zmp/zmp_reference",
        _lift(zmp, ground + 0.002 * L, force=True),
        r_path,
        COLORS["zmp"],
    )
    scene.set_object(
        "/qpgait/com_zmp/com_marker", mg.Mesh(mg.Sphere(0.035 * L), material(COLORS["solved_com"]))
    )
    marker_tracks = {"/qpgait/com_zmp/com_marker": solved_com}
    zmp_knots = _lift(run.planned_zmp, ground + 0.003 * L, force=True)
    if zmp_knots is not None and len(zmp_knots) >= run.n_knots:
        disc = "/qpgait/com_zmp/zmp_marker/disc"
        scene.set_transform(disc, RX90)  # three.js cylinders run along y
        scene.set_object(disc, mg.Mesh(mg.Cylinder(0.004 * L, 0.04 * L), material(COLORS["zmp"])))
        marker_tracks["/qpgait/com_zmp/zmp_marker"] = zmp_knots[: run.n_knots]

    # ---- footholds on the ground
    for i, f in enumerate(run.footholds):
        cx, cy, length, width = visuals.foot_box.get(f.side, (0.0, 0.0, 0.45 * L, 0.22 * L))
        T = yaw_pose(f.x, f.y, f.yaw, ground) @ yaw_pose(cx, cy, 0.0, 0.002 * L)
        color = COLORS.get(f.side, 0x888888)
        path = f"/qpgait/footholds/{i:02d}_{_safe(f.side)}"
        scene.set_transform(path, T)
        scene.set_object(path, mg.Mesh(mg.Box([length, width, 0.004 * L]), material(color, 0.55)))

    # ---- the MuJoCo replay (``qpgait simulate``), as a skeleton beside the planned robot
    sim = sim_joint_poses(robot, run)
    sim_tracks: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    if sim is not None:
        sim_times, T_sim = sim
        sim_mat = material(COLORS["simulated"])
        for j, (V, F) in bones.items():
            scene.set_object(f"/qpgait/sim_robot/{joint_names[j]}/links", mesh_object(V, F, sim_mat))
        for j in bones:
            sim_tracks[f"/qpgait/sim_robot/{joint_names[j]}"] = (sim_times, T_sim[:, j])
        scene.toggles["simulated"] = (["/qpgait/sim_robot"], True)

    # ---- animation, ground, camera
    scene.duration = _animation(scene, motion, joint_names, marker_tracks, sim_tracks)
    _ground_and_camera(scene, motion, run, visuals, L, ground)
    scene.legend = [
        ("planned swing path", COLORS["planned_swing"]),
        ("solved swing path", COLORS["solved_swing"]),
        ("planned CoM", COLORS["planned_com"]),
        ("solved CoM", COLORS["solved_com"]),
        ("ZMP reference", COLORS["zmp"]),
        ("left footholds", COLORS["left"]),
        ("right footholds", COLORS["right"]),
    ]
    if sim is not None:
        scene.legend.append(("simulated (MuJoCo)", COLORS["simulated"]))
    return scene


def _lift(points: np.ndarray | None, z: float, force: bool = False) -> np.ndarray | None:
    """2-D points at height z (3-D points too if ``force``)."""
    if points is None:
        return None
    P = np.asarray(points, dtype=float)
    if P.shape[1] == 2:
        return np.c_[P, np.full(len(P), z)]
    if force:
        P = P.copy()
        P[:, 2] = z
    return P


def _tube(scene: Scene, path: str, points: np.ndarray | None, radius: float, color: int) -> None:
    if points is None:
        return
    t = mesh.tube(mesh.simplify(points, 0.2 * radius), radius, sides=6)
    if t is not None:
        scene.set_object(path, mesh_object(*t, material(color, basic=True)))


def _per_step_tubes(
    scene: Scene, path: str, points: np.ndarray | None, steps: np.ndarray, radius: float, color: int
) -> None:
    if points is None:
        return
    n = min(len(points), len(steps))
    if len(points) > len(steps):  # planned for more knots than solved: continue the numbering
        per = max(int(np.sum(steps == steps[0])), 1)
        extra = steps[-1] + 1 + np.arange(len(points) - n) // per
        steps = np.r_[steps, extra]
        n = len(points)
    tubes = [
        mesh.tube(mesh.simplify(points[:n][steps[:n] == s], 0.2 * radius), radius, sides=6)
        for s in np.unique(steps[:n])
    ]
    merged = mesh.merge([t for t in tubes if t is not None])
    if merged is not None:
        scene.set_object(path, mesh_object(*merged, material(color, basic=True)))


def _quaternions(R: np.ndarray) -> np.ndarray:
    """Unit quaternions (x, y, z, w) of rotation matrices (N, 3, 3), sign-continuous."""
    import pinocchio as pin

    q = np.array([pin.Quaternion(r).coeffs() for r in R])  # pinocchio: (x, y, z, w)
    for i in range(1, len(q)):
        if np.dot(q[i], q[i - 1]) < 0:
            q[i] = -q[i]
    return q


def _animation(
    scene: Scene,
    motion: Motion,
    joint_names: list[str],
    markers: dict[str, np.ndarray],
    poses: dict[str, tuple[np.ndarray, np.ndarray]] | None = None,
) -> float:
    """One clip per animated node, key frames at the knot times (``poses``: other nodes with their
    own times and 4×4 poses, e.g. the MuJoCo replay); returns the clip duration [s].

    Every clip gets the walk's duration: three.js loops each node on its own clip, so a node whose
    keys span another interval (the replay's settle before the walk and hold after it) would drift
    by the difference on every loop. Keys of ``poses`` outside the walk's interval are dropped
    (one kept on each side, so the boundary poses interpolate as before)."""
    times = f32(motion.times)
    duration = float(motion.times[-1]) if len(motion.times) else 0.0

    def clip(tracks: list[dict]) -> dict:
        return {"fps": 1, "name": "default", "duration": duration, "tracks": tracks}

    animations = []
    for j, name in enumerate(joint_names):
        T = motion.T_joint[:, j]
        tracks = [
            {"name": ".position", "type": "vector3", "times": times, "values": f32(T[:, :3, 3])},
            {
                "name": ".quaternion",
                "type": "quaternion",
                "times": times,
                "values": f32(_quaternions(T[:, :3, :3])),
            },
        ]
        animations.append({"path": f"/qpgait/robot/{name}", "clip": clip(tracks)})
    for path, (t_pose, T) in (poses or {}).items():
        lo = max(int(np.searchsorted(t_pose, 0.0, side="right")) - 1, 0)
        hi = min(int(np.searchsorted(t_pose, duration, side="left")) + 1, len(t_pose))
        t_pose, T = t_pose[lo:hi], T[lo:hi]
        tracks = [
            {"name": ".position", "type": "vector3", "times": f32(t_pose), "values": f32(T[:, :3, 3])},
            {"name": ".quaternion", "type": "quaternion", "times": f32(t_pose),
             "values": f32(_quaternions(T[:, :3, :3]))},
        ]  # fmt: skip
        animations.append({"path": path, "clip": clip(tracks)})
    for path, P in markers.items():
        n = min(len(P), len(motion.times))
        tr = [{"name": ".position", "type": "vector3", "times": f32(motion.times[:n]), "values": f32(P[:n])}]
        animations.append({"path": path, "clip": clip(tr)})
    scene.commands.append(
        {
            "type": "set_animation",
            "animations": animations,
            "options": {"play": True, "repetitions": float("inf")},
            "path": "",
        }
    )
    return duration


def _ground_and_camera(
    scene: Scene, motion: Motion, run: RunData, visuals: RobotVisuals, L: float, ground: float
) -> None:
    """Axes, ground grid and background; a camera that sees the whole walk."""
    scale = float(np.clip(L / 0.8, 0.1, 10.0))
    A = np.diag([scale, scale, scale, 1.0])
    A[2, 3] = ground
    scene.set_transform("/Axes", A)
    # meshcat's grid is 20 m of long lines, which software WebGL clips badly near the camera:
    # draw a grid sized to the walk instead, from short segments
    scene.set_property("/Grid", "visible", False)
    feet = motion.T_joint[:, 0, :2, 3]
    if run.footholds:
        feet = np.vstack([feet, [[f.x, f.y] for f in run.footholds]])
    scene.set_object("/qpgait/ground/grid", _grid(feet.min(axis=0) - L, feet.max(axis=0) + L, L, ground))
    scene.set_property("/Background", "top_color", [0.96, 0.97, 0.99])
    scene.set_property("/Background", "bottom_color", [0.70, 0.74, 0.80])

    # frame the joint origins and the visuals at a few knots, and the footholds
    pts = [motion.T_joint[:, :, :3, 3].reshape(-1, 3)]
    for i in np.unique(np.linspace(0, len(motion.times) - 1, 12).astype(int)):
        for j, P in visuals.joint_points.items():
            T = motion.T_joint[i, j]
            pts.append(P @ T[:3, :3].T + T[:3, 3])
    if run.footholds:
        pts.append(np.array([[f.x, f.y, ground] for f in run.footholds]))
    pts = np.vstack(pts)
    lo, hi = pts.min(axis=0) - 0.05 * L, pts.max(axis=0) + 0.05 * L
    centre = 0.5 * (lo + hi)
    radius = max(0.5 * float(np.linalg.norm(hi - lo)), 0.3 * L)
    heading = motion.T_base[-1, :2, 3] - motion.T_base[0, :2, 3]
    h = heading / np.linalg.norm(heading) if np.linalg.norm(heading) > 1e-6 else np.array([1.0, 0.0])
    left = np.array([-h[1], h[0]])
    direction = np.r_[0.55 * h - 1.0 * left, 0.4]  # ahead, on the right, a little above
    direction /= np.linalg.norm(direction)
    distance = 1.05 * radius / np.sin(np.radians(75.0) / 2)  # the bounding sphere fits the view
    eye = centre + distance * direction
    scene.camera_target = [float(v) for v in centre]
    # meshcat's camera frame, composed with its scene rotation, is three.js's y-up world:
    # z-up (x, y, z) is (x, z, -y) there. The page points the orbit controls at the target.
    scene.set_property(
        "/Cameras/default/rotated/<object>", "position", [float(eye[0]), float(eye[2]), float(-eye[1])]
    )


def _nice(x: float) -> float:
    """The number of the form 1, 2 or 5 × 10^k closest to x (> 0)."""
    k = np.floor(np.log10(x))
    cands = np.array([1.0, 2.0, 5.0, 10.0]) * 10.0**k
    return float(cands[np.argmin(np.abs(np.log(cands / x)))])


def _grid(lo: np.ndarray, hi: np.ndarray, L: float, z: float):
    """Ground grid over [lo, hi] (x, y) with a cell of about L/4, as short line segments."""
    mg = mg_module()
    cell = _nice(L / 4.0)
    xs = np.arange(np.floor(lo[0] / cell), np.ceil(hi[0] / cell) + 1) * cell
    ys = np.arange(np.floor(lo[1] / cell), np.ceil(hi[1] / cell) + 1) * cell
    seg = []
    for x in xs:
        seg += [[x, y, z] for a, b in zip(ys[:-1], ys[1:]) for y in (a, b)]
    for y in ys:
        seg += [[x, y, z] for a, b in zip(xs[:-1], xs[1:]) for x in (a, b)]
    P = np.array(seg, dtype=np.float32).T
    return mg.LineSegments(mg.PointsGeometry(P), mg.LineBasicMaterial(color=0x8A8F99))
