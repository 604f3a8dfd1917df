#pragma once
/// Translational equations of motion in inertial Cartesian form (DESIGN 4.3): the independent
/// formulation the flight-path form is checked against. State y = [r_I (3), v_I (3), m, aux...]
/// with the auxiliary integrals at the same indices as in the flight-path state.

#include <cmath>

#include "mslv/core/frames.hpp"
#include "mslv/core/state.hpp"
#include "mslv/dynamics/flight_path_eom.hpp"

namespace mslv {

/// Indices of the inertial state (components 6.. coincide with the flight-path state).
enum InertialIndex : std::size_t { kPosX = 0, kPosY, kPosZ, kVelX, kVelY, kVelZ };

/// Typical magnitude of each inertial component (atol = rtol * scale).
inline constexpr StateVector kInertialStateScale = {1.0e3, 1.0e3, 1.0e3, 1.0, 1.0, 1.0, 1.0,
                                                    1.0e3, 1.0,   1.0,   1.0, 1.0, 1.0, 1.0};

/// Flight-path view of an inertial state (angles wrapped; see flight_path_from_inertial); the
/// point it was made from (its basis and sines) in `point` when given.
inline StateVector flight_path_state_from_inertial(double t_s, const StateVector& y, double omega_radps,
                                                   double chi_if_vertical, FlightPathPoint* point = nullptr) {
  const FlightPathPoint p = flight_path_from_inertial(t_s, Eigen::Vector3d(y[kPosX], y[kPosY], y[kPosZ]),
                                                      Eigen::Vector3d(y[kVelX], y[kVelY], y[kVelZ]),
                                                      omega_radps, chi_if_vertical);
  if (point) *point = p;
  StateVector x = y;
  x[kRadius] = p.r_m;
  x[kLongitude] = p.lon_rad;
  x[kLatitude] = p.lat_rad;
  x[kSpeed] = p.v_mps;
  x[kFlightPathAngle] = p.gamma_rad;
  x[kHeading] = p.chi_rad;
  return x;
}

/// Inertial state of a flight-path state.
inline StateVector inertial_state_from_flight_path(double t_s, const StateVector& x, double omega_radps) {
  const InertialState s = inertial_from_flight_path(t_s, x[kRadius], x[kLongitude], x[kLatitude], x[kSpeed],
                                                    x[kFlightPathAngle], x[kHeading], omega_radps);
  StateVector y = x;
  for (int i = 0; i < 3; ++i) {
    y[kPosX + static_cast<std::size_t>(i)] = s.r_I[i];
    y[kVelX + static_cast<std::size_t>(i)] = s.v_I[i];
  }
  return y;
}

/// dy/dt = [v_I, g + (T u_T + F_aero) / m, -mdot, aux]. The thrust axis u_T is built from alpha
/// and beta in the frame of the Earth-relative velocity (gamma, chi of `fc`); the aerodynamic
/// force (computed on the air-relative velocity) is resolved in the same frame. In the vertical
/// rise (hold) the motion is constrained as in the flight-path form: the relative velocity V u_up
/// stays on the local vertical (fixed in the rotating Earth), so a_I = dV/dt u_up + V (omega x u_up) + omega x v_I, with dV/dt from the
/// same along-track balance. `b` is the local basis at the state (flight_path_from_inertial's).
inline void inertial_derivatives(const FlightConditions& fc, const Environment& env, const StateVector& y,
                                 const LocalBasis& b, double* ydot) {
  const KinematicState& k = fc.x;
  const Eigen::Vector3d omega(0.0, 0.0, env.earth.rotation_radps);
  const Eigen::Vector3d v_I(y[kVelX], y[kVelY], y[kVelZ]);
  if (fc.hold()) {
    const double v_dot = fc.force_along_N / k.mass_kg + fc.frame.along;
    const Eigen::Vector3d a = v_dot * b.up + k.speed_mps * omega.cross(b.up) + omega.cross(v_I);
    for (std::size_t i = 0; i < 3; ++i) {
      ydot[kPosX + i] = v_I[static_cast<Eigen::Index>(i)];
      ydot[kVelX + i] = a[static_cast<Eigen::Index>(i)];
    }
    mass_and_auxiliary_derivatives(fc, env, ydot);
    return;
  }
  // Frame of the relative velocity.
  const double sg = fc.sin_gamma, cg = fc.cos_gamma, sc = fc.sin_chi, cc = fc.cos_chi;
  const Eigen::Vector3d av = cg * cc * b.north + cg * sc * b.east + sg * b.up;
  const Eigen::Vector3d an = -sg * cc * b.north - sg * sc * b.east + cg * b.up;
  const Eigen::Vector3d as = -sc * b.north + cc * b.east;
  const double ca = fc.cos_alpha;
  const Eigen::Vector3d thrust =
      fc.thrust_N * (ca * fc.cos_beta * av + fc.sin_alpha * an + ca * fc.sin_beta * as);
  const Eigen::Vector3d aero = fc.aero_along_N * av + fc.aero_normal_N * an + fc.aero_side_N * as;
  const Eigen::Vector3d gravity = -fc.gravity.radial_mps2 * b.up + fc.gravity.north_mps2 * b.north;
  const Eigen::Vector3d a = gravity + (thrust + aero) / k.mass_kg;
  for (std::size_t i = 0; i < 3; ++i) {
    ydot[kPosX + i] = y[kVelX + i];
    ydot[kVelX + i] = a[static_cast<Eigen::Index>(i)];
  }
  mass_and_auxiliary_derivatives(fc, env, ydot);
}

}  // namespace mslv
