"""``qpgait bench --scaling``: how the cost of one full IK update grows with the number of DOF.

:func:`scaling` walks a few steps of each robot of :data:`SCALING_ROBOTS` (13 to 55 DOF: the
built-in robots, the example specs, and the same robots with more joints free — Talos with its
grippers, Talos and Romeo with every finger joint, the G1 with its hands, the iCub with its neck)
with qpgait's ``qp`` and placo, timed by :func:`qpgait.report.bench.run_method` exactly as
``qpgait bench`` times them (a full update = ``update`` + the error measurement after it; warm-up;
garbage collector paused). Rounds are interleaved (round 1: every robot and solver, round 2: ...),
so drift of a shared machine hits every point alike. Each point is the median over the rounds of
each walk's median full update, with the rounds' min and max as its spread, and each solver gets a
fitted growth exponent ``b`` of ``t ≈ a · DOF^b`` (least squares on log t vs log DOF).

Variants that free joints a robot's spec locks are built here, in a temporary folder, from the
built-in or example specs (a free finger is a DOF the IK moves, with no task of its own). Where
the URDF couples the fingers by ``<mimic>`` (Talos, Romeo), the couplings are dropped from a copy
of the URDF so that each finger joint is a DOF of its own: a probe of the cost per DOF, not a model
of those hands. A robot that cannot be loaded or cannot walk its scenario keeps its row, with the
status and the reason, and is left out of the fit.
"""

from __future__ import annotations

import copy
import csv
import io
import logging
import math
import re
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from qpgait.errors import InputError, UnknownNameError
from qpgait.report.bench import FLOATING, OK, Method, canonical_solver, check_jacobians, is_peer, run_method
from qpgait.report.environment import collect_environment

log = logging.getLogger(__name__)

__all__ = [
    "DEFAULT_SCALING_SOLVERS",
    "SCALING_ROBOTS",
    "ScalingRobot",
    "fit_exponent",
    "fit_lines",
    "scaling",
    "scaling_csv",
    "scaling_table",
    "write_scaling_figure",
]

DEFAULT_SCALING_SOLVERS = ("qp", "placo")
NOT_LOADED = "not loaded"
_ROOT = Path(__file__).resolve().parents[2]  # the project's top folder in a checkout


@dataclass(frozen=True)
class ScalingRobot:
    """One point of the scaling figure.

    Attributes:
        key: the name in the figure, the table and ``--robots``.
        scenario: the scenario walked (path relative to the project's top folder), or
            ``romeo`` for the built-in scaled walk of Romeo (:func:`_romeo_scenario`).
        variant: how the scenario's robot is changed (None = the scenario's own robot).
        family: robots of one family differ only by the joints freed (one hardware, one task set).
        note: what the point is, for the table and the JSON.
    """

    key: str
    scenario: str
    variant: str | None
    family: str
    note: str


SCALING_ROBOTS: tuple[ScalingRobot, ...] = (
    ScalingRobot(
        "alexander",
        "examples/scenarios/alexander_walk.yaml",
        None,
        "alexander",
        "example spec: legs and a spine joint, no arms or head",
    ),
    ScalingRobot("paper24", "scenarios/paper24.yaml", None, "paper24", "built-in, the chapter's robot"),
    ScalingRobot("g1", "scenarios/g1_walk.yaml", None, "g1", "built-in"),
    ScalingRobot("icub", "examples/scenarios/icub_walk.yaml", None, "icub", "example spec (icub_reduced)"),
    ScalingRobot("talos", "scenarios/talos_walk.yaml", None, "talos", "built-in (grippers locked)"),
    ScalingRobot(
        "romeo",
        "romeo",
        "romeo",
        "romeo",
        "romeo.urdf, spec drafted by qpgait robot init (fingers locked), steps 0.09 × leg",
    ),
    ScalingRobot(
        "icub_neck",
        "examples/scenarios/icub_walk.yaml",
        "icub_neck",
        "icub",
        "icub.urdf: the example spec with the 3 neck joints free",
    ),
    ScalingRobot(
        "talos_grippers",
        "scenarios/talos_walk.yaml",
        "talos_grippers",
        "talos",
        "talos_reduced with both grippers unlocked",
    ),
    ScalingRobot(
        "g1_hands", "scenarios/g1_walk.yaml", "g1_hands", "g1", "g1_29dof_with_hand: the 14 hand joints free"
    ),
    ScalingRobot(
        "talos_fingers",
        "scenarios/talos_walk.yaml",
        "talos_fingers",
        "talos",
        "talos_full_v2, grippers unlocked, <mimic> dropped: every finger joint free",
    ),
    ScalingRobot(
        "romeo_fingers",
        "romeo",
        "romeo_fingers",
        "romeo",
        "romeo.urdf, <mimic> dropped: every finger joint free, steps 0.09 × leg",
    ),
)

#: Romeo's hand joints (each side's, prefixed L/R): at home 0.05 rad (the thumb's first, −0.05)
_ROMEO_HAND = (
    "Finger21", "Finger22", "Finger23", "Finger31", "Finger32", "Finger33", "Hand", "Finger12",
    "Finger13", "Thumb1", "Thumb2", "Thumb3",
)  # fmt: skip
#: Romeo (example-robot-data romeo.urdf), drafted by ``qpgait robot init`` (unedited but for the
#: URDF reference): 31 DOF with its 24 finger joints locked.
_ROMEO_SPEC: dict[str, Any] = {
    "name": "romeo",
    "urdf": "example-robot-data:romeo_description/urdf/romeo.urdf",
    "limbs": {
        "left_leg": ["LHipYaw", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll"],
        "right_leg": ["RHipYaw", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll"],
        "left_arm": [
            "LShoulderPitch",
            "LShoulderYaw",
            "LElbowRoll",
            "LElbowYaw",
            "LWristRoll",
            "LWristYaw",
            "LWristPitch",
        ],
        "right_arm": [
            "RShoulderPitch",
            "RShoulderYaw",
            "RElbowRoll",
            "RElbowYaw",
            "RWristRoll",
            "RWristYaw",
            "RWristPitch",
        ],
        "torso": ["TrunkYaw"],
        "head": ["NeckYaw", "NeckPitch", "HeadPitch", "HeadRoll"],
    },
    "frames": {
        "left_foot": "l_sole",
        "right_foot": "r_sole",
        "left_hand": "l_wrist",
        "right_hand": "r_wrist",
        "head": "head_point",
        "base": "base_link",
    },
    "home": {
        "LHipPitch": -0.3864,
        "LKneePitch": 0.7316,
        "LAnklePitch": -0.3452,
        "RHipPitch": -0.3864,
        "RKneePitch": 0.7316,
        "RAnklePitch": -0.3452,
        "LElbowYaw": -0.35,
        "RElbowYaw": 0.35,
        **{f"{s}{j}": 0.05 for s in "LR" for j in _ROMEO_HAND if j != "Thumb1"},
        "LThumb1": -0.05,
        "RThumb1": -0.05,
    },
    "locked": [f"{s}{j}" for s in "LR" for j in _ROMEO_HAND],
    "extra_frames": {
        "head_point": {"parent": "HeadRollLink", "xyz": [0.1342, 0.0, 0.0273], "rpy": [0.0, 0.0, 0.0]}
    },
}
_ROMEO_LEG_M = 0.678  # hip centre to sole, as qpgait measures it


def _romeo_scenario(spec_path: Path) -> dict[str, Any]:
    """Romeo's walk, scaled from the defaults as the example walks are (``docs/robots.md``: lift
    0.05 × leg, durations × √(leg / 0.281 m), knots × leg / 0.281 m) but with steps of 0.09 × leg:
    at the examples' 0.18 × leg its ankle pitch limit (−0.52 rad) leaves knots unsolved."""
    s = _ROMEO_LEG_M / 0.281
    return {
        "name": "romeo_walk",
        "description": "Romeo walks forward, steps scaled to its legs (qpgait bench --scaling)",
        "robot": str(spec_path),
        "gait": {
            "steps": 6,
            "step_length": round(0.09 * _ROMEO_LEG_M, 4),
            "lift": round(0.05 * _ROMEO_LEG_M, 4),
            "single_support": round(0.42 * math.sqrt(s), 3),
            "double_support": round(0.12 * math.sqrt(s), 3),
            "knots_per_step": round(27 * s),
            "hold_knots": round(3 * s),
        },
    }


def _find(rel: str) -> Path:
    """A project file, from the current folder first, then from the project's top folder."""
    for p in (Path(rel), _ROOT / rel):
        if p.is_file():
            return p.resolve()
    raise InputError(f"{rel} not found (run from the project's top folder)", field="--scaling")


def _read(path: Path) -> dict[str, Any]:
    return yaml.safe_load(path.read_text(encoding="utf-8"))


def _without_mimic(urdf: str, out: Path) -> Path:
    """A copy of an example-robot-data URDF without its ``<mimic>`` couplings."""
    from qpgait.robot.resources import resolve_urdf

    text = resolve_urdf(urdf, out).read_text(encoding="utf-8")
    out.mkdir(parents=True, exist_ok=True)
    path = out / Path(urdf.split(":", 1)[-1]).name.replace(".urdf", "_nomimic.urdf")
    path.write_text(re.sub(r"<mimic\b[^>]*/>", "", text), encoding="utf-8")
    return path


def _free_homes(spec: dict[str, Any], spec_dir: Path) -> dict[str, Any]:
    """Homes of joints in no limb and not locked (grippers, fingers, a neck the spec leaves out):
    the middle of their range where the spec's home (default 0) is within 5 % of a limit."""
    import pinocchio as pin

    from qpgait.robot.resources import resolve_urdf

    model = pin.buildModelFromUrdf(str(resolve_urdf(spec["urdf"], spec_dir)))
    limbs = {j for joints in spec["limbs"].values() for j in joints}
    home = dict(spec.get("home") or {})
    for jid in range(1, model.njoints):
        name = model.names[jid]
        if name in limbs or name in spec.get("locked", []) or model.nqs[jid] != 1:
            continue
        i = model.idx_qs[jid]
        lo, hi = float(model.lowerPositionLimit[i]), float(model.upperPositionLimit[i])
        q = float(home.get(name, 0.0))
        if (
            np.isfinite(lo)
            and np.isfinite(hi)
            and hi > lo
            and not (lo + 0.05 * (hi - lo) <= q <= hi - 0.05 * (hi - lo))
        ):
            home[name] = round(0.5 * (lo + hi), 4)
    return home


def _variant_spec(variant: str, scenario_path: Path | None, tmp: Path) -> dict[str, Any]:
    """The robot spec (a mapping) of a variant; URDF copies go to ``tmp``."""
    from qpgait.robot.resources import DATA_DIR

    if variant in ("romeo", "romeo_fingers"):
        spec = copy.deepcopy(_ROMEO_SPEC)
        if variant == "romeo_fingers":
            spec["urdf"] = str(_without_mimic(spec["urdf"], tmp))
            spec["locked"] = []
    elif variant in ("talos_grippers", "talos_fingers"):
        spec = _read(DATA_DIR / "talos.yaml")
        spec["locked"] = []
        if variant == "talos_fingers":
            spec["urdf"] = str(_without_mimic("example-robot-data:talos_data/robots/talos_full_v2.urdf", tmp))
    elif variant == "g1_hands":
        spec = _read(DATA_DIR / "g1.yaml")
        spec["urdf"] = "example-robot-data:g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf"
        # left_rubber_hand of the 29-DOF URDF is left_hand_palm_link here (same placement)
        spec["frames"].update(left_hand="left_hand_palm_link", right_hand="right_hand_palm_link")
    elif variant == "icub_neck":
        assert scenario_path is not None
        spec = _read(scenario_path.parent / str(_read(scenario_path)["robot"]))
        spec["urdf"] = "example-robot-data:icub_description/robots/icub.urdf"
    else:  # pragma: no cover - SCALING_ROBOTS names only the variants above
        raise ValueError(variant)
    spec["name"] = variant
    spec["description"] = f"qpgait bench --scaling variant {variant}"
    spec["home"] = _free_homes(spec, tmp)
    return spec


def _load(entry: ScalingRobot, tmp: Path, *, max_steps: int, chapter: bool) -> tuple[Any, dict | None]:
    """The run setup of one point, and the variant's spec (None for a robot as it ships)."""
    from qpgait.scenario import load_scenario, prepare_run
    from qpgait.scenario.schema import parse_scenario

    spec = None
    if entry.scenario == "romeo":
        spec = _variant_spec(entry.variant or "romeo", None, tmp)
        spec_path = tmp / f"{entry.key}.yaml"
        spec_path.write_text(yaml.safe_dump(spec, sort_keys=False), encoding="utf-8")
        doc = _romeo_scenario(spec_path)
        doc["name"] = f"romeo_walk+{entry.key}" if entry.key != "romeo" else "romeo_walk"
        scenario = parse_scenario(doc, source=f"romeo_walk ({entry.key})", path=tmp / "romeo_walk.yaml")
    else:
        path = _find(entry.scenario)
        if entry.variant is None:
            scenario = load_scenario(path)
        else:
            spec = _variant_spec(entry.variant, path, tmp)
            spec_path = tmp / f"{entry.key}.yaml"
            spec_path.write_text(yaml.safe_dump(spec, sort_keys=False), encoding="utf-8")
            doc = _read(path)
            doc["robot"] = str(spec_path)
            doc["name"] = f"{doc.get('name') or path.stem}+{entry.key}"
            scenario = parse_scenario(doc, source=f"{path} (robot {entry.key})", path=path)
    return prepare_run(scenario, max_steps=max_steps, chapter=chapter), spec


def scaling_robot_names() -> list[str]:
    return [r.key for r in SCALING_ROBOTS]


def select_robots(names: Sequence[str] | None) -> list[ScalingRobot]:
    """The entries of :data:`SCALING_ROBOTS` named (all when ``names`` is empty), in their order.

    Raises:
        UnknownNameError: a name that is not a scaling robot.
    """
    if not names:
        return list(SCALING_ROBOTS)
    known = {r.key: r for r in SCALING_ROBOTS}
    bad = [n for n in names if n not in known]
    if bad:
        raise UnknownNameError(
            f"unknown robot(s) {', '.join(bad)}; allowed: {', '.join(known)}", field="--robots"
        )
    return [r for r in SCALING_ROBOTS if r.key in set(names)]


def fit_exponent(dof: Sequence[float], seconds: Sequence[float]) -> dict[str, Any]:
    """Least-squares fit of ``log t = log a + b log DOF``.

    Returns:
        ``exponent`` b, ``prefactor_s`` a, ``stderr`` of b and its 95 % interval ``ci95`` (Student's
        t; None with two points), ``points``, ``dof_range``, ``at_most_linear`` (b ≤ 1) and
        ``at_most_linear_95`` (the interval's upper end ≤ 1; None without an interval). All None
        when fewer than two distinct DOF counts walked.
    """
    x = np.log(np.asarray(dof, dtype=float))
    y = np.log(np.asarray(seconds, dtype=float))
    out: dict[str, Any] = {
        "points": int(x.size),
        "exponent": None,
        "prefactor_s": None,
        "stderr": None,
        "ci95": None,
        "dof_range": None,
        "at_most_linear": None,
        "at_most_linear_95": None,
    }
    if x.size < 2 or np.ptp(x) == 0:
        return out
    b, a = np.polyfit(x, y, 1)
    out.update(
        exponent=float(b),
        prefactor_s=float(np.exp(a)),
        dof_range=[int(round(math.exp(x.min()))), int(round(math.exp(x.max())))],
        at_most_linear=bool(b <= 1.0),
    )
    if x.size > 2:
        from scipy import stats

        resid = y - (a + b * x)
        se = float(np.sqrt(resid @ resid / (x.size - 2) / np.sum((x - x.mean()) ** 2)))
        half = float(stats.t.ppf(0.975, x.size - 2)) * se
        out.update(
            stderr=se, ci95=[float(b - half), float(b + half)], at_most_linear_95=bool(b + half <= 1.0)
        )
    return out


def _point(runs: list[Any]) -> dict[str, Any]:
    """One solver on one robot, over the rounds."""
    ran = [r for r in runs if r.result is not None and r.ticks_s.size]
    last = runs[-1]
    per_run = [float(np.median(r.ticks_s)) for r in ran]
    calls = [float(np.median(r.calls_s)) for r in ran if r.calls_s.size]
    status = last.status if last.result is None or not ran else ran[-1].status
    row: dict[str, Any] = {"status": status, "message": last.message, "runs": len(ran)}
    if not per_run:
        return row | {
            "time_per_update_s": None,
            "time_per_update_min_s": None,
            "time_per_update_max_s": None,
            "time_per_update_runs_s": [],
            "update_call_s": None,
            "updates": None,
            "failed_knots": None,
        }
    res = ran[0].result
    return row | {
        "time_per_update_s": float(np.median(per_run)),
        "time_per_update_min_s": min(per_run),
        "time_per_update_max_s": max(per_run),
        "time_per_update_runs_s": per_run,
        "update_call_s": float(np.median(calls)) if calls else None,
        "updates": int(res.iterations_total),
        "failed_knots": len(res.failed_knots),
    }


def scaling(
    robots: Sequence[str] | None = None,
    solvers: Sequence[str] = DEFAULT_SCALING_SOLVERS,
    *,
    repeat: int = 3,
    max_steps: int = 2,
    jacobian: str = "fjacobian",
    tolerance_m: float | None = None,
    warmup_knots: int = 10,
    chapter: bool = True,
    progress: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Per-update time of ``solvers`` against the DOF of each robot, with a growth exponent each.

    Args:
        robots: keys of :data:`SCALING_ROBOTS` (None = all).
        solvers: solver names (default qpgait's ``qp`` and placo).
        repeat: rounds (>= 1), interleaved over robots and solvers.
        max_steps: steps walked per robot (>= 1).
        jacobian: Jacobian kind of qpgait's solvers (peers use their floating base).
        tolerance_m: acceptable error [m]; None = each scenario's.
        warmup_knots: warm-up knots before each timed walk.
        chapter: walk the chapter's plan and count (as ``qpgait bench``); False = the scenario's.
        progress: called with one line per walk.

    Returns:
        JSON-ready ``robots`` (one row per robot: ``key``, ``dof``, ``scenario``, ``status``, and
        per solver ``time_per_update_s`` with its ``_min_s`` / ``_max_s`` over the rounds), ``fits``
        (per solver: :func:`fit_exponent` over the robots it walked with every knot solved),
        ``families`` (the same fit within each family of one robot with more joints free),
        ``settings`` and ``environment``.
    """
    check_jacobians([jacobian])
    if isinstance(repeat, bool) or int(repeat) != repeat or repeat < 1:
        raise InputError(f"got {repeat!r}; must be an integer >= 1", field="--repeat")
    if isinstance(max_steps, bool) or int(max_steps) != max_steps or max_steps < 1:
        raise InputError(f"got {max_steps!r}; must be an integer >= 1", field="--max-steps")
    entries = select_robots(robots)
    names = list(dict.fromkeys(canonical_solver(s) for s in solvers))
    if not names:
        raise InputError("needs at least one solver", field="--solvers")
    methods = [Method(s, FLOATING if is_peer(s) else jacobian) for s in names]
    say = progress or (lambda _msg: None)
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory(prefix="qpgait-scaling-") as tmpdir:
        tmp = Path(tmpdir)
        setups: dict[str, Any] = {}
        for e in entries:
            row: dict[str, Any] = {
                "key": e.key,
                "family": e.family,
                "note": e.note,
                "scenario": e.scenario,
                "variant": e.variant,
                "dof": None,
                "knots": None,
                "status": OK,
                "message": "",
                "spec": None,
                "solvers": {},
            }
            try:
                setup, spec = _load(e, tmp, max_steps=int(max_steps), chapter=chapter)
            except Exception as exc:  # noqa: BLE001 - a robot that does not load keeps its row
                row.update(status=NOT_LOADED, message=f"{type(exc).__name__}: {exc}")
                say(f"{e.key}: not loaded ({row['message']})")
            else:
                setups[e.key] = setup
                row.update(
                    scenario=setup.name,
                    dof=int(setup.robot.nq),
                    knots=len(setup.plan),
                    spec=spec,
                    tolerance_m=float(tolerance_m if tolerance_m is not None else setup.settings.tolerance_m),
                )
                say(f"{e.key}: {row['dof']} DOF, {row['knots']} knots ({setup.name})")
            rows.append(row)
        runs: dict[tuple[str, Method], list[Any]] = {(k, m): [] for k in setups for m in methods}
        for rnd in range(int(repeat)):
            for row in rows:
                if row["key"] not in setups:
                    continue
                for m in methods:
                    done = runs[(row["key"], m)]
                    if done and done[-1].result is None:
                        continue  # could not run: not retried
                    run = run_method(
                        setups[row["key"]], m, tolerance_m=row["tolerance_m"], warmup_knots=warmup_knots
                    )
                    done.append(run)
                    say(f"round {rnd + 1}/{repeat} {row['key']} ({row['dof']} DOF) {run.one_line()}")
    for row in rows:
        if row["key"] in setups:
            row["solvers"] = {m.solver: _point(runs[(row["key"], m)]) for m in methods}
            bad = {s: p["status"] for s, p in row["solvers"].items() if p["status"] != OK}
            if bad:
                row["status"] = "did not walk"
                row["message"] = "; ".join(
                    f"{s}: {st} ({row['solvers'][s]['message']})" for s, st in bad.items()
                )

    def walked(solver: str, family: str | None = None) -> list[tuple[int, float]]:
        return [
            (r["dof"], r["solvers"][solver]["time_per_update_s"])
            for r in rows
            if r["solvers"].get(solver, {}).get("status") == OK
            and r["solvers"][solver]["time_per_update_s"]
            and (family is None or r["family"] == family)
        ]

    fits = {}
    for m in methods:
        pts = walked(m.solver)
        fits[m.solver] = fit_exponent([d for d, _ in pts], [t for _, t in pts]) | {
            "robots": [r["key"] for r in rows if r["solvers"].get(m.solver, {}).get("status") == OK]
        }
    families: dict[str, dict[str, Any]] = {}
    for fam in dict.fromkeys(r["family"] for r in rows):
        fam_fits = {}
        for m in methods:
            pts = walked(m.solver, fam)
            if len({d for d, _ in pts}) >= 2:
                fam_fits[m.solver] = fit_exponent([d for d, _ in pts], [t for _, t in pts])
        if fam_fits:
            families[fam] = {
                "dof": sorted({r["dof"] for r in rows if r["family"] == fam and r["dof"]}),
                "fits": fam_fits,
            }
    settings = {
        "robots": [e.key for e in entries],
        "solvers": names,
        "jacobian": jacobian,
        "repeat": int(repeat),
        "max_steps": int(max_steps),
        "warmup_knots": warmup_knots,
        "tolerance_m": tolerance_m,
        "plan": "chapter" if chapter else "scenario's own (balanced)",
        "timing": "per point: median over the rounds of each walk's median full update (update + "
        "error measurement, gc paused); spread: the rounds' min and max",
    }
    return {
        "robots": rows,
        "fits": fits,
        "families": families,
        "settings": settings,
        "environment": collect_environment(settings),
    }


def _us(v: float | None, fmt: str = "{:.1f}") -> str:
    return "–" if v is None else fmt.format(v * 1e6)


def scaling_table(data: dict[str, Any]) -> tuple[list[str], list[list[str]]]:
    """Headers and cells of the scaling table (one row per robot)."""
    solvers = data["settings"]["solvers"]
    headers = ["robot", "DOF", "knots"]
    for s in solvers:
        headers += [f"{s} [µs/update]", f"{s} min–max"]
    if "placo" in solvers and "qp" in solvers:
        headers.append("qp / placo")
    headers.append("status")
    rows = []
    for r in data["robots"]:
        cells = [
            r["key"],
            "–" if r["dof"] is None else str(r["dof"]),
            "–" if r["knots"] is None else str(r["knots"]),
        ]
        for s in solvers:
            p = r["solvers"].get(s, {})
            cells += [
                _us(p.get("time_per_update_s")),
                "–"
                if p.get("time_per_update_min_s") is None
                else f"{_us(p['time_per_update_min_s'])}–{_us(p['time_per_update_max_s'])}",
            ]
        if "placo" in solvers and "qp" in solvers:
            a = r["solvers"].get("qp", {}).get("time_per_update_s")
            b = r["solvers"].get("placo", {}).get("time_per_update_s")
            cells.append(f"{a / b:.2f}×" if a and b else "–")
        cells.append(r["status"] if r["status"] == OK else f"{r['status']}: {r['message']}")
        rows.append(cells)
    return headers, rows


def fit_lines(data: dict[str, Any]) -> list[str]:
    """One sentence per solver: its growth exponent and whether it is at most linear."""
    out = []
    for s, f in data["fits"].items():
        if f["exponent"] is None:
            out.append(f"{s}: no fit (fewer than two DOF counts walked)")
            continue
        ci = "" if f["ci95"] is None else f" (95 % interval {f['ci95'][0]:.2f} to {f['ci95'][1]:.2f})"
        verdict = "≤ linear" if f["at_most_linear"] else "faster than linear"
        if f["at_most_linear_95"] is False and f["at_most_linear"]:
            verdict += ", but the interval reaches above 1"
        out.append(
            f"{s}: time per update ∝ DOF^{f['exponent']:.2f}{ci} over {f['points']} robots, "
            f"{f['dof_range'][0]}–{f['dof_range'][1]} DOF: {verdict}"
        )
    for fam, v in data["families"].items():
        parts = [f"{s} DOF^{f['exponent']:.2f}" for s, f in v["fits"].items() if f["exponent"] is not None]
        out.append(
            f"  within {fam} ({', '.join(map(str, v['dof']))} DOF, same robot, joints freed): "
            + ", ".join(parts)
        )
    return out


def scaling_csv(data: dict[str, Any]) -> str:
    """``scaling.csv``: one line per robot and solver (times in seconds)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(
        [
            "robot",
            "family",
            "scenario",
            "dof",
            "knots",
            "solver",
            "status",
            "runs",
            "updates",
            "failed_knots",
            "time_per_update_s",
            "time_per_update_min_s",
            "time_per_update_max_s",
        ]
    )
    for r in data["robots"]:
        for s in data["settings"]["solvers"]:
            p = r["solvers"].get(s, {})
            w.writerow(
                [
                    r["key"],
                    r["family"],
                    r["scenario"],
                    r["dof"],
                    r["knots"],
                    s,
                    p.get("status", r["status"]),
                    p.get("runs", 0),
                    p.get("updates"),
                    p.get("failed_knots"),
                    p.get("time_per_update_s"),
                    p.get("time_per_update_min_s"),
                    p.get("time_per_update_max_s"),
                ]
            )
    return buf.getvalue()


def write_scaling_figure(data: dict[str, Any], path: str | Path) -> Path:
    """``scaling.png``: µs per full update against DOF (log–log), medians with min–max bars, one
    series per solver, its fitted power law dashed."""
    import matplotlib
    import matplotlib.ticker
    from matplotlib.figure import Figure

    from qpgait.gait.figures import FIGURE_STYLE

    path = Path(path)
    colors = {"qp": "tab:blue", "placo": "tab:orange"}
    with matplotlib.rc_context(FIGURE_STYLE):
        fig = Figure(figsize=(7.0, 4.5), layout="constrained")
        ax = fig.add_subplot()
        for k, s in enumerate(data["settings"]["solvers"]):
            pts = [
                (r["dof"], r["solvers"][s], r["key"])
                for r in data["robots"]
                if r["solvers"].get(s, {}).get("time_per_update_s")
            ]
            if not pts:
                continue
            color = colors.get(s, f"C{k + 2}")
            ok = [(d, p, n) for d, p, n in pts if p["status"] == OK]
            bad = [(d, p, n) for d, p, n in pts if p["status"] != OK]
            for group, marker, label in ((ok, "o", s), (bad, "x", f"{s} (did not walk: not fitted)")):
                if not group:
                    continue
                d = np.array([g[0] for g in group], dtype=float) * (1 + 0.012 * (2 * k - 1))  # side by side
                med = np.array([g[1]["time_per_update_s"] for g in group]) * 1e6
                lo = med - np.array([g[1]["time_per_update_min_s"] for g in group]) * 1e6
                hi = np.array([g[1]["time_per_update_max_s"] for g in group]) * 1e6 - med
                ax.errorbar(d, med, yerr=[lo, hi], fmt=marker, color=color, capsize=3, label=label)
            f = data["fits"].get(s, {})
            if f.get("exponent") is not None:
                xs = np.linspace(*f["dof_range"], 50)
                ax.plot(
                    xs,
                    f["prefactor_s"] * xs ** f["exponent"] * 1e6,
                    "--",
                    color=color,
                    lw=1,
                    label=f"{s} fit: ∝ DOF^{f['exponent']:.2f}",
                )
            if s == "qp":
                for d, p, n in pts:
                    ax.annotate(
                        n,
                        (d, p["time_per_update_s"] * 1e6),
                        textcoords="offset points",
                        xytext=(4, -10),
                        fontsize=7,
                        color="0.3",
                    )
        ax.set_xscale("log")
        ax.set_yscale("log")
        dofs = [r["dof"] for r in data["robots"] if r["dof"]]
        if dofs:
            lo, hi = min(dofs), max(dofs)
            ticks = sorted({lo, hi} | {t for t in (10, 20, 30, 40, 50, 60) if lo + 3 <= t <= hi - 3})
            ax.set_xticks(ticks, [str(t) for t in ticks])
            ax.set_xticks([], minor=True)
        ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.set_xlabel("degrees of freedom")
        ax.set_ylabel("full update [µs] (update + error measurement)")
        s = data["settings"]
        ax.set_title(
            f"cost per IK update vs DOF: medians of {s['repeat']} interleaved rounds, "
            f"bars min–max ({s['max_steps']} steps per robot)",
            fontsize=9,
        )
        ax.legend(fontsize=8)
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=150)
    return path
