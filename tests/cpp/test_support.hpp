#pragma once
// Shared helpers for the C++ tests: missions built in code, file locations.
#include <fstream>
#include <sstream>
#include <string>

#include "mslv/simulation/mission.hpp"

namespace mslv_test {

inline std::string source_path(const std::string& rel) { return std::string(MSLV_SOURCE_DIR) + "/" + rel; }

/// Whole contents of a text file.
inline std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// One stage, constant vacuum thrust, no nozzle back-pressure, C_D = `cd`, non-rotating Earth of
/// radius `radius_m` with inverse-square gravity g0 (R/r)^2, a single vertical burn to depletion.
inline mslv::Mission vertical_burn(double inert_kg, double prop_kg, double isp_s, double thrust_N,
                                   double g0_gravity, double radius_m, double cd = 0.0) {
  using namespace mslv;
  Mission m;
  m.name = "vertical_burn";
  m.earth.radius_m = radius_m;
  m.earth.rotation_radps = 0.0;
  m.earth.mu_m3ps2 = (g0_gravity > 0 ? g0_gravity : 1e-30) * radius_m * radius_m;
  m.gravity = PointMassGravityConfig{};
  m.atmosphere = Us76AtmosphereConfig{};
  StageConfig s;
  s.name = "S";
  s.inert_mass_kg = inert_kg;
  s.propellant_mass_kg = prop_kg;
  s.isp_vac_s = isp_s;
  s.thrust_vac_N = Table1D({0.0}, {thrust_N});
  s.reference_area_m2 = 1.0;
  s.aerodynamics.drag = ConstantDragConfig{cd};
  m.vehicle.stages.push_back(s);
  PhaseConfig p;
  p.name = "burn";
  p.thrust = true;
  p.steering = VerticalRiseConfig{};
  m.flight.phases.push_back(p);
  m.flight.min_perigee_altitude_m = -1e300;
  m.flight.impact_altitude_m = -1e9;
  m.integrator.rtol = 1e-11;
  m.output.dt_s = 1.0;
  return m;
}

/// An air-launched single stage (12 km, 230 m/s, 20 deg up, heading east) burning `duration_s`
/// under a "sampled" phase, on the rotating Earth with J2 gravity, US76 drag (C_D 0.3) and a linear
/// lift (C_L_alpha 2 per rad); rtol 1e-10, rows every 10 s, no dropped bodies.
inline mslv::Mission air_launched_burn(double duration_s) {
  using namespace mslv;
  Mission m = vertical_burn(300.0, 1200.0, 290.0, 4.0e4, 0.0, kEarthRadius_m, 0.3);
  m.earth = EarthConstants{};
  m.gravity = J2GravityConfig{};
  m.launch.altitude_m = 12000.0;
  m.launch.speed_mps = 230.0;
  m.launch.flight_path_angle_rad = 20.0 * kPi / 180.0;
  m.launch.azimuth_rad = 90.0 * kPi / 180.0;
  m.vehicle.stages[0].aerodynamics.lift_slope_per_rad = Table1D({0.0}, {2.0});
  PhaseConfig& p = m.flight.phases[0];
  p.end.push_back(Trigger{Trigger::Kind::kDuration, duration_s});
  p.steering = SampledSteeringConfig{};
  m.integrator.rtol = 1e-10;
  m.output.dt_s = 10.0;
  m.output.drop_impacts = false;
  return m;
}

}  // namespace mslv_test
