"""``qpgait sweep`` on Ray: a 12-point sweep on a local 2-CPU Ray with a worker killed mid-sweep, a
driver interrupted by SIGINT and resumed without recomputing its finished points, timeouts, the
best point's YAML run by ``qpgait run``, the worker cache, the point expansion, and bad sweep files
(exit 2, one line).

Needs the ``sweep`` extra (Ray, pyarrow): without it the Ray tests are skipped, saying so. Each
point is a 2-step paper24 walk (``max_steps: 2``, at most 2 second-stage passes), 0.5-1 s.
"""

from __future__ import annotations

import csv
import json
import logging
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from qpgait.cli import main
from qpgait.errors import InputError
from qpgait.sweep import expand_points, load_sweep, parse_sweep, run_sweep, write_report
from qpgait.sweep.schema import AxisSpec
from qpgait.sweep.worker import PointTask, WorkerCache, run_point

ROOT = Path(__file__).resolve().parent.parent
PAPER24 = ROOT / "scenarios" / "paper24.yaml"
SWEEP_MISSING = "needs the sweep extra: pip install -e '.[sweep]' (ray, pyarrow)"


def _have(module: str) -> bool:
    try:
        __import__(module)
    except ImportError:
        return False
    return True


needs_ray = pytest.mark.skipif(not (_have("ray") and _have("pyarrow")), reason=SWEEP_MISSING)
heavy = pytest.mark.heavy  # a local Ray: skipped unless QPGAIT_FULL=1 (.ci/run)
needs_pyarrow = pytest.mark.skipif(not _have("pyarrow"), reason=SWEEP_MISSING)


def sweep_doc(**extra) -> dict:
    """12 points: 3 step lengths x 2 lifts x 2 second-stage pass counts, 2-step paper24 walks."""
    doc = {
        "name": "t12",
        "scenario": str(PAPER24),
        "max_steps": 2,
        "axes": {
            "gait.step_length": [-0.03, -0.05, -0.07],
            "gait.lift": [0.015, 0.025],
            "balance.passes": [1, 2],
        },
        "metrics": [
            "ok",
            "failed_knots",
            "iterations_per_moving_knot",
            "zmp_margin_single_support_min_m",
            "speed_m_s",
        ],
        "objective": {"maximize": "speed_m_s"},
        "constraints": {"ok": True, "zmp_margin_single_support_min_m": {"min": 0.025}},
        "timeout_s": 120,
    }
    doc.update(extra)
    return doc


def write_sweep(path: Path, **extra) -> Path:
    path.write_text(yaml.safe_dump(sweep_doc(**extra), sort_keys=False))
    return path


def read_csv(path: Path) -> list[dict]:
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


# ------------------------------------------------------------------------------ a local Ray
@pytest.fixture(scope="module")
def ray_cluster():
    """A local Ray with 2 CPUs in this process (shared by the tests; subprocesses join it by address)."""
    if not (_have("ray") and _have("pyarrow")):
        pytest.skip(SWEEP_MISSING)
    import ray

    saved = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    ray.init(
        address="local", num_cpus=2, include_dashboard=False, logging_level=logging.ERROR, log_to_driver=False
    )
    for s, h in saved.items():
        signal.signal(s, h)
    try:
        yield ray.get_runtime_context().gcs_address
    finally:
        ray.shutdown()


def _descends_from_us(pid: int) -> bool:
    """Whether process ``pid`` is a descendant of this test process (a worker of our Ray)."""
    me = os.getpid()
    for _ in range(6):
        try:
            stat = Path(f"/proc/{pid}/stat").read_text()
        except OSError:
            return False
        pid = int(stat.rsplit(")", 1)[1].split()[1])
        if pid == me:
            return True
        if pid <= 1:
            return False
    return False


def busy_workers() -> list[int]:
    """Pids of our Ray's worker processes running a point right now (``ray::run_point``)."""
    out = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            cmd = (entry / "cmdline").read_bytes()
        except OSError:
            continue
        if cmd.startswith(b"ray::run_point") and _descends_from_us(int(entry.name)):
            out.append(int(entry.name))
    return out


@pytest.fixture(scope="module")
def swept(ray_cluster, tmp_path_factory):
    """The 12-point sweep on the local Ray; once the first point is in, a busy worker is killed."""
    tmp = tmp_path_factory.mktemp("sweep12")
    spec = load_sweep(write_sweep(tmp / "t12.yaml"))
    killed: list[int] = []
    seen: list = []

    def progress(p) -> None:
        seen.append(p)
        if p.row is not None and not killed:
            deadline = time.monotonic() + 5.0
            while not killed and time.monotonic() < deadline:
                pids = busy_workers()
                if pids:
                    os.kill(pids[0], signal.SIGKILL)
                    killed.append(pids[0])
                else:
                    time.sleep(0.01)

    t0 = time.monotonic()
    outcome = run_sweep(spec, tmp / "out", progress=progress)
    wall = time.monotonic() - t0
    report = write_report(spec, outcome.rows, outcome.out_dir)
    return {
        "spec": spec,
        "outcome": outcome,
        "report": report,
        "killed": killed,
        "seen": seen,
        "tmp": tmp,
        "wall": wall,
    }


@heavy
@needs_ray
def test_twelve_points_on_two_cpus_with_a_worker_killed(swept):
    spec, outcome = swept["spec"], swept["outcome"]
    assert swept["killed"], "no busy worker found to kill"
    rows = outcome.rows
    assert [r["index"] for r in rows] == list(range(12))
    assert {r["point_id"] for r in rows} == {p.point_id for p in spec.points}
    # the killed worker's point was retried by Ray (ok) or recorded (worker_died); never lost
    assert {r["status"] for r in rows} <= {"ok", "worker_died"}, [(r["status"], r["error"]) for r in rows]
    assert sum(r["status"] == "ok" for r in rows) >= 11
    ok = [r for r in rows if r["status"] == "ok"]
    # every metric measured, typed (their values are the gait's business: tests/test_balance.py)
    assert all(isinstance(r["ok"], bool) and isinstance(r["failed_knots"], int) for r in ok)
    assert all(isinstance(r["zmp_margin_single_support_min_m"], float) for r in ok)
    assert all(r["speed_m_s"] == pytest.approx(-r["gait.step_length"] / 0.54) for r in ok)
    assert any(r["feasible"] for r in rows)
    # the killed process did not finish the point it was running: another worker did
    assert len({r["worker"] for r in rows}) >= 2
    # progress: done/total after every point, an ETA once a point is in
    seen = swept["seen"]
    assert seen[0].row is None and seen[-1].done == seen[-1].total == 12
    assert all(p.eta_s is not None for p in seen[1:])
    assert outcome.mode == "ray" and outcome.slots == 2
    # every worker process loaded the robot once and reused it for its other points
    cache = outcome.cache
    assert cache["misses"]["robot"] == cache["workers"] >= 2
    assert cache["hits"]["robot"] + cache["misses"]["robot"] == sum(r["status"] == "ok" for r in rows)
    assert cache["hits"]["robot"] >= 12 - 2 * cache["workers"]


@heavy
@needs_ray
def test_table_csv_and_parquet(swept):
    import pyarrow.parquet as pq

    out = swept["outcome"].out_dir
    csv_rows = read_csv(out / "results.csv")
    assert len(csv_rows) == 12
    table = pq.read_table(out / "results.parquet")
    assert table.num_rows == 12
    assert str(table.schema.field("gait.step_length").type) == "double"
    assert str(table.schema.field("balance.passes").type) == "int64"
    assert str(table.schema.field("ok").type) == "bool"
    assert str(table.schema.field("failed_knots").type) == "int64"
    assert sorted(table.column("index").to_pylist()) == list(range(12))
    doc = json.loads((out / "sweep.json").read_text())
    assert doc["status"] == "complete" and doc["rows"] == 12 and doc["points"] == 12
    assert doc["sessions"][-1]["points_run"] == 12 and doc["sessions"][-1]["points_per_s"] > 0


@heavy
@needs_ray
def test_report_pareto_and_best(swept):
    spec, out, report = swept["spec"], swept["outcome"].out_dir, swept["report"]
    for name in ("report.md", "heatmaps.png", "parallel.png", "pareto.png", "pareto.csv", "best.yaml"):
        assert (out / name).is_file(), name
    best = report["best"]
    feasible = [r for r in swept["outcome"].rows if r["feasible"]]
    assert best is not None and best["feasible"]
    assert best["speed_m_s"] == max(r["speed_m_s"] for r in feasible)
    front = report["front"]
    assert best["point_id"] in {r["point_id"] for r in front}
    for r in front:  # nobody dominates a front point
        assert not any(
            o["speed_m_s"] >= r["speed_m_s"]
            and o["zmp_margin_single_support_min_m"] >= r["zmp_margin_single_support_min_m"]
            and (o["speed_m_s"], o["zmp_margin_single_support_min_m"])
            != (r["speed_m_s"], r["zmp_margin_single_support_min_m"])
            for o in feasible
        )
    text = (out / "report.md").read_text()
    assert f"Point {best['index']}" in text and "Pareto front" in text
    assert spec.name in text


@heavy
@needs_ray
def test_best_point_yaml_runs_with_qpgait_run(swept, tmp_path, capsys):
    out, best = swept["outcome"].out_dir, swept["report"]["best"]
    doc = yaml.safe_load((out / "best.yaml").read_text())
    assert doc["gait"]["steps"] == 2 and doc["gait"]["step_length"] == best["gait.step_length"]
    run_dir = tmp_path / "best_run"
    status = main(["run", str(out / "best.yaml"), "--out", str(run_dir), "--no-figures", "--quiet"])
    assert status == 0, capsys.readouterr()
    summary = json.loads((run_dir / "summary.json").read_text())
    # the same point: the same walk and balance as in the sweep
    assert summary["failed_knots"] == []
    assert summary["zmp_margin_single_support_min_m"] == pytest.approx(
        best["zmp_margin_single_support_min_m"], abs=1e-9
    )
    assert summary["iterations_per_moving_knot"] == pytest.approx(best["iterations_per_moving_knot"])


@heavy
@needs_ray
def test_report_only_and_a_directory_holding_results(swept, capsys):
    """--report-only rewrites the report from the table; without --resume or --overwrite a
    directory holding a sweep's results is refused (exit 2, one line), nothing changed."""
    tmp, out = swept["tmp"], swept["outcome"].out_dir
    before = (out / "results.csv").read_bytes()
    (out / "best.yaml").unlink()
    assert main(["sweep", str(tmp / "t12.yaml"), "--out", str(out), "--report-only"]) == 0
    assert (out / "best.yaml").is_file()
    capsys.readouterr()
    assert main(["sweep", str(tmp / "t12.yaml"), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--resume" in err[0] and "--overwrite" in err[0], err
    assert (out / "results.csv").read_bytes() == before


@heavy
@needs_ray
def test_driver_interrupted_then_resumed(ray_cluster, tmp_path):
    """SIGINT to a real driver process: exit 130, one line, the finished rows kept; --resume runs
    only the other points."""
    sweep = write_sweep(tmp_path / "t12.yaml")
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    cmd = [
        sys.executable,
        "-m",
        "qpgait.cli",
        "sweep",
        str(sweep),
        "--out",
        str(out),
        "--address",
        ray_cluster,
    ]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=tmp_path
    )
    try:
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline and proc.poll() is None:
            if (out / "results.csv").exists() and len(read_csv(out / "results.csv")) >= 3:
                break
            time.sleep(0.05)
        assert proc.poll() is None, proc.communicate()
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr
    ours = [line for line in stderr.splitlines() if line.startswith("qpgait:")]
    assert len(ours) == 1 and "interrupted (SIGINT)" in ours[0] and "--resume" in ours[0], stderr
    first = (out / "results.csv").read_text().splitlines()
    done = read_csv(out / "results.csv")
    assert 3 <= len(done) < 12
    doc = json.loads((out / "sweep.json").read_text())
    assert doc["status"] == "interrupted"

    status = main(["sweep", str(sweep), "--out", str(out), "--resume", "--quiet"])
    assert status == 0
    lines = (out / "results.csv").read_text().splitlines()
    assert lines[: len(first)] == first  # the finished rows untouched ...
    rows = read_csv(out / "results.csv")
    assert len(rows) == 12  # ... and only the other points run
    assert len({r["point_id"] for r in rows}) == 12
    doc = json.loads((out / "sweep.json").read_text())
    assert doc["status"] == "complete"
    assert [s["points_run"] for s in doc["sessions"]] == [len(done), 12 - len(done)]
    assert (out / "best.yaml").is_file()


@heavy
@needs_ray
def test_a_point_over_its_timeout_is_a_row(ray_cluster, tmp_path):
    """60-step walks (several seconds each) with a 1 s timeout: stopped (their worker ended), recorded."""
    sweep = write_sweep(
        tmp_path / "slow.yaml", name="slow", max_steps=None, timeout_s=1, axes={"gait.steps": [60, 61]}
    )
    spec = load_sweep(sweep)
    outcome = run_sweep(spec, tmp_path / "out")
    assert [r["status"] for r in outcome.rows] == ["timeout", "timeout"]
    assert all("after 1 s" in r["error"] and r["feasible"] is False for r in outcome.rows)


# ------------------------------------------------------------------------------ without Ray
def test_worker_cache_gives_the_same_figures(tmp_path):
    """A point run on cached robot and preview controller (after another point) = run fresh."""
    from qpgait import sweep

    spec = parse_sweep(
        sweep_doc(max_steps=1, axes={"gait.lift": [0.015, 0.025]}), "t.yaml", tmp_path / "t.yaml"
    )
    task = PointTask(
        base_doc=spec.base_doc,
        base_path=str(spec.base_path),
        source="t.yaml",
        name="t",
        max_steps=1,
        simulate=False,
        metrics=("ok", "iterations_total", "zmp_error_max_m", "zmp_margin_min_m", "torque_limit_ratio_max"),
    )
    a, b = spec.points
    sweep.worker.cache = fresh = WorkerCache()
    try:
        fresh_b = run_point(task, b.index, b.point_id, b.params)
        fresh.clear()
        run_point(task, a.index, a.point_id, a.params)
        cached_b = run_point(task, b.index, b.point_id, b.params)
        assert fresh.hits["robot"] == 1 and fresh.hits["preview"] >= 1 and fresh.misses["robot"] == 1
    finally:
        sweep.worker.cache = WorkerCache()
    for name in task.metrics:
        assert cached_b[name] == fresh_b[name], name
    import qpgait.scenario.build as build

    assert build.load_robot.__module__ == "qpgait.robot.model"  # restored after each point


@needs_pyarrow
def test_sequential_mode(tmp_path):
    spec = parse_sweep(
        sweep_doc(max_steps=1, axes={"gait.lift": [0.015, 0.02, 0.025]}), "t.yaml", tmp_path / "t.yaml"
    )
    outcome = run_sweep(spec, tmp_path / "out", sequential=True)
    assert [r["status"] for r in outcome.rows] == ["ok"] * 3
    assert outcome.cache["hits"]["robot"] >= 2  # one robot load for the three points
    assert outcome.mode == "sequential"


def test_point_expansion():
    axes = {
        "a": AxisSpec(values=[1, 2]),
        "b": AxisSpec(range=(0.1, 0.3, 0.1)),
        "c": AxisSpec(uniform=(0.0, 1.0)),
        "d": AxisSpec(integers=(3, 7)),
    }
    pts = expand_points(axes, samples=10, sampling="lhs", seed=4)
    assert len(pts) == 2 * 3 * 10
    assert [p.params["b"] for p in pts[:30:10]] == [0.1, 0.2, 0.3]  # no 0.30000000000000004
    assert pts == expand_points(axes, samples=10, sampling="lhs", seed=4)  # reproducible
    assert pts != expand_points(axes, samples=10, sampling="lhs", seed=5)
    c = np.array([p.params["c"] for p in pts[:10]])
    assert sorted(np.floor(c * 10).astype(int)) == list(range(10))  # one draw per stratum
    assert {p.params["d"] for p in pts} <= set(range(3, 8))
    assert len({p.point_id for p in pts}) == len(pts)
    assert AxisSpec(linspace=(0.0, 1.0, 5)).kind == "linspace"
    from qpgait.sweep.points import axis_values

    assert axis_values(AxisSpec(linspace=(0.0, 1.0, 5))) == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert axis_values(AxisSpec(range=(10, 4, -3))) == [10, 7, 4]


def test_axes_into_short_forms(tmp_path):
    """tasks: fjacobian and solver: qp are expanded so their fields can be swept."""
    spec = parse_sweep(
        sweep_doc(axes={"tasks.tasks.swing_foot.weight": [10.0, 100.0], "solver.name": ["qp", "rdls"]}),
        "t.yaml",
        tmp_path / "t.yaml",
    )
    doc = spec.point_document(spec.points[3])
    assert doc["tasks"]["tasks"]["swing_foot"]["weight"] == 100.0 and doc["tasks"]["jacobian"] == "fjacobian"
    assert doc["solver"]["name"] == "rdls"


def _without(key: str, **extra):
    def make(doc: dict) -> dict:
        doc.pop(key)
        doc.update(extra)
        return doc

    return make


BAD = [
    ("missing.yaml", None, "sweep file not found"),
    ("list.yaml", "- 1\n- 2\n", "must be a mapping"),
    ("syntax.yaml", "axes: [\n", "line"),
    ("unknown.yaml", _without("scenario", scenari="x"), "did you mean 'scenario'"),
    ("noaxes.yaml", _without("axes"), "axes"),
    ("badfield.yaml", {"axes": {"gait.lenght": [1]}}, "gait.lenght"),
    ("unswept.yaml", {"axes": {"output.dir": ["a"]}}, "not swept"),
    ("notfield.yaml", {"axes": {"giat.lift": [0.1]}}, "did you mean 'gait'"),
    ("range.yaml", {"axes": {"gait.lift": [0.02, -0.01]}}, "point 1"),
    ("step0.yaml", {"axes": {"gait.lift": {"range": [0.01, 0.02, 0]}}}, "step must not be 0"),
    ("samples.yaml", {"axes": {"gait.lift": {"uniform": [0.01, 0.02]}}}, "samples"),
    ("metric.yaml", {"metrics": ["speed"]}, "unknown metric"),
    ("simmetric.yaml", {"metrics": ["upright"]}, "simulate: true"),
    ("twice.yaml", {"axes": {"gait.lift": [0.02, 0.02]}}, "same values"),
    ("solver.yaml", {"axes": {"solver.name": ["qp", "qpp"]}}, "unknown solver"),
    ("robot.yaml", {"scenario": {"robot": "nosuchrobot"}, "axes": {"gait.lift": [0.02]}}, "unknown robot"),
    ("timeout.yaml", {"timeout_s": 0}, "timeout_s"),
    ("scenario.yaml", {"scenario": "nowhere.yaml"}, "base scenario"),
]


@pytest.mark.parametrize("name, content, needle", BAD, ids=[b[0] for b in BAD])
def test_bad_sweep_files_exit_2_with_one_line(tmp_path, capsys, name, content, needle):
    path = tmp_path / name
    if isinstance(content, str):
        path.write_text(content)
    elif content is not None:
        doc = sweep_doc()
        doc = content(doc) if callable(content) else {**doc, **content}
        path.write_text(yaml.safe_dump(doc, sort_keys=False))
    status = main(["sweep", str(path), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert status == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("qpgait: error: "), err
    assert needle in lines[0], lines[0]
    assert not (tmp_path / "out").exists()


def test_missing_ray_is_one_line(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    status = main(["sweep", str(write_sweep(tmp_path / "t.yaml")), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1 and "qpgait[sweep]" in err[0], err


def test_bad_options_are_input_errors(tmp_path, capsys):
    sweep = write_sweep(tmp_path / "t.yaml")
    for argv in (["--workers", "0"], ["--retry-failed"], ["--resume", "--overwrite"]):
        assert main(["sweep", str(sweep), *argv]) == 2
        assert len(capsys.readouterr().err.strip().splitlines()) == 1
    with pytest.raises(InputError, match="point 0"):
        parse_sweep(sweep_doc(axes={"gait.single_support": [-1.0]}), "t.yaml", tmp_path / "t.yaml")


def test_an_axis_into_the_default_stack_keeps_the_whole_stack():
    """An axis on tasks.* of a scenario without `tasks` (or with `tasks: auto`) sweeps a field of
    the stack that scenario walks with, not of an empty stack that would hold only that field."""
    from pathlib import Path

    from qpgait.sweep.points import materialize_paths

    doc = materialize_paths({"robot": "g1"}, ["tasks.tasks.com.weight"], Path("."), "s.yaml")
    assert set(doc["tasks"]["tasks"]) >= {"com", "swing_foot", "base_orientation", "left_hand"}
    assert doc["tasks"]["tasks"]["head"]["weight"] == 0.01  # humanoid: auto on the G1
    doc = materialize_paths({"robot": {"name": "paper24"}, "tasks": "auto"}, ["tasks.regularization"],
                            Path("."), "s.yaml")  # fmt: skip
    assert doc["tasks"]["tasks"]["head"]["weight"] == 1.0  # the chapter's stack on paper24


# ------------------------------------------------------------------------------ the report's figures
def _figure_rows(spec) -> list[dict]:
    """Rows like a sweep's: the fastest gait (-0.07 m, 25 mm lift) fails its knots; every walk
    takes one update per moving knot (a metric of one value)."""
    rows = []
    for p in spec.points:
        step, lift = p.params["gait.step_length"], p.params["gait.lift"]
        fails = step == -0.07 and lift == 0.025
        rows.append({
            "index": p.index, "point_id": p.point_id, "status": "ok", **p.params,
            "ok": not fails, "feasible": not fails, "failed_knots": 12 if fails else 0,
            "iterations_per_moving_knot": 1.0, "speed_m_s": -step / 0.42 + (0.05 if fails else 0.0),
            "zmp_margin_single_support_min_m": -0.01 if fails else 0.0297 + 1e-4 * p.params["balance.passes"],
        })  # fmt: skip
    return rows


def test_report_figures_show_the_best_feasible_point_and_drop_constants(tmp_path, monkeypatch):
    """heatmaps: the objective's cells are the feasible points' (an infeasible faster gait only in
    brackets, hatched), the best cell outlined, a constant metric named instead of drawn;
    parallel: a colour bar, no axis of one value; pareto: the legend below the plot, no entry for
    markers it does not draw."""
    from matplotlib.patches import Rectangle

    import qpgait.sweep.report as report

    doc = sweep_doc(pareto=["speed_m_s", "zmp_margin_single_support_min_m"])
    spec = parse_sweep(doc, "t.yaml", tmp_path / "t.yaml")
    rows = _figure_rows(spec)
    figs = {}
    monkeypatch.setattr(report, "_save", lambda fig, path: figs.setdefault(path.name, fig) and path)
    best = max((r for r in rows if r["feasible"]), key=lambda r: r["speed_m_s"])
    front = [best]
    assert report.plot_heatmaps(spec, rows, tmp_path / "heatmaps.png", best) is not None
    assert report.plot_parallel(spec, rows, best, tmp_path / "parallel.png") is not None
    assert report.plot_pareto(spec, rows, front, best, tmp_path / "pareto.png") is not None

    heat = figs["heatmaps.png"]
    panels = {ax.get_title().split(" (")[0]: ax for ax in heat.axes if ax.get_title()}
    assert "iterations_per_moving_knot" not in panels
    assert "iterations_per_moving_knot = 1" in heat._suptitle.get_text()
    speed = panels["speed_m_s"]
    texts = [t.get_text() for t in speed.texts]
    fastest_infeasible = max(r["speed_m_s"] for r in rows if not r["feasible"])
    assert f"{best['speed_m_s']:.3g}" in texts and f"({fastest_infeasible:.3g})" in texts
    assert f"{fastest_infeasible:.3g}" not in texts  # never shown as a feasible cell's value
    outlined = [p for p in speed.patches if isinstance(p, Rectangle) and p.get_lw() > 2]
    assert len(outlined) == 1 and outlined[0].get_xy() == (-0.5, -0.5)  # cell (0, 0): -0.07 m, 15 mm lift
    assert sum(isinstance(p, Rectangle) and p.get_hatch() == "//" for p in speed.patches) == 1

    par = figs["parallel.png"]
    main_ax = par.axes[0]
    labels = [t.get_text() for t in main_ax.get_xticklabels()]
    assert "iterations_per_moving_knot" not in labels and "failed_knots" in labels
    assert any(ax.get_ylabel() == "speed_m_s (feasible points)" for ax in par.axes[1:])  # the colour bar

    ax = figs["pareto.png"].axes[0]
    legend = ax.get_legend()
    entries = [t.get_text() for t in legend.get_texts()]
    assert not any(e.startswith("infeasible") for e in entries)  # every infeasible point is off the scale
    assert any(e.startswith("off the scale, at its edge (2") for e in entries)
    figs["pareto.png"].canvas.draw()
    assert legend.get_window_extent().y1 < ax.get_window_extent().y0  # below the plot, covering nothing
