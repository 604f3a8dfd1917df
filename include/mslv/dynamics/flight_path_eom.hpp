#pragma once
/// Translational equations of motion in flight-path (spherical, rotating-Earth) form (DESIGN 4.2).

#include <cmath>

#include "mslv/core/state.hpp"
#include "mslv/dynamics/flight_conditions.hpp"

namespace mslv {

/// Unpacks a flight-path state vector (T is double or AutoDiff).
template <class T>
KinematicStateT<T> kinematic_state(const T& t_s, const T* x) {
  return {t_s, x[kRadius], x[kLongitude], x[kLatitude], x[kSpeed], x[kFlightPathAngle], x[kHeading], x[kMass]};
}

/// Mass and the auxiliary integrals (downrange, losses, ideal and frame delta-v): the same in
/// every formulation, from the flight conditions.
template <class T>
void mass_and_auxiliary_derivatives(const FlightConditionsT<T>& fc, const Environment& env, T* xdot) {
  using std::cos;
  using std::sin;
  const KinematicStateT<T>& k = fc.x;
  const T& m = k.mass_kg;
  const T& sg = fc.sin_gamma;
  xdot[kMass] = -fc.mass_flow_kgps;
  xdot[kDownrange] = env.earth.radius_m / k.r_m * k.speed_mps * fc.cos_gamma;
  xdot[kLossGravity] = fc.gravity.radial_mps2 * sg;
  xdot[kLossDrag] = -fc.aero_along_N / m;  // D / m in calm air; with wind the aerodynamic force against V
  xdot[kLossSteering] = fc.thrust_N * (1.0 - fc.cos_alpha * fc.cos_beta) / m;
  xdot[kLossBackPressure] = (fc.thrust_vac_N - fc.thrust_N) / m;
  xdot[kIdealDeltaV] = fc.thrust_vac_N / m;
  xdot[kFrameDeltaV] = fc.frame.along + fc.gravity.radial_mps2 * sg;  // dV/dt less thrust, drag, -g_r sin(gamma)
}

/// Time derivative of the flight-path state from its flight conditions. In the vertical rise
/// (hold mode) gamma and chi are frozen; at rest (V = 0) their rates are reported as 0. Loss
/// integrals per DESIGN 4.9.
template <class T>
void flight_path_derivatives(const FlightConditionsT<T>& fc, const Environment& env, T* xdot) {
  using std::cos;
  using std::sin;
  const KinematicStateT<T>& k = fc.x;
  const T &m = k.mass_kg, &v = k.speed_mps;
  const T &sg = fc.sin_gamma, &cg = fc.cos_gamma;
  xdot[kRadius] = v * sg;
  xdot[kLongitude] = v * cg * fc.sin_chi / (k.r_m * fc.cos_lat);
  xdot[kLatitude] = v * cg * fc.cos_chi / k.r_m;
  xdot[kSpeed] = fc.force_along_N / m + fc.frame.along;
  if (fc.hold() || value_of(v) == 0.0) {  // at rest (an attitude-steered lift-off's first row) they are undefined
    xdot[kFlightPathAngle] = T(0.0);
    xdot[kHeading] = T(0.0);
  } else {
    xdot[kFlightPathAngle] = (fc.force_normal_N / m + fc.frame.normal) / v;
    xdot[kHeading] = (fc.force_side_N / m + fc.frame.side) / (v * cg);
  }
  mass_and_auxiliary_derivatives(fc, env, xdot);
}

}  // namespace mslv
