// Snapshots (simulation/snapshot.hpp): a flight restored from save_state() continues
// bit-identically to the flight that was saved, and to one that was never saved, from any time
// in every kind of phase, at events, under sampled commands, external steering and sensitivities.
#include <cmath>
#include <cstring>
#include <thread>

#include "catch_compat.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;

namespace {
constexpr double kDeg = kPi / 180.0;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Every column, every event and the summary's numbers (not its CPU time) equal bit for bit.
void require_identical(const Simulation& a, const Simulation& b) {
  REQUIRE(a.status() == b.status());
  REQUIRE(a.time_s() == b.time_s());
  const Trajectory& ta = a.trajectory();
  const Trajectory& tb = b.trajectory();
  REQUIRE(ta.rows() == tb.rows());
  for (const std::string& name : ta.names()) {
    const auto& ca = ta.column(name);
    const auto& cb = tb.column(name);
    for (std::size_t i = 0; i < ca.size(); ++i) {
      if (same_bits(ca[i], cb[i])) continue;
      INFO("column " << name << " row " << i << ": " << ca[i] << " vs " << cb[i]);
      REQUIRE(same_bits(ca[i], cb[i]));
    }
  }
  const auto ea = a.event_table(), eb = b.event_table();
  REQUIRE(ea.size() == eb.size());
  for (std::size_t i = 0; i < ea.size(); ++i) {
    INFO("event " << i << " " << ea[i].name);
    REQUIRE(ea[i].name == eb[i].name);
    REQUIRE(same_bits(ea[i].t_s, eb[i].t_s));
    REQUIRE(same_bits(ea[i].mass_after_kg, eb[i].mass_after_kg));
    REQUIRE(same_bits(ea[i].lat_rad, eb[i].lat_rad));
  }
  for (std::size_t i = 0; i < kStateSize; ++i) REQUIRE(same_bits(a.state()[i], b.state()[i]));
  const Summary sa = a.summary(), sb = b.summary();
  REQUIRE(same_bits(sa.perigee_alt_m, sb.perigee_alt_m));
  REQUIRE(same_bits(sa.max_q_Pa.value, sb.max_q_Pa.value));
  REQUIRE(a.command_changes() == b.command_changes());
}

/// Save at each of `times` (advancing there), continue, and compare with a flight never saved;
/// restore into a new Simulation and into the finished one, and compare again.
void check_snapshots(const Mission& m, const std::vector<double>& times, SteeringCallback external = {}) {
  Simulation reference(m, external);
  reference.run();
  for (double ts : times) {
    INFO("saved at t = " << ts << " s");
    Simulation a(m, external);
    a.advance_to(ts);
    const Snapshot snap = a.save_state();
    REQUIRE(snap.time_s() == a.time_s());
    a.run();
    require_identical(a, reference);    // saving perturbs nothing
    Simulation b(snap, external);
    REQUIRE(b.time_s() == snap.time_s());
    b.run();
    require_identical(b, reference);
    a.restore_state(snap);              // rewind the finished flight
    REQUIRE(a.status() == snap.status());
    a.run();
    require_identical(a, reference);
  }
}

/// An air-launched single stage that flies one phase of each steering law in turn, 12 s each,
/// then coasts to its impact.
Mission every_law() {
  Mission m = mslv_test::vertical_burn(300.0, 3000.0, 290.0, 6.0e4, 0.0, kEarthRadius_m, 0.3);
  m.earth = EarthConstants{};
  m.gravity = J2GravityConfig{};
  m.launch.altitude_m = 12000.0;  // air-launched (the shipped missions test the vertical rise)
  m.launch.speed_mps = 230.0;
  m.launch.flight_path_angle_rad = 50.0 * kDeg;
  m.launch.azimuth_rad = 80.0 * kDeg;
  m.vehicle.stages[0].aerodynamics.lift_slope_per_rad = Table1D({0.0}, {2.0});
  m.flight.phases.clear();
  auto phase = [&](const char* name, SteeringConfig law, bool thrust = true) {
    PhaseConfig p;
    p.name = name;
    p.thrust = thrust;
    p.steering = std::move(law);
    p.end.push_back(Trigger{Trigger::Kind::kDuration, 12.0});
    m.flight.phases.push_back(p);
  };
  GammaProgramConfig g;  // mass fraction 0.077 at 6 s: the turn starts inside the phase
  g.mu1 = 0.04;
  g.mu2 = 0.2;
  g.gamma_end_rad = 60.0 * kDeg;
  g.alpha_max_rad = 10.0 * kDeg;
  phase("gamma", g);
  phase("kick", AlphaProgramConfig{-2.0 * kDeg, 0.3, std::nullopt});
  phase("turn", GravityTurnConfig{});
  phase("table", AttitudeTableConfig{Table1D({36.0, 48.0}, {45.0 * kDeg, 35.0 * kDeg}), Table1D({0.0}, {80.0 * kDeg})});
  phase("tangent", LinearTangentConfig{35.0 * kDeg, -0.01, 0.0});
  phase("external", ExternalSteeringConfig{});
  phase("coast", GravityTurnConfig{}, false);
  m.flight.phases.back().end = {Trigger{Trigger::Kind::kImpact, 0.0}};
  m.flight.impact_altitude_m = 0.0;
  m.integrator.rtol = 1e-10;
  m.output.dt_s = 1.0;
  m.output.drop_impacts = false;
  return m;
}
SteeringCommand pure_steering(const SteeringInput& in) {
  SteeringCommand c;
  c.alpha_rad = 2.0 * kDeg * std::sin(0.3 * in.phase_time_s);
  c.throttle = 0.8;
  return c;
}
}  // namespace

TEST_CASE("snapshots: every steering law, mid-phase, mid-step and at the events", "[snapshot]") {
  const Mission m = every_law();
  Simulation reference(m, pure_steering);
  reference.run();
  REQUIRE(reference.events().size() == m.flight.phases.size());
  std::vector<double> times;
  for (int k = 0; k < 7; ++k) times.push_back(12.0 * k + 5.37);  // inside every phase, between rows
  for (int k = 1; k <= 6; ++k) times.push_back(12.0 * k);        // at each phase change
  times.push_back(reference.time_s() - 0.5);                      // the coast, just before impact
  check_snapshots(m, times, pure_steering);
}

TEST_CASE("snapshots: the shipped missions (drops, jettisons, separations) at many times", "[snapshot][slow]") {
  for (const char* name : {"mslv_default.toml", "vega.toml", "curtis_n7.toml"}) {
    INFO(name);
    const Mission m = load_mission(mslv_test::source_path(std::string("data/missions/") + name));
    Simulation reference(m);
    reference.run();
    std::vector<double> times;
    for (const EventRecord& e : reference.events()) {
      times.push_back(e.t_s);                 // exactly at the event
      times.push_back(e.t_s * 0.97 + 0.123);  // some way before it
    }
    check_snapshots(m, times);
  }
}

TEST_CASE("snapshots: sampled commands rerun from a snapshot with another command", "[snapshot]") {
  Mission m = mslv_test::air_launched_burn(30.0);
  m.output.dt_s = 1.0;
  // The host: 100 Hz, pitch falling 1/3 deg/s; from tick `k_switch` on, `offset` more pitch.
  auto fly = [](Simulation& sim, long k0, double offset, long k_switch) {
    for (long k = k0; sim.status() == Status::kRunning && k < 10000; ++k) {
      SampledCommand c;
      c.kind = SampledCommand::Kind::kAttitude;
      c.pitch_rad = (30.0 - 0.01 * k / 3.0) * kDeg + (k >= k_switch ? offset : 0.0);
      c.yaw_rad = 90.0 * kDeg;
      c.throttle = k % 200 < 100 ? 1.0 : 0.9;
      sim.set_command(c);
      sim.advance_to((k + 1) * 0.01);
    }
  };
  Simulation reference(m);
  fly(reference, 0, 0.0, 0);
  Simulation saved(m);
  for (long k = 0; k < 1234; ++k) {
    SampledCommand c;
    c.kind = SampledCommand::Kind::kAttitude;
    c.pitch_rad = (30.0 - 0.01 * k / 3.0) * kDeg;
    c.yaw_rad = 90.0 * kDeg;
    c.throttle = k % 200 < 100 ? 1.0 : 0.9;
    saved.set_command(c);
    saved.advance_to((k + 1) * 0.01);
  }
  const Snapshot snap = saved.save_state();
  REQUIRE(snap.calls() == 2 * 1234);
  fly(saved, 1234, 0.0, 0);
  require_identical(saved, reference);
  // Rewind and rerun the rest with 2 deg more pitch: the same as a flight that had it all along.
  Simulation other(m);
  fly(other, 0, 2.0 * kDeg, 1234);
  saved.restore_state(snap);
  fly(saved, 1234, 2.0 * kDeg, 1234);
  require_identical(saved, other);
  CHECK(std::abs(saved.state()[kRadius] - reference.state()[kRadius]) > 10.0);
  // Forks on two threads from one snapshot, concurrently.
  Simulation f1(m), f2(m);
  std::thread t1([&] { f1 = Simulation(snap); fly(f1, 1234, 0.0, 0); });
  std::thread t2([&] { f2 = Simulation(snap); fly(f2, 1234, 2.0 * kDeg, 1234); });
  t1.join();
  t2.join();
  require_identical(f1, reference);
  require_identical(f2, other);
}

TEST_CASE("snapshots: sensitivities continue bit-identically", "[snapshot]") {
  const Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  const std::vector<std::string> params = {"vehicle.stage[1].propellant_mass_kg", "launch.azimuth_deg"};
  Simulation reference(m, params);
  reference.run();
  Simulation a(m, params);
  a.advance_to(150.0);
  Simulation b(a.save_state());
  b.run();
  require_identical(b, reference);
  const FlightSensitivities sr = reference.sensitivities(), sb = b.sensitivities();
  for (Eigen::Index i = 0; i < sr.final_state.size(); ++i)
    REQUIRE(same_bits(sr.final_state.data()[i], sb.final_state.data()[i]));
}

TEST_CASE("snapshots: a steering callback that is not pure is detected, the flight kept", "[snapshot]") {
  Mission m = every_law();
  int calls = 0;
  SteeringCallback impure = [&](const SteeringInput& in) {
    SteeringCommand c = pure_steering(in);
    c.alpha_rad += 1e-9 * ++calls;  // never the same twice
    return c;
  };
  Simulation a(m, impure);
  a.advance_to(66.0);
  const Snapshot snap = a.save_state();
  const double t = a.time_s();
  try {
    a.restore_state(snap);
    FAIL("restore_state accepted a replay that differs");
  } catch (const ConfigError& e) {
    CHECK(e.key() == "snapshot");
    CHECK_THAT(std::string(e.what()), mslv_test::contains("pure function"));
  }
  CHECK(a.time_s() == t);
  CHECK(a.phase_name() == "external");
  CHECK_THROWS_AS(Simulation(Snapshot{}), ConfigError);
}

TEST_CASE("snapshots: a flight that failed, saved before and after the failure", "[snapshot]") {
  const Mission m = every_law();
  // Pure, but it throws from 66 s on: the external phase (60-72 s) fails there.
  SteeringCallback failing = [](const SteeringInput& in) {
    if (in.t_s > 66.0) throw std::runtime_error("guidance computer offline");
    return pure_steering(in);
  };
  Simulation a(m, failing);
  a.advance_to(62.0);
  const Snapshot before = a.save_state();
  CHECK_THROWS_WITH(a.advance_to(90.0), "guidance computer offline");
  const Snapshot after = a.save_state();
  Simulation b(after, failing);  // the failed call is replayed, its exception ignored
  CHECK(b.time_s() == a.time_s());
  for (std::size_t i = 0; i < kStateSize; ++i) CHECK(same_bits(b.state()[i], a.state()[i]));
  Simulation c(before, failing);  // rewound before it, the flight fails again the same way
  CHECK_THROWS_WITH(c.advance_to(90.0), "guidance computer offline");
  CHECK(c.time_s() == a.time_s());
  // Rewound before it with a working callback, the flight goes on.
  Simulation d(before, pure_steering);
  d.run();
  CHECK(d.finished());
  CHECK(d.events().size() == m.flight.phases.size());
}
