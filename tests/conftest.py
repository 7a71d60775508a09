"""Shared fixtures: robots are loaded once per test session."""

from __future__ import annotations

import functools

import pytest

import qpgait

ROBOTS = ("paper24", "talos", "g1")


@functools.cache
def robot_by_name(name: str) -> qpgait.Robot:
    return qpgait.load_robot(name)


@pytest.fixture(params=ROBOTS)
def any_robot(request) -> qpgait.Robot:
    return robot_by_name(request.param)


@pytest.fixture
def paper24() -> qpgait.Robot:
    return robot_by_name("paper24")


@pytest.fixture
def talos() -> qpgait.Robot:
    return robot_by_name("talos")


def pytest_configure(config) -> None:
    config.addinivalue_line("markers", "slow: long-running test, run with QPGAIT_SLOW=1")
    config.addinivalue_line(
        "markers",
        "heavy: needs Ray, MuJoCo, Chromium, a wheel build or signals to subprocesses; "
        "run with QPGAIT_FULL=1 (.ci/run does)",
    )


def pytest_collection_modifyitems(config, items) -> None:
    import os

    skips = {}
    if not os.environ.get("QPGAIT_SLOW"):
        skips["slow"] = pytest.mark.skip(reason="slow: set QPGAIT_SLOW=1 to run")
    if not os.environ.get("QPGAIT_FULL"):
        why = "heavy (Ray, MuJoCo, Chromium, a wheel build, signals): set QPGAIT_FULL=1 to run"
        skips["heavy"] = pytest.mark.skip(reason=why)
    for item in items:
        for marker, skip in skips.items():
            if marker in item.keywords:
                item.add_marker(skip)
