"""Plots write real images: size, not blank, the curves drawn, SVG/PDF on request."""

from __future__ import annotations

import numpy as np
import pytest

import mslv
from mslv import plotting


def _ink(path):
    import matplotlib.image as mpimg
    img = mpimg.imread(str(path))[..., :3]
    return img


def test_every_plot_is_a_real_png(tmp_path, default_result):
    paths = mslv.plot(default_result, tmp_path)
    names = {p.rsplit("/", 1)[-1] for p in paths}
    expected = {"overview", "thrust", "altitude", "downrange", "speed", "flight_path_angle", "mach",
                "dynamic_pressure", "drag_vs_altitude", "gravity_vs_altitude", "mass", "angle_of_attack", "axial_load",
                "ground_track", "loss_budget"}
    assert names == {n + ".png" for n in expected}
    for p in paths:
        data = open(p, "rb").read()
        assert data[:8] == b"\x89PNG\r\n\x1a\n"
        assert len(data) > 15_000, p
        img = _ink(p)
        h, w, _ = img.shape
        assert w >= 800 and h >= 500
        non_white = np.mean(np.any(img < 0.9, axis=2))
        assert 0.01 < non_white < 0.6, (p, non_white)
        # the data line (matplotlib blue C0, orange C1 or green C2) is drawn, not only axes and text
        colored = np.mean((np.max(img, axis=2) - np.min(img, axis=2)) > 0.3)
        assert colored > 0.002, (p, colored)


def test_thrust_plot_shows_the_stage_steps(tmp_path, default_result):
    fig = plotting.figure("thrust", default_result)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "time [s]" and ax.get_ylabel() == "thrust [kN]"
    line = ax.get_lines()[0]
    y = line.get_ydata()
    assert np.max(y) == pytest.approx(np.max(default_result.trajectory["thrust_N"]) / 1e3)
    # dashed event lines at every event time
    vlines = [l for l in ax.get_lines()[1:] if l.get_linestyle() == "--"]
    assert sorted(round(l.get_xdata()[0], 6) for l in vlines) == sorted(round(e.t_s, 6) for e in default_result.events)


def test_loss_budget_per_stage_adds_up(default_result):
    budget = plotting.loss_budget_per_stage(default_result.trajectory)
    assert list(budget) == [1, 2, 3]
    t = default_result.trajectory
    for col, label in plotting.LOSS_COLUMNS:
        # stage segments touch at the separation rows (same time, state continuous), so they add up
        assert sum(b[label] for b in budget.values()) == pytest.approx(t[col][-1] - t[col][0], abs=1e-6)
    assert budget[1]["drag"] > budget[3]["drag"]  # drag is a first-stage loss
    assert budget[1]["ideal"] == pytest.approx(275.0 * 9.80665 * np.log(14240 / 5240), rel=1e-7)


@pytest.mark.parametrize("fmt,magic", [("svg", b"<?xml"), ("pdf", b"%PDF")])
def test_svg_and_pdf(tmp_path, default_result, fmt, magic):
    paths = plotting.plot_all(default_result, tmp_path, fmt=fmt)
    assert len(paths) == 15
    for p in paths:
        data = open(p, "rb").read()
        assert data.startswith(magic) and len(data) > 10_000


def test_unknown_format_and_plot():
    with pytest.raises(ValueError, match="unknown plot format 'bmp'"):
        plotting.plot_all({}, "/tmp/x", fmt="bmp")
    with pytest.raises(ValueError, match="unknown plot 'pie'"):
        plotting.figure("pie", {})
