// Sampled (zero-order-hold) commands: a testbed sets the command at each tick and advances to the
// next. The flight converges to the continuous law as the rate grows (first order in the tick),
// the integrator stops at every tick and restarts only when the command changed.
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double kDeg = kPi / 180.0;
/// pitch(t) = 30 deg - t / 3 deg/s (30 deg at 0 s, 10 deg at 60 s), yaw east.
double pitch_at(double t) { return (30.0 - t / 3.0) * kDeg; }

/// An air-launched single stage burning 60 s under a pitch program, on the rotating Earth with
/// US76 drag and lift; `law` is the program as an attitude table or as "sampled".
Mission burn(bool sampled) {
  Mission m = mslv_test::air_launched_burn(60.0);
  if (!sampled)
    m.flight.phases[0].steering =
        AttitudeTableConfig{Table1D({0.0, 60.0}, {pitch_at(0.0), pitch_at(60.0)}), Table1D({0.0}, {90.0 * kDeg})};
  m.integrator.max_steps = 1000000;  // 1000 Hz: about 4 steps per tick, 60 000 ticks
  return m;
}

struct Flown {
  double alt_m = 0.0, speed_mps = 0.0;
  long steps = 0, ticks = 0, changes = 0;
};
/// The host loop at `hz`: command the program's pitch at each tick, hold it to the next.
Flown fly_sampled(double hz, bool constant = false) {
  Simulation sim(burn(true));
  Flown f;
  const double dt = 1.0 / hz;
  for (long k = 0; sim.status() == Status::kRunning && k < 100000; ++k) {
    SampledCommand c;
    c.kind = SampledCommand::Kind::kAttitude;
    c.pitch_rad = constant ? pitch_at(0.0) : pitch_at(k * dt);
    c.yaw_rad = 90.0 * kDeg;
    sim.set_command(c);
    sim.advance_to((k + 1) * dt);
    ++f.ticks;
  }
  f.alt_m = sim.state()[kRadius] - kEarthRadius_m;
  f.speed_mps = sim.state()[kSpeed];
  f.steps = sim.summary().integrator.steps;
  f.changes = sim.command_changes();
  return f;
}
}  // namespace

TEST_CASE("sampled commands converge to the continuous law, first order in the tick", "[sampled][testbed]") {
  Simulation ref(burn(false));
  ref.run();
  REQUIRE(ref.status() != Status::kRunning);
  const double alt = ref.state()[kRadius] - kEarthRadius_m, v = ref.state()[kSpeed];
  double previous = 1e300;
  for (double hz : {10.0, 100.0, 1000.0}) {
    const Flown f = fly_sampled(hz);
    const double err = std::abs(f.alt_m - alt);
    INFO(hz << " Hz: altitude error " << err << " m, speed error " << std::abs(f.speed_mps - v) << " m/s, "
            << f.steps << " steps over " << f.ticks << " ticks");
    CHECK(f.changes == f.ticks);  // every tick changes the pitch (the first replaces the default command)
    CHECK(err < 0.2 * previous);      // a tenth of the tick, a tenth of the error (first order)
    previous = err;
  }
  CHECK(previous < 1.0);  // 1000 Hz: within a metre of the continuous program after 60 s
}

TEST_CASE("an unchanged held command does not restart the integrator", "[sampled][testbed]") {
  const Flown held = fly_sampled(100.0, true);
  CHECK(held.changes == 1);  // the first call replaces the default command
  // Constant attitude flown by a table: the same flight (the ticks only cut steps).
  Mission m = burn(false);
  std::get<AttitudeTableConfig>(m.flight.phases[0].steering).pitch_rad = Table1D({0.0}, {pitch_at(0.0)});
  Simulation ref(m);
  ref.run();
  CHECK_THAT(held.alt_m, WithinRel(ref.state()[kRadius] - kEarthRadius_m, 1e-8));
  CHECK(held.steps <= held.ticks + ref.summary().integrator.steps + 5);  // at most one step per tick more
}

TEST_CASE("set_command refuses values out of range, naming them", "[sampled][testbed]") {
  Simulation sim(burn(true));
  SampledCommand c;
  c.throttle = 1.5;
  CHECK_THROWS_WITH(sim.set_command(c), mslv_test::contains("throttle = 1.5"));
  c.throttle = 1.0;
  c.kind = SampledCommand::Kind::kAttitude;
  c.pitch_rad = 2.0;
  CHECK_THROWS_WITH(sim.set_command(c), mslv_test::contains("pitch_rad"));
}

TEST_CASE("a sampled phase after a vertical rise that ends just below a tick; burnout inside a tick", "[sampled][testbed]") {
  // The rise ends at 2.3 s, and the 10 Hz tick after it is (22 + 1) * 0.1 = 2.3000000000000003 s:
  // the sampled phase begins within rounding of its first target. Then the stage burns out inside
  // a tick: the event is at the depletion time m_p Isp g0 / T exactly as in a run without ticks.
  const double prop = 1200.0, isp = 290.0, thrust = 4.0e4;
  Mission m = mslv_test::vertical_burn(300.0, prop, isp, thrust, 9.80665, kEarthRadius_m, 0.0);
  m.flight.phases[0].end.push_back(Trigger{Trigger::Kind::kTime, 2.3});
  PhaseConfig steer;
  steer.name = "steered";
  steer.thrust = true;
  steer.steering = SampledSteeringConfig{};
  m.flight.phases.push_back(steer);
  m.output.drop_impacts = false;
  Simulation sim(m);
  const double dt = 0.1;
  for (long k = 0; sim.status() == Status::kRunning && k < 100000; ++k) {
    SampledCommand c;
    c.kind = SampledCommand::Kind::kAttitude;
    c.pitch_rad = (85.0 - 0.2 * k * dt) * kDeg;
    c.yaw_rad = 90.0 * kDeg;
    sim.set_command(c);
    sim.advance_to((k + 1) * dt);
  }
  REQUIRE(sim.status() != Status::kRunning);
  REQUIRE(sim.events().size() >= 2);
  CHECK_THAT(sim.events()[0].t_s, WithinAbs(2.3, 1e-12));
  const double burnout = prop * isp * kG0_mps2 / thrust;  // 85.30 s, not on a tick
  CHECK_THAT(sim.events()[1].t_s, WithinAbs(burnout, 1e-6));
  CHECK(std::fmod(burnout, dt) > 1e-3);
}
