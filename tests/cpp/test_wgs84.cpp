// WGS-84 Earth (earth.shape = "wgs84") and zonal gravity to J4: geodetic conversions against the
// closed-form forward transform and a published example, the zonal field against a numerical
// gradient of its potential, and flights on the ellipsoid in both formulations.
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/environment/earth_shape.hpp"
#include "mslv/environment/j2_gravity.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "formulation_check.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double kDeg = kPi / 180.0, kA = 6378137.0, kF = kWgs84Flattening;
}

TEST_CASE("geodetic from geocentric inverts the closed-form forward transform to 1e-8 m", "[wgs84]") {
  // Forward (exact): N = a / sqrt(1 - e^2 sin^2 phi), p = (N + h) cos phi, z = (N (1 - e^2) + h) sin phi.
  const double e2 = kF * (2.0 - kF);
  double worst_m = 0.0;
  for (double lat_deg : {-89.99, -60.0, -23.4, -0.001, 0.0, 5.2, 30.0, 45.0, 67.5, 89.0, 89.99}) {
    for (double h : {-1000.0, 0.0, 100.0, 1.0e4, 8.6e4, 4.0e5, 1.0e6, 3.6e7}) {
      const double phi = lat_deg * kDeg, n = kA / std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
      const double p = (n + h) * std::cos(phi), z = (n * (1.0 - e2) + h) * std::sin(phi);
      const GeodeticPointT<double> g = geodetic_from_geocentric(std::hypot(p, z), std::atan2(z, p), kA, kF);
      worst_m = std::max({worst_m, std::abs(g.alt_m - h), std::abs(g.lat_rad - phi) * kA});
      double r = 0.0, lat_c = 0.0;
      geocentric_from_geodetic(phi, h, kA, kF, r, lat_c);
      CHECK_THAT(r, WithinRel(std::hypot(p, z), 1e-15));
      CHECK_THAT(lat_c, WithinAbs(std::atan2(z, p), 1e-15));
    }
  }
  CHECK(worst_m < 1e-8);
  // The sphere: exactly r - a and the geocentric latitude.
  const GeodeticPointT<double> s = geodetic_from_geocentric(6.5e6, 0.7, kA, 0.0);
  CHECK(s.alt_m == 6.5e6 - kA);
  CHECK(s.lat_rad == 0.7);
}

TEST_CASE("geodetic conversion reproduces Vallado's example 3-3", "[wgs84]") {
  // Vallado, Fundamentals of Astrodynamics and Applications, example 3-3: r_ECEF = (6524.834,
  // 6862.875, 6448.296) km gives phi_gd = 34.352496 deg, h_ellp = 5085.22 km (his e = 0.081819221456
  // differs from WGS-84's in the eighth digit: 1e-6 deg here).
  const double x = 6524.834e3, y = 6862.875e3, z = 6448.296e3;
  const double r = std::sqrt(x * x + y * y + z * z);
  const GeodeticPointT<double> g = geodetic_from_geocentric(r, std::asin(z / r), kA, kF);
  CHECK_THAT(g.lat_rad / kDeg, WithinAbs(34.352496, 2e-6));
  CHECK_THAT(g.alt_m / 1e3, WithinAbs(5085.22, 0.01));
}

TEST_CASE("zonal gravity to J4 is the gradient of its potential", "[wgs84][gravity]") {
  // U = mu/r [1 - sum_n J_n (R/r)^n P_n(sin phi)], differentiated numerically (central, h = 1 m and
  // 1e-7 rad): g_r = -dU/dr towards the centre... here g_r = dU/dr sign-flipped, g_N = (1/r) dU/dphi.
  const double mu = kEarthMu_m3ps2, R = kA, j2 = kWgs84J2, j3 = kWgs84J3, j4 = kWgs84J4;
  auto U = [&](double r, double phi) {
    const double s = std::sin(phi), q = R / r;
    const double p2 = 0.5 * (3.0 * s * s - 1.0), p3 = 0.5 * (5.0 * s * s * s - 3.0 * s);
    const double p4 = (35.0 * s * s * s * s - 30.0 * s * s + 3.0) / 8.0;
    return mu / r * (1.0 - j2 * q * q * p2 - j3 * q * q * q * p3 - j4 * q * q * q * q * p4);
  };
  const J2Gravity g(mu, R, j2, j3, j4);
  for (double r : {6.36e6, 6.5e6, 7.2e6}) {
    for (double phi : {-1.2, -0.4, 0.0, 0.3, 0.9, 1.45}) {
      INFO("r = " << r << ", lat = " << phi);
      const GravitySample s = g.at(r, phi);
      const double dr = 50.0, dphi = 1e-4;
      const double dU_dr = (U(r + dr, phi) - U(r - dr, phi)) / (2.0 * dr);
      const double dU_dphi = (U(r, phi + dphi) - U(r, phi - dphi)) / (2.0 * dphi);
      CHECK_THAT(s.radial_mps2, WithinRel(-dU_dr, 1e-9));
      CHECK_THAT(s.north_mps2, WithinAbs(dU_dphi / r, 1e-9));
    }
  }
  // J3 makes the field asymmetric between hemispheres; J2 alone does not.
  CHECK(std::abs(g.at(7e6, 0.5).north_mps2 + g.at(7e6, -0.5).north_mps2) > 1e-6);
  const J2Gravity only_j2(mu, R, j2, 0.0, 0.0);
  CHECK(only_j2.at(7e6, 0.5).north_mps2 == -only_j2.at(7e6, -0.5).north_mps2);
}

TEST_CASE("a flight on WGS-84: geodetic launch site, outputs, and both formulations agree", "[wgs84][formulations]") {
  // The default vehicle from 15 deg N (it reaches orbit from there; 45 deg is beyond it).
  Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  m.earth.flattening = kWgs84Flattening;
  m.gravity = J2GravityConfig{kWgs84J2, kWgs84J3, kWgs84J4};
  const double lat0 = 15.0 * kDeg;
  m.launch.latitude_rad = lat0;  // geodetic
  m.launch.altitude_m = 120.0;
  m.output.drop_impacts = false;
  const Simulation fp = mslv_test::fly_in(m, IntegratorSettings::Formulation::kFlightPath);
  const Simulation in = mslv_test::fly_in(m, IntegratorSettings::Formulation::kInertial);
  REQUIRE(fp.status() == Status::kOrbit);
  mslv_test::check_formulations_agree(fp, in);
  const auto& tr = fp.trajectory();
  CHECK_THAT(tr.column("alt_m").front(), WithinAbs(120.0, 1e-6));
  CHECK_THAT(tr.column("lat_deg").front(), WithinAbs(15.0, 1e-9));
  // The state is geocentric: the pad's radius from the forward transform written out.
  const double e2 = kF * (2.0 - kF), n = kA / std::sqrt(1.0 - e2 * std::sin(lat0) * std::sin(lat0));
  const double p0 = (n + 120.0) * std::cos(lat0), z0 = (n * (1.0 - e2) + 120.0) * std::sin(lat0);
  CHECK_THAT(tr.column("r_m").front(), WithinRel(std::hypot(p0, z0), 1e-14));
  CHECK(std::atan2(z0, p0) / kDeg < 14.92);  // geocentric latitude 14.9170 deg
  // Every row's altitude is the height above the ellipsoid of its (r, geocentric latitude).
  const auto& r = tr.column("r_m");
  const auto& alt = tr.column("alt_m");
  const auto& lat = tr.column("lat_deg");
  for (std::size_t i = 0; i < tr.rows(); i += 37) {
    double rr = 0.0, lat_c = 0.0;
    geocentric_from_geodetic(lat[i] * kDeg, alt[i], kA, kF, rr, lat_c);
    CHECK_THAT(rr, WithinRel(r[i], 1e-12));
  }
  // The ellipsoid is below the sphere off the equator: the same flight reaches other altitudes.
  Mission sphere = m;
  sphere.earth.flattening = 0.0;
  Simulation s(sphere);
  s.run();
  CHECK(std::abs(s.summary().perigee_alt_m - fp.summary().perigee_alt_m) > 100.0);
}

TEST_CASE("on WGS-84 a yaw-less attitude table keeps the axis in the velocity's plane", "[wgs84][steering]") {
  // Heading east at 45 deg N the geodetic vertical leans north out of the velocity's vertical
  // plane: the law keeps the axis in the plane (beta = 0) at the commanded geodetic elevation.
  Mission m = mslv_test::vertical_burn(400.0, 1600.0, 280.0, 30000.0, 9.80665, kA, 0.0);
  m.earth = EarthConstants{};
  m.earth.flattening = kWgs84Flattening;
  m.gravity = J2GravityConfig{kWgs84J2, kWgs84J3, kWgs84J4};
  m.launch.latitude_rad = 45.0 * kDeg;
  m.launch.altitude_m = 10000.0;
  m.launch.speed_mps = 250.0;
  m.launch.flight_path_angle_rad = 20.0 * kDeg;
  m.launch.azimuth_rad = 90.0 * kDeg;
  m.flight.phases[0].steering = AttitudeTableConfig{Table1D({0.0}, {25.0 * kDeg}), Table1D()};
  m.flight.phases[0].end.push_back(Trigger{Trigger::Kind::kDuration, 30.0});
  m.output.drop_impacts = false;
  Simulation sim(m);
  sim.run();
  const auto& tr = sim.trajectory();
  for (std::size_t i = 0; i + 1 < tr.rows(); ++i) {
    CHECK_THAT(tr.column("beta_deg")[i], WithinAbs(0.0, 1e-12));
    CHECK_THAT(tr.column("pitch_deg")[i], WithinAbs(25.0, 1e-9));
  }
  CHECK(tr.rows() > 20);
}
