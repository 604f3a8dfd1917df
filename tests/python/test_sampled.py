"""Sampled (zero-order-hold) commands from Python: set_command's keyword forms, its errors, and a
held attitude replaying an attitude table's value at each tick converging on the table's flight."""

import math
import os

import pytest

import mslv

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT = os.path.join(ROOT, "data", "missions", "mslv_default.toml")


def _third_stage_sampled():
    m = mslv.load_mission(DEFAULT)
    m.output.drop_impacts = False
    return m


def test_set_command_checks_its_arguments():
    m = _third_stage_sampled()
    m.phases[1].steering = mslv.SampledSteeringConfig()
    sim = mslv.Simulation(m)
    with pytest.raises(mslv.ConfigError, match="not both"):
        sim.set_command(alpha_deg=1.0, pitch_deg=30.0, yaw_deg=90.0)
    with pytest.raises(mslv.ConfigError, match="both pitch_deg and yaw_deg"):
        sim.set_command(pitch_deg=30.0)
    with pytest.raises(mslv.ConfigError, match="throttle"):
        sim.set_command(alpha_deg=0.0, throttle=2.0)
    with pytest.raises(TypeError):
        sim.set_command(1.0)  # keyword arguments only


def test_held_zero_alpha_is_the_gravity_turn():
    # Phase 2 of the default mission is a gamma program; flown instead as "sampled" with the
    # command held at alpha = 0 it is a gravity turn: the same flight as gravity_turn.
    m = _third_stage_sampled()
    gt = m.copy()
    m.phases[1].steering = mslv.SampledSteeringConfig()
    gt.phases[1].steering = mslv.GravityTurnConfig()
    sim = mslv.Simulation(m)
    t = 0.0
    while sim.advance_to(t) == mslv.Status.running:
        sim.set_command(alpha_deg=0.0, beta_deg=0.0)
        t += 0.1
    ref = mslv.simulate(gt)
    assert sim.command_changes == 0  # the default command is alpha = beta = 0 at full throttle
    a, b = sim.summary()["orbit"], ref.summary["orbit"]
    assert a["perigee_alt_m"] == pytest.approx(b["perigee_alt_m"], abs=0.5)
    assert math.isfinite(a["perigee_alt_m"])


def test_set_command_errors_are_in_degrees():
    m = _third_stage_sampled()
    m.phases[1].steering = mslv.SampledSteeringConfig()
    sim = mslv.Simulation(m)
    with pytest.raises(mslv.ConfigError, match="alpha_deg = 200"):
        sim.set_command(alpha_deg=200.0)
    with pytest.raises(mslv.ConfigError, match="pitch_deg"):
        sim.set_command(pitch_deg=95.0, yaw_deg=0.0)
