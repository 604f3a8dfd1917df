#pragma once
/// What a testbed's navigation and sensor models read: the state in the frames flight software
/// uses (geodetic, ECI, ECEF, NED), the attitude the steering realised, and the specific force an
/// IMU on the vehicle measures. docs/testbed.md, "Outputs".
///
/// Frames. ECI is the inertial frame I of core/frames.hpp (x through Greenwich at t = 0, z along
/// the rotation axis); ECEF turns with the Earth and equals ECI at t = 0. NED: north, east, down
/// of the local vertical, the ellipsoid's normal with earth.shape = "wgs84" (the geocentric
/// vertical on a sphere). Body: x along the thrust axis; mslv flies a point mass, so the roll
/// about that axis is not modelled. By convention the body frame is the velocity frame (x along
/// the Earth-relative velocity, y horizontal to its right, z completing downwards) turned by beta
/// about z, then alpha about the new y: with beta = 0 the body's y axis is horizontal (no bank)
/// against the geocentric vertical, so on WGS-84 its roll against geodetic NED is up to the
/// vertical's tilt (0.19 deg at most), 0 on a sphere.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mslv/core/constants.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/dynamics/flight_conditions.hpp"

namespace mslv {

struct NavigationState {
  double t_s = 0.0;                ///< mission elapsed time [s]
  double lat_rad = 0.0;            ///< geodetic latitude (geocentric on a sphere) [rad]
  double lon_rad = 0.0;            ///< Earth-fixed longitude, in (-pi, pi] [rad]
  double alt_m = 0.0;              ///< height above the ellipsoid (the sphere) [m]
  Eigen::Vector3d r_eci_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_eci_mps = Eigen::Vector3d::Zero();    ///< inertial velocity
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ecef_mps = Eigen::Vector3d::Zero();   ///< Earth-relative velocity, ECEF axes
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();    ///< Earth-relative velocity, NED axes
  /// Attitude: rotates body-frame components into NED (ECI) components, v_ned = q * v_body.
  Eigen::Quaterniond q_ned_from_body = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_eci_from_body = Eigen::Quaterniond::Identity();
  /// 3-2-1 Euler angles of the body against NED: yaw (azimuth of the thrust axis from north,
  /// towards east) in (-pi, pi], pitch (its elevation) in [-pi/2, pi/2], roll in (-pi, pi]. At
  /// pitch = +-90 deg yaw and roll are not separable: yaw then carries the whole turn about the
  /// vertical and roll is 0 (the quaternions stay exact).
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
  /// Specific force (thrust and aerodynamic force per unit mass: what an accelerometer measures,
  /// gravity excluded) in body axes; x is the axial acceleration of the output columns [m/s^2].
  Eigen::Vector3d specific_force_body_mps2 = Eigen::Vector3d::Zero();
};

/// Rotation from the frame whose x axis has azimuth `psi` and elevation `theta` (y horizontal)
/// to the frame it was turned from: the 3-2 rotation R_z(psi) R_y(theta) of a NED-like frame.
template <class T>
Eigen::Matrix<T, 3, 3> rotation_from_azimuth_elevation(const T& psi, const T& theta) {
  using std::cos;
  using std::sin;
  const T cp = cos(psi), sp = sin(psi), ct = cos(theta), st = sin(theta);
  Eigen::Matrix<T, 3, 3> c;
  c << ct * cp, -sp, st * cp,
       ct * sp, cp, st * sp,
       -st, T(0.0), ct;
  return c;
}

/// What an accelerometer on the vehicle measures: thrust and aerodynamic force per unit mass, in
/// body axes [m/s^2] (x along the thrust axis; the body frame of the header comment). For double
/// and AutoDiff (linearisation.hpp takes its Jacobian as the IMU's output matrix).
template <class T>
Eigen::Matrix<T, 3, 1> specific_force_body(const FlightConditionsT<T>& fc) {
  // Forces in the velocity frame (along, normal-up, side-right) -> (x, y, z) = (V, S, -N).
  const T& m = fc.x.mass_kg;
  const Eigen::Matrix<T, 3, 1> f_vel(fc.force_along_N / m, fc.force_side_N / m, -fc.force_normal_N / m);
  return rotation_from_azimuth_elevation(fc.beta_rad, fc.alpha_rad).transpose() * f_vel;
}

/// The navigation state of flight conditions `fc` (compute_flight_conditions' output, so that its
/// sines and cosines are set) on an Earth rotating at `omega_radps`.
inline NavigationState navigation_state(const FlightConditions& fc, double omega_radps) {
  NavigationState n;
  const KinematicState& k = fc.x;
  n.t_s = k.t_s;
  n.lat_rad = fc.geodetic_lat_rad;
  n.lon_rad = std::remainder(k.lon_rad, 2.0 * kPi);
  if (n.lon_rad == -kPi) n.lon_rad = kPi;
  n.alt_m = fc.alt_m;

  const InertialState is = inertial_from_flight_path(k.t_s, k.r_m, k.lon_rad, k.lat_rad, k.speed_mps, k.gamma_rad,
                                                     k.chi_rad, omega_radps);
  n.r_eci_m = is.r_I;
  n.v_eci_mps = is.v_I;
  const LocalBasis e = local_basis(0.0, k.lon_rad, k.lat_rad, 0.0);  // north, east, up in ECEF
  n.r_ecef_m = k.r_m * e.up;
  const double v = k.speed_mps;
  const double vn = v * fc.cos_gamma * fc.cos_chi, ve = v * fc.cos_gamma * fc.sin_chi, vu = v * fc.sin_gamma;
  n.v_ecef_mps = vn * e.north + ve * e.east + vu * e.up;

  // Geocentric NED -> geodetic NED: the vertical tilts north by the latitude difference.
  const double tilt = fc.geodetic_lat_rad - k.lat_rad;
  Eigen::Matrix3d ned_d_from_c = Eigen::Matrix3d::Identity();
  if (tilt != 0.0) {
    const double c = std::cos(tilt), s = std::sin(tilt);
    ned_d_from_c << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  }
  n.v_ned_mps = ned_d_from_c * Eigen::Vector3d(vn, ve, -vu);

  // Velocity frame from geocentric NED (azimuth chi, elevation gamma), body from the velocity
  // frame (azimuth beta, elevation alpha): the thrust axis is cos(a) cos(b) e_V + sin(a) e_N +
  // cos(a) sin(b) e_S with e_N up, e_S to the right.
  const Eigen::Matrix3d ned_c_from_body =
      rotation_from_azimuth_elevation(k.chi_rad, k.gamma_rad) * rotation_from_azimuth_elevation(fc.beta_rad, fc.alpha_rad);
  const Eigen::Matrix3d ned_from_body = ned_d_from_c * ned_c_from_body;
  n.q_ned_from_body = Eigen::Quaterniond(ned_from_body).normalized();
  const LocalBasis ei = local_basis(k.t_s, k.lon_rad, k.lat_rad, omega_radps);  // in ECI
  Eigen::Matrix3d eci_from_ned_c;
  eci_from_ned_c.col(0) = ei.north;
  eci_from_ned_c.col(1) = ei.east;
  eci_from_ned_c.col(2) = -ei.up;
  n.q_eci_from_body = Eigen::Quaterniond(eci_from_ned_c * ned_c_from_body).normalized();

  const double s_pitch = std::clamp(-ned_from_body(2, 0), -1.0, 1.0);
  n.pitch_rad = std::asin(s_pitch);
  if (std::abs(s_pitch) < 1.0 - 1e-12) {
    n.yaw_rad = std::atan2(ned_from_body(1, 0), ned_from_body(0, 0));
    n.roll_rad = std::atan2(ned_from_body(2, 1), ned_from_body(2, 2));
  } else {  // gimbal lock: the body's y axis gives yaw - roll (pitch up) or yaw + roll (down)
    n.yaw_rad = std::atan2(-ned_from_body(0, 1), ned_from_body(1, 1));
    n.roll_rad = 0.0;
  }

  n.specific_force_body_mps2 = specific_force_body(fc);
  return n;
}

}  // namespace mslv
