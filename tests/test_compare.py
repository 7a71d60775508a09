"""``qpgait compare``: rows for every method (run, failed, not installed), the sweep, the JSON's
structure and the report files (Markdown, self-contained HTML, figures). Walks are shortened to
2 steps of the chapter's scenario; nothing here asserts speed."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from qpgait.cli import main
from qpgait.errors import InputError, UnknownNameError
from qpgait.report import bench as bench_mod
from qpgait.report.bench import FAILED, NOT_INSTALLED, OK, Method, canonical_solver
from qpgait.report.cli import load_setup
from qpgait.report.compare import (
    compare,
    default_solvers,
    methods_for,
    parse_list,
    write_comparison,
)

ROOT = Path(__file__).resolve().parents[1]
PAPER24 = ROOT / "scenarios" / "paper24.yaml"
ROW_KEYS = {
    "solver", "jacobian", "status", "message", "iterations_total", "iterations_reused", "compute_time_s",
    "time_per_update_s", "time_per_update_p95_s", "update_call_s", "failed_knots", "max_error_m",
    "joint_limit_violations", "max_limit_violation_rad", "iterations_per_step",
    "compute_time_per_step_s", "time_per_update_vs_placo", "compute_time_vs_placo", "runs",
}
FIGURES = {"fig09", "fig10", "fig11_12", "fig13_14", "fig15", "time_per_update"}


@pytest.fixture(scope="module")
def setup():
    return load_setup(PAPER24, max_steps=2)


@pytest.fixture(scope="module")
def report(setup, tmp_path_factory):
    """One shortened comparison with a missing backend, written to disk."""
    methods = methods_for(["qp", "rdls", "placo", "qp:clarabel"], ["fjacobian", "conventional"])
    sweep = methods_for(["qp"], ["fjacobian", "conventional"])
    comparison = compare(setup, methods, sweep_methods=sweep, tolerances_m=[2e-3, 2e-4],
                         warmup_knots=3, repeat=1)
    out = tmp_path_factory.mktemp("compare")
    paths = write_comparison(comparison, out)
    return comparison, out, paths


def test_names_are_checked():
    assert canonical_solver("qp:proxqp") == "qp:proxsuite"
    assert canonical_solver("pink") == "pink:daqp"
    assert canonical_solver("qp") == "qp"
    with pytest.raises(UnknownNameError, match="allowed"):
        canonical_solver("qp:nosuch")
    with pytest.raises(UnknownNameError):
        methods_for(["ik9000"], ["fjacobian"])
    with pytest.raises(InputError, match="Jacobian"):
        methods_for(["qp"], ["floating"])


def test_methods_cross_solvers_with_jacobians_and_peers_float():
    methods = methods_for(parse_list("qp, rdls,placo,qp"), parse_list("fjacobian,conventional"))
    assert methods == [Method("qp", "fjacobian"), Method("qp", "conventional"),
                       Method("rdls", "fjacobian"), Method("rdls", "conventional"),
                       Method("placo", "floating")]
    defaults = default_solvers()
    assert defaults[0] == "qp" and "placo" in defaults
    assert {"qp:daqp", "qp:proxsuite", "qp:osqp", "pinv", "dls", "rdls", "wln", "rwln"} <= set(defaults)


def test_json_has_every_row_and_the_sweep(report):
    comparison, out, paths = report
    data = json.loads(paths["json"].read_text())
    assert {"rows", "sweep", "environment", "chapter", "fjacobian_vs_conventional", "figures"} <= set(data)
    rows = {(r["solver"], r["jacobian"]): r for r in data["rows"]}
    assert set(rows) == {("qp", "fjacobian"), ("qp", "conventional"), ("rdls", "fjacobian"),
                         ("rdls", "conventional"), ("placo", "floating"), ("qp:clarabel", "fjacobian"),
                         ("qp:clarabel", "conventional")}
    for r in data["rows"]:
        assert set(r) >= ROW_KEYS, ROW_KEYS - set(r)
    for key in [("qp", "fjacobian"), ("qp", "conventional"), ("placo", "floating")]:
        r = rows[key]
        assert r["status"] in (OK, FAILED)
        assert r["iterations_total"] >= 1 and r["compute_time_s"] > 0
        assert r["time_per_update_p95_s"] >= r["time_per_update_s"] > 0
        assert r["max_error_m"]["swing_foot"] < 1e-3
        assert r["joint_limit_violations"] == 0
        assert 0 <= r["iterations_reused"] <= r["iterations_total"]
    assert rows[("placo", "floating")]["iterations_reused"] == 0
    assert rows[("placo", "floating")]["time_per_update_vs_placo"] == pytest.approx(1.0)
    # the F-Jacobian needs fewer updates than the conventional Jacobian on the same knots
    assert rows[("qp", "fjacobian")]["iterations_total"] < rows[("qp", "conventional")]["iterations_total"]
    sweep = data["sweep"]
    assert sweep["tolerances_m"] == [2e-3, 2e-4]
    assert [(m["solver"], m["jacobian"]) for m in sweep["methods"]] == [("qp", "fjacobian"),
                                                                       ("qp", "conventional")]
    for m in sweep["methods"]:
        assert len(m["iterations_total"]) == 2 and m["iterations_total"][0] <= m["iterations_total"][1]
    env = data["environment"]
    assert {"python", "cpu", "cores", "date", "versions", "kernels", "settings"} <= set(env)
    assert {"qpgait", "pin", "placo", "qpsolvers", "daqp", "numpy", "scipy"} <= set(env["versions"])
    assert data["chapter"]["fjacobian"]["iterations_total"] == 232
    assert data["primary_solver"] == "qp"


def test_missing_backend_gets_a_row_not_an_abort(report):
    comparison, _, _ = report
    if "clarabel" in bench_mod.qp_backend_names():
        pytest.skip("clarabel is installed here")
    rows = [r for r in comparison.data["rows"] if r["solver"] == "qp:clarabel"]
    assert rows and all(r["status"] == NOT_INSTALLED and "pip install" in r["message"] for r in rows)
    assert all(r["iterations_total"] is None for r in rows)


def test_report_files_and_figures(report):
    comparison, out, paths = report
    data = json.loads(paths["json"].read_text())
    assert set(data["figures"]) == FIGURES
    for rel in data["figures"].values():
        png = (out / rel).read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    md = paths["markdown"].read_text()
    for text in ("## Environment", "## Results", "232", "677", "65.7 %", "3.07 s", "4.62 s",
                 "Fig. 15", "| qp | fjacobian |", "not installed"):
        assert text in md, text
    for rel in data["figures"].values():
        assert f"]({rel})" in md
    html = paths["html"].read_text()
    assert html.count("data:image/png;base64,") == len(FIGURES)
    assert "src='figures/" not in html and "<table>" in html


def test_a_failing_method_gets_an_error_row(setup, monkeypatch):
    real = bench_mod.make_ik

    def broken(solver, robot, stack, options=None):
        if solver == "rdls":
            raise RuntimeError("boom")
        return real(solver, robot, stack, options)

    monkeypatch.setattr(bench_mod, "make_ik", broken)
    comp = compare(setup, methods_for(["rdls", "qp"], ["fjacobian"]), warmup_knots=0, repeat=1)
    rows = {r["solver"]: r for r in comp.data["rows"]}
    assert rows["rdls"]["status"] == "error" and "boom" in rows["rdls"]["message"]
    assert rows["qp"]["status"] == OK


def test_cli_compare(tmp_path, capsys):
    status = main(["compare", str(PAPER24), "--solvers", "qp,placo", "--max-steps", "2",
                   "--sweep-solvers", "qp", "--tolerances-mm", "2,0.2", "--repeat", "1",
                   "--warmup-knots", "2", "--quiet", "--out", str(tmp_path)])
    assert status == 0
    assert (tmp_path / "comparison.json").is_file() and (tmp_path / "report.html").is_file()
    out = capsys.readouterr().out
    assert "placo" in out and "report.md" in out


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--tolerances-mm", "0.2,-1"], "--tolerances-mm"),
        (["--solvers", "nosuch"], "unknown solver"),
        (["--jacobians", "sideways"], "Jacobian"),
        (["--repeat", "0"], "--repeat"),
    ],
)
def test_cli_compare_bad_input(tmp_path, capsys, extra, message):
    assert main(["compare", str(PAPER24), "--out", str(tmp_path), "--quiet", *extra]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]


def test_per_step_and_time_per_update_figures_stay_readable(tmp_path, monkeypatch):
    """21 methods: every method gets its own labelled row of cells (as lines they shared colours
    and hid each other); the time-per-update figures are written past the whisker's end."""
    import qpgait.report.compare_figures as cf

    figs = {}

    def keep(fig, path, **_):
        figs[path.name] = fig
        return path

    monkeypatch.setattr(cf, "_save", keep)
    solvers = ["qp", "qp:daqp", "qp:proxsuite", "qp:osqp", "qp:quadprog", "pinv", "dls", "rdls", "wln"]
    solvers.append("rwln")
    methods = [(s, j) for s in solvers for j in ("fjacobian", "conventional")]
    rows = [
        {"solver": s, "jacobian": j, "iterations_total": 100, "iterations_per_step": [28, 28 + k, 27],
         "time_per_update_s": 4e-5 * (1 + k), "time_per_update_p95_s": 9e-5 * (1 + k)}
        for k, (s, j) in enumerate(methods)
    ]  # fmt: skip
    rows.append({"solver": "placo", "jacobian": "floating", "iterations_total": 90,
                 "iterations_per_step": [28, 29, 27], "time_per_update_s": 1e-4,
                 "time_per_update_p95_s": 2e-4})  # fmt: skip
    cf.plot_per_step(rows, "iterations_per_step", "qp", tmp_path / "fig10.png", ylabel="updates", title="t")
    every = figs["fig10.png"].axes[1]
    assert not every.get_lines() and len(every.get_images()) == 1
    labels = [t.get_text() for t in every.get_yticklabels()]
    assert len(labels) == len(set(labels)) == 21 and labels[-1] == "placo floating"
    assert {t.get_text() for t in every.texts} >= {"28", "27", "47"}  # every value written
    cf.plot_time_per_update(rows, tmp_path / "tpu.png")
    ax = figs["tpu.png"].axes[0]
    for text, r in zip(ax.texts, rows):
        assert text.get_position()[0] > 1e6 * r["time_per_update_p95_s"]  # right of the whisker's end
        median, p95 = 1e6 * r["time_per_update_s"], 1e6 * r["time_per_update_p95_s"]
        assert text.get_text() == f"{median:.0f} (p95 {p95:.0f})"
    import matplotlib.pyplot as plt

    for fig in figs.values():  # kept open by the stand-in _save: closed here (no leak into other tests)
        plt.close(fig)
