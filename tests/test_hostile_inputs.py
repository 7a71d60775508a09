"""Hostile inputs (issue 30, not the output files): each ends in one clear line and exit status 2
(or, from the library, a ValueError subclass of qpgait.errors), or in correct work — never a
traceback, a hang or a huge allocation."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from qpgait.cli import main
from qpgait.errors import InputError, ParameterError
from tests.conftest import robot_by_name

ROOT = Path(__file__).resolve().parents[1]


def one_line_exit_2(capsys, argv: list[str], *words: str, seconds: float = 20.0) -> str:
    """Run the CLI; expect exit 2, one line on stderr holding ``words``, within ``seconds`` (a
    bound for a machine shared with other jobs: the hangs fixed here took minutes or for ever)."""
    t0 = time.perf_counter()
    status = main(argv)
    elapsed = time.perf_counter() - t0
    err = [line for line in capsys.readouterr().err.strip().splitlines() if line.strip()]
    assert status == 2, err
    assert len(err) == 1 and "Traceback" not in err[0], err
    for word in words:
        assert word in err[0], (word, err[0])
    assert elapsed < seconds, elapsed
    return err[0]


# ----------------------------------------------------------------------------- the library API
@pytest.fixture(scope="module")
def contract_setup():
    from qpgait.ik import Targets, load_task_stack
    from qpgait.kinematics import world_state

    robot = robot_by_name("paper24")
    ws = world_state(robot, robot.q_home, "left")
    base = Targets(R_world_base=ws.R_world_base, T_world_swing=ws.T_world_swing, p_world_com=ws.p_world_com,
                   points=ws.points)  # fmt: skip
    return robot, load_task_stack("fjacobian"), base


def _bad_constraint(G, h):
    from qpgait.ik.contract import Constraint

    class Bad(Constraint):
        def compute(self, cfg):
            return G(cfg.robot.nv), h

    return Bad("bad")


@pytest.mark.parametrize(
    "G, h, words",
    [
        (lambda nv: np.zeros((2, nv)), np.zeros(3), ["constraint 'bad'", "(2,", "(3,)"]),
        (lambda nv: np.zeros((1, nv + 1)), np.zeros(1), ["constraint 'bad'", "nv="]),
        (lambda nv: np.zeros((1, nv)), np.array([np.nan]), ["constraint 'bad'", "h has NaN"]),
        (lambda nv: np.full((1, nv), np.inf), np.zeros(1), ["constraint 'bad'", "G has NaN"]),
    ],
)
def test_constraint_rows_are_checked(contract_setup, G, h, words):
    from qpgait.ik import make_solver

    robot, stack, base = contract_setup
    ik = make_solver("qp", robot, stack, constraints=[_bad_constraint(G, h)])
    ik.start(robot.q_home, "left", np.eye(4))
    q0 = ik.configuration().q.copy()
    with pytest.raises(ParameterError) as info:
        ik.update(base)
    for word in words:
        assert word in str(info.value), (word, str(info.value))
    np.testing.assert_array_equal(ik.configuration().q, q0)  # the posture is unchanged


@pytest.mark.parametrize("distance", [-1.0, 0.0])
def test_min_distance_must_be_positive(distance):
    from qpgait.ik.contract import MinDistanceConstraint

    with pytest.raises(ParameterError, match="distance.*must be > 0"):
        MinDistanceConstraint("left_hand", "right_hand", distance)


def test_targets_point_keys_are_checked():
    from qpgait.ik import Targets

    with pytest.raises(ParameterError, match="'left_hnd'.*left_hand, right_hand, head"):
        Targets(points={"left_hnd": [0.0, 0.0, 1.0]})


def test_targets_stay_frozen():
    import copy
    import pickle

    from qpgait.ik import Targets

    t = Targets(p_world_com=[0.0, 0.0, 0.6], points={"left_hand": [0.1, 0.2, 0.3]}, frames={"f": np.eye(3)})
    for copied in (t, pickle.loads(pickle.dumps(t)), copy.deepcopy(t), t.replace(R_world_base=np.eye(3))):
        for a in (copied.p_world_com, copied.points["left_hand"], copied.frames["f"]):
            with pytest.raises(ValueError):
                a.flags.writeable = True
            with pytest.raises(ValueError):
                a[0] = 1.0
    assert t.R_world_base is None


@pytest.mark.parametrize("tension", [1e300, 1e4, 1e-300])
def test_build_gait_plan_tension_has_the_scenario_fields_bounds(tension):
    from qpgait.gait import GaitParameters, PreviewController, build_gait_plan, plan_footsteps
    from qpgait.walk import home_com_offset, initial_footholds

    robot = robot_by_name("paper24")
    left, right = initial_footholds(robot, robot.q_home)
    offset, z_c = home_com_offset(robot, robot.q_home)
    steps = plan_footsteps(GaitParameters(steps=1), left, right)
    with pytest.raises(ParameterError, match=r"tension.*\[0.001, 1000\]"):
        build_gait_plan(steps, PreviewController(0.005, z_c), com_offset=offset, tension=tension)


def test_tension_spline_sigma_h_is_bounded():
    from qpgait.gait.spline import TensionSpline

    with pytest.raises(ParameterError, match="σh up to 1e\\+300"):
        TensionSpline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0], sigma=1e300)
    s = TensionSpline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0], sigma=1e100)  # the bound: the polygon
    assert float(s(0.5)) == pytest.approx(0.5, abs=1e-12)


# ----------------------------------------------------------------------------- CLI bounds
def test_tolerance_flag_has_the_scenario_fields_bounds(tmp_path, capsys):
    scenario = tmp_path / "s.yaml"
    scenario.write_text("robot: paper24\ntolerance_mm: 1.0e-300\n")
    want = one_line_exit_2(capsys, ["run", str(scenario), "--out", str(tmp_path / "a"), "--quiet"],
                           "tolerance_mm", "1e-300", "[1e-06, 1000] mm")
    flag = one_line_exit_2(capsys, ["run", str(ROOT / "scenarios/paper24.yaml"), "--tolerance-mm", "1e-300",
                                    "--out", str(tmp_path / "b"), "--quiet"], "tolerance_mm", "1e-300")
    assert want.split("tolerance_mm")[1] == flag.split("tolerance_mm")[1]
    one_line_exit_2(capsys, ["compare", str(ROOT / "scenarios/paper24.yaml"), "--tolerances-mm", "0.2,1e-300",
                             "--out", str(tmp_path / "c")], "--tolerances-mm", "[1e-06, 1000] mm")


# ----------------------------------------------------------------------------- sweeps
def _sweep_file(tmp_path: Path, axes: dict) -> Path:
    import yaml

    doc = {"name": "h", "scenario": str(ROOT / "scenarios/paper24.yaml"), "max_steps": 1, "axes": axes,
           "metrics": ["ok", "speed_m_s"], "objective": {"maximize": "speed_m_s"}, "timeout_s": 60}
    path = tmp_path / "h.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


@pytest.mark.parametrize(
    "axis, words",
    [
        ({"range": [0.01, 0.02, 5e-324]}, ["range", "more than 10000 values"]),
        ({"range": [-1e308, 1e308, 1.0]}, ["range", "more than 10000 values"]),
        ({"range": [-1e308, 1e308, 1e307]}, ["point 0", "gait.lift", "[1e-06, 10] m"]),
        ({"range": [1e308, -1e308, -1e307]}, ["point 0", "gait.lift", "[1e-06, 10] m"]),
        ({"linspace": [-1e308, 1e308, 3]}, ["point 0", "gait.lift", "[1e-06, 10] m"]),
    ],
)
def test_sweep_ranges_at_the_ends_of_the_floats(tmp_path, capsys, axis, words):
    sweep = _sweep_file(tmp_path, {"gait.lift": axis})
    one_line_exit_2(capsys, ["sweep", str(sweep), "--out", str(tmp_path / "out")], *words)


def test_sweep_uniform_over_all_the_floats_is_finite():
    from qpgait.sweep.points import _from_unit
    from qpgait.sweep.schema import AxisSpec

    axis = AxisSpec(uniform=[-1e308, 1e308])
    values = [_from_unit(axis, u) for u in (0.0, 0.25, 0.5, 1.0)]
    assert all(np.isfinite(values)) and values[0] == -1e308 and values[-1] == 1e308


@pytest.mark.parametrize("address", ["127.0.0.1:1", "ray://127.0.0.1:1"])
def test_sweep_unreachable_address_fails_in_seconds(tmp_path, capfd, address):
    pytest.importorskip("ray")
    pytest.importorskip("pyarrow")
    sweep = _sweep_file(tmp_path, {"gait.lift": [0.02]})
    t0 = time.perf_counter()
    status = main(["sweep", str(sweep), "--address", address, "--out", str(tmp_path / "out")])
    elapsed = time.perf_counter() - t0
    err = [line for line in capfd.readouterr().err.splitlines() if line.strip()]
    assert status == 2 and elapsed < 10.0, (status, elapsed, err)
    assert len(err) == 1 and "--address" in err[0] and "127.0.0.1:1" in err[0], err


# ----------------------------------------------------------------------------- stream commands
def _stream(tmp_path: Path, commands: Path) -> list[str]:
    return ["stream", str(ROOT / "scenarios/paper24.yaml"), "--commands", str(commands),
            "--out", str(tmp_path / "out"), "--no-figures"]


@pytest.mark.parametrize(
    "text, words",
    [
        ("t,vx,vy,yaw_rate,event\n0.0,0.1,0,0,start\n1.0,0.1,0,0,stop,9\n",
         ["row 3", "6 cells", "header has 5"]),
        ("t,vx\n0.0," + "1" * (200 * 1024) + "\n", ["line", "field larger than field limit"]),
        ("t,vx\n" + "".join(f"{i * 1e-4:.4f},0.1\n" for i in range(1_200_000)), ["bytes", "at most"]),
        ("t,t\n0.0,0.0\n", ["columns", "each once"]),
    ],
    ids=["extra-cell", "cell-over-128KiB", "1.2M-rows", "duplicate-column"],
)
def test_stream_csv_bad_files_are_one_line(tmp_path, capsys, text, words):
    path = tmp_path / "c.csv"
    path.write_text(text)
    one_line_exit_2(capsys, _stream(tmp_path, path), *words)


def test_stream_fifo_as_commands_does_not_block(tmp_path, capsys):
    import os

    fifo = tmp_path / "c.csv"
    os.mkfifo(fifo)  # nothing ever writes to it: opening it would block for ever
    one_line_exit_2(capsys, _stream(tmp_path, fifo), "not a regular file")


def test_many_events_play_in_linear_time():
    from qpgait.online.commands import CommandEvent, CommandScript, play

    class Walker:  # the few members play() uses; one tick per 0.1 ms
        t, dt, walking = 0.0, 1e-4, False

        def command(self, *v):
            self.walking = True

        start = stop = lambda self: None

        def tick(self):
            self.t += self.dt
            return self

    n = 100_000
    events = tuple(CommandEvent(i * 1e-4, (0.1, 0.0, 0.0)) for i in range(n))
    script = CommandScript(events, duration=n * 1e-4)
    t0 = time.perf_counter()
    out = play(Walker(), script)
    assert len(out) >= n - 1 and time.perf_counter() - t0 < 3.0


# ----------------------------------------------------------------------------- run directories
@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    """A 2-step paper24 run (``qpgait run --max-steps 2``), written once."""
    out = tmp_path_factory.mktemp("run") / "run"
    assert main(["run", str(ROOT / "scenarios/paper24.yaml"), "--max-steps", "2", "--out", str(out),
                 "--quiet", "--no-figures"]) == 0  # fmt: skip
    return out


def _edited(run_dir: Path, tmp_path: Path, edit) -> Path:
    import shutil

    out = tmp_path / "edited"
    shutil.copytree(run_dir, out)
    edit(out)
    return out


def _cut_joints(d: Path) -> None:
    lines = (d / "joints.csv").read_text().splitlines(keepends=True)
    (d / "joints.csv").write_text("".join(lines[: len(lines) // 2]))  # at a row boundary


def _cut_both(d: Path) -> None:
    for name in ("joints.csv", "knots.csv"):
        lines = (d / name).read_text().splitlines(keepends=True)
        (d / name).write_text("".join(lines[: len(lines) // 2]))


def _json_edit(name: str, change):
    def edit(d: Path) -> None:
        import json

        doc = json.loads((d / name).read_text())
        change(doc)
        (d / name).write_text(json.dumps(doc))

    return edit


def _last_time(d: Path) -> None:
    lines = (d / "joints.csv").read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[-1].split(",")
    cells[header.index("time")] = "3000.0"
    (d / "joints.csv").write_text("\n".join([*lines[:-1], ",".join(cells)]) + "\n")


def _huge_cell(d: Path) -> None:
    lines = (d / "joints.csv").read_text().splitlines()
    lines[1] = lines[1] + "1" * (200 * 1024)
    (d / "joints.csv").write_text("\n".join(lines) + "\n")


def _other_robot_summary(doc: dict) -> None:
    doc["robot"] = doc["robot_source"] = "talos"


def _nan_foothold(doc: dict) -> None:
    doc["footholds"][1]["x"] = float("nan")


RUN_EDITS = [
    ("joints-cut-in-half", _cut_joints, ["joints.csv has 77 knots", "says 155 were solved"]),
    ("both-csv-cut", _cut_both, ["joints.csv has 77 knots", "155"]),
    ("summary-of-another-robot", _json_edit("summary.json", _other_robot_summary),
     ["plan.json is of robot 'paper24'", "summary.json of 'talos'"]),
    ("plan-of-another-robot", _json_edit("plan.json", lambda d: d.update(robot="talos")),
     ["plan.json is of robot 'talos'", "'paper24'"]),
    ("plan-of-another-walk", _json_edit("plan.json", lambda d: d["knots"]["time"].append(9.0)),
     ["plan.json has 156 knots", "155"]),
    ("last-knot-at-3000-s", _last_time, ["joints.csv's knot 154 is at 3000 s", "plan.json has it at"]),
    ("nan-foothold", _json_edit("plan.json", _nan_foothold), ["plan.json", "foothold", "finite"]),
    ("cell-over-128KiB", _huge_cell, ["joints.csv", "field larger than field limit"]),
]


@pytest.mark.parametrize("edit, words", [e[1:] for e in RUN_EDITS], ids=[e[0] for e in RUN_EDITS])
@pytest.mark.parametrize("command", ["simulate", "view"])
def test_cut_edited_or_mixed_run_dirs_are_refused(run_dir, tmp_path, capsys, command, edit, words):
    if command == "simulate":
        pytest.importorskip("mujoco")
    bad = _edited(run_dir, tmp_path, edit)
    sim_out = ["--out", str(tmp_path / "sim"), "--no-figures"]
    out = sim_out if command == "simulate" else ["-o", str(tmp_path / "a.html")]
    one_line_exit_2(capsys, [command, str(bad), *out], *words)


def test_another_robots_joints_are_refused_by_the_robot(run_dir, tmp_path):
    """summary.json edited to another robot (its dof too): the joints are not that robot's."""
    from qpgait.viewer.run import check_run_robot, load_run

    def edit(d: Path) -> None:
        _json_edit("summary.json", lambda doc: (_other_robot_summary(doc), doc.pop("dof")))(d)
        (d / "plan.json").unlink()

    run = load_run(_edited(run_dir, tmp_path, edit))
    with pytest.raises(InputError, match="lacks 30 joints of talos.*has 24 joints talos has not"):
        check_run_robot(run, robot_by_name("talos"))


def test_replay_length_is_bounded_without_a_plan(run_dir, tmp_path):
    """Without plan.json to check the times against, a replay of 3000 s is refused before it
    allocates its records (7 GB)."""
    pytest.importorskip("mujoco")
    from qpgait.sim import simulate_run

    def edit(d: Path) -> None:
        for name in ("plan.json", "knots.csv"):
            (d / name).unlink()
        _last_time(d)

    with pytest.raises(InputError, match="more than 1200000 steps"):
        simulate_run(_edited(run_dir, tmp_path, edit))


# ----------------------------------------------------------------------------- robots
def _link(name: str, mass: float, sole: bool = False) -> str:
    box = ('<collision><origin xyz="0.03 0 -0.02"/><geometry><box size="0.1 0.05 0.02"/></geometry>'
           "</collision>") if sole else ""  # fmt: skip
    return (f'<link name="{name}"><inertial><mass value="{mass}"/><inertia ixx="0.01" ixy="0" ixz="0" '
            f'iyy="0.01" iyz="0" izz="0.01"/></inertial>{box}</link>\n')  # fmt: skip


def _joint(name: str, parent: str, child: str, xyz: str, axis: str = "0 1 0") -> str:
    return (f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}"/><axis xyz="{axis}"/><limit lower="-2" upper="2" effort="50" velocity="5"/>'
            "</joint>\n")  # fmt: skip


LEG = ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll")


def biped_urdf(path: Path, *, mass: float = 1.0, knee_axis: str = "0 1 0", tail: int = 0,
               extra: str = "") -> Path:  # fmt: skip
    """A 14-joint biped (legs of 6, torso, neck) of 1 kg links; ``tail`` links hung under the head;
    ``mass`` for every link but the pelvis; ``extra`` joints/links appended."""
    parts = ['<robot name="hb">\n', _link("pelvis", 1.0)]
    for s, y in (("l", 0.05), ("r", -0.05)):
        axes = ("0 0 1", "1 0 0", "0 1 0", knee_axis if s == "l" else "0 1 0", "0 1 0", "1 0 0")
        offsets = (f"0 {y} -0.05", "0 0 0", "0 0 0", "0 0 -0.15", "0 0 -0.15", "0 0 0")
        parent = "pelvis"
        for name, axis, xyz in zip(LEG, axes, offsets):
            child = f"{s}_foot" if name == "ankle_roll" else f"{s}_{name}_link"
            parts += [_link(child, mass, sole=child.endswith("foot")),
                      _joint(f"{s}_{name}", parent, child, xyz, axis)]
            parent = child
    parts += [_link("torso", mass), _joint("torso_yaw", "pelvis", "torso", "0 0 0.1", "0 0 1"),
              _link("head", mass), _joint("neck_yaw", "torso", "head", "0 0 0.15", "0 0 1")]  # fmt: skip
    parent = "head"
    for i in range(tail):
        parts += [_link(f"t{i}", mass), _joint(f"t{i}_joint", parent, f"t{i}", "0 0 0.01")]
        parent = f"t{i}"
    parts += [extra, "</robot>\n"]
    path.write_text("".join(parts))
    return path


def biped_spec(tmp_path: Path, urdf: Path, **changes) -> Path:
    import yaml

    doc = {
        "name": "hb", "urdf": str(urdf),
        "limbs": {"left_leg": [f"l_{j}" for j in LEG], "right_leg": [f"r_{j}" for j in LEG],
                  "torso": ["torso_yaw"], "head": ["neck_yaw"]},
        "frames": {"left_foot": "l_foot", "right_foot": "r_foot", "head": "head", "base": "pelvis"},
        "home": {"l_knee": 0.6, "r_knee": 0.6, "l_hip_pitch": -0.3, "r_hip_pitch": -0.3,
                 "l_ankle_pitch": -0.3, "r_ankle_pitch": -0.3},
    }  # fmt: skip
    for key, value in changes.items():
        section, _, field = key.partition("__")
        doc[section] = {**doc[section], field: value} if field else value
    path = tmp_path / "hb.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_the_biped_fixture_is_a_valid_robot(tmp_path, capsys):
    """The premise of the robot cases below: unedited, the URDF and spec load and check."""
    spec = biped_spec(tmp_path, biped_urdf(tmp_path / "hb.urdf"))
    assert main(["robot", "check", str(spec)]) == 0, capsys.readouterr().err


@pytest.mark.parametrize(
    "urdf, words",
    [
        ({"mass": -5.0}, ["l_hip_yaw_link", "mass -5.0 kg", "must be in [0,"]),
        ({"mass": 0.0}, ["every link the joints move has zero mass"]),  # only the pelvis weighs
        ({"knee_axis": "0 0 0"}, ["joint 'l_knee'", "axis '0 0 0'", "not all zero"]),
        ({"knee_axis": "0 nan 1"}, ["joint 'l_knee'", "axis '0 nan 1'"]),
        ({"tail": 500}, ["514 moving joints", "at most 150"]),
        ({"extra": _joint("loop_joint", "l_foot", "torso", "0 0 0.3")},
         ["link 'torso'", "'torso_yaw' and 'loop_joint'", "loop"]),
    ],
    ids=["negative-mass", "massless-moving-links", "axis-000", "axis-nan", "500-link-tail", "joint-loop"],
)
@pytest.mark.parametrize("command", ["init", "check"])
def test_urdfs_the_kinematics_cannot_use(tmp_path, capsys, command, urdf, words):
    path = biped_urdf(tmp_path / "hb.urdf", **urdf)
    argv = (["robot", "init", str(path), "--out", str(tmp_path / "d.yaml")] if command == "init"
            else ["robot", "check", str(biped_spec(tmp_path, path))])  # fmt: skip
    one_line_exit_2(capsys, argv, *words)


def test_a_urdf_without_any_mass(tmp_path, capsys):
    path = biped_urdf(tmp_path / "hb.urdf", mass=0.0)
    path.write_text(path.read_text().replace('<mass value="1.0"/>', '<mass value="0"/>'))
    one_line_exit_2(capsys, ["robot", "init", str(path), "--out", str(tmp_path / "d.yaml")], "zero mass")


@pytest.mark.parametrize(
    "changes, words",
    [
        ({"limbs__right_leg": ["l_hip_yaw", *[f"r_{j}" for j in LEG[1:]]]},
         ["limbs.right_leg", "'l_hip_yaw' is also in limbs.left_leg"]),
        ({"limbs__right_leg": ["torso_yaw", *[f"r_{j}" for j in LEG[1:]]], "limbs__torso": []},
         ["limbs.right_leg", "torso_yaw does not move the right foot"]),
        ({"limbs__left_leg": [f"l_{j}" for j in reversed(LEG)]}, ["limbs.left_leg", "not in order"]),
        ({"frames__right_foot": "l_foot"}, ["limbs.right_leg", "does not move the right foot (l_foot)"]),
        ({"frames__right_foot": "l_foot", "limbs__right_leg": [f"l_{j}" for j in LEG[3:]],
          "limbs__left_leg": [f"l_{j}" for j in LEG[:3]]},
         ["frames.right_foot", "both feet are on one branch"]),
        ({"feet": {"length": 1e300}}, ["feet.length", "1e+300", "10"]),
        ({"feet": {"sole_offset": [0.0, 0.0, -1e300]}}, ["feet.sole_offset", "10"]),
    ],
    ids=["left-joint-in-right-leg", "torso-joint-in-leg", "ankle-to-hip", "one-sole", "one-branch",
         "feet-1e300", "sole-offset-1e300"],
)
def test_robot_check_refuses_wrong_limbs_and_feet(tmp_path, capsys, changes, words):
    spec = biped_spec(tmp_path, biped_urdf(tmp_path / "hb.urdf"), **changes)
    one_line_exit_2(capsys, ["robot", "check", str(spec)], *words)


@pytest.mark.slow  # two sequential sweeps of one point: ~30 s on a loaded machine
def test_resume_refuses_rows_it_cannot_attribute(tmp_path, capsys):
    """sweep.json deleted: --resume of another sweep (same axes, another base) does not adopt the
    rows; with sweep.json, a sweep of another fingerprint is refused too."""
    pytest.importorskip("pyarrow")
    a = _sweep_file(tmp_path, {"gait.lift": [0.02]})
    out = tmp_path / "out"
    assert main(["sweep", str(a), "--out", str(out), "--sequential", "--quiet"]) in (0, 1)
    capsys.readouterr()
    b = tmp_path / "b.yaml"
    b.write_text(a.read_text().replace("paper24.yaml", "paper24_turn.yaml"))
    one_line_exit_2(capsys, ["sweep", str(b), "--out", str(out), "--resume", "--sequential", "--quiet"],
                    "--resume", "another sweep")  # fmt: skip
    (out / "sweep.json").unlink()
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    one_line_exit_2(capsys, ["sweep", str(b), "--out", str(out), "--resume", "--sequential", "--quiet"],
                    "--resume", "results.csv without its sweep.json")  # fmt: skip
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before  # A's best.yaml too


def test_resume_of_a_results_table_with_a_huge_cell(tmp_path):
    pytest.importorskip("pyarrow")
    from qpgait.sweep.results import ResultsStore, columns_for

    columns = columns_for({"gait.lift": "float"}, ["ok"])
    names = [c.name for c in columns]
    (tmp_path / "results.csv").write_text(",".join(names) + "\n0,abc," + "x" * (200 * 1024) + "\n")
    with pytest.raises(InputError, match="results.csv: not a CSV table.*field larger than field limit"):
        ResultsStore(tmp_path, columns, resume=True)
