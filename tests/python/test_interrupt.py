"""Ctrl-C stops a long run: SIGINT to a process inside Simulation.run() raises KeyboardInterrupt."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import time

from conftest import DEFAULT_MISSION

# A coast in a 400 km orbit for 3 years of mission time: minutes of integration.
SCRIPT = textwrap.dedent(f"""
    import signal, sys, time, mslv
    signal.signal(signal.SIGINT, signal.default_int_handler)  # even if started with SIGINT ignored (nohup, cmd &)
    m = mslv.load_mission({str(DEFAULT_MISSION)!r})
    m.launch.altitude_m = 400e3
    m.launch.speed_mps = 7200.0
    m.launch.flight_path_angle_deg = 0.0
    m.flight.phases = [mslv.PhaseConfig(name="coast", thrust=False, steering=mslv.GravityTurnConfig(),
                                        end=[mslv.Trigger("duration_s", 1e8)])]
    m.flight.jettison_events = []
    m.flight.max_time_s = 1e8
    m.output.dt_s = 100.0
    m.integrator.max_steps = 10**9
    steering = None
    if EXTERNAL:
        m.flight.phases[0].steering = mslv.ExternalSteeringConfig()
        steering = lambda inp: (0.0, 0.0, 1.0)
    sim = mslv.Simulation(m, steering=steering)
    print("started", flush=True)
    t0 = time.perf_counter()
    try:
        sim.run()
        print("finished", flush=True)
    except KeyboardInterrupt:
        print(f"interrupted {{time.perf_counter() - t0:.3f}} {{sim.time_s:.1f}}", flush=True)
""")


def _interrupt(external: bool) -> str:
    code = SCRIPT.replace("EXTERNAL", str(external))
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "started"
        time.sleep(1.0)
        t_sig = time.perf_counter()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=30)
        latency = time.perf_counter() - t_sig
    finally:
        if p.poll() is None:
            p.kill()
    assert out.startswith("interrupted"), (out, err)
    assert latency < 5.0
    return out


def test_ctrl_c_stops_a_cpp_run():
    out = _interrupt(False)
    _, elapsed, t_sim = out.split()
    assert 0.5 < float(elapsed) < 10.0
    assert 0.0 < float(t_sim) < 1e8  # stopped mid-flight


def test_ctrl_c_stops_a_run_with_python_steering():
    # the coast flies the external law: the signal arrives while Python steering code runs
    out = _interrupt(True)
    assert out.startswith("interrupted")
