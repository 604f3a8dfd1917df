#pragma once
/// Frame conversions. I: Earth-centred inertial, aligned with the Earth-fixed frame at t = 0
/// (x through longitude 0 at t = 0, z along the rotation axis). Local frame: north, east, up.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "mslv/core/autodiff.hpp"

namespace mslv {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

/// Position and velocity in the inertial frame (T is double or AutoDiff).
template <class T>
struct InertialStateT {
  Vector3<T> r_I = Vector3<T>::Zero();  ///< position [m]
  Vector3<T> v_I = Vector3<T>::Zero();  ///< inertial velocity [m/s]
};
using InertialState = InertialStateT<double>;

/// Local north, east and up unit vectors in the inertial frame at Earth-fixed longitude `lon`,
/// geocentric latitude `lat`, time t.
template <class T>
struct LocalBasisT {
  Vector3<T> north, east, up;
};
using LocalBasis = LocalBasisT<double>;
template <class T>
LocalBasisT<T> local_basis(const T& t_s, const T& lon_rad, const T& lat_rad, double omega_radps) {
  using std::cos;
  using std::sin;
  const T th = lon_rad + omega_radps * t_s;
  const T cl = cos(lat_rad), sl = sin(lat_rad), ct = cos(th), st = sin(th);
  return {Vector3<T>(-sl * ct, -sl * st, cl), Vector3<T>(-st, ct, T(0.0)), Vector3<T>(cl * ct, cl * st, sl)};
}

/// Spherical position and Earth-relative velocity in flight-path variables.
struct FlightPathPoint {
  double r_m = 0.0, lon_rad = 0.0, lat_rad = 0.0, v_mps = 0.0, gamma_rad = 0.0, chi_rad = 0.0;
};

/// Inverse of inertial_from_flight_path. Longitude comes out in (-pi, pi], heading in (-pi, pi];
/// when the horizontal speed vanishes the heading is `chi_if_vertical` and, at zero speed,
/// gamma is 90 deg.
inline FlightPathPoint flight_path_from_inertial(double t_s, const Eigen::Vector3d& r_I, const Eigen::Vector3d& v_I,
                                                 double omega_radps, double chi_if_vertical) {
  FlightPathPoint p;
  p.r_m = r_I.norm();
  p.lat_rad = std::asin(r_I.z() / p.r_m);
  p.lon_rad = std::remainder(std::atan2(r_I.y(), r_I.x()) - omega_radps * t_s, 2.0 * 3.14159265358979323846);
  const Eigen::Vector3d v_rel = v_I - omega_radps * Eigen::Vector3d::UnitZ().cross(r_I);
  const LocalBasis b = local_basis(t_s, p.lon_rad, p.lat_rad, omega_radps);
  const double vn = v_rel.dot(b.north), ve = v_rel.dot(b.east), vu = v_rel.dot(b.up);
  const double horizontal = std::hypot(vn, ve);
  p.v_mps = v_rel.norm();
  p.gamma_rad = p.v_mps > 0.0 ? std::atan2(vu, horizontal) : 0.5 * 3.14159265358979323846;
  p.chi_rad = horizontal > 1e-9 * std::max(1.0, p.v_mps) ? std::atan2(ve, vn) : chi_if_vertical;
  return p;
}

/// Inertial position and velocity from spherical position (r, Earth-fixed lon, geocentric lat),
/// Earth-relative speed V, flight-path angle gamma and heading chi, at time t on an Earth
/// rotating at omega: v_I = v_rel + omega x r.
template <class T>
InertialStateT<T> inertial_from_flight_path(const T& t_s, const T& r_m, const T& lon_rad, const T& lat_rad,
                                            const T& v_mps, const T& gamma_rad, const T& chi_rad,
                                            double omega_radps) {
  using std::cos;
  using std::sin;
  const LocalBasisT<T> b = local_basis(t_s, lon_rad, lat_rad, omega_radps);
  const T vn = v_mps * cos(gamma_rad) * cos(chi_rad);
  const T ve = v_mps * cos(gamma_rad) * sin(chi_rad) + omega_radps * r_m * cos(lat_rad);
  const T vu = v_mps * sin(gamma_rad);
  return {r_m * b.up, vn * b.north + ve * b.east + vu * b.up};
}

}  // namespace mslv
