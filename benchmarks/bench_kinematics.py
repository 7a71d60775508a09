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

HEADER = ("robot", "DOF", "update [µs]", "stacked [µs]", "update+stacked", "row_blocks")


def _median_us(fn, number: int = 2000, repeat: int = 7) -> float:
    return statistics.median(timeit.repeat(fn, number=number, repeat=repeat)) / number * 1e6


def time_robot(name: str) -> tuple[float, ...]:
    """Median times [µs] of update, stacked, both, and update + row_blocks for one robot."""
    robot = qpgait.load_robot(name)
    kin = StanceKinematics(robot)
    rng = np.random.default_rng(0)
    q = np.clip(robot.q_home + rng.uniform(-0.2, 0.2, robot.nq), robot.q_min, robot.q_max)
    T = np.eye(4)
    kin.update(q, "left", T)

    def update():
        kin.update(q, "left", T)

    def stacked():
        kin.stacked("fjacobian")

    def both():
        update()
        stacked()

    def blocks():
        update()
        kin.row_blocks("fjacobian")

    return robot.nq, *(_median_us(f) for f in (update, stacked, both, blocks))


def main() -> None:
    print("  ".join(f"{h:>14}" for h in HEADER))
    for name in ("paper24", "talos", "g1"):
        dof, *times = time_robot(name)
        print("  ".join([f"{name:>14}", f"{dof:>14}", *(f"{t:>14.1f}" for t in times)]))


if __name__ == "__main__":
    main()
