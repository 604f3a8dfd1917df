// An attitude-steered lift-off from the pad (zero relative speed, the thrust axis held at a
// pitch below the vertical from t = 0), flown in the inertial form, against the closed-form
// solution of a constant-thrust burn along a fixed direction in uniform gravity and vacuum.
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("attitude-steered lift-off from rest matches the constant-direction burn in closed form", "[liftoff]") {
  // Flat, non-rotating Earth (R = 1e12 m), no drag, no back pressure: a(t) = (T / m(t)) u - g z.
  // With k = mdot / m0, w = 1 - k t and c = Isp g0:
  //   v(t) = c ln(1 / w) u - g t z,   x(t) = (c / k)(w ln w - w + 1) u - g t^2 / 2 z.
  const double inert = 400.0, prop = 1600.0, isp = 280.0, thrust = 60000.0, g = 9.80665, R = 1e12;
  const double pitch = 60.0 * kPi / 180.0;
  Mission m = mslv_test::vertical_burn(inert, prop, isp, thrust, g, R, 0.0);
  m.vehicle.stages[0].aerodynamics.drag = ConstantDragConfig{0.0};
  m.flight.phases[0].steering = AttitudeTableConfig{Table1D({0.0}, {pitch}), Table1D({0.0}, {0.5 * kPi})};
  m.integrator.formulation = IntegratorSettings::Formulation::kInertial;
  m.output.drop_impacts = false;
  Simulation sim(m);
  sim.run();
  REQUIRE(sim.status() != Status::kNoLiftoff);
  const double m0 = inert + prop, mdot = thrust / (isp * kG0_mps2), k = mdot / m0, c = isp * kG0_mps2;
  const auto& tr = sim.trajectory();
  int checked = 0;
  for (std::size_t i = 0; i < tr.rows(); ++i) {
    const double t = tr.column("t_s")[i];
    if (!(t > 0.0) || !(tr.column("thrust_N")[i] > 0.0)) continue;
    INFO("t = " << t);
    const double w = 1.0 - k * t;
    const double along = c / k * (w * std::log(w) - w + 1.0);  // distance along u
    const double up = along * std::sin(pitch) - 0.5 * g * t * t;
    const double east = along * std::cos(pitch);
    const double vu = c * std::log(1.0 / w) * std::sin(pitch) - g * t, ve = c * std::log(1.0 / w) * std::cos(pitch);
    // alt = |r_I| - R: |r_I| near 1e12 m is resolved to its unit in the last place, 1.2e-4 m,
    // and the x component near 1e12 m collects rounding at every step: a few of those units
    // (R 2^-51 = 4.4e-4 m, about 3.6 of them) are the floor of the altitude's error whatever the
    // integration (measured: 2.3e-4 m at 1 s). Above 44 m the relative bound takes over.
    CHECK_THAT(tr.column("alt_m")[i], WithinAbs(up, std::max(1e-5 * std::max(1.0, up), R * 0x1p-51)));
    CHECK_THAT(tr.column("downrange_m")[i], WithinAbs(east, 1e-5 * std::max(1.0, east)));
    CHECK_THAT(tr.column("speed_m_s")[i], WithinRel(std::hypot(vu, ve), 1e-7));
    // gamma is measured from the local horizontal, which turns by downrange / R (< 1e-7 rad here).
    CHECK_THAT(tr.column("gamma_deg")[i], WithinAbs(std::atan2(vu, ve) * 180.0 / kPi, 1e-5));
    CHECK_THAT(tr.column("pitch_deg")[i], WithinAbs(60.0, 1e-9));
    ++checked;
  }
  CHECK(checked > 50);
  // The first row (at rest) reports finite values.
  for (const char* col : {"gamma_deg", "chi_deg", "alpha_deg", "pitch_deg", "gamma_rate_deg_s"}) {
    INFO(col);
    CHECK(std::isfinite(tr.column(col).front()));
  }
}

TEST_CASE("an attitude-steered first phase from rest needs the inertial form", "[liftoff]") {
  Mission m = mslv_test::vertical_burn(400.0, 1600.0, 280.0, 60000.0, 9.80665, 1e12, 0.0);
  m.flight.phases[0].steering = AttitudeTableConfig{Table1D({0.0}, {1.0}), Table1D({0.0}, {0.5 * kPi})};
  try {
    validate(m);
    FAIL("accepted");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find("integrator.formulation = \"inertial\"") != std::string::npos);
  }
  m.integrator.formulation = IntegratorSettings::Formulation::kInertial;
  CHECK_NOTHROW(validate(m));
  // Without a yaw the axis would follow a heading the vehicle at rest does not have.
  std::get<AttitudeTableConfig>(m.flight.phases[0].steering).yaw_rad = Table1D();
  try {
    validate(m);
    FAIL("accepted");
  } catch (const ConfigError& e) {
    CHECK(e.key() == "flight.phase[1].steering.yaw_deg");
  }
}

TEST_CASE("on WGS-84 an attitude table's pitch is measured from the ellipsoid's horizontal", "[liftoff][wgs84]") {
  // Heading north at 45 deg N: the geodetic vertical is the geocentric one tilted north by
  // delta = lat - lat_c, so a thrust axis at 60 deg above the geodetic horizontal is at
  // 60 deg - delta above the geocentric one, which gamma + alpha measure (beta = 0).
  Mission m = mslv_test::vertical_burn(400.0, 1600.0, 280.0, 60000.0, 9.80665, kEarthRadius_m, 0.0);
  m.earth.flattening = kWgs84Flattening;
  m.launch.latitude_rad = 45.0 * kPi / 180.0;
  m.launch.azimuth_rad = 0.0;
  m.flight.phases[0].steering = AttitudeTableConfig{Table1D({0.0}, {60.0 * kPi / 180.0}), Table1D({0.0}, {0.0})};
  m.integrator.formulation = IntegratorSettings::Formulation::kInertial;
  m.output.drop_impacts = false;
  Simulation sim(m);
  sim.run();
  const auto& tr = sim.trajectory();
  const double a = kEarthRadius_m, f = kWgs84Flattening, e2 = f * (2.0 - f);
  int checked = 0;
  for (std::size_t i = 1; i + 1 < tr.rows(); ++i) {
    if (!(tr.column("thrust_N")[i] > 0.0)) continue;
    const double lat = tr.column("lat_deg")[i] * kPi / 180.0, h = tr.column("alt_m")[i];
    const double n = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
    const double lat_c = std::atan2((n * (1.0 - e2) + h) * std::sin(lat), (n + h) * std::cos(lat));
    const double delta_deg = (lat - lat_c) * 180.0 / kPi;
    CHECK(delta_deg > 0.19);
    CHECK_THAT(tr.column("pitch_deg")[i], WithinAbs(60.0, 1e-9));
    CHECK_THAT(tr.column("gamma_deg")[i] + tr.column("alpha_deg")[i], WithinAbs(60.0 - delta_deg, 1e-7));
    ++checked;
  }
  CHECK(checked > 20);
}
