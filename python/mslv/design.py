"""Designing an ascent: mission fields by key path, exact sensitivities, targeting.

Key paths name numeric mission fields as mission files and error messages do, with 1-based
indices: ``launch.azimuth_deg``, ``vehicle.stage[2].propellant_mass_kg``,
``flight.phase[2].steering.gamma_end_deg``, ``flight.phase[4].end.duration_s``. Values are in the
path's unit (degrees for ``_deg``). See docs/targeting.md.
"""

from __future__ import annotations

import os
import sys
import threading
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core, _toml
from .errors import ConfigError, SimulationError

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
    """Flies `mission` once with exact sensitivities to `parameters` (key paths, at most 8).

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
            names_file = k in ("file", "thrust_curve", "throttle_curve") or k.endswith("_file")
            if isinstance(v, str) and names_file and not os.path.isabs(v):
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
    names are referred to relative to the new file. `changed` defaults to every numeric field
    (:func:`parameters`, differentiable or not: masses and thrusts as well as ``integrator.rtol``
    or ``output.dt_s``) whose value differs from the source file's; edits of other fields (column
    lists, model choices, file names) are not written: change the file for those. The text is
    checked by loading it back before it replaces `path` (all or nothing: a temporary, fsync,
    rename); a value the mission format refuses raises its ConfigError and writes nothing.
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
        changed = {p["path"]: p["value"] for p in parameters(mission) if original.get(p["path"]) != p["value"]}
    for key, value in changed.items():
        _set_path(doc, key, value)
    dst = os.fspath(path)
    dst_dir = os.path.dirname(os.path.abspath(dst))
    _rebase_files(doc, os.path.dirname(os.path.abspath(src)), dst_dir)
    text = _toml.dumps(doc)
    from . import load_mission_string
    check = load_mission_string(text, dst_dir, dst, confine_tables=False)  # raises ConfigError before anything is written
    for key, value in changed.items():
        if abs(get_parameter(check, key) - value) > 1e-9 * max(1.0, abs(value)):
            raise ValueError(f"{key}: the written file reads back {get_parameter(check, key)}, not {value}")
    from ._atomic import write_text
    write_text(dst, text)  # all or nothing


# ---- optimisation ----------------------------------------------------------------------------
class OptimiseResult:
    """What :func:`optimise` found.

    Attributes
    ----------
    success : bool
        The optimiser converged and the solution meets every condition and bound.
    message : str
    method : str
        ``"slsqp"`` or ``"differential_evolution"``.
    objective : float
        The objective's value at the solution (in its own unit, not negated).
    parameters : dict
        Solved value of each free path.
    mission : Mission
        The mission at the solution (save with :meth:`save`).
    outputs : dict
        The end-of-flight outputs at the solution.
    history : list of dict
        Per iteration (SLSQP) or generation (DE): ``iteration``, ``objective``, ``violation``
        (worst condition or bound violation in units of its tolerance), ``parameters``.
    runs : int
        Flights simulated; ``cpu_time_s`` their CPU time, ``wall_time_s`` the elapsed time.
    """

    def __init__(self, **kw: Any):
        self.__dict__.update(kw)

    def save(self, path: "Union[str, os.PathLike[str]]") -> None:
        save_mission(self.mission, path, self.parameters)

    def __repr__(self) -> str:
        return (f"OptimiseResult(method={self.method!r}, success={self.success}, objective={self.objective:.6g}, "
                f"{self.runs} flights)")


def _constraint_scale(name: str) -> float:
    """Unit an output's constraint is measured in for the optimisers: 10 default tolerances
    (1 km for altitudes, 0.1 m/s, 1e-3 deg, 10 Pa, ...)."""
    return 10.0 * _core.default_target_tolerance(name)


class _Problem:
    """Flights on demand for the optimisers, in scaled variables z = (p - p0) / scale, with a
    cache so the objective, its gradient and the constraints of one point share one flight."""

    def __init__(self, mission: Any, free: List[Tuple[str, float, float]], objective: str, maximise: bool,
                 targets: List[Tuple[str, float, float]], constraints: List[Tuple[str, float, float]]):
        self.mission = mission
        self.paths = [f[0] for f in free]
        self.lower = np.array([f[1] for f in free], dtype=float)
        self.upper = np.array([f[2] for f in free], dtype=float)
        self.p0 = np.array([get_parameter(mission, p) for p in self.paths])
        width = self.upper - self.lower
        self.scale = np.where(np.isfinite(width), width, np.maximum(np.abs(self.p0), 1.0))
        self.objective = objective
        self.sign = -1.0 if maximise else 1.0
        self.obj_is_path = objective not in OUTPUT_NAMES
        if self.obj_is_path and objective not in self.paths:
            get_parameter(mission, objective)  # a bad path raises ConfigError here
            raise ValueError(f"objective {objective!r} is a mission field that is not free: it would stay constant")
        self.targets = targets
        self.bounds = constraints
        for name, *_ in list(targets) + list(constraints):
            if name not in OUTPUT_NAMES:
                raise ValueError(f"unknown output {name!r} (outputs: {', '.join(OUTPUT_NAMES)})")
        self.cache: Dict[Tuple[float, ...], Any] = {}
        self.runs = 0
        self.cpu_time_s = 0.0
        self._lock = threading.Lock()  # the worker threads of differential evolution share the cache

    def p(self, z: np.ndarray) -> np.ndarray:
        return np.clip(self.p0 + np.asarray(z, dtype=float) * self.scale, self.lower, self.upper)

    def mission_at(self, z: np.ndarray) -> Any:
        m = self.mission.copy()
        for path, v in zip(self.paths, self.p(z)):
            set_parameter(m, path, v)
        return m

    def flight(self, z: np.ndarray, gradients: bool) -> Tuple[np.ndarray, Optional[np.ndarray]]:
        key = tuple(np.round(np.asarray(z, dtype=float), 15))
        hit = self.cache.get(key)
        if hit is not None and (hit[1] is not None or not gradients):
            return hit
        try:
            m = self.mission_at(z)
            d = _core.compute_sensitivities(m, self.paths) if gradients else _core.flight_outputs(m)
        except (ConfigError, SimulationError):
            # a trial point that cannot be flown (a value out of its range, a failed integration)
            nan = np.full(len(OUTPUT_NAMES), np.nan)
            return nan, (np.zeros((len(OUTPUT_NAMES), len(self.paths))) if gradients else None)
        y = np.asarray(d["values"], dtype=float)
        J = np.asarray(d["jacobian"], dtype=float).reshape(len(OUTPUT_NAMES), -1) * self.scale if gradients else None
        with self._lock:
            self.runs += 1
            self.cpu_time_s += d["cpu_time_s"]
            if len(self.cache) > 64:
                self.cache.clear()
            self.cache[key] = (y, J)
        return y, J

    def row(self, name: str) -> int:
        return OUTPUT_NAMES.index(name)

    def objective_value(self, z: np.ndarray, y: np.ndarray) -> float:
        if self.obj_is_path:
            return float(self.p(z)[self.paths.index(self.objective)])
        return float(y[self.row(self.objective)])

    def objective_gradient(self, J: np.ndarray) -> np.ndarray:
        if self.obj_is_path:
            g = np.zeros(len(self.paths))
            g[self.paths.index(self.objective)] = self.scale[self.paths.index(self.objective)]
            return g
        return J[self.row(self.objective)]

    def violation(self, y: np.ndarray) -> float:
        """Worst condition or bound violation, in units of its tolerance (<= 1: satisfied)."""
        worst = 0.0
        for name, value, tol in self.targets:
            t = tol if tol > 0 else _core.default_target_tolerance(name)
            worst = max(worst, abs(y[self.row(name)] - value) / t)
        for name, lo, hi in self.bounds:
            t = _core.default_target_tolerance(name)
            v = y[self.row(name)]
            worst = max(worst, (lo - v) / t if v < lo else (v - hi) / t if v > hi else 0.0)
        return worst


def _slsqp(prob: _Problem, z0: np.ndarray, max_iterations: int, history: List[Dict[str, Any]],
           report: Optional[Callable[[Dict[str, Any]], None]]) -> Any:
    from scipy.optimize import minimize
    obj_scale = max(abs(prob.objective_value(z0, prob.flight(z0, False)[0])), 1.0)

    def fun(z):
        y, J = prob.flight(z, True)
        return prob.sign * prob.objective_value(z, y) / obj_scale, prob.sign * prob.objective_gradient(J) / obj_scale

    cons = []
    for name, value, _tol in prob.targets:
        s, r = _constraint_scale(name), prob.row(name)
        cons.append({"type": "eq", "fun": lambda z, r=r, v=value, s=s: (prob.flight(z, True)[0][r] - v) / s,
                     "jac": lambda z, r=r, s=s: prob.flight(z, True)[1][r] / s})
    for name, lo, hi in prob.bounds:
        s, r = _constraint_scale(name), prob.row(name)
        if np.isfinite(hi):
            cons.append({"type": "ineq", "fun": lambda z, r=r, h=hi, s=s: (h - prob.flight(z, True)[0][r]) / s,
                         "jac": lambda z, r=r, s=s: -prob.flight(z, True)[1][r] / s})
        if np.isfinite(lo):
            cons.append({"type": "ineq", "fun": lambda z, r=r, l=lo, s=s: (prob.flight(z, True)[0][r] - l) / s,
                         "jac": lambda z, r=r, s=s: prob.flight(z, True)[1][r] / s})
    zb = list(zip((prob.lower - prob.p0) / prob.scale, (prob.upper - prob.p0) / prob.scale))

    recent: List[Tuple[float, float, np.ndarray]] = []

    class _Stationary(Exception):
        pass

    def callback(z):
        y, _ = prob.flight(z, True)
        it = {"iteration": len(history) + 1, "objective": prob.objective_value(z, y), "violation": prob.violation(y),
              "parameters": prob.p(z).tolist()}
        history.append(it)
        if report:
            report(it)
        # SLSQP can keep iterating on a converged point when the conditions leave no freedom:
        # stop when the objective has not moved (1e-7 relative) over 3 iterations on a feasible point
        # (its gradients come from integrations at rtol 1e-10: the last digits wander).
        recent.append((it["objective"], it["violation"], np.array(z, dtype=float)))
        if len(recent) >= 4:
            objs = [r[0] for r in recent[-4:]]
            if max(objs) - min(objs) <= 1e-7 * max(1.0, abs(objs[-1])) and recent[-1][1] <= 1e-2:
                raise _Stationary()

    try:
        res = minimize(fun, z0, jac=True, method="SLSQP", bounds=zb, constraints=cons, callback=callback,
                       options={"maxiter": max_iterations, "ftol": 1e-7})
    except _Stationary:
        from scipy.optimize import OptimizeResult
        res = OptimizeResult(x=recent[-1][2], success=True,
                             message="objective stationary (1e-7) on the conditions over 3 iterations")
    return res


def _print_step(it: Mapping[str, Any]) -> None:
    print(f"  {it.get('label', 'iteration')} {it['iteration']:3d}: objective {it['objective']:.9g}  "
          f"violation {it['violation']:.3g} tolerances", file=sys.stderr)


def optimise(mission: Any, free: FreeSpec, objective: str, *, maximise: bool = True,
             targets: Optional[TargetSpec] = None, constraints: Optional[Mapping[str, Tuple[Optional[float], Optional[float]]]] = None,
             method: str = "slsqp", max_iterations: int = 100, progress: Union[bool, Callable[[Dict[str, Any]], None]] = False,
             workers: int = 1, seed: Optional[int] = 0, popsize: int = 15, polish: bool = True) -> OptimiseResult:
    """Maximises (or minimises) an objective under end conditions and bounds on the outputs.

    Parameters
    ----------
    mission : Mission, str, path-like or dict
    free : list or dict
        Free key paths with bounds, as for :func:`target`. Differential evolution needs finite bounds.
    objective : str
        A free key path (``"vehicle.payload_mass_kg"``) or an output (``"mass_kg"``).
    maximise : bool
        False minimises (e.g. ``"vehicle.stage[1].propellant_mass_kg"``).
    targets : dict
        Equality conditions on outputs, as for :func:`target`.
    constraints : dict
        ``{output: (lower, upper)}`` bounds (``None`` = open), e.g. ``{"max_q_Pa": (None, 60e3)}``.
    method : "slsqp" or "differential_evolution"
        SLSQP (scipy) uses the exact gradients of one sensitivity flight per iteration.
        Differential evolution (scipy) is the global option: plain flights only, the conditions
        and bounds a penalty beyond 100 tolerances during the search; then (``polish``) the best
        member is brought onto the conditions by :func:`target` and finished with SLSQP.
    workers : int
        Differential evolution: flights in parallel on threads (the GIL is released while they fly).
    seed, popsize : differential evolution's seed and population size multiplier.

    Returns
    -------
    OptimiseResult
    """
    import time
    from . import _as_mission
    try:
        import scipy.optimize  # noqa: F401
    except ImportError:
        raise ImportError("mslv.optimise needs scipy: pip install 'mslv[optimise]' (or scipy)") from None
    m = _as_mission(mission)
    fl = _free_list(free)
    prob = _Problem(m, fl, objective, maximise, _condition_list(targets or {}),
                    [(k, -np.inf if v[0] is None else float(v[0]), np.inf if v[1] is None else float(v[1]))
                     for k, v in (constraints or {}).items()])
    report = _print_step if progress is True else (progress or None)
    history: List[Dict[str, Any]] = []
    t0 = time.perf_counter()
    z0 = np.zeros(len(fl))
    if method == "slsqp":
        res = _slsqp(prob, z0, max_iterations, history, report)
        z, ok, msg = res.x, bool(res.success), str(res.message)
    elif method == "differential_evolution":
        from concurrent.futures import ThreadPoolExecutor
        from scipy.optimize import differential_evolution
        if not (np.all(np.isfinite(prob.lower)) and np.all(np.isfinite(prob.upper))):
            raise ValueError("differential evolution needs finite bounds (min and max) on every free parameter")
        # Conditions and bounds as a penalty (in units of 100 tolerances beyond the band), so the
        # population's flights all go through the objective, which scipy maps onto the threads.
        obj_scale = max(abs(prob.objective_value(z0, prob.flight(z0, False)[0])), 1.0)

        def f(z):
            y, _ = prob.flight(z, False)
            excess = 0.0
            for name, value, tol in prob.targets:
                band = 100.0 * (tol if tol > 0 else _core.default_target_tolerance(name))
                excess += max(0.0, abs(y[prob.row(name)] - value) / band - 1.0)
            for name, lo, hi in prob.bounds:
                band = 100.0 * _core.default_target_tolerance(name)
                v = y[prob.row(name)]
                excess += max(0.0, (lo - v) / band, (v - hi) / band)
            value = prob.sign * prob.objective_value(z, y) / obj_scale + 10.0 * excess
            return value if np.isfinite(value) else 1e30  # a point that could not be flown

        zb = list(zip((prob.lower - prob.p0) / prob.scale, (prob.upper - prob.p0) / prob.scale))

        def callback(xk, convergence=None):
            y, _ = prob.flight(xk, False)
            it = {"label": "generation", "iteration": len(history) + 1, "objective": prob.objective_value(xk, y),
                  "violation": prob.violation(y), "parameters": prob.p(xk).tolist()}
            history.append(it)
            if report:
                report(it)

        with ThreadPoolExecutor(max_workers=max(1, int(workers))) as pool:
            res = differential_evolution(f, zb, maxiter=max_iterations, popsize=popsize, seed=seed, polish=False,
                                         updating="deferred", workers=pool.map, callback=callback, tol=1e-8)
        z, ok, msg = res.x, bool(res.success), str(res.message)
        if polish:
            if prob.targets:  # first back onto the conditions (damped Newton), then the local optimum
                m_best = prob.mission_at(z)
                t = target(m_best, fl, {n: (v, tol) for n, v, tol in prob.targets}, max_iterations=30)
                prob.runs += t.runs
                prob.cpu_time_s += t.cpu_time_s
                z = (np.array([t.parameters[p] for p in prob.paths]) - prob.p0) / prob.scale
            pres = _slsqp(prob, z, 100, history, report)
            z, ok, msg = pres.x, bool(pres.success), f"{msg}; polished with SLSQP: {pres.message}"
    else:
        raise ValueError(f"method must be 'slsqp' or 'differential_evolution' (got {method!r})")
    y, _ = prob.flight(z, False)
    viol = prob.violation(y)
    success = ok and viol <= 1.0
    if ok and viol > 1.0:
        msg += f"; but a condition or bound is missed by {viol:.3g} tolerances"
    sol = prob.mission_at(z)
    return OptimiseResult(success=success, message=msg, method=method, objective=prob.objective_value(z, y),
                          parameters={p: float(v) for p, v in zip(prob.paths, prob.p(z))}, mission=sol,
                          outputs=dict(zip(OUTPUT_NAMES, (float(v) for v in y))), history=history, runs=prob.runs,
                          cpu_time_s=prob.cpu_time_s, wall_time_s=time.perf_counter() - t0)
