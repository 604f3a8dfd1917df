// Launch epoch (environment/earth_orientation.hpp): ISO 8601 parsing, Julian dates, Greenwich
// mean sidereal time against Vallado's worked example, and the summary's RAAN of date and local
// time of the ascending node against their definitions. (tests/python/test_epoch.py checks the
// same against astropy.)
#include <cmath>
#include <string>

#include "catch_compat.hpp"
#include "mslv/environment/earth_orientation.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;

namespace {
double jd(const std::string& text) {
  std::string why;
  const auto v = parse_utc_julian_date(text, why);
  INFO(text << ": " << why);
  REQUIRE(v.has_value());
  return *v;
}
std::string refused(const std::string& text) {
  std::string why;
  CHECK_FALSE(parse_utc_julian_date(text, why).has_value());
  return why;
}
}  // namespace

TEST_CASE("ISO 8601 epochs as Julian dates", "[epoch]") {
  CHECK(julian_date(2000, 1, 1, 12, 0, 0.0) == kJ2000_jd);
  CHECK(jd("2000-01-01T12:00:00Z") == kJ2000_jd);
  CHECK(jd("2000-01-01 12:00Z") == kJ2000_jd);
  CHECK_THAT(jd("2000-01-01T13:30:00+01:30"), WithinAbs(kJ2000_jd, 1e-9));
  CHECK_THAT(jd("1999-12-31T23:00:00.5-13:00"), WithinAbs(kJ2000_jd + 0.5 / 86400.0, 1e-9));
  // Meeus, Astronomical Algorithms, example 7.a: 1957 October 4.81 = JD 2436116.31.
  CHECK_THAT(jd("1957-10-04T19:26:24Z"), WithinAbs(2436116.31, 1e-9));
  CHECK(jd("2024-02-29T00:00:00Z") - jd("2024-02-28T00:00:00Z") == 1.0);
  CHECK_THAT(refused("2026-12-17T09:30:00"), mslv_test::contains("time zone"));
  CHECK_THAT(refused("2026-02-29T09:30:00Z"), mslv_test::contains("no such date"));
  CHECK_THAT(refused("2026-12-17T09:30:00Z junk"), mslv_test::contains("unexpected text"));
  CHECK_THAT(refused("17/12/2026 09:30"), mslv_test::contains("ISO 8601"));
  CHECK_THAT(refused("2026-12-17T09:30:00+1:00"), mslv_test::contains("offset"));
}

TEST_CASE("Greenwich mean sidereal time: Vallado's example 3-5", "[epoch]") {
  // 1992 August 20, 12:14 UT1: GMST = 152.578787810 deg (Vallado, Fundamentals of
  // Astrodynamics and Applications, example 3-5).
  CHECK_THAT(greenwich_mean_sidereal_time_rad(julian_date(1992, 8, 20, 12, 14, 0.0)) * kRadToDeg,
             WithinAbs(152.578787810, 1e-6));
  // One mean solar day later the Earth has turned 360.9856 deg: sidereal time gains 0.9856 deg.
  const double a = greenwich_mean_sidereal_time_rad(2460000.5), b = greenwich_mean_sidereal_time_rad(2460001.5);
  CHECK_THAT(std::fmod(b - a + 2.0 * kPi, 2.0 * kPi) * kRadToDeg, WithinAbs(0.98564736629, 1e-7));
}

TEST_CASE("summary: RAAN of date and local time of the node follow the launch epoch", "[epoch]") {
  Mission m = load_mission(mslv_test::source_path("data/missions/vega.toml"));
  Simulation plain(m);
  plain.run();
  CHECK(std::isnan(plain.summary().ltan_h));  // no epoch: no frame of date
  m.launch.epoch_utc = "2026-06-21T01:52:00Z";
  Simulation sim(m);
  sim.run();
  const Summary s = sim.summary();
  CHECK(s.epoch_utc == m.launch.epoch_utc);
  CHECK(s.orbit.raan_rad == plain.summary().orbit.raan_rad);  // the flight itself is the same
  const double jd0 = jd(m.launch.epoch_utc);
  const double gmst0 = greenwich_mean_sidereal_time_rad(jd0);
  CHECK_THAT(std::fmod(s.raan_of_date_rad - s.orbit.raan_rad - gmst0 + 4.0 * kPi, 2.0 * kPi), WithinAbs(0.0, 1e-12));
  // Local mean time of the node: the time at the node's longitude, UT + longitude / 15 deg/h,
  // at the end of the flight (its longitude: RAAN of date minus the sidereal time then).
  const double jd1 = jd0 + s.t_final_s / 86400.0;
  const double node_lon_deg = (s.raan_of_date_rad - greenwich_mean_sidereal_time_rad(jd1)) * kRadToDeg;
  const double ut_h = std::fmod(jd1 - 0.5, 1.0) * 24.0;
  CHECK_THAT(std::fmod(ut_h + node_lon_deg / 15.0 + 48.0, 24.0), WithinAbs(s.ltan_h, 1e-9));
  // Changing the epoch by one hour moves the node's local time by one hour less the Earth's
  // extra sidereal turn (the orbit is fixed to the Earth at launch): 1 h, to 1e-9 h.
  m.launch.epoch_utc = "2026-06-21T02:52:00Z";
  Simulation later(m);
  later.run();
  CHECK_THAT(std::fmod(later.summary().ltan_h - s.ltan_h + 24.0, 24.0), WithinAbs(1.0, 1e-6));
  m.launch.epoch_utc = "2026-06-21T25:00:00Z";
  CHECK_THROWS_AS(Simulation(m), ConfigError);
}
