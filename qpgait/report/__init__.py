"""Results out: comparison reports (``qpgait compare``), benchmarks (``qpgait bench``), figures.

Modules import matplotlib only when they draw; ``import qpgait.report`` stays light.

* :mod:`qpgait.report.compare` — every method on the same knots, the acceptable-error sweep.
* :mod:`qpgait.report.bench` — timing a method on a plan; qpgait vs placo vs pink.
* :mod:`qpgait.report.compare_figures` — the chapter's Figs. 9–15 for a comparison.
* :mod:`qpgait.report.html` — Markdown and self-contained HTML documents.
* :mod:`qpgait.report.environment` — versions, CPU, date: the header of every report.
"""
