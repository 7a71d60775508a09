"""The context a report documents about itself: Python, CPU, package versions, date, settings.

Every comparison and benchmark is headed by this block (as qpbenchmark does), so that two reports
can be told apart and diffed: absolute times only mean something with the machine beside them.
"""

from __future__ import annotations

import datetime as _dt
import logging
import os
import platform
import sys
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

log = logging.getLogger(__name__)

#: Distribution names whose versions head every report: qpgait, its kinematics and peers, every QP
#: backend qpsolvers may call, and the numerics below them. Missing ones are reported as such.
PACKAGES = (
    "qpgait",
    "pin",
    "placo",
    "pin-pink",
    "qpsolvers",
    "daqp",
    "proxsuite",
    "osqp",
    "quadprog",
    "clarabel",
    "piqp",
    "scs",
    "highspy",
    "numpy",
    "scipy",
    "matplotlib",
    "example-robot-data",
)

NOT_INSTALLED = "not installed"


def package_versions(names: tuple[str, ...] = PACKAGES) -> dict[str, str]:
    """Installed version of each distribution in ``names`` (``"not installed"`` when absent).

    Backends that are not installed are kept out of the result, except the ones qpgait depends on
    or compares against (qpgait, pin, placo, pin-pink, qpsolvers, daqp, proxsuite, osqp, numpy,
    scipy), which are always listed so that a missing peer shows in the header.
    """
    always = {"qpgait", "pin", "placo", "pin-pink", "qpsolvers", "daqp", "proxsuite", "osqp",
              "quadprog", "numpy", "scipy"}
    out: dict[str, str] = {}
    for name in names:
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            if name in always:
                out[name] = NOT_INSTALLED
    return out


def known_qp_backends() -> set[str]:
    """Every QP backend name qpgait or qpsolvers knows, installed or not (``proxsuite``, not
    qpsolvers' ``proxqp``)."""
    import qpsolvers.solvers as qps

    # qpsolvers names a ``<backend>_solve_qp`` for every backend it supports, installed or not
    names = {"daqp", "proxsuite"} | {n[: -len("_solve_qp")] for n in dir(qps) if n.endswith("_solve_qp")}
    names.discard("proxqp")
    return names


def not_installed_reason(solver: str) -> str | None:
    """None if ``solver`` (canonical name: ``qp[:<backend>]``, a pinv method, ``placo``,
    ``pink:<backend>``) can run here, else what is missing and how to install it."""
    from qpgait.ik import qp_backend_names
    from qpgait.ik.registry import DEFAULT_QP

    kind, _, backend = solver.partition(":")
    if kind == "qp" and (backend or DEFAULT_QP) not in qp_backend_names():
        backend = backend or DEFAULT_QP
        return f"QP backend {backend} {NOT_INSTALLED} (pip install qpsolvers[{backend}] or {backend})"
    if kind in ("placo", "pink"):
        dist = "pin-pink" if kind == "pink" else "placo"
        try:
            __import__(kind)
        except ImportError:
            return f"{dist} {NOT_INSTALLED} (pip install {dist})"
        import qpsolvers

        if kind == "pink" and backend not in qpsolvers.available_solvers:
            return f"qpsolvers backend {backend} for pink {NOT_INSTALLED}"
    return None


def cpu_model(cpuinfo: Path = Path("/proc/cpuinfo")) -> str:
    """The CPU model name (``model name`` of /proc/cpuinfo; ``platform.processor()`` elsewhere)."""
    try:
        for line in cpuinfo.read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() in ("model name", "Model", "Hardware") and value.strip():
                return value.strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def cpu_count() -> int:
    """Cores this process may run on (affinity mask where available)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def collect_environment(settings: dict[str, Any] | None = None) -> dict[str, Any]:
    """The environment block of a report (JSON-ready).

    Args:
        settings: the run's settings (tolerances [m], warm-up, solvers, ...), stored verbatim.

    Returns:
        ``python``, ``implementation``, ``platform``, ``cpu``, ``cores``, ``date`` (ISO 8601, UTC),
        ``command`` (argv of this process), ``versions``, ``kernels`` (qpgait's compiled knot-check
        kernels in use, or why not: :mod:`qpgait.kinematics.kernels`) and ``settings``.
    """
    from qpgait.kinematics import kernels

    env = {
        "python": platform.python_version(),
        "implementation": platform.python_implementation(),
        "platform": platform.platform(),
        "cpu": cpu_model(),
        "cores": cpu_count(),
        "date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "command": " ".join([Path(sys.argv[0]).name, *sys.argv[1:]]) if sys.argv else "?",
        "versions": package_versions(),
        "kernels": kernels.status(),
        "settings": dict(settings or {}),
    }
    log.debug("environment: %s", env)
    return env


def environment_rows(env: dict[str, Any]) -> list[tuple[str, str]]:
    """``(field, value)`` pairs of the header table of a report."""
    versions = env.get("versions", {})
    rows = [
        ("date (UTC)", str(env.get("date", "?"))),
        ("command", str(env.get("command", "?"))),
        ("python", f"{env.get('python', '?')} ({env.get('implementation', '?')})"),
        ("platform", str(env.get("platform", "?"))),
        ("cpu", f"{env.get('cpu', '?')}, {env.get('cores', '?')} cores"),
        ("versions", ", ".join(f"{k} {v}" for k, v in versions.items())),
        ("qpgait kernels", str(env.get("kernels", "?"))),
    ]
    for key, value in env.get("settings", {}).items():
        rows.append((f"setting: {key}", _fmt_setting(value)))
    return rows


def _fmt_setting(value: Any) -> str:
    if isinstance(value, (list, tuple)):
        return ", ".join(_fmt_setting(v) for v in value)
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)
