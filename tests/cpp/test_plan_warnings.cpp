// The summary's warnings for plans that look wrong, and the gravity loss split into burns and
// coasts (the coast part against a trapezoidal integral of g_r sin(gamma) over the coast's rows).
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
Mission default_mission() { return load_mission(mslv_test::source_path("data/missions/mslv_default.toml")); }

std::vector<std::string> warnings_of(const Mission& m) {
  Simulation sim(m);
  sim.run();
  return sim.summary().warnings;
}
bool any_contains(const std::vector<std::string>& w, const std::string& text) {
  for (const auto& s : w)
    if (s.find(text) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST_CASE("plan warnings: none for the shipped missions", "[warnings]") {
  for (const char* name : {"mslv_default.toml", "vega.toml", "curtis_n7.toml", "curtis_n15.toml"}) {
    INFO(name);
    CHECK(warnings_of(load_mission(mslv_test::source_path(std::string("data/missions/") + name))).empty());
  }
}

TEST_CASE("plan warnings: a stage that never burns, a separation forgotten", "[warnings]") {
  // Without S1's separation the S2 phases fly on the empty S1 (depleted at once): S2 and S3 are
  // never ignited, and the plan ends suborbital with a heavy stack.
  Mission m = default_mission();
  REQUIRE(m.flight.phases[1].separate);
  m.flight.phases[1].separate = false;
  const auto w = warnings_of(m);
  INFO(w.size());
  CHECK(any_contains(w, "stage 'S3' never ignited: its 700.0 kg of propellant were never used"));
}

TEST_CASE("plan warnings: a jettison that never fires", "[warnings]") {
  Mission m = default_mission();
  REQUIRE(m.flight.jettison_events.size() == 1);
  m.flight.jettison_events[0].when.value = 1e-12;  // a heat flux the flight never falls below
  const auto w = warnings_of(m);
  CHECK(any_contains(w, "jettison item 'fairing' (100.0 kg) was never dropped"));
}

TEST_CASE("plan warnings: alpha at its limit for long", "[warnings]") {
  Mission m = default_mission();
  auto& g = std::get<GammaProgramConfig>(m.flight.phases.back().steering);
  g.alpha_max_rad = 0.5 * kPi / 180.0;  // the circularisation needs far more
  Simulation sim(m);
  sim.run();
  const Summary s = sim.summary();
  REQUIRE(s.alpha_limited_rows > 10);
  CHECK(any_contains(s.warnings, "the angle of attack was at its limit (alpha_max) at " +
                                     std::to_string(s.alpha_limited_rows) + " output rows"));
}

TEST_CASE("plan warnings: an orbit that ends inside the atmosphere, propellant left", "[warnings]") {
  // The plan stops after the S1 turn, at about 60 km, with an orbit bar set below the Earth.
  Mission m = default_mission();
  m.flight.phases.resize(2);
  m.flight.phases[1].separate = false;
  m.flight.min_perigee_altitude_m = -1e7;
  Simulation sim(m);
  sim.run();
  const Summary s = sim.summary();
  REQUIRE(s.status == Status::kOrbit);
  REQUIRE(s.alt_m < 100e3);
  CHECK(any_contains(s.warnings, "inside the atmosphere"));
  CHECK(any_contains(s.warnings, "stage 'S2' never ignited"));
  // A propellant cut-off that leaves most of S1 unburned.
  Mission cut = default_mission();
  cut.flight.phases[1].end = {Trigger{Trigger::Kind::kDuration, 10.0}};
  CHECK(any_contains(warnings_of(cut), "stage 'S1' was separated with "));
}

TEST_CASE("gravity loss: burns and coasts add up; the coast part against the rows", "[warnings]") {
  Mission m = default_mission();
  m.output.dt_s = 0.25;
  Simulation sim(m);
  sim.run();
  const Summary s = sim.summary();
  const double coast = s.losses.gravity_coast_mps;
  CHECK(coast > 500.0);
  CHECK(coast < s.losses.gravity_mps);
  // Trapezoids of g_r sin(gamma) over the rows of the coasting phase (its engine off: thrust 0).
  const Trajectory& tr = sim.trajectory();
  const auto& t = tr.column("t_s");
  const auto& g = tr.column("gravity_m_s2");
  const auto& gamma = tr.column("gamma_deg");
  const auto& thrust = tr.column("thrust_N");
  double integral = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (thrust[i - 1] != 0.0 || thrust[i] != 0.0 || t[i] <= t[i - 1]) continue;
    const double a = g[i - 1] * std::sin(gamma[i - 1] * kPi / 180.0), b = g[i] * std::sin(gamma[i] * kPi / 180.0);
    integral += 0.5 * (a + b) * (t[i] - t[i - 1]);
  }
  CHECK_THAT(coast, WithinRel(integral, 1e-5));
}
