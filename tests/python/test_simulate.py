"""simulate(), Result, the stepping Simulation and Python steering."""

from __future__ import annotations

import math

import numpy as np
import pytest

import mslv
from conftest import DEFAULT_MISSION


def test_default_mission_reaches_orbit(default_result):
    s = default_result.summary
    assert default_result.status == "orbit" == s["status"]
    assert s["orbit"]["perigee_alt_m"] > 100e3
    assert s["orbit"]["apogee_alt_m"] >= s["orbit"]["perigee_alt_m"]
    assert s["orbit"]["eccentricity"] < 0.05
    assert s["mission"] == "mslv_default"
    # budget closes: ideal - losses + frame terms - relative speed gain = residual, as the JSON
    # says, and the residual is integration error only
    b = s["delta_v_budget"]
    assert b["ideal_m_s"] > 8000.0
    closed = (b["ideal_m_s"] - b["gravity_loss_m_s"] - b["drag_loss_m_s"] - b["steering_loss_m_s"]
              - b["back_pressure_loss_m_s"] + b["frame_terms_m_s"] - b["relative_speed_gain_m_s"])
    assert closed == pytest.approx(b["residual_m_s"], abs=1e-9)
    assert abs(b["residual_m_s"]) < 1e-6 * b["ideal_m_s"]
    assert s["final_state"]["mass_kg"] == pytest.approx(200 + 90 + 0.0, abs=1.0)  # payload + S3 inert


def test_trajectory_is_numpy_by_column(default_result):
    t = default_result.trajectory
    assert t.names[:5] == ["t_s", "phase", "stage", "event", "alt_m"]
    assert len(t.names) == len(set(t.names)) >= 44
    n = t.rows
    assert n > 500
    for name in t:
        a = t[name]
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (n,)
    assert np.all(np.diff(t["t_s"]) >= 0.0)
    assert t.alt_m is t["alt_m"]
    assert t["t_s"][-1] == pytest.approx(default_result.summary["t_final_s"], rel=0, abs=1e-12)
    assert t["alt_m"][-1] == pytest.approx(default_result.summary["final_state"]["alt_m"], rel=1e-12)
    with pytest.raises(KeyError, match="no trajectory column 'nope'"):
        t["nope"]
    # events: the six of the default flight, in time order, with before/after values
    ev = default_result.events
    assert [e.stage_before for e in ev] == [1, 1, 2, 2, 3, 3]
    assert "S1 separation" in ev[1].name and ev[1].mass_after_kg < ev[1].mass_before_kg
    assert ev[1].mass_before_kg - ev[1].mass_after_kg == pytest.approx(1000.0, rel=1e-9)  # S1 inert mass
    assert all(a.t_s <= b.t_s for a, b in zip(ev, ev[1:]))
    assert ev[1].gamma_deg == pytest.approx(math.degrees(ev[1].gamma_rad), rel=1e-15)


def test_to_pandas(default_result):
    import pandas as pd  # required: scripts/test.sh installs the pandas extra
    df = default_result.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == default_result.trajectory.names
    assert len(df) == default_result.trajectory.rows
    assert np.array_equal(df["alt_m"].to_numpy(), default_result.trajectory["alt_m"])
    ev = default_result.events_to_pandas()
    # the flight's 6 events in time order, then the 3 dropped bodies' impacts (as events.csv)
    assert len(ev) == len(default_result.simulation.event_table) == 9
    assert ev["t_s"][:6].is_monotonic_increasing
    assert ev["name"][6:].str.startswith("impact ").all()


def test_events_to_pandas_has_the_columns_and_values_of_events_csv(default_result, tmp_path):
    import pandas as pd
    ev = default_result.events_to_pandas()
    paths = default_result.write(tmp_path)
    with open(paths["events"]) as f:
        header = f.readline().strip().split(",")
    assert list(ev.columns) == header  # speed_m_s, gamma_deg, ... as the file says (docs/outputs.md 2)
    from_file = pd.read_csv(paths["events"])
    assert ev["name"].tolist() == from_file["name"].tolist()
    for col in ("t_s", "speed_m_s", "gamma_deg", "alpha_before_deg", "lat_deg", "lon_deg"):
        assert np.array_equal(ev[col].to_numpy(), from_file[col].to_numpy()), col
    # and the physics: the events' own flight-path angle in degrees
    flight = ev[:len(default_result.events)]
    assert flight["gamma_deg"].to_numpy() == pytest.approx(np.degrees([e.gamma_rad for e in default_result.events]), rel=1e-12)


def test_stepping_gives_the_same_flight_as_run(default_result):
    sim = mslv.Simulation(mslv.load_mission(DEFAULT_MISSION))
    assert sim.status == mslv.Status.running and sim.time_s == 0.0
    t, alts = 0.0, []
    while sim.advance_to(t + 25.0) == mslv.Status.running:
        t += 25.0
        assert sim.time_s == pytest.approx(t, abs=1e-9)
        st, fc = sim.state, sim.flight_conditions()
        assert fc.alt_m == pytest.approx(st.r_m - 6378137.0, abs=1e-6)
        assert fc.x.mass_kg == st.mass_kg and fc.q_Pa >= 0.0
        alts.append(fc.alt_m)
    assert sim.finished and sim.status == mslv.Status.orbit
    assert alts[0] < alts[1] < alts[5]
    ref = default_result.trajectory
    got = mslv.Result(sim).trajectory
    assert got.names == ref.names
    for name in ref:
        assert np.array_equal(got[name], ref[name], equal_nan=True), name


def _external_mission(law):
    m = mslv.load_mission(DEFAULT_MISSION)
    m.flight.phases[3].steering = law  # the coast to apogee (a gravity turn in the file)
    return m


def test_python_steering_flies_like_the_cpp_law(default_result):
    calls = []

    def steer(inp: mslv.SteeringInput):
        calls.append(inp.t_s)
        return mslv.SteeringCommand(alpha_rad=0.0, beta_rad=0.0, throttle=1.0)

    r = mslv.simulate(_external_mission(mslv.ExternalSteeringConfig()), steering=steer)
    assert len(calls) > 100
    coast = default_result.events[4]  # "coast to apogee end"
    assert "coast" in coast.name
    # only during the coast phase (CVODE may try a step a little past the apogee root)
    assert default_result.events[3].t_s <= min(calls) and max(calls) < coast.t_s + 30.0
    for name in ("alt_m", "speed_m_s", "gamma_deg", "mass_kg", "downrange_m"):
        np.testing.assert_array_equal(r.trajectory[name], default_result.trajectory[name])
    # a tuple (alpha, beta, throttle) works as well
    r2 = mslv.simulate(_external_mission(mslv.ExternalSteeringConfig()), steering=lambda inp: (0.0, 0.0, 1.0))
    np.testing.assert_array_equal(r2.trajectory["alt_m"], default_result.trajectory["alt_m"])


def test_python_steering_changes_the_flight(default_result):
    # stage 1's turn flown by a Python law: a constant -0.5 deg angle of attack, turning the
    # velocity down (a positive one would turn it back up towards the singular gamma = 90 deg)
    m = mslv.load_mission(DEFAULT_MISSION)
    m.flight.phases[1].steering = mslv.ExternalSteeringConfig()
    r = mslv.simulate(m, steering=lambda inp: (math.radians(-0.5), 0.0, 1.0))
    t = r.trajectory
    alpha = t["alpha_deg"][(t["phase"] == 2) & (t["event"] == 0)]
    assert alpha.size > 50 and np.allclose(alpha, -0.5, rtol=0, atol=1e-12)
    sep = next(e for e in r.events if "S1 separation" in e.name)
    ref = next(e for e in default_result.events if "S1 separation" in e.name)
    assert sep.t_s == pytest.approx(ref.t_s, rel=1e-6)  # same burn time (depletion)
    assert abs(sep.gamma_deg - ref.gamma_deg) > 1.0      # but a different path


def test_external_law_needs_a_function():
    with pytest.raises(mslv.ConfigError, match="needs a callback"):
        mslv.Simulation(_external_mission(mslv.ExternalSteeringConfig()))
    with pytest.raises(TypeError, match="callable"):
        mslv.Simulation(_external_mission(mslv.ExternalSteeringConfig()), steering=3)


def test_steering_exception_becomes_simulation_error_with_its_cause():
    def steer(inp):
        if inp.t_s > 200.0:
            return 1.0 / 0.0
        return (0.0, 0.0, 1.0)

    sim = mslv.Simulation(_external_mission(mslv.ExternalSteeringConfig()), steering=steer)
    with pytest.raises(mslv.SimulationError) as e:
        sim.run()
    assert isinstance(e.value, RuntimeError)
    assert isinstance(e.value.__cause__, ZeroDivisionError)
    assert 200.0 < e.value.time_s < 260.0  # the first call past 200 s (coast steps are long)
    assert str(e.value) == ("steering callback raised ZeroDivisionError: float division by zero "
                            f"(at t = {e.value.time_s:.6f} s)")
    assert sim.failed
    with pytest.raises(mslv.SimulationError, match="failed earlier"):
        sim.advance_to(300.0)


def test_steering_returning_garbage_is_a_type_error_cause():
    sim = mslv.Simulation(_external_mission(mslv.ExternalSteeringConfig()), steering=lambda inp: "up")
    with pytest.raises(mslv.SimulationError, match="steering callback raised TypeError: .*SteeringCommand") as e:
        sim.run()
    assert isinstance(e.value.__cause__, TypeError)


def test_plan_warnings_are_issued_and_in_the_summary():
    import warnings as w

    m = mslv.load_mission(str(DEFAULT_MISSION))
    m.output.drop_impacts = False
    m.flight.jettison_events[0].when.value = 1e-12  # the fairing's trigger never fires
    with pytest.warns(mslv.PlanWarning, match="jettison item 'fairing' \\(100.0 kg\\) was never dropped"):
        r = mslv.simulate(m)
    assert r.summary["warnings"] == ["jettison item 'fairing' (100.0 kg) was never dropped: its trigger never fired"]
    with w.catch_warnings():
        w.simplefilter("error")  # the default mission itself warns of nothing
        r = mslv.simulate(mslv.load_mission(str(DEFAULT_MISSION)))
    b = r.summary["delta_v_budget"]
    assert b["gravity_loss_burn_m_s"] + b["gravity_loss_coast_m_s"] == pytest.approx(b["gravity_loss_m_s"], rel=1e-12)
    assert b["gravity_loss_coast_m_s"] == pytest.approx(630.6, abs=0.5)


def test_too_many_steps_at_the_vertical_says_why():
    # The steering of an old docs example: +1 deg of alpha turns the velocity back up to the
    # vertical, where the flight-path equations are singular; the error says so (not "try bdf").
    m = mslv.load_mission(str(DEFAULT_MISSION))
    m.phases[1].steering = mslv.ExternalSteeringConfig()
    m.integrator.max_steps = 20000
    with pytest.raises(mslv.SimulationError, match="turned back to the vertical \\(gamma = 90.000 deg\\)") as e:
        mslv.simulate(m, steering=lambda inp: (math.radians(1.0) if inp.alt_m > 1000.0 else 0.0, 0.0, 1.0))
    assert "phase 'S1 turn'" in str(e.value) and "bdf" not in str(e.value)
    # A tolerance too tight elsewhere keeps the general hint.
    m2 = mslv.load_mission(str(DEFAULT_MISSION))
    m2.integrator.max_steps = 300
    with pytest.raises(mslv.SimulationError, match="tolerance too tight, or a stiff flight; try method"):
        mslv.simulate(m2)
