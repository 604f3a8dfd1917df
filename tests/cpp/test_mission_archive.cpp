// Missions as bytes and back: every shipped mission, edited in every optional part, comes back
// with the same bytes and flies the same flight bit for bit; foreign bytes are refused.
#include <cstdint>
#include <cstring>

#include "catch_compat.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/io/mission_archive.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;

TEST_CASE("a mission archive round-trips every field bit for bit", "[archive]") {
  for (const char* name : {"mslv_default.toml", "vega.toml", "curtis_n7.toml", "curtis_n15.toml"}) {
    Mission m = load_mission(mslv_test::source_path(std::string("data/missions/") + name));
    m.vehicle.stages[0].drop.cd = 0.7;
    m.dispersions.push_back({});
    m.dispersions.back().path = "launch.azimuth_deg";
    m.dispersions.back().sigma = 0.1;
    m.correlations.push_back({"a", "b", 0.25});
    m.target = TargetConfig{{{"launch.azimuth_deg", 80.0, 100.0}}, {{"perigee_alt_m", 5e5, 0.0}}, 12};
    m.launch.azimuth_rad = 1.2345678901234567;  // not a value a deg -> rad conversion gives back
    const std::string bytes = mission_to_bytes(m);
    const Mission back = mission_from_bytes(bytes);
    CHECK(mission_to_bytes(back) == bytes);
    CHECK(back.launch.azimuth_rad == m.launch.azimuth_rad);
    CHECK(back.vehicle.stages[0].drop.cd == 0.7);
    CHECK(!back.vehicle.stages[0].drop.area_m2);
    REQUIRE(back.target);
    CHECK(back.target->max_iterations == 12);
    CHECK(back.dispersions.size() == 1);
    m.dispersions.clear();
    m.correlations.clear();
    Mission b2 = back;
    b2.dispersions.clear();
    b2.correlations.clear();
    Simulation a(m), b(b2);
    a.run();
    b.run();
    CHECK(a.state() == b.state());
    CHECK(a.summary().integrator.steps == b.summary().integrator.steps);
  }
}

TEST_CASE("bytes a mission archive did not write are refused", "[archive]") {
  const Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  const std::string bytes = mission_to_bytes(m);
  CHECK_THROWS_AS(mission_from_bytes("hello"), ConfigError);
  CHECK_THROWS_AS(mission_from_bytes(bytes.substr(0, bytes.size() / 2)), ConfigError);
  CHECK_THROWS_AS(mission_from_bytes(bytes + "x"), ConfigError);
  CHECK_THROWS_AS(mission_from_bytes(""), ConfigError);
}

TEST_CASE("corrupted enumerations and lengths in an archive are refused", "[archive]") {
  Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  m.dispersions.push_back({});
  m.dispersions.back().path = "launch.azimuth_deg";
  m.dispersions.back().sigma = 1.0;
  const std::string good = mission_to_bytes(m);
  // The last dispersion's mode is the 8-byte integer after its path and distribution: the
  // archive ends with [mode][mean .. weights][correlation count]; overwrite the mode with 7.
  std::string bad = good;
  const std::size_t tail = 8 /*mode*/ + 5 * 8 /*mean sigma trunc lower upper*/ + 8 + 8 /*values weights*/ + 8 /*corr*/;
  const std::int64_t seven = 7;
  std::memcpy(&bad[bad.size() - tail], &seven, sizeof seven);
  CHECK_THROWS_AS(mission_from_bytes(bad), ConfigError);
  std::string huge = good;
  const std::uint64_t lots = 1ULL << 60;
  std::memcpy(&huge[huge.size() - 8], &lots, sizeof lots);  // the correlation count
  CHECK_THROWS_AS(mission_from_bytes(huge), ConfigError);
}
