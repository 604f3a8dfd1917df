"""KML and GeoJSON of the ground track: the coordinates are the trajectory's, the events and
impacts are where the flight put them, the date line splits the path, files are whole."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import mslv
from mslv import export

KML = "{http://www.opengis.net/kml/2.2}"


@pytest.fixture(scope="module")
def vega():
    return mslv.simulate(mslv.data_path("missions", "vega.toml"))


def test_geojson_holds_the_rows_events_and_impacts(tmp_path, vega):
    path = mslv.write_geojson(vega, tmp_path / "t.geojson")
    doc = json.loads(open(path).read())
    assert doc["type"] == "FeatureCollection" and doc["name"] == "vega"
    track, *rest = doc["features"]
    assert track["geometry"]["type"] == "MultiLineString"
    pieces = [np.asarray(p) for p in track["geometry"]["coordinates"]]
    assert len(pieces) == 2  # VEGA's coast crosses the date line once (at 80 N)
    for a, b in zip(pieces[:-1], pieces[1:]):  # the crossing point ends one piece and starts the next
        assert abs(a[-1, 0]) == 180.0 and b[0, 0] == -a[-1, 0] and np.all(a[-1, 1:] == b[0, 1:])
    rows = [p[(1 if k else 0):(len(p) - 1 if k < len(pieces) - 1 else len(p))] for k, p in enumerate(pieces)]
    coords = np.vstack(rows)
    t = vega.trajectory
    assert len(coords) == t.rows
    lon = (t["lon_deg"] + 180.0) % 360.0 - 180.0
    np.testing.assert_allclose(coords[:, 0], lon, atol=6e-8)
    np.testing.assert_allclose(coords[:, 1], t["lat_deg"], atol=6e-8)
    np.testing.assert_allclose(coords[:, 2], t["alt_m"], atol=6e-3)
    events = [f for f in rest if f["properties"]["kind"] == "event"]
    impacts = [f for f in rest if f["properties"]["kind"] == "impact"]
    assert [e["properties"]["name"] for e in events] == [e.name for e in vega.events]
    assert [e["properties"]["number"] for e in events] == list(range(1, len(vega.events) + 1))
    for f, e in zip(events, vega.events):  # the event records' own position, not the row lookup
        lon_e, lat_e, alt_e = f["geometry"]["coordinates"]
        wrapped = (e.lon_deg + 180.0) % 360.0 - 180.0  # the record's longitude is continuous along the flight
        assert lat_e == pytest.approx(e.lat_deg, abs=1e-6) and lon_e == pytest.approx(wrapped, abs=1e-6)
        assert alt_e == pytest.approx(e.alt_m, abs=0.01)
        assert f["properties"]["t_s"] == e.t_s
    drops = {d["name"]: d for d in vega.summary["drops"] if d["impacted"]}
    assert {f["properties"]["name"] for f in impacts} == set(drops) and len(drops) == 4
    for f in impacts:
        d = drops[f["properties"]["name"]]
        assert f["geometry"]["coordinates"][:2] == pytest.approx([d["lon_deg"], d["lat_deg"]], abs=1e-7)


def test_kml_is_valid_xml_with_the_path_and_its_shadow(tmp_path, vega):
    path = mslv.write_kml(vega, tmp_path / "t.kml")
    root = ET.parse(path).getroot()
    assert root.tag == KML + "kml"
    doc = root.find(KML + "Document")
    marks = {pm.findtext(KML + "name"): pm for pm in doc.iter(KML + "Placemark")}
    for name, mode, n_values in (("flight path", "absolute", 3), ("ground track", "clampToGround", 2)):
        lines = marks[name].findall(f"{KML}MultiGeometry/{KML}LineString")
        assert lines and all(ls.findtext(KML + "altitudeMode") == mode for ls in lines)
        pts = [tuple(map(float, c.split(","))) for ls in lines for c in ls.findtext(KML + "coordinates").split()]
        pts = [p for p in pts if abs(p[0]) != 180.0]  # the interpolated date-line crossing
        assert len(pts) == vega.trajectory.rows and all(len(p) == n_values for p in pts)
        if n_values == 3:
            np.testing.assert_allclose([p[2] for p in pts], vega.trajectory["alt_m"], atol=6e-3)
    names = [pm.findtext(KML + "name") for pm in doc.find(KML + "Folder").iter(KML + "Placemark")]
    assert names == [f"{k} {e.name}" for k, e in enumerate(vega.events, start=1)]
    assert "impacts of dropped bodies" in [f.findtext(KML + "name") for f in doc.iter(KML + "Folder")]


def test_the_date_line_splits_the_path(tmp_path):
    # a track from 170 E eastwards to 170 W (lon_deg as the engine writes it, wrapped to [-180, 180])
    lon = np.array([170.0, 175.0, 179.5, -179.5, -175.0, -170.0])
    lat = np.linspace(0.0, 5.0, 6)
    cols = {"t_s": np.arange(6.0), "lon_deg": lon, "lat_deg": lat, "alt_m": np.linspace(1e5, 2e5, 6)}
    doc = export.geojson(cols)
    pieces = doc["features"][0]["geometry"]["coordinates"]
    assert [len(p) for p in pieces] == [4, 4]
    for p in pieces:
        assert np.all(np.abs(np.diff(np.asarray(p)[:, 0])) < 180.0)
    # the crossing, halfway between 179.5 and 180.5 (= -179.5): both pieces meet there
    assert pieces[0][-1] == pytest.approx([180.0, 0.5 * (lat[2] + lat[3]), 1.5e5], abs=1e-6)
    assert pieces[1][0] == pytest.approx([-180.0, 0.5 * (lat[2] + lat[3]), 1.5e5], abs=1e-6)
    root = ET.parse(mslv.write_kml(cols, tmp_path / "d.kml")).getroot()
    assert len(list(root.iter(KML + "LineString"))) == 4  # two pieces, at altitude and on the ground


def test_a_failed_export_leaves_no_file(tmp_path, monkeypatch, vega):
    # the write fails at its last step (the rename into place): neither the file nor its
    # temporary is left, and an earlier file of that name is untouched
    (tmp_path / "old.kml").write_text("old")

    def refuse(src, dst):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(export.os, "replace", refuse)
    with pytest.raises(OSError, match="No space"):
        mslv.write_kml(vega, tmp_path / "old.kml")
    with pytest.raises(OSError, match="No space"):
        mslv.write_geojson(vega, tmp_path / "x.geojson")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.kml"]
    assert (tmp_path / "old.kml").read_text() == "old"


def test_non_finite_rows_and_lone_points_are_left_out():
    nan = float("nan")
    cols = {"t_s": np.arange(5.0), "lon_deg": np.array([10.0, 10.1, nan, 10.3, 10.4]),
            "lat_deg": np.array([1.0, 1.1, 1.2, 1.3, 1.4]), "alt_m": np.array([0.0, 1.0, 2.0, 3.0, 4.0])}
    doc = export.geojson(cols, events=[(2.0, "at the NaN row", 2.0), (3.0, "fine", 3.0)])
    assert [len(p) for p in doc["features"][0]["geometry"]["coordinates"]] == [4]
    assert [f["properties"]["name"] for f in doc["features"][1:]] == ["fine"]
    json.dumps(doc, allow_nan=False)  # strict JSON
    # a track that ends one row past the date line: that row joins the piece through the crossing
    one = {"t_s": np.arange(3.0), "lon_deg": np.array([179.0, 179.8, -179.9]), "lat_deg": np.zeros(3), "alt_m": np.zeros(3)}
    assert [len(p) for p in export.geojson(one)["features"][0]["geometry"]["coordinates"]] == [3, 2]
    single = {"t_s": np.array([0.0]), "lon_deg": np.array([5.0]), "lat_deg": np.array([5.0]), "alt_m": np.array([0.0])}
    assert export.geojson(single)["features"][0]["geometry"]["coordinates"] == []


def test_names_are_escaped_in_kml(tmp_path):
    cols = {"t_s": np.array([0.0, 1.0]), "lon_deg": np.array([0.0, 0.1]), "lat_deg": np.array([0.0, 0.1]),
            "alt_m": np.array([0.0, 10.0])}
    path = mslv.write_kml(cols, tmp_path / "e.kml", events=[(1.0, "a <b> & c", 10.0)], drops=[("x&y", 0.5, 0.5)])
    root = ET.parse(path).getroot()  # parses: the names were escaped
    names = [pm.findtext(KML + "name") for pm in root.iter(KML + "Placemark")]
    assert "1 a <b> & c" in names and "x&y" in names
