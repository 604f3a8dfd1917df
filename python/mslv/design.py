"""Designing an ascent: mission fields by key path, exact sensitivities, targeting.

Key paths name numeric mission fields as mission files and error messages do, with 1-based
indices: ``launch.azimuth_deg``, ``vehicle.stage[2].propellant_mass_kg``,
``flight.phase[2].steering.gamma_end_deg``, ``flight.phase[4].end.duration_s``. Values are in the
path's unit (degrees for ``_deg``). See docs/targeting.md.
"""

from __future__ import annotations

import os
import sys

from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core, _toml

#: Rows of :attr:`Sensitivities.final_state` (the flight-path state, core/state.hpp).
STATE_NAMES = ("r_m", "lon_rad", "lat_rad", "speed_m_s", "gamma_rad", "chi_rad", "mass_kg", "downrange_m",
               "loss_gravity_m_s", "loss_drag_m_s", "loss_steering_m_s", "loss_back_pressure_m_s",
               "ideal_delta_v_m_s", "frame_delta_v_m_s")

#: End-of-flight outputs that targets and objectives name (rows of :attr:`Sensitivities.jacobian`).
OUTPUT_NAMES: Tuple[str, ...] = tuple(_core.flight_output_names())


def parameters(mission: "_core.Mission") -> List[Dict[str, Any]]:
    """Every numeric field of `mission`: dicts with ``path``, ``unit``, ``value``, ``differentiable``."""
    return list(_core.mission_parameters(mission))


def get_parameter(mission: "_core.Mission", path: str) -> float:
    """Value of the field at key path `path` in the path's unit. Raises ConfigError for a bad path."""
    return _core.get_parameter(mission, path)


def set_parameter(mission: "_core.Mission", path: str, value: float) -> None:
    """Sets the field at key path `path` (value in the path's unit). Raises ConfigError for a bad path."""
    _core.set_parameter(mission, path, float(value))


class Sensitivities:
    """Outputs of one flight and their exact derivatives with respect to free parameters.

    Attributes
    ----------
    outputs : tuple of str
        Row names (:data:`OUTPUT_NAMES`), with units in the names.
    parameters : list of str
        Column names: the key paths.
    parameter_values, parameter_units : list
        The parameters' values and units.
    values : numpy.ndarray
        The outputs, shape (len(outputs),).
    jacobian : numpy.ndarray
        d(output)/d(parameter), shape (len(outputs), len(parameters)), per unit of each path.
    final_state : numpy.ndarray
        d(final state)/d(parameter), rows :data:`STATE_NAMES` (SI, radians).
    status, message : str
        How the flight ended.
    """

    def __init__(self, d: Mapping[str, Any]):
        self.outputs: Tuple[str, ...] = tuple(d["outputs"])
        self.parameters: List[str] = [p["path"] for p in d["parameters"]]
        self.parameter_values: List[float] = [p["value"] for p in d["parameters"]]
        self.parameter_units: List[str] = [p["unit"] for p in d["parameters"]]
        self.values = np.asarray(d["values"], dtype=float)
        self.jacobian = np.asarray(d["jacobian"], dtype=float).reshape(len(self.outputs), len(self.parameters))
        self.final_state = np.asarray(d["final_state"], dtype=float).reshape(len(STATE_NAMES), len(self.parameters))
        self.status: str = d["status"]
        self.message: str = d["message"]
        self.cpu_time_s: float = d["cpu_time_s"]

    def value(self, output: str) -> float:
        """The output called `output` (e.g. ``"perigee_alt_m"``)."""
        return float(self.values[self._row(output)])

    def __getitem__(self, key: Tuple[str, str]) -> float:
        """``s["perigee_alt_m", "launch.azimuth_deg"]``: one derivative."""
        output, parameter = key
        if parameter not in self.parameters:
            raise KeyError(f"{parameter!r} is not a parameter of this run (parameters: {', '.join(self.parameters)})")
        return float(self.jacobian[self._row(output), self.parameters.index(parameter)])

    def _row(self, output: str) -> int:
        if output not in self.outputs:
            raise KeyError(f"unknown output {output!r} (outputs: {', '.join(self.outputs)})")
        return self.outputs.index(output)

    def to_pandas(self):
        """The Jacobian as a pandas DataFrame (rows outputs, columns key paths)."""
        import pandas as pd
        return pd.DataFrame(self.jacobian, index=list(self.outputs), columns=self.parameters)

    def __repr__(self) -> str:
        return f"Sensitivities({len(self.outputs)} outputs x {len(self.parameters)} parameters, status={self.status!r})"


def sensitivities(mission: Any, parameters: Sequence[str]) -> Sensitivities:
    """Flies `mission` once with exact sensitivities to `parameters` (key paths, at most 16).

    The derivatives are exact through every event (separations, jettisons, cut-offs, coasts,
    parameters that move an event); they cost one flight with the sensitivity equations
    integrated alongside. Raises ConfigError for a bad or non-differentiable path.
    """
    from . import _as_mission
    return Sensitivities(_core.compute_sensitivities(_as_mission(mission), list(parameters)))


def outputs(mission: Any) -> Dict[str, float]:
    """The end-of-flight outputs of one plain flight of `mission`, by name."""
    from . import _as_mission
    d = _core.flight_outputs(_as_mission(mission))
    return dict(zip(d["outputs"], (float(v) for v in d["values"])))


FreeSpec = Union[Sequence[Union[str, Tuple[str, float, float]]], Mapping[str, Tuple[float, float]]]
TargetSpec = Mapping[str, Union[float, Tuple[float, float], Mapping[str, float]]]


def _free_list(free: FreeSpec) -> List[Tuple[str, float, float]]:
    out = []
    items: Iterable[Any] = free.items() if isinstance(free, Mapping) else free
    for item in items:
        if isinstance(item, str):
            out.append((item, -np.inf, np.inf))
        elif isinstance(free, Mapping):
            path, bounds = item
            lo, hi = (-np.inf, np.inf) if bounds is None else bounds
            out.append((path, -np.inf if lo is None else float(lo), np.inf if hi is None else float(hi)))
        else:
            path, lo, hi = item
            out.append((path, -np.inf if lo is None else float(lo), np.inf if hi is None else float(hi)))
    return out


def _condition_list(targets: TargetSpec) -> List[Tuple[str, float, float]]:
    out = []
    for name, spec in targets.items():
        if isinstance(spec, Mapping):
            out.append((name, float(spec["value"]), float(spec.get("tolerance", 0.0))))
        elif isinstance(spec, (tuple, list)):
            out.append((name, float(spec[0]), float(spec[1])))
        else:
            out.append((name, float(spec), 0.0))
    return out


class TargetResult:
    """What :func:`target` found.

    Attributes
    ----------
    converged : bool
    message : str
        The targets reached, or why not (closest flight, parameters at a bound, delta-v short).
    mission : Mission
        The mission with the solved parameters (save it with :meth:`save`).
    parameters : dict
        Solved value of each free path.
    history : list of dict
        Per iteration: ``iteration``, ``parameters``, ``outputs``, ``residuals`` (output units),
        ``scaled_norm`` (residual over tolerance), ``step_norm``, ``damping``, ``status``.
    report : Sensitivities
        Outputs and Jacobian at the solution.
    runs : int
        Flights simulated; ``cpu_time_s`` their CPU time.
    """

    def __init__(self, d: Mapping[str, Any], free_paths: List[str]):
        self.converged: bool = d["converged"]
        self.message: str = d["message"]
        self.mission = d["mission"]
        self.history: List[Dict[str, Any]] = list(d["history"])
        self.report = Sensitivities(d["report"])
        self.runs: int = d["runs"]
        self.cpu_time_s: float = d["cpu_time_s"]
        self.parameters: Dict[str, float] = {p: get_parameter(self.mission, p) for p in free_paths}

    def save(self, path: "Union[str, os.PathLike[str]]") -> None:
        """Writes the solved mission as a mission file (see :func:`save_mission`)."""
        save_mission(self.mission, path, self.parameters)

    def __repr__(self) -> str:
        return f"TargetResult(converged={self.converged}, {len(self.history) - 1} iterations, {self.runs} flights)"


def _print_iteration(it: Mapping[str, Any]) -> None:
    res = ", ".join(f"{r:+.6g}" for r in it["residuals"])
    par = ", ".join(f"{p:.9g}" for p in it["parameters"])
    print(f"  iteration {it['iteration']:2d}: |residual/tolerance| {it['scaled_norm']:.3e}  residuals [{res}]  "
          f"parameters [{par}]  ({it['status']})", file=sys.stderr)


def target(mission: Any, free: FreeSpec, targets: TargetSpec, *, max_iterations: int = 30,
           jacobian: str = "exact", progress: Union[bool, Callable[[Dict[str, Any]], None]] = False) -> TargetResult:
    """Moves the free parameters until the end conditions hold (damped Newton on exact derivatives).

    Parameters
    ----------
    mission : Mission, str, path-like or dict
    free : list or dict
        Key paths (``["flight.phase[3].steering.gamma_end_deg", ...]``), or ``{path: (lower, upper)}``,
        or ``[(path, lower, upper)]``. Bounds in the path's unit; ``None`` = unbounded.
    targets : dict
        ``{output: value}`` or ``{output: (value, tolerance)}`` with outputs from
        :data:`OUTPUT_NAMES`, e.g. ``{"perigee_alt_m": 500e3, "apogee_alt_m": 500e3}``. The default
        tolerances: 100 m, 1e-4 deg, 0.01 m/s, 1e-6, 0.01 kg, 1 Pa, 1 ms.
    max_iterations : int
    jacobian : "exact" or "finite_difference"
        The latter (forward differences, one extra flight per parameter) is for comparison.
    progress : bool or callable
        True prints each iteration to stderr; a callable gets each iteration's dict.

    Returns
    -------
    TargetResult
        An unreachable target is not an exception: ``converged`` is False and ``message`` says
        how close the best flight came and, for orbits, how much delta-v is missing.
    """
    from . import _as_mission
    fl = _free_list(free)
    cb = _print_iteration if progress is True else (progress or None)
    d = _core.solve_targets(_as_mission(mission), fl, _condition_list(targets), int(max_iterations), jacobian, cb)
    return TargetResult(d, [p for p, _, _ in fl])


# ---- writing a changed mission back as a mission file ----------------------------------------
_STORED_AS = {  # path leaf -> file keys it replaces (a file may give a diameter instead of an area)
    "reference_area_m2": ("diameter_m",),
    "nozzle_exit_area_m2": ("nozzle_exit_diameter_m",),
}


def _set_path(doc: Dict[str, Any], path: str, value: float) -> None:
    node: Any = doc
    parts = path.split(".")
    for part in parts[:-1]:
        if "[" in part:
            name, idx = part[:-1].split("[")
            lst = node.setdefault(name, [])
            node = lst[int(idx) - 1] if isinstance(lst, list) else lst
        else:
            nxt = node.get(part)
            if nxt is None:
                nxt = node[part] = {}
            node = nxt
    leaf = parts[-1]
    for alt in _STORED_AS.get(leaf, ()):
        node.pop(alt, None)
    node[leaf] = float(value)


def _rebase_files(node: Any, src_dir: str, dst_dir: str) -> None:
    if isinstance(node, dict):
        for k, v in node.items():
            if isinstance(v, str) and (k == "file" or k.endswith("_file")) and not os.path.isabs(v):
                node[k] = os.path.relpath(os.path.join(src_dir, v), dst_dir)
            else:
                _rebase_files(v, src_dir, dst_dir)
    elif isinstance(node, list):
        for v in node:
            _rebase_files(v, src_dir, dst_dir)


def save_mission(mission: "_core.Mission", path: "Union[str, os.PathLike[str]]",
                 changed: Optional[Mapping[str, float]] = None) -> None:
    """Writes `mission` as a mission file: its source file with the `changed` key paths set.

    The mission must have been loaded from a file (``mission.source_file``); table files it
    names are referred to relative to the new file. `changed` defaults to every differentiable
    field whose value differs from the source file's. The text is checked by loading it back
    before it replaces `path` (written under a temporary name, then renamed).
    """
    src = mission.source_file
    if not src:
        raise ValueError("save_mission needs a mission loaded from a file (mission.source_file is empty)")
    try:
        import tomllib  # Python >= 3.11
    except ImportError:  # pragma: no cover
        raise RuntimeError("save_mission needs Python 3.11 or later (tomllib)") from None
    with open(src, "rb") as f:
        doc = tomllib.load(f)
    if changed is None:
        from . import load_mission
        original = {p["path"]: p["value"] for p in parameters(load_mission(src))}
        changed = {p["path"]: p["value"] for p in parameters(mission)
                   if p["differentiable"] and original.get(p["path"]) != p["value"]}
    for key, value in changed.items():
        _set_path(doc, key, value)
    dst = os.fspath(path)
    dst_dir = os.path.dirname(os.path.abspath(dst))
    _rebase_files(doc, os.path.dirname(os.path.abspath(src)), dst_dir)
    text = _toml.dumps(doc)
    from . import load_mission_string
    check = load_mission_string(text, dst_dir, dst)  # raises ConfigError before anything is written
    for key, value in changed.items():
        if abs(get_parameter(check, key) - value) > 1e-9 * max(1.0, abs(value)):
            raise ValueError(f"{key}: the written file reads back {get_parameter(check, key)}, not {value}")
    tmp = dst + ".part"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, dst)
