"""Mission configuration in Python: reading, editing (edits stick), validation, dict missions."""

from __future__ import annotations

import math

import numpy as np
import pytest

import mslv
from conftest import DEFAULT_MISSION, G0


def test_loaded_values_match_the_file(default_mission):
    m = default_mission
    assert m.name == "mslv_default"
    assert m.source_file.endswith("mslv_default.toml")
    assert len(m.vehicle.stages) == 3 and len(m.flight.phases) == 5
    s1 = m.vehicle.stages[0]
    assert (s1.name, s1.inert_mass_kg, s1.propellant_mass_kg, s1.isp_vac_s) == ("S1", 1000.0, 9000.0, 275.0)
    assert s1.thrust_vac_N == 280e3
    assert s1.reference_area_m2 == pytest.approx(math.pi * 1.4 ** 2 / 4, rel=1e-15)
    assert m.vehicle.payload_mass_kg == 200.0
    assert m.vehicle.liftoff_mass_kg == 14240.0
    assert m.launch.latitude_deg == pytest.approx(5.2, rel=1e-14)
    assert m.launch.azimuth_rad == pytest.approx(math.pi / 2, rel=1e-15)
    assert isinstance(m.gravity, mslv.J2GravityConfig)
    assert isinstance(m.atmosphere, mslv.Us76AtmosphereConfig)
    gp = m.flight.phases[1].steering
    assert isinstance(gp, mslv.GammaProgramConfig)
    assert (gp.mu1, gp.mu2) == (0.06, 0.9)
    assert gp.gamma_end_deg == pytest.approx(30.0, rel=1e-14)
    assert gp.alpha_max_deg == pytest.approx(8.0, rel=1e-14)
    assert gp.gamma_start_deg is None
    assert m.flight.phases[0].end[0].name == "altitude_m" and m.flight.phases[0].end[0].value == 200.0
    assert m.flight.jettison_events[0].item == "fairing"
    assert m.flight.jettison_events[0].when.kind == mslv.Trigger.Kind.heat_flux_below_W_m2


def test_edits_of_list_elements_and_nested_objects_stick(default_mission):
    m = default_mission
    m.vehicle.stages[0].isp_vac_s = 285.0
    assert m.vehicle.stages[0].isp_vac_s == 285.0
    m.stages[1].propellant_mass_kg = 2500.0           # the Mission.stages shortcut is the same list
    assert m.vehicle.stages[1].propellant_mass_kg == 2500.0
    m.flight.phases[1].steering.gamma_end_deg = 28.0  # a variant alternative, by reference
    assert m.flight.phases[1].steering.gamma_end_rad == pytest.approx(math.radians(28.0), rel=1e-15)
    m.phases[1].pitch_kick_deg = 1.0
    assert m.flight.phases[1].pitch_kick_rad == pytest.approx(math.radians(1.0), rel=1e-15)
    m.flight.phases[0].end[0].value = 300.0
    assert m.flight.phases[0].end[0].value == 300.0
    m.launch.azimuth_deg = 100.0
    assert m.launch.azimuth_rad == pytest.approx(math.radians(100.0), rel=1e-15)
    m.vehicle.stages[2].aerodynamics.drag = mslv.ConstantDragConfig(cd=0.4)
    m.vehicle.stages[2].aerodynamics.drag.cd = 0.45
    assert m.vehicle.stages[2].aerodynamics.drag.cd == 0.45
    m.gravity = mslv.PointMassGravityConfig()
    assert isinstance(m.gravity, mslv.PointMassGravityConfig)
    # whole-list assignment from Python lists
    m.flight.phases[0].end = [mslv.Trigger("altitude_m", 250.0)]
    assert [(t.name, t.value) for t in m.flight.phases[0].end] == [("altitude_m", 250.0)]
    m.validate()
    # a copy is independent
    c = m.copy()
    c.vehicle.stages[0].isp_vac_s = 200.0
    assert m.vehicle.stages[0].isp_vac_s == 285.0


def test_edited_isp_scales_ideal_delta_v_by_the_tsiolkovsky_ratio(default_mission):
    m = default_mission
    m0 = 200 + 1000 + 9000 + 350 + 2800 + 90 + 700 + 100  # payload, stages, fairing: 14240 kg
    mf = m0 - 9000
    before = mslv.vehicle_info(m)[0]
    assert before.ignition_mass_kg == m0 and before.burnout_mass_kg == mf
    assert before.ideal_delta_v_mps == pytest.approx(275.0 * G0 * math.log(m0 / mf), rel=1e-14)
    assert before.thrust_to_weight == pytest.approx(280e3 / (m0 * G0), rel=1e-14)
    m.vehicle.stages[0].isp_vac_s = 285.0
    after = mslv.vehicle_info(m)[0]
    assert after.ideal_delta_v_mps / before.ideal_delta_v_mps == pytest.approx(285.0 / 275.0, rel=1e-14)
    # ... and the simulated ideal delta-v of stage 1 (its burn ends at S1 separation, event 2)
    for isp, mission in ((275.0, mslv.load_mission(DEFAULT_MISSION)), (285.0, m)):
        r = mslv.simulate(mission)
        t = r.trajectory
        row = int(np.flatnonzero(t["event"] == 2)[0])  # the before-row of the separation
        assert t["mass_kg"][row] == pytest.approx(mf, rel=1e-9)
        assert t["ideal_delta_v_m_s"][row] == pytest.approx(isp * G0 * math.log(m0 / mf), rel=1e-7)


def test_edit_changes_the_flight(default_mission, default_result):
    m = default_mission
    m.vehicle.payload_mass_kg = 150.0
    r = mslv.simulate(m)
    assert r.summary["final_state"]["mass_kg"] == pytest.approx(default_result.summary["final_state"]["mass_kg"] - 50.0,
                                                                abs=1e-6)
    assert r.summary["orbit"]["apogee_alt_m"] != default_result.summary["orbit"]["apogee_alt_m"]


def test_validate_gives_the_file_loader_message(tmp_path, default_mission):
    m = default_mission
    m.vehicle.stages[0].isp_vac_s = -3.0
    with pytest.raises(mslv.ConfigError) as code_err:
        m.validate()
    text = DEFAULT_MISSION.read_text().replace("isp_vac_s = 275.0", "isp_vac_s = -3", 1)
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace('"../aero/mv_cd.csv"', f'"{DEFAULT_MISSION.parent.parent / "aero" / "mv_cd.csv"}"'))
    with pytest.raises(mslv.ConfigError) as file_err:
        mslv.load_mission(bad)
    assert code_err.value.key == file_err.value.key == "vehicle.stage[1].isp_vac_s"
    assert code_err.value.detail == file_err.value.detail == "invalid value -3: must be > 0 and <= 10000 s"
    assert code_err.value.file == "" and code_err.value.line == 0
    assert file_err.value.file == str(bad) and file_err.value.line > 0
    # the Simulation validates too, with the same message
    with pytest.raises(mslv.ConfigError) as sim_err:
        mslv.Simulation(m)
    assert sim_err.value.key == "vehicle.stage[1].isp_vac_s"
    assert sim_err.value.detail == code_err.value.detail


def _small_mission_dict():
    return {
        "name": "dict_mission",
        "launch": {"latitude_deg": 5.2, "longitude_deg": -52.8, "azimuth_deg": 90.0},
        "vehicle": {
            "payload_mass_kg": 1000.0,
            "stage": [
                {"name": "first", "inert_mass_kg": 10000.0, "propellant_mass_kg": 90000.0, "isp_vac_s": 300.0,
                 "thrust_vac_N": 2.0e6, "nozzle_exit_diameter_m": 1.8, "diameter_m": 3.0,
                 "aero": {"drag": "paper", "lift_slope_per_rad": 2.0}},
                {"name": "second", "inert_mass_kg": 2000.0, "propellant_mass_kg": 20000.0, "isp_vac_s": 340.0,
                 "thrust_vac_N": 4.0e5, "diameter_m": 2.5, "aero": {"drag": "constant", "cd": 0.3}},
            ],
            "jettison": [{"name": "fairing", "mass_kg": 500.0}],
        },
        "flight": {
            "max_time_s": 2000.0,
            "phase": [
                {"name": "vertical rise", "thrust": True, "steering": {"law": "vertical"}, "end": {"altitude_m": 200.0}},
                {"name": "gravity turn", "thrust": True, "pitch_kick_deg": 0.5, "separate": True},
                {"name": "upper stage", "thrust": True,
                 "steering": {"law": "gamma_program", "mu1": 0.05, "mu2": 0.8, "gamma_end_deg": 0.0},
                 "end": {"apogee_altitude_m": 300e3}},
            ],
            "jettison": [{"item": "fairing", "when": {"heat_flux_below_W_m2": 1135.0}}],
        },
        "integrator": {"rtol": 1e-9, "max_step_s": None},
        "output": {"dt_s": 1.0},
    }


def test_mission_from_dict_goes_through_the_loader():
    d = _small_mission_dict()
    text = mslv.mission_to_toml(d)
    assert "[[vehicle.stage]]" in text and "[vehicle.stage.aero]" in text and "max_step_s" not in text
    m = mslv.mission_from_dict(d)
    assert m.name == "dict_mission"
    assert [s.name for s in m.vehicle.stages] == ["first", "second"]
    assert m.vehicle.stages[0].reference_area_m2 == pytest.approx(math.pi * 9.0 / 4.0, rel=1e-15)
    assert m.vehicle.stages[0].nozzle_exit_area_m2 == pytest.approx(math.pi * 1.8 ** 2 / 4.0, rel=1e-15)
    assert isinstance(m.vehicle.stages[1].aerodynamics.drag, mslv.ConstantDragConfig)
    assert m.flight.phases[2].steering.mu2 == 0.8
    assert m.integrator.rtol == 1e-9
    # the same as the TOML text loaded directly
    m2 = mslv.load_mission_string(text, name="dict_mission.toml")
    r1, r2 = mslv.simulate(m), mslv.simulate(m2)
    assert np.array_equal(r1.trajectory["alt_m"], r2.trajectory["alt_m"])
    assert r1.summary["status"] in ("orbit", "suborbital")
    # simulate() accepts the dict itself
    assert np.array_equal(mslv.simulate(d).trajectory["speed_m_s"], r1.trajectory["speed_m_s"])


def test_mission_dict_errors_name_the_key():
    d = _small_mission_dict()
    d["vehicle"]["stage"][1]["isp_vac_s"] = 0.0
    with pytest.raises(mslv.ConfigError) as e:
        mslv.mission_from_dict(d)
    assert e.value.key == "vehicle.stage[2].isp_vac_s"
    assert "invalid value 0: must be > 0" in str(e.value)
    d = _small_mission_dict()
    d["output"] = {"dt": 1.0}
    with pytest.raises(mslv.ConfigError) as e:
        mslv.mission_from_dict(d)
    assert e.value.key == "output.dt" and "did you mean 'dt_s'?" in str(e.value)
    with pytest.raises(TypeError, match="cannot write"):
        mslv.mission_to_toml({"name": object()})


def test_building_a_mission_in_code(default_mission):
    m = mslv.Mission(name="code")
    m.vehicle.payload_mass_kg = 10.0
    m.vehicle.stages.append(mslv.StageConfig(name="only", inert_mass_kg=100.0, propellant_mass_kg=900.0,
                                             isp_vac_s=250.0, thrust_vac_N=30e3, reference_area_m2=0.5))
    m.flight.phases = [mslv.PhaseConfig(name="up", thrust=True, steering=mslv.VerticalRiseConfig())]
    m.validate()
    r = mslv.simulate(m)
    t = r.trajectory
    m0, mf = 1010.0, 110.0
    assert r.events[0].trigger == "depletion"
    assert r.events[0].mass_before_kg == pytest.approx(mf, rel=1e-9)
    assert r.events[0].t_s == pytest.approx(900.0 * 250.0 * G0 / 30e3, rel=1e-7)
    # a state integral: exact up to the accumulated integration error (rtol 1e-8 per step)
    assert t["ideal_delta_v_m_s"][-1] == pytest.approx(250.0 * G0 * math.log(m0 / mf), rel=1e-6)
    with pytest.raises(TypeError, match="unexpected keyword argument 'isp'"):
        mslv.StageConfig(isp=3.0)


def test_thrust_vac_none_keeps_a_curve_and_explains_itself():
    m = mslv.load_mission(str(DEFAULT_MISSION))
    stage = m.vehicle.stages[0]
    with pytest.raises(mslv.ConfigError, match="has no thrust curve to use instead; set thrust_curve"):
        stage.thrust_vac_N = None
    assert stage.thrust_vac_N is not None  # unchanged
    stage.thrust_curve = mslv.Table1D([0.0, 10.0, 80.0], [9.0e5, 1.0e6, 8.0e5])
    assert stage.thrust_vac_N is None
    stage.thrust_vac_N = None  # a curve: nothing to do
    assert list(stage.thrust_curve.y) == [9.0e5, 1.0e6, 8.0e5]
    stage.thrust_vac_N = 1.2e6
    assert stage.thrust_vac_N == 1.2e6
