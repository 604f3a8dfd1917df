// Gravity, aerodynamics, propulsion, steering laws and orbit elements against closed forms.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "catch_compat.hpp"
#include "mslv/analysis/impact_point.hpp"
#include "mslv/analysis/orbit.hpp"
#include "mslv/dynamics/flight_conditions.hpp"
#include "mslv/environment/igf1980_gravity.hpp"
#include "mslv/environment/j2_gravity.hpp"
#include "mslv/environment/point_mass_gravity.hpp"
#include "mslv/guidance/alpha_program.hpp"
#include "mslv/guidance/attitude_table.hpp"
#include "mslv/guidance/gamma_program.hpp"
#include "mslv/vehicle/paper_drag_correlation.hpp"
#include "mslv/vehicle/propulsion.hpp"
#include "mslv/vehicle/table_aerodynamics.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("IGF-1980: closed form at equator and pole, and against the series", "[gravity]") {
  CHECK_THAT(Igf1980Gravity::surface_gravity(0.0), WithinRel(9.7803267715, 1e-12));
  CHECK_THAT(Igf1980Gravity::surface_gravity(0.5 * kPi), WithinRel(9.8321863685, 1e-10));
  for (double lat_deg = 0; lat_deg <= 90; lat_deg += 15) {
    const double l = lat_deg * kDegToRad, s = std::sin(l), s2 = std::sin(2 * l);
    const double series = 9.780327 * (1 + 0.0053024 * s * s - 0.0000058 * s2 * s2);
    CHECK_THAT(Igf1980Gravity::surface_gravity(l), WithinAbs(series, 2e-5));
  }
  const Igf1980Gravity g(6378137.0);
  CHECK_THAT(g.at(6378137.0 + 300e3, 0.0).radial_mps2,
             WithinRel(9.7803267715 * std::pow(6378137.0 / 6678137.0, 2), 1e-12));
}

TEST_CASE("J2 gravity equals the gradient of its potential", "[gravity]") {
  const double mu = kEarthMu_m3ps2, R = kEarthRadius_m, j2 = kEarthJ2;
  const J2Gravity g(mu, R, j2);
  auto U = [&](double r, double lat) {
    const double s = std::sin(lat);
    return mu / r * (1.0 - j2 * (R / r) * (R / r) * (3 * s * s - 1) / 2);
  };
  for (double lat_deg : {-60.0, -20.0, 0.0, 35.0, 80.0}) {
    const double r = R + 400e3, lat = lat_deg * kDegToRad, hr = 1.0, hl = 1e-7;
    const double dUdr = (U(r + hr, lat) - U(r - hr, lat)) / (2 * hr);
    const double dUdl = (U(r, lat + hl) - U(r, lat - hl)) / (2 * hl);
    const GravitySample s = g.at(r, lat);
    INFO("lat " << lat_deg);
    CHECK_THAT(s.radial_mps2, WithinRel(-dUdr, 1e-8));
    CHECK_THAT(s.north_mps2, WithinAbs(dUdl / r, 1e-6 * std::abs(s.north_mps2) + 1e-12));
  }
  CHECK_THAT(g.at(R, 0).radial_mps2, WithinRel(mu / (R * R) * (1 + 1.5 * j2), 1e-14));
}

TEST_CASE("paper drag correlation: continuous at M = 1.3, peak 0.6725", "[aero]") {
  CHECK_THAT(PaperDragCorrelation::cd(0.0), WithinRel(0.25, 1e-15));
  CHECK_THAT(PaperDragCorrelation::cd(1.3 - 1e-12), WithinRel(0.6725, 1e-10));
  CHECK_THAT(PaperDragCorrelation::cd(1.3), WithinRel(0.765 / std::sqrt(1.3), 1e-15));
  CHECK_THAT(PaperDragCorrelation::cd(1.3), WithinRel(0.6725, 2.5e-3));  // the branches meet to 0.23 %
  CHECK_THAT(PaperDragCorrelation::cd(4.0), WithinRel(0.3825, 1e-12));
}

TEST_CASE("table aerodynamics interpolate linearly and clamp", "[aero]") {
  const TableAerodynamics t1(Table1D({0.8, 1.0, 1.2}, {0.35, 0.64, 0.69}));
  CHECK_THAT(t1.drag_coefficient(0.9, 0.0), WithinRel(0.495, 1e-12));
  CHECK_THAT(t1.drag_coefficient(5.0, 0.0), WithinRel(0.69, 1e-15));
  CHECK_THAT(t1.drag_coefficient(0.1, 0.0), WithinRel(0.35, 1e-15));
  const TableAerodynamics t2(Table2D({1.0, 2.0}, {0.0, 0.1}, {0.5, 0.7, 0.3, 0.6}), Lift(Table1D({0.0}, {2.0})));
  CHECK_THAT(t2.drag_coefficient(1.5, 0.05), WithinRel(0.25 * (0.5 + 0.7 + 0.3 + 0.6), 1e-12));
  CHECK_THAT(t2.lift_slope_per_rad(3.0), WithinRel(2.0, 1e-15));
}

TEST_CASE("propulsion: back-pressure loss and mass flow", "[propulsion]") {
  Engine e;
  e.isp_vac_s = 280.0;
  e.nozzle_exit_area_m2 = 2.0;
  e.exit_area_factor = 1.05;
  e.thrust_vac_N = Table1D({0.0, 10.0}, {1e6, 2e6});
  CHECK_THAT(e.thrust_vac(5.0), WithinRel(1.5e6, 1e-15));
  CHECK_THAT(e.thrust(1.5e6, 101325.0), WithinRel(1.5e6 - 1.05 * 2.0 * 101325.0, 1e-15));
  CHECK(e.thrust(1e3, 101325.0) == 0.0);  // never negative
  CHECK_THAT(e.mass_flow(1.5e6, 9.80665), WithinRel(1.5e6 / (280.0 * 9.80665), 1e-15));
}

TEST_CASE("gamma(mu) program: endpoints, continuity and slope", "[steering]") {
  GammaProgram::Parameters p;
  p.mu1 = 0.1;
  p.mu2 = 0.7;
  p.gamma_start_rad = 80 * kDegToRad;
  p.gamma_end_rad = 30 * kDegToRad;
  const GammaProgram g(p);
  CHECK_THAT(g.gamma(0.05), WithinRel(p.gamma_start_rad, 1e-15));
  CHECK_THAT(g.gamma(0.1), WithinRel(p.gamma_start_rad, 1e-15));
  CHECK_THAT(g.gamma(0.7), WithinRel(p.gamma_end_rad, 1e-15));
  CHECK_THAT(g.gamma(0.9), WithinRel(p.gamma_end_rad, 1e-15));
  CHECK_THAT(g.gamma(0.4), WithinRel((30 + 50 * 0.25) * kDegToRad, 1e-14));
  const double h = 1e-6;
  CHECK_THAT(g.slope(0.3), WithinRel((g.gamma(0.3 + h) - g.gamma(0.3 - h)) / (2 * h), 1e-8));
}

TEST_CASE("subsonic-turn alpha program peaks at alpha_m at t1 + ln2/a", "[steering]") {
  const AlphaProgram a(3.0 * kDegToRad, 0.2, 10.0);
  CHECK(a.alpha(5.0) == 0.0);
  CHECK_THAT(a.alpha(10.0 + std::log(2.0) / 0.2), WithinRel(-3.0 * kDegToRad, 1e-13));
  CHECK(std::abs(a.alpha(10.0 + std::log(2.0) / 0.2 + 0.5)) < 3.0 * kDegToRad);
  CHECK(std::abs(a.alpha(200.0)) < 1e-6);
}

TEST_CASE("attitude table: alpha = pitch - gamma in the velocity plane, beta from yaw", "[steering]") {
  const AttitudeTable t(Table1D({0.0, 100.0}, {80 * kDegToRad, 60 * kDegToRad}), Table1D());
  SteeringInput in;
  in.t_s = 50.0;
  in.gamma_rad = 65 * kDegToRad;
  in.chi_rad = 90 * kDegToRad;
  const SteeringCommand c = t.command(in);
  CHECK_THAT(c.alpha_rad, WithinRel(5 * kDegToRad, 1e-12));
  CHECK_THAT(c.beta_rad, WithinAbs(0.0, 1e-15));
  const AttitudeTable y(Table1D({0.0}, {0.0}), Table1D({0.0}, {100 * kDegToRad}));
  in.gamma_rad = 0.0;
  const SteeringCommand cy = y.command(in);
  CHECK_THAT(cy.beta_rad, WithinRel(10 * kDegToRad, 1e-12));
  CHECK_THAT(cy.alpha_rad, WithinAbs(0.0, 1e-15));
}

TEST_CASE("alpha solver: T sin(alpha) + k alpha = F, limit flagged", "[steering]") {
  bool limited = false;
  const double a = solve_alpha(1e5, 3e4, 2e4, 0.0, limited);
  CHECK_THAT(1e5 * std::sin(a) + 3e4 * a, WithinRel(2e4, 1e-13));
  CHECK_FALSE(limited);
  const double b = solve_alpha(1e5, 0.0, 5e4, 10 * kDegToRad, limited);
  CHECK(limited);
  CHECK_THAT(b, WithinRel(10 * kDegToRad, 1e-15));
}

TEST_CASE("alpha solver: every regime against bisection, AutoDiff against the implicit derivative", "[steering]") {
  // Bisection on T sin(a) + k a - f over [0, cap] (|f| kept below the cap's force): the same root
  // by a formulation that shares nothing with the Newton iteration and its stopping rule.
  auto bisect = [](double th, double k, double f) {
    double lo = 0.0, hi = 0.5 * kPi, af = std::abs(f);
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (th * std::sin(mid) + k * mid < af ? lo : hi) = mid;
    }
    return f < 0.0 ? -0.5 * (lo + hi) : 0.5 * (lo + hi);
  };
  std::uint64_t seed = 12345;
  auto uniform = [&seed] {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(seed >> 11) * 0x1p-53;
  };
  double worst = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const double th = n % 7 == 0 ? 0.0 : 1e3 + 3e5 * uniform();
    const double k = n % 5 == 0 ? 0.0 : 1e5 * uniform() * uniform();
    // Demands from tiny angles to 1.56 rad, within 0.6 deg of the unlimited cap (pi/2), where
    // without lift the root is nearly double: f = force at a0.
    const double a0 = std::pow(10.0, -6.0 + 6.2 * uniform());
    if (th == 0.0 && k == 0.0) continue;
    const double a_true = std::min(a0, 1.56);
    const double f = (n % 2 ? 1.0 : -1.0) * (th * std::sin(a_true) + k * a_true);
    bool limited = true;
    const double a = solve_alpha(th, k, f, 0.0, limited);
    REQUIRE_FALSE(limited);
    const double ref = bisect(th, k, f);
    // The root is known to within the demand's rounding over the force's slope (ill-conditioned
    // near pi/2 without lift) plus a few units of the angle itself.
    const double eps = std::numeric_limits<double>::epsilon();
    const double tol = 4.0 * eps * std::abs(ref) + 4.0 * eps * std::abs(f) / (th * std::cos(ref) + k);
    worst = std::max(worst, std::abs(a - ref) / tol);
  }
  INFO("worst difference in units of the root's own uncertainty " << worst);
  CHECK(worst < 1.0);

  // Limits: a demand above the force at alpha_max binds, one just below it does not.
  bool limited = false;
  const double cap = 12.0 * kDegToRad, th = 2e5, k = 4e4;
  const double f_cap = th * std::sin(cap) + k * cap;
  CHECK_THAT(solve_alpha(th, k, 1.0001 * f_cap, cap, limited), WithinRel(cap, 1e-15));
  CHECK(limited);
  CHECK_THAT(solve_alpha(th, k, -1.0001 * f_cap, cap, limited), WithinRel(-cap, 1e-15));
  CHECK(limited);
  CHECK_THAT(solve_alpha(th, k, 0.9999 * f_cap, cap, limited), WithinRel(bisect(th, k, 0.9999 * f_cap), 1e-14));
  CHECK_FALSE(limited);
  CHECK(solve_alpha(0.0, 0.0, 1.0, 0.0, limited) == 0.0);
  CHECK(limited);
  // At the unlimited cap without lift a demand of the whole thrust binds, whatever the rounding
  // of the shortcut's bound (2 cap / pi is 1 + 1 ulp for some thrusts).
  for (double t : {1.0e5, 1.2345e5, 2.8e5, 9.0e4, 3.3e3}) {
    CHECK(solve_alpha(t, 0.0, t, 0.0, limited) == 0.5 * kPi);
    CHECK(limited);
  }

  // AutoDiff in T, k, f: the value is the plain one to the bit, the derivatives those of the implicit
  // function a(T, k, f): da/dp = -(dg/dp) / (dg/da), g = T sin a + k a - f, at the returned alpha.
  // Demands that stop after one iteration (f = 1e4: alpha 2.4 deg, a last step of 1e-9 rad) and
  // after two, and a large angle.
  for (double f : {1e4, 3e4, 6e4, 1.9e5}) {
    const double a = solve_alpha(th, k, f, 0.0, limited);
    const AutoDiff ad = solve_alpha(AutoDiff(th, derivative_direction(0, 1.0)), AutoDiff(k, derivative_direction(1, 1.0)),
                                    AutoDiff(f, derivative_direction(2, 1.0)), AutoDiff(0.0), limited);
    CHECK(ad.value() == a);
    const double dg = th * std::cos(a) + k;
    CHECK_THAT(ad.derivatives()(0), WithinRel(-std::sin(a) / dg, 1e-14));
    CHECK_THAT(ad.derivatives()(1), WithinRel(-a / dg, 1e-14));
    CHECK_THAT(ad.derivatives()(2), WithinRel(1.0 / dg, 1e-14));
    // and against a central difference of the plain solver in f
    const double h = 1.0;
    const double fd = (solve_alpha(th, k, f + h, 0.0, limited) - solve_alpha(th, k, f - h, 0.0, limited)) / (2.0 * h);
    CHECK_THAT(ad.derivatives()(2), WithinRel(fd, 1e-8));
  }
}

TEST_CASE("total angle of attack: |alpha| in the plane of alpha, arccos(cos a cos b) off it", "[aero]") {
  // Off the plane against the half-angle form of arccos(cos a cos b).
  for (double a : {-1.2, -0.3, -1e-9, 1e-9, 0.01, 0.7, 1.5, 3.0}) {
    CHECK_THAT(total_angle_of_attack(a, 0.0), WithinRel(std::abs(a), 1e-15));
    // the general form in the plane of alpha, which |alpha| replaces there
    CHECK_THAT(total_angle_of_attack(a, 0.0), WithinRel(std::atan2(std::abs(std::sin(a)), std::cos(a)), 4e-16));
    for (double b : {-0.4, 1e-3, 0.2}) {
      // sin^2(t/2) = sin^2(a/2) + cos(a) sin^2(b/2), from 1 - cos a cos b (no cancellation)
      const double sa = std::sin(0.5 * a), sb = std::sin(0.5 * b);
      const double ref = 2.0 * std::asin(std::sqrt(sa * sa + std::cos(a) * sb * sb));
      CHECK_THAT(total_angle_of_attack(a, b), WithinRel(ref, 1e-12));
    }
  }
  // The AutoDiff derivative in the plane of alpha: sign(alpha) (beta's is zero there).
  const AutoDiff t = total_angle_of_attack(AutoDiff(-0.2, derivative_direction(0, 1.0)), AutoDiff(0.0, derivative_direction(1, 1.0)));
  CHECK(t.value() == 0.2);
  CHECK(t.derivatives()(0) == -1.0);
  CHECK(t.derivatives()(1) == 0.0);
}

TEST_CASE("instantaneous impact point against a two-body fall integrated step by step", "[orbit]") {
  // RK4 on r'' = -mu r / |r|^3 with 0.02 s steps, the crossing of |r| = R found by bisection on
  // the cubic Hermite interpolant of the last step: no Kepler equation, no anomaly.
  const double mu = kEarthMu_m3ps2, R = kEarthRadius_m, w = kEarthRotation_radps;
  auto accel = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return -mu * p / std::pow(p.norm(), 3); };
  struct Case {
    double alt_m, speed_mps, gamma_deg, lat_deg, azimuth_deg;
  };
  for (const Case& k : {Case{100e3, 3000.0, 20.0, 5.0, 90.0}, Case{40e3, 1500.0, 60.0, -20.0, 30.0},
                        Case{250e3, 6500.0, -2.0, 45.0, 170.0}, Case{80e3, 2200.0, -30.0, 0.0, 270.0},
                        Case{150e3, 7000.0, 5.0, 70.0, 10.0},
                        // nearly vertical (Curtis's gravity turn at 8 s): e is 1 - 1e-10, so the
                        // semi-major axis must come from the energy, not p / (1 - e^2)
                        Case{130.0, 32.8, 89.85, 0.0, 90.0}}) {
    const double lat = k.lat_deg * kDegToRad, lon = 0.3, g = k.gamma_deg * kDegToRad, chi = k.azimuth_deg * kDegToRad;
    const Eigen::Vector3d up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
    const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0), north = up.cross(east);
    InertialState s;
    s.r_I = (R + k.alt_m) * up;
    s.v_I = k.speed_mps * (std::cos(g) * (std::cos(chi) * north + std::sin(chi) * east) + std::sin(g) * up);
    const double t0 = 12.5;
    const ImpactPoint ip = instantaneous_impact_point(s, t0, mu, R, w);
    REQUIRE(ip.valid);
    Eigen::Vector3d p = s.r_I, v = s.v_I;
    const double dt = 0.02;
    double t = 0.0;
    bool crossed = false;
    for (int i = 0; i < 2000000; ++i) {
      const Eigen::Vector3d k1v = accel(p), k1p = v;
      const Eigen::Vector3d k2v = accel(p + 0.5 * dt * k1p), k2p = v + 0.5 * dt * k1v;
      const Eigen::Vector3d k3v = accel(p + 0.5 * dt * k2p), k3p = v + 0.5 * dt * k2v;
      const Eigen::Vector3d k4v = accel(p + dt * k3p), k4p = v + dt * k3v;
      const Eigen::Vector3d pn = p + dt / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
      const Eigen::Vector3d vn = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      if (pn.norm() < R) {
        auto hermite = [&](double u) -> Eigen::Vector3d {
          const double u2 = u * u, u3 = u2 * u;
          return (2 * u3 - 3 * u2 + 1) * p + (u3 - 2 * u2 + u) * dt * v + (-2 * u3 + 3 * u2) * pn + (u3 - u2) * dt * vn;
        };
        double lo = 0.0, hi = 1.0;
        for (int j = 0; j < 60; ++j) (hermite(0.5 * (lo + hi)).norm() > R ? lo : hi) = 0.5 * (lo + hi);
        const double u = 0.5 * (lo + hi);
        const Eigen::Vector3d hit = hermite(u);
        const double tof = t + u * dt;
        CHECK_THAT(ip.time_to_impact_s, WithinRel(tof, 1e-9));
        CHECK_THAT(ip.lat_rad, WithinAbs(std::asin(hit.z() / hit.norm()), 1e-10));
        const double lon_ef = std::remainder(std::atan2(hit.y(), hit.x()) - w * (t0 + tof), 2.0 * kPi);
        CHECK_THAT(ip.lon_rad, WithinAbs(lon_ef, 1e-10));
        crossed = true;
        break;
      }
      p = pn;
      v = vn;
      t += dt;
    }
    CHECK(crossed);
  }
  // No estimate for radial motion, and an orbit whose perigee clears the ground has none.
  InertialState radial;
  radial.r_I = {R + 1e5, 0.0, 0.0};
  radial.v_I = {500.0, 0.0, 0.0};
  CHECK_FALSE(instantaneous_impact_point(radial, 0.0, mu, R, w).valid);
  InertialState orbit;
  orbit.r_I = {R + 3e5, 0.0, 0.0};
  orbit.v_I = {0.0, std::sqrt(mu / (R + 3e5)) * 1.001, 0.0};
  CHECK_FALSE(instantaneous_impact_point(orbit, 0.0, mu, R, w).valid);
  // At or below the surface: the point below, now.
  InertialState ground;
  ground.r_I = {0.0, R, 0.0};
  ground.v_I = {0.0, 10.0, 0.0};
  const ImpactPoint here = instantaneous_impact_point(ground, 100.0, mu, R, w);
  CHECK(here.valid);
  CHECK(here.time_to_impact_s == 0.0);
  CHECK_THAT(here.lon_rad, WithinAbs(std::remainder(0.5 * kPi - w * 100.0, 2.0 * kPi), 1e-15));
}

TEST_CASE("orbit elements of known states", "[orbit]") {
  const double mu = kEarthMu_m3ps2, r = 7000e3, v = std::sqrt(mu / r);
  InertialState s;
  s.r_I = {r, 0, 0};
  s.v_I = {0, v * std::cos(0.5), v * std::sin(0.5)};
  OrbitElements o = orbit_elements(s, mu);
  CHECK_THAT(o.semi_major_axis_m, WithinRel(r, 1e-12));
  CHECK_THAT(o.eccentricity, WithinAbs(0.0, 1e-12));
  CHECK_THAT(o.inclination_rad, WithinRel(0.5, 1e-12));
  CHECK_THAT(o.raan_rad, WithinAbs(0.0, 1e-12));
  // Perigee state of an ellipse: r_p = a (1 - e), v_p = sqrt(mu (1 + e) / r_p).
  const double e = 0.1, rp = 7000e3;
  s.r_I = {0, rp, 0};
  s.v_I = {-std::sqrt(mu * (1 + e) / rp), 0, 0};
  o = orbit_elements(s, mu);
  CHECK_THAT(o.eccentricity, WithinRel(e, 1e-12));
  CHECK_THAT(o.periapsis_radius_m, WithinRel(rp, 1e-12));
  CHECK_THAT(o.apoapsis_radius_m, WithinRel(rp * (1 + e) / (1 - e), 1e-12));
  CHECK_THAT(o.true_anomaly_rad, WithinAbs(0.0, 1e-9));
}

TEST_CASE("inertial velocity adds the Earth's rotation", "[frames]") {
  const double w = kEarthRotation_radps, r = kEarthRadius_m;
  const InertialState s = inertial_from_flight_path(0.0, r, 0.0, 0.0, 0.0, 0.5 * kPi, 0.0, w);
  CHECK_THAT(s.v_I.norm(), WithinRel(w * r, 1e-14));
  const InertialState s2 = inertial_from_flight_path(1000.0, r, 0.3, 0.2, 100.0, 0.0, 0.5 * kPi, w);
  CHECK_THAT(s2.v_I.norm(), WithinRel(100.0 + w * r * std::cos(0.2), 1e-13));
  CHECK_THAT(s2.r_I.norm(), WithinRel(r, 1e-15));
  CHECK_THAT(std::atan2(s2.r_I.y(), s2.r_I.x()), WithinRel(0.3 + w * 1000.0, 1e-13));
}

TEST_CASE("first_non_finite names the first quantity of the right-hand side that is not finite", "[models][reliability]") {
  mslv::FlightConditions fc;  // all zero: finite
  CHECK(mslv::first_non_finite(fc).empty());
  fc.drag_N = std::numeric_limits<double>::infinity();
  CHECK(mslv::first_non_finite(fc) == "drag_N = inf");
  fc.air.density_kgpm3 = std::nan("");  // earlier in the chain of causes: named first
  CHECK(mslv::first_non_finite(fc) == "density_kg_m3 = nan");
  fc = mslv::FlightConditions{};
  fc.frame.side = -std::numeric_limits<double>::infinity();
  CHECK(mslv::first_non_finite(fc) == "frame_term_side_m_s2 = -inf");
}

TEST_CASE("a table atmosphere set in code gets the file's ranges per row", "[models][reliability]") {
  mslv::Mission m = mslv_test::vertical_burn(1000.0, 1000.0, 250.0, 30e3, 9.81, 6.378e6);
  mslv::TableAtmosphereConfig t;
  t.alt_m = {0.0, 1e5};
  t.density_kgpm3 = {1.2, 1e300};  // would overflow q = rho V^2 / 2
  t.pressure_Pa = {1e5, 1.0};
  t.temperature_K = {288.0, 200.0};
  m.atmosphere = t;
  try {
    mslv::validate(m);
    FAIL("accepted a density of 1e300 kg/m^3");
  } catch (const mslv::ConfigError& e) {
    CHECK(e.key() == "atmosphere.density_kg_m3[2]");
    CHECK_THAT(std::string(e.what()), mslv_test::contains("<= 1000 kg/m^3"));
  }
}
