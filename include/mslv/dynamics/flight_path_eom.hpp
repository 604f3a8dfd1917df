#pragma once
/// Translational equations of motion in flight-path (spherical, rotating-Earth) form (DESIGN 4.2).

#include <cmath>

#include "mslv/core/state.hpp"
#include "mslv/dynamics/flight_conditions.hpp"

namespace mslv {

/// Unpacks a flight-path state vector.
inline KinematicState kinematic_state(double t_s, const double* x) {
  return {t_s, x[kRadius], x[kLongitude], x[kLatitude], x[kSpeed], x[kFlightPathAngle], x[kHeading], x[kMass]};
}

/// Mass and the auxiliary integrals (downrange, losses, ideal and frame delta-v): the same in
/// every formulation, from the flight conditions.
inline void mass_and_auxiliary_derivatives(const FlightConditions& fc, const Environment& env, double* xdot) {
  const KinematicState& k = fc.x;
  const double m = k.mass_kg;
  const double sg = std::sin(k.gamma_rad);
  xdot[kMass] = -fc.mass_flow_kgps;
  xdot[kDownrange] = env.earth.radius_m / k.r_m * k.speed_mps * std::cos(k.gamma_rad);
  xdot[kLossGravity] = fc.gravity.radial_mps2 * sg;
  xdot[kLossDrag] = fc.drag_N / m;
  xdot[kLossSteering] = fc.thrust_N * (1.0 - std::cos(fc.alpha_rad) * std::cos(fc.beta_rad)) / m;
  xdot[kLossBackPressure] = (fc.thrust_vac_N - fc.thrust_N) / m;
  xdot[kIdealDeltaV] = fc.thrust_vac_N / m;
  xdot[kFrameDeltaV] = fc.frame.along + fc.gravity.radial_mps2 * sg;  // dV/dt less thrust, drag, -g_r sin(gamma)
}

/// Time derivative of the flight-path state from its flight conditions. In the vertical rise
/// (hold mode) gamma and chi are frozen. Loss integrals per DESIGN 4.9.
inline void flight_path_derivatives(const FlightConditions& fc, const Environment& env, double* xdot) {
  const KinematicState& k = fc.x;
  const double m = k.mass_kg, v = k.speed_mps;
  const double sg = std::sin(k.gamma_rad), cg = std::cos(k.gamma_rad);
  xdot[kRadius] = v * sg;
  xdot[kLongitude] = v * cg * std::sin(k.chi_rad) / (k.r_m * std::cos(k.lat_rad));
  xdot[kLatitude] = v * cg * std::cos(k.chi_rad) / k.r_m;
  xdot[kSpeed] = fc.force_along_N / m + fc.frame.along;
  if (fc.hold()) {
    xdot[kFlightPathAngle] = 0.0;
    xdot[kHeading] = 0.0;
  } else {
    xdot[kFlightPathAngle] = (fc.force_normal_N / m + fc.frame.normal) / v;
    xdot[kHeading] = (fc.force_side_N / m + fc.frame.side) / (v * cg);
  }
  mass_and_auxiliary_derivatives(fc, env, xdot);
}

}  // namespace mslv
