// Tabulated lift C_L(M, alpha) (aero.lift_file): the model against hand values, the alpha solver
// against the force balance it solves, a linear table against the lift-curve slope it equals,
// and the lift column against an independent bilinear evaluation of the table.
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/dynamics/flight_conditions.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double kDeg = kPi / 180.0;
/// C_L = 2 alpha up to 4 deg, then half that slope, at Mach 0 and 5 (the second Mach 20 % less).
Table2D saturating_lift() {
  const double a1 = 4.0 * kDeg, a2 = 30.0 * kDeg;
  const double c1 = 2.0 * a1, c2 = c1 + 1.0 * (a2 - a1);
  return Table2D({0.0, 5.0}, {0.0, a1, a2}, {0.0, c1, c2, 0.0, 0.8 * c1, 0.8 * c2});
}
/// The same table evaluated by hand (bilinear on its grid, clamped), for alpha >= 0.
double saturating_cl(double mach, double alpha) {
  const double a1 = 4.0 * kDeg, a2 = 30.0 * kDeg;
  const double c1 = 2.0 * a1, c2 = c1 + 1.0 * (a2 - a1);
  alpha = std::min(alpha, a2);
  const double at_mach0 = alpha <= a1 ? c1 * alpha / a1 : c1 + (c2 - c1) * (alpha - a1) / (a2 - a1);
  const double w = std::min(std::max(mach / 5.0, 0.0), 1.0);
  return at_mach0 * (1.0 - 0.2 * w);
}
Mission with_lift(Table2D cl) {
  Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  for (auto& s : m.vehicle.stages) {
    if (s.aerodynamics.lift_slope_per_rad.empty()) continue;
    s.aerodynamics.lift_slope_per_rad = Table1D();
    s.aerodynamics.lift_coefficient = cl;
  }
  return m;
}
}  // namespace

TEST_CASE("lift model: table values, slopes and the slope at zero", "[aero][lift]") {
  const Lift lift(saturating_lift());
  CHECK_FALSE(lift.linear());
  CHECK_THAT(lift.coefficient(0.0, 2.0 * kDeg), WithinRel(4.0 * kDeg, 1e-12));
  CHECK_THAT(lift.coefficient(2.5, 10.0 * kDeg), WithinRel(saturating_cl(2.5, 10.0 * kDeg), 1e-12));
  CHECK_THAT(lift.slope(0.0), WithinRel(2.0, 1e-6));
  CHECK_THAT(lift.coefficient_slope(0.0, 10.0 * kDeg), WithinRel(1.0, 1e-6));
  CHECK_THAT(lift.coefficient(0.0, 40.0 * kDeg), WithinRel(saturating_cl(0.0, 30.0 * kDeg), 1e-12));  // held
  const Lift linear(Table1D({0.0}, {2.0}));
  CHECK(linear.linear());
  CHECK_THAT(linear.coefficient(3.0, 0.1), WithinRel(0.2, 1e-15));
}

TEST_CASE("tabulated alpha solver meets T sin(alpha) + q S C_L(alpha) = F, and flags the limit", "[aero][lift]") {
  const Lift lift(saturating_lift());
  const double thrust = 1e5, qs = 3e4 * 1.5, mach = 1.7;
  for (double f : {-2e4, -500.0, 0.0, 300.0, 1.2e4, 2.5e4}) {
    bool limited = true;
    const double a = solve_alpha_tabulated(thrust, qs, lift, mach, f, 20.0 * kDeg, limited);
    INFO("F = " << f << ": alpha " << a / kDeg << " deg");
    CHECK_FALSE(limited);
    const double cl = saturating_cl(mach, std::abs(a));
    CHECK_THAT(thrust * std::sin(a) + qs * (a < 0 ? -cl : cl), WithinAbs(f, 1e-7 * std::max(1.0, std::abs(f))));
  }
  bool limited = false;
  const double cap = solve_alpha_tabulated(thrust, qs, lift, mach, 1e6, 8.0 * kDeg, limited);
  CHECK(limited);
  CHECK(cap == 8.0 * kDeg);
  // AutoDiff: d alpha / d F = 1 / (T cos alpha + q S dC_L/dalpha) (implicit function theorem).
  const AutoDiff fa(1.2e4, derivative_direction(0, 1.0));
  const AutoDiff a = solve_alpha_tabulated(AutoDiff(thrust), AutoDiff(qs), lift, AutoDiff(mach), fa, AutoDiff(20.0 * kDeg), limited);
  const double slope = lift.coefficient_slope(mach, a.value());
  CHECK_THAT(derivative_of(a, 0), WithinRel(1.0 / (thrust * std::cos(a.value()) + qs * slope), 1e-6));
}

TEST_CASE("a linear lift table flies as the lift-curve slope it equals", "[aero][lift]") {
  const Mission plain = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  // C_L = 2 alpha (the default stages' lift_slope_per_rad = 2.0) at every Mach.
  const Mission tabled = with_lift(Table2D({0.0, 10.0}, {0.0, 30.0 * kDeg}, {0.0, 2.0 * 30.0 * kDeg, 0.0, 2.0 * 30.0 * kDeg}));
  Simulation a(plain), b(tabled);
  a.run();
  b.run();
  const Summary sa = a.summary(), sb = b.summary();
  CHECK(sa.status == sb.status);
  // The two differ by rounding (the table's secant C_L / alpha against the slope; another
  // solver), which makes the integrator take other steps: so they can differ by as much as the
  // integration's own error, 0.16 m on perigee at rtol 1e-10 (measured 4.5 mm, then 2.4 cm once
  // the US76 table changed in its last digits). A lift slope 5 % smaller moves it by 145 m.
  CHECK_THAT(sb.perigee_alt_m, WithinAbs(sa.perigee_alt_m, 0.2));
  CHECK_THAT(sb.apogee_alt_m, WithinAbs(sa.apogee_alt_m, 0.2));
  CHECK_THAT(sb.max_alpha_rad.value, WithinRel(sa.max_alpha_rad.value, 1e-8));
}

TEST_CASE("a saturating lift table: the lift column is q S C_L(M, |alpha|) sign(alpha)", "[aero][lift]") {
  Simulation sim(with_lift(saturating_lift()));
  sim.run();
  REQUIRE(sim.status() == Status::kOrbit);
  const Trajectory& tr = sim.trajectory();
  const auto& lift = tr.column("lift_N");
  const auto& q = tr.column("q_Pa");
  const auto& mach = tr.column("mach");
  const auto& alpha = tr.column("alpha_deg");
  const auto& stage = tr.column("stage");
  int checked = 0, beyond_knee = 0;
  for (std::size_t i = 0; i < lift.size(); ++i) {
    if (stage[i] > 2.0 || q[i] < 1.0) continue;  // stages 1 and 2 carry the table
    const double area = stage[i] == 1.0 ? 0.25 * kPi * 1.4 * 1.4 : 0.25 * kPi * 1.2 * 1.2;
    const double a = alpha[i] * kDeg;
    const double expected = q[i] * area * saturating_cl(mach[i], std::abs(a)) * (a < 0 ? -1.0 : 1.0);
    INFO("row " << i << ": alpha " << alpha[i] << " deg, Mach " << mach[i]);
    CHECK_THAT(lift[i], WithinAbs(expected, 1e-9 * std::max(1.0, std::abs(expected))));
    ++checked;
    beyond_knee += std::abs(alpha[i]) > 4.0;
  }
  CHECK(checked > 100);
  CHECK(beyond_knee > 0);  // the flight reaches the table's second segment
}
