// The linearised equations of motion (analysis/linearisation.hpp) against central finite
// differences of the right-hand side's values at neighbouring states and commands, taken here,
// outside the code under test: open loop (command held) and closed loop (the phase's law
// feeding back), in every phase of two shipped missions; and the structure physics dictates.
#include <cmath>
#include <string>

#include "catch_compat.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;

namespace {

constexpr int kN = static_cast<int>(kStateSize);

Mission load(const std::string& name) { return load_mission(mslv_test::source_path("data/missions/" + name)); }

/// Steps of the central differences: relative to the state's size, absolute for angles.
double step(int j, double xj) {
  switch (j) {
    case kRadius: return 1.0;                   // m
    case kLongitude: case kLatitude: case kFlightPathAngle: case kHeading: return 1e-6;  // rad
    case kSpeed: return 1e-6 * std::max(1.0, std::abs(xj));  // m/s
    default: return 1e-6 * std::abs(xj);       // mass
  }
}

/// |ad - fd| within 2e-5 of the element, `row_tol` of the row's largest entry (rows have units), and
/// three times the difference's own error, estimated by its change between steps h and 2h
/// (truncation and the rounding of values that cancel).
/// The running integrals' rates are differences of accelerations (e.g. vacuum minus actual
/// thrust per mass for the back-pressure loss), so their values are resolved only to about
/// 1e-14 of the acceleration scale (|V dot| + 10 m/s^2): `floor` gives, per row, that
/// resolution, and a column's allowance adds floor / step.
void check_close(const Eigen::MatrixXd& ad, const Eigen::MatrixXd& fd, const Eigen::MatrixXd& fd2,
                 const std::string& what, const Eigen::VectorXd& floor, const Eigen::VectorXd& steps,
                 double row_tol = 1e-7) {
  for (Eigen::Index i = 0; i < fd.rows(); ++i) {
    const double row = fd.row(i).cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < fd.cols(); ++j) {
      const double tol = 2e-5 * std::abs(fd(i, j)) + row_tol * row + 3.0 * std::abs(fd(i, j) - fd2(i, j)) +
                         floor(i) / steps(j) + 1e-12;
      INFO(what << ": row " << kStateNames[i] << ", column " << j << ": AD " << ad(i, j) << ", FD " << fd(i, j)
                << " (at 2h " << fd2(i, j) << ")");
      CHECK(std::abs(ad(i, j) - fd(i, j)) <= tol);
    }
  }
}

/// At the simulation's time: A, A_closed and B against central differences at steps h and 2h.
void check_at(const Simulation& sim, const std::string& where) {
  const Linearisation L = sim.linearisation();
  const StateVector x = sim.state();
  std::array<Eigen::MatrixXd, 2> fd_open, fd_closed, fd_b, fd_c, fd_c_closed, fd_d;
  for (int s = 0; s < 2; ++s) {
    fd_open[s].resize(kN, 7);
    fd_closed[s].resize(kN, 7);
    fd_b[s].resize(kN, kInputSize);
    fd_c[s].resize(3, 7);
    fd_c_closed[s].resize(3, 7);
    fd_d[s].resize(3, kInputSize);
    for (int j = 0; j < 7; ++j) {
      const double h = step(j, x[j]) * (s + 1);
      StateVector xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      const Linearisation p = sim.linearisation(xp, &L.u), m = sim.linearisation(xm, &L.u);
      const Linearisation pc = sim.linearisation(xp), mc = sim.linearisation(xm);
      for (int i = 0; i < kN; ++i) {
        fd_open[s](i, j) = (p.xdot[i] - m.xdot[i]) / (2.0 * h);
        fd_closed[s](i, j) = (pc.xdot[i] - mc.xdot[i]) / (2.0 * h);
      }
      fd_c[s].col(j) = (p.specific_force_body_mps2 - m.specific_force_body_mps2) / (2.0 * h);
      fd_c_closed[s].col(j) = (pc.specific_force_body_mps2 - mc.specific_force_body_mps2) / (2.0 * h);
    }
    for (int k = 0; k < kInputSize; ++k) {
      // At full throttle a throttle above 1 is clamped: the one-sided difference from below,
      // which is what B's throttle column is (analysis/linearisation.hpp).
      const bool full = k == 2 && L.u[2] >= 1.0;
      const double h = (k < 2 ? 1e-5 : 1e-6) * (s + 1);  // rad, or of the throttle
      std::array<double, kInputSize> up = L.u, um = L.u;
      if (!full) up[k] += h;
      um[k] -= h;
      const Linearisation p = sim.linearisation(x, &up), m = sim.linearisation(x, &um);
      for (int i = 0; i < kN; ++i) fd_b[s](i, k) = (p.xdot[i] - m.xdot[i]) / ((full ? 1.0 : 2.0) * h);
      fd_d[s].col(k) = (p.specific_force_body_mps2 - m.specific_force_body_mps2) / ((full ? 1.0 : 2.0) * h);
    }
  }
  Eigen::VectorXd floor = Eigen::VectorXd::Zero(kN), x_steps(7), u_steps(kInputSize);
  for (int i = 7; i < kN; ++i) floor(i) = 1e-14 * (std::abs(L.xdot[kSpeed]) + 10.0);
  for (int j = 0; j < 7; ++j) x_steps(j) = step(j, x[j]);
  u_steps << 1e-5, 1e-5, 1e-6;
  check_close(L.A.leftCols(7), fd_open[0], fd_open[1], where + " A", floor, x_steps);
  check_close(L.B, fd_b[0], fd_b[1], where + " B", floor, u_steps);
  REQUIRE(L.closed_loop);
  // A flight-path-rate law's alpha comes from an iterative solve whose implicit derivative uses
  // a numerical slope (flight_conditions.hpp, solve_alpha_general): 1e-6 of the row there.
  check_close(L.A_closed.leftCols(7), fd_closed[0], fd_closed[1], where + " A_closed", floor, x_steps, 1e-6);
  // the IMU's output matrices (rows: the specific force's body x, y, z), its values resolved to
  // about 1e-14 of the acceleration scale too
  const Eigen::VectorXd imu_floor =
      Eigen::VectorXd::Constant(3, 1e-14 * (L.specific_force_body_mps2.cwiseAbs().maxCoeff() + 10.0));
  check_close(L.C_imu.leftCols(7), fd_c[0], fd_c[1], where + " C_imu", imu_floor, x_steps);
  check_close(L.D_imu, fd_d[0], fd_d[1], where + " D_imu", imu_floor, u_steps);
  check_close(L.C_imu_closed.leftCols(7), fd_c_closed[0], fd_c_closed[1], where + " C_imu_closed", imu_floor, x_steps,
              1e-6);
  CHECK(L.C_imu.rightCols(kN - 7).cwiseAbs().maxCoeff() == 0.0);
  // the running integrals never feed back; the value is the integrator's right-hand side
  CHECK(L.A.rightCols(kN - 7).cwiseAbs().maxCoeff() == 0.0);
  CHECK(L.A_closed.rightCols(kN - 7).cwiseAbs().maxCoeff() == 0.0);
  for (int i = 0; i < kN; ++i) CHECK(std::isfinite(L.xdot[i]));
}

}  // namespace

/// The default mission with its second stage throttled to 3 g (the limit binds in the second
/// half of the burn), on the WGS-84 ellipsoid, flown in the inertial formulation.
Mission variant(const std::string& which) {
  Mission m = load("mslv_default.toml");
  if (which == "throttle limit") m.flight.phases[2].max_thrust_accel_g = 3.0;
  if (which == "wgs84") {
    m.earth.radius_m = 6378137.0;
    m.earth.flattening = 1.0 / 298.257223563;
  }
  if (which == "inertial") m.integrator.formulation = IntegratorSettings::Formulation::kInertial;
  return m;
}

TEST_CASE("Jacobians agree with central differences in every phase of the default mission and VEGA",
          "[linearisation]") {
  for (const char* name : {"mslv_default.toml", "vega.toml", "throttle limit", "wgs84", "inertial"}) {
    const std::string n = name;
    const Mission m = n.size() > 5 && n.substr(n.size() - 5) == ".toml" ? load(n) : variant(n);
    Simulation probe(m);
    probe.run();
    std::vector<double> times;
    for (const EventRecord& e : probe.events()) times.push_back(e.t_s);
    Simulation sim(m);
    double last = 0.0;
    for (double te : times) {  // the middle of each segment between events
      const double tm = 0.5 * (last + te);
      last = te;
      if (tm <= sim.time_s()) continue;
      sim.advance_to(tm);
      if (sim.finished()) break;
      INFO(name << " at t = " << sim.time_s() << " s, phase '" << sim.phase_name() << "'");
      check_at(sim, std::string(name) + " t=" + std::to_string(sim.time_s()));
    }
  }
}

TEST_CASE("Jacobian structure: a vertical rise holds gamma and chi, mass flow is the stage's", "[linearisation]") {
  const Mission m = load("mslv_default.toml");
  Simulation sim(m);
  sim.advance_to(3.0);  // in the vertical rise
  const Linearisation L = sim.linearisation();
  REQUIRE(L.mode == SteeringMode::kHold);
  for (int j = 0; j < kN; ++j) {
    CHECK(L.A(kFlightPathAngle, j) == 0.0);
    CHECK(L.A(kHeading, j) == 0.0);
  }
  CHECK(L.B(kFlightPathAngle, 0) == 0.0);
  CHECK(L.B(kHeading, 1) == 0.0);
  // dr/dt = V sin(gamma): d/dV = sin(gamma) = 1 at the vertical
  CHECK_THAT(L.A(kRadius, kSpeed), Catch::Matchers::WithinAbs(std::sin(sim.state()[kFlightPathAngle]), 1e-15));
  // dm/dt = -mdot(throttle): d/dthrottle = -mdot at full throttle = xdot_m / 1
  CHECK_THAT(L.B(kMass, 2), Catch::Matchers::WithinRel(L.xdot[kMass] / L.u[2], 1e-12));
}

TEST_CASE("Where the phase's thrust-acceleration limit binds, the throttle is the limit's", "[linearisation]") {
  Simulation sim(variant("throttle limit"));
  sim.advance_to(150.0);  // S2, at 3 g
  const Linearisation L = sim.linearisation();
  const FlightConditions fc = sim.flight_conditions();
  REQUIRE(fc.throttle < 0.999);
  CHECK(L.u[2] == 1.0);  // the law's throttle is held; the limit acts inside
  for (int i = 0; i < kN; ++i) CHECK(L.B(i, 2) == 0.0);  // a command above the limit changes nothing
  // mdot = throttle(m) mdot_full with throttle = (a_max m + back-pressure term) / T_vac:
  // d(mdot)/dm = -a_max mdot_full / T_vac = -a_max / (g0 Isp_vac) (up to the pressure term's r)
  const double g0 = 9.80665, a_max = 3.0 * g0;
  const double isp = sim.mission().vehicle.stages[1].isp_vac_s;
  CHECK_THAT(L.A(kMass, kMass), Catch::Matchers::WithinRel(-a_max / (g0 * isp), 1e-9));
}
