#pragma once
/// Frame conversions. I: Earth-centred inertial, aligned with the Earth-fixed frame at t = 0
/// (x through longitude 0 at t = 0, z along the rotation axis). Local frame: north, east, up.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "mslv/core/autodiff.hpp"
#include "mslv/core/sin_cos.hpp"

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
  const T th = lon_rad + omega_radps * t_s;
  T cl, sl, ct, st;
  sin_cos(lat_rad, sl, cl);
  sin_cos(th, st, ct);
  return {Vector3<T>(-sl * ct, -sl * st, cl), Vector3<T>(-st, ct, T(0.0)), Vector3<T>(cl * ct, cl * st, sl)};
}

/// Sines and cosines of a kinematic state's flight-path angle, heading and geocentric latitude.
template <class T>
struct KinematicTrigT {
  T sin_gamma = 0.0, cos_gamma = 1.0, sin_chi = 0.0, cos_chi = 1.0, sin_lat = 0.0, cos_lat = 1.0;
};
using KinematicTrig = KinematicTrigT<double>;

/// Spherical position and Earth-relative velocity in flight-path variables, with the local basis
/// and the sines and cosines of the latitude, flight-path angle and heading they were found from.
struct FlightPathPoint {
  double r_m = 0.0, lon_rad = 0.0, lat_rad = 0.0, v_mps = 0.0, gamma_rad = 0.0, chi_rad = 0.0;
  LocalBasis basis;   ///< north, east, up at the point, in the inertial frame
  KinematicTrig trig;
};

/// Distance from the centre [m] and geocentric latitude [rad] of inertial position `r_I` (the
/// two coordinates flight_path_from_inertial gives, by the same expressions).
inline void geocentric_radius_latitude(const Eigen::Vector3d& r_I, double& r_m, double& lat_rad) {
  r_m = r_I.norm();
  lat_rad = std::asin(r_I.z() / r_m);
}
/// Earth-relative velocity v_I - omega x r_I in the inertial frame [m/s] (its norm is the
/// speed flight_path_from_inertial gives).
inline Eigen::Vector3d earth_relative_velocity(const Eigen::Vector3d& r_I, const Eigen::Vector3d& v_I, double omega_radps) {
  return v_I - omega_radps * Eigen::Vector3d::UnitZ().cross(r_I);
}

/// Inverse of inertial_from_flight_path. Longitude comes out in (-pi, pi], heading in (-pi, pi];
/// when the horizontal speed vanishes the heading is `chi_if_vertical` and, at zero speed,
/// gamma is 90 deg. The basis and the sines come from the vectors' own components (cos lat =
/// rho / r, sin lat = z / r with rho the distance from the axis, sin gamma = v_up / V, ...),
/// not from trigonometric functions of the angles: the same values to rounding, without the
/// seven sine-cosine pairs an inertial right-hand side would otherwise take.
inline FlightPathPoint flight_path_from_inertial(double t_s, const Eigen::Vector3d& r_I, const Eigen::Vector3d& v_I,
                                                 double omega_radps, double chi_if_vertical) {
  FlightPathPoint p;
  geocentric_radius_latitude(r_I, p.r_m, p.lat_rad);
  // Wrapped to (-pi, pi]; remainder returns its argument unchanged there, so it is skipped.
  const double pi = 3.14159265358979323846, lon = std::atan2(r_I.y(), r_I.x()) - omega_radps * t_s;
  p.lon_rad = std::abs(lon) <= pi ? lon : std::remainder(lon, 2.0 * pi);
  const double rho = std::sqrt(r_I.x() * r_I.x() + r_I.y() * r_I.y());
  if (rho > 0.0) {
    const double sl = r_I.z() / p.r_m, cl = rho / p.r_m, ct = r_I.x() / rho, st = r_I.y() / rho;
    p.basis = {Eigen::Vector3d(-sl * ct, -sl * st, cl), Eigen::Vector3d(-st, ct, 0.0), Eigen::Vector3d(cl * ct, cl * st, sl)};
  } else {  // on the axis: the longitude is arbitrary (whatever atan2 gave; the basis uses it)
    p.basis = local_basis(t_s, p.lon_rad, p.lat_rad, omega_radps);
  }
  KinematicTrig& tr = p.trig;
  tr.sin_lat = p.basis.up.z();  // sin lat and cos lat, as the basis has them
  tr.cos_lat = p.basis.north.z();
  const Eigen::Vector3d v_rel = earth_relative_velocity(r_I, v_I, omega_radps);
  const double vn = v_rel.dot(p.basis.north), ve = v_rel.dot(p.basis.east), vu = v_rel.dot(p.basis.up);
  const double horizontal = std::sqrt(vn * vn + ve * ve);
  p.v_mps = v_rel.norm();
  if (p.v_mps > 0.0) {
    p.gamma_rad = std::atan2(vu, horizontal);
    tr.sin_gamma = vu / p.v_mps;
    tr.cos_gamma = horizontal / p.v_mps;
  } else {
    p.gamma_rad = 0.5 * pi;
    sin_cos(p.gamma_rad, tr.sin_gamma, tr.cos_gamma);
  }
  if (horizontal > 1e-9 * std::max(1.0, p.v_mps)) {
    p.chi_rad = std::atan2(ve, vn);
    tr.sin_chi = ve / horizontal;
    tr.cos_chi = vn / horizontal;
  } else {
    p.chi_rad = chi_if_vertical;
    sin_cos(p.chi_rad, tr.sin_chi, tr.cos_chi);
  }
  return p;
}

/// Inertial position and velocity from spherical position (r, Earth-fixed lon, geocentric lat),
/// Earth-relative speed V, flight-path angle gamma and heading chi, at time t on an Earth
/// rotating at omega: v_I = v_rel + omega x r.
template <class T>
InertialStateT<T> inertial_from_flight_path(const T& t_s, const T& r_m, const T& lon_rad, const T& lat_rad,
                                            const T& v_mps, const T& gamma_rad, const T& chi_rad,
                                            double omega_radps) {
  const LocalBasisT<T> b = local_basis(t_s, lon_rad, lat_rad, omega_radps);
  T sg, cg, sc, cc;
  sin_cos(gamma_rad, sg, cg);
  sin_cos(chi_rad, sc, cc);
  const T vn = v_mps * cg * cc;
  const T ve = v_mps * cg * sc + omega_radps * r_m * b.north.z();  // north.z = cos(lat)
  const T vu = v_mps * sg;
  return {r_m * b.up, vn * b.north + ve * b.east + vu * b.up};
}

}  // namespace mslv
