"""Benchmark: stance-rooted kinematics, one posture (FK + all row blocks), on paper24, Talos and G1.

Run: ``python benchmarks/bench_kinematics.py`` (prints medians in microseconds).
Speed is measured here, never asserted in tests.
"""

from __future__ import annotations

import statistics
import timeit

import numpy as np

import qpgait
from qpgait.kinematics import StanceKinematics


def _median_us(fn, number: int = 2000, repeat: int = 7) -> float:
    return statistics.median(timeit.repeat(fn, number=number, repeat=repeat)) / number * 1e6


def main() -> None:
    print(f"{'robot':<8} {'DOF':>4} {'update [µs]':>12} {'stacked [µs]':>13} {'update+stacked':>15} {'row_blocks':>11}")
    for name in ("paper24", "talos", "g1"):
        robot = qpgait.load_robot(name)
        kin = StanceKinematics(robot)
        rng = np.random.default_rng(0)
        q = np.clip(robot.q_home + rng.uniform(-0.2, 0.2, robot.nq), robot.q_min, robot.q_max)
        T = np.eye(4)
        kin.update(q, "left", T)
        t_update = _median_us(lambda: kin.update(q, "left", T))
        t_stacked = _median_us(lambda: kin.stacked("fjacobian"))
        t_both = _median_us(lambda: (kin.update(q, "left", T), kin.stacked("fjacobian")))
        t_blocks = _median_us(lambda: (kin.update(q, "left", T), kin.row_blocks("fjacobian")))
        print(f"{name:<8} {robot.nq:>4} {t_update:>12.1f} {t_stacked:>13.1f} {t_both:>15.1f} {t_blocks:>11.1f}")


if __name__ == "__main__":
    main()
