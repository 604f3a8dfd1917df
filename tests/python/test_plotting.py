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


# ---- labels, axis ranges, the map ------------------------------------------------------------
@pytest.fixture(scope="module")
def vega_result():
    return mslv.simulate(mslv.data_path("missions", "vega.toml"))


def _numbers(text):
    """'4' -> {4}; '4,5' -> {4, 5}; '4-6' -> {4, 5, 6}."""
    if "-" in text:
        a, b = text.split("-")
        return set(range(int(a), int(b) + 1))
    return {int(p) for p in text.split(",")}


def _data_px(ax):
    """Display coordinates of the solid curves of `ax` (not the dashed event lines or markers)."""
    pts = []
    for line in ax.get_lines():
        if line.get_linestyle() in ("-",) and len(line.get_xdata()) > 2:
            xy = np.column_stack([line.get_xdata(), line.get_ydata()]).astype(float)
            pts.append(ax.transData.transform(xy[np.all(np.isfinite(xy), axis=1)]))
    return np.vstack(pts) if pts else np.zeros((0, 2))


@pytest.mark.parametrize("mission", ["default", "vega"])
def test_event_labels_overlap_neither_each_other_nor_the_data(mission, default_result, vega_result):
    result = default_result if mission == "default" else vega_result
    n_events = len(result.events)
    for name in ["overview", *plotting.PLOTS]:
        fig = plotting.figure(name, result)
        fig.draw_without_rendering()
        renderer = fig.canvas.get_renderer()
        labels = plotting.placed_labels(fig)
        boxes = [lab.get_window_extent(renderer) for lab in labels]
        for i in range(len(boxes)):
            for j in range(i + 1, len(boxes)):
                assert not boxes[i].overlaps(boxes[j]), (mission, name, labels[i].get_text(), labels[j].get_text())
        for lab, box in zip(labels, boxes):
            pts = _data_px(lab.axes)
            inside = (pts[:, 0] > box.x0) & (pts[:, 0] < box.x1) & (pts[:, 1] > box.y0) & (pts[:, 1] < box.y1)
            assert not inside.any(), (mission, name, lab.get_text(), int(inside.sum()))
            frame = lab.axes.get_window_extent(renderer)
            assert frame.x0 - 1 <= box.x0 and box.x1 <= frame.x1 + 1 and frame.y0 - 1 <= box.y0 and box.y1 <= frame.y1 + 1
        if name == "loss_budget":
            continue
        # every event inside a time plot's range is numbered on it, and the key names them all
        for ax in fig.axes:
            if ax.get_xlabel() != "time [s]":
                continue
            x0, x1 = ax.get_xlim()
            want = {k for k, e in enumerate(result.events, start=1) if x0 <= e.t_s <= x1}
            got = set().union(*[_numbers(lab.get_text()) for lab in labels if lab.axes is ax]) if want else set()
            assert got == want, (mission, name, got, want)
        key = [t.get_text() for t in fig.legends[0].get_texts()]
        assert len(key) == n_events
        for k, (line, e) in enumerate(zip(key, result.events), start=1):
            assert line.split()[0] == str(k) and e.name in line and f"{e.t_s:.1f} s" in line


def test_atmospheric_plots_end_where_the_air_does(vega_result):
    t = vega_result.trajectory["t_s"]
    q = vega_result.trajectory["q_Pa"]
    for name in ("mach", "dynamic_pressure"):
        ax = plotting.figure(name, vega_result).axes[0]
        end = ax.get_xlim()[1]
        assert end < 0.15 * t[-1], (name, end)  # VEGA flies 2974 s; the air matters for about 200 s
        assert np.all(q[t > end] < 1e-3 * q.max())
        assert np.any(q[t < end] > 1e-3 * q.max())
    ax = plotting.figure("drag_vs_altitude", vega_result).axes[0]
    top_km = ax.get_xlim()[1]
    drag = vega_result.trajectory["drag_N"]
    alt = vega_result.trajectory["alt_m"]
    assert 30 < top_km < 150
    assert np.all(drag[alt > top_km * 1e3] < 5e-3 * drag.max())


def test_coastlines_are_natural_earth_110m():
    lines = plotting.coastlines()
    pts = np.vstack(lines)
    assert 100 < len(lines) < 200 and 4000 < len(pts) < 8000
    assert pts[:, 0].min() >= -180 and pts[:, 0].max() <= 180 and pts[:, 1].min() >= -90 and pts[:, 1].max() <= 84
    km_per_deg = 6371.0 * np.pi / 180.0

    def nearest_km(lat, lon):
        d_lat = pts[:, 1] - lat
        d_lon = (pts[:, 0] - lon) * np.cos(np.radians(lat))
        return float(np.min(np.hypot(d_lat, d_lon)) * km_per_deg)
    # shore points from published coordinates: Kourou (the CSG), Cape Canaveral, Cape Town,
    # and the middle of the Atlantic, far from any shore (110m data: within a few tens of km)
    assert nearest_km(5.16, -52.65) < 40
    assert nearest_km(28.39, -80.60) < 40
    assert nearest_km(-33.92, 18.42) < 40
    assert nearest_km(-30.0, -20.0) > 1500


def test_ground_track_map_shows_the_track_and_the_impacts(vega_result, default_result):
    for result in (default_result, vega_result):
        fig = plotting.figure("ground_track", result)
        ax = fig.axes[0]
        assert any(c.get_gid() == "mslv-coastline" for c in ax.collections)
        x0, x1 = ax.get_xlim()
        y0, y1 = ax.get_ylim()
        lon = (result.trajectory["lon_deg"] - x0) % 360.0 + x0  # the map's own longitude range
        lat = result.trajectory["lat_deg"]
        assert x0 <= lon.min() and lon.max() <= x1 and y0 <= lat.min() and lat.max() <= y1
        drops = [d for d in result.summary["drops"] if d["impacted"]]
        assert drops
        for d in drops:
            assert x0 <= (d["lon_deg"] - x0) % 360.0 + x0 <= x1 and y0 <= d["lat_deg"] <= y1
        fig.draw_without_rendering()
        texts = {lab.get_text() for lab in plotting.placed_labels(fig)}
        assert {d["name"] for d in drops} <= texts


def test_plot_all_reports_progress(tmp_path, default_result):
    seen = []
    paths = plotting.plot_all(default_result, tmp_path, progress=lambda i, n, name: seen.append((i, n, name)))
    assert [s[0] for s in seen] == list(range(1, 16)) and {s[1] for s in seen} == {15}
    assert [s[2] for s in seen] == [p.rsplit("/", 1)[-1][:-4] for p in paths]


def test_a_track_across_the_date_line_gets_a_map_of_its_own_size():
    # 170 E eastwards to 170 W at 10-20 N: 20 deg of longitude, not the whole world
    lon = np.concatenate([np.linspace(170.0, 180.0, 20, endpoint=False), np.linspace(-180.0, -170.0, 20)])
    cols = {"t_s": np.arange(40.0), "lon_deg": lon, "lat_deg": np.linspace(10.0, 20.0, 40), "alt_m": np.full(40, 1e5)}
    fig = plotting.figure("ground_track", cols, events=[(5.0, "a", 0.0), (30.0, "b", 0.0)])
    ax = fig.axes[0]
    x0, x1 = ax.get_xlim()
    assert 20.0 < x1 - x0 < 60.0
    assert abs((0.5 * (x0 + x1)) % 360.0 - 180.0) < 5.0  # centred near the date line
    track = ax.get_lines()[0].get_xdata()
    assert np.all(np.abs(np.diff(track[np.isfinite(track)])) < 1.0)  # drawn in one piece
    shores = next(c for c in ax.collections if c.get_gid() == "mslv-coastline")
    assert len(shores.get_segments()) > 0  # Fiji and its neighbours lie here
    fig.draw_without_rendering()
    ticks = [t.get_text() for t in ax.get_xticklabels() if t.get_text()]
    assert all(-180.0 <= float(t.replace("\u2212", "-")) <= 180.0 for t in ticks)


def test_events_are_numbered_in_time_order_whatever_order_they_come_in():
    cols = {"t_s": np.linspace(0.0, 300.0, 301), "alt_m": np.linspace(0.0, 3e5, 301),
            "thrust_N": np.full(301, 1e5)}
    events = [(50.0, "a", 0.0), (50.6, "c", 0.0), (50.3, "b", 0.0), (200.0, "d", 0.0)]
    fig = plotting.figure("thrust", cols, events=events)
    fig.draw_without_rendering()
    texts = [lab.get_text() for lab in plotting.placed_labels(fig)]
    assert set().union(*[_numbers(t) for t in texts]) == {1, 2, 3, 4}
    key = [t.get_text() for t in fig.legends[0].get_texts()]
    assert [k.split()[-1] for k in key] == ["a", "b", "c", "d"]


def test_plots_of_a_trajectory_with_few_columns(tmp_path):
    # output.columns without q_Pa: the Mach plot spans the flight instead of being left out
    m = mslv.load_mission(mslv.data_path("missions", "mslv_default.toml"))
    m.output.columns = ["t_s", "alt_m", "stage", "mach", "speed_m_s"]
    r = mslv.simulate(m)
    names = {p.rsplit("/", 1)[-1] for p in plotting.plot_all(r, tmp_path)}
    assert {"mach.png", "altitude.png"} <= names and "ground_track.png" not in names
    ax = plotting.figure("mach", r).axes[0]
    assert ax.get_xlim()[1] == pytest.approx(r.trajectory["t_s"][-1])


def test_a_plot_whose_write_fails_leaves_nothing_and_keeps_the_previous_file(tmp_path):
    from mslv import plotting

    class HalfWritten:  # a figure whose savefig writes part of the file, then fails
        def savefig(self, path, format=None, dpi=None):
            with open(path, "wb") as f:
                f.write(b"\x89PNG half")
            raise OSError("No space left on device")

    with pytest.raises(OSError, match="No space"):
        plotting._save(HalfWritten(), str(tmp_path), "altitude", "png")
    assert list(tmp_path.iterdir()) == []  # neither the plot nor a temporary
    (tmp_path / "altitude.png").write_bytes(b"the previous plot")
    with pytest.raises(OSError):
        plotting._save(HalfWritten(), str(tmp_path), "altitude", "png")
    assert [p.name for p in tmp_path.iterdir()] == ["altitude.png"]
    assert (tmp_path / "altitude.png").read_bytes() == b"the previous plot"
