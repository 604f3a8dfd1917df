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
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

__all__ = ["plot_all", "load_events_csv", "PLOTS", "plot_overview", "plot_ground_track", "plot_loss_budget"]

Event = Tuple[float, str, float]  # (t_s, label, alt_m)

_FORMATS = ("png", "svg", "pdf")


# ---- data -------------------------------------------------------------------------------------
def load_events_csv(path: "os.PathLike[str] | str") -> List[Event]:
    """(t_s, name, alt_m) of each row of an events CSV written by mslv-run / ``mslv run``."""
    out: List[Event] = []
    with open(path, newline="", encoding="utf-8") as f:
        for row in csv.DictReader(f):
            out.append((float(row["t_s"]), row["name"], float(row["alt_m"])))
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
    return cols, evs


def _short(label: str) -> str:
    """'S1 turn end, S1 separation' -> 'S1 separation'; 'jettison fairing' stays."""
    parts = [p.strip() for p in label.split(",")]
    return parts[-1] if len(parts) > 1 else label


# ---- drawing helpers -----------------------------------------------------------------------------
def _figure(nrows: int = 1, ncols: int = 1, size: Tuple[float, float] = (8.0, 5.0)) -> Tuple[Any, Any]:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, squeeze=False)
    return fig, axes


def _mark_events_time(ax: Any, events: Sequence[Event], label: bool = True) -> None:
    ymin, ymax = ax.get_ylim()
    last_t = None
    for t, name, _ in events:
        ax.axvline(t, color="0.45", linestyle="--", linewidth=0.8, zorder=0)
        if label and (last_t is None or t - last_t > 1e-6):
            ax.text(t, ymax, " " + _short(name), rotation=90, va="top", ha="right", fontsize=7, color="0.3")
        last_t = t
    ax.set_ylim(ymin, ymax)


def _mark_events_at(ax: Any, events: Sequence[Event], x: np.ndarray, y: np.ndarray, t: np.ndarray) -> None:
    """Marks events as points on a plot that is not against time: at the row of the event's time."""
    span = max(float(np.nanmax(x) - np.nanmin(x)), 1e-12) if len(x) else 1.0
    last_x, level = None, 0
    for t_ev, name, _ in events:
        i = min(int(np.searchsorted(t, t_ev)), len(t) - 1)  # the first row at the event (before-row)
        ax.plot([x[i]], [y[i]], marker="o", markersize=4, color="C3", zorder=3)
        # stagger the labels of events close together so they do not print over each other
        level = level + 1 if last_x is not None and abs(x[i] - last_x) < 0.08 * span else 0
        last_x = x[i]
        ax.annotate(_short(name), (x[i], y[i]), textcoords="offset points", xytext=(4, 4 + 11 * level),
                    fontsize=7, color="0.3")


def _time_plot(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], series: Sequence[Tuple[str, float, str]],
               ylabel: str, title: str, label_events: bool = True) -> None:
    t = np.asarray(cols["t_s"])
    for name, scale, legend in series:
        ax.plot(t, np.asarray(cols[name]) * scale, label=legend, linewidth=1.4)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.set_xlim(t[0], t[-1])
    if len(series) > 1:
        ax.legend(fontsize=8, loc="best")
    _mark_events_time(ax, events, label_events)


# ---- the plots ---------------------------------------------------------------------------------
def _simple(col: str, scale: float, ylabel: str, title: str) -> Callable[..., Any]:
    def draw(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True) -> None:
        _time_plot(ax, cols, events, [(col, scale, col)], ylabel, title, label_events)
    return draw


def _speed(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True) -> None:
    _time_plot(ax, cols, events, [("speed_m_s", 1e-3, "Earth-relative"), ("inertial_speed_m_s", 1e-3, "inertial")],
               "speed [km/s]", "Speed", label_events)


def _q(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True) -> None:
    _time_plot(ax, cols, events, [("q_Pa", 1e-3, "q")], "dynamic pressure [kPa]", "Dynamic pressure", label_events)


def _against_altitude(column: str, scale: float, ylabel: str, title: str, color: str,
                      events_below_m: float = float("inf")) -> Callable[..., None]:
    """A quantity plotted against altitude [km], events marked as points (the paper's figs. 14-15)."""
    def draw(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True) -> None:
        alt = np.asarray(cols["alt_m"]) * 1e-3
        y = np.asarray(cols[column]) * scale
        ax.plot(alt, y, linewidth=1.4, color=color)
        ax.set_xlabel("altitude [km]")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        if label_events:
            _mark_events_at(ax, [e for e in events if e[2] < events_below_m], alt, y, np.asarray(cols["t_s"]))
    return draw


def _ground_track(ax: Any, cols: Mapping[str, np.ndarray], events: Sequence[Event], label_events: bool = True) -> None:
    lon = (np.asarray(cols["lon_deg"]) + 180.0) % 360.0 - 180.0
    lat = np.asarray(cols["lat_deg"])
    # break the line where it wraps at +-180 deg
    jumps = np.flatnonzero(np.abs(np.diff(lon)) > 180.0)
    lon_p, lat_p = lon.astype(float), lat.astype(float)
    if jumps.size:
        lon_p = np.insert(lon_p, jumps + 1, np.nan)
        lat_p = np.insert(lat_p, jumps + 1, np.nan)
    ax.plot(lon_p, lat_p, linewidth=1.6, color="C0")
    ax.plot([lon[0]], [lat[0]], marker="^", color="k", markersize=7, label="launch")
    ax.plot([lon[-1]], [lat[-1]], marker="o", color="C3", markersize=6, label="end")
    if label_events:
        _mark_events_at(ax, events, lon, lat, np.asarray(cols["t_s"]))
    ax.set_xlabel("longitude [deg]")
    ax.set_ylabel("latitude [deg]")
    ax.set_title("Ground track")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    span_lon = max(np.nanmax(lon) - np.nanmin(lon), 1.0)
    span_lat = max(np.nanmax(lat) - np.nanmin(lat), 1.0)
    pad = 0.1 * max(span_lon, span_lat)
    ax.set_xlim(np.nanmin(lon) - pad, np.nanmax(lon) + pad)
    ax.set_ylim(np.nanmin(lat) - pad - 0.5 * max(0.0, span_lon - span_lat),
                np.nanmax(lat) + pad + 0.5 * max(0.0, span_lon - span_lat))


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
    "mach": _simple("mach", 1.0, "Mach number [-]", "Mach number vs time"),
    "dynamic_pressure": _q,
    "drag_vs_altitude": _against_altitude("drag_N", 1e-3, "drag [kN]", "Drag vs altitude", "C1", events_below_m=150e3),
    "gravity_vs_altitude": _against_altitude("gravity_m_s2", 1.0, "radial gravity [m/s$^2$]", "Gravity vs altitude", "C2"),
    "mass": _simple("mass_kg", 1.0, "mass [kg]", "Mass vs time"),
    "angle_of_attack": _simple("alpha_deg", 1.0, "angle of attack [deg]", "Angle of attack vs time"),
    "axial_load": _simple("axial_accel_g", 1.0, "axial load factor [g$_0$]", "Axial g-load vs time"),
    "ground_track": _ground_track,
    "loss_budget": _loss_budget,
}

_OVERVIEW = ("altitude", "speed", "flight_path_angle", "thrust", "mass", "dynamic_pressure", "angle_of_attack",
             "axial_load", "downrange")


def figure(name: str, source: Any, events: Optional[Sequence[Any]] = None) -> Any:
    """One plot by name (a key of :data:`PLOTS`, or "overview") as a matplotlib Figure."""
    if name == "overview":
        return plot_overview(source, events)
    if name not in PLOTS:
        raise ValueError(f"unknown plot {name!r} (known: overview, {', '.join(PLOTS)})")
    cols, evs = _data(source, events)
    fig, axes = _figure(size=(8.0, 5.0) if name != "ground_track" else (8.0, 6.0))
    PLOTS[name](axes[0][0], cols, evs)
    return fig


def plot_overview(source: Any, events: Optional[Sequence[Any]] = None, title: Optional[str] = None) -> Any:
    """A one-page 3 x 3 overview (altitude, speed, gamma, thrust, mass, q, alpha, g-load, range)."""
    cols, evs = _data(source, events)
    fig, axes = _figure(3, 3, size=(15.0, 11.0))
    for ax, name in zip(axes.flat, _OVERVIEW):
        PLOTS[name](ax, cols, evs, label_events=False)
    fig.suptitle(title or "Trajectory overview (dashed lines: stage events)")
    return fig


def plot_ground_track(source: Any, events: Optional[Sequence[Any]] = None) -> Any:
    """Longitude/latitude of the ground track."""
    return figure("ground_track", source, events)


def plot_loss_budget(source: Any) -> Any:
    """Stacked gravity/drag/steering/back-pressure losses per stage beside the ideal delta-v."""
    return figure("loss_budget", source)


def _save(fig: Any, directory: str, name: str, fmt: str, dpi: int = 110) -> str:
    """Writes `fig` as directory/name.fmt through a temporary renamed when complete: an
    interrupted plot never looks finished."""
    path = os.path.join(directory, f"{name}.{fmt}")
    part = os.path.join(directory, f".{name}.{fmt}.part-{os.getpid()}")
    try:
        fig.savefig(part, format=fmt, dpi=dpi)
        os.replace(part, path)
    finally:
        if os.path.exists(part):
            os.remove(part)
    return path


def plot_all(source: Any, directory: "os.PathLike[str] | str", fmt: str = "png",
             events: Optional[Sequence[Any]] = None, dpi: int = 110) -> List[str]:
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
    d = os.fspath(directory)
    os.makedirs(d, exist_ok=True)
    paths = []
    for name in ["overview", *PLOTS]:
        try:
            fig = figure(name, cols, ev_tuples)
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
