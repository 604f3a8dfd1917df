"""Monte Carlo campaigns: the same records, bit for bit, from threads, one thread, chunks of any
size, a Dask cluster, an extended campaign and one killed with SIGKILL at random moments and
resumed; missions and results pickle; statistics and drop-zone ellipses against numpy on data
with known moments; bad specs and folders are clear errors."""

from __future__ import annotations

import os
import pickle
import random
import signal
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

import mslv

from conftest import DEFAULT_MISSION

pd = pytest.importorskip("pandas")

SPEC = [
    {"path": "vehicle.stage[*].isp_vac_s", "sigma": 0.004, "mode": "multiplicative", "truncate_sigma": 3.0},
    {"path": "vehicle.stage[1].thrust_vac_N", "sigma": 0.01, "mode": "multiplicative"},
    {"path": "launch.azimuth_deg", "distribution": "uniform", "min": -0.2, "max": 0.2},
    {"path": "vehicle.payload_mass_kg", "distribution": "choice", "values": [40.0, 50.0, 60.0], "mode": "absolute"},
]
CORR = [{"paths": ["vehicle.stage[1].isp_vac_s", "vehicle.stage[1].thrust_vac_N"], "coefficient": 0.6}]


def _mission():
    return mslv.with_dispersions(str(DEFAULT_MISSION), SPEC, CORR)


def _same(a, b):
    """Bit-for-bit equal records (CPU time aside)."""
    a, b = a.drop(columns=["cpu_time_s"]), b.drop(columns=["cpu_time_s"])
    assert list(a.columns) == list(b.columns)
    assert len(a) == len(b)
    for c in a.columns:
        x, y = a[c].to_numpy(), b[c].to_numpy()
        if x.dtype.kind == "f":
            assert np.array_equal(x.view(np.uint64), y.astype(float).view(np.uint64)), c
        else:
            assert list(x) == list(y), c


@pytest.fixture(scope="module")
def reference():
    return mslv.monte_carlo(_mission(), 60, seed=7, threads=2, chunk_size=25, progress=False)


def test_records_hold_draws_outputs_and_drops(reference):
    r = reference
    assert list(r["run"]) == list(range(60))
    for p in ("vehicle.stage[1].isp_vac_s", "vehicle.stage[3].isp_vac_s", "launch.azimuth_deg", "vehicle.payload_mass_kg"):
        assert p in r
    assert set(r["vehicle.payload_mass_kg"]) <= {40.0, 50.0, 60.0}
    nominal = mslv.load_mission(str(DEFAULT_MISSION))
    az = r["launch.azimuth_deg"] - mslv.get_parameter(nominal, "launch.azimuth_deg")
    assert az.min() >= -0.2 and az.max() < 0.2
    assert (r["error"] == "").all()
    assert set(r["status"]) <= {"orbit", "suborbital"}
    for body in ("S1", "fairing", "S2"):
        assert r[f"drop[{body}].lat_deg"].notna().all()
    # A record is the mission flown alone with the drawn values.
    row = r.iloc[17]
    m = nominal.copy()
    for p in ("vehicle.stage[1].isp_vac_s", "vehicle.stage[2].isp_vac_s", "vehicle.stage[3].isp_vac_s",
              "vehicle.stage[1].thrust_vac_N", "launch.azimuth_deg", "vehicle.payload_mass_kg"):
        mslv.set_parameter(m, p, float(row[p]))
    alone = mslv.simulate(m).summary
    assert alone["orbit"]["perigee_alt_m"] == row["perigee_alt_m"]
    assert alone["drops"][2]["lat_deg"] == row["drop[S2].lat_deg"]


def test_serial_chunks_and_extension_give_the_same_records(reference, tmp_path):
    serial = mslv.monte_carlo(_mission(), 60, seed=7, backend="serial", chunk_size=60, progress=False)
    _same(serial, reference)
    out = str(tmp_path / "c")
    first = mslv.monte_carlo(_mission(), 35, seed=7, out=out, chunk_size=10, format="csv", progress=False)
    _same(first, reference.iloc[:35].reset_index(drop=True))
    with pytest.raises(ValueError, match="resume"):
        mslv.monte_carlo(_mission(), 60, seed=7, out=out, chunk_size=10, progress=False)
    extended = mslv.monte_carlo(_mission(), 60, seed=7, out=out, resume=True, chunk_size=10, progress=False)
    _same(extended, reference)
    assert sorted(n for n in os.listdir(out) if n.startswith("runs-"))[-1] == "runs-000000050-000000059.csv"
    with pytest.raises(ValueError, match="another campaign.*seed"):
        mslv.monte_carlo(_mission(), 60, seed=8, out=out, resume=True, progress=False)


def test_dask_local_cluster_gives_the_same_records(reference):
    pytest.importorskip("dask.distributed")
    d = mslv.monte_carlo(_mission(), 60, seed=7, backend="dask", chunk_size=15, progress=False)
    _same(d, reference)


@pytest.mark.serial  # its kills land at random wall-clock moments: a loaded machine would move them
def test_killed_with_sigkill_at_random_moments_and_resumed(tmp_path):
    """The CLI campaign, killed four times at random moments and restarted with the same
    command, ends with the records of a campaign that never stopped."""
    mission_file = tmp_path / "mission.toml"
    text = DEFAULT_MISSION.read_text().replace('file = "../aero/', f'file = "{DEFAULT_MISSION.parent.parent}/aero/')
    text += "".join(f"\n[[dispersion]]\n" + "".join(f"{k} = {v!r}\n".replace("'", '"') for k, v in d.items())
                    for d in SPEC)
    text += "".join(f"\n[[correlation]]\npaths = {c['paths']!r}\ncoefficient = {c['coefficient']!r}\n".replace("'", '"')
                    for c in CORR)
    mission_file.write_text(text)
    out = tmp_path / "mc"
    cmd = [sys.executable, "-m", "mslv", "montecarlo", str(mission_file), "--runs", "240", "--seed", "7", "-o", str(out),
           "--resume", "--chunk-size", "4", "--threads", "2", "--no-plots", "-q"]
    rng = random.Random(20261217)
    kills, partial = 0, []
    for _ in range(20):
        p = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True)
        try:
            p.wait(timeout=rng.uniform(1.0, 2.2))
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGKILL)
            p.wait()
            kills += 1
            partial.append(len([n for n in os.listdir(out) if n.startswith("runs-")]) if out.exists() else 0)
            continue
        assert p.returncode == 0, p.stderr.read()
        break
    else:
        pytest.fail("the campaign never finished")
    assert any(0 < k < 60 for k in partial), f"no kill landed mid-campaign (chunks on disk at the kills: {partial})"
    _same(mslv.read_campaign(str(out)), mslv.monte_carlo(_mission(), 240, seed=7, threads=2, progress=False))
    assert not [n for n in os.listdir(out) if n.endswith(".tmp")]
    assert (out / "summary.md").exists() and (out / "statistics.csv").exists()


def test_missions_and_results_pickle_and_fly_in_processes():
    m = _mission()
    back = pickle.loads(pickle.dumps(m))
    assert back.to_bytes() == m.to_bytes()
    r = mslv.simulate(mslv.load_mission(str(DEFAULT_MISSION)))
    r2 = pickle.loads(pickle.dumps(r))
    for s in (r.summary, r2.summary):
        s["integrator"].pop("cpu_time_s")
    assert r2.summary == r.summary
    assert np.array_equal(r2.trajectory["alt_m"], r.trajectory["alt_m"])
    with ProcessPoolExecutor(max_workers=2) as pool:
        remote = list(pool.map(mslv.simulate, [m, m]))
    assert remote[0].summary["orbit"] == r.summary["orbit"]
    with pytest.raises(mslv.ConfigError):
        mslv.Mission.from_bytes(b"not a mission")


def test_statistics_and_ellipses_against_known_moments():
    rng = np.random.default_rng(3)
    n = 20000
    # Impact points with a known covariance in km: sigma 10 km along azimuth 60 deg, 2 km across.
    az = np.radians(60.0)
    major, minor = rng.normal(0, 10.0, n), rng.normal(0, 2.0, n)
    east = major * np.sin(az) + minor * np.cos(az)
    north = major * np.cos(az) - minor * np.sin(az)
    lat0 = 5.0
    km_per_deg = 6378.137 * np.pi / 180.0
    rec = pd.DataFrame({"error": [""] * n, "perigee_alt_m": rng.normal(300e3, 5e3, n),
                        "drop[S1].lat_deg": lat0 + north / km_per_deg,
                        "drop[S1].lon_deg": -50.0 + east / (km_per_deg * np.cos(np.radians(lat0)))})
    s = mslv.campaign_statistics(rec)
    assert s.loc["perigee_alt_m", "mean"] == pytest.approx(300e3, abs=5 * 5e3 / np.sqrt(n))
    assert s.loc["perigee_alt_m", "sigma"] == pytest.approx(5e3, rel=5 / np.sqrt(2 * n))
    assert s.loc["perigee_alt_m", "mean+3sigma"] == pytest.approx(s.loc["perigee_alt_m", "mean"] + 3 * s.loc["perigee_alt_m", "sigma"])
    e = mslv.drop_ellipses(rec).loc["S1"]
    assert e["semi_major_km"] == pytest.approx(30.0, rel=0.03)
    assert e["semi_minor_km"] == pytest.approx(6.0, rel=0.03)
    assert e["azimuth_deg"] == pytest.approx(60.0, abs=0.5)
    assert e["inside"] == pytest.approx(1 - np.exp(-4.5), abs=0.003)


def test_bad_specs_and_requests_are_clear_errors(tmp_path):
    with pytest.raises(mslv.ConfigError, match=r"dispersion\[1\]\.path.*isp_vac_s"):
        mslv.with_dispersions(str(DEFAULT_MISSION), [{"path": "vehicle.stage[1].isp_vac", "sigma": 1.0}])
    with pytest.raises(mslv.ConfigError, match=r"dispersion\[1\]\.sigma"):
        mslv.with_dispersions(str(DEFAULT_MISSION), [{"path": "launch.azimuth_deg"}])
    with pytest.raises(mslv.ConfigError, match=r"dispersion\[1\]\.distribution.*gaussian"):
        mslv.with_dispersions(str(DEFAULT_MISSION), [{"path": "launch.azimuth_deg", "distribution": "gaussian", "sigma": 1}])
    with pytest.raises(mslv.ConfigError, match=r"dispersion\[2\]\.sigmma"):
        mslv.with_dispersions(str(DEFAULT_MISSION), [{"path": "launch.azimuth_deg", "sigma": 1},
                                                     {"path": "vehicle.payload_mass_kg", "sigmma": 1}])
    with pytest.raises(mslv.ConfigError, match=r"correlation\[1\]\.coefficient"):
        mslv.with_dispersions(str(DEFAULT_MISSION), SPEC, [{"paths": CORR[0]["paths"], "coefficient": 1.5}])
    with pytest.raises(ValueError, match="no dispersions"):
        mslv.monte_carlo(str(DEFAULT_MISSION), 10, progress=False)
    with pytest.raises(ValueError, match="runs"):
        mslv.monte_carlo(_mission(), 0, progress=False)
    with pytest.raises(ValueError, match="seed"):
        mslv.monte_carlo(_mission(), 5, seed=-1, progress=False)
    (tmp_path / "runs-000000000-000000004.csv").write_text("run\n0\n")
    with pytest.raises(ValueError, match="no campaign.json"):
        mslv.monte_carlo(_mission(), 5, out=str(tmp_path), resume=True, progress=False)


def test_a_run_that_cannot_be_flown_is_a_record(tmp_path):
    m = mslv.with_dispersions(str(DEFAULT_MISSION), [{"path": "vehicle.payload_mass_kg", "distribution": "choice",
                                                      "values": [50.0, -100.0], "mode": "absolute"}])
    r = mslv.monte_carlo(m, 12, seed=1, progress=False)
    bad = r[r["vehicle.payload_mass_kg"] < 0]
    assert len(bad) > 0 and (bad["error"].str.contains("payload_mass_kg")).all()
    assert bad["perigee_alt_m"].isna().all()
    assert (r[r["vehicle.payload_mass_kg"] > 0]["error"] == "").all()


def test_the_campaign_fingerprint_ignores_where_files_were_read(tmp_path, monkeypatch):
    from mslv import campaign
    a = campaign._fingerprint(_mission())
    monkeypatch.chdir(DEFAULT_MISSION.parent)
    b = campaign._fingerprint(mslv.with_dispersions(DEFAULT_MISSION.name, SPEC, CORR))
    assert a == b
    other = _mission()
    mslv.set_parameter(other, "vehicle.payload_mass_kg", 201.0)
    assert campaign._fingerprint(other) != a


def test_bodies_sharing_a_name_keep_their_own_drop_columns():
    m = _mission()
    m.vehicle.jettison_items[0].name = "S1"  # the fairing now shares the first stage's name
    for p in m.phases:
        p.jettison = ["S1" if j == "fairing" else j for j in p.jettison]
    for e in m.flight.jettison_events:
        if e.item == "fairing":
            e.item = "S1"
    r = mslv.monte_carlo(m, 4, seed=3, progress=False)
    assert (r["error"] == "").all(), r["error"].iloc[0]
    assert r["drop[S1].lat_deg"].notna().all() and r["drop[S1 #2].lat_deg"].notna().all()
    assert not np.array_equal(r["drop[S1].lat_deg"], r["drop[S1 #2].lat_deg"])
