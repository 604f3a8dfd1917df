"""The scipy baseline (bench/scipy_baseline.py) flies the same model as mslv.

The benchmark's speed ratios mean something only if the baseline integrates the same equations
with the same models, events and tolerances. These tests fly the default and VEGA missions with
both and compare:

- at a tight tolerance (rtol = 1e-11 for both): the same events in the same order at the same
  times, and the same injection state, to far better than either tool's own error at the
  mission's tolerance (the two then differ only by their integration errors);
- at the mission's own tolerance, with mslv-run's trajectory CSV: the same trajectory on the
  output grid (altitude, speed, flight-path angle, mass), within the integration tolerance.

Needs numpy and scipy (the test extra; a missing one fails the run) and the built engine: build/mslv-run and
build/bench/bench_mslv (`cmake --build build`), or MSLV_BUILD_DIR pointing at another build.
"""

import csv
import importlib.util
import json
import math
import os
import subprocess
import sys

import pytest

import numpy as np  # required (the test extra installs numpy and scipy): a missing one fails, never skips
import scipy  # noqa: F401

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("MSLV_BUILD_DIR", os.path.join(ROOT, "build"))
MSLV_RUN = os.path.join(BUILD, "mslv-run")
BENCH = os.path.join(BUILD, "bench", "bench_mslv")
MISSIONS = ["mslv_default", "vega"]


def _load_baseline():
    spec = importlib.util.spec_from_file_location("scipy_baseline", os.path.join(ROOT, "bench", "scipy_baseline.py"))
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


sb = _load_baseline()


def _need(exe):
    if not os.access(exe, os.X_OK):
        pytest.fail(f"{exe} not built (cmake --build build; or set MSLV_BUILD_DIR)")


def mission_path(name):
    return os.path.join(ROOT, "data", "missions", name + ".toml")


def injection_error(a, b, omega):
    """max(|dr|/|r|, |dv|/|v|) of the inertial injection states of two final-state dicts."""
    ra, va = (np.array(x) for x in sb.inertial(a["t_s"], a["r_m"], a["lon_rad"], a["lat_rad"], a["speed_m_s"],
                                                a["gamma_rad"], a["chi_rad"], omega))
    rb, vb = (np.array(x) for x in sb.inertial(b["t_s"], b["r_m"], b["lon_rad"], b["lat_rad"], b["speed_m_s"],
                                                b["gamma_rad"], b["chi_rad"], omega))
    return max(np.linalg.norm(ra - rb) / np.linalg.norm(rb), np.linalg.norm(va - vb) / np.linalg.norm(vb))


@pytest.fixture(scope="module", params=MISSIONS)
def tight(request):
    """Both tools at rtol = 1e-11."""
    _need(BENCH)
    name = request.param
    out = subprocess.run([BENCH, "single", mission_path(name), "--reps", "1", "--warmup", "0", "--rtol", "1e-11"],
                         check=True, capture_output=True, text=True).stdout
    mslv = json.loads(out)
    base = sb.Baseline(sb.load_mission(mission_path(name)))
    res = base.run(method="DOP853", rtol=1e-11)
    return name, mslv, res, base


def test_same_events_and_status(tight):
    name, mslv, res, _ = tight
    assert res.status == mslv["status"] == "orbit"
    assert [n for n, _, _ in res.events] == [e["name"] for e in mslv["events"]], name
    for (n, _, t), e in zip(res.events, mslv["events"]):
        assert abs(t - e["t_s"]) < 1e-4, f"{name}: event '{n}' at {t} s (scipy) and {e['t_s']} s (mslv)"


def test_same_injection_state(tight):
    name, mslv, res, base = tight
    fs = sb.final_state_dict(res)
    err = injection_error(mslv["final_state"], fs, base.m.earth["omega"])
    # measured 8e-10 (default) and 8e-9 (VEGA): the tools' own integration errors at 1e-11; a
    # model difference (a term, a table, an event) shows as 1e-5 or more
    assert err < 1e-7, f"{name}: injection states differ by {err:.2e} (relative)"
    assert abs(fs["mass_kg"] - mslv["final_state"]["mass_kg"]) < 1e-6
    assert abs(fs["t_s"] - mslv["final_state"]["t_s"]) < 1e-4


@pytest.mark.parametrize("name", MISSIONS)
def test_same_trajectory_on_the_output_grid(name, tmp_path):
    """At the mission's own tolerance, mslv-run's CSV against the baseline's t_eval grid."""
    _need(MSLV_RUN)
    traj = tmp_path / "traj.csv"
    subprocess.run([MSLV_RUN, mission_path(name), "-o", str(traj), "-q"], check=True)
    with open(traj) as f:
        rows = [r for r in csv.DictReader(f) if r["event"] == "0"]
    t_mslv = np.array([float(r["t_s"]) for r in rows])
    base = sb.Baseline(sb.load_mission(mission_path(name)))
    res = base.run(method="DOP853")
    idx = {round(t, 6): i for i, t in enumerate(res.grid_t)}
    common = [(i, idx[round(t, 6)]) for i, t in enumerate(t_mslv) if round(t, 6) in idx]
    assert len(common) > 0.95 * len(rows), "the output grids do not line up"
    Re = base.m.earth["R"]
    worst = {}
    for col, comp, scale in (("alt_m", sb.R, None), ("speed_m_s", sb.V, None), ("gamma_deg", sb.GAM, "deg"),
                             ("mass_kg", sb.M, None)):
        a = np.array([float(rows[i][col]) for i, _ in common])
        b = np.array([res.grid_y[comp, j] for _, j in common])
        if col == "alt_m":
            b = b - Re
        if scale == "deg":
            b = np.degrees(b)
        tol = {"alt_m": 5.0, "speed_m_s": 0.05, "gamma_deg": 2e-4, "mass_kg": 0.05}[col]
        worst[col] = float(np.max(np.abs(a - b)))
        assert worst[col] < tol, f"{name}: {col} differs by up to {worst[col]:.3g} on the grid (limit {tol})"
    print(f"{name}: largest differences on the grid at the mission tolerance: {worst}")


def test_us76_above_86_km_agrees_with_an_independent_integration(tmp_path):
    """mslv's US76 thermosphere (RK4 on its own grid, src/us76_atmosphere.cpp) against the
    baseline's (solve_ivp DOP853 per segment, 100 m Hermite cells), sampled along VEGA's flight to
    700 km: the same number-density equations integrated twice must give the same air. Each
    interpolant is within 5e-8 of a DOP853 solution at rtol 1e-13 from 86 to 150 km (its worst
    place is just below 110 km), and the two within 3.5e-8 of each other there: the 1e-6 bound
    has a margin of about 30."""
    _need(MSLV_RUN)
    traj = tmp_path / "air.csv"
    subprocess.run([MSLV_RUN, mission_path("vega"), "-q", "--dt", "0.5", "--columns",
                    "alt_m,density_kg_m3,pressure_Pa", "-o", str(traj)], check=True)
    sample = sb.Us76().make_sampler()
    rows = [r for r in csv.DictReader(open(traj)) if float(r["alt_m"]) > 86e3]
    assert len(rows) > 1000 and max(float(r["alt_m"]) for r in rows) > 600e3
    for r in rows:
        rho, p, _ = sample(float(r["alt_m"]))
        assert rho == pytest.approx(float(r["density_kg_m3"]), rel=1e-6), r["alt_m"]
        assert p == pytest.approx(float(r["pressure_Pa"]), rel=1e-6), r["alt_m"]
