// mslv's own Adams integrator (integrator.engine = "mslv") against SUNDIALS CVODES, an independent
// implementation of the same method: the same steps and the same bits on every shipped mission
// (with the integrals in and out of the error test, both formulations, a capped order and step)
// and on a testbed's sampled flight; and against the analytic solution of a linear oscillator
// system (the state, the dense output and its derivative, a root, the stop time).
#include <cmath>
#include <string>
#include <vector>

#include "catch_compat.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/integrator.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;

namespace {

using EngineKind = IntegratorSettings::Engine;

Mission with_engine(Mission m, EngineKind e) {
  m.integrator.engine = e;
  return m;
}

/// Everything a run gives, compared bit for bit (NaN equal to NaN: the falls' fields of a body
/// that did not come down).
void check_same_run(const Simulation& a, const Simulation& b) {
  CHECK(a.status() == b.status());
  CHECK(a.state() == b.state());
  const Trajectory& ta = a.trajectory();
  const Trajectory& tb = b.trajectory();
  REQUIRE(ta.names() == tb.names());
  REQUIRE(ta.rows() == tb.rows());
  for (const auto& n : ta.names()) {
    INFO("column " << n);
    const auto& ca = ta.column(n);
    const auto& cb = tb.column(n);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < ca.size(); ++i)
      if (!(ca[i] == cb[i] || (std::isnan(ca[i]) && std::isnan(cb[i])))) ++differ;
    CHECK(differ == 0);
  }
  REQUIRE(a.events().size() == b.events().size());
  for (std::size_t k = 0; k < a.events().size(); ++k) {
    CHECK(a.events()[k].t_s == b.events()[k].t_s);
    CHECK(a.events()[k].name == b.events()[k].name);
  }
  const Summary sa = a.summary(), sb = b.summary();
  CHECK(sa.integrator.steps == sb.integrator.steps);
  CHECK(sa.integrator.rhs_evaluations == sb.integrator.rhs_evaluations);
  CHECK(sa.integrator.root_evaluations == sb.integrator.root_evaluations);
  CHECK(sa.integrator.error_test_failures == sb.integrator.error_test_failures);
  CHECK(sa.integrator.nonlinear_failures == sb.integrator.nonlinear_failures);
  CHECK(sa.integrator.reinitialisations == sb.integrator.reinitialisations);
  CHECK(sa.max_q_Pa.value == sb.max_q_Pa.value);
  CHECK(sa.max_q_Pa.t_s == sb.max_q_Pa.t_s);
  CHECK(sa.losses.drag_mps == sb.losses.drag_mps);
  REQUIRE(sa.drops.size() == sb.drops.size());
  for (std::size_t k = 0; k < sa.drops.size(); ++k) {
    INFO("drop " << sa.drops[k].name);
    CHECK(sa.drops[k].impacted == sb.drops[k].impacted);
    if (sa.drops[k].impacted) {
      CHECK(sa.drops[k].t_s == sb.drops[k].t_s);
      CHECK(sa.drops[k].lat_rad == sb.drops[k].lat_rad);
      CHECK(sa.drops[k].lon_rad == sb.drops[k].lon_rad);
    }
  }
}

void check_engines_agree(const Mission& m) {
  Simulation mine(with_engine(m, EngineKind::kMslv));
  mine.run();
  Simulation cvodes(with_engine(m, EngineKind::kCvode));
  cvodes.run();
  REQUIRE(mine.summary().integrator.steps > 100);
  check_same_run(mine, cvodes);
}

/// Seven undamped oscillators x'' = -w_k^2 x in the 14 components (x_k, v_k), x_k(0) = 1,
/// v_k(0) = 0: x_k = cos(w_k t), v_k = -w_k sin(w_k t). Root: x_0 falling through zero.
struct Oscillators : OdeSystem {
  static constexpr std::size_t kN = kStateSize;
  double w(std::size_t k) const { return 0.5 + 0.37 * static_cast<double>(k); }
  void rhs(double, const double* y, double* ydot) override {
    for (std::size_t k = 0; k < kN / 2; ++k) {
      ydot[2 * k] = y[2 * k + 1];
      ydot[2 * k + 1] = -w(k) * w(k) * y[2 * k];
    }
  }
  void roots(double, const double* y, double* g) override { g[0] = y[0]; }
  double exact(std::size_t i, double t, int derivative = 0) const {
    const double wk = w(i / 2);
    const double x = std::cos(wk * t), s = std::sin(wk * t);
    if (i % 2 == 0) return derivative == 0 ? x : -wk * s;
    return derivative == 0 ? -wk * s : -wk * wk * x;
  }
};

struct Flight {
  std::vector<double> t;
  std::vector<std::vector<double>> y;
  double root_t = 0.0;
  int root_dir = 0;
  IntegratorStats stats;
};

/// Integrates the oscillators from 0 with one falling root, restarting after it, to t_end.
Flight fly_oscillators(EngineKind engine, double t_end) {
  Oscillators sys;
  IntegratorSettings s;
  s.engine = engine;
  s.rtol = 1e-10;
  Integrator in(sys, Oscillators::kN, s, std::vector<double>(Oscillators::kN, 1e-12));
  std::vector<double> y(Oscillators::kN);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = sys.exact(i, 0.0);
  std::vector<int> found(1, 0);
  in.reset(0.0, y.data(), {-1});
  Flight f;
  double t = 0.0;
  bool rooted = false;
  while (t < t_end) {
    const Integrator::Outcome o = in.step(t_end, t, y.data(), found);
    f.t.push_back(t);
    f.y.push_back(y);
    if (o == Integrator::Outcome::kRoot && !rooted) {
      rooted = true;
      f.root_t = t;
      f.root_dir = found[0];
      in.reset(t, y.data(), {});  // on past the root without it
    }
  }
  f.stats = in.stats();
  return f;
}

}  // namespace

TEST_CASE("mslv's Adams engine flies every shipped mission as CVODES does, bit for bit", "[integrator][missions]") {
  for (const char* name : {"mslv_default.toml", "vega.toml", "curtis_n7.toml", "curtis_n15.toml"}) {
    INFO(name);
    check_engines_agree(load_mission(mslv_test::source_path(std::string("data/missions/") + name)));
  }
}

TEST_CASE("the engines agree with the integrals out of the error test, inertially, at a capped order and step",
          "[integrator][missions]") {
  const Mission base = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  Mission m = base;
  m.integrator.integrals_in_error_test = false;  // weights with a norm over part of the state
  INFO("integrals out of the error test");
  check_engines_agree(m);
  m = base;
  m.integrator.formulation = IntegratorSettings::Formulation::kInertial;
  INFO("inertial formulation");
  check_engines_agree(m);
  m = base;
  m.integrator.max_order = 5;
  m.integrator.max_step_s = 2.0;
  m.integrator.rtol = 1e-8;
  INFO("max_order 5, max_step_s 2, rtol 1e-8");
  check_engines_agree(m);
}

TEST_CASE("the engines agree on a testbed's sampled flight (a stop at every tick, restarts on changes)",
          "[integrator][testbed]") {
  Simulation mine(with_engine(mslv_test::air_launched_burn(20.0), EngineKind::kMslv));
  Simulation cvodes(with_engine(mslv_test::air_launched_burn(20.0), EngineKind::kCvode));
  for (Simulation* sim : {&mine, &cvodes}) {
    for (long k = 0; sim->status() == Status::kRunning && k < 2000; ++k) {
      SampledCommand c;
      c.kind = SampledCommand::Kind::kAttitude;
      c.pitch_rad = (25.0 - 0.5 * static_cast<double>(k / 5)) * kPi / 180.0;  // changes every 5th tick
      c.yaw_rad = 0.5 * kPi;
      sim->set_command(c);
      sim->advance_to(static_cast<double>(k + 1) / 50.0);
    }
  }
  CHECK(mine.command_changes() > 100);
  check_same_run(mine, cvodes);
}

TEST_CASE("mslv's Adams engine solves linear oscillators to their tolerance, with CVODES' steps and bits",
          "[integrator]") {
  const double t_end = 20.0;
  const Flight mine = fly_oscillators(EngineKind::kMslv, t_end);
  const Flight cvodes = fly_oscillators(EngineKind::kCvode, t_end);
  Oscillators sys;
  // The root of x_0 = cos(0.5 t) falling: t = pi.
  CHECK(mine.root_dir == -1);
  CHECK_THAT(mine.root_t, WithinAbs(kPi, 1e-10));
  // The stop time is met exactly, and the global error is near the tolerance.
  REQUIRE(!mine.t.empty());
  CHECK(mine.t.back() == t_end);
  double worst = 0.0;
  for (std::size_t k = 0; k < mine.t.size(); ++k)
    for (std::size_t i = 0; i < Oscillators::kN; ++i)
      worst = std::max(worst, std::abs(mine.y[k][i] - sys.exact(i, mine.t[k])) / (1.0 + std::abs(sys.exact(i, 0.0, 1))));
  CHECK(worst < 1e-8);
  CHECK(worst > 1e-14);  // an integration, not the exact solution
  // Same steps, same bits as CVODES.
  CHECK(mine.t == cvodes.t);
  CHECK(mine.y == cvodes.y);
  CHECK(mine.stats.steps == cvodes.stats.steps);
  CHECK(mine.stats.rhs_evaluations == cvodes.stats.rhs_evaluations);
  CHECK(mine.stats.root_evaluations == cvodes.stats.root_evaluations);
  CHECK(mine.stats.error_test_failures == cvodes.stats.error_test_failures);
  CHECK(mine.stats.reinitialisations == 1);
}

TEST_CASE("the dense output of mslv's Adams engine follows the solution inside a step", "[integrator]") {
  Oscillators sys;
  IntegratorSettings s;
  s.rtol = 1e-10;
  Integrator in(sys, Oscillators::kN, s, std::vector<double>(Oscillators::kN, 1e-12));
  std::vector<double> y(Oscillators::kN), yi(Oscillators::kN), yd(Oscillators::kN);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = sys.exact(i, 0.0);
  std::vector<int> none;
  in.reset(0.0, y.data(), {});
  double t = 0.0, t_prev = 0.0, worst = 0.0, worst_rate = 0.0;
  int steps = 0;
  while (t < 5.0) {
    t_prev = t;
    in.step(5.0, t, y.data(), none);
    ++steps;
    if (steps < 20) continue;  // past the start-up at low order
    for (double f : {0.25, 0.5, 0.75}) {
      const double tm = t_prev + f * (t - t_prev);
      in.interpolate(tm, yi.data());
      in.interpolate_rate(tm, yd.data());
      for (std::size_t i = 0; i < Oscillators::kN; ++i) {
        worst = std::max(worst, std::abs(yi[i] - sys.exact(i, tm)));
        worst_rate = std::max(worst_rate, std::abs(yd[i] - sys.exact(i, tm, 1)));
      }
    }
  }
  // The interpolant carries the global error of the step ends (about 1e-8 here at rtol 1e-10)
  // plus its own, which is of the size of the local error.
  CHECK(steps > 40);
  CHECK(worst < 3e-8);
  CHECK(worst_rate < 1e-7);
  // Outside the last step: refused.
  CHECK_THROWS_AS(in.interpolate(t_prev - 0.5 * (t - t_prev), yi.data()), IntegrationError);
}
