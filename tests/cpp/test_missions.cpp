// Whole missions: Curtis gravity turn (published table), the default MSLV and VEGA reaching orbit,
// event accuracy, the delta-v budget, the gamma program, determinism, the stepping API.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <thread>

#include "catch_compat.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
Mission load(const std::string& name) { return load_mission(mslv_test::source_path("data/missions/" + name)); }

double at_time(const Trajectory& tr, const std::string& col, double t) {
  const auto& ts = tr.column("t_s");
  const auto& c = tr.column(col);
  for (std::size_t i = 0; i < ts.size(); ++i)
    if (ts[i] == t) return c[i];
  FAIL("no row at t = " << t);
  return 0.0;
}
}  // namespace

TEST_CASE("Curtis gravity turn n = 7 matches the published table to 0.1 %", "[missions][curtis]") {
  Simulation sim(load("curtis_n7.toml"));
  sim.run();
  const Summary s = sim.summary();
  const double tol = 1e-3;
  CHECK_THAT(s.t_final_s, WithinRel(238.776, tol));
  CHECK_THAT(s.speed_mps, WithinRel(5736.6, tol));
  CHECK_THAT(s.gamma_rad * kRadToDeg, WithinRel(9.165, tol));
  CHECK_THAT(s.alt_m, WithinRel(110.38e3, tol));
  CHECK_THAT(s.downrange_m, WithinRel(318.33e3, tol));
  CHECK_THAT(s.losses.drag_mps, WithinRel(298.0, tol));
  CHECK_THAT(s.losses.gravity_mps, WithinRel(1410.3, tol));
  CHECK_THAT(s.max_q_Pa.value, WithinRel(15.86e3, tol));
  CHECK_THAT(s.max_q_Pa.t_s, WithinRel(67.85, tol));
  CHECK_THAT(s.max_q_Pa.alt_m, WithinRel(9.79e3, tol));
  const Trajectory& tr = sim.trajectory();
  const double t_ref[] = {50, 100, 150, 200}, v_ref[] = {216.4, 579.7, 1478.6, 3203.2};
  const double g_ref[] = {79.52, 48.07, 23.89, 12.66}, h_ref[] = {5.31, 21.39, 47.54, 80.03};
  for (int i = 0; i < 4; ++i) {
    INFO("t = " << t_ref[i]);
    CHECK_THAT(at_time(tr, "speed_m_s", t_ref[i]), WithinRel(v_ref[i], 1e-3));
    CHECK_THAT(at_time(tr, "gamma_deg", t_ref[i]), WithinRel(g_ref[i], 1e-3));
    CHECK_THAT(at_time(tr, "alt_m", t_ref[i]) / 1e3, WithinRel(h_ref[i], 1.5e-3));  // table gives 3-4 digits
  }
}

TEST_CASE("Curtis gravity turn n = 15 matches the published table to 0.1 %", "[missions][curtis]") {
  Simulation sim(load("curtis_n15.toml"));
  sim.run();
  const Summary s = sim.summary();
  CHECK_THAT(s.t_final_s, WithinRel(260.000, 1e-3));
  CHECK_THAT(s.speed_mps, WithinRel(8621.3, 1e-3));
  CHECK_THAT(s.gamma_rad * kRadToDeg, WithinRel(8.813, 1e-3));
  CHECK_THAT(s.alt_m, WithinRel(133.30e3, 1e-3));
  CHECK_THAT(s.downrange_m, WithinRel(462.28e3, 1e-3));
  CHECK_THAT(s.losses.drag_mps, WithinRel(298.1, 1e-3));
  CHECK_THAT(s.losses.gravity_mps, WithinRel(1441.3, 1e-3));
}

TEST_CASE("the default MSLV reaches a closed orbit with perigee above 200 km", "[missions]") {
  Simulation sim(load("mslv_default.toml"));
  REQUIRE(sim.run() == Status::kOrbit);
  const Summary s = sim.summary();
  CHECK(s.perigee_alt_m > 200e3);
  CHECK(s.orbit.eccentricity < 0.05);
  const Mission& m = sim.mission();
  // Lift-off mass: the first row's mass is the sum of the file's masses.
  double liftoff = m.vehicle.payload_mass_kg;
  for (const auto& st : m.vehicle.stages) liftoff += st.inert_mass_kg + st.propellant_mass_kg;
  for (const auto& j : m.vehicle.jettison_items) liftoff += j.mass_kg;
  CHECK(liftoff == 200.0 + 100.0 + 1000 + 9000 + 350 + 2800 + 90 + 700);
  CHECK_THAT(sim.trajectory().column("mass_kg").front(), WithinRel(liftoff, 1e-15));
  // Separations drop exactly the inert mass of the spent stage: both of them.
  int separations = 0;
  for (const auto& e : sim.events()) {
    if (e.name.find("S1 separation") != std::string::npos) {
      CHECK_THAT(e.mass_before_kg - e.mass_after_kg, WithinRel(1000.0, 1e-9));
      ++separations;
    }
    if (e.name.find("S2 separation") != std::string::npos) {
      CHECK_THAT(e.mass_before_kg - e.mass_after_kg, WithinRel(350.0, 1e-9));
      ++separations;
    }
  }
  CHECK(separations == 2);
}

TEST_CASE("VEGA reaches orbit with its four stages and the fairing dropped on heat flux", "[missions][vega]") {
  Simulation sim(load("vega.toml"));
  REQUIRE(sim.run() == Status::kOrbit);
  const Summary s = sim.summary();
  CHECK(s.perigee_alt_m > 600e3);
  CHECK(s.apogee_alt_m < 800e3);
  CHECK_THAT(s.orbit.inclination_rad * kRadToDeg, WithinAbs(97.5, 1.5));
  bool fairing = false;
  for (const auto& e : sim.events()) {
    if (e.name != "jettison fairing") continue;
    fairing = true;
    CHECK_THAT(e.mass_before_kg - e.mass_after_kg, WithinRel(540.0, 1e-12));
    // The root lies on the threshold: rho V^3 / 2 = 1135 W/m^2 at the event row.
    const auto& tr = sim.trajectory();
    const auto& t = tr.column("t_s");
    const auto& q = tr.column("heat_flux_W_m2");
    int rows = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] == e.t_s) {
        CHECK_THAT(q[i], WithinRel(1135.0, 1e-6));
        ++rows;
      }
    CHECK(rows >= 1);  // the event has its rows
  }
  CHECK(fairing);
  int separations = 0;
  for (const auto& e : sim.events()) separations += e.stage_after == e.stage_before + 1;
  CHECK(separations == 3);  // four stages: three separations
  // Published sequence: max q near 53 s (Vega User's Manual). The mission flies each
  // solid motor at its constant average thrust (the documented simplification; the P80's real
  // curve starts higher), which puts max q about 7 s late: within 15 % of the published time.
  CHECK_THAT(s.max_q_Pa.t_s, WithinAbs(53.0, 0.15 * 53.0));
}

TEST_CASE("delta-v budget closes on a non-rotating Earth", "[missions][budget]") {
  Mission m = load("mslv_default.toml");
  m.earth.rotation_radps = 0.0;
  m.integrator.rtol = 1e-10;
  Simulation sim(m);
  sim.run();
  const LossBudget b = sim.summary().losses;
  CHECK(b.gravity_mps > 500.0);
  CHECK(b.drag_mps > 50.0);
  CHECK(b.steering_mps > 1.0);
  CHECK(b.back_pressure_mps > 10.0);
  CHECK_THAT(b.residual_mps(), WithinAbs(0.0, 1e-6 * b.ideal_mps));
}

TEST_CASE("the vehicle follows the gamma(mu) program it is given", "[missions][steering]") {
  Mission m = load("mslv_default.toml");
  Simulation sim(m);
  sim.run();
  const auto& g = std::get<GammaProgramConfig>(m.flight.phases[1].steering);
  const Trajectory& tr = sim.trajectory();
  const auto& phase = tr.column("phase");
  const auto& mu = tr.column("mass_fraction");
  const auto& gamma = tr.column("gamma_deg");
  const auto& limited = tr.column("alpha_limited");
  const double g_start = 89.5;  // 90 deg less the pitch kick
  int checked = 0;
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (phase[i] != 2 || limited[i] != 0.0 || mu[i] < g.mu1 + 0.02) continue;
    const double z = mu[i] >= g.mu2 ? 0.0 : (mu[i] - g.mu2) / (g.mu1 - g.mu2);
    const double prog = g.gamma_end_rad * kRadToDeg + (g_start - g.gamma_end_rad * kRadToDeg) * z * z;
    CHECK_THAT(gamma[i], WithinAbs(prog, 0.2));  // within the tracking transient of the start
    ++checked;
  }
  CHECK(checked > 50);
}

TEST_CASE("two simulations on two threads give the same bits as run one after the other", "[determinism]") {
  const Mission a = load("mslv_default.toml");
  const Mission b = load("vega.toml");
  Simulation sa(a), sb(b);
  sa.run();
  sb.run();
  Simulation ta(a), tb(b);
  std::thread t1([&] { ta.run(); });
  std::thread t2([&] { tb.run(); });
  t1.join();
  t2.join();
  // Bit for bit (NaN columns included: the impact point is NaN where there is none).
  auto bits = [](const Trajectory& t) {
    std::vector<std::uint64_t> out;
    for (const auto& c : t.columns())
      for (double v : c) {
        std::uint64_t u;
        std::memcpy(&u, &v, sizeof u);
        out.push_back(u);
      }
    return out;
  };
  REQUIRE(bits(ta.trajectory()) == bits(sa.trajectory()));
  REQUIRE(bits(tb.trajectory()) == bits(sb.trajectory()));
  CHECK(ta.summary().integrator.steps == sa.summary().integrator.steps);
}

TEST_CASE("a run without trajectory rows has the same summary, events and state, bit for bit", "[api]") {
  for (const char* name : {"mslv_default.toml", "vega.toml", "curtis_n7.toml"}) {
    INFO(name);
    Mission m = load(name);
    Simulation full(m);
    full.run();
    m.output.record_trajectory = false;
    Simulation bare(m);
    bare.run();
    CHECK(bare.trajectory().rows() == 0);
    REQUIRE(full.trajectory().rows() > 100);
    CHECK(bare.state() == full.state());
    REQUIRE(bare.events().size() == full.events().size());
    for (std::size_t k = 0; k < full.events().size(); ++k) CHECK(bare.events()[k].t_s == full.events()[k].t_s);
    const Summary a = full.summary(), b = bare.summary();
    // The row-sampled maxima are sampled at the same grid and event times without rows.
    CHECK(b.max_axial_accel_g.value == a.max_axial_accel_g.value);
    CHECK(b.max_alpha_rad.value == a.max_alpha_rad.value);
    CHECK(b.max_q_alpha_Pa_rad.value == a.max_q_alpha_Pa_rad.value);
    CHECK(b.max_q_Pa.value == a.max_q_Pa.value);
    CHECK(b.max_heat_flux_Wpm2.value == a.max_heat_flux_Wpm2.value);
    CHECK(b.alpha_limited_rows == a.alpha_limited_rows);
    CHECK(b.losses.gravity_mps == a.losses.gravity_mps);
    CHECK(b.integrator.steps == a.integrator.steps);
  }
}

TEST_CASE("selected columns are those of the full trajectory, bit for bit, and bad names are refused", "[api]") {
  Mission m = load("vega.toml");
  Simulation full(m);
  full.run();
  m.output.columns = {"pitch_rate_deg_s", "t_s", "alt_m", "inertial_speed_m_s"};
  Simulation some(m);
  some.run();
  const Trajectory& a = full.trajectory();
  const Trajectory& b = some.trajectory();
  REQUIRE(b.names() == std::vector<std::string>{"t_s", "alt_m", "inertial_speed_m_s", "pitch_rate_deg_s"});  // standard order
  REQUIRE(a.names().size() == trajectory_column_names().size());
  for (const auto& n : b.names()) CHECK(b.column(n) == a.column(n));
  CHECK(some.summary().max_axial_accel_g.value == full.summary().max_axial_accel_g.value);
  CHECK_THROWS_AS(b.column("mach"), ConfigError);
  m.output.columns = {"t_s", "machh"};
  try {
    Simulation bad(m);
    FAIL("no error for an unknown column");
  } catch (const ConfigError& e) {
    CHECK(e.key() == "output.columns[2]");
    CHECK(std::string(e.what()).find("did you mean 'mach'") != std::string::npos);
  }
}

TEST_CASE("stepping with advance_to ends where run() ends, bit for bit", "[api]") {
  const Mission m = load("mslv_default.toml");
  Simulation whole(m);
  whole.run();
  Simulation stepped(m);
  double t = 0.0;
  int guard = 0;
  while (stepped.advance_to(t += 7.3) == Status::kRunning && ++guard < 10000) {
    CHECK_THAT(stepped.time_s(), WithinAbs(t, 1e-9));
    const FlightConditions fc = stepped.flight_conditions();
    CHECK(fc.x.t_s == stepped.time_s());
  }
  CHECK(stepped.status() == whole.status());
  CHECK(stepped.state() == whole.state());
  CHECK(stepped.events().size() == whole.events().size());
}

TEST_CASE("external steering reproducing the gravity turn gives identical results", "[api][steering]") {
  Mission m = load("curtis_n7.toml");
  Simulation builtin(m);
  builtin.run();
  m.flight.phases[1].steering = ExternalSteeringConfig{};
  Simulation ext(m, [](const SteeringInput&) { return SteeringCommand{}; });
  ext.run();
  CHECK(ext.state() == builtin.state());
  Mission no_cb = m;
  CHECK_THROWS_AS(Simulation(no_cb).run(), ConfigError);
}
