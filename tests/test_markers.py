"""The default ``pytest -q`` stays quick: tests that need Ray, MuJoCo, Chromium, a wheel build or
signals to subprocesses are marked ``heavy`` and skipped unless QPGAIT_FULL=1 (``.ci/run`` sets
it); ``slow`` ones need QPGAIT_SLOW=1."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from tests import conftest

TESTS = Path(__file__).resolve().parent

HEAVY_FIXTURES = {"browser", "ray_cluster", "swept", "simulated", "wheel"}
"""Fixtures that start Chromium, Ray, a MuJoCo replay or a wheel build."""


class _Item:
    def __init__(self, *marks: str):
        self.keywords = dict.fromkeys(marks, True)
        self.added: list = []

    def add_marker(self, marker) -> None:
        self.added.append(marker)


@pytest.mark.parametrize(
    "env, skipped",
    [
        ({}, {"heavy", "slow"}),
        ({"QPGAIT_FULL": "1"}, {"slow"}),
        ({"QPGAIT_SLOW": "1", "QPGAIT_FULL": "1"}, set()),
    ],
)
def test_heavy_and_slow_tests_are_skipped_unless_asked_for(monkeypatch, env, skipped):
    for name in ("QPGAIT_FULL", "QPGAIT_SLOW"):
        monkeypatch.delenv(name, raising=False)
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    items = {"heavy": _Item("heavy"), "slow": _Item("slow"), "plain": _Item()}
    conftest.pytest_collection_modifyitems(None, list(items.values()))
    assert {name for name, item in items.items() if item.added} == skipped
    for item in items.values():
        assert all(m.name == "skip" for m in item.added)


def _marked_heavy(decorators: list[ast.expr]) -> bool:
    return any("heavy" in ast.unparse(d) for d in decorators)


def test_tests_that_start_heavy_machinery_are_marked():
    """Every test using a fixture that starts Chromium, Ray, a replay or a wheel build, and every
    test of a module that needs MuJoCo as a whole, is marked heavy (itself or its module)."""
    unmarked = []
    for path in sorted(TESTS.glob("test_*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        module_heavy = any(
            isinstance(node, ast.Assign)
            and any(isinstance(t, ast.Name) and t.id == "pytestmark" for t in node.targets)
            and "mark.heavy" in ast.unparse(node.value)
            for node in tree.body
        )
        aliases = {  # heavy = pytest.mark.heavy
            t.id
            for node in tree.body
            if isinstance(node, ast.Assign) and "mark.heavy" in ast.unparse(node.value)
            for t in node.targets
            if isinstance(t, ast.Name)
        }
        needs_mujoco = any(
            isinstance(node, ast.Assign)
            and 'importorskip("mujoco"' in ast.unparse(node.value).replace("'", '"')
            for node in tree.body
        )
        if needs_mujoco and not module_heavy:
            unmarked.append(f"{path.name} (imports MuJoCo for the whole module)")
        for node in tree.body:
            if not (isinstance(node, ast.FunctionDef) and node.name.startswith("test_")):
                continue
            args = {a.arg for a in node.args.args}
            marked = (
                module_heavy
                or _marked_heavy(node.decorator_list)
                or any(isinstance(d, ast.Name) and d.id in aliases for d in node.decorator_list)
            )
            if args & HEAVY_FIXTURES and not marked:
                unmarked.append(f"{path.name}::{node.name}")
    assert not unmarked, unmarked
