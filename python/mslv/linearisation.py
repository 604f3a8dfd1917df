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

__all__ = ["INPUT_NAMES", "FLIGHT_STATE", "DEFAULT_SCALES", "GramianReport", "LinearAnalysis", "Linearisation",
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
    phase_names: List[str] = field(default_factory=list)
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
        p = os.fspath(path)
        part = p + f".part-{os.getpid()}"
        try:
            with open(part, "wb") as f:
                np.savez(f, t_s=self.t_s, A=self.A, B=self.B, A_closed=self.A_closed, x=self.x, xdot=self.xdot,
                         u=self.u, phase_index=self.phase_index, stage_index=self.stage_index,
                         mode=np.asarray(self.mode), closed_loop=self.closed_loop,
                         state_names=np.asarray(self.state_names), input_names=np.asarray(self.input_names))
            os.replace(part, p)
        finally:
            if os.path.exists(part):
                os.remove(part)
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
        Times [s], in any order (they are flown in increasing order). Default: the output rows'
        times, event rows left out. A time at an event gives the segment after it; times after
        the flight ended are left out.
    steering : callable, optional
        A Python steering function for ``law = "external"`` phases (A_closed is then NaN there).
    """
    mission = _mission(source)
    if times is None:
        probe = _core.Simulation(mission, steering) if steering is not None else _core.Simulation(mission)
        probe.run()
        names = probe.trajectory_names
        if "t_s" not in names:
            raise ValueError("linearise: give times (the mission records no trajectory rows to take them from)")
        t_rows = probe.trajectory_column("t_s")
        keep = probe.trajectory_column("event") == 0 if "event" in names else np.ones(len(t_rows), bool)
        times = np.unique(t_rows[keep])
    order = np.unique(np.asarray(list(times), dtype=float))
    if not np.all(np.isfinite(order)):
        raise ValueError("linearise: times must be finite numbers")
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
        phase_names=phases)


# ---- state-transition matrix and Gramians ---------------------------------------------------

#: Default scales of the flight state and the inputs for the Gramians (what counts as "one unit"
#: of each, so that ranks and condition numbers compare like with like): 1 km, 1 mrad (about
#: 6 km on the ground), 10 m/s, 1 mrad, 10 kg; 1 deg of alpha and beta, 0.1 of throttle.
DEFAULT_SCALES: Dict[str, float] = {
    "r_m": 1000.0, "lon_rad": 1e-3, "lat_rad": 1e-3, "speed_m_s": 10.0, "gamma_rad": 1e-3, "chi_rad": 1e-3,
    "mass_kg": 10.0, "alpha_rad": float(np.radians(1.0)), "beta_rad": float(np.radians(1.0)), "throttle": 0.1,
}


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
    and velocity for GNSS). `closed_loop`: use A_closed (the phase's law feeding back).
    """
    if not (np.isfinite(t0_s) and np.isfinite(t1_s) and t1_s > t0_s):
        raise ValueError(f"linear_analysis: need t0_s < t1_s (got {t0_s}, {t1_s})")
    if not dt_s > 0:
        raise ValueError(f"linear_analysis: dt_s must be > 0 (got {dt_s})")
    for name in inputs:
        if name not in INPUT_NAMES:
            raise ValueError(f"linear_analysis: unknown input {name!r} (inputs: {', '.join(INPUT_NAMES)})")
    for name in sensors:
        if name not in FLIGHT_STATE:
            raise ValueError(f"linear_analysis: unknown sensor {name!r} (measurable: {', '.join(FLIGHT_STATE)})")
    sc = dict(DEFAULT_SCALES)
    sc.update(scales or {})
    steps = 2 * int(np.ceil((t1_s - t0_s) / dt_s / 2.0))  # even, for Simpson's rule
    h = (t1_s - t0_s) / steps
    nodes = t0_s + 0.5 * h * np.arange(2 * steps + 1)  # step ends and middles
    lin = linearise(source, nodes, steering=steering)
    if len(lin) != len(nodes):
        raise ValueError(f"linear_analysis: the flight ended at {lin.t_s[-1] if len(lin) else 0:.3f} s, before t1_s = {t1_s}")
    moved = np.flatnonzero((lin.phase_index != lin.phase_index[0]) | (lin.stage_index != lin.stage_index[0]))
    if moved.size:
        k = int(moved[0])
        raise ValueError(f"linear_analysis: the window [{t0_s}, {t1_s}] s crosses an event between "
                         f"{lin.t_s[k - 1]:.3f} and {lin.t_s[k]:.3f} s (phase "
                         f"'{lin.phase_names[lin.phase_index[k - 1]]}' -> '{lin.phase_names[lin.phase_index[k]]}'); "
                         "choose a window inside one segment (ending before the event)")
    A_all = (lin.A_closed if closed_loop else lin.A)[:, :7, :7]
    if not np.all(np.isfinite(A_all)):
        raise ValueError("linear_analysis: closed_loop=True needs a steering law that can be differentiated "
                         "(not Python or sampled steering) over the window")
    dx = np.array([sc[n] for n in FLIGHT_STATE])
    du = np.array([sc[n] for n in inputs])
    cols = [INPUT_NAMES.index(n) for n in inputs]
    rows = [FLIGHT_STATE.index(n) for n in sensors]
    # scaled: x~ = x / dx, u~ = u / du, y~ = y / dy (a sensor's unit: its state's scale)
    At = A_all / dx[:, None] * dx[None, :]
    Bt = lin.B[:, :7, :][:, :, cols] / dx[None, :, None] * du[None, None, :]
    Ct = np.zeros((len(rows), 7))
    for i, j in enumerate(rows):
        Ct[i, j] = 1.0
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
    Wo = sum(w[k] * Phi[k].T @ Ct.T @ Ct @ Phi[k] for k in range(steps + 1))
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
