"""The 3D viewer: run-directory reader, kinematics replay, offline HTML, headless-Chromium render.

Runs are made here with the library (plan → walk → files in the ``qpgait run`` layout). The render
tests take a screenshot in headless Chromium with the robot shown and with it hidden (``#hide=robot``)
and require the robot to cover a share of the picture; every render goes through a local trap
proxy receives any request, and the DevTools protocol lists the page's own requests, so the
"offline" claim is checked at run time too (tests/chromium.py says why not the proxy alone).
"""

from __future__ import annotations

import csv
import json
import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

import qpgait
from qpgait.errors import InputError
from tests.chromium import Chromium
from tests.conftest import robot_by_name

meshcat = pytest.importorskip("meshcat", reason="the viewer needs meshcat (pip install 'qpgait[view]')")

from qpgait.viewer import load_run, write_html  # noqa: E402
from qpgait.viewer.mesh import decimate, simplify, tube  # noqa: E402
from qpgait.viewer.motion import compute_motion  # noqa: E402


# ------------------------------------------------------------------------------ making runs
def _walk(robot: qpgait.Robot, steps: int, knots: int, start: tuple[float, float, float] | None):
    from qpgait.gait import Foothold, GaitParameters, PreviewController, build_gait_plan, plan_footsteps
    from qpgait.ik import load_task_stack, make_solver
    from qpgait.walk import home_com_offset, initial_footholds, walk

    l0, r0 = initial_footholds(robot, robot.q_home)
    if start is not None:  # start elsewhere: feet moved by (dx, dy) and turned by yaw
        dx, dy, yaw = start
        c, s = np.cos(yaw), np.sin(yaw)
        l0, r0 = (
            Foothold(f.side, c * f.x - s * f.y + dx, s * f.x + c * f.y + dy, f.yaw + yaw) for f in (l0, r0)
        )
    off, zc = home_com_offset(robot, robot.q_home)
    params = GaitParameters(
        steps=steps,
        step_length=-0.12 * robot.leg_length,
        step_width=abs(l0.y - r0.y),
        lift=0.05 * robot.leg_length,
        knots_per_step=knots,
        hold_knots=min(3, knots // 4),
        start_standing=0.2,
        end_standing=0.2,
    )
    plan = build_gait_plan(plan_footsteps(params, l0, r0), PreviewController(0.005, zc), com_offset=off)
    stack = load_task_stack("fjacobian")
    return plan, walk(plan, make_solver("qp", robot, stack), robot, stack=stack), off


def write_run(
    out: Path, name: str, steps: int = 2, knots: int = 12, start: tuple[float, float, float] | None = None
) -> Path:
    """A run directory like ``qpgait run`` writes: summary, joints, knots, plan."""
    robot = robot_by_name(name)
    plan, res, off = _walk(robot, steps, knots, start)
    out.mkdir(parents=True, exist_ok=True)
    summary = res.summary()
    summary["robot_source"] = name
    (out / "summary.json").write_text(json.dumps(summary))
    with (out / "joints.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["index", "step", "knot", "time", "stance", *robot.joint_names])
        for k in res.knots:
            w.writerow([k.index, k.step, k.knot_in_step, k.time, k.stance, *map(float, k.q)])
    with (out / "knots.csv").open("w", newline="") as f:
        w = csv.writer(f)
        cols = [f"{q}_{a}" for q in ("swing_target", "swing", "com_target", "com") for a in "xyz"]
        w.writerow(["index", "time", "stance", *cols])
        for k in res.knots:
            vals = [*k.p_world_swing_target, *k.p_world_swing, *k.p_world_com_target, *k.p_world_com]
            w.writerow([k.index, k.time, k.stance, *map(float, vals)])
    fs, pr = plan.footsteps, plan.preview_result
    footholds = [fs.left0, fs.right0] + [s.swing_to for s in fs.steps]
    doc = {
        "footholds": [{"side": f.side, "x": f.x, "y": f.y, "yaw": f.yaw} for f in footholds],
        "times": plan.times.tolist(),
        "swing": plan.p_world_swing.tolist(),
        "com": plan.p_world_com.tolist(),
        "zmp": [k.p_world_zmp.tolist() for k in plan.knots],
        "trace": {"t": pr.t.tolist(), "com": (pr.pos + off).tolist(), "zmp": pr.zmp_ref.tolist()},
    }
    (out / "plan.json").write_text(json.dumps(doc))
    return out


SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[str, Path]:
    """Shortened runs of the shipped scenarios, written by ``qpgait run``'s own writer."""
    from qpgait.scenario import execute, load_scenario, prepare_run, write_outputs

    base = tmp_path_factory.mktemp("runs")
    out = {}
    for name, scenario, steps in (
        ("paper24", "paper24", 4),
        ("talos", "talos_walk", 2),
        ("g1", "g1_walk", 1),
    ):
        setup = prepare_run(load_scenario(SCENARIOS / f"{scenario}.yaml"), max_steps=steps)
        write_outputs(setup, execute(setup), base / name, figures=False)
        out[name] = base / name
    return out


@pytest.fixture(scope="module")
def pages(runs) -> dict[str, Path]:
    return {name: write_html(run) for name, run in runs.items()}


# ------------------------------------------------------------------------------ reader and replay
def test_reader_reads_everything(runs):
    run = load_run(runs["paper24"])
    n = run.summary["knots"]
    assert run.robot_source == "paper24" and n == run.n_knots > 4 * 27  # steps + standing knots
    assert run.q.shape == (n, 24) and run.stance[0] in ("left", "right")
    assert len(run.footholds) == 6 and len(run.swing_traces) == 4
    assert run.planned_swing.shape == (n, 3) and run.planned_com.shape == (n, 3)
    assert run.planned_zmp.shape == (n, 2)
    assert run.com_trace.shape[0] > 100 and run.zmp_trace.shape[0] > 100
    assert run.actual_swing.shape == (n, 3) and run.actual_com.shape == (n, 3)
    plan = json.loads((runs["paper24"] / "plan.json").read_text())
    np.testing.assert_allclose(run.zmp_trace, plan["trace"]["zmp_ref"])  # the reference, not the ZMP


def test_reader_reads_a_hand_made_run(tmp_path):
    """Another layout of the same data (no units in column names, plan keys at the top level)."""
    run = load_run(write_run(tmp_path / "hand", "paper24", steps=2))
    assert len(run.footholds) == 4 and run.swing_traces is None
    assert run.planned_swing is not None and run.planned_zmp is not None and run.zmp_trace is not None
    assert run.actual_swing is not None and run.actual_com is not None
    motion = compute_motion(robot_by_name("paper24"), run)
    np.testing.assert_allclose(motion.swing, run.actual_swing, atol=1e-9)


@pytest.mark.parametrize("name", ["paper24", "talos"])
def test_replay_matches_the_recorded_positions(runs, name):
    """Stance-rooted FK with re-rooting at support switches reproduces the walk's own record."""
    run = load_run(runs[name])
    motion = compute_motion(robot_by_name(name), run)
    assert len(set(run.stance)) == 2  # at least one support switch
    np.testing.assert_allclose(motion.swing, run.actual_swing, atol=1e-9)
    np.testing.assert_allclose(motion.com, run.actual_com, atol=1e-9)
    assert np.all(
        np.abs(motion.T_base[:, :3, :3] @ motion.T_base[:, :3, :3].transpose(0, 2, 1) - np.eye(3)) < 1e-9
    )


def test_replay_of_a_walk_that_starts_elsewhere(tmp_path):
    """The first stance foot is found among the plan's footholds, whatever their order."""
    run_dir = write_run(tmp_path / "moved", "paper24", steps=2, start=(0.3, -0.2, 0.4))
    plan = json.loads((run_dir / "plan.json").read_text())
    plan["footholds"] = plan["footholds"][2:] + plan["footholds"][:2]  # initial feet last
    (run_dir / "plan.json").write_text(json.dumps(plan))
    run = load_run(run_dir)
    motion = compute_motion(robot_by_name("paper24"), run)
    np.testing.assert_allclose(motion.swing, run.actual_swing, atol=1e-9)


def test_minimal_run_and_other_field_names(runs, tmp_path):
    """Only summary.json + joints.csv are required; other names for the optional data are read."""
    src = runs["paper24"]
    minimal = tmp_path / "minimal"
    minimal.mkdir()
    for f in ("summary.json", "joints.csv"):
        shutil.copy(src / f, minimal / f)
    assert load_run(minimal).planned_swing is None
    assert write_html(minimal).is_file()

    other = tmp_path / "other"
    shutil.copytree(minimal, other)
    plan = json.loads((src / "plan.json").read_text())
    swing = np.array(plan["knots"]["swing_target"])
    (other / "plan.json").write_text(
        json.dumps(
            {
                "footsteps": plan["footholds"],
                "plannedSwing": [dict(zip("xyz", p)) for p in swing.tolist()],
                "dense": {
                    "com": {
                        "x": [p[0] for p in plan["trace"]["com"]],
                        "y": [p[1] for p in plan["trace"]["com"]],
                    }
                },
            }
        )
    )
    header, *rows = list(csv.reader((src / "knots.csv").open()))
    renames = {"target_swing": "p_world_swing_target", "swing": "p_world_swing", "com": "p_world_com"}
    for i, h in enumerate(header):
        for old, new in renames.items():
            if h.startswith(old + "_") and h.endswith("_m") and len(h) == len(old) + 4:
                header[i] = f"{new}_{h[-3]}"  # swing_x_m -> p_world_swing_x
    assert "p_world_swing_x" in header
    with (other / "knots.csv").open("w", newline="") as f:
        csv.writer(f).writerows([header, *rows])
    run = load_run(other)
    assert len(run.footholds) == 6
    np.testing.assert_allclose(run.planned_swing, swing)
    assert run.com_trace.shape[1] == 2 and run.actual_swing is not None and run.actual_com is not None


def test_bad_run_dirs(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_run(tmp_path / "nope")
    with pytest.raises(InputError, match="summary.json"):
        load_run(tmp_path)
    (tmp_path / "summary.json").write_text('{"robot_source": "paper24"}')
    with pytest.raises(InputError, match="joints.csv"):
        load_run(tmp_path)
    (tmp_path / "joints.csv").write_text("index,time,stance,l_knee\n0,0.1,middle,0.3\n")
    with pytest.raises(InputError, match="stance"):
        load_run(tmp_path)


def test_cli_view(runs, tmp_path, capsys):
    from qpgait.cli import main

    out = tmp_path / "page.html"
    assert main(["view", str(runs["talos"]), "-o", str(out), "--max-triangles", "20000"]) == 0
    assert out.is_file() and str(out) in capsys.readouterr().out
    assert main(["view", str(tmp_path / "missing")]) == 2
    assert "run directory not found" in capsys.readouterr().err
    # a scenario given for a run directory: named as such, not blamed on an -o nobody gave
    scenario = SCENARIOS / "paper24.yaml"
    assert main(["view", str(scenario)]) == 2
    err = capsys.readouterr().err
    assert "not a run directory" in err and f"qpgait run {scenario}" in err and "-o" not in err
    assert not (SCENARIOS / "paper24.yaml" / "walk.html").exists()


def test_docs_size_table_names_the_default_paper24_walk():
    """docs/viewer.md's paper24 row: the knots of the default plan (and of --chapter's)."""
    from qpgait.scenario import load_scenario, prepare_run

    text = (Path(__file__).resolve().parents[1] / "docs" / "viewer.md").read_text()
    row = next(line for line in text.splitlines() if line.startswith("| `paper24.yaml`"))
    default, chapter = map(int, re.search(r"(\d+) knots; (\d+) with `--chapter`", row).groups())
    scenario = load_scenario(SCENARIOS / "paper24.yaml")
    assert len(prepare_run(scenario).plan.knots) == default
    assert len(prepare_run(scenario, chapter=True).plan.knots) == chapter


# ------------------------------------------------------------------------------ mesh helpers
def test_decimate_meets_the_budget_and_keeps_the_shape():
    from qpgait.viewer.mesh import triangles_of

    g1 = robot_by_name("g1").visual_model()
    V, F = max((triangles_of(go.geometry) for go in g1.geometryObjects), key=lambda t: len(t[1]))
    Vd, Fd = decimate(V, F, len(F) // 5)
    assert 0 < len(Fd) <= len(F) // 5 and Fd.max() < len(Vd)
    np.testing.assert_allclose(Vd.min(axis=0), V.min(axis=0), atol=0.02)
    np.testing.assert_allclose(Vd.max(axis=0), V.max(axis=0), atol=0.02)


def test_tube_and_simplify():
    P = np.c_[np.linspace(0, 1, 50), np.zeros(50), np.zeros(50)]
    assert len(simplify(P, 1e-6)) == 2
    V, F = tube(P[:3], 0.01, sides=6)
    assert V.shape == (18, 3) and F.shape == (24, 3)
    np.testing.assert_allclose(np.linalg.norm(V[:, 1:], axis=1), 0.01)
    assert tube(np.zeros((3, 3)), 0.01) is None


# ------------------------------------------------------------------------------ offline HTML
_FETCH_PATTERNS = [
    r"<script[^>]*\bsrc\s*=",  # no external script at all
    r"""\b(?:src|href|action|poster|data)\s*=\s*["']?\s*(?:https?:)?//""",
    r"""\bfetch\s*\(\s*["'`](?:https?:)?//""",
    r"""\.open\s*\(\s*["'`][A-Za-z]+["'`]\s*,\s*["'`](?:https?:)?//""",
    r"""\bimport\s*(?:\(|[^;"'`]*?\bfrom)\s*["'`](?:https?:)?//""",
    r"""\bimportScripts\s*\(\s*["'`](?:https?:)?//""",
    r"""url\(\s*["']?(?:https?:)?//""",
    r"""new\s+(?:WebSocket|EventSource|Worker)\s*\(\s*["'`](?:wss?:|https?:)?//""",
]


@pytest.mark.parametrize("name", ["paper24", "talos", "g1"])
def test_page_is_self_contained(pages, name):
    text = pages[name].read_text(encoding="utf-8")
    for pattern in _FETCH_PATTERNS:
        hits = re.findall(pattern, text)
        assert not hits, f"{pattern}: {hits[:3]}"
    assert text.count("<script") == 3 and "MeshCat.Viewer" in text
    assert pages[name].stat().st_size < 6e6  # meshes decimated to the default budget


# ------------------------------------------------------------------------------ headless Chromium
heavy = pytest.mark.heavy  # Chromium (and MuJoCo for the replay): skipped unless QPGAIT_FULL=1 (.ci/run)

def _chromium() -> str | None:
    for exe in (os.environ.get("QPGAIT_CHROMIUM"), "chromium", "chromium-browser", "google-chrome"):
        if exe and shutil.which(exe):
            return shutil.which(exe)
    return None


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    """One headless Chromium for the module, driven over the DevTools protocol (tests/chromium.py)."""
    exe = _chromium()
    if exe is None:
        pytest.skip("no Chromium: install Debian's 'chromium' (apt-get install -y chromium; .ci/run does)")
    with Chromium(exe, tmp_path_factory.mktemp("chromium-profile")) as chromium:
        yield chromium


_READY = "document.body && document.body.getAttribute('data-qpgait-ready') === '1'"


def _render(browser: Chromium, url: str, png: Path, settle: float = 0.5) -> tuple[np.ndarray, list[str]]:
    """(RGB screenshot of the page once the viewer is ready, the network URLs the page requested)."""
    import matplotlib.image

    tab = browser.open(url)
    tab.wait_for(_READY)
    browser.pump(settle)  # a few frames drawn
    tab.screenshot(png)
    return matplotlib.image.imread(str(png))[..., :3], tab.requests()


def _robot_share(browser: Chromium, page: Path, tmp_path: Path, t: float) -> tuple[float, float, Path]:
    """(share of pixels that change when the robot is hidden, grey-level variance, screenshot)."""
    url = page.resolve().as_uri()
    png = tmp_path / f"{page.parent.name}.png"
    shown, req_shown = _render(browser, f"{url}#t={t}", png)
    hidden, req_hidden = _render(
        browser, f"{url}#t={t}&hide=robot", tmp_path / f"{page.parent.name}-hidden.png"
    )
    assert not req_shown + req_hidden, f"the page made network requests: {req_shown + req_hidden}"
    diff = np.abs(shown - hidden).max(axis=2) > 0.08
    return float(diff.mean()), float(shown.mean(axis=2).var()), png


@heavy
def test_page_requests_are_seen(browser, tmp_path):
    """Control: a page that fetches is caught, by URL, and only the page's own requests are listed
    (the browser's background traffic reaches the trap proxy, never this list)."""
    page = tmp_path / "fetching.html"
    page.write_text(
        '<img src="http://example.com/x.png"><script>fetch("https://example.org/d.json");'
        "new Worker(URL.createObjectURL(new Blob([\"fetch('http://example.net/w')\"])));</script>"
    )
    tab = browser.open(page.as_uri())
    browser.pump(1.5)
    hosts = {re.match(r"\w+://([^/:]+)", u).group(1) for u in tab.requests()}
    assert hosts == {"example.com", "example.org", "example.net"}
    clean = tmp_path / "clean.html"
    clean.write_text("<p>no requests</p>")
    tab = browser.open(clean.as_uri())
    browser.pump(0.5)
    assert tab.requests() == []


@heavy
def test_controls_play_and_seek(browser, pages):
    """The page starts playing; ``#t=`` pauses at that time (read back from the rendered DOM)."""
    url = pages["paper24"].resolve().as_uri()
    dom, requests = {}, []
    for key, suffix in (("playing", ""), ("paused", "#t=0.5")):
        tab = browser.open(url + suffix)
        tab.wait_for(_READY)
        browser.pump(0.5)
        dom[key] = tab.dom()
        requests += tab.requests()
    assert not requests, f"the page made network requests: {requests}"
    for text in dom.values():
        assert 'data-qpgait-ready="1"' in text and '<div id="qp-error" hidden' in text
    label = re.compile(r'<span id="qp-label">t = ([0-9.]+) / ([0-9.]+) s')
    t_play, duration = map(float, label.search(dom["playing"]).groups())
    # playing: the clock has advanced (how far depends on how busy the machine is) and shows "Pause"
    assert 0.0 <= t_play <= duration and "Pause</button>" in dom["playing"]
    assert label.search(dom["paused"]).group(1) == "0.500" and "Play</button>" in dom["paused"]


@heavy
@pytest.mark.parametrize("name", ["paper24", "talos", "g1"])
def test_robot_is_drawn(browser, pages, runs, tmp_path, name):
    share, variance, _ = _robot_share(
        browser, pages[name], tmp_path, t=float(load_run(runs[name]).times[-1]) / 2
    )
    assert variance > 1e-3, "blank screenshot"
    assert share > 0.02, f"the robot covers only {share:.2%} of the picture"


@heavy
def test_robot_without_visuals_draws_its_skeleton(browser, runs, tmp_path):
    """A URDF without <visual> elements: the robot is drawn as links between joint origins."""
    data = Path(qpgait.robot.__file__).parent / "data"
    urdf = re.sub(r"<visual>.*?</visual>", "", (data / "paper24.urdf").read_text(), flags=re.S)
    assert "<visual" not in urdf
    (tmp_path / "bare.urdf").write_text(urdf)
    spec = yaml.safe_load((data / "paper24.yaml").read_text())
    spec.update(name="paper24_bare", urdf=str(tmp_path / "bare.urdf"))
    (tmp_path / "bare.yaml").write_text(yaml.safe_dump(spec))
    run = tmp_path / "bare-run"
    shutil.copytree(runs["paper24"], run)
    summary = json.loads((run / "summary.json").read_text())
    summary.update(robot_source=str(tmp_path / "bare.yaml"), robot="paper24_bare")
    (run / "summary.json").write_text(json.dumps(summary))
    plan = json.loads((run / "plan.json").read_text())  # (the files of a run name one robot)
    (run / "plan.json").write_text(json.dumps({**plan, "robot": "paper24_bare"}))
    assert qpgait.load_robot(tmp_path / "bare.yaml").visual_model().ngeoms == 0
    page = write_html(run)
    share, variance, _ = _robot_share(browser, page, tmp_path, t=1.0)
    assert variance > 1e-3 and share > 0.003, f"skeleton covers {share:.2%}"


@pytest.fixture(scope="module")
def simulated(runs, tmp_path_factory) -> Path:
    """The paper24 run with its MuJoCo replay (sim.csv), whose clip starts before the walk (the
    settle) and ends after it (the hold)."""
    pytest.importorskip("mujoco", reason="the replay needs mujoco")
    from qpgait.sim import SimSettings, simulate_run, write_sim_outputs

    run = tmp_path_factory.mktemp("sim") / "simulated"
    shutil.copytree(runs["paper24"], run)
    write_sim_outputs(simulate_run(run, SimSettings(settle=0.3, hold=0.6)), run, figures=False)
    return run


@heavy
def test_page_shows_the_mujoco_replay_beside_the_plan(browser, simulated, tmp_path):
    """With a sim.csv (qpgait simulate) the page animates the replayed robot as a skeleton, its
    own toggle 'simulated'; hiding the planned robot leaves it drawn."""
    run = simulated
    data = load_run(run)
    assert data.sim_times is not None and data.sim_q.shape[1] == 24 and data.sim_base.shape[1:] == (4, 4)
    page = write_html(run)
    text = page.read_text(encoding="utf-8")
    assert "/qpgait/sim_robot" in text and "simulated (MuJoCo)" in text
    url = page.resolve().as_uri()
    only_sim, req1 = _render(browser, f"{url}#t=1.0&hide=robot", tmp_path / "only-sim.png")
    nothing, req2 = _render(browser, f"{url}#t=1.0&hide=robot,simulated", tmp_path / "nothing.png")
    assert not req1 + req2
    assert (np.abs(only_sim - nothing).max(axis=2) > 0.08).mean() > 0.002  # the skeleton is drawn


def _pelvis_gap_js() -> str:
    """JavaScript: [clock (s), distance (m) between the planned and the replayed base]."""
    return """(function () {
      var a = viewer.scene_tree.find(["qpgait", "robot", "universe"]).object;
      var b = viewer.scene_tree.find(["qpgait", "sim_robot", "universe"]).object;
      viewer.scene.updateMatrixWorld(true);
      var p = a.matrixWorld.elements, q = b.matrixWorld.elements;
      var d = Math.hypot(p[12] - q[12], p[13] - q[13], p[14] - q[14]);
      return [viewer.animator.actions[0].time, d];
    })()"""


@heavy
def test_replayed_skeleton_stays_with_the_robot_while_playing(browser, simulated):
    """Playing for several loops, the MuJoCo skeleton's base stays within 1 cm of the planned
    robot's (they were 0.9 s apart after one loop when each node looped its own clip)."""
    data = load_run(simulated)
    assert data.sim_times[0] < data.times[0] - 0.2 and data.sim_times[-1] > data.times[-1] + 0.5
    tab = browser.open(write_html(simulated).resolve().as_uri() + "#speed=2")
    tab.wait_for(_READY)
    duration = float(data.times[-1])
    clock, gap = [], []
    def enough() -> bool:  # looped three times, and the samples cover the walk (a loaded machine
        # samples sparsely: keep sampling until they do)
        return int(np.sum(np.diff(clock) < 0)) >= 3 and np.ptp(clock) > 0.8 * duration

    while len(clock) < 1200 and not (clock and enough()):
        t, d = tab.evaluate(_pelvis_gap_js())
        clock.append(t)
        gap.append(d)
        browser.pump(0.05)
    wraps = int(np.sum(np.diff(clock) < 0))
    assert wraps >= 3, f"the animation looped {wraps} times in {len(clock)} samples"
    walking = np.ptp(clock) > 0.8 * duration  # the samples cover the walk, not only the standing
    assert walking and max(gap) < 0.01, f"skeleton {max(gap) * 1e3:.1f} mm from the robot's base"
