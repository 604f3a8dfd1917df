// The summary's warnings for plans that look wrong, and the gravity loss split into burns and
// coasts (the coast part against a trapezoidal integral of g_r sin(gamma) over the coast's rows).
#include <cmath>
#include <cstdio>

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
  // Without S1's separation the S2 burn flies on the empty S1 (depleted at once), S2 separates
  // at the end of it, and the last phase burns S2: S3 is never ignited, the plan ends suborbital.
  Mission m = default_mission();
  REQUIRE(m.flight.phases[1].separate);
  m.flight.phases[1].separate = false;
  const auto w = warnings_of(m);
  INFO(w.size());
  CHECK(any_contains(w, "stage 'S3' never ignited: its 700.0 kg of propellant were never used"));
  CHECK_FALSE(any_contains(w, "stage 'S2' never ignited"));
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
  // The limited time from the rows: consecutive limited rows' spacing (1 s grid, events add 0).
  const auto& t = sim.trajectory().column("t_s");
  const auto& lim = sim.trajectory().column("alpha_limited");
  double held = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (lim[i] == 1.0 && lim[i - 1] == 1.0) held += t[i] - t[i - 1];
  CHECK_THAT(s.alpha_limited_s, WithinAbs(held, 1e-9));
  CHECK(held > 10.0);
  char text[64];
  std::snprintf(text, sizeof text, "at its limit (alpha_max) for %.0f s", held);
  CHECK(any_contains(s.warnings, text));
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
  // The last burn cut short (10 s of S3's 101 s): suborbital with most of S3's propellant left,
  // 700 kg less what 10 s at 20 kN and Isp 295 s burn.
  Mission cut = default_mission();
  cut.flight.phases.back().end = {Trigger{Trigger::Kind::kDuration, 10.0}};
  const double left = 700.0 - 10.0 * 20e3 / (295.0 * kG0_mps2);
  char text[160];
  std::snprintf(text, sizeof text, "the flight plan ended short of orbit with %.1f kg (%.1f %%) of the propellant of stage 'S3'",
                left, 100.0 * left / 700.0);
  const auto w = warnings_of(cut);
  INFO((w.empty() ? std::string("no warning") : w.front()));
  CHECK(any_contains(w, text));
  // A cut-off on the way to orbit that leaves a reserve is a design choice: no warning.
  Mission reserve = default_mission();
  reserve.flight.phases.back().end = {Trigger{Trigger::Kind::kPerigeeAltitude, 150e3}};
  Simulation r(reserve);
  r.run();
  REQUIRE(r.status() == Status::kOrbit);
  CHECK(r.summary().warnings.empty());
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
