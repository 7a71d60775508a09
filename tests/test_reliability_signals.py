"""SIGINT and SIGTERM sent to a real ``qpgait run`` process: exit 130 / 143, one line, no
traceback, and an output directory that is either complete or consistently marked stopped."""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.test_reliability_outputs import assert_consistent

pytestmark = pytest.mark.heavy  # signals to subprocesses: skipped unless QPGAIT_FULL=1 (.ci/run)


ROOT = Path(__file__).resolve().parents[1]
EXIT = {signal.SIGINT: 130, signal.SIGTERM: 143}
STOPPED = {signal.SIGINT: "interrupted", signal.SIGTERM: "terminated"}
#: A walk long enough (~1-2 s of IK) for signals to land in it, not only in start-up and writing.
LONG = "robot: paper24\ngait: {steps: 16, step_length: -0.05}\nsolver: qp:osqp\ntasks: conventional\n"


def _command(scenario: Path, out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "qpgait.cli", "run", str(scenario), "--out", str(out), *extra]


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    env.pop("PYTHONWARNINGS", None)
    return env


def check_outcome(sig: int, status: int, stderr: str, out: Path) -> str:
    """Exit status as documented; one ``qpgait:`` line and no traceback; a consistent directory."""
    assert "Traceback" not in stderr, stderr
    ours = [line for line in stderr.splitlines() if line.startswith("qpgait:")]
    summary_file = out / "summary.json"
    if status == 0:  # the run ended before the signal arrived
        assert assert_consistent(out)["complete"] is True
        return "finished"
    assert status == EXIT[sig], (status, stderr)
    assert len(ours) == 1, stderr
    if not summary_file.exists():  # stopped before the walk: nothing written, no directory made
        assert not out.exists() or not any(out.iterdir()), list(out.iterdir())
        assert "nothing written" in ours[0] or "before" in ours[0] or ours[0].startswith("qpgait: ")
        return "nothing"
    s = assert_consistent(out)
    assert s["stopped"] == STOPPED[sig] and s["complete"] is False and s["ok"] is False
    assert s["signal"] == signal.Signals(sig).name
    assert 0 <= s["knots_solved"] <= s["knots"]
    return "walk" if s["knots_solved"] < s["knots"] else "writing"


def _launch(tmp: Path, k: int, scenario: Path, *extra: str) -> tuple[subprocess.Popen, Path]:
    out = tmp / f"out{k}"
    proc = subprocess.Popen(_command(scenario, out, *extra), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=_env(), cwd=tmp)
    return proc, out


@pytest.fixture
def long_scenario(tmp_path) -> Path:
    path = tmp_path / "long.yaml"
    path.write_text(LONG)
    return path


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_signal_in_the_middle_of_the_walk(tmp_path, long_scenario, sig):
    """Sent once the first step is reported: the knots solved so far are written, marked stopped."""
    proc, out = _launch(tmp_path, 0, long_scenario, "--no-figures")
    try:
        seen = ""
        while not seen.endswith("\n") or not seen.splitlines()[-1].startswith("step "):
            line = proc.stderr.readline()  # (log lines, if any, come before the first step's)
            assert line, seen
            seen += line
        proc.send_signal(sig)
        stdout, rest = proc.communicate(timeout=60)
    finally:
        proc.kill()
    # "walk" unless a loaded machine delays the signal past the knot loop (then "writing")
    assert check_outcome(sig, proc.returncode, seen + rest, out) in ("walk", "writing"), seen + rest
    verdict = [line for line in stdout.splitlines() if not line.startswith("  ")][-1]  # (details below it)
    assert verdict.startswith(STOPPED[sig].upper())


def wait_for_handlers(proc: subprocess.Popen, timeout: float = 20.0) -> None:
    """Wait until ``proc`` catches SIGTERM (its handler is installed as ``main()`` starts).

    Before that only the interpreter's start-up runs (a few tens of ms): the signals' default
    actions apply there, which no Python code can change.
    """
    status = Path(f"/proc/{proc.pid}/status")
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        try:
            caught = next(line for line in status.read_text().splitlines() if line.startswith("SigCgt:"))
        except (OSError, StopIteration):
            time.sleep(0.3)  # no /proc: allow for the interpreter's start-up
            return
        if int(caught.split()[1], 16) & (1 << (signal.SIGTERM - 1)):
            return
        time.sleep(0.002)


def _random_rounds(tmp: Path, scenario: Path, seeds: range, parallel: int = 2) -> list[str]:
    outcomes = []
    todo = list(seeds)
    while todo:
        batch, todo = todo[:parallel], todo[parallel:]
        procs = []
        for seed in batch:
            rng = random.Random(seed)
            sig = rng.choice([signal.SIGINT, signal.SIGTERM])
            delay = rng.uniform(0.0, 4.0)
            extra = ["--quiet"] + (["--no-figures"] if rng.random() < 0.4 else [])
            proc, out = _launch(tmp, seed, scenario, *extra)
            procs.append((proc, out, sig, delay))
        for proc, *_ in procs:
            wait_for_handlers(proc)
        t0 = time.monotonic()
        procs = [(proc, out, sig, t0 + delay) for proc, out, sig, delay in procs]
        for proc, _out, sig, when in sorted(procs, key=lambda p: p[3]):
            time.sleep(max(0.0, when - time.monotonic()))
            if proc.poll() is None:
                proc.send_signal(sig)
        for proc, out, sig, _ in procs:
            try:
                _, err = proc.communicate(timeout=60)
            finally:
                proc.kill()
            outcomes.append(check_outcome(sig, proc.returncode, err, out))
    return outcomes


def test_signals_at_random_moments(tmp_path, long_scenario):
    """Four seeds: start-up, walk, writing or after the end — every outcome is consistent."""
    outcomes = _random_rounds(tmp_path, long_scenario, range(4))
    assert len(outcomes) == 4


@pytest.mark.slow
def test_signals_at_many_random_moments(tmp_path, long_scenario):
    outcomes = _random_rounds(tmp_path, long_scenario, range(100, 124))
    assert {"walk", "writing"} <= set(outcomes), outcomes


def test_signal_before_the_walk_writes_nothing(tmp_path, long_scenario):
    """A signal while the robot is loaded and the gait planned: nothing written, the created
    directory removed, one line."""
    out = tmp_path / "deep" / "out"
    code = (
        "import os, signal, sys\n"
        "import qpgait.scenario.cli as c\n"
        "real = c.prepare_run\n"
        "def prep(*a, **k):\n"
        "    os.kill(os.getpid(), signal.SIGTERM)\n"
        "    return real(*a, **k)\n"
        "c.prepare_run = prep\n"
        "from qpgait.cli import main\n"
        "sys.exit(main(sys.argv[1:]))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code, "run", str(long_scenario), "--out", str(out),
                           "--quiet"], capture_output=True, text=True, env=_env(), timeout=60)
    assert proc.returncode == 143, proc.stderr
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert "nothing written" in proc.stderr
    assert not (tmp_path / "deep").exists()


def test_summary_is_valid_json_whenever_present(tmp_path, long_scenario):
    """SIGTERM right after the walk's last knot (while the files are written)."""
    code = (
        "import os, signal, sys\n"
        "import qpgait.scenario.outputs as o\n"
        "real = o.RunWriter.write_data\n"
        "def data(self):\n"
        "    os.kill(os.getpid(), signal.SIGTERM)\n"
        "    return real(self)\n"
        "o.RunWriter.write_data = data\n"
        "from qpgait.cli import main\n"
        "sys.exit(main(sys.argv[1:]))\n"
    )
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-c", code, "run", str(long_scenario), "--out", str(out),
                           "--quiet", "--max-steps", "2"], capture_output=True, text=True, env=_env(),
                          timeout=60)
    assert check_outcome(signal.SIGTERM, proc.returncode, proc.stderr, out) == "writing"
    s = json.loads((out / "summary.json").read_text())
    assert s["figures"].startswith("not drawn")


def test_a_signal_that_c_code_turned_into_another_error_is_still_the_signal(tmp_path, long_scenario):
    """A SIGTERM raised inside numpy's comparison of structured arrays came back as a TypeError
    (seen in the random-moment test, during the second stage's support polygons): once a signal
    came, the run treats the error as the signal: exit 143, one line, the walk written."""
    out = tmp_path / "out"
    code = (
        "import signal, sys\n"
        "import qpgait.interrupts as i, qpgait.dynamics.balance as b\n"
        "def hull(points):\n"
        "    i.current.received = signal.SIGTERM  # (what the handler records before it raises)\n"
        "    raise TypeError('Cannot compare structured arrays unless they have a common dtype')\n"
        "b._hull = hull\n"
        "from qpgait.cli import main\n"
        "sys.exit(main(sys.argv[1:]))\n"
    )
    argv = [sys.executable, "-c", code, "run", str(long_scenario), "--out", str(out), "--quiet"]
    proc = subprocess.run(argv, capture_output=True, text=True, env=_env(), timeout=120)
    assert proc.returncode == 143, proc.stderr
    assert "Traceback" not in proc.stderr
    s = assert_consistent(out)
    assert s["stopped"] == "terminated" and s["signal"] == "SIGTERM" and s["knots_solved"] > 0
