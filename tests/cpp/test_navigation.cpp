// Navigation-state accessors (analysis/navigation_state.hpp) against independent formulations:
// positions differentiated numerically for the velocities and the specific force, geodetic
// coordinates by a fixed-point iteration, frame rotations and attitude from textbook matrices.
#include <cmath>

#include <Eigen/Geometry>

#include "catch_compat.hpp"
#include "mslv/environment/earth_shape.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;

namespace {
constexpr double kDeg = kPi / 180.0;

/// The air-launched burn under a held sampled command; `wgs84` selects the ellipsoid (J2
/// gravity), else a sphere with point-mass gravity.
Mission burn(bool wgs84) {
  Mission m = mslv_test::air_launched_burn(60.0);
  if (wgs84) {
    m.earth.radius_m = 6378137.0;
    m.earth.flattening = kWgs84Flattening;
  } else {
    m.gravity = PointMassGravityConfig{};
  }
  m.launch.latitude_rad = 40.0 * kDeg;
  m.launch.longitude_rad = -20.0 * kDeg;
  m.launch.azimuth_rad = 70.0 * kDeg;
  m.integrator.rtol = 1e-12;
  return m;
}

/// Navigation states at t0 + k h, k = -2..2, of one flight under command `c`.
std::array<NavigationState, 5> stencil(const Mission& m, const SampledCommand& c, double t0, double h) {
  Simulation sim(m);
  sim.set_command(c);
  std::array<NavigationState, 5> out;
  for (int k = 0; k < 5; ++k) {
    sim.advance_to(t0 + (k - 2) * h);
    out[k] = sim.navigation();
  }
  return out;
}
/// Fourth-order central difference of f(nav) at the stencil's centre.
template <class F>
Eigen::Vector3d derivative(const std::array<NavigationState, 5>& s, double h, F f) {
  return (f(s[0]) - 8.0 * f(s[1]) + 8.0 * f(s[3]) - f(s[4])) / (12.0 * h);
}

Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
/// NED axes in ECEF at geodetic latitude `lat`, longitude `lon` (the textbook matrix).
Eigen::Matrix3d ecef_from_ned(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Eigen::Matrix3d c;
  c << -sl * co, -so, -cl * co,
       -sl * so, co, -cl * so,
       cl, 0.0, -sl;
  return c;
}
}  // namespace

TEST_CASE("navigation state: geodetic, ECEF, ECI and NED agree with independent formulas", "[navigation]") {
  const Mission m = burn(true);
  SampledCommand c;
  c.kind = SampledCommand::Kind::kAttitude;
  c.pitch_rad = 28.0 * kDeg;
  c.yaw_rad = 75.0 * kDeg;
  const double t0 = 30.0, h = 0.25, w = m.earth.rotation_radps;
  const auto s = stencil(m, c, t0, h);
  const NavigationState& n = s[2];
  REQUIRE(n.t_s == t0);

  // Geodetic coordinates of the ECEF position by the fixed-point iteration on the latitude.
  const double a = 6378137.0, f = kWgs84Flattening, e2 = f * (2.0 - f);
  const Eigen::Vector3d& p = n.r_ecef_m;
  const double rho = std::hypot(p.x(), p.y());
  double lat = std::atan2(p.z(), rho * (1.0 - e2)), alt = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double nu = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
    alt = rho / std::cos(lat) - nu;
    lat = std::atan2(p.z(), rho * (1.0 - e2 * nu / (nu + alt)));
  }
  CHECK_THAT(n.lat_rad, WithinAbs(lat, 1e-12));
  CHECK_THAT(n.alt_m, WithinAbs(alt, 1e-6));
  CHECK_THAT(n.lon_rad, WithinAbs(std::atan2(p.y(), p.x()), 1e-14));
  CHECK(n.alt_m > 12000.0);

  // ECI is ECEF turned by omega t; the ECI velocity adds omega x r.
  CHECK((n.r_eci_m - rot_z(w * t0) * n.r_ecef_m).norm() < 1e-6);
  CHECK((n.v_eci_mps - rot_z(w * t0) * (n.v_ecef_mps + Eigen::Vector3d(0, 0, w).cross(n.r_ecef_m))).norm() < 1e-9);

  // Velocities: derivatives of the positions.
  const Eigen::Vector3d v_ecef = derivative(s, h, [](const NavigationState& x) { return x.r_ecef_m; });
  const Eigen::Vector3d v_eci = derivative(s, h, [](const NavigationState& x) { return x.r_eci_m; });
  INFO("v_ecef " << n.v_ecef_mps.transpose() << " vs " << v_ecef.transpose());
  CHECK((n.v_ecef_mps - v_ecef).norm() < 1e-4);
  CHECK((n.v_eci_mps - v_eci).norm() < 1e-4);
  CHECK(n.v_ecef_mps.norm() > 300.0);

  // NED velocity: the textbook rotation of the ECEF velocity; down is minus the climb rate.
  const Eigen::Vector3d v_ned = ecef_from_ned(n.lat_rad, n.lon_rad).transpose() * n.v_ecef_mps;
  CHECK((n.v_ned_mps - v_ned).norm() < 1e-9);
  const double climb = (s[0].alt_m - 8.0 * s[1].alt_m + 8.0 * s[3].alt_m - s[4].alt_m) / (12.0 * h);
  CHECK_THAT(n.v_ned_mps.z(), WithinAbs(-climb, 1e-4));

  // Attitude: the body x axis points where the command put the thrust axis (pitch above the
  // ellipsoid's horizontal, yaw from north); Euler angles and both quaternions agree with it.
  const Eigen::Vector3d x_ned = n.q_ned_from_body * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x_cmd(std::cos(c.pitch_rad) * std::cos(c.yaw_rad), std::cos(c.pitch_rad) * std::sin(c.yaw_rad),
                              -std::sin(c.pitch_rad));
  CHECK((x_ned - x_cmd).norm() < 1e-9);
  CHECK_THAT(n.pitch_rad, WithinAbs(c.pitch_rad, 1e-9));
  CHECK_THAT(n.yaw_rad, WithinAbs(c.yaw_rad, 1e-9));
  const Eigen::Matrix3d ned_from_body = n.q_ned_from_body.toRotationMatrix();
  const Eigen::Matrix3d euler = (Eigen::AngleAxisd(n.yaw_rad, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(n.pitch_rad, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(n.roll_rad, Eigen::Vector3d::UnitX())).toRotationMatrix();
  CHECK((ned_from_body - euler).norm() < 1e-12);
  const Eigen::Matrix3d eci_from_body = rot_z(w * t0) * ecef_from_ned(n.lat_rad, n.lon_rad) * ned_from_body;
  CHECK((n.q_eci_from_body.toRotationMatrix() - eci_from_body).norm() < 1e-12);
  CHECK_THAT(n.q_ned_from_body.norm(), WithinAbs(1.0, 1e-15));
}

TEST_CASE("navigation state: specific force is the inertial acceleration less gravity, in body axes", "[navigation]") {
  const Mission m = burn(false);  // sphere, point-mass gravity: g = -mu r / |r|^3
  SampledCommand c;
  c.kind = SampledCommand::Kind::kAngles;
  c.alpha_rad = 6.0 * kDeg;
  c.beta_rad = -3.0 * kDeg;
  const double t0 = 20.0, h = 0.25;
  const auto s = stencil(m, c, t0, h);
  const NavigationState& n = s[2];
  const Eigen::Vector3d a_eci = derivative(s, h, [](const NavigationState& x) { return x.v_eci_mps; });
  const Eigen::Vector3d& r = n.r_eci_m;
  const Eigen::Vector3d g = -m.earth.mu_m3ps2 * r / std::pow(r.norm(), 3);
  const Eigen::Vector3d f_eci = n.q_eci_from_body * n.specific_force_body_mps2;
  INFO("specific force " << f_eci.transpose() << " vs " << (a_eci - g).transpose());
  CHECK((f_eci - (a_eci - g)).norm() < 1e-4);
  CHECK(n.specific_force_body_mps2.x() > 20.0);  // thrust 40 kN on 1.5 t or less
  CHECK(std::abs(n.specific_force_body_mps2.y()) > 0.01);  // the side force of beta
  // The axial component is the axial acceleration of the output columns.
  Simulation sim(m);
  sim.set_command(c);
  sim.advance_to(t0);
  CHECK_THAT(sim.navigation().specific_force_body_mps2.x(), WithinAbs(axial_acceleration(sim.flight_conditions()), 1e-12));

  // With beta = 0 the body does not bank: roll 0, pitch gamma + alpha on a sphere, yaw = chi.
  c.beta_rad = 0.0;
  Simulation level(m);
  level.set_command(c);
  level.advance_to(t0);
  const NavigationState nl = level.navigation();
  CHECK_THAT(nl.roll_rad, WithinAbs(0.0, 1e-14));
  CHECK_THAT(nl.pitch_rad, WithinAbs(level.state()[kFlightPathAngle] + c.alpha_rad, 1e-12));
  CHECK_THAT(nl.yaw_rad, WithinAbs(level.state()[kHeading], 1e-12));
}

TEST_CASE("navigation state: a vertical rise from the pad", "[navigation]") {
  Mission m = mslv_test::vertical_burn(300.0, 1200.0, 290.0, 4.0e4, 9.80665, kEarthRadius_m);
  m.launch.azimuth_rad = 30.0 * kDeg;
  m.flight.phases[0].end.push_back(Trigger{Trigger::Kind::kDuration, 10.0});
  Simulation sim(m);
  sim.advance_to(5.0);
  const NavigationState n = sim.navigation();
  CHECK_THAT(n.pitch_rad, WithinAbs(0.5 * kPi, 1e-7));
  CHECK((n.q_ned_from_body * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  CHECK_THAT(n.yaw_rad, WithinAbs(30.0 * kDeg, 1e-9));  // the launch azimuth, held
  CHECK_THAT(n.roll_rad, WithinAbs(0.0, 0.0));
  CHECK(n.v_ned_mps.z() < -10.0);
  CHECK_THAT(n.v_ned_mps.head<2>().norm(), WithinAbs(0.0, 1e-9));
  // Axial specific force: thrust over mass (no drag here).
  CHECK_THAT(n.specific_force_body_mps2.x(), WithinAbs(4.0e4 / sim.state()[kMass], 1e-9));
}

TEST_CASE("navigation state: on WGS-84 the unbanked body rolls by the vertical's tilt", "[navigation]") {
  const Mission m = burn(true);
  SampledCommand c;
  c.kind = SampledCommand::Kind::kAngles;
  c.alpha_rad = 4.0 * kDeg;
  Simulation sim(m);
  sim.set_command(c);
  sim.advance_to(25.0);
  const NavigationState n = sim.navigation();
  // The body's y axis is the geocentric horizontal right of the velocity, (-sin chi, cos chi, 0)
  // in geocentric NED; its down component in geodetic NED is sin(tilt) sin(chi), and for 3-2-1
  // angles that is cos(pitch) sin(roll).
  const double tilt = n.lat_rad - sim.state()[kLatitude], chi = sim.state()[kHeading];
  REQUIRE(tilt > 0.15 * kDeg);
  CHECK_THAT(n.roll_rad, WithinAbs(std::asin(std::sin(tilt) * std::sin(chi) / std::cos(n.pitch_rad)), 1e-12));
  CHECK(std::abs(n.roll_rad) > 0.1 * kDeg);
}
