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
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np

from . import _core
from .design import STATE_NAMES

__all__ = ["INPUT_NAMES", "FLIGHT_STATE", "Linearisation", "linearise"]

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
