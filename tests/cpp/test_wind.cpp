// Wind (environment/wind.hpp, dryden_turbulence.hpp): the air-relative velocity against its
// vector definition, a uniform wind against the same flight in still air seen from the moving air
// mass (Galilean invariance on a flat Earth), the two formulations with wind, gusts and
// turbulence on, and the turbulence's statistics against the Dryden spectrum's own correlation.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "catch_compat.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/dynamics/flight_conditions.hpp"
#include "mslv/environment/dryden_turbulence.hpp"
#include "mslv/environment/wind.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/model_factory.hpp"
#include "mslv/simulation/simulation.hpp"
#include "formulation_check.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double kDeg = kPi / 180.0;

/// A powered, lifting flight on a flat, non-rotating Earth (R = 1e12 m, uniform gravity), air
/// launched at `speed` and `gamma` heading east, thrust axis held at 25 deg above the horizon.
Mission flat_earth_flight(double speed_mps, double gamma_rad) {
  Mission m;
  m.name = "flat";
  m.earth.radius_m = 1e12;
  m.earth.rotation_radps = 0.0;
  m.earth.mu_m3ps2 = kG0_mps2 * 1e24;
  m.gravity = PointMassGravityConfig{};
  m.launch.altitude_m = 2000.0;
  m.launch.speed_mps = speed_mps;
  m.launch.flight_path_angle_rad = gamma_rad;
  m.launch.azimuth_rad = 0.5 * kPi;
  StageConfig s;
  s.name = "S";
  s.inert_mass_kg = 500.0;
  s.propellant_mass_kg = 1500.0;
  s.isp_vac_s = 250.0;
  s.thrust_vac_N = Table1D({0.0}, {6.0e4});
  s.reference_area_m2 = 1.2;
  s.aerodynamics.drag = PaperDragConfig{};
  s.aerodynamics.lift_slope_per_rad = Table1D({0.0}, {2.5});
  m.vehicle.stages.push_back(s);
  PhaseConfig p;
  p.name = "burn";
  p.thrust = true;
  p.steering = AttitudeTableConfig{Table1D({0.0}, {25.0 * kDeg}), Table1D()};
  p.end.push_back(Trigger{Trigger::Kind::kDuration, 40.0});
  m.flight.phases.push_back(p);
  m.flight.min_perigee_altitude_m = -1e300;
  m.flight.impact_altitude_m = -1e9;
  m.output.drop_impacts = false;
  m.integrator.rtol = 1e-11;
  m.output.dt_s = 5.0;
  return m;
}

}  // namespace

TEST_CASE("air-relative velocity is v - w resolved in the velocity frame", "[wind]") {
  // Independent: build v and w as north-east-up vectors and project v - w on the frame's axes.
  const double v = 321.0, g = 0.4, c = 1.1;
  const WindSample w = wind_from(17.0, 250.0 * kDeg);
  CHECK_THAT(w.north_mps, WithinAbs(-17.0 * std::cos(250.0 * kDeg), 1e-14));
  CHECK(w.east_mps > 0.0);  // from west-south-west: blows towards the east
  const double vel[3] = {v * std::cos(g) * std::cos(c), v * std::cos(g) * std::sin(c), v * std::sin(g)};
  const double rel[3] = {vel[0] - w.north_mps, vel[1] - w.east_mps, vel[2]};
  const double ev[3] = {std::cos(g) * std::cos(c), std::cos(g) * std::sin(c), std::sin(g)};
  const double en[3] = {-std::sin(g) * std::cos(c), -std::sin(g) * std::sin(c), std::cos(g)};
  const double es[3] = {-std::sin(c), std::cos(c), 0.0};
  auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const AirVelocityT<double> a = air_velocity(v, std::sin(g), std::cos(g), std::sin(c), std::cos(c), w);
  CHECK_THAT(a.along, WithinAbs(dot(rel, ev), 1e-12));
  CHECK_THAT(a.normal, WithinAbs(dot(rel, en), 1e-12));
  CHECK_THAT(a.side, WithinAbs(dot(rel, es), 1e-12));
  CHECK_THAT(a.speed_mps, WithinRel(std::sqrt(dot(rel, rel)), 1e-14));
}

TEST_CASE("a gust rises and falls as 1 - cos over its band; a profile interpolates components", "[wind]") {
  const DiscreteGust gust{1000.0, 400.0, 12.0, 0.0};  // from the north: blows south
  const WindSample low = wind_from(10.0, 270.0 * kDeg), high = wind_from(30.0, 180.0 * kDeg);
  const Wind wind(Table1D({0.0, 10000.0}, {low.north_mps, high.north_mps}),
                  Table1D({0.0, 10000.0}, {low.east_mps, high.east_mps}), {gust}, nullptr);
  const WindSample at_peak = wind.at(1200.0), steady = wind.at(0.0);
  CHECK_THAT(steady.east_mps, WithinAbs(10.0, 1e-12));
  CHECK_THAT(at_peak.north_mps - 0.12 * 30.0, WithinAbs(-12.0, 1e-9));  // 12 % of the way to 30 m/s northwards
  CHECK_THAT(wind.at(1100.0).north_mps - 0.11 * 30.0, WithinAbs(-6.0, 1e-9));          // half-way up the cosine
  CHECK_THAT(wind.at(1000.0).north_mps, WithinAbs(0.1 * 30.0, 1e-9));                  // no gust at its edges
  CHECK_THAT(wind.at(1400.0).north_mps, WithinAbs(0.14 * 30.0, 1e-9));
  CHECK_THAT(wind.at(5000.0).east_mps, WithinAbs(5.0, 1e-9));  // halfway: the east part falls 10 -> 0
  CHECK_THAT(wind.at(50000.0).north_mps, WithinAbs(30.0, 1e-12));  // held beyond the last knot
}

TEST_CASE("a uniform wind is the same flight in still air seen from the moving air mass", "[wind][galilean]") {
  // Flat, non-rotating Earth: in the frame of air moving east at W, the flight with wind is the
  // still-air flight that starts with the Earth-relative velocity v0 - W. Airspeed, altitude,
  // mass, angles and forces agree; the ground track runs W t ahead.
  const double W = 30.0, v0 = 250.0, g0 = 20.0 * kDeg;
  Mission windy = flat_earth_flight(v0, g0);
  windy.wind.alt_m = {0.0};
  windy.wind.speed_mps = {W};
  windy.wind.from_azimuth_rad = {270.0 * kDeg};
  const double vx = v0 * std::cos(g0) - W, vz = v0 * std::sin(g0);
  const Mission still = flat_earth_flight(std::hypot(vx, vz), std::atan2(vz, vx));
  Simulation a(windy), b(still);
  a.run();
  b.run();
  REQUIRE(a.trajectory().rows() == b.trajectory().rows());
  const auto& ta = a.trajectory();
  const auto& tb = b.trajectory();
  // Every row of the burn (the last row is the state after it, unsteered). On a sphere of 1e12 m
  // the radius carries altitude to 1.2e-4 m only, and the runs differ by a few 1e-8 (measured
  // up to 7e-8 in airspeed and 1.7e-7 in drag): hence the bounds. A wrong wind is off by percent.
  for (std::size_t i = 0; i + 1 < ta.rows(); ++i) {
    const double t = ta.column("t_s")[i];
    INFO("t = " << t);
    CHECK_THAT(ta.column("alt_m")[i], WithinAbs(tb.column("alt_m")[i], 2e-3));
    CHECK_THAT(ta.column("airspeed_m_s")[i], WithinRel(tb.column("speed_m_s")[i], 3e-7));
    CHECK_THAT(ta.column("aero_alpha_deg")[i], WithinAbs(tb.column("alpha_deg")[i], 1e-5));
    CHECK_THAT(ta.column("drag_N")[i], WithinRel(tb.column("drag_N")[i], 1e-6));
    CHECK_THAT(ta.column("lift_N")[i], WithinRel(tb.column("lift_N")[i], 1e-6));
    CHECK_THAT(ta.column("mass_kg")[i], WithinRel(tb.column("mass_kg")[i], 1e-12));
    CHECK_THAT(ta.column("downrange_m")[i] - tb.column("downrange_m")[i], WithinAbs(W * t, 1e-4 + 1e-8 * W * t));
  }
  const std::size_t k = ta.rows() - 2;  // the end of the burn: real lift and drag, a real wind
  CHECK(ta.column("lift_N")[k] > 1e3);
  CHECK(ta.column("drag_N")[k] > 1e3);
  CHECK(std::abs(ta.column("speed_m_s")[k] - ta.column("airspeed_m_s")[k]) > 10.0);
}

TEST_CASE("flight-path and inertial forms agree with a wind profile, a gust and turbulence", "[wind][formulations]") {
  Mission m = load_mission(mslv_test::source_path("data/missions/mslv_default.toml"));
  m.wind.alt_m = {0.0, 8000.0, 15000.0, 40000.0};
  m.wind.speed_mps = {5.0, 25.0, 45.0, 10.0};
  m.wind.from_azimuth_rad = {300.0 * kDeg, 270.0 * kDeg, 250.0 * kDeg, 90.0 * kDeg};
  m.wind.gusts.push_back(DiscreteGust{11000.0, 1500.0, 20.0, 0.0});
  DrydenTurbulenceSpec d;
  d.sigma_mps = 2.0;
  d.seed = 11;
  m.wind.turbulence = d;
  m.output.drop_impacts = false;
  const Simulation fp = mslv_test::fly_in(m, IntegratorSettings::Formulation::kFlightPath);
  const Simulation in = mslv_test::fly_in(m, IntegratorSettings::Formulation::kInertial);
  REQUIRE(fp.status() == Status::kOrbit);
  mslv_test::check_formulations_agree(fp, in);
  CHECK_THAT(in.summary().max_q_Pa.value, WithinRel(fp.summary().max_q_Pa.value, 1e-6));
  // The wind moved the flight: the same mission in calm air ends elsewhere.
  Mission calm = m;
  calm.wind = WindConfig{};
  Simulation c(calm);
  c.run();
  CHECK(std::abs(c.summary().perigee_alt_m - fp.summary().perigee_alt_m) > 100.0);
}

TEST_CASE("Dryden turbulence: variance and correlation of the Dryden transverse spectrum", "[wind][turbulence]") {
  DrydenTurbulenceSpec spec;
  spec.sigma_mps = 3.0;
  spec.scale_length_m = 500.0;
  spec.min_wavelength_m = 100.0;
  spec.top_alt_m = 40000.0;
  const double L = spec.scale_length_m, x_max = 2.0 * kPi * L / spec.min_wavelength_m;
  // Independent reference: the spectrum integrated numerically below the cut-off (Simpson, in
  // the variable x = L Omega), R(xi) = int_0^Omega_max Phi(Omega) cos(Omega xi) dOmega.
  auto reference = [&](double xi) {
    const int n = 200000;
    const double h = x_max / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double x = i * h;
      const double phi = spec.sigma_mps * spec.sigma_mps / kPi * (1.0 + 3.0 * x * x) / ((1.0 + x * x) * (1.0 + x * x));
      sum += (i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0) * phi * std::cos(x * xi / L);
    }
    return sum * h / 3.0;
  };
  CHECK_THAT(reference(0.0) / (spec.sigma_mps * spec.sigma_mps), WithinRel(DrydenTurbulence::variance_fraction(x_max), 1e-9));
  // The uncut spectrum's correlation, sigma^2 exp(-xi/L)(1 - xi/(2L)), checks the reference.
  CHECK_THAT(reference(L), WithinAbs(9.0 * std::exp(-1.0) * 0.5, 0.01 * 9.0));
  // Ensemble and altitude averages over 300 realisations.
  const double lags[] = {0.0, 0.5 * L, L, 2.0 * L};
  double acc[4] = {0, 0, 0, 0};
  long count = 0;
  double max_grid_error = 0.0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    spec.seed = seed;
    const DrydenTurbulence turb(spec);
    for (double h = 0.0; h < 30000.0; h += 97.0) {
      double n0 = 0.0, e0 = 0.0;
      turb.at(h, n0, e0);
      for (int k = 0; k < 4; ++k) {
        double n1 = 0.0, e1 = 0.0;
        turb.at(h + lags[k], n1, e1);
        acc[k] += 0.5 * (n0 * n1 + e0 * e1);
      }
      ++count;
      if (seed <= 3) max_grid_error = std::max(max_grid_error, std::abs(n0 - turb.exact(0, h)));
    }
    if (seed == 1) CHECK_THAT(turb.synthesised_variance(), WithinRel(reference(0.0), 1e-9));
  }
  CHECK(max_grid_error < 1e-3 * spec.sigma_mps);  // the grid and its Hermite cells carry the sum
  for (int k = 0; k < 4; ++k) {
    INFO("lag " << lags[k] << " m");
    CHECK_THAT(acc[k] / count, WithinAbs(reference(lags[k]), 0.03 * 9.0));
  }
  // Above the top nothing, below it the fade: continuous.
  spec.seed = 5;
  const DrydenTurbulence turb(spec);
  double n = 1.0, e = 1.0;
  turb.at(40000.0, n, e);
  CHECK(n == 0.0);
  CHECK(e == 0.0);
  turb.at(39999.0, n, e);
  CHECK(std::abs(n) < 1e-3);
}

TEST_CASE("wind in a mission file: keys, a profile table and errors that name key and line", "[wind][loader]") {
  const std::string base = mslv_test::read_text(mslv_test::source_path("data/missions/mslv_default.toml"));
  const std::string dir = mslv_test::source_path("data/missions");
  const Mission m = load_mission_string(base + "\n[wind]\nspeed_m_s = 12.5\nfrom_azimuth_deg = 45\n"
                                               "[[wind.gust]]\nbase_alt_m = 5000\nthickness_m = 800\nspeed_m_s = 9\nfrom_azimuth_deg = 90\n"
                                               "[wind.turbulence]\nsigma_m_s = 1.5\nseed = 42\n",
                                        dir, "inline.toml", LoadOptions{});
  REQUIRE(m.wind.alt_m.size() == 1);
  CHECK(m.wind.speed_mps[0] == 12.5);
  CHECK_THAT(m.wind.from_azimuth_rad[0], WithinRel(45.0 * kDeg, 1e-15));
  REQUIRE(m.wind.gusts.size() == 1);
  CHECK(m.wind.gusts[0].thickness_m == 800.0);
  REQUIRE(m.wind.turbulence);
  CHECK(m.wind.turbulence->seed == 42u);
  auto error_of = [&](const std::string& extra) {
    try {
      load_mission_string(base + extra, dir, "inline.toml", LoadOptions{});
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string neg = error_of("\n[wind]\n[wind.turbulence]\nsigma_m_s = -1\n");
  CHECK(neg.find("wind.turbulence.sigma_m_s") != std::string::npos);
  CHECK(neg.find("-1") != std::string::npos);
  const std::string both = error_of("\n[wind]\nspeed_m_s = 3\nfrom_azimuth_deg = 0\nfile = \"w.csv\"\n");
  CHECK(both.find("not both") != std::string::npos);
  const std::string thick = error_of("\n[wind]\n[[wind.gust]]\nbase_alt_m = 1\nthickness_m = 0\nspeed_m_s = 1\nfrom_azimuth_deg = 0\n");
  CHECK(thick.find("wind.gust[1].thickness_m") != std::string::npos);
  const std::string unknown = error_of("\n[wind]\nspeed = 3\n");
  CHECK(unknown.find("unknown key 'speed'") != std::string::npos);
}

TEST_CASE("a wind profile file: rows become components, bad rows name their line", "[wind][loader]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("mslv_wind_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string mission = mslv_test::read_text(mslv_test::source_path("fuzz/corpus/mission_loader/wind.toml"));
  auto with_profile = [&](const std::string& csv) {
    std::ofstream(dir / "profile.csv") << csv;
    std::string text = mission;
    const std::string constant = "[wind]\nspeed_m_s = 30\nfrom_azimuth_deg = 270\n";
    REQUIRE(text.find(constant) != std::string::npos);
    text.replace(text.find(constant), constant.size(), "[wind]\nfile = \"profile.csv\"\n");
    return load_mission_string(text, dir.string(), "profile_test.toml", LoadOptions{});
  };
  const Mission m = with_profile("alt_m,speed_m_s,from_azimuth_deg\n0,5,270\n10000,40,180\n");
  REQUIRE(m.wind.alt_m.size() == 2);
  const Wind w = *make_wind(m.wind);
  // Half-way between the knots (the file's gust and turbulence end below 5 km): (5 + 0) / 2 m/s
  // eastwards from the west wind, (0 + 40) / 2 northwards from the south wind.
  CHECK_THAT(w.at(5000.0).east_mps, WithinAbs(2.5, 1e-12));
  CHECK_THAT(w.at(5000.0).north_mps, WithinAbs(20.0, 1e-12));
  try {
    with_profile("alt_m,speed_m_s,from_azimuth_deg\n0,5,270\n10000,-4,180\n");
    FAIL("accepted");
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    CHECK(what.find("speed_m_s") != std::string::npos);
    CHECK(e.line() == 3);
  }
  fs::remove_all(dir);
}

TEST_CASE("the wind-aware alpha solver finds the root of an increasing force, and flags the limit", "[wind][solver]") {
  // g(a) = T sin a + k a - f: the same balance solve_alpha solves by Newton, as an independent root.
  const double thrust = 2e5, k = 4e4;
  for (double f : {-1.5e5, -2e3, 0.0, 7e3, 1.2e5}) {
    INFO("f = " << f);
    bool limited = true;
    const double a = solve_alpha_general<double>([&](double x) { return thrust * std::sin(x) + k * x - f; }, 0.0, limited);
    bool limited_ref = true;
    const double ref = solve_alpha(thrust, k, f, 0.0, limited_ref);
    CHECK_FALSE(limited);
    CHECK_THAT(a, WithinAbs(ref, 1e-13));
    CHECK_THAT(thrust * std::sin(a) + k * a, WithinAbs(f, 1e-7));
  }
  bool limited = false;
  const double capped = solve_alpha_general<double>([&](double x) { return thrust * std::sin(x) + k * x - 1e5; },
                                                    0.2, limited);
  CHECK(limited);
  CHECK(capped == 0.2);
}
