"""Two Python threads simulate at once (the GIL is released); results equal the serial ones."""

from __future__ import annotations

import threading

import numpy as np

import mslv
from conftest import DATA


def test_two_threads_simulate_concurrently_and_match_serial():
    missions = [DATA / "missions" / "mslv_default.toml", DATA / "missions" / "vega.toml"]
    serial = [mslv.simulate(p) for p in missions]
    results = [None, None]
    errors = []
    barrier = threading.Barrier(2)

    def work(i):
        try:
            m = mslv.load_mission(missions[i])
            barrier.wait()
            for _ in range(3):  # several runs, so the two threads surely overlap
                results[i] = mslv.simulate(m)
        except BaseException as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for th in threads:
        th.start()
    for th in threads:
        th.join(timeout=300)
    assert not errors, errors
    for got, ref in zip(results, serial):
        assert got.trajectory.names == ref.trajectory.names
        for name in ref.trajectory:
            assert np.array_equal(got.trajectory[name], ref.trajectory[name], equal_nan=True), name
        assert got.summary["orbit"] == ref.summary["orbit"]
    assert serial[0].status == "orbit" and serial[1].status == "orbit"


def test_python_steering_in_two_threads():
    base = mslv.load_mission(DATA / "missions" / "mslv_default.toml")
    base.flight.phases[3].steering = mslv.ExternalSteeringConfig()
    ref = mslv.simulate(base, steering=lambda inp: (0.0, 0.0, 1.0))
    out = [None, None]

    def work(i):
        out[i] = mslv.simulate(base, steering=lambda inp: (0.0, 0.0, 1.0))

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for th in threads:
        th.start()
    for th in threads:
        th.join(timeout=300)
    for r in out:
        assert np.array_equal(r.trajectory["alt_m"], ref.trajectory["alt_m"])
