"""Bounded records of wall times: what a walker ticking at 200 Hz for hours can keep.

:class:`TimeRecord` keeps the count, sum, minimum and maximum of every time appended exactly,
the distribution in a fixed logarithmic histogram (bins :data:`BIN_RATIO` wide, from
:data:`LOWEST_S` to :data:`HIGHEST_S`), and the last ``window`` times; its memory does not grow
with the number of times. Its quantiles are those of the histogram: the geometric middle of the
bin the quantile falls in, so within ``sqrt(BIN_RATIO) - 1`` (0.5 %) of the exact order statistic
for a time inside the histogram's range (clamped to the exact minimum and maximum outside it).

Example::

    rec = TimeRecord()
    for t in (1e-4, 2e-4, 3e-4):
        rec.append(t)
    latency_stats(rec)["p50_s"]  # 2e-4 to 0.5 %
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable, Iterator

import numpy as np

__all__ = ["BIN_RATIO", "HIGHEST_S", "LOWEST_S", "QUANTILE_REL_ERROR", "TimeRecord", "latency_stats"]

#: the histogram's range [s] and the ratio of a bin's upper to its lower edge
LOWEST_S, HIGHEST_S, BIN_RATIO = 1e-8, 100.0, 1.01
#: the largest relative error of a quantile inside the range (half a bin, geometrically)
QUANTILE_REL_ERROR = math.sqrt(BIN_RATIO) - 1.0
_LOG_LOWEST = math.log(LOWEST_S)
_INV_LOG_RATIO = 1.0 / math.log(BIN_RATIO)
_BINS = int(math.ceil(math.log(HIGHEST_S / LOWEST_S) * _INV_LOG_RATIO)) + 2  # + under / overflow


class TimeRecord:
    """Wall times [s], summarised in constant memory (see the module docstring).

    ``len(record)`` is the number of times appended; iterating gives the last ``window`` of them.

    Args:
        window: how many of the latest times are kept as they are (>= 1).
    """

    __slots__ = ("_counts", "count", "total_s", "min_s", "max_s", "recent")

    def __init__(self, window: int = 4096) -> None:
        if int(window) != window or window < 1:
            raise ValueError(f"window: got {window!r}; must be an integer >= 1")
        self._counts = [0] * _BINS
        self.count = 0
        self.total_s = 0.0
        self.min_s = math.inf
        self.max_s = -math.inf
        #: the last ``window`` times [s], oldest first
        self.recent: deque[float] = deque(maxlen=int(window))

    def append(self, t: float) -> None:
        """Record one time [s] (a non-finite time counts in the overflow bin)."""
        self.count += 1
        self.total_s += t
        if t < self.min_s:
            self.min_s = t
        if t > self.max_s:
            self.max_s = t
        self.recent.append(t)
        if t >= LOWEST_S:
            i = int((math.log(t) - _LOG_LOWEST) * _INV_LOG_RATIO) + 1 if t < HIGHEST_S else _BINS - 1
        else:
            i = 0 if t == t else _BINS - 1  # (NaN: overflow)
        self._counts[i] += 1

    def extend(self, times: Iterable[float]) -> None:
        """:meth:`append` each of ``times``."""
        for t in times:
            self.append(float(t))

    def __len__(self) -> int:
        return self.count

    def __iter__(self) -> Iterator[float]:
        return iter(self.recent)

    def quantile(self, q: float) -> float | None:
        """The ``q`` quantile (0 <= q <= 1) of every time recorded [s] (None when empty): the
        geometric middle of its histogram bin, clamped to the exact minimum and maximum."""
        if self.count == 0:
            return None
        if q <= 0.0:
            return self.min_s
        if q >= 1.0:
            return self.max_s
        rank = q * (self.count - 1)  # as numpy's linear percentile: between order stats k, k + 1
        c = np.cumsum(self._counts)
        lo = int(np.searchsorted(c, math.floor(rank) + 1))
        hi = int(np.searchsorted(c, math.ceil(rank) + 1))
        frac = rank - math.floor(rank)
        value = (1.0 - frac) * self._bin_value(lo) + frac * self._bin_value(hi)
        return min(max(value, self.min_s), self.max_s)

    @staticmethod
    def _bin_value(i: int) -> float:
        if i <= 0:
            return LOWEST_S
        if i >= _BINS - 1:
            return math.inf
        return math.exp(_LOG_LOWEST + (i - 0.5) / _INV_LOG_RATIO)

    def stats(self) -> dict:
        """:func:`latency_stats` of every time recorded."""
        if self.count == 0:
            return latency_stats(())
        return {
            "count": self.count,
            "p50_s": self.quantile(0.5),
            "p99_s": self.quantile(0.99),
            "max_s": float(self.max_s),
            "mean_s": self.total_s / self.count,
        }


def latency_stats(values) -> dict:
    """``count``, ``p50_s``, ``p99_s``, ``max_s``, ``mean_s`` of wall times [s] (None when empty):
    exact for a sequence, to :data:`QUANTILE_REL_ERROR` for a :class:`TimeRecord`."""
    if isinstance(values, TimeRecord):
        return values.stats()
    a = np.asarray(values, dtype=float)
    if a.size == 0:
        return {"count": 0, "p50_s": None, "p99_s": None, "max_s": None, "mean_s": None}
    return {
        "count": int(a.size),
        "p50_s": float(np.percentile(a, 50)),
        "p99_s": float(np.percentile(a, 99)),
        "max_s": float(a.max()),
        "mean_s": float(a.mean()),
    }
