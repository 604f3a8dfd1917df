"""mslv: trajectory simulation of multi-stage micro-satellite launch vehicles.

A C++17 core (point-mass equations of motion over a rotating Earth, CVODE's Adams method in mslv's own engine, exact
stage events) with a thin Python layer: missions from files, TOML text or dicts, editable in
Python; results as NumPy arrays; the source paper's plots; the ``mslv`` command.

Units are SI, angles radians inside (``*_rad``), with ``*_deg`` properties where the mission
file uses degrees. The GIL is released while C++ integrates. See docs/python.md.

>>> import mslv
>>> mission = mslv.load_mission("data/missions/mslv_default.toml")   # doctest: +SKIP
>>> mission.vehicle.stages[0].isp_vac_s = 285.0                       # doctest: +SKIP
>>> result = mslv.simulate(mission)                                   # doctest: +SKIP
>>> result.summary["status"], result.trajectory["alt_m"].max()        # doctest: +SKIP
"""

from __future__ import annotations

import os
import warnings
from typing import Any, Callable, Mapping, Optional, Union

from . import _core
from ._core import (  # noqa: F401  (re-exported configuration and result types)
    AerodynamicsConfig, AlphaProgramConfig, AtmosphereSample, AttitudeTableConfig, ConstantDragConfig,
    DiscreteGust, DrydenTurbulenceSpec, EarthConstants, EventRecord, ExponentialAtmosphereConfig, ExponentialLayer, ExternalSteeringConfig,
    FlightConditions, FlightPlan, GammaProgramConfig, GravitySample, GravityTurnConfig, Igf1980GravityConfig,
    IntegratorSettings, InverseSquareGravityConfig, J2GravityConfig, JettisonEventConfig, JettisonItemConfig,
    KinematicState, LaunchSite, Mission, NavigationState, OutputSettings, PaperDragConfig, PhaseConfig, PointMassGravityConfig,
    SampledSteeringConfig, Simulation, Snapshot, StageConfig, State, Status, SteeringCommand, SteeringInput, Table1D, Table2D,
    TableAtmosphereConfig, TableDragConfig, Trigger, Us76AtmosphereConfig, VehicleConfig, VerticalRiseConfig,
    WindConfig, validate, write_events_csv, write_summary_json, write_trajectory_csv,
)
from . import _toml, plotting  # plotting imports matplotlib only when a plot is made
from .errors import ConfigError, Error, PlanWarning, SimulationError
from .info import StageInfo, format_vehicle_info, vehicle_info
from .design import (  # noqa: F401
    OUTPUT_NAMES, STATE_NAMES, OptimiseResult, Sensitivities, TargetResult, get_parameter, optimise, outputs, parameters,
    save_mission, sensitivities, set_parameter, target,
)
from .result import Result, Trajectory
from .export import write_geojson, write_kml
from .linearisation import INPUT_NAMES, LinearAnalysis, Linearisation, linear_analysis, linearise
from .batch import BatchResult, run_batch
from .campaign import (  # noqa: F401
    campaign_statistics, drop_ellipses, load_dispersions, monte_carlo, plot_campaign, read_campaign, with_dispersions,
)

__version__: str = _core.__version__

MissionLike = Union["Mission", str, "os.PathLike[str]", Mapping[str, Any]]
SteeringFunction = Callable[["SteeringInput"], Any]

__all__ = [
    "ConfigError", "Error", "SimulationError", "PlanWarning", "Mission", "Simulation", "Snapshot", "NavigationState", "Result", "Trajectory", "Status",
    "SteeringCommand", "SteeringInput", "StageInfo", "load_mission", "load_mission_string", "mission_from_dict",
    "mission_to_toml", "simulate", "vehicle_info", "format_vehicle_info", "data_path", "validate", "plot",
    "sensitivities", "target", "optimise", "OptimiseResult", "parameters", "get_parameter", "set_parameter", "outputs", "save_mission",
    "Sensitivities", "TargetResult", "OUTPUT_NAMES", "STATE_NAMES", "run_batch", "BatchResult", "__version__",
    "monte_carlo", "with_dispersions", "load_dispersions", "campaign_statistics", "drop_ellipses", "read_campaign", "plot_campaign",
    "write_kml", "write_geojson", "linearise", "Linearisation", "INPUT_NAMES", "linear_analysis", "LinearAnalysis",
]


def data_path(*parts: str) -> str:
    """Path of a file shipped with the package (``data_path("missions", "mslv_default.toml")``).

    The package carries the repository's data/ folder: missions, drag tables, dispersions, maps.
    """
    return os.path.join(os.path.dirname(__file__), "data", *parts)


def load_mission(path: "Union[str, os.PathLike[str]]", *, confine_tables: bool = False) -> Mission:
    """Loads and validates a mission file (TOML; schema in docs/mission-format.md).

    Parameters
    ----------
    path : str or path-like
        Mission file. Relative table paths in it resolve against its folder.
    confine_tables : bool
        Table paths must lie inside the mission's folder (for missions from untrusted sources).

    Returns
    -------
    Mission

    Raises
    ------
    ConfigError
        With ``file``, ``line`` and ``key`` of the bad value; the message says what is allowed.
    """
    return _core.load_mission(os.fspath(path), confine_tables=confine_tables)


def load_mission_string(text: str, base_dir: "Union[str, os.PathLike[str]]" = ".", name: str = "<string>", *,
                        confine_tables: bool = True) -> Mission:
    """Loads and validates a mission from TOML text.

    Parameters
    ----------
    text : str
        The mission file's content.
    base_dir : str or path-like
        Folder that relative table paths resolve against.
    name : str
        Labels error messages; its stem is the default mission name.
    confine_tables : bool
        Table paths must lie inside `base_dir` (the default: text often comes from elsewhere).
        Pass False for text you trust that names tables anywhere.
    """
    return _core.load_mission_string(text, os.fspath(base_dir), name, confine_tables=confine_tables)


def mission_to_toml(mission: Mapping[str, Any]) -> str:
    """TOML text of a mission dictionary (the mission-file schema as nested dicts and lists)."""
    return _toml.dumps(mission)


def mission_from_dict(mission: Mapping[str, Any], base_dir: "Union[str, os.PathLike[str]]" = ".",
                      name: str = "<dict>", *, confine_tables: bool = True) -> Mission:
    """Builds a mission from a dictionary laid out like a mission file.

    The dict is written as TOML and loaded with :func:`load_mission_string`, so it gets the same
    checks and messages as a file: keys and units as in docs/mission-format.md
    (``{"vehicle": {"stage": [{"isp_vac_s": 280.0, ...}]}, "flight": {"phase": [...]}}``).
    ``None`` values are left out (the default applies). Table paths must lie inside `base_dir`
    unless `confine_tables` is False (as :func:`load_mission_string`).

    Raises
    ------
    ConfigError
        For a bad or unknown key (its ``key`` is the mission-file key path).
    TypeError
        For a value TOML cannot hold.
    """
    return load_mission_string(_toml.dumps(mission), base_dir, name, confine_tables=confine_tables)


def _as_mission(mission: MissionLike) -> Mission:
    if isinstance(mission, Mission):
        return mission
    if isinstance(mission, Mapping):
        return mission_from_dict(mission)
    if isinstance(mission, (str, os.PathLike)):
        return load_mission(mission)
    raise TypeError(f"expected a Mission, a mission file path or a mission dict, got {type(mission).__name__}")


def simulate(mission: MissionLike, steering: Optional[SteeringFunction] = None, *,
             dt_s: Optional[float] = None) -> Result:
    """Simulates a flight to its end.

    Parameters
    ----------
    mission : Mission, str, path-like or dict
        The mission (a path is loaded with :func:`load_mission`, a dict with
        :func:`mission_from_dict`). It is copied: later edits do not affect the result.
    steering : callable, optional
        ``steering(SteeringInput) -> SteeringCommand`` or ``(alpha_rad, beta_rad, throttle)``,
        flown in phases whose law is external (``ExternalSteeringConfig``). It is called from
        the integrator, many times per step and at trial states, so it must be a pure function
        of its input. Much slower than the C++ laws (the GIL is taken for every call).
    dt_s : float, optional
        Output grid spacing [s] (overrides ``mission.output.dt_s``).

    Returns
    -------
    Result
        Trajectory (NumPy arrays by column name), events, summary dict.

    Raises
    ------
    ConfigError
        Invalid mission.
    SimulationError
        The integration failed (an expected ending such as impact is a status, not an error).
    KeyboardInterrupt
        Ctrl-C during the run.
    """
    m = _as_mission(mission)
    if dt_s is not None:
        m = m.copy()
        m.output.dt_s = float(dt_s)
    sim = Simulation(m, steering)
    sim.run()
    result = Result(sim)
    for w in result.summary["warnings"]:
        warnings.warn(w, PlanWarning, stacklevel=2)
    return result


def plot(result: Any, directory: "Union[str, os.PathLike[str]]", fmt: str = "png") -> list:
    """Writes the paper's set of plots of `result` into `directory`; see :mod:`mslv.plotting`."""
    from .plotting import plot_all
    return plot_all(result, directory, fmt=fmt)


# ---- readable reprs for the configuration objects ---------------------------------------------
def _config_repr(self: Any) -> str:
    cls = type(self)
    fields = []
    for k, v in cls.__dict__.items():
        if isinstance(v, property) and not k.endswith("_deg") and k not in ("stages", "phases", "nozzle_area_factor"):
            try:
                val = getattr(self, k)
            except Exception:  # pragma: no cover
                continue
            if hasattr(val, "__len__") and not isinstance(val, str) and len(val) > 3:
                val = f"<{len(val)} items>"
            fields.append(f"{k}={val!r}")
    return f"{cls.__name__}({', '.join(fields)})"


for _cls in (AerodynamicsConfig, AlphaProgramConfig, AttitudeTableConfig, ConstantDragConfig, EarthConstants,
             ExponentialAtmosphereConfig, ExponentialLayer, ExternalSteeringConfig, FlightPlan, GammaProgramConfig,
             GravityTurnConfig, Igf1980GravityConfig, IntegratorSettings, InverseSquareGravityConfig, J2GravityConfig,
             JettisonEventConfig, JettisonItemConfig, LaunchSite, OutputSettings, PaperDragConfig, PhaseConfig,
             PointMassGravityConfig, StageConfig, SteeringCommand, TableDragConfig, TableAtmosphereConfig,
             Us76AtmosphereConfig, VehicleConfig, VerticalRiseConfig, SteeringInput, FlightConditions,
             KinematicState, AtmosphereSample, GravitySample, DiscreteGust, DrydenTurbulenceSpec, WindConfig,
             SampledSteeringConfig):
    _cls.__repr__ = _config_repr  # type: ignore[method-assign]


def _mission_repr(self: Mission) -> str:
    return (f"Mission(name={self.name!r}, {len(self.vehicle.stages)} stages, {len(self.flight.phases)} phases, "
            f"lift-off {self.vehicle.liftoff_mass_kg:.1f} kg)")


Mission.__repr__ = _mission_repr  # type: ignore[method-assign]
del _cls
