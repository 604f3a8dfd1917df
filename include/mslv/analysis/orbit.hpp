#pragma once
/// Classical orbital elements of an inertial state.

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "mslv/core/constants.hpp"
#include "mslv/core/frames.hpp"

namespace mslv {

/// Osculating Keplerian elements. Angles in radians. For hyperbolic/parabolic states
/// (e >= 1) the apoapsis radius is +infinity and the semi-major axis is negative/infinite.
struct OrbitElements {
  double semi_major_axis_m = 0.0;
  double eccentricity = 0.0;
  double inclination_rad = 0.0;
  double raan_rad = 0.0;              ///< right ascension of the ascending node (inertial frame x axis)
  double arg_perigee_rad = 0.0;
  double true_anomaly_rad = 0.0;
  double periapsis_radius_m = 0.0;
  double apoapsis_radius_m = 0.0;
  double specific_energy_J_kg = 0.0;
};

inline OrbitElements orbit_elements(const InertialState& s, double mu) {
  OrbitElements o;
  const Eigen::Vector3d& r = s.r_I;
  const Eigen::Vector3d& v = s.v_I;
  const double rn = r.norm(), v2 = v.squaredNorm();
  const Eigen::Vector3d h = r.cross(v);
  const double hn = h.norm();
  const Eigen::Vector3d ev = ((v2 - mu / rn) * r - r.dot(v) * v) / mu;
  o.eccentricity = ev.norm();
  o.specific_energy_J_kg = 0.5 * v2 - mu / rn;
  o.semi_major_axis_m = -mu / (2.0 * o.specific_energy_J_kg);
  const double p = hn * hn / mu;
  o.periapsis_radius_m = p / (1.0 + o.eccentricity);
  o.apoapsis_radius_m = o.eccentricity < 1.0 ? p / (1.0 - o.eccentricity)
                                             : std::numeric_limits<double>::infinity();
  o.inclination_rad = std::acos(std::clamp(h.z() / hn, -1.0, 1.0));
  const Eigen::Vector3d node = Eigen::Vector3d::UnitZ().cross(h);
  const double nn = node.norm();
  const double small = 1e-12;
  o.raan_rad = nn > small * hn ? std::atan2(node.y(), node.x()) : 0.0;
  if (o.raan_rad < 0) o.raan_rad += 2 * kPi;
  const Eigen::Vector3d nref = nn > small * hn ? Eigen::Vector3d(node / nn) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d hhat = h / hn;
  if (o.eccentricity > 1e-10) {
    const Eigen::Vector3d eh = ev / o.eccentricity;
    o.arg_perigee_rad = std::atan2(hhat.dot(nref.cross(eh)), nref.dot(eh));
    o.true_anomaly_rad = std::atan2(hhat.dot(eh.cross(r)), eh.dot(r));
  } else {  // circular: argument of latitude in the true anomaly, perigee argument 0
    o.arg_perigee_rad = 0.0;
    o.true_anomaly_rad = std::atan2(hhat.dot(nref.cross(r)), nref.dot(r));
  }
  if (o.arg_perigee_rad < 0) o.arg_perigee_rad += 2 * kPi;
  if (o.true_anomaly_rad < 0) o.true_anomaly_rad += 2 * kPi;
  return o;
}

}  // namespace mslv
