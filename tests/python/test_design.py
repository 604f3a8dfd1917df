"""Design tools from Python: key paths, sensitivities with named rows and columns, targeting,
optimisation (SLSQP on exact gradients and differential evolution), saving the solved mission,
and the ``mslv target`` / ``mslv optimise`` commands."""

from __future__ import annotations

import math
import subprocess

import numpy as np
import pytest

import mslv
from conftest import DATA, DEFAULT_MISSION

VEGA = DATA / "missions" / "vega.toml"


def test_key_paths_read_write_and_explain_mistakes():
    m = mslv.load_mission(DEFAULT_MISSION)
    assert mslv.get_parameter(m, "launch.azimuth_deg") == pytest.approx(90.0, rel=1e-15)
    mslv.set_parameter(m, "flight.phase[3].steering.gamma_end_deg", 27.5)
    assert m.flight.phases[2].steering.gamma_end_deg == pytest.approx(27.5, rel=1e-14)
    paths = {p["path"]: p for p in mslv.parameters(m)}
    assert paths["vehicle.stage[2].propellant_mass_kg"]["unit"] == "kg"
    assert paths["vehicle.stage[2].propellant_mass_kg"]["differentiable"]
    assert not paths["integrator.rtol"]["differentiable"]
    with pytest.raises(mslv.ConfigError, match=r"did you mean 'launch\.azimuth_deg'") as e:
        mslv.get_parameter(m, "launch.azimut_deg")
    assert e.value.key == "launch.azimut_deg"


def test_sensitivities_have_named_rows_and_columns_and_match_differences():
    m = mslv.load_mission(DEFAULT_MISSION)
    s = mslv.sensitivities(m, ["vehicle.payload_mass_kg", "flight.phase[3].steering.gamma_end_deg"])
    assert s.parameters == ["vehicle.payload_mass_kg", "flight.phase[3].steering.gamma_end_deg"]
    assert s.outputs == mslv.OUTPUT_NAMES and s.jacobian.shape == (len(mslv.OUTPUT_NAMES), 2)
    assert s.final_state.shape == (len(mslv.STATE_NAMES), 2)
    # the final mass moves one for one with the payload
    assert s["mass_kg", "vehicle.payload_mass_kg"] == pytest.approx(1.0, rel=1e-9)
    # a central difference of plain flights (tight tolerance) agrees
    fine = m.copy()
    fine.integrator.rtol = 1e-13
    h = 0.02
    a, b = fine.copy(), fine.copy()
    mslv.set_parameter(a, "flight.phase[3].steering.gamma_end_deg", 25.0 + h)
    mslv.set_parameter(b, "flight.phase[3].steering.gamma_end_deg", 25.0 - h)
    fd = (mslv.outputs(a)["apogee_alt_m"] - mslv.outputs(b)["apogee_alt_m"]) / (2 * h)
    assert s["apogee_alt_m", "flight.phase[3].steering.gamma_end_deg"] == pytest.approx(fd, rel=1e-5)
    df = s.to_pandas()
    assert df.loc["perigee_alt_m", "vehicle.payload_mass_kg"] == s["perigee_alt_m", "vehicle.payload_mass_kg"]
    with pytest.raises(mslv.ConfigError, match="not available"):
        mslv.sensitivities(m, ["integrator.rtol"])


def test_target_reaches_500_km_and_the_saved_mission_flies_it(tmp_path):
    m = mslv.load_mission(DEFAULT_MISSION)
    seen = []
    r = mslv.target(m, {"flight.phase[3].steering.gamma_end_deg": (5, 60), "vehicle.payload_mass_kg": (0, 600)},
                    {"perigee_alt_m": 500e3, "apogee_alt_m": 500e3}, progress=seen.append)
    assert r.converged, r.message
    assert len(r.history) <= 6 and len(seen) == len(r.history)
    assert r.history[0]["iteration"] == 0 and r.history[-1]["scaled_norm"] < r.history[0]["scaled_norm"]
    path = tmp_path / "solved.toml"
    r.save(path)
    flown = mslv.outputs(mslv.load_mission(path))  # an independent flight of the file written
    assert flown["perigee_alt_m"] == pytest.approx(500e3, abs=100)
    assert flown["apogee_alt_m"] == pytest.approx(500e3, abs=100)


def test_save_mission_writes_every_edited_numeric_field(tmp_path):
    """Non-differentiable fields edited through key paths are written too (they were dropped
    silently before), and a value the format refuses writes nothing."""
    m = mslv.load_mission(DEFAULT_MISSION)
    edits = {"vehicle.payload_mass_kg": 450.0, "integrator.rtol": 1e-9, "output.dt_s": 0.5,
             "vehicle.stage[2].thrust_scale": 1.02, "earth.radius_m": 6378137.0}
    for path, value in edits.items():
        mslv.set_parameter(m, path, value)
    out = tmp_path / "edited.toml"
    mslv.save_mission(m, out)
    again = mslv.load_mission(out)
    for path, value in edits.items():
        assert mslv.get_parameter(again, path) == pytest.approx(value, rel=1e-15), path
    untouched = mslv.load_mission(DEFAULT_MISSION)
    for p in mslv.parameters(untouched):  # nothing else moved
        if p["path"] not in edits:
            assert mslv.get_parameter(again, p["path"]) == p["value"], p["path"]
    # a coast phase cannot take a thrust-acceleration limit: the loader's error, no file
    bad = mslv.load_mission(DEFAULT_MISSION)
    coast = next(i + 1 for i, ph in enumerate(bad.flight.phases) if not ph.thrust)
    mslv.set_parameter(bad, f"flight.phase[{coast}].max_thrust_accel_g", 3.0)
    with pytest.raises(mslv.ConfigError, match="max_thrust_accel_g"):
        mslv.save_mission(bad, tmp_path / "bad.toml")
    assert not (tmp_path / "bad.toml").exists()


def test_unreachable_target_says_by_how_much():
    r = mslv.target(DEFAULT_MISSION, {"flight.phase[3].steering.gamma_end_deg": (5, 60), "vehicle.payload_mass_kg": (150, 600)},
                    {"perigee_alt_m": 2000e3, "apogee_alt_m": 2000e3})
    assert not r.converged
    assert "lacks about" in r.message and "lower bound" in r.message


def test_slsqp_and_differential_evolution_find_the_same_maximum_payload():
    free = {"vehicle.payload_mass_kg": (50, 500), "flight.phase[3].steering.gamma_end_deg": (10, 50)}
    targets = {"perigee_alt_m": (450e3, 100), "apogee_alt_m": (450e3, 100)}
    s = mslv.optimise(DEFAULT_MISSION, free, "vehicle.payload_mass_kg", targets=targets)
    assert s.success, s.message
    assert s.outputs["perigee_alt_m"] == pytest.approx(450e3, abs=100)
    d = mslv.optimise(DEFAULT_MISSION, free, "vehicle.payload_mass_kg", targets=targets, method="differential_evolution",
                      max_iterations=15, popsize=6, workers=2, seed=1)
    assert d.success, d.message
    assert d.objective == pytest.approx(s.objective, abs=0.05)
    assert d.runs > s.runs  # the global search pays in flights


def test_cli_target_and_optimise(tmp_path, mslv_cmd):
    out = tmp_path / "t"
    r = subprocess.run([mslv_cmd, "target", str(DEFAULT_MISSION), "-o", str(out), "--no-plots"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "iteration  0" in r.stderr and "targets reached" in r.stderr
    assert (out / "mission.toml").is_file() and (out / "trajectory.csv").is_file()
    flown = mslv.outputs(mslv.load_mission(out / "mission.toml"))
    assert flown["inclination_deg"] == pytest.approx(5.7, abs=1e-3)
    # no [optimise] section: exit 2 with a clear message
    r = subprocess.run([mslv_cmd, "optimise", str(DEFAULT_MISSION), "-o", str(tmp_path / "o")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "no [optimise] section" in r.stderr


def test_a_binding_max_q_limit_is_met_and_costs_payload():
    free = {"vehicle.payload_mass_kg": (50, 500), "flight.phase[2].steering.gamma_end_deg": (10, 60),
            "flight.phase[3].steering.gamma_end_deg": (5, 60), "flight.phase[2].pitch_kick_deg": (0.05, 3.0)}
    targets = {"perigee_alt_m": 400e3, "apogee_alt_m": 400e3}
    free_run = mslv.optimise(DEFAULT_MISSION, free, "vehicle.payload_mass_kg", targets=targets)
    limited = mslv.optimise(DEFAULT_MISSION, free, "vehicle.payload_mass_kg", targets=targets,
                            constraints={"max_q_Pa": (None, 53e3)})
    assert free_run.success and limited.success, (free_run.message, limited.message)
    assert free_run.outputs["max_q_Pa"] > 53.5e3          # the limit binds
    assert limited.outputs["max_q_Pa"] == pytest.approx(53e3, abs=2.0)
    assert limited.outputs["perigee_alt_m"] == pytest.approx(400e3, abs=100)
    assert limited.objective < free_run.objective         # and costs payload
    # an independent plain flight of the solved mission agrees
    # (to the integration tolerance: the optimiser's value may come from its sensitivity flight)
    assert mslv.outputs(limited.mission)["max_q_Pa"] == pytest.approx(limited.outputs["max_q_Pa"], rel=1e-7)
