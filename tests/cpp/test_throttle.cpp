// Throttling within a phase (flight.phase[i].max_thrust_accel_g, .throttle_curve) against the
// rocket equation in closed form: at a thrust-acceleration limit n g0 in vacuum the mass flow is
// n m / Isp, so the mass decays exponentially and the burn lasts (Isp / n) ln(m_a / m_b) after the
// limit is reached at m_a = T_vac / (n g0).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "catch_compat.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
Mission default_mission() { return load_mission(mslv_test::source_path("data/missions/mslv_default.toml")); }
const EventRecord& find_event(const Simulation& sim, const std::string& name) {
  for (const auto& e : sim.events())
    if (e.name == name) return e;
  FAIL("no event '" << name << "'");
  throw std::logic_error("unreachable");
}
/// The default mission flown to the end; the third stage's burn is between the two events.
struct ThirdStageBurn {
  Simulation sim;
  EventRecord ignition, burnout;
  explicit ThirdStageBurn(const Mission& m) : sim(m) {
    sim.run();
    ignition = find_event(sim, "coast to apogee end");
    burnout = find_event(sim, "S3 circularisation end");
  }
};
}  // namespace

TEST_CASE("thrust-acceleration limit: the third stage throttled to 4 g follows the rocket equation", "[throttle]") {
  Mission m = default_mission();
  const double n = 4.0, g0 = m.earth.g0_mps2;
  m.flight.phases[4].max_thrust_accel_g = n;  // S3 circularisation, in vacuum at 419 km
  m.output.dt_s = 0.5;
  const ThirdStageBurn burn(m);
  const EventRecord* ign = &burn.ignition;
  const EventRecord* end = &burn.burnout;
  const Simulation& sim = burn.sim;
  const double thrust = 20e3, isp = 295.0, propellant = 700.0;
  const double m0 = ign->mass_after_kg, mb = m0 - propellant;
  const double mdot = thrust / (isp * g0);
  const double ma = thrust / (n * g0);  // the limit binds from here
  REQUIRE(ma < m0);
  REQUIRE(ma > mb);
  const double ta = ign->t_s + (m0 - ma) / mdot;
  const double tb = ta + isp / n * std::log(ma / mb);
  CHECK_THAT(end->t_s, WithinAbs(tb, 1e-6));
  CHECK_THAT(end->mass_before_kg, WithinRel(mb, 1e-9));
  const Trajectory& tr = sim.trajectory();
  const auto& t = tr.column("t_s");
  const auto& mass = tr.column("mass_kg");
  const auto& thr = tr.column("thrust_N");
  const auto& tv = tr.column("thrust_vac_N");
  const auto& mflow = tr.column("mass_flow_kg_s");
  int limited = 0, full = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!(t[i] > ign->t_s + 1e-6 && t[i] < tb - 1e-6)) continue;
    INFO("t = " << t[i]);
    if (t[i] < ta - 1e-6) {  // before: full thrust, linear mass
      CHECK_THAT(tv[i], WithinRel(thrust, 1e-12));
      CHECK_THAT(mass[i], WithinRel(m0 - mdot * (t[i] - ign->t_s), 1e-9));
      ++full;
    } else if (t[i] > ta + 1e-6) {  // after: T/m = n g0 and m = m_a exp(-n (t - t_a) / Isp)
      CHECK_THAT(thr[i] / mass[i], WithinRel(n * g0, 1e-9));
      worst = std::max(worst, std::abs(mass[i] / (ma * std::exp(-n * (t[i] - ta) / isp)) - 1.0));
      CHECK_THAT(mass[i], WithinRel(ma * std::exp(-n * (t[i] - ta) / isp), 1e-8));  // 4.3e-9 measured
      CHECK_THAT(mflow[i], WithinRel(tv[i] / (isp * g0), 1e-12));  // mass flow follows thrust
      ++limited;
    }
  }
  INFO("worst relative mass error " << worst);
  CHECK(full > 20);
  CHECK(limited > 20);
}

TEST_CASE("throttle schedule: half thrust doubles the burn; a schedule on a coast is refused", "[throttle]") {
  Mission m = default_mission();
  m.flight.phases[4].throttle_curve = Table1D({0.0}, {0.5});
  const ThirdStageBurn burn(m);
  const double mdot = 0.5 * 20e3 / (295.0 * m.earth.g0_mps2);
  CHECK_THAT(burn.burnout.t_s - burn.ignition.t_s, WithinRel(700.0 / mdot, 1e-9));

  Mission bad = default_mission();
  bad.flight.phases[3].throttle_curve = Table1D({0.0}, {0.5});  // the coast to apogee
  try {
    validate(bad);
    FAIL("a throttle schedule on a coast phase was accepted");
  } catch (const ConfigError& e) {
    CHECK(e.key() == "flight.phase[4].throttle_curve");
  }
  Mission worse = default_mission();
  worse.flight.phases[4].max_thrust_accel_g = -1.0;
  CHECK_THROWS_AS(validate(worse), ConfigError);
}

TEST_CASE("a throttled gamma(mu) program still flies its program: the law sees the throttled mass flow", "[throttle][steering]") {
  // The S2 burn's program commands gamma(mu) through its feed-forward d(gamma)/d(mu) mu_dot, so
  // it must be given the mass flow the engine really has. Burn-out is at the same mu whatever
  // the throttle (the same propellant), so on the program the flight-path angle there is the
  // same too (alpha_max raised so that the weaker thrust can still turn the vehicle; the fairing
  // kept on, since its drop at a heat-flux threshold would move mu's scale with the throttle).
  double reference = 0.0;
  for (double eta : {1.0, 0.8, 0.6}) {
    Mission m = default_mission();
    auto& program = std::get<GammaProgramConfig>(m.flight.phases[2].steering);
    program.alpha_max_rad = 40.0 * kPi / 180.0;
    m.flight.jettison_events.clear();
    m.flight.phases[2].throttle_curve = Table1D({0.0}, {eta});
    Simulation sim(m);
    sim.run();
    const EventRecord& end = find_event(sim, "S2 burn end, S2 separation");
    INFO("throttle " << eta << ": gamma at S2 burn-out " << end.gamma_rad * 180.0 / kPi << " deg");
    if (eta == 1.0) reference = end.gamma_rad;
    CHECK_THAT(end.gamma_rad * 180.0 / kPi, WithinAbs(reference * 180.0 / kPi, 1e-6));
  }
}
