"""mslv.run_batch: each row is the flight mslv.outputs flies alone; thread count does not matter;
a bad row is that row's error; progress can stop it."""
import math

import numpy as np
import pytest

import mslv


@pytest.fixture(scope="module")
def mission():
    return mslv.load_mission(mslv.data_path("missions", "mslv_default.toml"))


def test_rows_equal_single_flights_on_any_thread_count(mission):
    paths = ["vehicle.payload_mass_kg", "launch.azimuth_deg"]
    p0 = mslv.get_parameter(mission, paths[0])
    a0 = mslv.get_parameter(mission, paths[1])
    values = np.array([[p0, a0], [p0 + 4.0, a0 - 3.0], [p0 - 2.0, a0 + 7.0], [-10.0, a0]])
    one = mslv.run_batch(mission, paths, values, threads=1, progress=False)
    two = mslv.run_batch(mission, paths, values, threads=2, progress=False)
    assert len(one) == 4 and one.threads == 1 and two.threads == 2
    assert one.failed == 1 and "vehicle.payload_mass_kg" in one.error[3]
    assert math.isnan(one.results["perigee_alt_m"][3]) and one.status[3] == "running"
    for i in range(3):
        m = mslv.load_mission(mslv.data_path("missions", "mslv_default.toml"))
        for j, p in enumerate(paths):
            mslv.set_parameter(m, p, values[i, j])
        alone = mslv.outputs(m)
        for name, value in alone.items():
            assert one.results[name][i] == value, (i, name)
            assert two.results[name][i] == value, (i, name)
        assert one.status[i] == "orbit"
    # 4 kg more payload is 4 kg more mass at the last stage's depletion
    assert one.results["mass_kg"][1] - one.results["mass_kg"][0] == pytest.approx(4.0, abs=1e-9)


def test_progress_stops_and_errors_before_flying(mission):
    p0 = mslv.get_parameter(mission, "vehicle.payload_mass_kg")
    seen = []

    def progress(done, total):
        seen.append((done, total))
        return done < 1

    r = mslv.run_batch(mission, ["vehicle.payload_mass_kg"], np.full(30, p0), threads=1, progress=progress,
                       progress_interval_s=1e-4)
    assert seen and all(t == 30 for _, t in seen)
    assert 0 < r.failed < 30 and set(e for e in r.error if e) == {"not flown: stopped"}
    with pytest.raises(mslv.ConfigError, match="payload_mass_kg"):
        mslv.run_batch(mission, ["vehicle.payload_mass"], np.full((3, 1), p0))
    with pytest.raises(mslv.ConfigError):
        mslv.run_batch(mission, ["vehicle.payload_mass_kg", "launch.azimuth_deg"], np.full((3, 1), p0))


def test_to_pandas(mission):
    import pandas as pd  # the test extras install it
    p0 = mslv.get_parameter(mission, "vehicle.payload_mass_kg")
    df = mslv.run_batch(mission, ["vehicle.payload_mass_kg"], [[p0], [p0 + 1]], progress=False).to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == 2
    assert list(df["vehicle.payload_mass_kg"]) == [p0, p0 + 1]
    assert (df["status"] == "orbit").all()


def test_columns_subset_and_plots_what_it_can(tmp_path):
    m = mslv.load_mission(mslv.data_path("missions", "mslv_default.toml"))
    full = mslv.simulate(m)
    m.output.columns = ["alt_m", "t_s", "event", "phase", "stage"]
    some = mslv.simulate(m)
    assert list(some.trajectory.keys()) == ["t_s", "phase", "stage", "event", "alt_m"]
    assert np.array_equal(some.trajectory["alt_m"], full.trajectory["alt_m"])
    assert [p.rsplit("/", 1)[-1] for p in some.plot(tmp_path)] == ["altitude.png"]
    m.output.columns = ["t_s", "machh"]
    with pytest.raises(mslv.ConfigError, match="did you mean 'mach'"):
        mslv.simulate(m)
