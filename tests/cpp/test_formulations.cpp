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
}  // namespace

TEST_CASE("frame conversions invert each other", "[formulations]") {
  StateVector x{};
  x[kRadius] = 6.7e6;
  x[kLongitude] = -2.1;
  x[kLatitude] = 0.7;
  x[kSpeed] = 3456.0;
  x[kFlightPathAngle] = 0.3;
  x[kHeading] = 2.5;
  x[kMass] = 1234.0;
  const StateVector y = inertial_state_from_flight_path(321.0, x, kEarthRotation_radps);
  const StateVector back = flight_path_state_from_inertial(321.0, y, kEarthRotation_radps, 0.0);
  for (std::size_t i = 0; i < kStateSize; ++i) CHECK_THAT(back[i], WithinAbs(x[i], 1e-12 * std::max(1.0, std::abs(x[i]))));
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
