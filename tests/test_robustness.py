"""The perturbation benchmark: its modifiers change the MuJoCo model and loop as they say, the
push search finds a threshold, rows are journaled and a resumed benchmark runs each trial once."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("mujoco")

from qpgait.robustness import runner as runner_mod  # noqa: E402
from qpgait.robustness.perturb import (  # noqa: E402
    TERRAIN_GEOM,
    Perturbation,
    PerturbedPlant,
    _sole_corners,
    add_terrain,
    perturbed_model,
    trunk_body,
)
from qpgait.robustness.trials import PushSettings, bisect_push, sampled_trials  # noqa: E402
from qpgait.robustness.worker import trial_columns  # noqa: E402
from tests.conftest import robot_by_name  # noqa: E402

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"


@pytest.fixture(scope="module")
def sim():
    from qpgait.sim import build_sim_model

    return build_sim_model(robot_by_name("paper24"), edit=add_terrain)


def _upright_trial(task, trial):
    """A stand-in for run_trial: every trial stays upright (the row a real one writes)."""
    row = trial_columns(trial, task.controller)
    row.update(status="ok", upright=True, mass_kg=5.0, elapsed_s=0.01, simulated_s=1.0,
               fall_time_s=None, fall_reason=None)  # fmt: skip
    return row


def _at_rest(sim):
    """MjData of ``sim`` with the robot at home, its first stance sole on the floor at z = 0."""
    import mujoco

    from qpgait.viewer.motion import initial_stance_pose  # noqa: F401  (the replay's own placement)

    data = mujoco.MjData(sim.model)
    T = np.eye(4)
    T[2, 3] = 1.0
    sim.set_state(data, T, sim.robot.q_home)
    lowest = min(float(data.site_xpos[sim.sole_site[s]][2]) for s in ("left", "right"))
    T[2, 3] -= lowest
    sim.set_state(data, T, sim.robot.q_home)
    return data


# ------------------------------------------------------------------------------ model modifiers
def test_masses_and_trunk_com_change_the_model_only_in_the_copy(sim):
    nominal = sim.model.body_mass.copy()
    p = perturbed_model(sim, Perturbation(seed=3, mass_spread=0.1, com_shift=(0.02, -0.01, 0.005)))
    k = p.model.body_mass[1:] / np.where(nominal[1:] > 0, nominal[1:], 1)
    heavy = nominal[1:] > 0
    assert np.all(np.abs(k[heavy] - 1) <= 0.1 + 1e-12) and np.std(k[heavy]) > 0.01  # each body its own
    ratio = p.model.body_inertia[1:][heavy] / sim.model.body_inertia[1:][heavy]
    assert np.allclose(ratio, k[heavy][:, None])  # the inertia scales with the mass
    b = trunk_body(sim)
    assert np.allclose(p.model.body_ipos[b] - sim.model.body_ipos[b], (0.02, -0.01, 0.005))
    assert np.array_equal(sim.model.body_mass, nominal)  # the shared model untouched
    same = perturbed_model(sim, Perturbation(seed=3, mass_spread=0.1))
    assert np.array_equal(same.model.body_mass, p.model.body_mass)  # the seed decides


def test_gains_effort_and_friction(sim):
    act = sim.actuator
    p = perturbed_model(sim, Perturbation(seed=1, gain_spread=0.3, effort_scale=0.8, friction=0.4))
    m0, m = sim.model, p.model
    k = m.actuator_gainprm[act, 0] / m0.actuator_gainprm[act, 0]
    assert np.all((k >= 0.7) & (k <= 1.3)) and k.max() - k.min() > 0.1
    assert np.allclose(m.actuator_biasprm[act, 1] / m0.actuator_biasprm[act, 1], k)  # -kp
    assert np.allclose(m.actuator_biasprm[act, 2] / m0.actuator_biasprm[act, 2], k)  # -kd
    limited = m0.actuator_forcelimited[act] > 0
    assert limited.any()
    assert np.allclose(m.actuator_forcerange[act][limited], 0.8 * m0.actuator_forcerange[act][limited])
    soles = [int(m.geom(f"{s}_sole").id) for s in ("left", "right")]
    assert np.all(m.geom_friction[[sim.floor_geom, *soles], 0] == 0.4)


def test_tilted_floor_touches_the_soles_without_cutting_them(sim):
    p = Perturbation(tilt=math.radians(2.0), tilt_azimuth=0.7)
    s2 = perturbed_model(sim, p)
    data = _at_rest(s2)
    PerturbedPlant(p).start(s2, data, floor_z=0.0)
    import mujoco

    R = np.empty(9)
    mujoco.mju_quat2Mat(R, s2.model.geom_quat[s2.floor_geom])
    n = R.reshape(3, 3)[:, 2]
    assert math.degrees(math.acos(n[2])) == pytest.approx(2.0, abs=1e-9)
    assert math.atan2(n[1], n[0]) == pytest.approx(0.7, abs=1e-9)  # the floor descends along the azimuth
    corners = _sole_corners(s2, data)
    height = (corners - s2.model.geom_pos[s2.floor_geom]) @ n
    assert height.min() == pytest.approx(0.0, abs=1e-12)  # the lowest corner on the plane
    assert height.max() > 1e-3  # the others above it: the floor slopes under the feet


def test_heightfield_replaces_the_floor(sim):
    amp = 0.005
    p = Perturbation(seed=7, terrain_amplitude=amp)
    s2 = perturbed_model(sim, p)
    m = s2.model
    g = m.geom(TERRAIN_GEOM).id
    assert m.geom_contype[g] == 1 and m.geom_conaffinity[g] == 2
    assert m.geom_contype[s2.floor_geom] == 0 and m.geom_conaffinity[s2.floor_geom] == 0
    data = _at_rest(s2)
    PerturbedPlant(p).start(s2, data, floor_z=0.0)
    h = m.geom_dataid[g]
    top = m.hfield_size[h][2]
    z = m.geom_pos[g][2] + top * m.hfield_data  # the surface's heights [m]
    assert z.min() >= -amp - 1e-12 and z.max() <= amp + 1e-12
    assert z.std() > 0.5 * amp / math.sqrt(3)  # uniform in ± amp: std amp / sqrt(3)
    # flat under the first footprint: the surface at the soles' centres is the floor's height
    nrow, ncol = m.hfield_nrow[h], m.hfield_ncol[h]
    rx, ry = m.hfield_size[h][:2]
    grid = z.reshape(nrow, ncol)
    for side in ("left", "right"):
        x, y = data.site_xpos[s2.sole_site[side]][:2] - m.geom_pos[g][:2]
        i, j = round((y + ry) / (2 * ry) * (nrow - 1)), round((x + rx) / (2 * rx) * (ncol - 1))
        assert grid[i, j] == pytest.approx(0.0, abs=1e-12)
    # a model without the heightfield refuses a terrain trial
    from qpgait.sim import build_sim_model

    with pytest.raises(ValueError, match="add_terrain"):
        perturbed_model(build_sim_model(robot_by_name("paper24")), p)


def test_latency_delays_the_targets_by_its_steps(sim):
    dt = sim.model.opt.timestep
    p = Perturbation(latency=0.004)
    plant = PerturbedPlant(p)
    plant.start(sim, _at_rest(sim), 0.0)
    d = plant.delay_steps
    assert d == round(0.004 / dt) == 16
    n = len(sim.actuator)
    out = [plant.command(k, np.full(n, float(k)))[0] for k in range(60)]
    assert out == [float(max(0, k - d)) for k in range(60)]
    none = PerturbedPlant(Perturbation())
    none.start(sim, _at_rest(sim), 0.0)
    assert none.command(5, np.full(n, 5.0))[0] == 5.0


def test_encoder_noise_and_imu_bias(sim):
    n = len(sim.actuator)
    plant = PerturbedPlant(Perturbation(seed=2, encoder_noise=1e-3))
    plant.start(sim, _at_rest(sim), 0.0)
    noise = np.array([plant.command(k, np.zeros(n)) for k in range(400)])
    assert abs(noise.mean()) < 2e-4 and noise.std() == pytest.approx(1e-3, rel=0.1)
    data = _at_rest(sim)
    plant = PerturbedPlant(Perturbation(imu_bias=(0.0, 0.01)))
    plant.start(sim, data, 0.0)
    base = data.xpos[sim.base_body].copy()
    com = base + np.array([0.0, 0.0, 0.2])
    c, v, feet, _ = plant.sense(0, com, np.zeros(3), {"left": base - [0, 0, 0.3]}, {})
    assert c[0] == pytest.approx(0.2 * math.sin(0.01)) and feet["left"][0] == pytest.approx(
        -0.3 * math.sin(0.01)
    )


def test_push_applies_its_impulse_at_the_pelvis_in_its_window(sim):
    data = _at_rest(sim)
    p = Perturbation(push_impulse=2.0, push_direction=math.pi / 2, push_time=1.0, push_duration=0.1)
    plant = PerturbedPlant(p)
    plant.start(sim, data, 0.0)
    dt = sim.model.opt.timestep
    impulse = np.zeros(3)
    for k in range(int(1.3 / dt)):
        plant.before_step(k, k * dt, data)
        impulse += data.xfrc_applied[sim.base_body, :3] * dt
    assert np.linalg.norm(impulse) == pytest.approx(2.0, rel=1e-2)
    R = data.xmat[sim.base_body].reshape(3, 3)
    left = R[:, 1] / np.linalg.norm(R[:2, 1])
    assert impulse[:2] @ left[:2] == pytest.approx(np.linalg.norm(impulse), rel=1e-6)  # 90 deg: to the left
    assert not data.xfrc_applied.any()  # off after the window
    assert plant.stop(1.1 + 1e-9) is False and PerturbedPlant(
        Perturbation(push_impulse=1.0, push_time=1.0, stop_after=0.5)
    ).stop(1.6)


# ------------------------------------------------------------------------------ search, trials
@pytest.mark.parametrize("threshold", [0.03, 0.37, 1.23])
def test_bisection_finds_a_known_threshold(threshold):
    s = PushSettings(dv_start=0.1, dv_max=1.6, dv_tolerance=0.01)
    search = bisect_push(lambda dv: dv <= threshold, s)
    assert search.survived <= threshold < search.fallen
    assert search.fallen - search.survived <= 0.01 + 1e-12
    assert len(search.probes) <= 12


def test_bisection_stops_at_the_cap():
    s = PushSettings(dv_start=0.1, dv_max=1.0)
    search = bisect_push(lambda dv: True, s)
    assert search.survived == 1.0 and search.fallen is None
    assert [dv for dv, _ in search.probes] == [0.1, 0.2, 0.4, 0.8, 1.0]


def test_sampled_trials_are_seeded_and_within_their_ranges():
    a, b = sampled_trials(3, 11), sampled_trials(3, 11)
    assert a == b and a != sampled_trials(3, 12)
    assert len(a) == 1 + 3 * 10 and len({t.trial_id for t in a}) == len(a)
    for t in a:
        p = t.perturbation
        assert all(abs(c) <= 0.02 for c in p.com_shift)
        assert p.friction is None or 0.4 <= p.friction <= 1.0
        assert 0 <= p.tilt <= math.radians(2.0)
        assert p.latency == 0 or 0.002 <= p.latency <= 0.010
    combined = [t for t in a if t.kind == "all"][0].perturbation
    assert combined.mass_spread and combined.latency and combined.terrain_amplitude and combined.imu_noise


# ------------------------------------------------------------------------------ rows, resume
def _short_run(tmp_path: Path) -> Path:
    from qpgait.scenario import execute, load_scenario, prepare_run, write_outputs

    setup = prepare_run(load_scenario(SCENARIOS / "paper24.yaml"), max_steps=3)
    run = tmp_path / "walk"
    write_outputs(setup, execute(setup), run, figures=False)
    return run


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    return _short_run(tmp_path_factory.mktemp("robustness"))


def test_rows_are_written_and_resume_runs_each_trial_once(short_run, tmp_path, monkeypatch):
    pytest.importorskip("pyarrow")
    calls: list[str] = []

    def fake(task, trial):  # survival known: pushes up to 0.3 m/s, every sampled trial but tilt
        calls.append(trial.trial_id)
        if len(calls) == stop_at[0]:
            raise KeyboardInterrupt
        up = trial.push_dv <= 0.3 if trial.push_dv is not None else trial.kind != "tilt"
        row = trial_columns(trial, task.controller)
        fall = {"fall_time_s": None if up else 2.0, "fall_reason": None if up else "x y"}
        row.update(status="ok", upright=up, mass_kg=5.0, elapsed_s=0.01, simulated_s=1.0, **fall)
        return row

    monkeypatch.setattr(runner_mod, "run_trial", fake)
    spec = runner_mod.BenchmarkSpec(
        short_run, trials=1, pushes=PushSettings(directions=2, phases=(0.25,), dv_tolerance=0.05)
    )
    # the reference: one session
    stop_at = [0]
    full = runner_mod.run_benchmark(spec, tmp_path / "full", sequential=True)
    ids = list(calls)
    assert len(ids) == len(set(ids)) == len(full.rows)
    # interrupted after 7 trials, resumed: every trial once, the same rows
    calls.clear()
    stop_at = [8]
    with pytest.raises(KeyboardInterrupt):
        runner_mod.run_benchmark(spec, tmp_path / "cut", sequential=True)
    assert len(calls) == 8
    first = calls[:7]
    doc = json.loads((tmp_path / "cut" / "robustness.json").read_text())
    assert doc["status"] == "interrupted"
    lines = (tmp_path / "cut" / "results.csv").read_text().splitlines()
    assert len(lines) == 1 + 7
    calls.clear()
    stop_at = [0]
    again = runner_mod.run_benchmark(spec, tmp_path / "cut", sequential=True, resume=True)
    assert sorted(first + calls) == sorted(ids)  # each trial once over both sessions
    assert again.resumed == 7 and again.ran == len(ids) - 7
    key = lambda r: (r["point_id"], r["upright"], r["push_dv_m_s"])  # noqa: E731
    assert sorted(map(key, again.rows)) == sorted(map(key, full.rows))
    summary = again.document["summary"]
    assert summary["categories"]["contact"]["kinds"]["tilt"]["survival_rate"] == 0.0
    assert summary["categories"]["model"]["survival_rate"] == 1.0
    for cell in summary["pushes"]["cells"]:
        assert cell["dv_survived_m_s"] <= 0.3 < cell["dv_fallen_m_s"] <= cell["dv_survived_m_s"] + 0.05 + 1e-9
    assert (tmp_path / "cut" / "pushes.png").stat().st_size > 0
    assert "| 0 |" in (tmp_path / "cut" / "robustness.md").read_text()
    # another benchmark in the same directory is refused, with one clear line
    from qpgait.errors import InputError

    with pytest.raises(InputError, match="another benchmark"):
        runner_mod.run_benchmark(
            runner_mod.BenchmarkSpec(short_run, trials=2, pushes=None),
            tmp_path / "cut",
            sequential=True,
            resume=True,
        )


def test_overwrite_leaves_no_report_of_the_previous_benchmark(short_run, tmp_path, monkeypatch):
    """--overwrite removes the old robustness.md and pushes.png with the old rows: a report that
    cannot be drawn this time does not leave the previous benchmark's beside the new rows."""
    pytest.importorskip("pyarrow")
    from qpgait.robustness import report as report_mod

    monkeypatch.setattr(runner_mod, "run_trial", _upright_trial)
    spec = runner_mod.BenchmarkSpec(short_run, trials=1, pushes=PushSettings(directions=1, phases=(0.25,)))
    out = tmp_path / "b"
    runner_mod.run_benchmark(spec, out, sequential=True)
    assert (out / report_mod.MD_NAME).is_file() and (out / report_mod.PNG_NAME).is_file()

    def broken(*args, **kwargs):
        raise RuntimeError("no report this time")

    monkeypatch.setattr(report_mod, "write_report", broken)
    again = runner_mod.run_benchmark(replace(spec, trials=2), out, sequential=True, overwrite=True)
    assert again.ran == len(again.rows) > 0
    assert not (out / report_mod.MD_NAME).exists() and not (out / report_mod.PNG_NAME).exists()
    assert json.loads((out / "robustness.json").read_text())["status"] == "complete"


def test_a_scenario_benchmark_writes_beside_its_run(short_run, tmp_path, monkeypatch):
    """``qpgait robustness SCENARIO --out OUT`` runs the scenario into OUT/run first: OUT holding
    only that run is taken (it was refused as not a qpgait output), a foreign file beside it is not."""
    import shutil

    pytest.importorskip("pyarrow")
    from qpgait.errors import InputError

    monkeypatch.setattr(runner_mod, "run_trial", _upright_trial)
    out = tmp_path / "bench"
    shutil.copytree(short_run, out / "run")
    spec = runner_mod.BenchmarkSpec(out / "run", trials=0, pushes=None)
    outcome = runner_mod.run_benchmark(spec, out, sequential=True)
    assert outcome.ran == len(outcome.rows) > 0 and (out / "robustness.json").is_file()
    other = tmp_path / "other"
    shutil.copytree(short_run, other / "run")
    (other / "notes.txt").write_text("mine")
    with pytest.raises(InputError, match="not a qpgait output"):
        runner_mod.run_benchmark(runner_mod.BenchmarkSpec(other / "run", trials=0, pushes=None), other,
                                 sequential=True)  # fmt: skip


def test_a_closed_loop_benchmark_without_the_scenario_is_refused(short_run, tmp_path):
    """--controller closed walks the run's scenario: a run whose scenario_file is gone is refused
    before any trial (each trial was a row of the same error)."""
    import shutil

    from qpgait.errors import InputError

    run = tmp_path / "moved"
    shutil.copytree(short_run, run)
    doc = json.loads((run / "summary.json").read_text())
    doc["scenario_file"] = str(tmp_path / "gone.yaml")
    (run / "summary.json").write_text(json.dumps(doc))
    spec = runner_mod.BenchmarkSpec(run, trials=0, controller="closed", pushes=None)
    with pytest.raises(InputError, match="scenario_file"):
        runner_mod.run_benchmark(spec, tmp_path / "out", sequential=True)
    assert not (tmp_path / "out").exists()


def test_view_of_a_benchmark_without_its_description_exits_2(short_run, tmp_path, monkeypatch, capsys):
    """--view reads robustness.json's benchmark: without it, one line and exit 2 (a KeyError)."""
    pytest.importorskip("pyarrow")
    from qpgait.cli import main

    monkeypatch.setattr(runner_mod, "run_trial", _upright_trial)
    out = tmp_path / "b"
    runner_mod.run_benchmark(runner_mod.BenchmarkSpec(short_run, trials=0, pushes=None), out, sequential=True)
    doc = json.loads((out / "robustness.json").read_text())
    del doc["benchmark"]
    (out / "robustness.json").write_text(json.dumps(doc))
    assert main(["robustness", str(short_run), "--out", str(out), "--view", "nominal"]) == 2
    err = capsys.readouterr().err
    assert "does not describe its benchmark" in err and "Traceback" not in err


def test_cli_bad_input_exits_2(short_run, tmp_path, capsys):
    from qpgait.cli import main

    assert main(["robustness", str(tmp_path / "nothing"), "--out", str(tmp_path / "o")]) == 2
    assert "no such run directory" in capsys.readouterr().err
    assert main(["robustness", str(short_run), "--out", str(tmp_path / "o"), "--phases", "0.2,1.5"]) == 2
    assert "--phases" in capsys.readouterr().err
    assert main(["robustness", str(short_run), "--out", str(tmp_path / "o"), "--stiffness-bound", "-1"]) == 2
    assert "--stiffness-bound" in capsys.readouterr().err
    for workers in ("0", "-3"):  # refused before anything is written (Ray refused it after)
        assert main(["robustness", str(short_run), "--out", str(tmp_path / "w"), "--workers", workers]) == 2
        assert "--workers" in capsys.readouterr().err
    assert not (tmp_path / "w").exists()
    bad = tmp_path / "bad_run"
    bad.mkdir()
    (bad / "joints.csv").write_text((short_run / "joints.csv").read_text())
    for text, said in (("{not json", "not a JSON mapping"), ('{"planned": 3}', "names no robot")):
        (bad / "summary.json").write_text(text)
        assert main(["robustness", str(bad), "--out", str(tmp_path / "o2"), "--sequential"]) == 2
        err = capsys.readouterr().err
        assert said in err and "summary.json" in err and "unknown robot" not in err
        assert not (tmp_path / "o2").exists()  # (no empty output directory left)


def test_cli_refuses_a_bad_out_before_any_work(short_run, tmp_path, capsys):
    """--out that is a file or another program's directory: one line, exit 2, nothing created."""
    from qpgait.cli import main

    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    for out in (a_file, foreign):
        assert main(["robustness", str(short_run), "--out", str(out), "--sequential", "--no-pushes"]) == 2
        err = capsys.readouterr().err
        assert "--out" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert sorted(p.name for p in foreign.iterdir()) == ["notes.txt"]


def test_the_stiffness_bound_reaches_the_trials_servos(short_run):
    """``--stiffness-bound K``: every trial's servos at most K x mass x leg length stiff, kd = 20 ms
    kp; a benchmark without it keeps its fingerprint (an earlier one resumes)."""
    from qpgait.robustness.worker import _Context, task_for

    plain, bounded = task_for(short_run, "open_loop", 5e-4), task_for(short_run, "open_loop", 5e-4, 200.0)
    assert plain.fingerprint != bounded.fingerprint and plain.stiffness_bound is None
    soft, stiff = _Context(bounded).sim.gains, _Context(plain).sim.gains
    robot = robot_by_name("paper24")
    cap = 200.0 * robot.mass * robot.leg_length
    assert soft.kp.max() <= cap * (1 + 1e-9) < stiff.kp.max()
    assert np.allclose(soft.kd, 0.02 * soft.kp)


@pytest.mark.slow
def test_a_real_tiny_benchmark_on_paper24(short_run, tmp_path, capsys):
    """The nominal walk and one push cell in MuJoCo; then one trial replayed for the viewer."""
    pytest.importorskip("pyarrow")
    from qpgait.cli import main

    out = tmp_path / "bench"
    args = ["robustness", str(short_run), "--out", str(out), "--trials", "0", "--directions", "1"]
    assert main([*args, "--phases", "0.25", "--dv-tolerance", "1.0", "--sequential"]) == 0
    doc = json.loads((out / "robustness.json").read_text())
    s = doc["summary"]
    assert s["categories"]["nominal"]["survived"] == 1  # the plan walks, unperturbed
    (cell,) = s["pushes"]["cells"]
    assert cell["complete"] and cell["dv_survived_m_s"] >= 0.1  # a 0.1 m/s push is survived
    assert cell["impulse_survived_N_s"] == pytest.approx(cell["dv_survived_m_s"] * doc["mass_kg"])
    assert main(["robustness", str(short_run), "--out", str(out), "--view", "push-d0-p0-0"]) == 0
    assert (out / "trials" / "push-d0-p0-0" / "sim.csv").is_file()
    assert json.loads((out / "trials" / "push-d0-p0-0" / "summary.json").read_text())["robot"] == "paper24"
    again = json.loads((out / "trials" / "push-d0-p0-0" / "sim.json").read_text())
    assert again["upright"] is True  # the same seeded trial, the same outcome (0.1 m/s survived)
    assert "qpgait view" in capsys.readouterr().out
    # the replay's directory is an output directory as any: a link planted there is replaced, not
    # written through (the run's files were copied through it with shutil.copyfile)
    outside = tmp_path / "outside.json"
    outside.write_text("mine")
    (out / "trials" / "push-d0-p0-0" / "plan.json").unlink()
    (out / "trials" / "push-d0-p0-0" / "plan.json").symlink_to(outside)
    assert main(["robustness", str(short_run), "--out", str(out), "--view", "push-d0-p0-0"]) == 0
    assert outside.read_text() == "mine"
    assert not (out / "trials" / "push-d0-p0-0" / "plan.json").is_symlink()


@pytest.mark.slow
def test_trials_run_on_ray(short_run, tmp_path):
    """The default driver: a local Ray with one worker runs the nominal trial and a push probe."""
    pytest.importorskip("ray")
    pytest.importorskip("pyarrow")
    spec = runner_mod.BenchmarkSpec(
        short_run, trials=0, timestep=5e-4, pushes=PushSettings(directions=1, phases=(0.25,), dv_max=0.1)
    )
    outcome = runner_mod.run_benchmark(spec, tmp_path / "ray", workers=1)
    assert outcome.mode == "ray"
    assert sorted(r["point_id"] for r in outcome.rows) == ["nominal", "push-d0-p0-0"]
    assert all(r["status"] == "ok" and r["upright"] for r in outcome.rows)
    assert outcome.searches[(0, 0)].survived == 0.1 and outcome.searches[(0, 0)].next() is None


@pytest.mark.heavy
def test_the_closed_loop_controller_runs_a_trial_and_writes_its_row(short_run):
    """``--controller closed``: the scenario's online walker with qpgait.control's stabilizer and
    step adjustment walks the run's steps in MuJoCo under the trial's plant hooks."""
    from qpgait.robustness.trials import CONTROLLERS, Trial
    from qpgait.robustness.worker import SCENARIO_FILE, run_trial, task_for

    assert CONTROLLERS["closed"].needs_scenario and not CONTROLLERS["open_loop"].needs_scenario
    task = task_for(short_run, "closed", 5e-4)
    assert SCENARIO_FILE in task.files  # shipped: a worker needs no shared disk
    assert task.fingerprint != task_for(short_run, "open_loop", 5e-4).fingerprint
    nominal = run_trial(task, Trial("nominal", 0, "nominal", "nominal", Perturbation()))
    assert nominal["status"] == "ok", nominal.get("error")
    assert nominal["controller"] == "closed" and nominal["upright"] is True
    assert nominal["simulated_s"] > 3.0 and 0.8 < nominal["distance_ratio"] < 1.2
    # a push ends the trial 0.2 s after it (the plant's stop hook in the online loop)
    push = Perturbation(push_impulse=0.5, push_time=1.7, push_duration=0.1, stop_after=0.2)
    row = run_trial(task, Trial("push-d0-p0-0", 1, "push", "push", push, (0, 0), 0.1, 0.25))
    assert row["status"] == "ok", row.get("error")
    assert row["simulated_s"] == pytest.approx(0.5 + 2.0, abs=0.05)  # settle 0.5 s + the walk to 2.0 s
