"""The verdict of ``qpgait run``: one short line (what happened, where the results are), then the
detail on indented lines below it (IK figures, balance, warnings); ``summary.json`` holds both
(``verdict``, ``verdict_details``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from qpgait.display import display_path
from qpgait.scenario.build import RunSetup
from qpgait.scenario.outputs import distance_walked
from qpgait.walk import WalkResult

__all__ = ["verdict", "verdict_lines"]


def _failure_line(result: WalkResult) -> str | None:
    """The first failed knot and why (the solver's reason, e.g. "stalled at ... after N updates")."""
    failed = result.failed_knots
    if not failed:
        return None
    first = next(k for k in result.knots if k.index == failed[0])
    return f"first failed knot: {failed[0]} (step {first.step}): {first.failure or 'no reason recorded'}"


def _balance_lines(result: WalkResult) -> tuple[str | None, list[str]]:
    """(a few words for the head line or None, the balance's detail lines)."""
    from qpgait.dynamics.outputs import balance_verdict

    bal = result.balance
    if bal is None:
        return None, []
    lines: list[str] = []
    err = bal.get("zmp_error_max_m")
    passes = max(0, len(result.second_stage) - 1)
    stage = f" after {passes} second-stage passes" if passes else ""
    lifted = bal.get("unsupported_samples") or 0
    if lifted:  # the ZMP of a motion the floor cannot hold up means nothing: say that instead
        lines.append(
            "balance: the planned motion would leave the floor: from "
            f"t = {bal['unsupported_first_time_s']:.2f} s the ground would have to pull "
            f"({lifted} samples; vertical reaction down to "
            f"{100 * bal['support_ratio_min']:.0f} % of the weight): no ZMP there"
        )
    else:
        zmp = f"multibody ZMP within {1e3 * err:.1f} mm of the reference{stage}, " if err is not None else ""
        lines.append(f"balance: {zmp}margin {1e3 * bal['zmp_margin_min_m']:.1f} mm")
    if result.second_stage_note:
        lines.append(f"second stage: {result.second_stage_note}")
    word = balance_verdict(bal, bal.get("thin_margin_m", 0.0))
    short = None
    if word:
        lines.append(word)
        short = word.split(":", 1)[0] if word.startswith("TIPS") else word
    return short, lines


#: a joint is "on its limit" within this much of it [rad or m]
_ON_LIMIT = 2e-3


def first_limit_reached(setup: RunSetup, result: WalkResult) -> dict | None:
    """The first joint that reaches one of its limits during the walk (and not at home), or None.

    Returns:
        ``{"joint", "side" ("lower"/"upper"), "limit", "knot", "step", "time_s"}`` (rad or m, s).
    """
    model = setup.robot.model
    lo, hi = np.asarray(model.lowerPositionLimit), np.asarray(model.upperPositionLimit)
    names = [model.names[j] for j in range(1, model.njoints) if model.nqs[j] == 1]
    q0 = result.q0 if result.q0 is not None else (result.knots[0].q if result.knots else None)
    if q0 is None or len(names) != model.nq:
        return None
    at_home = (np.asarray(q0) - lo < _ON_LIMIT) | (hi - np.asarray(q0) < _ON_LIMIT)
    for k in result.knots:
        q = np.asarray(k.q)
        low, high = (q - lo < _ON_LIMIT) & ~at_home, (hi - q < _ON_LIMIT) & ~at_home
        if low.any() or high.any():
            i = int(np.flatnonzero(low | high)[0])
            side = "lower" if low[i] else "upper"
            return {"joint": names[i], "side": side, "limit": float(lo[i] if low[i] else hi[i]),
                    "knot": k.index, "step": k.step, "time_s": float(k.time)}
    return None


def _limit_line(setup: RunSetup, result: WalkResult) -> str | None:
    """Why a walk failed or tips, when a joint limit is the first cause: the joint, its limit, when."""
    if not (result.failed_knots or result.tipping_steps):
        return None
    hit = first_limit_reached(setup, result)
    if hit is None:
        return None
    return (
        f"joint on its limit: {hit['joint']} reaches its {hit['side']} limit {hit['limit']:+.3f} at knot "
        f"{hit['knot']} (step {hit['step']}, t = {hit['time_s']:.2f} s); the motion after it is not "
        "the planned one (widen that limit, if the robot allows, or shorten the steps)"
    )


def _warnings(setup: RunSetup, result: WalkResult) -> list[str]:
    bal = result.balance or {}
    out = []
    if (bal.get("torque_limit_ratio_max") or 0.0) > 1.0:
        out.append(
            f"WARNING: the planned motion needs {bal['torque_limit_ratio_max']:.2f}x the effort limit of "
            f"{bal.get('torque_limit_joint', 'a joint')} (the URDF's): a robot, and the MuJoCo replay, "
            "cannot follow it there (slower steps, or a lighter task on that joint)"
        )
    chatter = result.summary().get("chattering_joints") or {}
    if chatter:
        worst = ", ".join(f"{name} {n}" for name, n in list(chatter.items())[:3])
        if "humanoid" in setup.tasks_source:  # already the light stack: what else to change
            advice = (
                "raise the regularization (`tasks: {base: humanoid, regularization: 1.0e-3}`) or "
                "lighten those joints' tasks; if knots fail on a joint limit, that limit is the first cause"
            )
        else:
            advice = (
                "try `tasks: humanoid`, or a larger regularization (`tasks: {base: ..., "
                "regularization: 1.0e-3}`)"
            )
        out.append(
            f"WARNING: {len(chatter)} joints chatter from knot to knot ({worst} knots; "
            "summary.json: chattering_joints): a task the robot can hardly move along (its weight "
            f"too large for it) - {advice}"
        )
    return out


def verdict_lines(setup: RunSetup, result: WalkResult, out_dir: Path | str) -> tuple[str, list[str]]:
    """(the verdict's head line, its detail lines).

    The head line says OK / FAILED / STOPPED / INTERRUPTED / TERMINATED, the knots, the distance
    walked, a word on the balance when it is lost or thin and where the results are; the detail
    lines give the IK figures, the first failure's reason, the balance figures and the warnings.
    """
    s = result.summary()
    tol_mm = setup.settings.tolerance_m * 1e3
    dx, dy = distance_walked(setup.plan, result)
    what = f"{setup.name} ({result.robot}, {result.solver}, {result.jacobian})"
    failed = result.failed_knots
    details: list[str] = []
    if result.stopped in ("interrupted", "terminated"):
        head = f"{result.stopped.upper()}: {what}: {len(result.knots)} of {result.n_planned} knots solved"
    elif result.stopped:
        head = f"STOPPED: {what}: {len(result.knots)} of {result.n_planned} knots solved"
        details.append(f"stopped: {result.stopped}")
    elif failed:
        head = f"FAILED: {what}: {len(failed)} of {result.n_planned} knots above {tol_mm:g} mm"
    elif result.tipping_steps:
        head = f"FAILED: {what}: all {result.n_planned} knots within {tol_mm:g} mm, but not balanced"
    else:
        head = f"OK: {what}: all {result.n_planned} knots within {tol_mm:g} mm"
    failure = _failure_line(result)
    if failure and not result.stopped:
        details.append(failure)
    reused = f", {s['iterations_reused']} reusing a Jacobian" if s["iterations_reused"] else ""
    per = f"{s['iterations_per_moving_knot']:.2f} per moving knot{reused}"
    details.insert(0, f"IK: {s['iterations_total']} updates ({per}), {s['compute_time_s'] * 1e3:.1f} ms")
    limit = _limit_line(setup, result)
    if limit:
        details.append(limit)
    short, balance = _balance_lines(result)
    details += balance
    warnings = _warnings(setup, result)
    details += warnings
    head += f", walked ({dx:+.3f}, {dy:+.3f}) m"
    if short:
        head += f" ({short})"
    if warnings:
        head += f"; {len(warnings)} warning{'s' if len(warnings) > 1 else ''} below"
    return f"{head}; results in {display_path(out_dir)}", details


def verdict(setup: RunSetup, result: WalkResult, out_dir: Path | str) -> str:
    """The verdict as printed: its head line, then its detail lines indented by two spaces."""
    head, details = verdict_lines(setup, result, out_dir)
    return "\n".join([head, *(f"  {d}" for d in details)])
