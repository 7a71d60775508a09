"""Output safety against a hostile user or a failing disk, for every writer (run, stream, simulate,
sweep, robot init, view): no write outside the output directory through a planted link or a name,
a previous good result never damaged (a result set replaces the previous one as a whole or not at
all), inputs that are outputs refused, a full disk one line and exit 2 with nothing half-written.

The full disk is faked: ``open`` of a file below the test's directory for writing returns a file
whose ``write`` fails with ENOSPC (after ``allow`` such files were opened normally).
"""

from __future__ import annotations

import builtins
import errno
import io
import json
import os
import shutil
from pathlib import Path

import pytest

import qpgait.scenario.cli as run_cli
from qpgait.cli import main
from qpgait.outdir import LOCK_NAME, OutputDir

ROOT = Path(__file__).resolve().parents[1]
PAPER24 = ROOT / "scenarios" / "paper24.yaml"
PAPER24_URDF = str(ROOT / "qpgait" / "robot" / "data" / "paper24.urdf")
QUICK = ("--quiet", "--no-figures", "--max-steps", "1")
COMMANDS = "events:\n  - {t: 0.0, start: true, vx: -0.05}\n  - {t: 0.6, stop: true}\n"


# ----------------------------------------------------------------------------- helpers
def _error_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert "Traceback" not in err[0]
    return err[0]


def _snapshot(d: Path) -> dict[str, bytes]:
    """Every file below ``d`` (links as their target text), by relative path."""
    out = {}
    for p in sorted(d.rglob("*")):
        rel = str(p.relative_to(d))
        if p.is_symlink():
            out[rel] = b"-> " + os.readlink(p).encode()
        elif p.is_file():
            out[rel] = p.read_bytes()
    return out


def _hidden(d: Path) -> list[str]:
    """qpgait's leftovers: temporary files, staging directories, locks (hidden names)."""
    return sorted(p.name for p in d.iterdir() if p.name.startswith("."))


@pytest.fixture
def no_work(monkeypatch):
    """Fail the test if a run gets as far as planning."""

    def fail(*args, **kwargs):
        raise AssertionError("planning started before the output directory was checked")

    monkeypatch.setattr(run_cli, "prepare_run", fail)


class _FullFile:
    """A file whose writes fail as on a full disk."""

    def __init__(self, fh):
        self._fh = fh

    def write(self, data):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    def writelines(self, lines):
        self.write("")

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._fh.close()

    def __getattr__(self, name):
        return getattr(self._fh, name)


@pytest.fixture
def full_disk(monkeypatch):
    """``full_disk(root, allow=0)``: from now on the files opened for writing below ``root`` fail
    their writes with ENOSPC, after ``allow`` of them were opened normally."""
    real = io.open

    def install(root: Path, allow: int = 0):
        root = os.path.realpath(root)
        left = [allow]

        def fake(file, mode="r", *args, **kwargs):
            fh = real(file, mode, *args, **kwargs)
            if isinstance(file, int):
                try:
                    name = os.readlink(f"/proc/self/fd/{file}")
                except OSError:
                    name = ""
            else:
                name = os.path.realpath(os.fspath(file))
            writing = any(c in mode for c in "wax+")
            if writing and name.startswith(root + os.sep):
                if left[0] > 0:
                    left[0] -= 1
                    return fh
                return _FullFile(fh)
            return fh

        monkeypatch.setattr(builtins, "open", fake)
        monkeypatch.setattr(io, "open", fake)

    return install


@pytest.fixture(scope="module")
def good_run(tmp_path_factory) -> Path:
    """A complete 1-step paper24 run (no figures), copied by the tests that rewrite it."""
    out = tmp_path_factory.mktemp("good") / "run"
    assert main(["run", str(PAPER24), "--out", str(out), *QUICK]) == 0
    return out


def _copy_run(good: Path, where: Path) -> Path:
    shutil.copytree(good, where)
    return where


# ============================================================================= writes outside
def test_a_lock_file_linked_outside_is_never_written_through(tmp_path, capsys, no_work):
    outside = tmp_path / "precious.txt"
    outside.write_text("keep me\n")
    out = tmp_path / "D"
    out.mkdir()
    (out / LOCK_NAME).symlink_to(outside)
    assert main(["run", str(PAPER24), "--out", str(out), *QUICK]) == 2
    line = _error_line(capsys)
    assert LOCK_NAME in line and "symbolic link" in line
    assert outside.read_text() == "keep me\n"
    assert (out / LOCK_NAME).is_symlink()


@pytest.mark.parametrize("kind", ["directory", "fifo"])
def test_a_lock_that_is_not_a_file_is_refused(tmp_path, capsys, no_work, kind):
    out = tmp_path / "D"
    out.mkdir()
    if kind == "directory":
        (out / LOCK_NAME).mkdir()
    else:
        os.mkfifo(out / LOCK_NAME)
    assert main(["run", str(PAPER24), "--out", str(out), *QUICK]) == 2
    line = _error_line(capsys)
    assert LOCK_NAME in line and "not a regular file" in line


def test_robot_init_never_writes_through_a_planted_temporary_name(tmp_path, capsys):
    outside = tmp_path / "precious.txt"
    outside.write_text("keep me\n")
    d = tmp_path / "D"
    d.mkdir()
    spec = d / "spec.yaml"
    spec.write_text("old\n")
    (d / ".spec.yaml.tmp").symlink_to(outside)
    assert main(["robot", "init", PAPER24_URDF, "--out", str(spec), "--force"]) in (0, 1)
    assert outside.read_text() == "keep me\n"
    assert spec.read_text().startswith("#") and "urdf:" in spec.read_text()
    assert sorted(p.name for p in d.iterdir()) == [".spec.yaml.tmp", "spec.yaml"]


def test_robot_init_name_cannot_leave_the_folder(tmp_path, capsys, monkeypatch):
    here = tmp_path / "a" / "b" / "c"
    here.mkdir(parents=True)
    monkeypatch.chdir(here)
    assert main(["robot", "init", PAPER24_URDF, "--name", "../../../escape"]) in (0, 1)
    assert not list(tmp_path.glob("*.yaml")) and not list((tmp_path / "a").glob("*.yaml"))
    written = list(here.iterdir())
    assert [p.name for p in written] == ["escape.yaml"], written


def test_robot_init_refuses_to_overwrite_its_urdf(tmp_path, capsys):
    urdf = tmp_path / "r.urdf"
    shutil.copy(PAPER24_URDF, urdf)
    before = urdf.read_bytes()
    assert main(["robot", "init", str(urdf), "--out", str(urdf), "--force"]) == 2
    assert "URDF" in _error_line(capsys)
    assert urdf.read_bytes() == before


# ============================================================================= data loss
def test_run_into_a_folder_that_is_not_a_run_is_refused(tmp_path, capsys, no_work):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "plan.json").write_text('{"my": "plan"}')
    (mine / "summary.json").write_text('{"my": "summary"}')
    link = tmp_path / "LINK"
    link.symlink_to(mine)
    before = _snapshot(mine)
    assert main(["run", str(PAPER24), "--out", str(link), *QUICK]) == 2
    line = _error_line(capsys)
    assert str(link) in line and "not a qpgait output" in line
    assert _snapshot(mine) == before


def test_an_input_that_is_an_output_of_run_is_refused(tmp_path, capsys, good_run, no_work):
    out = _copy_run(good_run, tmp_path / "D")
    (out / "plan.json").write_text(PAPER24.read_text())  # a scenario, named like the run's plan
    before = _snapshot(out)
    assert main(["run", str(out / "plan.json"), "--out", str(out), *QUICK]) == 2
    line = _error_line(capsys)
    assert "plan.json" in line and "replaces" in line
    assert _snapshot(out) == before


def test_a_rerun_into_a_run_whose_file_is_a_folder_changes_nothing(tmp_path, capsys, good_run, no_work):
    out = _copy_run(good_run, tmp_path / "D")
    (out / "joints.csv").unlink()
    (out / "joints.csv").mkdir()
    before = _snapshot(out)
    assert main(["run", str(PAPER24), "--out", str(out), *QUICK]) == 2
    line = _error_line(capsys)
    assert "joints.csv" in line and "directory" in line
    assert _snapshot(out) == before


def test_a_run_replaces_the_previous_as_a_whole_or_not_at_all(tmp_path, capsys, good_run, full_disk):
    out = _copy_run(good_run, tmp_path / "D")
    before = _snapshot(out)
    full_disk(out, allow=2)  # two files written, then the disk is full
    assert main(["run", str(PAPER24), "--out", str(out), *QUICK]) == 2
    line = _error_line(capsys)
    assert "No space left on device" in line and "previous results" in line
    assert _snapshot(out) == before and _hidden(out) == []


def test_stream_interrupted_over_a_good_stream(tmp_path, capsys, monkeypatch):
    import qpgait.online.commands as commands

    cmds = tmp_path / "c.yaml"
    cmds.write_text(COMMANDS)
    out = tmp_path / "D"
    assert main(["stream", str(PAPER24), "--commands", str(cmds), "--out", str(out)]) == 0
    assert (out / "stream.png").is_file()
    good = _snapshot(out)
    real = commands.play

    def interrupted_at(n):
        def play(walker, script, *, on_tick=None, **kw):
            count = [0]

            def tick(o):
                if count[0] == n:
                    raise KeyboardInterrupt
                count[0] += 1
                on_tick(o)

            return real(walker, script, on_tick=tick, **kw)

        return play

    # at the first tick: nothing computed, the previous stream stays as it was
    monkeypatch.setattr(commands, "play", interrupted_at(0))
    assert main(["stream", str(PAPER24), "--commands", str(cmds), "--out", str(out)]) == 130
    assert _snapshot(out) == good and _hidden(out) == []
    # later: the ticks made replace the previous stream as a whole set, marked stopped
    monkeypatch.setattr(commands, "play", interrupted_at(40))
    assert main(["stream", str(PAPER24), "--commands", str(cmds), "--out", str(out)]) == 130
    lat = json.loads((out / "latency.json").read_text())
    assert lat["stopped"] == "interrupted" and lat["ticks"] == 40
    assert len((out / "stream.csv").read_text().splitlines()) == 41
    assert not (out / "stream.png").exists(), "the previous stream's figure beside the new stream"
    assert _hidden(out) == []


def test_stream_interrupted_while_drawing_writes_its_data(tmp_path, capsys, monkeypatch):
    import qpgait.online.cli as stream_cli

    cmds = tmp_path / "c.yaml"
    cmds.write_text(COMMANDS)
    out = tmp_path / "D"

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(stream_cli, "stream_figure", interrupted)
    assert main(["stream", str(PAPER24), "--commands", str(cmds), "--out", str(out)]) == 130
    lat = json.loads((out / "latency.json").read_text())
    assert lat["stopped"] is None and lat["figure"] == "not drawn (interrupted)"
    assert len((out / "stream.csv").read_text().splitlines()) == lat["ticks"] + 1 == lat["tick"]["count"] + 1
    assert sorted(p.name for p in out.iterdir()) == ["latency.json", "stream.csv"]


def test_an_input_that_is_an_output_of_stream_is_refused(tmp_path, capsys):
    cmds = tmp_path / "c.yaml"
    cmds.write_text(COMMANDS)
    out = tmp_path / "D"
    assert main(["stream", str(PAPER24), "--commands", str(cmds), "--out", str(out), "--no-figures"]) == 0
    (out / "stream.csv").write_text("t,vx,event\n0.0,-0.05,start\n0.6,,stop\n")  # a command file now
    before = _snapshot(out)
    capsys.readouterr()
    assert main(["stream", str(PAPER24), "--commands", str(out / "stream.csv"), "--out", str(out)]) == 2
    line = _error_line(capsys)
    assert "--commands" in line and "stream.csv" in line
    assert _snapshot(out) == before


def test_stream_on_a_full_disk(tmp_path, capsys, full_disk):
    cmds = tmp_path / "c.yaml"
    cmds.write_text(COMMANDS)
    out = tmp_path / "D"
    assert main(["stream", str(PAPER24), "--commands", str(cmds), "--out", str(out), "--no-figures"]) == 0
    before = _snapshot(out)
    capsys.readouterr()
    full_disk(out, allow=1)
    assert main(["stream", str(PAPER24), "--commands", str(cmds), "--out", str(out)]) == 2
    assert "No space left on device" in _error_line(capsys)
    assert _snapshot(out) == before and _hidden(out) == []


# ============================================================================= robot init, view
def test_robot_init_on_a_full_disk(tmp_path, capsys, full_disk):
    spec = tmp_path / "D" / "spec.yaml"
    spec.parent.mkdir()
    spec.write_text("previous\n")
    full_disk(spec.parent)
    assert main(["robot", "init", PAPER24_URDF, "--out", str(spec), "--force"]) == 2
    line = _error_line(capsys)
    assert str(spec) in line and "No space left on device" in line
    assert spec.read_text() == "previous\n"
    assert sorted(p.name for p in spec.parent.iterdir()) == ["spec.yaml"]


def test_view_on_a_full_disk(tmp_path, capsys, good_run, full_disk):
    pytest.importorskip("meshcat", reason="the viewer needs meshcat (pip install 'qpgait[view]')")
    out = _copy_run(good_run, tmp_path / "D")
    (out / "walk.html").write_text("<html>previous</html>")
    before = _snapshot(out)
    full_disk(out)
    assert main(["view", str(out)]) == 2
    assert "No space left on device" in _error_line(capsys)
    assert _snapshot(out) == before and _hidden(out) == []


# ============================================================================= simulate
@pytest.fixture
def standing(tmp_path) -> Path:
    pytest.importorskip("mujoco", reason="the replay needs mujoco")
    from tests.test_sim import standing_run

    return standing_run(tmp_path / "stand", "paper24", duration=0.5)


SIM_ARGS = ("--settle", "0.1", "--hold", "0.1")


def test_simulate_replaces_its_files_as_a_whole(standing, capsys):
    assert main(["simulate", str(standing), *SIM_ARGS]) == 0
    assert (standing / "sim.png").is_file()
    assert main(["simulate", str(standing), *SIM_ARGS, "--no-figures"]) == 0
    assert (standing / "sim.json").is_file() and (standing / "sim.csv").is_file()
    assert not (standing / "sim.png").exists(), "the previous replay's figure beside the new replay"
    assert _hidden(standing) == []


def test_simulate_on_a_full_disk(standing, capsys, full_disk):
    assert main(["simulate", str(standing), *SIM_ARGS, "--no-figures"]) == 0
    before = _snapshot(standing)
    capsys.readouterr()
    full_disk(standing, allow=1)  # sim.json written, then the disk is full: no lone sim.json
    assert main(["simulate", str(standing), *SIM_ARGS]) == 2
    assert "No space left on device" in _error_line(capsys)
    assert _snapshot(standing) == before and _hidden(standing) == []


def test_simulate_into_a_foreign_folder_is_refused(standing, tmp_path, capsys):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "sim.json").write_text('{"mine": true}')
    assert main(["simulate", str(standing), *SIM_ARGS, "--out", str(mine)]) == 2
    assert "not a qpgait output" in _error_line(capsys)
    assert (mine / "sim.json").read_text() == '{"mine": true}'


# ============================================================================= sweep
def _sweep_file(tmp_path: Path) -> Path:
    pytest.importorskip("pyarrow", reason="the sweep needs pyarrow")
    import yaml

    doc = {
        "name": "safety",
        "scenario": str(PAPER24),
        "max_steps": 1,
        "axes": {"gait.lift": [0.02]},
        "metrics": ["ok", "speed_m_s"],
        "objective": {"maximize": "speed_m_s"},
        "constraints": {"ok": True},
    }
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def good_sweep(tmp_path_factory) -> tuple[Path, Path]:
    """A complete 1-point sequential sweep with its report (best.yaml, report.md)."""
    base = tmp_path_factory.mktemp("sweep")
    sweep = _sweep_file(base)
    out = base / "out"
    assert main(["sweep", str(sweep), "--out", str(out), "--sequential", "--quiet", "--no-figures"]) == 0
    assert (out / "best.yaml").is_file() and (out / "report.md").is_file()
    return sweep, out


@pytest.fixture
def no_points(monkeypatch):
    import qpgait.sweep.runner as runner

    def fail(*args, **kwargs):
        raise AssertionError("a point ran before the output directory was checked")

    monkeypatch.setattr(runner, "run_point", fail)


def test_resume_never_cuts_a_journal_linked_outside(tmp_path, capsys, good_sweep, no_points):
    sweep, good = good_sweep
    out = _copy_run(good, tmp_path / "D")
    outside = tmp_path / "precious.csv"
    outside.write_text("mine,yours\n1,2\nno newline at the end")
    (out / "results.csv").unlink()
    (out / "results.csv").symlink_to(outside)
    assert main(["sweep", str(sweep), "--out", str(out), "--resume", "--sequential", "--quiet"]) == 2
    assert outside.read_text() == "mine,yours\n1,2\nno newline at the end"
    line = _error_line(capsys)
    assert "results.csv" in line and "symbolic link" in line


@pytest.mark.parametrize("name", ["results.csv", "results.parquet"])
def test_a_results_file_that_is_a_folder_is_refused_before_any_point(tmp_path, capsys, good_sweep, no_points,
                                                                      name):
    sweep, good = good_sweep
    out = _copy_run(good, tmp_path / "D")
    (out / name).unlink()
    (out / name).mkdir()
    before = _snapshot(out)
    assert main(["sweep", str(sweep), "--out", str(out), "--overwrite", "--sequential", "--quiet"]) == 2
    line = _error_line(capsys)
    assert name in line and "directory" in line
    assert _snapshot(out) == before


def test_an_interrupted_overwrite_leaves_no_old_report(tmp_path, capsys, good_sweep, monkeypatch):
    import qpgait.sweep.runner as runner

    sweep, good = good_sweep
    out = _copy_run(good, tmp_path / "D")

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(runner, "run_point", interrupted)
    assert main(["sweep", str(sweep), "--out", str(out), "--overwrite", "--sequential", "--quiet"]) == 130
    assert not (out / "best.yaml").exists() and not (out / "report.md").exists()
    assert (out / "results.csv").read_text().count("\n") == 1  # the new table: its header, no row


def test_sweep_on_a_full_disk(tmp_path, capsys, good_sweep, full_disk):
    sweep, _ = good_sweep
    out = tmp_path / "D"
    full_disk(tmp_path)
    assert main(["sweep", str(sweep), "--out", str(out), "--sequential", "--quiet"]) == 2
    assert "No space left on device" in _error_line(capsys)
    assert not out.exists() or _hidden(out) == []


def test_sweep_report_on_a_full_disk_keeps_the_previous_report(tmp_path, capsys, good_sweep, full_disk):
    sweep, good = good_sweep
    out = _copy_run(good, tmp_path / "D")
    before = _snapshot(out)
    full_disk(out, allow=1)
    assert main(["sweep", str(sweep), "--out", str(out), "--report-only", "--no-figures"]) == 2
    assert "No space left on device" in _error_line(capsys)
    after = _snapshot(out)
    for name in ("report.md", "best.yaml", "pareto.csv"):
        assert after[name] == before[name]
    assert _hidden(out) == []


# ============================================================================= the library
def test_result_set_swaps_as_a_whole(tmp_path):
    from qpgait.outdir import ResultSet

    d = tmp_path / "d"
    d.mkdir()
    (d / "a.txt").write_text("old a")
    (d / "b.txt").write_text("old b")
    (d / "other.txt").write_text("not ours")
    with pytest.raises(RuntimeError), ResultSet(d, ["a.txt", "b.txt"]) as rs:
        (rs.work / "a.txt").write_text("new a")
        raise RuntimeError("stopped half-way")
    assert {p.name: p.read_text() for p in d.iterdir()} == {"a.txt": "old a", "b.txt": "old b",
                                                           "other.txt": "not ours"}
    with ResultSet(d, ["a.txt", "b.txt"]) as rs:
        (rs.work / "a.txt").write_text("new a")
    # b.txt belonged to the previous set and is not in the new one: gone, never mixed in
    assert {p.name: p.read_text() for p in d.iterdir()} == {"a.txt": "new a", "other.txt": "not ours"}


def test_output_dir_checks_inputs_and_foreign_directories(tmp_path):
    from qpgait.errors import InputError

    d = tmp_path / "d"
    d.mkdir()
    (d / "x.json").write_text('{"versions": {"qpgait": "0"}}')
    (d / "in.yaml").write_text("a: 1")
    with pytest.raises(InputError, match="in.yaml"):
        OutputDir(d, replaces=["in.yaml"], inputs={"SCENARIO": d / "in.yaml"})
    OutputDir(d, replaces=["out.yaml"], inputs={"SCENARIO": d / "in.yaml"})  # not replaced: fine
    (d / "x.json").write_text('{"mine": 1}')
    with pytest.raises(InputError, match="not a qpgait output"):
        OutputDir(d)
