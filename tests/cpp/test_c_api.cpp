// The C API (mslv_c.h) flies what the C++ API flies, bit for bit; its navigation record is
// NavigationState's. The C program of tests/c/ checks the rest from C.
#include <cstring>

#include "catch_compat.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/mslv_c.h"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;

TEST_CASE("C API: the default mission as the C++ API flies it", "[c_api]") {
  const std::string path = mslv_test::source_path("data/missions/mslv_default.toml");
  mslv_sim* sim = nullptr;
  REQUIRE(mslv_create_from_file(path.c_str(), &sim) == MSLV_OK);
  Simulation ref(load_mission(path));
  REQUIRE(mslv_advance_to(sim, 150.0, nullptr) == MSLV_OK);
  ref.advance_to(150.0);
  mslv_navigation n{};
  REQUIRE(mslv_navigation_state(sim, &n) == MSLV_OK);
  const NavigationState r = ref.navigation();
  CHECK(n.t_s == r.t_s);
  CHECK(n.alt_m == r.alt_m);
  CHECK(n.v_ned_mps[2] == r.v_ned_mps.z());
  CHECK(n.q_eci_from_body[0] == r.q_eci_from_body.w());
  CHECK(n.q_eci_from_body[3] == r.q_eci_from_body.z());
  CHECK(n.specific_force_body_mps2[1] == r.specific_force_body_mps2.y());
  CHECK(n.phase_index == ref.phase_index());
  mslv_flight_status st = MSLV_RUNNING;
  REQUIRE(mslv_run(sim, &st) == MSLV_OK);
  ref.run();
  CHECK(st == static_cast<mslv_flight_status>(ref.status()));
  CHECK(std::string(mslv_flight_status_name(st)) == "orbit");
  mslv_summary s{};
  REQUIRE(mslv_get_summary(sim, &s) == MSLV_OK);
  CHECK(s.perigee_alt_m == ref.summary().perigee_alt_m);
  CHECK(s.steps == ref.summary().integrator.steps);
  double x[kStateSize];
  REQUIRE(mslv_state(sim, x, kStateSize) == MSLV_OK);
  CHECK(std::memcmp(x, ref.state().data(), sizeof x) == 0);
  mslv_destroy(sim);
}
