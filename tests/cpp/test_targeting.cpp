// Targeting: the shipped worked examples converge in a handful of iterations; unreachable
// targets end with the shortfall; bad inputs are errors before any flight.
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/analysis/targeting.hpp"
#include "mslv/io/mission_loader.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;

namespace {
Mission load(const std::string& name) { return load_mission(mslv_test::source_path("data/missions/" + name)); }
double out(const SensitivityReport& r, FlightOutput o) { return r.values(static_cast<int>(o)); }

/// An independent check of the solution: fly the solved mission again, plainly.
SensitivityReport replay(const Mission& m) {
  Simulation s(m);
  s.run();
  return flight_report(s);
}
}  // namespace

TEST_CASE("default mission: 500 km circular, 0.5 deg above the launch latitude", "[targeting]") {
  const Mission m = load("mslv_default.toml");
  REQUIRE(m.target.has_value());
  const TargetResult r = solve_targets(m);
  INFO(r.message);
  REQUIRE(r.converged);
  CHECK(r.history.size() <= 6);  // a handful of iterations from the shipped program
  const SensitivityReport f = replay(r.mission);
  CHECK(f.status == Status::kOrbit);
  CHECK_THAT(out(f, FlightOutput::kPerigeeAltitude), WithinAbs(500e3, 100.0));
  CHECK_THAT(out(f, FlightOutput::kApogeeAltitude), WithinAbs(500e3, 100.0));
  CHECK_THAT(out(f, FlightOutput::kInclination), WithinAbs(5.2 + 0.5, 0.001));
}

TEST_CASE("VEGA: 700 km circular sun-synchronous orbit", "[targeting]") {
  const TargetResult r = solve_targets(load("vega.toml"));
  INFO(r.message);
  REQUIRE(r.converged);
  CHECK(r.history.size() <= 6);
  const SensitivityReport f = replay(r.mission);
  CHECK_THAT(out(f, FlightOutput::kPerigeeAltitude), WithinAbs(700e3, 100.0));
  CHECK_THAT(out(f, FlightOutput::kApogeeAltitude), WithinAbs(700e3, 100.0));
  CHECK_THAT(out(f, FlightOutput::kInclination), WithinAbs(98.188, 0.001));
}

TEST_CASE("finite-difference Jacobians reach the same solution with more flights", "[targeting]") {
  const Mission m = load("mslv_default.toml");
  const std::vector<FreeParameter> free = {{"flight.phase[3].steering.gamma_end_deg", 5, 60}, {"vehicle.payload_mass_kg", 0, 600}};
  const std::vector<TargetCondition> cond = {{FlightOutput::kPerigeeAltitude, 500e3}, {FlightOutput::kApogeeAltitude, 500e3}};
  TargetOptions fd;
  fd.jacobian = TargetOptions::Jacobian::kFiniteDifference;
  const TargetResult a = solve_targets(m, free, cond), b = solve_targets(m, free, cond, fd);
  REQUIRE(a.converged);
  REQUIRE(b.converged);
  CHECK(b.runs > a.runs);
  CHECK_THAT(get_parameter(a.mission, "vehicle.payload_mass_kg"), WithinAbs(get_parameter(b.mission, "vehicle.payload_mass_kg"), 0.05));
}

TEST_CASE("an unreachable orbit ends with the closest flight and the delta-v it lacks", "[targeting]") {
  const Mission m = load("mslv_default.toml");
  // 2000 km circular with the payload held at >= 150 kg: far beyond this vehicle.
  const TargetResult r = solve_targets(m, {{"flight.phase[3].steering.gamma_end_deg", 5, 60}, {"vehicle.payload_mass_kg", 150, 600}},
                                       {{FlightOutput::kPerigeeAltitude, 2000e3}, {FlightOutput::kApogeeAltitude, 2000e3}});
  CHECK_FALSE(r.converged);
  CHECK_THAT(r.message, mslv_test::contains("targets not reached"));
  CHECK_THAT(r.message, mslv_test::contains("lacks about"));
  CHECK_THAT(r.message, mslv_test::contains("vehicle.payload_mass_kg = 150.000000 (lower bound)"));
}

TEST_CASE("targeting refuses bad problems before flying", "[targeting][errors]") {
  const Mission m = load("mslv_default.toml");
  const std::vector<TargetCondition> cond = {{FlightOutput::kPerigeeAltitude, 500e3}};
  CHECK_THROWS_AS(solve_targets(m, {{"launch.azimuth"}}, cond), ConfigError);
  CHECK_THROWS_AS(solve_targets(m, {{"integrator.rtol"}}, cond), ConfigError);
  CHECK_THROWS_AS(solve_targets(m, {{"launch.azimuth_deg", 100, 80}}, cond), ConfigError);
  CHECK_THROWS_AS(solve_targets(m, {}, cond), ConfigError);
  CHECK_THROWS_AS(flight_output_from_name("perige_alt_m"), ConfigError);
  try {
    flight_output_from_name("perige_alt_m");
  } catch (const ConfigError& e) {
    CHECK_THAT(std::string(e.what()), mslv_test::contains("did you mean 'perigee_alt_m'"));
  }
}

TEST_CASE("a [target] section is read with its lines and checked against the mission", "[targeting][errors]") {
  const std::string base = "[vehicle]\npayload_mass_kg = 10\n[[vehicle.stage]]\nname = \"S\"\ninert_mass_kg = 100\n"
                           "propellant_mass_kg = 400\nisp_vac_s = 300\nthrust_vac_N = 20e3\nreference_area_m2 = 1\n"
                           "aero = { drag = \"constant\", cd = 0.3 }\n[flight]\n[[flight.phase]]\nname = \"b\"\n"
                           "thrust = true\nsteering = { law = \"vertical\" }\n";
  auto error = [&](const std::string& target) {
    try {
      load_mission_string(base + target, ".", "t.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("[target]\nfree = [{ path = \"vehicle.payload_mass\" }]\nalt_m = 1e5\n"),
             mslv_test::contains("t.toml:17: target.free[1].path: \"vehicle.payload_mass\" is not a numeric mission field; did you mean 'vehicle.payload_mass_kg'?"));
  CHECK_THAT(error("[target]\nfree = [{ path = \"vehicle.payload_mass_kg\" }]\nperigee_alt = 1e5\n"),
             mslv_test::contains("unknown key 'perigee_alt'; did you mean 'perigee_alt_m'?"));
  CHECK_THAT(error("[target]\nfree = [{ path = \"vehicle.payload_mass_kg\", min = 5, max = 1 }]\nalt_m = 1e5\n"),
             mslv_test::contains("min 5 is above max 1"));
  const Mission ok = load_mission_string(base + "[target]\nfree = [{ path = \"vehicle.payload_mass_kg\", min = 0 }]\n"
                                         "alt_m = { value = 1e5, tolerance = 10 }\n", ".", "t.toml");
  REQUIRE(ok.target.has_value());
  CHECK(ok.target->conditions.at(0).output == "alt_m");
  CHECK(ok.target->conditions.at(0).tolerance == 10.0);
  CHECK(ok.target->free.at(0).lower == 0.0);
}
