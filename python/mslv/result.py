"""Results of a simulation as NumPy arrays (and pandas, when installed)."""

from __future__ import annotations

import os
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence

import numpy as np

from . import _core

__all__ = ["Trajectory", "Result"]


class Trajectory(Mapping):
    """The recorded time series: column name -> 1-D ``numpy.ndarray`` (float64).

    Names carry their units (``t_s``, ``alt_m``, ``gamma_deg``, ``q_Pa``, ...; docs/outputs.md).
    Columns are also attributes: ``traj.alt_m`` is ``traj["alt_m"]``. One row per output-grid
    time plus two rows (before/after) at every event.
    """

    def __init__(self, columns: Mapping[str, np.ndarray], names: Optional[Sequence[str]] = None) -> None:
        self._names: List[str] = list(names if names is not None else columns.keys())
        self._columns: Dict[str, np.ndarray] = {n: np.asarray(columns[n], dtype=float) for n in self._names}

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"no trajectory column {name!r} (columns: {', '.join(self._names)})") from None

    def __getattr__(self, name: str) -> np.ndarray:
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self._columns[name]
        except KeyError:
            raise AttributeError(f"no trajectory column {name!r}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)

    @property
    def names(self) -> List[str]:
        """Column names in CSV order."""
        return list(self._names)

    @property
    def rows(self) -> int:
        """Number of rows."""
        return len(self._columns[self._names[0]]) if self._names else 0

    def to_pandas(self) -> Any:
        """A ``pandas.DataFrame`` with one column per trajectory column (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("to_pandas() needs pandas: pip install pandas") from e
        return pd.DataFrame({n: self._columns[n] for n in self._names})

    @classmethod
    def from_csv(cls, path: "os.PathLike[str] | str") -> "Trajectory":
        """Reads a trajectory CSV written by mslv-run or ``mslv run``."""
        with open(path, "r", encoding="utf-8") as f:
            header = f.readline().strip().split(",")
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        if data.shape[1] != len(header):
            raise ValueError(f"{path}: {data.shape[1]} values per row but {len(header)} header names")
        return cls({n: data[:, i].copy() for i, n in enumerate(header)}, header)

    def __repr__(self) -> str:
        return f"Trajectory({self.rows} rows x {len(self._names)} columns)"


class Result:
    """Outcome of :func:`mslv.simulate`.

    Attributes
    ----------
    simulation : Simulation
        The finished C++ simulation (kept for the writers).
    trajectory : Trajectory
        Column name -> numpy array.
    events : list of EventRecord
        Stage events in time order (SI, radians; ``*_deg`` properties).
    summary : dict
        The fields of summary.json: ``status``, ``message``, ``final_state``, ``orbit``,
        ``delta_v_budget``, ``max_q_Pa``, ... (degrees and SI units, as in docs/outputs.md).
    """

    def __init__(self, simulation: "_core.Simulation") -> None:
        self.simulation = simulation
        self.trajectory = Trajectory(simulation.trajectory(), simulation.trajectory_names)
        self.events = simulation.events
        self.summary: Dict[str, Any] = simulation.summary()

    def __reduce__(self):
        """Pickles as the mission it flew: unpickling flies it again (a few milliseconds), which
        gives the same result bit for bit. A flight with Python steering cannot be replayed."""
        mission = self.simulation.mission
        if mission.uses_external_steering():
            raise TypeError("a Result of a flight steered by a Python function cannot be pickled "
                            "(the function is not part of the mission); pickle its summary or trajectory")
        return (_replay, (mission,))

    @property
    def status(self) -> str:
        """How the flight ended: 'orbit', 'suborbital', 'impact', 'stalled', 'time_limit', 'no_liftoff'."""
        return str(self.summary["status"])

    @property
    def mission(self) -> "_core.Mission":
        """The mission flown (a copy)."""
        return self.simulation.mission

    def to_pandas(self) -> Any:
        """The trajectory as a ``pandas.DataFrame`` (needs pandas)."""
        return self.trajectory.to_pandas()

    def events_to_pandas(self) -> Any:
        """The event table as a ``pandas.DataFrame`` with the rows, columns, units and values of
        events.csv (docs/outputs.md section 2: degrees, ``speed_m_s``, ...; the flight's events,
        then the dropped bodies' impacts), read from the same C++ writer (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover
            raise ImportError("events_to_pandas() needs pandas: pip install pandas") from e
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "events.csv")
            _core.write_outputs(self.simulation, events=path, inputs=list(self.simulation.mission.input_files))
            return pd.read_csv(path, keep_default_na=False, na_values=[""])

    def write(self, directory: "os.PathLike[str] | str", *, plots: bool = False, fmt: str = "png") -> Dict[str, str]:
        """Writes trajectory.csv, events.csv and summary.json (the C++ writers, byte-identical
        to mslv-run) into `directory`, all or nothing (never over the mission or its tables), and
        the plots into `directory`/plots when `plots`.

        Returns a dict of what was written: name -> path.
        """
        d = os.fspath(directory)
        os.makedirs(d, exist_ok=True)
        paths = {"trajectory": os.path.join(d, "trajectory.csv"), "events": os.path.join(d, "events.csv"),
                 "summary": os.path.join(d, "summary.json")}
        _core.write_outputs(self.simulation, trajectory=paths["trajectory"], events=paths["events"],
                            summary=paths["summary"], inputs=list(self.simulation.mission.input_files))
        if plots:
            from .plotting import plot_all
            for p in plot_all(self, os.path.join(d, "plots"), fmt=fmt):
                paths[os.path.splitext(os.path.basename(p))[0]] = p
        return paths

    def plot(self, directory: "os.PathLike[str] | str", fmt: str = "png") -> List[str]:
        """Writes every plot (see :func:`mslv.plotting.plot_all`); returns the paths."""
        from .plotting import plot_all
        return plot_all(self, directory, fmt=fmt)

    def __repr__(self) -> str:
        return f"Result(status={self.status!r}, {self.trajectory.rows} rows, {len(self.events)} events)"


def _replay(mission: "_core.Mission") -> Result:
    sim = _core.Simulation(mission)
    sim.run()
    return Result(sim)
