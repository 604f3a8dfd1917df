// Conservation laws and budget closure on whole flights.
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/analysis/orbit.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
/// A coast from a given state over a non-rotating Earth with point-mass gravity, no drag.
Mission coast(double alt_m, double speed_mps, double gamma_deg, double lat_deg, double chi_deg, double duration_s) {
  Mission m = mslv_test::vertical_burn(100.0, 0.0, 300.0, 0.0, 9.81, kEarthRadius_m);
  m.earth.mu_m3ps2 = kEarthMu_m3ps2;
  m.launch.altitude_m = alt_m;
  m.launch.speed_mps = speed_mps;
  m.launch.flight_path_angle_rad = gamma_deg * kDegToRad;
  m.launch.latitude_rad = lat_deg * kDegToRad;
  m.launch.azimuth_rad = chi_deg * kDegToRad;
  m.flight.phases[0].thrust = false;
  m.flight.phases[0].steering = GravityTurnConfig{};
  m.flight.phases[0].end = {{Trigger::Kind::kDuration, duration_s}};
  m.output.dt_s = 60.0;
  m.integrator.rtol = 1e-12;
  return m;
}
InertialState inertial_at(const Simulation& sim) {
  const StateVector& x = sim.state();
  return inertial_from_flight_path(sim.time_s(), x[kRadius], x[kLongitude], x[kLatitude], x[kSpeed],
                                   x[kFlightPathAngle], x[kHeading], sim.mission().earth.rotation_radps);
}
}  // namespace

TEST_CASE("a coast in point-mass gravity conserves energy and angular momentum over an orbit", "[invariants]") {
  const double r0 = kEarthRadius_m + 400e3;
  const double v0 = 1.05 * std::sqrt(kEarthMu_m3ps2 / r0);
  const double a = 1.0 / (2.0 / r0 - v0 * v0 / kEarthMu_m3ps2);
  const double period = 2 * kPi * std::sqrt(a * a * a / kEarthMu_m3ps2);
  Mission m = coast(400e3, v0, 3.0, 20.0, 60.0, period);
  Simulation sim(m);
  const InertialState s0 = inertial_at(sim);
  REQUIRE(sim.run() == Status::kOrbit);
  const InertialState s1 = inertial_at(sim);
  const double e0 = 0.5 * s0.v_I.squaredNorm() - kEarthMu_m3ps2 / s0.r_I.norm();
  const double e1 = 0.5 * s1.v_I.squaredNorm() - kEarthMu_m3ps2 / s1.r_I.norm();
  const Eigen::Vector3d h0 = s0.r_I.cross(s0.v_I), h1 = s1.r_I.cross(s1.v_I);
  CHECK(std::abs(e1 / e0 - 1.0) < 1e-10);
  CHECK((h1 - h0).norm() / h0.norm() < 1e-10);
  // After one period the vehicle is back where it started (inertially).
  CHECK((s1.r_I - s0.r_I).norm() < 1e-6 * s0.r_I.norm());
}

TEST_CASE("a circular orbit stays circular", "[invariants]") {
  const double r0 = kEarthRadius_m + 500e3, v0 = std::sqrt(kEarthMu_m3ps2 / r0);
  Simulation sim(coast(500e3, v0, 0.0, 0.0, 45.0, 3 * 3600.0));
  sim.run();
  const auto& r = sim.trajectory().column("r_m");
  const auto& v = sim.trajectory().column("speed_m_s");
  const auto& g = sim.trajectory().column("gamma_deg");
  for (std::size_t i = 0; i < r.size(); ++i) {
    CHECK_THAT(r[i], WithinRel(r0, 1e-9));
    CHECK_THAT(v[i], WithinRel(v0, 1e-9));
    CHECK_THAT(g[i], WithinAbs(0.0, 1e-7));
  }
}

TEST_CASE("the delta-v budget closes in the relative frame on a rotating Earth", "[invariants][budget]") {
  for (const char* name : {"mslv_default.toml", "vega.toml"}) {
    Mission m = load_mission(mslv_test::source_path(std::string("data/missions/") + name));
    m.integrator.rtol = 1e-10;
    Simulation sim(m);
    sim.run();
    const LossBudget b = sim.summary().losses;
    INFO(name);
    CHECK(std::abs(b.frame_mps) > 1.0);  // the rotating Earth contributes
    CHECK_THAT(b.residual_mps(), WithinAbs(0.0, 1e-6 * b.ideal_mps));
  }
}

TEST_CASE("a jettison during a gamma(mu) burn keeps mu continuous", "[events][steering]") {
  Simulation sim(load_mission(mslv_test::source_path("data/missions/mslv_default.toml")));
  sim.run();
  const auto& tr = sim.trajectory();
  const auto& ev = tr.column("event");
  const auto& mu = tr.column("mass_fraction");
  const auto& alpha = tr.column("alpha_deg");
  bool seen = false;
  for (std::size_t k = 0; k < sim.events().size(); ++k) {
    if (sim.events()[k].name != "jettison fairing") continue;
    int pairs = 0;
    for (std::size_t i = 0; i + 1 < ev.size(); ++i)
      if (ev[i] == double(k + 1) && ev[i + 1] == double(k + 1)) {
        CHECK_THAT(mu[i + 1], WithinAbs(mu[i], 1e-12));
        CHECK_THAT(alpha[i + 1], WithinAbs(alpha[i], 0.5));  // only the mass changes F_N / m
        ++pairs;
      }
    seen = pairs >= 1;  // the event's before and after rows were compared
  }
  CHECK(seen);
}

TEST_CASE("cut-off on a perigee target and terminate end the flight there", "[events]") {
  Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  auto& last = m.flight.phases.back();
  last.end = {{Trigger::Kind::kPerigeeAltitude, 150e3}};
  Simulation sim(m);
  REQUIRE(sim.run() == Status::kOrbit);
  CHECK(sim.events().back().trigger == "perigee_altitude_m");
  CHECK_THAT(sim.summary().perigee_alt_m, WithinRel(150e3, 1e-6));
  CHECK(sim.summary().mass_kg > 290.0);  // propellant left in the third stage
  CHECK(sim.trajectory().column("thrust_N").back() == 0.0);  // engine off after the plan

  Mission t = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  t.flight.phases[1].terminate = true;  // stop after the first-stage burn
  Simulation st(t);
  CHECK(st.run() == Status::kSuborbital);
  CHECK(st.events().back().phase_before == t.flight.phases[1].name);
  CHECK(st.phase_index() == 1);
}
