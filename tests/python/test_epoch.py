"""The launch epoch against astropy (an independent implementation of the same time scales):
the summary's RAAN of date adds the Greenwich mean sidereal time at lift-off, and its local time
of the ascending node is the local mean solar time at the node's longitude at injection.

mslv takes UT1 = UTC (|UT1 - UTC| < 0.9 s, 0.004 deg); the clock reading is given to astropy as
UT1 so that no Earth-orientation table is needed.
"""

import os

import pytest

import mslv
from astropy import units as u
from astropy.coordinates import TETE, get_sun
from astropy.time import Time
from astropy.utils import iers

iers.conf.auto_download = False  # nothing is fetched; the time scales used need no IERS table

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VEGA = os.path.join(ROOT, "data", "missions", "vega.toml")
EPOCH = "2026-06-21T01:52:00"


def _flown(epoch):
    m = mslv.load_mission(VEGA)
    m.launch.epoch_utc = epoch
    return mslv.simulate(m).summary


def test_raan_of_date_adds_the_sidereal_time_at_lift_off():
    s = _flown(EPOCH + "Z")
    o = s["orbit"]
    gmst = Time(EPOCH, scale="ut1").sidereal_time("mean", "greenwich", model="IAU1982").deg
    diff = (o["raan_of_date_deg"] - o["raan_deg"] - gmst + 180.0) % 360.0 - 180.0
    assert abs(diff) < 1e-7
    assert s["epoch_utc"] == EPOCH + "Z"


def test_local_time_of_the_node_is_local_mean_time_at_its_longitude():
    s = _flown(EPOCH + "Z")
    o = s["orbit"]
    t1 = Time(EPOCH, scale="ut1") + s["t_final_s"] * u.s
    gmst1 = t1.sidereal_time("mean", "greenwich", model="IAU1982").deg
    ut_h = (t1.jd - 0.5) % 1.0 * 24.0
    expected = (ut_h + (o["raan_of_date_deg"] - gmst1) / 15.0) % 24.0
    assert o["ltan_h"] == pytest.approx(expected, abs=1e-7)
    # The true Sun (astropy's apparent place, true equator and equinox of date) gives the node's
    # local apparent time; it differs from the mean time by the equation of time, which on
    # 21 June is about -1.7 min (apparent behind mean) and never exceeds 16.5 min.
    t_utc = Time(EPOCH, scale="utc") + s["t_final_s"] * u.s
    sun_ra = get_sun(t_utc).transform_to(TETE(obstime=t_utc)).ra.deg
    apparent = (12.0 + (o["raan_of_date_deg"] - sun_ra) / 15.0) % 24.0
    eot_min = ((apparent - o["ltan_h"] + 12.0) % 24.0 - 12.0) * 60.0
    assert -3.0 < eot_min < 0.0


def test_a_bad_epoch_names_the_key():
    m = mslv.load_mission(VEGA)
    with pytest.raises(ValueError, match="launch.epoch_utc"):
        m.launch.epoch_utc = "2026-06-21T01:52:00"  # no time zone
    with pytest.raises(mslv.ConfigError, match="epoch_utc"):
        mslv.load_mission_string('[launch]\nepoch_utc = 2026-06-21T01:52:00\n' + open(VEGA).read().split("[launch]", 1)[1],
                                 base_dir=os.path.dirname(VEGA))


def test_save_mission_keeps_an_unquoted_epoch(tmp_path):
    """A TOML date-time in the file (epoch_utc = 2026-06-21T01:52:00Z) survives save_mission."""
    text = open(VEGA).read().replace("[launch]\n", "[launch]\nepoch_utc = 2026-06-21T01:52:00Z\n", 1)
    src = tmp_path / "vega_epoch.toml"
    src.write_text(text)
    # the tables the mission names stay where they are: point at them from the copy
    src.write_text(text.replace('"../', '"' + os.path.join(ROOT, "data") + '/'))
    m = mslv.load_mission(str(src))
    out = tmp_path / "saved" / "mission.toml"
    out.parent.mkdir()
    mslv.save_mission(m, str(out), changed={"vehicle.payload_mass_kg": 1400.0})
    again = mslv.load_mission(str(out))
    assert again.vehicle.payload_mass_kg == 1400.0
    assert again.launch.epoch_utc.startswith("2026-06-21T01:52:00")
    a, b = mslv.simulate(again).summary["orbit"], mslv.simulate(m).summary["orbit"]
    # the same epoch: the same sidereal time between the two RAANs (the flights differ by payload)
    assert (a["raan_of_date_deg"] - a["raan_deg"]) % 360.0 == pytest.approx((b["raan_of_date_deg"] - b["raan_deg"]) % 360.0, abs=1e-9)
