"""Files of a balance report: ``balance.csv`` (per sample) and ``balance.png`` (ZMP in its polygon)."""

from __future__ import annotations

import csv
import logging
from pathlib import Path

import numpy as np

from qpgait.dynamics.balance import BalanceReport
from qpgait.outdir import atomic_path

log = logging.getLogger(__name__)

__all__ = [
    "BALANCE_CSV",
    "BALANCE_FIGURE",
    "TORQUES_CSV",
    "balance_verdict",
    "plot_balance",
    "write_balance_csv",
    "write_torques_csv",
]

BALANCE_CSV = "balance.csv"
BALANCE_FIGURE = "balance.png"
TORQUES_CSV = "torques.csv"

_COLUMNS = (
    "t_s", "zmp_x_m", "zmp_y_m", "zmp_point_mass_x_m", "zmp_point_mass_y_m", "zmp_ref_x_m", "zmp_ref_y_m",
    "zmp_error_m", "margin_m", "contacts", "com_x_m", "com_y_m", "com_z_m", "com_speed_m_s", "friction",
    "velocity_limit_ratio", "torque_limit_ratio", "step",
)  # fmt: skip


def write_balance_csv(report: BalanceReport, path: str | Path) -> Path:
    """Write one row per sample (SI units, named in the header); atomic (temporary name, rename)."""
    path = Path(path)
    speed = np.linalg.norm(report.com_velocity, axis=1)
    err = report.zmp_error  # (a property: computed once, not per row)
    with atomic_path(path) as tmp, tmp.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(_COLUMNS)
        for i in range(len(report.t)):
            w.writerow(
                [
                    f"{report.t[i]:.6g}",
                    *(f"{v:.6g}" for v in report.zmp[i]),
                    *(f"{v:.6g}" for v in report.zmp_point_mass[i]),
                    *(f"{v:.6g}" for v in report.zmp_ref[i]),
                    f"{err[i]:.6g}",
                    f"{report.margin[i]:.6g}",
                    int(report.contacts[i]),
                    *(f"{v:.6g}" for v in report.com[i]),
                    f"{speed[i]:.6g}",
                    f"{report.friction[i]:.4g}",
                    f"{report.velocity_ratio[i]:.4g}",
                    f"{report.torque_ratio[i]:.4g}",
                    int(report.step_of_sample[i]),
                ]
            )
    return path


def write_torques_csv(report: BalanceReport, joint_names, path: str | Path) -> Path | None:
    """The inverse-dynamics joint torques per sample (``t_s``, then one column per joint [N·m]).

    ``qpgait simulate`` feeds them forward to its joint servos. None (nothing written) when the
    report has no torques.
    """
    if report.tau is None:
        return None
    path = Path(path)
    with atomic_path(path) as tmp, tmp.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t_s", *joint_names])
        for t, tau in zip(report.t, report.tau):
            w.writerow([f"{t:.6g}", *(f"{v:.6g}" for v in tau)])
    return path


def balance_verdict(summary: dict, thin_margin_m: float) -> str | None:
    """A word for the run's verdict line when the balance is thin or lost, else None."""
    if summary.get("unsupported_samples"):  # the ZMP (and its margin) means nothing there
        return "TIPS: the planned motion leaves the floor"
    margin = summary.get("zmp_margin_min_m")
    if margin is None:
        return None
    tipping = summary.get("tipping_steps") or []
    if tipping or margin < 0:
        steps = ", ".join("standing" if s < 0 else str(s) for s in tipping) or "?"
        return (
            f"TIPS: the multibody ZMP leaves the support polygon (margin {margin * 1e3:.1f} mm) "
            f"in steps {steps}"
        )
    if margin < thin_margin_m:
        return f"thin balance margin: {margin * 1e3:.1f} mm"
    return None


def plot_balance(report: BalanceReport, path: str | Path, *, title: str = "") -> Path:
    """ZMP in its support polygon (top view) and the margin / ZMP error over time; atomic write."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    path = Path(path)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 8), gridspec_kw={"height_ratios": [3, 2]})
    drawn: set[tuple] = set()
    for poly in report.polygons:
        if len(poly) < 3:
            continue
        key = tuple(np.round(poly, 4).ravel())
        if key in drawn:
            continue
        drawn.add(key)
        closed = np.vstack([poly, poly[:1]])
        top.plot(closed[:, 0], closed[:, 1], color="0.75", lw=0.6)
    ref = report.zmp_ref
    if np.isfinite(ref).any():
        top.plot(ref[:, 0], ref[:, 1], color="tab:red", lw=1.2, label="ZMP reference")
    top.plot(report.zmp[:, 0], report.zmp[:, 1], color="tab:blue", lw=0.9, label="multibody ZMP")
    top.plot(report.com[:, 0], report.com[:, 1], color="tab:green", lw=0.9, label="CoM")
    top.set_aspect("equal", adjustable="datalim")
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    top.legend(loc="best", fontsize=8)
    top.set_title(title or "ZMP in the support polygon (grey: support polygons)")
    bottom.plot(report.t, 1e3 * report.margin, color="tab:blue", label="margin to the polygon's edge [mm]")
    if np.isfinite(report.zmp_error).any():
        bottom.plot(report.t, 1e3 * report.zmp_error, color="tab:red", label="|ZMP - reference| [mm]")
    bottom.axhline(0.0, color="k", lw=0.6)
    bottom.set_xlabel("t [s]")
    bottom.set_ylabel("[mm]")
    finite = report.margin[np.isfinite(report.margin)]
    if finite.size:
        bottom.set_ylim(min(-5.0, 1e3 * finite.min() - 5), max(1e3 * finite.max() + 5, 10.0))
    bottom.legend(loc="best", fontsize=8)
    fig.tight_layout()
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=110)
    finally:
        plt.close(fig)
    return path
