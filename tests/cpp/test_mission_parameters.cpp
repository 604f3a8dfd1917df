// Key paths: the one resolver of numeric mission fields.
#include <cmath>
#include <set>

#include "catch_compat.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/mission_parameters.hpp"
#include "test_support.hpp"

using namespace mslv;
using mslv_test::contains;
using Catch::Matchers::WithinRel;

TEST_CASE("key paths read and write mission fields in the path's unit", "[parameters]") {
  Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  CHECK_THAT(get_parameter(m, "launch.azimuth_deg"), WithinRel(90.0, 1e-15));
  CHECK_THAT(get_parameter(m, "flight.phase[2].steering.gamma_end_deg"), WithinRel(30.0, 1e-14));
  CHECK_THAT(get_parameter(m, "vehicle.stage[2].propellant_mass_kg"), WithinRel(2800.0, 1e-15));
  CHECK_THAT(get_parameter(m, "vehicle.stage[1].thrust_vac_N"), WithinRel(280e3, 1e-15));
  CHECK_THAT(get_parameter(m, "flight.jettison[1].when.heat_flux_below_W_m2"), WithinRel(1135.0, 1e-15));
  CHECK_THAT(get_parameter(m, "flight.phase[1].end.altitude_m"), WithinRel(200.0, 1e-15));
  set_parameter(m, "launch.azimuth_deg", 97.5);
  CHECK_THAT(m.launch.azimuth_rad, WithinRel(97.5 * kDegToRad, 1e-15));
  set_parameter(m, "vehicle.stage[1].thrust_vac_N", 300e3);
  CHECK_THAT(m.vehicle.stages[0].thrust_vac_N(10.0), WithinRel(300e3, 1e-15));
}

TEST_CASE("bad key paths are errors that name the path and the nearest valid one", "[parameters][errors]") {
  Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  auto message = [&](const std::string& path, double v) {
    try {
      set_parameter(m, path, v);
    } catch (const ConfigError& e) {
      CHECK(e.key() == path);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("launch.azimuth", 1.0), contains("launch.azimuth: not a numeric mission field; did you mean 'launch.azimuth_deg'?"));
  CHECK_THAT(message("flight.phase[2].steering.gama_end_deg", 1.0), contains("did you mean 'flight.phase[2].steering.gamma_end_deg'"));
  // a trigger without a value, and a string field: the fields that do exist there are listed
  CHECK_THAT(message("flight.phase[4].end.apogee", 1.0), contains("not a numeric mission field"));
  CHECK_THAT(message("vehicle.stage[1].name", 1.0), contains("isp_vac_s"));
  CHECK_THAT(message("launch.azimuth_deg", std::nan("")), contains("must be a finite number"));
  CHECK_THAT(message("vehicle.stage[9].isp_vac_s", 1.0), contains("not a numeric mission field"));
}

TEST_CASE("every numeric field is listed once, with a unit", "[parameters]") {
  const Mission m = load_mission(mslv_test::source_path("data/missions/vega.toml"));
  const auto all = mission_parameters(m);
  std::set<std::string> seen;
  for (const auto& p : all) {
    CHECK(seen.insert(p.path).second);
    CHECK(!p.unit.empty());
    CHECK(std::isfinite(p.value));
    CHECK(find_parameter(m, p.path).field == p.field);
  }
  CHECK(seen.count("flight.phase[6].end.apogee_altitude_m") == 1);
  CHECK(seen.count("vehicle.stage[4].propellant_mass_kg") == 1);
  CHECK(seen.count("flight.phase[4].end.duration_s") == 1);
}
