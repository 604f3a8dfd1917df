"""Testbed accessors from Python: the navigation state against numpy formulas, and snapshots that
restore a flight bit-identically (including one steered by a Python function)."""

import math

import numpy as np
import pytest

import mslv
from conftest import DEFAULT_MISSION


def _mission():
    m = mslv.load_mission(str(DEFAULT_MISSION))
    m.output.drop_impacts = False
    return m


def _quat_rotate(q, v):
    w, x, y, z = q
    u = np.array([x, y, z])
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


def test_navigation_state_matches_numpy():
    sim = mslv.Simulation(_mission())
    sim.advance_to(120.0)
    n = sim.navigation()
    s = sim.state
    assert n.t_s == 120.0
    # Sphere: geodetic = geocentric; the ECEF position is r times the radial unit vector.
    lat, lon = s.lat_rad, s.lon_rad
    up = np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])
    assert np.allclose(n.r_ecef_m, s.r_m * up, rtol=0, atol=1e-6)
    assert n.lat_deg == pytest.approx(math.degrees(lat), abs=1e-12)
    # NED velocity from speed, flight-path angle and heading.
    v, g, chi = s.speed_mps, s.gamma_rad, s.chi_rad
    ned = [v * math.cos(g) * math.cos(chi), v * math.cos(g) * math.sin(chi), -v * math.sin(g)]
    assert np.allclose(n.v_ned_mps, ned, rtol=0, atol=1e-9)
    # The body x axis in NED from the quaternion has the Euler pitch and yaw; pitch is the column.
    x_ned = _quat_rotate(n.q_ned_from_body, np.array([1.0, 0.0, 0.0]))
    assert math.degrees(-math.asin(x_ned[2])) == pytest.approx(n.pitch_deg, abs=1e-9)
    assert math.atan2(x_ned[1], x_ned[0]) == pytest.approx(n.yaw_rad, abs=1e-9)
    assert n.pitch_deg == pytest.approx(sim.flight_conditions().pitch_rad * 180 / math.pi, abs=1e-9)
    assert n.specific_force_body_mps2[0] == pytest.approx(sim.flight_conditions().axial_accel_mps2, rel=1e-12)
    assert np.linalg.norm(n.q_eci_from_body) == pytest.approx(1.0, abs=1e-15)
    assert "NavigationState(t_s=120.000" in repr(n)


def _same(a, b):
    assert a.status == b.status and a.time_s == b.time_s
    for name in a.trajectory_names:
        ca, cb = a.trajectory_column(name), b.trajectory_column(name)
        assert np.array_equal(ca, cb, equal_nan=True), name


def test_snapshot_restores_bit_identically():
    m = _mission()
    ref = mslv.Simulation(m)
    ref.run()
    a = mslv.Simulation(m)
    a.advance_to(200.0)
    snap = a.save_state()
    assert snap.t_s == 200.0 and snap.calls == 1
    a.run()
    _same(a, ref)
    b = mslv.Simulation(m)
    b.restore_state(snap)
    assert b.time_s == 200.0
    b.run()
    _same(b, ref)
    assert "Snapshot(t_s=200" in repr(snap)


def test_snapshot_with_a_python_steering_function():
    m = _mission()
    m.phases[1].steering = mslv.ExternalSteeringConfig()

    def steer(inp):
        return (math.radians(-1.0) * math.exp(-inp.phase_time_s / 20.0), 0.0, 1.0)

    ref = mslv.Simulation(m, steering=steer)
    ref.run()
    a = mslv.Simulation(m, steering=steer)
    a.advance_to(60.0)
    snap = a.save_state()
    b = mslv.Simulation(snap.mission, steering=steer)
    b.restore_state(snap)
    b.run()
    _same(b, ref)

    calls = [0]

    def impure(inp):
        calls[0] += 1
        return (math.radians(-1.0) + 1e-9 * calls[0], 0.0, 1.0)

    c = mslv.Simulation(m, steering=impure)
    c.advance_to(60.0)
    with pytest.raises(mslv.ConfigError, match="pure function"):
        c.restore_state(c.save_state())
    assert c.time_s == 60.0


def test_restore_around_a_steering_exception():
    m = _mission()
    m.phases[1].steering = mslv.ExternalSteeringConfig()

    def steer(inp):
        if inp.t_s > 40.0:
            raise ValueError("guidance offline")
        return (math.radians(-1.0), 0.0, 1.0)

    sim = mslv.Simulation(m, steering=steer)
    sim.advance_to(30.0)
    before = sim.save_state()
    with pytest.raises(mslv.SimulationError) as failed:
        sim.run()
    assert isinstance(failed.value.__cause__, ValueError)
    after = sim.save_state()
    sim.restore_state(before)  # rewound: it can fly again, and fails the same way
    assert sim.time_s == 30.0
    sim.navigation()
    with pytest.raises(mslv.SimulationError) as again:
        sim.run()
    assert isinstance(again.value.__cause__, ValueError)
    sim.restore_state(after)  # the failed flight itself: restored, but it cannot go on
    with pytest.raises(mslv.SimulationError, match="failed earlier"):
        sim.advance_to(100.0)
    sim.restore_state(before)
    assert sim.time_s == 30.0
