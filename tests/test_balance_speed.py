"""The fast balance analysis gives today's numbers: every figure of :func:`analyse_balance` agrees to
round-off with the per-sample reference (tests/balance_reference.py) on the motions of real walks
(paper24 and the Talos, 2 steps, every pass of the second preview stage, with and without
torques), and the second stage driven by either keeps the same passes and the same summary."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import qpgait.dynamics as dynamics
from qpgait.scenario import execute, load_scenario, prepare_run
from tests.balance_reference import reference_analyse_balance

SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"
ATOL = 1e-9  # [m], [N·m], ratios: round-off
FIELDS = ("zmp", "zmp_point_mass", "zmp_ref", "com", "com_velocity", "margin", "contacts", "friction",
          "velocity_ratio", "torque_ratio", "step_of_sample", "support_ratio")  # fmt: skip


def _run(name: str, analyse, monkeypatch) -> tuple[object, list]:
    """Execute the scenario (2 steps) with ``analyse`` as the balance analysis; every call's inputs."""
    calls: list = []

    def recording(robot, motion, **kwargs):
        calls.append((robot, motion, kwargs))
        return analyse(robot, motion, **kwargs)

    monkeypatch.setattr(dynamics, "analyse_balance", recording)
    setup = prepare_run(load_scenario(SCENARIOS / f"{name}.yaml"), max_steps=2)
    return execute(setup), calls


@pytest.fixture(scope="module", params=["paper24", "talos_walk"])
def runs(request):
    with pytest.MonkeyPatch.context() as mp:
        fast = _run(request.param, dynamics.balance.analyse_balance, mp)
    with pytest.MonkeyPatch.context() as mp:
        slow = _run(request.param, reference_analyse_balance, mp)
    return fast, slow


def _assert_same_report(new, ref) -> None:
    for name in FIELDS:
        np.testing.assert_allclose(getattr(new, name), getattr(ref, name), rtol=0, atol=ATOL, err_msg=name)
    if ref.tau is None:
        assert new.tau is None
    else:
        np.testing.assert_allclose(new.tau, ref.tau, rtol=1e-10, atol=ATOL)
    assert len(new.polygons) == len(ref.polygons)
    for p_new, p_ref in zip(new.polygons, ref.polygons, strict=True):
        np.testing.assert_allclose(p_new, p_ref, rtol=0, atol=ATOL)
    assert new.worst_velocity_joint == ref.worst_velocity_joint
    assert new.worst_torque_joint == ref.worst_torque_joint
    assert new.acceleration_max == pytest.approx(ref.acceleration_max, abs=ATOL)
    s_new, s_ref = new.summary(), ref.summary()
    assert s_new.keys() == s_ref.keys()
    for key, value in s_ref.items():
        if isinstance(value, float):
            assert s_new[key] == pytest.approx(value, abs=ATOL), key
        else:
            assert s_new[key] == value, key


def test_every_analysis_of_a_walk_agrees_with_the_reference(runs):
    """Same motion in, same figures out: each analysis of the run (the ZMP-only ones of the passes
    and the final one with torques) against the per-sample reference."""
    (result, calls), _ = runs
    assert len(calls) >= 3 and any(kw.get("torques", True) for _, _, kw in calls)
    assert any(not kw.get("torques", True) for _, _, kw in calls)
    for robot, motion, kwargs in calls:
        _assert_same_report(dynamics.balance.analyse_balance(robot, motion, **kwargs),
                            reference_analyse_balance(robot, motion, **kwargs))  # fmt: skip


def test_the_second_stage_keeps_the_same_passes_and_balance(runs):
    (fast, _), (slow, _) = runs
    assert len(fast.second_stage) == len(slow.second_stage) >= 2
    for p_fast, p_slow in zip(fast.second_stage, slow.second_stage, strict=True):
        for key in ("zmp_error_max_m", "zmp_error_rms_m", "zmp_margin_min_m", "correction_max_m"):
            assert p_fast[key] == pytest.approx(p_slow[key], abs=ATOL), key
        assert p_fast["kept"] == p_slow["kept"]
    assert fast.iterations_total == slow.iterations_total
    _assert_same_report(fast.balance_report, slow.balance_report)
