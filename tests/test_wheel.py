"""A built wheel works on its own: installed (not editable) outside the repository, ``qpgait run``
finds its robot, its task stacks and writes its results."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "-q",
            "-w",
            str(out),
            str(ROOT),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    if res.returncode != 0:
        pytest.fail(f"pip wheel failed: {res.stderr[-4000:]}")
    (whl,) = out.glob("qpgait-*.whl")
    return whl


@pytest.mark.heavy  # a wheel build: skipped unless QPGAIT_FULL=1 (.ci/run)
def test_installed_wheel_runs_a_copied_scenario(wheel, tmp_path):
    site = tmp_path / "site"
    res = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(site), str(wheel)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    # the top-level tasks/ folder, packaged (the one copy in the repository)
    packaged = site / "qpgait" / "data" / "tasks"
    stacks = sorted(p.name for p in (ROOT / "tasks").glob("*.yaml"))
    assert stacks and sorted(p.name for p in packaged.glob("*.yaml")) == stacks
    for name in stacks:
        assert (packaged / name).read_bytes() == (ROOT / "tasks" / name).read_bytes()
    assert (site / "qpgait" / "robot" / "data" / "paper24.urdf").is_file()
    work = tmp_path / "elsewhere"
    work.mkdir()
    shutil.copy(ROOT / "scenarios" / "paper24.yaml", work / "my_walk.yaml")
    env = {**os.environ, "PYTHONPATH": str(site)}  # the wheel's copy first, not the checkout's
    code = (
        "import sys, qpgait; from qpgait.cli import main; "
        "assert qpgait.__file__.startswith(sys.argv[1]), qpgait.__file__; "
        "sys.exit(main(['run', 'my_walk.yaml', '--max-steps', '2', '--no-figures', '--quiet',"
        " '--out', 'out']))"
    )
    res = subprocess.run(
        [sys.executable, "-c", code, str(site)],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stdout[-1000:] + res.stderr[-2000:]
    summary = json.loads((work / "out" / "summary.json").read_text())
    assert summary["ok"] is True and summary["tasks"] == "fjacobian"


def test_the_checkout_reads_the_top_level_task_stacks(tmp_path):
    """A source checkout (and ``pip install -e``, which imports the package from it) reads the
    task stacks from the top-level tasks/ folder: the one copy, none inside the package."""
    assert not (ROOT / "qpgait" / "data" / "tasks").exists()
    code = (
        "import sys; from qpgait.ik.stack import TASKS_DIR, load_task_stack; "
        "print(TASKS_DIR); print(load_task_stack('humanoid').jacobian)"
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    res = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True,
                         text=True, timeout=120)  # fmt: skip
    assert res.returncode == 0, res.stderr[-2000:]
    tasks_dir, jacobian = res.stdout.split()
    assert Path(tasks_dir) == ROOT / "tasks" and jacobian == "fjacobian"
