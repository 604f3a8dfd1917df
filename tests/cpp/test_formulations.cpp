// The inertial Cartesian equations of motion as an arbiter of the flight-path form: two
// formulations that share no kinematics must agree on the same flight.
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/dynamics/inertial_eom.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
Simulation fly(Mission m, IntegratorSettings::Formulation f, double rtol) {
  m.integrator.formulation = f;
  m.integrator.rtol = rtol;
  Simulation sim(std::move(m));
  sim.run();
  return sim;
}
/// Position gap [m] and speed gap [m/s] between the final states of two runs.
void gaps(const Simulation& a, const Simulation& b, double& dr, double& dv) {
  const double w = a.mission().earth.rotation_radps;
  auto in = [&](const Simulation& s) {
    const StateVector& x = s.state();
    return inertial_from_flight_path(s.time_s(), x[kRadius], x[kLongitude], x[kLatitude], x[kSpeed],
                                     x[kFlightPathAngle], x[kHeading], w);
  };
  const InertialState sa = in(a), sb = in(b);
  dr = (sa.r_I - sb.r_I).norm();
  dv = std::abs(a.state()[kSpeed] - b.state()[kSpeed]);
}
/// A climbing flight-path state away from every special angle.
StateVector climbing_state() {
  StateVector x{};
  x[kRadius] = 6.7e6;
  x[kLongitude] = -2.1;
  x[kLatitude] = 0.7;
  x[kSpeed] = 3456.0;
  x[kFlightPathAngle] = 0.3;
  x[kHeading] = 2.5;
  x[kMass] = 1234.0;
  return x;
}
}  // namespace

TEST_CASE("frame conversions invert each other", "[formulations]") {
  const StateVector x = climbing_state();
  const StateVector y = inertial_state_from_flight_path(321.0, x, kEarthRotation_radps);
  const StateVector back = flight_path_state_from_inertial(321.0, y, kEarthRotation_radps, 0.0);
  for (std::size_t i = 0; i < kStateSize; ++i) CHECK_THAT(back[i], WithinAbs(x[i], 1e-12 * std::max(1.0, std::abs(x[i]))));
}

TEST_CASE("the conversion's basis and sines are those of its angles", "[formulations]") {
  // flight_path_from_inertial takes the local basis and the sines from the vectors' components;
  // they must be local_basis and sin/cos of the angles it returns, to rounding, also where an
  // angle is undefined (on the axis, at rest, moving vertically).
  const double w = kEarthRotation_radps, t = 321.0;
  auto check = [&](const char* what, const StateVector& x, double chi_if_vertical) {
    INFO(what);
    const StateVector y = inertial_state_from_flight_path(t, x, w);
    const FlightPathPoint p = flight_path_from_inertial(t, Eigen::Vector3d(y[kPosX], y[kPosY], y[kPosZ]),
                                                        Eigen::Vector3d(y[kVelX], y[kVelY], y[kVelZ]), w, chi_if_vertical);
    const LocalBasis b = local_basis(t, p.lon_rad, p.lat_rad, w);
    for (int i = 0; i < 3; ++i) {
      CHECK_THAT(p.basis.north[i], WithinAbs(b.north[i], 1e-15));
      CHECK_THAT(p.basis.east[i], WithinAbs(b.east[i], 1e-15));
      CHECK_THAT(p.basis.up[i], WithinAbs(b.up[i], 1e-15));
    }
    CHECK_THAT(p.trig.sin_lat, WithinAbs(std::sin(p.lat_rad), 1e-15));
    CHECK_THAT(p.trig.cos_lat, WithinAbs(std::cos(p.lat_rad), 1e-15));
    // At a speed that is rounding (the pad at rest on a rotating Earth), gamma and chi are
    // whatever rounding gives, and so are their sines: finite is all there is to ask.
    const double tol = x[kSpeed] > 1e-6 ? 1e-14 : 2.0;
    CHECK_THAT(p.trig.sin_gamma, WithinAbs(std::sin(p.gamma_rad), tol));
    CHECK_THAT(p.trig.cos_gamma, WithinAbs(std::cos(p.gamma_rad), tol));
    CHECK_THAT(p.trig.sin_chi, WithinAbs(std::sin(p.chi_rad), tol));
    CHECK_THAT(p.trig.cos_chi, WithinAbs(std::cos(p.chi_rad), tol));
    for (double v : {p.trig.sin_gamma, p.trig.cos_gamma, p.trig.sin_chi, p.trig.cos_chi}) CHECK(std::abs(v) <= 1.0 + 1e-15);
    return p;
  };
  const StateVector x = climbing_state();
  check("a climbing state", x, 0.0);
  StateVector down = x;
  down[kFlightPathAngle] = -1.4;
  down[kHeading] = -0.4;
  down[kLatitude] = -1.2;
  check("a descending state in the south", down, 0.0);
  StateVector vertical = x;
  vertical[kFlightPathAngle] = 0.5 * kPi;
  const FlightPathPoint pv = check("moving vertically", vertical, 1.25);
  CHECK(pv.chi_rad == 1.25);  // the heading given for the vertical
  StateVector rest = x;
  rest[kSpeed] = 0.0;  // at rest on the rotating Earth: V is rounding
  check("at rest", rest, 1.25);
  StateVector polar = x;
  polar[kLatitude] = 0.5 * kPi;
  polar[kLongitude] = 0.0;
  check("over the pole", polar, 0.0);
  // Exactly on the axis (no longitude): the basis of the longitude atan2 gives, all finite.
  const FlightPathPoint pa = flight_path_from_inertial(t, Eigen::Vector3d(0.0, 0.0, 6.7e6),
                                                       Eigen::Vector3d(100.0, 200.0, 50.0), w, 0.0);
  const LocalBasis ba = local_basis(t, pa.lon_rad, pa.lat_rad, w);
  CHECK((pa.basis.up - ba.up).norm() == 0.0);
  CHECK_THAT(pa.trig.sin_lat, WithinAbs(std::sin(pa.lat_rad), 1e-15));
  CHECK_THAT(pa.trig.sin_gamma, WithinAbs(std::sin(pa.gamma_rad), 1e-14));
  CHECK_THAT(pa.trig.cos_chi, WithinAbs(std::cos(pa.chi_rad), 1e-14));
  CHECK(std::isfinite(pa.trig.sin_chi));
}

TEST_CASE("flight-path and inertial forms agree on the default MSLV, VEGA and Curtis flights", "[formulations]") {
  // Honest bounds at rtol 1e-10 (measured gaps are a few mm and < 0.1 mm/s; see docs/validation.md).
  for (const char* name : {"mslv_default.toml", "vega.toml", "curtis_n7.toml", "curtis_n15.toml"}) {
    const Mission m = load_mission(mslv_test::source_path(std::string("data/missions/") + name));
    const Simulation fp = fly(m, IntegratorSettings::Formulation::kFlightPath, 1e-10);
    const Simulation in = fly(m, IntegratorSettings::Formulation::kInertial, 1e-10);
    INFO(name);
    REQUIRE(fp.status() == in.status());
    REQUIRE(fp.events().size() == in.events().size());
    for (std::size_t k = 0; k < fp.events().size(); ++k) {
      INFO(fp.events()[k].name);
      CHECK_THAT(in.events()[k].t_s, WithinAbs(fp.events()[k].t_s, 1e-4));
    }
    double dr = 0.0, dv = 0.0;
    gaps(fp, in, dr, dv);
    CHECK(dr < 1.0);
    CHECK(dv < 1e-3);
    CHECK_THAT(in.summary().perigee_alt_m, WithinAbs(fp.summary().perigee_alt_m, 5.0));
  }
}

TEST_CASE("the gap between the formulations shrinks with the tolerance", "[formulations][convergence]") {
  const Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  double previous = 1e300;
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    const Simulation fp = fly(m, IntegratorSettings::Formulation::kFlightPath, rtol);
    const Simulation in = fly(m, IntegratorSettings::Formulation::kInertial, rtol);
    double dr = 0.0, dv = 0.0;
    gaps(fp, in, dr, dv);
    INFO("rtol " << rtol << ": gap " << dr << " m, " << dv << " m/s");
    CHECK(dr < previous);
    CHECK(dr < 1e5 * rtol * 6.7e6);  // the gap follows the tolerance, not a model difference
    previous = dr;
  }
}

TEST_CASE("purely east or north flight on a non-rotating Earth stays in its plane", "[formulations]") {
  // On a non-rotating sphere the flight is planar and the same whatever the direction: the
  // east (az 90) and north (az 0) launches must agree with each other in both formulations, stay
  // in their planes, and reproduce the Curtis gravity turn (Curtis, Orbital Mechanics for Engineering Students, n = 7)
  // to the digits the reference prints (half a unit of its last digit).
  double speed[2][2], downrange[2][2], alt[2][2];
  const double azimuths[2] = {90.0, 0.0};
  const IntegratorSettings::Formulation forms[2] = {IntegratorSettings::Formulation::kFlightPath,
                                                    IntegratorSettings::Formulation::kInertial};
  for (int a = 0; a < 2; ++a) {
    Mission m = load_mission(mslv_test::source_path("data/missions/curtis_n7.toml"));
    m.launch.azimuth_rad = azimuths[a] * kDegToRad;
    m.launch.latitude_rad = 0.0;
    for (int f = 0; f < 2; ++f) {
      const Simulation s = fly(m, forms[f], 1e-10);
      INFO("azimuth " << azimuths[a] << ", formulation " << f);
      if (a == 0) CHECK_THAT(s.state()[kLatitude], WithinAbs(0.0, 1e-12));
      else CHECK_THAT(std::remainder(s.state()[kLongitude], 2 * kPi), WithinAbs(0.0, 1e-12));
      speed[a][f] = s.summary().speed_mps;
      downrange[a][f] = s.summary().downrange_m;
      alt[a][f] = s.summary().alt_m;
      CHECK_THAT(speed[a][f], WithinAbs(5736.6, 0.05));        // 5.7366 km/s
      CHECK_THAT(downrange[a][f], WithinAbs(318.33e3, 5.0));   // 318.33 km
      CHECK_THAT(alt[a][f], WithinAbs(110.38e3, 5.0));         // 110.38 km
    }
  }
  for (int f = 0; f < 2; ++f) {  // east against north: the same numbers to the integration error
    INFO("formulation " << f);
    CHECK_THAT(speed[1][f], WithinRel(speed[0][f], 1e-9));
    CHECK_THAT(downrange[1][f], WithinRel(downrange[0][f], 1e-9));
    CHECK_THAT(alt[1][f], WithinRel(alt[0][f], 1e-9));
  }
}

TEST_CASE("a coast in the inertial form conserves energy and angular momentum", "[formulations][invariants]") {
  Mission m = mslv_test::vertical_burn(100.0, 0.0, 300.0, 0.0, 9.81, kEarthRadius_m);
  m.earth.mu_m3ps2 = kEarthMu_m3ps2;
  m.earth.rotation_radps = kEarthRotation_radps;  // rotating: the inertial form does not care
  m.launch.altitude_m = 600e3;
  m.launch.speed_mps = 7300.0;
  m.launch.flight_path_angle_rad = 2.0 * kDegToRad;
  m.launch.latitude_rad = 30.0 * kDegToRad;
  m.launch.azimuth_rad = 40.0 * kDegToRad;
  m.flight.phases[0].thrust = false;
  m.flight.phases[0].steering = GravityTurnConfig{};
  m.flight.phases[0].end = {{Trigger::Kind::kDuration, 6000.0}};
  m.integrator.formulation = IntegratorSettings::Formulation::kInertial;
  m.integrator.rtol = 1e-12;
  Simulation sim(m);
  auto state = [&] {
    const StateVector& x = sim.state();
    return inertial_from_flight_path(sim.time_s(), x[kRadius], x[kLongitude], x[kLatitude], x[kSpeed],
                                     x[kFlightPathAngle], x[kHeading], m.earth.rotation_radps);
  };
  const InertialState s0 = state();
  sim.run();
  const InertialState s1 = state();
  const double mu = kEarthMu_m3ps2;
  const double e0 = 0.5 * s0.v_I.squaredNorm() - mu / s0.r_I.norm(), e1 = 0.5 * s1.v_I.squaredNorm() - mu / s1.r_I.norm();
  CHECK(std::abs(e1 / e0 - 1.0) < 1e-10);
  CHECK((s1.r_I.cross(s1.v_I) - s0.r_I.cross(s0.v_I)).norm() / s0.r_I.cross(s0.v_I).norm() < 1e-10);
}
