"""Wind from Python: the [wind] table as WindConfig, the wind columns against an independent
numpy evaluation of |v - w|, the configuration surviving pickling (the campaign's path to its
workers), and the speed scale as a mission parameter."""

import os
import pickle

import numpy as np

import mslv

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT = os.path.join(ROOT, "data", "missions", "mslv_default.toml")


def _windy():
    m = mslv.load_mission(DEFAULT)
    m.wind.alt_m = [0.0, 10000.0, 30000.0]
    m.wind.speed_mps = [5.0, 30.0, 12.0]
    m.wind.from_azimuth_rad = list(np.radians([280.0, 260.0, 200.0]))
    m.wind.gusts = [mslv.DiscreteGust(base_alt_m=8000.0, thickness_m=1200.0, speed_mps=10.0, from_azimuth_deg=0.0)]
    m.wind.turbulence = mslv.DrydenTurbulenceSpec(sigma_mps=1.5, seed=3)
    m.output.drop_impacts = False
    return m


def test_wind_columns_are_v_minus_w():
    m = _windy()
    assert not m.wind.calm()
    r = mslv.simulate(m)
    cols = r.trajectory
    v = np.asarray(cols["speed_m_s"])
    g = np.radians(np.asarray(cols["gamma_deg"]))
    c = np.radians(np.asarray(cols["chi_deg"]))
    wn = np.asarray(cols["wind_north_m_s"])
    we = np.asarray(cols["wind_east_m_s"])
    # Earth-relative velocity in north, east, up; the air moves horizontally.
    vel = np.stack([v * np.cos(g) * np.cos(c) - wn, v * np.cos(g) * np.sin(c) - we, v * np.sin(g)])
    airspeed = np.linalg.norm(vel, axis=0)
    np.testing.assert_allclose(cols["airspeed_m_s"], airspeed, rtol=1e-12, atol=1e-9)
    alt = np.asarray(cols["alt_m"])
    low = (alt > 100.0) & (alt < 7000.0)
    assert np.all(np.hypot(wn[low], we[low]) > 1.0)  # the profile is there ...
    high = alt > 35000.0
    np.testing.assert_allclose(np.hypot(wn[high], we[high]), 12.0, rtol=1e-12)  # ... and held above its top knot
    # q and Mach are on the airspeed.
    rho = np.asarray(cols["density_kg_m3"])
    np.testing.assert_allclose(cols["q_Pa"], 0.5 * rho * airspeed**2, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(cols["mach"], airspeed / np.asarray(cols["speed_of_sound_m_s"]), rtol=1e-10)


def test_wind_survives_pickling_and_moves_the_flight():
    m = _windy()
    back = pickle.loads(pickle.dumps(m))
    assert list(back.wind.speed_mps) == [5.0, 30.0, 12.0]
    assert back.wind.gusts[0].thickness_m == 1200.0
    assert back.wind.turbulence.seed == 3
    a, b = mslv.simulate(m).summary, mslv.simulate(back).summary
    assert a["orbit"]["perigee_alt_m"] == b["orbit"]["perigee_alt_m"]  # the same bits
    calm = mslv.load_mission(DEFAULT)
    calm.output.drop_impacts = False
    assert abs(mslv.simulate(calm).summary["orbit"]["perigee_alt_m"] - a["orbit"]["perigee_alt_m"]) > 100.0


def test_wind_parameters_are_key_paths():
    m = _windy()
    paths = {p["path"] for p in mslv.parameters(m)}
    assert {"wind.speed_scale", "wind.direction_offset_deg", "wind.gust[1].speed_m_s",
            "wind.turbulence.sigma_m_s"} <= paths
    mslv.set_parameter(m, "wind.speed_scale", 0.0)
    mslv.set_parameter(m, "wind.gust[1].speed_m_s", 0.0)
    m.wind.turbulence = None
    calm = mslv.load_mission(DEFAULT)
    calm.output.drop_impacts = False
    # A zero wind everywhere flies the calm trajectory to the integrator's tolerance (the wind path
    # rounds differently: |v - 0| by a square root): measured 3 mm, the engine's own error some cm.
    assert abs(mslv.simulate(m).summary["orbit"]["perigee_alt_m"]
               - mslv.simulate(calm).summary["orbit"]["perigee_alt_m"]) < 0.05
