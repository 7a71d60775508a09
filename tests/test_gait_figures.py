"""Figures of a gait plan: files are written, no pyplot state is left behind."""

from __future__ import annotations

import sys

import pytest

from qpgait.errors import ParameterError
from qpgait.gait import (
    GaitParameters,
    PreviewController,
    build_gait_plan,
    plan_footsteps,
    plot_com_zmp,
    plot_swing_ankle,
)

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def plan():
    params = GaitParameters(steps=3, yaw_per_step=0.1)
    return build_gait_plan(plan_footsteps(params), PreviewController(0.01, 0.25))


def test_swing_ankle_pdf_also_writes_png(plan, tmp_path):
    out = plot_swing_ankle(plan, tmp_path / "sub" / "fig.pdf")
    assert out == tmp_path / "sub" / "fig.pdf"
    assert out.read_bytes()[:5] == b"%PDF-"
    assert (tmp_path / "sub" / "fig.png").read_bytes()[:8] == PNG


def test_com_zmp_png_only(plan, tmp_path):
    png = plot_com_zmp(plan, tmp_path / "only.png")
    assert png.read_bytes()[:8] == PNG and png.stat().st_size > 20_000
    assert not (tmp_path / "only.pdf").exists()
    if "matplotlib.pyplot" in sys.modules:
        assert sys.modules["matplotlib.pyplot"].get_fignums() == []


def test_bad_suffix(plan, tmp_path):
    with pytest.raises(ParameterError) as info:
        plot_swing_ankle(plan, tmp_path / "fig.jpeg")
    assert info.value.field == "path"
