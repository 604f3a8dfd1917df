// Exact solutions (DESIGN.md section 5): Tsiolkovsky, vertical flight in uniform gravity,
// burnout time, throttled burn.
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

TEST_CASE("vacuum, no gravity: final speed is the Tsiolkovsky delta-v", "[analytic]") {
  const double inert = 1000.0, prop = 4000.0, isp = 300.0, thrust = 50e3;
  Mission m = mslv_test::vertical_burn(inert, prop, isp, thrust, 0.0, 6.378e6);
  Simulation sim(m);
  REQUIRE(sim.run() == Status::kSuborbital);
  const double c = isp * m.earth.g0_mps2;
  const double dv = c * std::log((inert + prop) / inert);
  CHECK_THAT(sim.state()[kSpeed], WithinRel(dv, 1e-9));
  CHECK_THAT(sim.summary().losses.ideal_mps, WithinRel(dv, 1e-9));
  CHECK_THAT(sim.state()[kMass], WithinRel(inert, 1e-12));
}

TEST_CASE("vertical flight in uniform gravity matches v(t) and h(t) in closed form", "[analytic]") {
  // A huge Earth makes gravity uniform (g varies by 2 h / R < 2e-8 over the flight).
  const double inert = 2000.0, prop = 8000.0, isp = 250.0, thrust = 250e3, g = 9.81, R = 1e13;
  Mission m = mslv_test::vertical_burn(inert, prop, isp, thrust, g, R);
  m.output.dt_s = 5.0;
  Simulation sim(m);
  sim.run();
  const double c = isp * m.earth.g0_mps2, mdot = thrust / c, m0 = inert + prop;
  const auto& t = sim.trajectory().column("t_s");
  const auto& v = sim.trajectory().column("speed_m_s");
  const auto& h = sim.trajectory().column("alt_m");
  REQUIRE(t.size() > 5);
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double mt = m0 - mdot * t[i];
    const double v_exact = c * std::log(m0 / mt) - g * t[i];
    const double h_exact = c * (t[i] - mt / mdot * std::log(m0 / mt)) - 0.5 * g * t[i] * t[i];
    INFO("t = " << t[i]);
    CHECK_THAT(v[i], WithinRel(v_exact, 1e-7));
    // h = r - R: on an Earth of 1e13 m radius r carries rtol |r| = 100 m of error budget and 2 mm
    // of rounding, so altitude is checked to 1 ppm (speed, a state of its own, to 0.1 ppm).
    CHECK_THAT(h[i], WithinAbs(h_exact, 1e-6 * h_exact + 1e-2));
  }
}

TEST_CASE("burnout event is found at propellant / mass flow to the integrator tolerance", "[analytic][events]") {
  for (double rtol : {1e-6, 1e-9, 1e-12}) {
    Mission m = mslv_test::vertical_burn(500.0, 3000.0, 280.0, 60e3, 9.81, 6.378e6);
    m.integrator.rtol = rtol;
    Simulation sim(m);
    sim.run();
    const double t_burn = 3000.0 / (60e3 / (280.0 * m.earth.g0_mps2));
    REQUIRE(sim.events().size() == 1);
    INFO("rtol " << rtol);
    CHECK(sim.events()[0].trigger == "depletion");
    CHECK_THAT(sim.events()[0].t_s, WithinRel(t_burn, 10 * rtol));
  }
}

TEST_CASE("an external callback with throttle 1/2 doubles the burn time", "[analytic][steering]") {
  Mission m = mslv_test::vertical_burn(500.0, 3000.0, 280.0, 60e3, 9.81, 6.378e6);
  m.flight.phases[0].end = {{Trigger::Kind::kAltitude, 100.0}};
  PhaseConfig p2;
  p2.name = "external";
  p2.thrust = true;
  p2.pitch_kick_rad = 1.0 * kDegToRad;
  p2.steering = ExternalSteeringConfig{};
  m.flight.phases.push_back(p2);
  int calls = 0;
  Simulation sim(m, [&](const SteeringInput&) {
    ++calls;
    SteeringCommand c;
    c.throttle = 0.5;
    return c;
  });
  sim.run();
  const double mdot = 60e3 / (280.0 * m.earth.g0_mps2);
  const double t_up = sim.events().at(0).t_s;
  const double t_end = sim.events().back().t_s;
  CHECK(calls > 10);
  CHECK_THAT(t_end, WithinRel(t_up + (3000.0 - mdot * t_up) / (0.5 * mdot), 1e-9));
}

TEST_CASE("thrust below weight ends with status no_liftoff, not an exception", "[analytic][status]") {
  Mission m = mslv_test::vertical_burn(5000.0, 5000.0, 250.0, 90e3, 9.81, 6.378e6);  // T/W = 0.92
  Simulation sim(m);
  CHECK(sim.run() == Status::kNoLiftoff);
  CHECK_THAT(sim.summary().message, mslv_test::contains("T/W"));
  CHECK(sim.trajectory().rows() == 1);
}

TEST_CASE("a vehicle that burns out during the vertical rise falls back and impacts", "[analytic][status]") {
  Mission m = mslv_test::vertical_burn(1000.0, 1000.0, 250.0, 30e3, 9.81, 6.378e6);
  m.flight.phases[0].end = {{Trigger::Kind::kAltitude, 1e6}};
  PhaseConfig coast;
  coast.name = "ballistic";
  coast.steering = VerticalRiseConfig{};
  coast.end = {{Trigger::Kind::kDuration, 1e5}};
  m.flight.phases.push_back(coast);
  m.flight.impact_altitude_m = 0.0;
  Simulation sim(m);
  CHECK(sim.run() == Status::kImpact);
  // The ending is a status with a message.
  CHECK_THAT(sim.summary().message, mslv_test::contains("impact"));
  CHECK(sim.state()[kSpeed] < -100.0);
  // No drag, point-mass gravity, no rotation: from burnout on, the energy V^2/2 - mu/r is
  // conserved, so the apex and the impact speed follow in closed form.
  const double mu = m.earth.mu_m3ps2, R = m.earth.radius_m;
  const EventRecord* burnout = nullptr;
  for (const auto& e : sim.events())
    if (e.trigger == "depletion") burnout = &e;
  REQUIRE(burnout != nullptr);
  const double rb = R + burnout->alt_m, vb = burnout->speed_mps;
  const double energy = 0.5 * vb * vb - mu / rb;
  const double apex_alt = -mu / energy - R;
  const auto& t = sim.trajectory().column("t_s");
  const auto& alt = sim.trajectory().column("alt_m");
  double highest = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) highest = std::max(highest, alt[i]);
  // the 1 s grid samples the apex within g dt^2 / 8 of the top
  CHECK(highest <= apex_alt + 1e-3);
  CHECK(highest >= apex_alt - 9.81 / 8.0 - 1e-3);
  const double r_impact = sim.state()[kRadius];
  CHECK_THAT(sim.state()[kSpeed], WithinRel(-std::sqrt(2.0 * (energy + mu / r_impact)), 1e-8));
  // impact fires 1 mm below the threshold (so rounding on the pad cannot fire it)
  CHECK_THAT(sim.state()[kRadius] - m.earth.radius_m, WithinAbs(-1e-3, 1e-6));
}
