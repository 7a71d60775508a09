"""Bounded tick and replan statistics (qpgait.timing): constant memory, quantiles to a
stated tolerance of the exact ones."""

from __future__ import annotations

import math
import tracemalloc

import numpy as np
import pytest

from qpgait.timing import QUANTILE_REL_ERROR, TimeRecord, latency_stats


def _times(n: int, seed: int = 0) -> np.ndarray:
    """Tick-like wall times [s]: ~50 µs log-normal, with a 1 % tail of 1-5 ms stalls."""
    rng = np.random.default_rng(seed)
    t = rng.lognormal(math.log(5e-5), 0.3, n)
    stalls = rng.random(n) < 0.01
    t[stalls] = rng.uniform(1e-3, 5e-3, int(stalls.sum()))
    return t


def test_the_memory_of_a_record_does_not_grow_over_1e5_ticks():
    times = _times(100_000).tolist()
    rec = TimeRecord(window=1000)
    rec.extend(times[:2000])  # past the window: the deque and the histogram are at full size
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        for t in times[2000:]:
            rec.append(t)
        grown = tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()
    assert grown < 4096  # bytes, for 98 000 more times (a list would hold ~800 kB more)
    assert len(rec) == 100_000 and len(list(rec)) == 1000
    assert list(rec) == times[-1000:]


@pytest.mark.parametrize("seed", [0, 1])
def test_the_reported_quantiles_agree_with_the_exact_ones(seed):
    times = _times(100_000, seed)
    rec = TimeRecord()
    rec.extend(times)
    got, exact = latency_stats(rec), latency_stats(times)
    assert got["count"] == exact["count"] == 100_000
    assert got["max_s"] == exact["max_s"]
    assert got["mean_s"] == pytest.approx(exact["mean_s"], rel=1e-12)
    for key in ("p50_s", "p99_s"):
        assert got[key] == pytest.approx(exact[key], rel=QUANTILE_REL_ERROR + 1e-9), key
    for q in (0.0, 0.1, 0.9, 0.999, 1.0):
        assert rec.quantile(q) == pytest.approx(np.quantile(times, q), rel=QUANTILE_REL_ERROR + 1e-9), q


def test_an_empty_record_and_odd_times():
    rec = TimeRecord(window=3)
    assert latency_stats(rec) == latency_stats([])
    rec.extend([0.0, 1e-9, 3e-4, 1e3])  # below and above the histogram's range: clamped
    assert rec.quantile(0.0) == 0.0 and rec.quantile(1.0) == 1e3
    assert 0.0 <= rec.quantile(0.5) <= 3e-4
    with pytest.raises(ValueError, match="window"):
        TimeRecord(window=0)


def test_the_walker_keeps_bounded_records():
    """The walker's tick and replan times are such records: every tick counted, the window
    bounded, ``latency()`` their statistics."""
    from qpgait.online import Walker

    walker, _setup = Walker.from_scenario("scenarios/paper24.yaml")
    walker.command(0.1)
    walker.start()
    n = 300
    for _ in range(n):
        walker.tick()
    assert isinstance(walker.tick_times_s, TimeRecord) and isinstance(walker.replan_times_s, TimeRecord)
    lat = walker.latency()
    assert lat["tick"]["count"] == n and len(list(walker.tick_times_s)) == min(n, walker.TIMES_WINDOW)
    assert lat["replan"]["count"] == len(walker.replan_times_s) >= 1
    assert 0 < lat["tick"]["p50_s"] <= lat["tick"]["p99_s"] <= lat["tick"]["max_s"]
