"""Plots of a trajectory: the source paper's set (its figures 8-15) and a few more.

matplotlib is imported only when a plot is made, and figures are drawn with the Agg canvas
directly (no pyplot, no display needed, safe in threads). Every time plot marks the stage
events with dashed vertical lines. Output is PNG unless `fmt` asks for "svg" or "pdf".

Each ``plot_*`` function takes trajectory data (a :class:`~mslv.Result`, a
:class:`~mslv.Trajectory`, a mapping of column name -> array, or a trajectory CSV path) and
returns a ``matplotlib.figure.Figure``; :func:`plot_all` writes them all to files.
"""

from __future__ import annotations

import csv
import os
import threading
import weakref
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

__all__ = ["plot_all", "load_events_csv", "PLOTS", "plot_overview", "plot_ground_track", "plot_loss_budget"]

Event = Tuple[float, str, float]  # (t_s, label, alt_m)

_FORMATS = ("png", "svg", "pdf")


# ---- data -------------------------------------------------------------------------------------
def load_events_csv(path: "os.PathLike[str] | str") -> List[Event]:
    """(t_s, name, alt_m) of each flight event of an events CSV written by mslv-run / ``mslv run``
    (the dropped bodies' impact rows at its end are not the vehicle's: see :func:`load_drops_csv`)."""
    out: List[Event] = []
    with open(path, newline="", encoding="utf-8") as f:
        for row in csv.DictReader(f):
            if row.get("trigger") != "drop_impact":
                out.append((float(row["t_s"]), row["name"], float(row["alt_m"])))
    return out


def load_drops_csv(path: "os.PathLike[str] | str") -> List["Drop"]:
    """(name, lat_deg, lon_deg) of the dropped bodies' impact rows of an events CSV."""
    out: List[Drop] = []
    with open(path, newline="", encoding="utf-8") as f:
        for row in csv.DictReader(f):
            if row.get("trigger") == "drop_impact" and row.get("lat_deg") and row.get("lon_deg"):
                name = row["name"][len("impact "):] if row["name"].startswith("impact ") else row["name"]
                out.append((name, float(row["lat_deg"]), float(row["lon_deg"])))
    return out


def _data(source: Any, events: Optional[Sequence[Any]] = None) -> Tuple[Mapping[str, np.ndarray], List[Event]]:
    from .result import Result, Trajectory
    evs: List[Event] = []
    if isinstance(source, Result):
        cols: Mapping[str, np.ndarray] = source.trajectory
        if events is None:
            evs = [(e.t_s, e.name, e.alt_m) for e in source.events]
    elif isinstance(source, (str, os.PathLike)):
        cols = Trajectory.from_csv(source)
        sibling = os.path.join(os.path.dirname(os.fspath(source)), "events.csv")
        if events is None and os.path.exists(sibling):
            evs = load_events_csv(sibling)
    elif isinstance(source, Mapping):
        cols = source
    else:
        raise TypeError(f"cannot plot {type(source).__name__}: give a Result, a Trajectory, a mapping or a CSV path")
    if events is not None:
        for e in events:
            if hasattr(e, "t_s"):
                evs.append((e.t_s, e.name, e.alt_m))
            else:
                evs.append((float(e[0]), str(e[1]), float(e[2]) if len(e) > 2 else float("nan")))
    if not evs and "event" in cols:  # fall back to the trajectory's event rows
        ev = np.asarray(cols["event"])
        t = np.asarray(cols["t_s"])
        alt = np.asarray(cols["alt_m"])
        seen = set()
        for i in np.flatnonzero(ev > 0):
            k = int(ev[i])
            if k not in seen:
                seen.add(k)
                evs.append((float(t[i]), f"event {k}", float(alt[i])))
    evs.sort(key=lambda e: e[0])  # numbered in time order on every plot (a stable sort keeps ties)
    return cols, evs


Drop = Tuple[str, float, float]  # (name, lat_deg, lon_deg) of a dropped body's impact


def _drops(source: Any) -> List[Drop]:
    """The impact points of the dropped bodies: from a Result's summary, or from events.csv
    beside a trajectory CSV; none for other sources (or when the falls were not flown)."""
    summary: Any = None
    from .result import Result
    if isinstance(source, Result):
        summary = source.summary
    elif isinstance(source, (str, os.PathLike)):
        sibling = os.path.join(os.path.dirname(os.fspath(source)), "events.csv")
        return load_drops_csv(sibling) if os.path.exists(sibling) else []
    out: List[Drop] = []
    for d in (summary or {}).get("drops", []) or []:
        if d.get("impacted") and d.get("lat_deg") is not None and d.get("lon_deg") is not None:
            out.append((str(d["name"]), float(d["lat_deg"]), float(d["lon_deg"])))
    return out


# ---- drawing helpers -----------------------------------------------------------------------------
def _figure(nrows: int = 1, ncols: int = 1, size: Tuple[float, float] = (8.0, 5.0)) -> Tuple[Any, Any]:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, squeeze=False)
    return fig, axes


#: gid of the event numbers and names placed on a plot (the tests look their boxes up by it)
EVENT_LABEL_GID = "mslv-event-label"
_LABEL_STYLE = dict(fontsize=7, color="0.2", gid=EVENT_LABEL_GID,
                    bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="0.6", linewidth=0.5))

# Labels are placed once the figure is laid out (their sizes and the axes' final places are known
# only then): the drawing functions queue them here and _finish() hands them to a placer.
_PENDING: "weakref.WeakKeyDictionary[Any, List[Tuple[str, Any]]]" = weakref.WeakKeyDictionary()


def _mark_events_time(ax: Any, events: Sequence[Event], label: bool = True) -> None:
    """Dashed lines at the event times and, in a band kept free above the data, each event's
    number (the key beside the plot names them). Events closer than a label's width share one."""
    ymin, ymax = ax.get_ylim()
    if label:  # a band for the numbers above the data
        ymax = ymax + 0.12 * (ymax - ymin)
    for t, _, _ in events:
        ax.axvline(t, color="0.45", linestyle="--", linewidth=0.8, zorder=0)
    ax.set_ylim(ymin, ymax)
    if label:
        _PENDING.setdefault(ax, []).append(("time", [(n, t) for n, (t, _, _) in enumerate(events, start=1)]))


def _mark_events_at(ax: Any, events: Sequence[Event], x: np.ndarray, y: np.ndarray, t: np.ndarray) -> None:
    """Marks events as numbered points on a plot that is not against time (at the row of the
    event's time); the numbers are placed where they cover neither each other nor the curves."""
    items = []
    for n, (t_ev, _, _) in enumerate(events, start=1):
        i = min(int(np.searchsorted(t, t_ev)), len(t) - 1)  # the first row at the event (before-row)
        if np.isfinite(x[i]) and np.isfinite(y[i]):
            ax.plot([x[i]], [y[i]], marker="o", markersize=4, color="C3", linestyle="none", zorder=3)
            items.append((float(x[i]), float(y[i]), str(n), {}))
    _PENDING.setdefault(ax, []).append(("points", items))


def _label_points(ax: Any, items: Sequence[Tuple[float, float, str, Dict[str, Any]]]) -> None:
    """Queues free-standing labels of points (e.g. the dropped bodies' names) for placement."""
    _PENDING.setdefault(ax, []).append(("points", list(items)))


def _overlaps(box: Any, others: Sequence[Any]) -> int:
    return sum(1 for o in others if box.overlaps(o))


def _label(ax: Any, text: str, xy: Tuple[float, float], offset: Tuple[float, float], **kw: Any) -> Any:
    """An annotation of `ax` that is not one of its children (the placer draws it)."""
    from matplotlib.text import Annotation
    style = dict(_LABEL_STYLE)
    style.update(kw)
    label = Annotation(text, xy, xytext=offset, textcoords="offset points", **style)
    label.axes = ax
    label.set_figure(ax.figure)
    label.set_in_layout(False)
    label.set_clip_on(False)
    return label


def _place_time_numbers(ax: Any, numbered: Sequence[Tuple[int, float]], renderer: Any, placed: List[Any]) -> List[Any]:
    """The numbers of the events along the top of a time plot: events within a label's width of
    each other share one ('4,5', '4-6'); a label still touching its left neighbour drops a line."""
    x0, x1 = ax.get_xlim()
    inside = sorted((t, n) for n, t in numbered if x0 <= t <= x1)
    if not inside:
        return []
    to_px = ax.transData.transform
    y_top = ax.get_ylim()[1]
    width = _label(ax, "00", (x0, 1.0), (0, 0)).get_window_extent(renderer).width
    frame = ax.get_window_extent(renderer)
    groups: List[List[Tuple[float, int]]] = []
    for t, n in inside:  # greedy: an event within a label's width of its group's first joins it
        px = to_px((t, y_top))[0]
        if groups and px - to_px((groups[-1][0][0], y_top))[0] < width * (1.0 + 0.45 * len(groups[-1])):
            groups[-1].append((t, n))
        else:
            groups.append([(t, n)])
    out = []
    for g in groups:
        ns = sorted(n for _, n in g)
        if len(ns) > 2 and ns == list(range(ns[0], ns[-1] + 1)):
            text = f"{ns[0]}-{ns[-1]}"
        else:
            text = ",".join(map(str, ns))
        xm = float(np.mean([t for t, _ in g]))
        label = _label(ax, text, (xm, 1.0), (0, -3), xycoords=("data", "axes fraction"), ha="center", va="top")
        box = label.get_window_extent(renderer)
        # an event at either end of the axis: the label slides inside the frame
        shift_px = max(frame.x0 + 1.0 - box.x0, 0.0) - max(box.x1 - (frame.x1 - 1.0), 0.0)
        dx = shift_px * 72.0 / ax.figure.dpi
        if shift_px:
            label.xyann = (dx, -3)
            box = label.get_window_extent(renderer)
        if _overlaps(box, placed):
            label.xyann = (dx, -3 - 1.3 * box.height * 72.0 / ax.figure.dpi)
            box = label.get_window_extent(renderer)
        placed.append(box)
        out.append(label)
    return out


def _curve_points_px(ax: Any) -> np.ndarray:
    """Display coordinates of the points of the curves drawn in `ax` (the data labels must not cover)."""
    pts = []
    for line in ax.get_lines():
        xy = np.column_stack([np.asarray(line.get_xdata(), dtype=float), np.asarray(line.get_ydata(), dtype=float)])
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        if len(xy) >= 2 and line.get_linestyle() not in ("--", "None", "none", " ", ""):
            # densify so a label cannot sit across a segment between two rows
            d = np.diff(xy, axis=0)
            fine = [xy[:-1] + f * d for f in np.linspace(0.0, 1.0, 6, endpoint=False)]
            xy = np.vstack(fine + [xy[-1:]])
        pts.append(xy)
    if not pts:
        return np.zeros((0, 2))
    return ax.transData.transform(np.vstack(pts))


_OFFSETS = [(r * np.cos(a), r * np.sin(a)) for r in (7, 13, 22, 34, 48, 64)
            for a in np.radians([45, 135, -45, -135, 90, -90, 0, 180])]


def _place_point_labels(ax: Any, items: Sequence[Tuple[float, float, str, Dict[str, Any]]], renderer: Any,
                        placed: List[Any]) -> List[Any]:
    """Each label at the first of a ring of offsets around its point where it covers no placed
    label, no curve and stays inside the axes; with a leader line when it had to go far."""
    curve = _curve_points_px(ax)
    frame = ax.get_window_extent(renderer)
    x0, x1 = sorted(ax.get_xlim())
    y0, y1 = sorted(ax.get_ylim())
    out = []
    for x, y, text, style in items:
        if not (x0 <= x <= x1 and y0 <= y <= y1):
            continue
        label = _label(ax, text, (x, y), (7, 7), ha="center", va="center", **style)
        best, best_cost = (7.0, 7.0), None
        for dx, dy in _OFFSETS:
            label.xyann = (dx, dy)
            box = label.get_window_extent(renderer)
            inside = frame.x0 <= box.x0 and box.x1 <= frame.x1 and frame.y0 <= box.y0 and box.y1 <= frame.y1
            on_curve = int(np.count_nonzero((curve[:, 0] >= box.x0) & (curve[:, 0] <= box.x1) &
                                            (curve[:, 1] >= box.y0) & (curve[:, 1] <= box.y1))) if len(curve) else 0
            cost = (0 if inside else 1000) + 100 * _overlaps(box, placed) + on_curve
            if best_cost is None or cost < best_cost:
                best, best_cost = (dx, dy), cost
            if cost == 0:
                break
        label.xyann = best
        if np.hypot(*best) > 14:
            out.append(_label(ax, "", (x, y), best, arrowprops=dict(arrowstyle="-", color="0.55", linewidth=0.5,
                                                                    shrinkA=0, shrinkB=2)))
        placed.append(label.get_window_extent(renderer))
        out.append(label)
    return out


_PLACER: Any = None
_PLACER_LOCK = threading.Lock()


def _placer_class() -> Any:
    """The artist class that places and draws the queued labels when its figure is drawn: after
    the layout, in the same draw (placing them beforehand would need a second layout pass).
    Made once, on first use (matplotlib is imported only when plotting), under a lock."""
    global _PLACER
    with _PLACER_LOCK:
        if _PLACER is None:
            from matplotlib.artist import Artist

            class LabelPlacer(Artist):
                def __init__(self, jobs: List[Tuple[Any, List[Tuple[str, Any]]]]) -> None:
                    super().__init__()
                    self.jobs = jobs
                    self.labels: List[Any] = []  # the annotations of the last draw
                    self.set_zorder(10)
                    self.set_in_layout(False)

                def draw(self, renderer: Any) -> None:
                    self.labels = []
                    for ax, jobs in self.jobs:
                        placed: List[Any] = []
                        for kind, payload in jobs:
                            place = _place_time_numbers if kind == "time" else _place_point_labels
                            self.labels.extend(place(ax, payload, renderer, placed))
                    for label in self.labels:
                        label.draw(renderer)

            _PLACER = LabelPlacer
        return _PLACER


def _finish(fig: Any) -> Any:
    """Hands the queued labels of the figure's axes to a placer drawn with the figure."""
    queued = [(ax, _PENDING.pop(ax)) for ax in fig.axes if ax in _PENDING]
    if queued:
        fig.add_artist(_placer_class()(queued))
    return fig


def placed_labels(fig: Any) -> List[Any]:
    """The event and impact labels placed on `fig` by its last draw (to inspect or restyle)."""
    cls = _placer_class()
    return [label for a in fig.artists if isinstance(a, cls) for label in a.labels if label.get_text()]


def _event_key(fig: Any, events: Sequence[Event]) -> None:
    """The key of the event numbers, outside the axes on the right: number, time, name."""
    if not events:
        return
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], linestyle="none") for _ in events]
    labels = [f"{n:>2}  {t:8.1f} s  {name}" for n, (t, name, _) in enumerate(events, start=1)]
    fig.legend(handles, labels, loc="outside right upper", title="events", fontsize=7, title_fontsize=8,
               handlelength=0, handletextpad=0, frameon=False, alignment="left", prop={"family": "monospace", "size": 7})


def _time_plot(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], series: Sequence[Tuple[str, float, str]],
               ylabel: str, title: str, label_events: bool = True, until_s: Optional[float] = None) -> None:
    t = np.asarray(cols["t_s"])
    keep = slice(None) if until_s is None else slice(0, int(np.searchsorted(t, until_s, side="right")))
    for name, scale, legend in series:
        ax.plot(t[keep], np.asarray(cols[name])[keep] * scale, label=legend, linewidth=1.4)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.set_xlim(t[0], t[-1] if until_s is None else min(until_s, t[-1]))
    if len(series) > 1:
        ax.legend(fontsize=8, loc="lower right")
    _mark_events_time(ax, events, label_events)


def _atmospheric_end_s(cols: Mapping[str, np.ndarray], fraction: float = 1e-3) -> Optional[float]:
    """The time after which the dynamic pressure stays below `fraction` of its maximum (plus 5 %
    of that span), for the plots that mean something only in the air; None if it never drops."""
    if "q_Pa" not in cols:  # recorded without it (output.columns): the whole flight
        return None
    t = np.asarray(cols["t_s"])
    q = np.asarray(cols["q_Pa"])
    if len(q) == 0 or not np.any(q > 0):
        return None
    above = np.flatnonzero(q > fraction * np.max(q))
    last = int(above[-1])
    if last >= len(t) - 1:
        return None
    return float(t[last] + 0.05 * (t[last] - t[0]))


# ---- the plots ---------------------------------------------------------------------------------
def _simple(col: str, scale: float, ylabel: str, title: str, atmospheric: bool = False) -> Callable[..., Any]:
    """A column against time; `atmospheric`: only while the air matters (see _atmospheric_end_s)."""
    def draw(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True) -> None:
        until = _atmospheric_end_s(cols) if atmospheric else None
        shown = title if until is None else f"{title} (in the atmosphere)"
        _time_plot(ax, cols, events, [(col, scale, col)], ylabel, shown, label_events, until)
    return draw


def _speed(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True) -> None:
    _time_plot(ax, cols, events, [("speed_m_s", 1e-3, "Earth-relative"), ("inertial_speed_m_s", 1e-3, "inertial")],
               "speed [km/s]", "Speed", label_events)


def _against_altitude(column: str, scale: float, ylabel: str, title: str, color: str,
                      atmospheric: bool = False) -> Callable[..., None]:
    """A quantity plotted against altitude [km], events marked as numbered points (the paper's
    figs. 14-15); `atmospheric`: the altitude axis ends where the quantity has died away."""
    def draw(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True) -> None:
        alt = np.asarray(cols["alt_m"]) * 1e-3
        y = np.asarray(cols[column]) * scale
        ax.plot(alt, y, linewidth=1.4, color=color)
        ax.set_xlabel("altitude [km]")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        if atmospheric and len(y) and np.nanmax(np.abs(y)) > 0:
            above = np.flatnonzero(np.abs(y) > 5e-3 * np.nanmax(np.abs(y)))
            top = float(np.nanmax(alt[: above[-1] + 1]))
            ax.set_xlim(min(0.0, float(np.nanmin(alt))), 1.08 * top)
            ax.set_title(f"{title} (where drag exceeds 0.5 % of its maximum)")
        y0, y1 = ax.get_ylim()
        ax.set_ylim(y0, y1 + 0.1 * (y1 - y0))  # room for the numbers above the curve
        if label_events:
            _mark_events_at(ax, events, alt, y, np.asarray(cols["t_s"]))
    return draw


def _wrapped(lon: np.ndarray, lat: np.ndarray, centre_deg: float = 0.0) -> Tuple[np.ndarray, np.ndarray]:
    """Longitudes wrapped to [centre - 180, centre + 180) and a NaN inserted where the line
    crosses the edge of that range."""
    lon = (np.asarray(lon, dtype=float) - centre_deg + 180.0) % 360.0 - 180.0 + centre_deg
    lat = np.asarray(lat, dtype=float)
    jumps = np.flatnonzero(np.abs(np.diff(lon)) > 180.0)
    if jumps.size:
        lon = np.insert(lon, jumps + 1, np.nan)
        lat = np.insert(lat, jumps + 1, np.nan)
    return lon, lat


def _centre_lon(lon: np.ndarray) -> float:
    """The middle of the shortest arc of longitude [deg] that holds all the points: the circle
    minus its widest empty gap (a track across the date line is centred near 180, not 0)."""
    x = np.sort((np.asarray(lon, dtype=float)[np.isfinite(lon)] + 180.0) % 360.0 - 180.0)
    if len(x) == 0:
        return 0.0
    gaps = np.diff(np.concatenate([x, [x[0] + 360.0]]))
    g = int(np.argmax(gaps))  # the widest gap runs from x[g] to x[g + 1] (around the circle)
    start = x[(g + 1) % len(x)]
    span = 360.0 - gaps[g]
    return float((start + 0.5 * span + 180.0) % 360.0 - 180.0)


_COASTLINES: Optional[List[np.ndarray]] = None


def coastlines() -> List[np.ndarray]:
    """Natural Earth's 1:110 million coastlines (public domain), shipped with the package: a
    list of (n, 2) arrays of longitude, latitude [deg] (data/maps/coastline_110m.json, made by
    scripts/make-coastline.py)."""
    global _COASTLINES
    if _COASTLINES is None:
        import json
        from . import data_path
        path = data_path("maps", "coastline_110m.json")
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        scale = float(doc["scale"])
        _COASTLINES = [np.asarray(line, dtype=float).reshape(-1, 2) / scale for line in doc["lines"]]
    return _COASTLINES


def _map_view(lon: np.ndarray, lat: np.ndarray) -> Tuple[float, float, float, float, float]:
    """Limits (lon0, lon1, lat0, lat1) [deg] of a map of the points (longitudes unwrapped around
    their centre, see _centre_lon), padded, at least 12 deg across and not a sliver, and its
    aspect scale k = cos(mid-latitude): an equirectangular map in true proportion there. Points
    across more than 150 deg of longitude get the whole world."""
    lon_lo, lon_hi = float(np.nanmin(lon)), float(np.nanmax(lon))
    lat_lo, lat_hi = float(np.nanmin(lat)), float(np.nanmax(lat))
    if lon_hi - lon_lo > 150.0:
        c = 0.5 * (lon_lo + lon_hi)
        return c - 180.0, c + 180.0, -90.0, 90.0, 1.0
    c_lat = 0.5 * (lat_lo + lat_hi)
    k = max(float(np.cos(np.radians(c_lat))), 0.2)
    half_w = max(0.5 * (lon_hi - lon_lo), 6.0) * 1.15  # deg of longitude
    half_h = max(0.5 * (lat_hi - lat_lo), 6.0 * k) * 1.15  # deg of latitude
    half_h = max(half_h, 0.55 * half_w * k)  # at least 0.55 as high as wide, in km
    half_w = max(half_w, half_h / k / 1.8)  # at most 1.8 times as high as wide
    c_lon = 0.5 * (lon_lo + lon_hi)
    y0, y1 = c_lat - half_h, c_lat + half_h
    if y0 < -90.0:  # slide the window back onto the globe
        y0, y1 = -90.0, min(y1 - 90.0 - y0, 90.0)
    if y1 > 90.0:
        y0, y1 = max(y0 - (y1 - 90.0), -90.0), 90.0
    return c_lon - half_w, c_lon + half_w, y0, y1, k


def _ground_track(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True,
                  drops: Sequence[Drop] = ()) -> None:
    centre = _centre_lon(np.concatenate([np.asarray(cols["lon_deg"], dtype=float), [d[2] for d in drops]]))

    def unwrap(x: Any) -> np.ndarray:  # longitudes into [centre - 180, centre + 180)
        return (np.asarray(x, dtype=float) - centre + 180.0) % 360.0 - 180.0 + centre
    lon_p, lat_p = _wrapped(cols["lon_deg"], cols["lat_deg"], centre)
    lon, lat = lon_p[np.isfinite(lon_p)], lat_p[np.isfinite(lat_p)]
    drops = [(name, dlat, float(unwrap(dlon))) for name, dlat, dlon in drops]
    x0, x1, y0, y1, k = _map_view(np.concatenate([lon, [d[2] for d in drops]]),
                                  np.concatenate([lat, [d[1] for d in drops]]))
    from matplotlib.collections import LineCollection
    from matplotlib.ticker import FuncFormatter
    shores = [line + np.array([shift, 0.0]) for shift in (-360.0, 0.0, 360.0) for line in coastlines()
              if np.max(line[:, 0]) + shift >= x0 and np.min(line[:, 0]) + shift <= x1]
    ax.add_collection(LineCollection(shores, colors="0.45", linewidths=0.7, zorder=1, gid="mslv-coastline"))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{(v + 180.0) % 360.0 - 180.0:g}"))
    ax.set_facecolor("#eef4fa")
    ax.plot(lon_p, lat_p, linewidth=1.8, color="C0", zorder=2, label="ground track")
    ax.plot([lon[0]], [lat[0]], marker="^", color="k", markersize=7, linestyle="none", label="launch", zorder=4)
    ax.plot([lon[-1]], [lat[-1]], marker="o", color="C0", markersize=6, linestyle="none", label="end", zorder=4)
    if drops:
        ax.plot([d[2] for d in drops], [d[1] for d in drops], marker="x", color="C3", markersize=7, linestyle="none",
                label="impact of a dropped body", zorder=4)
        _label_points(ax, [(dlon, dlat, name, {"color": "C3"}) for name, dlat, dlon in drops])
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect(1.0 / k, adjustable="box")
    if label_events:
        lon_rows = unwrap(cols["lon_deg"])  # one per row, as t_s
        _mark_events_at(ax, events, lon_rows, np.asarray(cols["lat_deg"], dtype=float), np.asarray(cols["t_s"]))
    ax.set_xlabel("longitude [deg]")
    ax.set_ylabel("latitude [deg]")
    ax.set_title("Ground track (coastlines: Natural Earth 1:110m)")
    ax.grid(True, alpha=0.3, zorder=0)
    ax.legend(fontsize=8, loc="lower left")


LOSS_COLUMNS = (("loss_gravity_m_s", "gravity"), ("loss_drag_m_s", "drag"), ("loss_steering_m_s", "steering"),
                ("loss_back_pressure_m_s", "back-pressure"))


def loss_budget_per_stage(cols: Mapping[str, np.ndarray]) -> Dict[int, Dict[str, float]]:
    """Per attached stage: the increase of each loss integral and of the ideal delta-v [m/s]
    over the rows flown with that stage (coasts count for the stage attached)."""
    stage = np.asarray(cols["stage"]).astype(int)
    out: Dict[int, Dict[str, float]] = {}
    for k in sorted(set(stage.tolist())):
        idx = np.flatnonzero(stage == k)
        i0, i1 = idx[0], idx[-1]
        d = {label: float(cols[c][i1] - cols[c][i0]) for c, label in LOSS_COLUMNS}
        d["ideal"] = float(cols["ideal_delta_v_m_s"][i1] - cols["ideal_delta_v_m_s"][i0])
        out[k] = d
    return out


def _loss_budget(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True) -> None:
    budget = loss_budget_per_stage(cols)
    stages = list(budget)
    x = np.arange(len(stages))
    bottom = np.zeros(len(stages))
    for i, (_, label) in enumerate(LOSS_COLUMNS):
        vals = np.array([budget[s][label] for s in stages])
        ax.bar(x - 0.2, vals, width=0.4, bottom=bottom, label=f"{label} loss", color=f"C{i + 1}")
        bottom += vals
    ideal = np.array([budget[s]["ideal"] for s in stages])
    ax.bar(x + 0.2, ideal, width=0.4, label="ideal delta-v", color="C0", alpha=0.6)
    for xi, tot, idl in zip(x, bottom, ideal):
        ax.annotate(f"{tot:.0f}", (xi - 0.2, tot), ha="center", va="bottom", fontsize=8)
        ax.annotate(f"{idl:.0f}", (xi + 0.2, idl), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(x)
    ax.set_xticklabels([f"stage {s}" for s in stages])
    ax.set_ylabel("delta-v [m/s]")
    ax.set_title("Loss budget per stage")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="best")


#: name -> (draw function, title). Time plots first, in the paper's order where it has them.
PLOTS: Dict[str, Callable[..., Any]] = {
    "thrust": _simple("thrust_N", 1e-3, "thrust [kN]", "Thrust vs time"),
    "altitude": _simple("alt_m", 1e-3, "altitude [km]", "Altitude vs time"),
    "downrange": _simple("downrange_m", 1e-3, "downrange [km]", "Range vs time"),
    "speed": _speed,
    "flight_path_angle": _simple("gamma_deg", 1.0, "flight-path angle [deg]", "Flight-path angle vs time"),
    "mach": _simple("mach", 1.0, "Mach number [-]", "Mach number vs time", atmospheric=True),
    "dynamic_pressure": _simple("q_Pa", 1e-3, "dynamic pressure [kPa]", "Dynamic pressure", atmospheric=True),
    "drag_vs_altitude": _against_altitude("drag_N", 1e-3, "drag [kN]", "Drag vs altitude", "C1", atmospheric=True),
    "gravity_vs_altitude": _against_altitude("gravity_m_s2", 1.0, "radial gravity [m/s$^2$]", "Gravity vs altitude", "C2"),
    "mass": _simple("mass_kg", 1.0, "mass [kg]", "Mass vs time"),
    "angle_of_attack": _simple("alpha_deg", 1.0, "angle of attack [deg]", "Angle of attack vs time"),
    "axial_load": _simple("axial_accel_g", 1.0, "axial load factor [g$_0$]", "Axial g-load vs time"),
    "ground_track": _ground_track,
    "loss_budget": _loss_budget,
}

_OVERVIEW = ("altitude", "speed", "flight_path_angle", "thrust", "mass", "dynamic_pressure", "angle_of_attack",
             "axial_load", "downrange")


def figure(name: str, source: Any, events: Optional[Sequence[Any]] = None,
           drops: Optional[Sequence[Drop]] = None) -> Any:
    """One plot by name (a key of :data:`PLOTS`, or "overview") as a matplotlib Figure.

    Events are numbered in time order, the same on every plot, and named in a key on the right.
    `drops`, (name, lat_deg, lon_deg) of dropped bodies' impacts for the ground track, default
    those of `source` (a Result, or the impact rows of events.csv beside a trajectory CSV).
    """
    if name == "overview":
        return plot_overview(source, events)
    if name not in PLOTS:
        raise ValueError(f"unknown plot {name!r} (known: overview, {', '.join(PLOTS)})")
    cols, evs = _data(source, events)
    if name == "ground_track":
        fig, axes = _figure(size=(10.5, 6.5))
        _ground_track(axes[0][0], cols, evs, drops=_drops(source) if drops is None else drops)
    else:
        fig, axes = _figure(size=(10.5, 5.0))
        PLOTS[name](axes[0][0], cols, evs)
    if name != "loss_budget":
        _event_key(fig, evs)
    return _finish(fig)


def plot_overview(source: Any, events: Optional[Sequence[Any]] = None, title: Optional[str] = None) -> Any:
    """A one-page 3 x 3 overview (altitude, speed, gamma, thrust, mass, q, alpha, g-load, range),
    events numbered on every plot and named in one key."""
    cols, evs = _data(source, events)
    fig, axes = _figure(3, 3, size=(17.0, 11.0))
    for ax, name in zip(axes.flat, _OVERVIEW):
        PLOTS[name](ax, cols, evs)
    _event_key(fig, evs)
    fig.suptitle(title or "Trajectory overview (dashed lines and numbers: the events in the key)")
    return _finish(fig)


def plot_ground_track(source: Any, events: Optional[Sequence[Any]] = None) -> Any:
    """Longitude/latitude of the ground track."""
    return figure("ground_track", source, events)


def plot_loss_budget(source: Any) -> Any:
    """Stacked gravity/drag/steering/back-pressure losses per stage beside the ideal delta-v."""
    return figure("loss_budget", source)


def _save(fig: Any, directory: str, name: str, fmt: str, dpi: int = 110) -> str:
    """Writes `fig` as directory/name.fmt all or nothing (_atomic.write_atomic): an
    interrupted plot never looks finished."""
    from ._atomic import write_atomic
    path = os.path.join(directory, f"{name}.{fmt}")
    write_atomic(path, lambda p: fig.savefig(p, format=fmt, dpi=dpi))
    return path


def plot_all(source: Any, directory: "os.PathLike[str] | str", fmt: str = "png",
             events: Optional[Sequence[Any]] = None, dpi: int = 110,
             progress: Optional[Callable[[int, int, str], None]] = None,
             drops: Optional[Sequence[Drop]] = None) -> List[str]:
    """Writes every plot of :data:`PLOTS` plus ``overview`` into `directory` as NAME.FMT.

    Parameters
    ----------
    source : Result, Trajectory, mapping or str
        The trajectory (a CSV path picks up events.csv beside it for the event markers).
    directory : path
        Created if missing.
    fmt : {"png", "svg", "pdf"}
    events : sequence, optional
        EventRecords or (t_s, name[, alt_m]) tuples; default: those of `source`.
    progress : callable, optional
        Called as ``progress(i, n, name)`` before plot `i` (1-based) of `n` is drawn.
    drops : sequence, optional
        (name, lat_deg, lon_deg) of dropped bodies' impacts for the ground track; default: those
        of `source` (a Result's summary, or the impact rows of events.csv beside a trajectory CSV).

    Returns
    -------
    list of str
        The files written. A plot whose columns the trajectory does not have (recorded with
        ``output.columns``) is left out.
    """
    if fmt not in _FORMATS:
        raise ValueError(f"unknown plot format {fmt!r} (allowed: {', '.join(_FORMATS)})")
    cols, evs = _data(source, events)
    ev_tuples = list(evs)
    drops = _drops(source) if drops is None else drops
    d = os.fspath(directory)
    os.makedirs(d, exist_ok=True)
    paths = []
    names = ["overview", *PLOTS]
    for i, name in enumerate(names, start=1):
        if progress is not None:
            progress(i, len(names), name)
        try:
            fig = figure(name, cols, ev_tuples, drops=drops)
        except KeyError:  # a trajectory recorded with output.columns lacks this plot's columns
            continue
        paths.append(_save(fig, d, name, fmt, dpi))
    return paths


# ---- Monte Carlo campaigns ------------------------------------------------------------------

_CAMPAIGN_HISTOGRAMS = [("perigee_alt_m", 1e-3, "perigee altitude [km]"), ("apogee_alt_m", 1e-3, "apogee altitude [km]"),
                        ("inclination_deg", 1.0, "inclination [deg]"), ("mass_kg", 1.0, "final mass [kg]"),
                        ("max_q_Pa", 1e-3, "max dynamic pressure [kPa]"), ("max_axial_accel_g", 1.0, "max axial load [g]")]


def plot_campaign(records: Any, directory: "os.PathLike[str] | str", fmt: str = "png", nominal: Any = None,
                  ellipses: Any = None) -> List[str]:
    """Campaign plots into `directory`: ``campaign_histograms`` (injection orbit, final mass,
    loads, with mean and +-3 sigma lines), ``campaign_injection`` (perigee against apogee) and,
    when bodies were dropped, ``campaign_drop_zones`` (impact points with their 3-sigma ellipses
    from :func:`mslv.campaign.drop_ellipses`, over the nominal ground track of `nominal`)."""
    if fmt not in _FORMATS:
        raise ValueError(f"unknown plot format {fmt!r} (allowed: {', '.join(_FORMATS)})")
    d = os.fspath(directory)
    os.makedirs(d, exist_ok=True)
    ok = records[records["error"] == ""] if "error" in records else records
    paths = []
    fig, axes = _figure(2, 3, (12.0, 6.5))
    for ax, (col, scale, label) in zip(axes.flat, _CAMPAIGN_HISTOGRAMS):
        v = ok[col].to_numpy(dtype=float) * scale if col in ok else np.array([])
        v = v[np.isfinite(v)]
        if len(v) == 0:
            ax.set_visible(False)
            continue
        ax.hist(v, bins=min(60, max(10, int(np.sqrt(len(v))))), color="tab:blue", alpha=0.8)
        mean, sd = v.mean(), v.std(ddof=1) if len(v) > 1 else 0.0
        for x, style in ((mean, "-"), (mean - 3 * sd, "--"), (mean + 3 * sd, "--")):
            ax.axvline(x, color="k", linestyle=style, linewidth=1)
        ax.set_xlabel(label)
        ax.set_ylabel("runs")
        ax.set_title(f"mean {mean:.4g}, sigma {sd:.3g}", fontsize=9)
    fig.suptitle(f"Monte Carlo: {len(ok)} runs flown of {len(records)}")
    paths.append(_save(fig, d, "campaign_histograms", fmt))

    if "perigee_alt_m" in ok and "apogee_alt_m" in ok:
        fig, axes = _figure(1, 1, (6.5, 5.5))
        ax = axes[0, 0]
        colours = {"orbit": "tab:blue", "suborbital": "tab:red"}
        for status, group in ok.groupby("status"):
            ax.scatter(group["perigee_alt_m"] / 1e3, group["apogee_alt_m"] / 1e3, s=4,
                       color=colours.get(status, "tab:gray"), label=f"{status} ({len(group)})")
        ax.set_xlabel("perigee altitude [km]")
        ax.set_ylabel("apogee altitude [km]")
        ax.set_title("Injection dispersion")
        ax.legend(loc="best", fontsize=8)
        paths.append(_save(fig, d, "campaign_injection", fmt))

    bodies = [c[5:-len("].lat_deg")] for c in records.columns if c.startswith("drop[") and c.endswith("].lat_deg")]
    if bodies:
        fig, axes = _figure(1, 1, (9.0, 6.0))
        ax = axes[0, 0]
        if nominal is not None:
            cols, _ = _data(nominal)
            ax.plot((np.asarray(cols["lon_deg"]) + 180.0) % 360.0 - 180.0, cols["lat_deg"], color="k", linewidth=1,
                    label="nominal ground track")
        for i, b in enumerate(bodies):
            colour = f"C{i % 10}"
            ax.scatter(ok[f"drop[{b}].lon_deg"], ok[f"drop[{b}].lat_deg"], s=3, color=colour, alpha=0.6, label=b)
            if ellipses is not None and b in getattr(ellipses, "index", []):
                e = ellipses.loc[b]
                th = np.linspace(0.0, 2.0 * np.pi, 200)
                az = np.radians(e["azimuth_deg"])
                major_en = np.array([np.sin(az), np.cos(az)])
                minor_en = np.array([np.cos(az), -np.sin(az)])
                pts = (np.outer(major_en, np.cos(th)) * e["semi_major_km"] + np.outer(minor_en, np.sin(th)) * e["semi_minor_km"])
                lat0 = np.radians(e["lat_deg"])
                km_per_deg = 6378.137 * np.pi / 180.0
                ax.plot(e["lon_deg"] + pts[0] / (km_per_deg * np.cos(lat0)), e["lat_deg"] + pts[1] / km_per_deg,
                        color=colour, linewidth=1.5)
                ax.annotate(f"{b}: 3σ {e['semi_major_km']:.1f} x {e['semi_minor_km']:.1f} km",
                            (e["lon_deg"], e["lat_deg"]), xytext=(6, 6), textcoords="offset points", fontsize=8,
                            color=colour)
        ax.set_xlabel("longitude [deg]")
        ax.set_ylabel("latitude [deg]")
        ax.set_title("Drop zones (3-sigma ellipses)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(loc="best", fontsize=8)
        paths.append(_save(fig, d, "campaign_drop_zones", fmt))
    return paths
