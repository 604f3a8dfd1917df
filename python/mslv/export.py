"""The ground track and the events for map tools: KML (Google Earth) and GeoJSON (QGIS, web maps).

Each takes what the plots take (a :class:`~mslv.Result`, a :class:`~mslv.Trajectory`, a
mapping of column name -> array, or a trajectory CSV path, which picks up the events and the
impacts from events.csv beside it) and needs the columns ``t_s``, ``lon_deg``, ``lat_deg`` and
``alt_m`` (:func:`has_map_columns`). It holds:

- the flight path: longitude, latitude [deg] and altitude above the surface [m] of every output
  row, split where it crosses the date line, with the crossing point (interpolated) ending one
  piece and starting the next (GeoJSON: a MultiLineString; KML: one LineString per piece, drawn
  at altitude, and its shadow on the ground); rows with a non-finite value are left out;
- one point per event, numbered as on the plots, at the trajectory row of the event;
- one point per dropped body's impact, when the falls were flown (``output.drop_impacts``).

Coordinates are the trajectory's ``lat_deg``/``lon_deg``: geodetic on ``earth.shape = "wgs84"``,
geocentric on a sphere (up to 0.19 deg apart at mid-latitudes; both formats expect geodetic).
Heights are the trajectory's ``alt_m``, above the model's surface; KML reads them as heights
above sea level (``altitudeMode`` absolute). Files are written whole or not at all.
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, Optional, Sequence, Tuple
from xml.sax.saxutils import escape

import numpy as np

from .plotting import Drop, Event, _data, _drops

__all__ = ["geojson", "has_map_columns", "write_geojson", "write_kml"]

MAP_COLUMNS = ("t_s", "lon_deg", "lat_deg", "alt_m")


def has_map_columns(source: Any) -> bool:
    """Whether `source` (a Result, Trajectory or mapping) has the columns of a map and a row."""
    cols = getattr(source, "trajectory", source)
    return all(c in cols for c in MAP_COLUMNS) and len(cols["t_s"]) > 0


def _pieces(cols: Any) -> List[np.ndarray]:
    """(n, 3) arrays of lon, lat, alt of the finite rows, one per piece between date-line
    crossings; each crossing point, interpolated on the segment across the line, ends one piece
    (at +-180) and starts the next (at -+180). Pieces of fewer than two points are dropped."""
    lon = (np.asarray(cols["lon_deg"], dtype=float) + 180.0) % 360.0 - 180.0
    lat = np.asarray(cols["lat_deg"], dtype=float)
    alt = np.asarray(cols["alt_m"], dtype=float)
    pts = np.column_stack([lon, lat, alt])
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) == 0:
        raise ValueError("the trajectory has no finite rows to map")
    pieces: List[List[np.ndarray]] = [[pts[0]]]
    for a, b in zip(pts[:-1], pts[1:]):
        d = b[0] - a[0]
        if abs(d) > 180.0:  # across the date line: unwrap b next to a, cut at the edge
            edge = 180.0 if d < 0 else -180.0
            b_lon = b[0] + (360.0 if d < 0 else -360.0)
            f = (edge - a[0]) / (b_lon - a[0])
            cross = a[1:] + f * (b[1:] - a[1:])
            pieces[-1].append(np.array([edge, *cross]))
            pieces.append([np.array([-edge, *cross])])
        pieces[-1].append(b)
    return [np.array(p) for p in pieces if len(p) >= 2]


def _event_points(cols: Any, events: Sequence[Event]) -> List[Tuple[int, str, float, float, float, float]]:
    """(number, name, t_s, lon, lat, alt) of each event, at its trajectory row."""
    t = np.asarray(cols["t_s"], dtype=float)
    out = []
    for n, (t_ev, name, _) in enumerate(events, start=1):
        i = min(int(np.searchsorted(t, t_ev)), len(t) - 1)
        lon = (float(cols["lon_deg"][i]) + 180.0) % 360.0 - 180.0
        lat, alt = float(cols["lat_deg"][i]), float(cols["alt_m"][i])
        if np.isfinite(lon) and np.isfinite(lat) and np.isfinite(alt):
            out.append((n, name, float(t_ev), lon, lat, alt))
    return out


def _sources(source: Any, events: Optional[Sequence[Any]], drops: Optional[Sequence[Drop]]) -> Tuple[Any, List[Event], List[Drop], str]:
    cols, evs = _data(source, events)
    name = ""
    summary = getattr(source, "summary", None)
    if isinstance(summary, dict):
        name = str(summary.get("mission", ""))
    return cols, list(evs), list(_drops(source) if drops is None else drops), name


def _r(x: float, digits: int) -> float:
    return float(round(x, digits))


def geojson(source: Any, events: Optional[Sequence[Any]] = None, drops: Optional[Sequence[Drop]] = None) -> Dict[str, Any]:
    """The ground track, events and impacts as a GeoJSON FeatureCollection (RFC 7946: longitude,
    latitude [deg], then altitude [m]); coordinates to 1e-7 deg (1 cm) and 1 cm."""
    cols, evs, drops_, name = _sources(source, events, drops)
    t = np.asarray(cols["t_s"], dtype=float)
    track = {"type": "Feature",
             "geometry": {"type": "MultiLineString",
                          "coordinates": [[[_r(a, 7), _r(b, 7), _r(c, 2)] for a, b, c in p] for p in _pieces(cols)]},
             "properties": {"kind": "trajectory", "mission": name, "t_start_s": float(t[0]), "t_end_s": float(t[-1]),
                            "rows": int(len(t))}}
    features: List[Dict[str, Any]] = [track]
    for n, ev_name, t_s, lon, lat, alt in _event_points(cols, evs):
        features.append({"type": "Feature", "geometry": {"type": "Point", "coordinates": [_r(lon, 7), _r(lat, 7), _r(alt, 2)]},
                         "properties": {"kind": "event", "number": n, "name": ev_name, "t_s": t_s, "alt_m": alt}})
    for body, lat, lon in drops_:
        features.append({"type": "Feature", "geometry": {"type": "Point", "coordinates": [_r(lon, 7), _r(lat, 7), 0.0]},
                         "properties": {"kind": "impact", "name": body}})
    return {"type": "FeatureCollection", "name": name or "mslv trajectory", "features": features}


def _write_whole(path: "os.PathLike[str] | str", text: str) -> str:
    """Writes `text` to `path` whole or not at all (_atomic.write_text); returns the path."""
    from ._atomic import write_text
    p = os.fspath(path)
    write_text(p, text)
    return p


def write_geojson(source: Any, path: "os.PathLike[str] | str", events: Optional[Sequence[Any]] = None,
                  drops: Optional[Sequence[Drop]] = None) -> str:
    """Writes :func:`geojson` of `source` to `path` (whole or not at all); returns the path."""
    return _write_whole(path, json.dumps(geojson(source, events, drops), separators=(",", ":"), allow_nan=False) + "\n")


def _coords(p: np.ndarray, alt: bool = True) -> str:
    return " ".join(f"{a:.7f},{b:.7f},{c:.2f}" if alt else f"{a:.7f},{b:.7f}" for a, b, c in p)


def write_kml(source: Any, path: "os.PathLike[str] | str", events: Optional[Sequence[Any]] = None,
              drops: Optional[Sequence[Drop]] = None) -> str:
    """Writes the flight path (at altitude, and its shadow on the ground), the numbered events and
    the impacts as a KML 2.2 document (whole or not at all); returns the path."""
    cols, evs, drops_, name = _sources(source, events, drops)
    title = escape(name or "mslv trajectory")
    out = ['<?xml version="1.0" encoding="UTF-8"?>', '<kml xmlns="http://www.opengis.net/kml/2.2">', "<Document>",
           f"<name>{title}</name>",
           '<Style id="path"><LineStyle><color>ffd28a1f</color><width>3</width></LineStyle></Style>',
           '<Style id="shadow"><LineStyle><color>80404040</color><width>2</width></LineStyle></Style>',
           '<Style id="event"><IconStyle><scale>0.8</scale></IconStyle></Style>',
           '<Style id="impact"><IconStyle><color>ff2828d6</color><scale>1.0</scale></IconStyle></Style>']
    pieces = _pieces(cols)
    for style, mode, label in (("path", "absolute", "flight path"), ("shadow", "clampToGround", "ground track")):
        out.append(f"<Placemark><name>{label}</name><styleUrl>#{style}</styleUrl><MultiGeometry>")
        for p in pieces:
            out.append(f"<LineString><tessellate>1</tessellate><altitudeMode>{mode}</altitudeMode>"
                       f"<coordinates>{_coords(p, mode == 'absolute')}</coordinates></LineString>")
        out.append("</MultiGeometry></Placemark>")
    out.append("<Folder><name>events</name>")
    for n, ev_name, t_s, lon, lat, alt in _event_points(cols, evs):
        out.append(f"<Placemark><name>{n} {escape(ev_name)}</name>"
                   f"<description>t = {t_s:.3f} s, altitude {alt / 1e3:.3f} km</description><styleUrl>#event</styleUrl>"
                   f"<Point><altitudeMode>absolute</altitudeMode><coordinates>{lon:.7f},{lat:.7f},{alt:.2f}</coordinates></Point>"
                   "</Placemark>")
    out.append("</Folder>")
    if drops_:
        out.append("<Folder><name>impacts of dropped bodies</name>")
        for body, lat, lon in drops_:
            out.append(f"<Placemark><name>{escape(body)}</name><styleUrl>#impact</styleUrl>"
                       f"<Point><coordinates>{lon:.7f},{lat:.7f},0</coordinates></Point></Placemark>")
        out.append("</Folder>")
    out += ["</Document>", "</kml>", ""]
    return _write_whole(path, "\n".join(out))
