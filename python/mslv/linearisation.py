"""The equations of motion linearised along a flight: A(t) = df/dx and B(t) = df/du at chosen
times, exact (automatic differentiation of the right-hand side the integrator flies), with
their eigenvalues. docs/linearisation.md has the definitions and the caveats.

>>> lin = mslv.linearise("mission.toml", times=[20.0, 60.0])
>>> lin.A.shape, lin.B.shape            # (2, 14, 14), (2, 14, 3): axes time, row, column
>>> lin.A[0, lin.index("gamma_rad"), lin.index("speed_m_s")]
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core
from .design import STATE_NAMES

__all__ = ["INPUT_NAMES", "FLIGHT_STATE", "IMU_SENSORS", "DEFAULT_SCALES", "GramianReport", "LinearAnalysis", "Linearisation",
           "linear_analysis", "linearise"]

#: The inputs u, the columns of B.
INPUT_NAMES = ("alpha_rad", "beta_rad", "throttle")
#: The first seven state variables, the ones that feed back (the rest are running integrals).
FLIGHT_STATE = STATE_NAMES[:7]


@dataclass
class Linearisation:
    """A(t), B(t) and what they were taken about, one entry per time (axis 0).

    Attributes
    ----------
    t_s : (n,) times [s]
    A : (n, 14, 14) df/dx with the command held (rows and columns :data:`mslv.STATE_NAMES`)
    B : (n, 14, 3) df/du, u = alpha [rad], beta [rad], throttle [-] (:data:`INPUT_NAMES`)
    A_closed : (n, 14, 14) df/dx with the phase's steering law feeding back (NaN where
        ``closed_loop`` is False: Python or sampled steering)
    x, xdot : (n, 14) the state and its rate; u : (n, 3) the command realised there
    phase_index, stage_index : (n,) 0-based; mode : "attitude" or "hold" (vertical rise)
    """

    t_s: np.ndarray
    A: np.ndarray
    B: np.ndarray
    A_closed: np.ndarray
    x: np.ndarray
    xdot: np.ndarray
    u: np.ndarray
    phase_index: np.ndarray
    stage_index: np.ndarray
    mode: List[str]
    closed_loop: np.ndarray
    #: an IMU's output, the specific force in body axes [m/s^2] (n, 3), and its Jacobians:
    #: C_imu = dy/dx (n, 3, 14) with the command held, D_imu = dy/du (n, 3, 3), C_imu_closed
    specific_force_body_mps2: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    C_imu: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 14)))
    D_imu: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 3)))
    C_imu_closed: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 14)))
    phase_names: List[str] = field(default_factory=list)
    #: (t_s, name) of the flight's events up to the last time (the linear model does not cross them)
    events: List[tuple] = field(default_factory=list)
    state_names: Sequence[str] = STATE_NAMES
    input_names: Sequence[str] = INPUT_NAMES

    def index(self, name: str) -> int:
        """Row/column of a state variable (``"gamma_rad"``) or of an input (``"throttle"``)."""
        if name in self.state_names:
            return list(self.state_names).index(name)
        if name in self.input_names:
            return list(self.input_names).index(name)
        raise KeyError(f"unknown state or input {name!r} (states: {', '.join(self.state_names)}; "
                       f"inputs: {', '.join(self.input_names)})")

    def eigenvalues(self, closed_loop: bool = False) -> np.ndarray:
        """(n, 7) eigenvalues [1/s] of the flight-state block (r .. m) of A (or A_closed) at each
        time, sorted by real part, largest first. The running integrals add only zeros. Frozen-time
        eigenvalues of a time-varying system do not decide its stability: docs/linearisation.md."""
        mats = (self.A_closed if closed_loop else self.A)[:, :7, :7]
        out = np.full((len(self.t_s), 7), np.nan, dtype=complex)
        for k, a in enumerate(mats):
            if np.all(np.isfinite(a)):
                ev = np.linalg.eigvals(a)
                out[k] = ev[np.argsort(-ev.real, kind="stable")]
        return out

    def to_npz(self, path: "Union[str, os.PathLike[str]]") -> str:
        """Writes every array, with the state and input names, to a NumPy .npz file (whole or not
        at all); returns its path. ``np.load(path)`` reads it back."""
        from ._atomic import write_atomic
        p = os.fspath(path)

        def write(part: str) -> None:
            with open(part, "wb") as f:  # a file object: savez would append ".npz" to a name
                np.savez(f, t_s=self.t_s, A=self.A, B=self.B, A_closed=self.A_closed, x=self.x, xdot=self.xdot,
                         u=self.u, phase_index=self.phase_index, stage_index=self.stage_index,
                         mode=np.asarray(self.mode), closed_loop=self.closed_loop,
                         phase_names=np.asarray(self.phase_names),
                         specific_force_body_mps2=self.specific_force_body_mps2, C_imu=self.C_imu, D_imu=self.D_imu,
                         C_imu_closed=self.C_imu_closed,
                         state_names=np.asarray(self.state_names), input_names=np.asarray(self.input_names))
        write_atomic(p, write)
        return p

    def __len__(self) -> int:
        return len(self.t_s)

    def __repr__(self) -> str:
        span = f"{self.t_s[0]:.3f}-{self.t_s[-1]:.3f} s" if len(self.t_s) else "empty"
        return f"Linearisation({len(self.t_s)} times, {span})"


def _mission(source: Any) -> "_core.Mission":
    from .result import Result
    if isinstance(source, Result):
        return source.mission
    if isinstance(source, _core.Mission):
        return source
    if isinstance(source, (str, os.PathLike)):
        from . import load_mission
        return load_mission(source)
    if isinstance(source, dict):
        from . import mission_from_dict
        return mission_from_dict(source)
    raise TypeError(f"cannot linearise {type(source).__name__}: give a Mission, a Result, a mission dict or a file path")


def linearise(source: Any, times: Optional[Sequence[float]] = None, *, steering: Any = None) -> Linearisation:
    """A(t), B(t) and A_closed(t) of the flight of `source` at `times`.

    Parameters
    ----------
    source : Mission, Result, mission dict or mission file path
        The flight (a Result: the mission it flew, flown again).
    times : sequence of float, optional
        Times [s] >= 0, in any order: the result holds them sorted, each once. Default: the
        output rows' times, event rows left out (the mission is then flown once more to find
        them). A time at an event gives the segment after it; times after the flight ended are
        left out.
    steering : callable, optional
        A Python steering function for ``law = "external"`` phases (A_closed is then NaN there).
    """
    mission = _mission(source)
    if times is None:
        probe = _core.Simulation(mission, steering) if steering is not None else _core.Simulation(mission)
        probe.run()
        names = probe.trajectory_names
        t_rows = probe.trajectory_column("t_s") if "t_s" in names else np.zeros(0)
        if len(t_rows) == 0:
            raise ValueError("linearise: give times (the mission records no trajectory rows to take them from)")
        keep = probe.trajectory_column("event") == 0 if "event" in names else np.ones(len(t_rows), bool)
        times = np.unique(t_rows[keep])
    order = np.unique(np.asarray(list(times), dtype=float))
    if not np.all(np.isfinite(order)):
        raise ValueError("linearise: times must be finite numbers")
    if len(order) and order[0] < 0.0:
        raise ValueError(f"linearise: times must be >= 0 (the launch), got {order[0]}")
    sim = _core.Simulation(mission, steering) if steering is not None else _core.Simulation(mission)
    rows: List[Dict[str, Any]] = []
    for t in order:
        if t > sim.time_s and not sim.finished:
            sim.advance_to(float(t))
        if sim.time_s < t:  # the flight ended before t
            break
        rows.append(sim.linearise())
    n = len(rows)

    def stack(key: str, shape: tuple) -> np.ndarray:
        return np.asarray([r[key] for r in rows], dtype=float).reshape((n, *shape))
    phases = [p.name for p in mission.flight.phases]
    return Linearisation(
        t_s=stack("t_s", ()), A=stack("A", (14, 14)), B=stack("B", (14, 3)), A_closed=stack("A_closed", (14, 14)),
        x=stack("x", (14,)), xdot=stack("xdot", (14,)), u=stack("u", (3,)),
        phase_index=np.asarray([r["phase_index"] for r in rows], dtype=int),
        stage_index=np.asarray([r["stage_index"] for r in rows], dtype=int),
        mode=[str(r["mode"]) for r in rows], closed_loop=np.asarray([bool(r["closed_loop"]) for r in rows]),
        specific_force_body_mps2=stack("specific_force_body_mps2", (3,)), C_imu=stack("C_imu", (3, 14)),
        D_imu=stack("D_imu", (3, 3)), C_imu_closed=stack("C_imu_closed", (3, 14)),
        phase_names=phases, events=[(float(e.t_s), str(e.name)) for e in sim.events])


# ---- state-transition matrix and Gramians ---------------------------------------------------

#: Default scales of the flight state and the inputs for the Gramians (what counts as "one unit"
#: of each, so that ranks and condition numbers compare like with like): 1 km, 1 mrad (about
#: 6 km on the ground), 10 m/s, 1 mrad, 10 kg; 1 deg of alpha and beta, 0.1 of throttle.
DEFAULT_SCALES: Dict[str, float] = {
    "r_m": 1000.0, "lon_rad": 1e-3, "lat_rad": 1e-3, "speed_m_s": 10.0, "gamma_rad": 1e-3, "chi_rad": 1e-3,
    "mass_kg": 10.0, "alpha_rad": float(np.radians(1.0)), "beta_rad": float(np.radians(1.0)), "throttle": 0.1,
    "imu_mps2": 0.01,
}
#: Sensor names besides the state variables: an IMU's specific force, one body axis or all three.
IMU_SENSORS = {"imu": (0, 1, 2), "imu_x": (0,), "imu_y": (1,), "imu_z": (2,)}


@dataclass
class GramianReport:
    """Singular values (largest first), numerical rank, condition number and weakest direction
    (unit vector over :data:`FLIGHT_STATE`, in scaled units) of a Gramian."""

    gramian: np.ndarray
    singular_values: np.ndarray
    rank: int
    condition: float
    weakest_direction: np.ndarray

    @staticmethod
    def of(w: np.ndarray, rank_tol: float) -> "GramianReport":
        w = 0.5 * (w + w.T)
        u, s, _ = np.linalg.svd(w)
        rank = int(np.sum(s > rank_tol * s[0])) if s[0] > 0 else 0
        cond = float(s[0] / s[-1]) if s[-1] > 0 else float("inf")
        return GramianReport(w, s, rank, cond, u[:, -1])


@dataclass
class LinearAnalysis:
    """The linear model of the flight over a window [t0, t1] inside one segment.

    ``Phi[k]`` = Phi(t_s[k], t0) is the state-transition matrix of the 7 flight-state variables
    (r .. m; the running integrals do not feed back), from dPhi/dt = A(t) Phi, Phi(t0) = I, in SI
    units. The Gramians are in scaled units (``scales``): controllability
    W_c = int Phi(t1, tau) B B^T Phi(t1, tau)^T dtau over the chosen inputs, observability
    W_o = int Phi(tau, t0)^T C^T C Phi(tau, t0) dtau over the chosen sensors.
    """

    t_s: np.ndarray
    Phi: np.ndarray
    linearisation: Linearisation
    inputs: List[str]
    sensors: List[str]
    closed_loop: bool
    scales: Dict[str, float]
    controllability: GramianReport
    observability: GramianReport
    state_names: Sequence[str] = FLIGHT_STATE

    def __repr__(self) -> str:
        return (f"LinearAnalysis({self.t_s[0]:.3f}-{self.t_s[-1]:.3f} s, controllability rank "
                f"{self.controllability.rank}/7 with {', '.join(self.inputs)}, observability rank "
                f"{self.observability.rank}/7 from {', '.join(self.sensors)})")


def _check_names(inputs: Sequence[str], sensors: Sequence[str]) -> None:
    """ValueError naming an unknown input or sensor, or an empty list of either."""
    if not inputs:
        raise ValueError(f"linear_analysis: need at least one input (of {', '.join(INPUT_NAMES)})")
    if not sensors:
        raise ValueError(f"linear_analysis: need at least one sensor (of {', '.join(FLIGHT_STATE)}, {', '.join(IMU_SENSORS)})")
    for name in inputs:
        if name not in INPUT_NAMES:
            raise ValueError(f"linear_analysis: unknown input {name!r} (inputs: {', '.join(INPUT_NAMES)})")
    for name in sensors:
        if name not in FLIGHT_STATE and name not in IMU_SENSORS:
            raise ValueError(f"linear_analysis: unknown sensor {name!r} (measurable: {', '.join(FLIGHT_STATE)}, "
                             f"{', '.join(IMU_SENSORS)})")


def linear_analysis(source: Any, t0_s: float, t1_s: float, *, dt_s: float = 0.5,
                    inputs: Sequence[str] = INPUT_NAMES, sensors: Sequence[str] = ("r_m", "speed_m_s"),
                    closed_loop: bool = False, scales: Optional[Mapping[str, float]] = None,
                    rank_tol: float = 1e-10, steering: Any = None) -> LinearAnalysis:
    """State-transition matrix and Gramians of the flight of `source` over [t0_s, t1_s].

    The window must lie inside one segment (no event in its interior: the linear model does not
    cross a staging or a phase switch). Phi is integrated by the classical Runge-Kutta method on
    steps of at most `dt_s` with A at the step ends and middles, taken on the nominal; the
    Gramians by Simpson's rule on the same steps. `inputs`: columns of B (names of
    :data:`INPUT_NAMES`); `sensors`: the state variables measured (names of
    :data:`FLIGHT_STATE`, e.g. ("r_m", "speed_m_s") for altitude and speed, all six of position
    and velocity for GNSS; ``"imu"``, or ``"imu_x"`` ... ``"imu_z"``, for an accelerometer's
    specific force in body axes, whose output matrix varies along the flight). `closed_loop`:
    use A_closed (the phase's law feeding back).
    """
    if not (np.isfinite(t0_s) and np.isfinite(t1_s) and t1_s > t0_s):
        raise ValueError(f"linear_analysis: need t0_s < t1_s (got {t0_s}, {t1_s})")
    if not (dt_s > 0 and np.isfinite(dt_s)):
        raise ValueError(f"linear_analysis: dt_s must be a positive number of seconds (got {dt_s})")
    _check_names(inputs, sensors)
    sc = dict(DEFAULT_SCALES)
    sc.update(scales or {})
    steps = 2 * int(np.ceil((t1_s - t0_s) / dt_s / 2.0))  # even, for Simpson's rule
    h = (t1_s - t0_s) / steps
    nodes = t0_s + 0.5 * h * np.arange(2 * steps + 1)  # step ends and middles
    lin = linearise(source, nodes, steering=steering)
    if len(lin) != len(nodes):
        raise ValueError(f"linear_analysis: the flight ended at {lin.t_s[-1] if len(lin) else 0:.3f} s, before t1_s = {t1_s}")
    inside = [(t, name) for t, name in lin.events if t0_s < t <= t1_s]
    if inside:
        t, name = inside[0]
        k = int(np.searchsorted(lin.t_s, t))
        raise ValueError(f"linear_analysis: the window [{t0_s}, {t1_s}] s crosses the event '{name}' at {t:.3f} s "
                         f"(phase '{lin.phase_names[lin.phase_index[max(k - 1, 0)]]}' -> "
                         f"'{lin.phase_names[lin.phase_index[min(k, len(lin) - 1)]]}'); "
                         "choose a window inside one segment (ending before the event)")
    A_all = (lin.A_closed if closed_loop else lin.A)[:, :7, :7]
    if not np.all(np.isfinite(A_all)):
        raise ValueError("linear_analysis: closed_loop=True needs a steering law that can be differentiated "
                         "(not Python or sampled steering) over the window")
    dx = np.array([sc[n] for n in FLIGHT_STATE])
    du = np.array([sc[n] for n in inputs])
    cols = [INPUT_NAMES.index(n) for n in inputs]
    # scaled: x~ = x / dx, u~ = u / du, y~ = y / dy (a state sensor's unit: its state's scale; an
    # accelerometer's: scales["imu_mps2"])
    At = A_all / dx[:, None] * dx[None, :]
    Bt = lin.B[:, :7, :][:, :, cols] / dx[None, :, None] * du[None, None, :]
    C_imu = (lin.C_imu_closed if closed_loop else lin.C_imu)[:, :, :7] / sc["imu_mps2"] * dx[None, None, :]
    c_rows = []
    for name in sensors:
        if name in IMU_SENSORS:
            c_rows += [C_imu[:, a, :] for a in IMU_SENSORS[name]]
        else:
            e = np.zeros((len(nodes), 7))
            e[:, FLIGHT_STATE.index(name)] = 1.0
            c_rows.append(e)
    Ct_all = np.stack(c_rows, axis=1)  # (nodes, sensors, 7)
    Phi = np.empty((steps + 1, 7, 7))  # scaled Phi at the step ends
    Phi[0] = np.eye(7)
    for k in range(steps):
        a0, am, a1 = At[2 * k], At[2 * k + 1], At[2 * k + 2]
        p = Phi[k]
        k1 = a0 @ p
        k2 = am @ (p + 0.5 * h * k1)
        k3 = am @ (p + 0.5 * h * k2)
        k4 = a1 @ (p + h * k3)
        Phi[k + 1] = p + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    # Simpson on the step ends: weights h/3 (1, 4, 2, 4, ..., 4, 1)
    w = np.full(steps + 1, 2.0)
    w[1::2] = 4.0
    w[0] = w[-1] = 1.0
    w *= h / 3.0
    Bn = Bt[0::2]
    inv = np.linalg.inv(Phi)
    Wc_inner = sum(w[k] * inv[k] @ Bn[k] @ Bn[k].T @ inv[k].T for k in range(steps + 1))
    Wc = Phi[-1] @ Wc_inner @ Phi[-1].T
    Cn = Ct_all[0::2]
    Wo = sum(w[k] * Phi[k].T @ Cn[k].T @ Cn[k] @ Phi[k] for k in range(steps + 1))
    Phi_si = Phi * dx[None, :, None] / dx[None, None, :]  # back to SI: Phi = D Phi~ D^-1
    return LinearAnalysis(t_s=nodes[0::2], Phi=Phi_si, linearisation=lin, inputs=list(inputs), sensors=list(sensors),
                          closed_loop=closed_loop, scales=sc, controllability=GramianReport.of(Wc, rank_tol),
                          observability=GramianReport.of(Wo, rank_tol))


# ---- the linear model against the nonlinear one ---------------------------------------------------

#: Mission fields whose change is a change of one initial state variable (the mass: the payload's),
#: (key path, mission-file units per state unit)
_INITIAL_STATE_KEY = {"r_m": ("launch.altitude_m", 1.0), "lon_rad": ("launch.longitude_deg", float(np.degrees(1.0))),
                      "lat_rad": ("launch.latitude_deg", float(np.degrees(1.0))), "speed_m_s": ("launch.speed_m_s", 1.0),
                      "gamma_rad": ("launch.flight_path_angle_deg", float(np.degrees(1.0))),
                      "chi_rad": ("launch.azimuth_deg", float(np.degrees(1.0))), "mass_kg": ("vehicle.payload_mass_kg", 1.0)}


@dataclass
class LinearityReport:
    """How well Phi predicts the nonlinear flight. ``error[i, j, k]``: for a change of initial
    state variable ``variables[j]`` by ``sizes[i]`` of its scale, the relative error
    |dx_nl - Phi dx0| / |dx_nl| at ``t_s[k]`` (norms in scaled units), where dx_nl is the
    difference of two nonlinear flights and Phi dx0 the linear prediction."""

    sizes: np.ndarray
    variables: List[str]
    t_s: np.ndarray
    error: np.ndarray
    scales: Dict[str, float]

    def plot(self, path: "Union[str, os.PathLike[str]]") -> str:
        """Relative error against time for each size (worst variable), and against size at the
        window's end for each variable: a PNG (or SVG/PDF by the extension)."""
        from .plotting import _figure, _save
        fig, axes = _figure(1, 2, (11.0, 4.5))
        ax = axes[0][0]
        for i, s in enumerate(self.sizes):
            ax.semilogy(self.t_s[1:], np.nanmax(self.error[i, :, 1:], axis=0), label=f"{s:g} x scale")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("relative error of the linear prediction (worst variable)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        ax = axes[0][1]
        for j, name in enumerate(self.variables):
            ax.loglog(self.sizes, self.error[:, j, -1], marker="o", label=name)
        ax.set_xlabel("initial change [scales]")
        ax.set_ylabel(f"relative error at t = {self.t_s[-1]:.1f} s")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.suptitle("Linear against nonlinear model: the state-transition matrix's prediction")
        d, name = os.path.split(os.fspath(path))
        stem, ext = os.path.splitext(name)
        return _save(fig, d or ".", stem, (ext[1:] or "png"))


def compare_with_nonlinear(source: Any, t1_s: float, *, sizes: Sequence[float] = (1e-3, 1e-2, 1e-1, 1.0),
                           variables: Sequence[str] = FLIGHT_STATE, dt_s: float = 0.5,
                           scales: Optional[Mapping[str, float]] = None) -> LinearityReport:
    """Flies the mission with each initial state variable changed by each size (times its scale)
    and compares the change at every step end up to `t1_s` with Phi(t, 0) dx0 (closed loop: the
    phase's law keeps steering in both). The initial state is set through the launch fields
    (altitude, longitude, latitude, speed, flight-path angle, azimuth) and the payload mass, so the
    flight's first segment must start the window: a first phase that is not a vertical rise (an
    air launch), and no event before `t1_s`."""
    mission = _mission(source)
    sc = dict(DEFAULT_SCALES)
    sc.update(scales or {})
    la = linear_analysis(mission, 0.0, t1_s, dt_s=dt_s, closed_loop=True, scales=sc)
    if la.linearisation.mode[0] == "hold":
        raise ValueError("compare_with_nonlinear: the first phase is a vertical rise (gamma and chi held): "
                         "start the flight in a steered phase (an air launch)")
    times = la.t_s

    def fly(m: "_core.Mission") -> np.ndarray:
        sim = _core.Simulation(m)
        out = [np.asarray(sim.state.to_numpy())[:7]]
        for t in times[1:]:
            sim.advance_to(float(t))
            out.append(np.asarray(sim.state.to_numpy())[:7])
        return np.asarray(out)
    nominal = fly(mission)
    d = np.array([sc[n] for n in FLIGHT_STATE])
    err = np.full((len(sizes), len(variables), len(times)), np.nan)
    from . import get_parameter, set_parameter
    for j, name in enumerate(variables):
        if name not in FLIGHT_STATE:
            raise ValueError(f"compare_with_nonlinear: unknown variable {name!r} (of {', '.join(FLIGHT_STATE)})")
        for i, size in enumerate(sizes):
            m = mission.copy()
            key, per_unit = _INITIAL_STATE_KEY[name]
            set_parameter(m, key, get_parameter(m, key) + float(size) * sc[name] * per_unit)
            dx_nl = fly(m) - nominal
            dx0 = dx_nl[0]  # the initial change as the engine set it up
            pred = np.einsum("kab,b->ka", la.Phi, dx0)
            num = np.linalg.norm((dx_nl - pred) / d, axis=1)
            den = np.linalg.norm(dx_nl / d, axis=1)
            err[i, j] = np.where(den > 0, num / np.where(den > 0, den, 1.0), np.nan)
    return LinearityReport(np.asarray(sizes, dtype=float), list(variables), times, err, sc)


# ---- the report the command writes ----------------------------------------------------------------

def segment_windows(events: Sequence[Any], t_end_s: float, inset_s: float = 1.0, min_s: float = 4.0) -> List[tuple]:
    """(t0, t1, phase name) of each segment of a flight between its events (EventRecords, in
    time order) and `t_end_s`, inset by `inset_s` at both ends (clear of the events) and kept
    if at least `min_s` long."""
    bounds = [0.0] + [float(e.t_s) for e in events] + [float(t_end_s)]
    names = [events[0].phase_before if events else ""] + [e.phase_after for e in events]
    out = []
    for k in range(len(bounds) - 1):
        t0, t1 = bounds[k] + inset_s, bounds[k + 1] - inset_s
        if t1 - t0 >= min_s:
            out.append((t0, t1, names[k]))
    return out


def _csv_text(header: Sequence[str], rows: Sequence[Sequence[Any]]) -> str:
    import csv
    import io
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        w.writerow([repr(float(v)) if isinstance(v, (float, np.floating)) else v for v in r])
    return buf.getvalue()


def write_report(source: Any, directory: "Union[str, os.PathLike[str]]", *, dt_s: float = 1.0,
                 inputs: Sequence[str] = INPUT_NAMES, sensors: Sequence[str] = ("r_m", "speed_m_s"),
                 plots: bool = True, progress: Any = None) -> Dict[str, str]:
    """What ``mslv linearise`` writes into `directory` (docs/linearisation.md section 6):
    linearisation.npz, jacobians.csv, eigenvalues.csv, gramians.csv (one row per segment of the
    flight) and, with `plots`, plots/eigenvalues.png, plots/gramian_singular_values.png and, for a
    flight that starts in a steered phase, plots/linearity.png. Returns name -> path."""
    from .export import _write_whole
    _check_names(inputs, sensors)  # before any work or file
    if not (dt_s > 0 and np.isfinite(dt_s)):
        raise ValueError(f"linearise: dt_s must be a positive number of seconds (got {dt_s})")
    mission = _mission(source)
    d = os.fspath(directory)
    os.makedirs(d, exist_ok=True)
    say = progress or (lambda msg: None)
    probe = _core.Simulation(mission)
    probe.run()
    t_end = probe.time_s
    times = np.arange(0.0, t_end, dt_s)
    lin = linearise(mission, times)
    say(f"linearised at {len(lin)} times")
    paths: Dict[str, str] = {"npz": lin.to_npz(os.path.join(d, "linearisation.npz"))}
    fs = list(FLIGHT_STATE)
    head = ["t_s", "phase", "mode"]
    head += [f"A[{a},{b}]" for a in fs for b in fs] + [f"B[{a},{u}]" for a in fs for u in INPUT_NAMES]
    head += [f"A_closed[{a},{b}]" for a in fs for b in fs]
    rows = [[lin.t_s[k], lin.phase_names[lin.phase_index[k]], lin.mode[k], *lin.A[k, :7, :7].ravel(),
             *lin.B[k, :7, :].ravel(), *lin.A_closed[k, :7, :7].ravel()] for k in range(len(lin))]
    paths["jacobians"] = _write_whole(os.path.join(d, "jacobians.csv"), _csv_text(head, rows))
    ev_open, ev_closed = lin.eigenvalues(), lin.eigenvalues(closed_loop=True)
    head = ["t_s", "phase"] + [f"{w}_{part}{i + 1}_per_s" for w in ("open", "closed") for i in range(7)
                               for part in ("re", "im")]
    rows = [[lin.t_s[k], lin.phase_names[lin.phase_index[k]],
             *[v for e in (ev_open[k], ev_closed[k]) for z in e for v in (z.real, z.imag)]] for k in range(len(lin))]
    paths["eigenvalues"] = _write_whole(os.path.join(d, "eigenvalues.csv"), _csv_text(head, rows))
    windows = segment_windows(probe.events, t_end)
    results = []
    for t0, t1, name in windows:
        la = linear_analysis(mission, t0, t1, inputs=inputs, sensors=sensors)
        results.append((t0, t1, name, la))
        say(f"window {t0:.1f}-{t1:.1f} s ({name}): controllability rank {la.controllability.rank}, "
            f"observability rank {la.observability.rank}")
    head = ["t0_s", "t1_s", "phase", "controllability_rank", "controllability_condition"]
    head += [f"controllability_sv{i + 1}" for i in range(7)] + ["observability_rank", "observability_condition"]
    head += [f"observability_sv{i + 1}" for i in range(7)]
    rows = [[t0, t1, name, la.controllability.rank, la.controllability.condition, *la.controllability.singular_values,
             la.observability.rank, la.observability.condition, *la.observability.singular_values]
            for t0, t1, name, la in results]
    paths["gramians"] = _write_whole(os.path.join(d, "gramians.csv"), _csv_text(head, rows))
    if plots:
        from .plotting import _figure, _save
        pd = os.path.join(d, "plots")
        os.makedirs(pd, exist_ok=True)
        fig, axes = _figure(2, 1, (10.0, 7.0))
        for ax, ev, title in ((axes[0][0], ev_open, "open loop (command held)"),
                              (axes[1][0], ev_closed, "closed loop (the phase's law)")):
            for i in range(7):
                ax.plot(lin.t_s, ev[:, i].real, ".", markersize=2)
            ax.set_yscale("symlog", linthresh=1e-4)
            ax.set_ylabel("Re(eigenvalue) [1/s]")
            ax.set_title(f"Frozen-time eigenvalues of the flight-state block, {title}")
            ax.grid(True, alpha=0.3)
            for t0, t1, name, _ in results:
                ax.axvspan(t0, t1, color="0.9", zorder=0)
        axes[1][0].set_xlabel("time [s]")
        paths["plot_eigenvalues"] = _save(fig, pd, "eigenvalues", "png")
        fig, axes = _figure(1, 2, (11.0, 4.5))
        for ax, which, label in ((axes[0][0], "controllability", f"controllability ({', '.join(inputs)})"),
                                 (axes[0][1], "observability", f"observability ({', '.join(sensors)})")):
            for k, (t0, t1, name, la) in enumerate(results):
                sv = getattr(la, which).singular_values
                ax.semilogy(np.full(7, k), np.where(sv > 0, sv, np.nan), "o", markersize=4)
            ax.set_xticks(range(len(results)))
            ax.set_xticklabels([f"{name}\n{t0:.0f}-{t1:.0f} s" for t0, t1, name, _ in results], fontsize=7, rotation=30)
            ax.set_ylabel("Gramian singular values (scaled units)")
            ax.set_title(label, fontsize=9)
            ax.grid(True, which="both", alpha=0.3)
        paths["plot_gramians"] = _save(fig, pd, "gramian_singular_values", "png")
        # the comparison needs the first segment from lift-off, in a steered phase (an air launch)
        first_event = min((float(e.t_s) for e in probe.events), default=t_end)
        first_end = min(first_event - 1.0, 60.0)
        if not len(lin) or lin.mode[0] == "hold":
            say("no linearity plot: the flight starts with a vertical rise (the comparison needs an air launch)")
        elif first_end < 4.0:
            say(f"no linearity plot: the first event comes at {first_event:.1f} s, too soon for the comparison")
        else:
            rep = compare_with_nonlinear(mission, first_end)
            paths["plot_linearity"] = rep.plot(os.path.join(pd, "linearity.png"))
    return paths
