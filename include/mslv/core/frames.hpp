#pragma once
/// Frame conversions. I: Earth-centred inertial, aligned with the Earth-fixed frame at t = 0
/// (x through longitude 0 at t = 0, z along the rotation axis). Local frame: north, east, up.

#include <cmath>

#include <Eigen/Core>

namespace mslv {

struct InertialState {
  Eigen::Vector3d r_I = Eigen::Vector3d::Zero();  ///< position [m]
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();  ///< inertial velocity [m/s]
};

/// Inertial position and velocity from spherical position (r, Earth-fixed lon, geocentric lat),
/// Earth-relative speed V, flight-path angle gamma and heading chi, at time t on an Earth
/// rotating at omega: v_I = v_rel + omega x r.
inline InertialState inertial_from_flight_path(double t_s, double r_m, double lon_rad, double lat_rad,
                                               double v_mps, double gamma_rad, double chi_rad,
                                               double omega_radps) {
  const double th = lon_rad + omega_radps * t_s;
  const double cl = std::cos(lat_rad), sl = std::sin(lat_rad), ct = std::cos(th), st = std::sin(th);
  const Eigen::Vector3d up(cl * ct, cl * st, sl), east(-st, ct, 0.0), north(-sl * ct, -sl * st, cl);
  const double vn = v_mps * std::cos(gamma_rad) * std::cos(chi_rad);
  const double ve = v_mps * std::cos(gamma_rad) * std::sin(chi_rad) + omega_radps * r_m * cl;
  const double vu = v_mps * std::sin(gamma_rad);
  return {r_m * up, vn * north + ve * east + vu * up};
}

}  // namespace mslv
