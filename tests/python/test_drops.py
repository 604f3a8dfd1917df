"""Drop zones: every spent stage and jettisoned item is flown to the ground, and its impact
point agrees with an independent integration (scipy DOP853 in Earth-fixed Cartesian
coordinates, written here from Newton's law in a rotating frame: no mslv code) of the same body
from the same separation state, with the same drag and the paper's two-layer exponential
density written out below."""

from __future__ import annotations

import math

import numpy as np
import pytest

import mslv

from conftest import DEFAULT_MISSION

scipy_integrate = pytest.importorskip("scipy.integrate")


def _density(h: float) -> float:
    # The paper's two layers (eq. 4g as corrected in docs/theory.md): base 0 m and 9144 m.
    if h > 9144.0:
        return 1.7523 * math.exp(-h / 6705.6)
    return 1.2256 * math.exp(-h / 9144.0)


def _fall(mission, drop) -> dict:
    """Impact of `drop` (a summary['drops'] entry) by direct integration."""
    R, mu, w = mission.earth.radius_m, mission.earth.mu_m3ps2, mission.earth.rotation_radps
    sep = drop["separation"]
    lat, lon = math.radians(sep["lat_deg"]), math.radians(sep["lon_deg"])
    g, chi, V = math.radians(sep["gamma_deg"]), math.radians(sep["chi_deg"]), sep["speed_m_s"]
    r = R + sep["alt_m"]
    up = np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])
    east = np.array([-math.sin(lon), math.cos(lon), 0.0])
    north = np.cross(up, east)
    v0 = V * (math.cos(g) * math.cos(chi) * north + math.cos(g) * math.sin(chi) * east + math.sin(g) * up)
    bc = drop["cd"] * drop["area_m2"] / drop["mass_kg"]
    omega = np.array([0.0, 0.0, w])

    def f(_t, y):
        p, v = y[:3], y[3:]
        rn = np.linalg.norm(p)
        a = -mu * p / rn**3 - 0.5 * _density(rn - R) * np.linalg.norm(v) * v * bc
        a -= 2.0 * np.cross(omega, v) + np.cross(omega, np.cross(omega, p))
        return np.concatenate([v, a])

    def ground(_t, y):
        return np.linalg.norm(y[:3]) - R
    ground.terminal, ground.direction = True, -1
    # The velocity's absolute tolerance is what binds near the ground (a light body at its terminal
    # speed, tens of m/s): 1e-6 m/s there left the reference's impact speed 1.7e-6 off its
    # converged value on some machines (numpy's SIMD paths change the round-off); 1e-10 m/s
    # converges it (rtol 1e-12 and 1e-13 agree to 1e-13).
    sol = scipy_integrate.solve_ivp(f, (0.0, 20000.0), np.concatenate([r * up, v0]), method="DOP853",
                                    rtol=1e-12, atol=[1e-6] * 3 + [1e-10] * 3, events=ground)
    assert sol.status == 1, "the reference fall did not reach the ground"
    p, v = sol.y_events[0][0][:3], sol.y_events[0][0][3:]
    return {"t_s": drop["separation"]["t_s"] + sol.t_events[0][0],
            "lat_deg": math.degrees(math.asin(p[2] / np.linalg.norm(p))),
            "lon_deg": math.degrees(math.atan2(p[1], p[0])), "speed_m_s": float(np.linalg.norm(v))}


@pytest.fixture(scope="module")
def flown():
    m = mslv.load_mission(str(DEFAULT_MISSION))
    m.atmosphere = mslv.ExponentialAtmosphereConfig()  # the paper's layers
    m.gravity = mslv.PointMassGravityConfig()
    for s in m.stages:
        s.drop_cd = 0.8
    m.vehicle.jettison_items[0].drop_cd = 1.3
    m.vehicle.jettison_items[0].drop_area_m2 = 2.0
    m.integrator.drop_rtol = 1e-11
    return m, mslv.simulate(m)


def test_every_dropped_body_lands_where_an_independent_integration_puts_it(flown):
    m, r = flown
    drops = r.summary["drops"]
    assert [d["name"] for d in drops] == ["S1", "fairing", "S2"]
    assert [d["kind"] for d in drops] == ["stage", "item", "stage"]
    assert drops[1]["cd"] == 1.3 and drops[1]["area_m2"] == 2.0
    assert drops[0]["area_m2"] == pytest.approx(m.stages[0].reference_area_m2, rel=1e-15)
    for d in drops:
        assert d["impacted"], d["message"]
        ref = _fall(m, d)
        # 1e-7 deg is 1.1 cm on the ground; 1 ms of a fall of several minutes.
        assert d["lat_deg"] == pytest.approx(ref["lat_deg"], abs=1e-7), d["name"]
        assert d["lon_deg"] == pytest.approx(ref["lon_deg"], abs=1e-7), d["name"]
        assert d["t_s"] == pytest.approx(ref["t_s"], abs=1e-3), d["name"]
        assert d["speed_m_s"] == pytest.approx(ref["speed_m_s"], rel=1e-6), d["name"]
        assert d["t_s"] > d["separation"]["t_s"] + 60.0


def test_masses_and_event_table(flown):
    m, r = flown
    drops = r.summary["drops"]
    s1, s2 = m.stages[0], m.stages[1]
    # A stage leaves with its inert mass and the propellant it did not burn (depletion: none).
    assert drops[0]["mass_kg"] == pytest.approx(s1.inert_mass_kg, rel=1e-12)
    assert drops[2]["mass_kg"] == pytest.approx(s2.inert_mass_kg, rel=1e-12)
    assert drops[1]["mass_kg"] == m.vehicle.jettison_items[0].mass_kg
    table = r.simulation.event_table
    flight = r.events
    assert len(table) == len(flight) + 3
    assert flight[-1].trigger != "drop_impact"
    impacts = table[len(flight):]
    assert [e.name for e in impacts] == ["impact S1", "impact fairing", "impact S2"]
    for e, d in zip(impacts, drops):
        assert e.trigger == "drop_impact"
        assert e.t_s == d["t_s"] and e.lat_deg == pytest.approx(d["lat_deg"], abs=1e-12)
        assert e.alt_m == 0.0
    # The range from the pad is the great-circle distance on the sphere.
    la0, lo0 = m.launch.latitude_rad, m.launch.longitude_rad
    la, lo = math.radians(drops[2]["lat_deg"]), math.radians(drops[2]["lon_deg"])
    c = math.sin(la0) * math.sin(la) + math.cos(la0) * math.cos(la) * math.cos(lo - lo0)
    assert drops[2]["range_m"] == pytest.approx(m.earth.radius_m * math.acos(c), rel=1e-9)


def test_drops_can_be_switched_off_and_cost_nothing_then():
    m = mslv.load_mission(str(DEFAULT_MISSION))
    m.output.drop_impacts = False
    r = mslv.simulate(m)
    assert r.summary["drops"] == []
    assert len(r.simulation.event_table) == len(r.events)


def test_drop_settings_are_checked():
    m = mslv.load_mission(str(DEFAULT_MISSION))
    m.stages[0].drop_cd = -1.0
    with pytest.raises(mslv.ConfigError, match=r"vehicle\.stage\[1\]\.drop\.cd"):
        m.validate()
    with pytest.raises(mslv.ConfigError, match=r"drop\.area"):
        text = DEFAULT_MISSION.read_text().replace('name = "S1"', 'name = "S1"\ndrop = { cd = 1.0, area = 2.0 }', 1)
        mslv.load_mission_string(text, str(DEFAULT_MISSION.parent), confine_tables=False)


def test_instantaneous_impact_point_is_where_a_vacuum_fall_lands():
    """In a near vacuum with point-mass gravity, the IIP column at a separation (a Kepler-orbit
    formula) and the dropped body's integrated fall (the full equations, ~no drag) must agree."""
    m = mslv.load_mission(str(DEFAULT_MISSION))
    m.atmosphere = mslv.ExponentialAtmosphereConfig()
    m.atmosphere.layers[0].density_kgpm3 = 1e-30
    m.atmosphere.layers[1].density_kgpm3 = 1e-30
    m.gravity = mslv.PointMassGravityConfig()
    for s in m.stages:
        s.drop_cd = 1e-9
    m.integrator.drop_rtol = 1e-11
    r = mslv.simulate(m)
    t = r.trajectory
    drops = {d["name"]: d for d in r.summary["drops"]}
    for e in r.events:
        if "separation" not in e.name:
            continue
        body = e.name.split(", ")[1].split(" ")[0]
        # The row just after the event: the state the stage left with.
        row = int(np.flatnonzero((t["t_s"] == e.t_s))[-1])
        d = drops[body]
        assert d["impacted"]
        assert t["iip_lat_deg"][row] == pytest.approx(d["lat_deg"], abs=1e-7), body
        assert t["iip_lon_deg"][row] == pytest.approx(d["lon_deg"], abs=1e-7), body
    # Before lift-off the IIP is the pad; in orbit there is none.
    assert t["iip_lat_deg"][0] == pytest.approx(math.degrees(m.launch.latitude_rad), abs=1e-9)
    assert math.isnan(t["iip_lat_deg"][-1]) == (r.summary["orbit"]["perigee_alt_m"] > 0)
