#!/usr/bin/env python
"""Benchmark qpgait's IK against placo and pink: a thin wrapper around ``qpgait bench``.

Run from the project's top folder (arguments are those of ``qpgait bench``)::

    python benchmarks/bench_ik.py                      # paper24, Talos, G1; 3 runs each
    python benchmarks/bench_ik.py scenarios/talos_walk.yaml --solvers qp,placo,pink --repeat 5

Writes ``runs/bench/bench.json`` and ``runs/bench/bench.md`` and prints the table (see
docs/benchmarks.md for what each column means).
"""

from __future__ import annotations

import sys

from qpgait.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", *sys.argv[1:]]))
