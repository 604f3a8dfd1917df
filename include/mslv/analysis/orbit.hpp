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
/// T is double, or AutoDiff for the sensitivities of the orbit reached.
template <class T>
struct OrbitElementsT {
  T semi_major_axis_m = 0.0;
  T eccentricity = 0.0;
  T inclination_rad = 0.0;
  T raan_rad = 0.0;              ///< right ascension of the ascending node (inertial frame x axis)
  T arg_perigee_rad = 0.0;
  T true_anomaly_rad = 0.0;
  T periapsis_radius_m = 0.0;
  T apoapsis_radius_m = 0.0;
  T specific_energy_J_kg = 0.0;
};
using OrbitElements = OrbitElementsT<double>;

template <class T>
OrbitElementsT<T> orbit_elements(const InertialStateT<T>& s, double mu) {
  using std::acos;
  using std::atan2;
  using V3 = Vector3<T>;
  OrbitElementsT<T> o;
  const V3& r = s.r_I;
  const V3& v = s.v_I;
  const T rn = r.norm(), v2 = v.squaredNorm();
  const V3 h = r.cross(v);
  const T hn = h.norm();
  const V3 ev = ((v2 - mu / rn) * r - r.dot(v) * v) / mu;
  o.eccentricity = ev.norm();
  o.specific_energy_J_kg = 0.5 * v2 - mu / rn;
  o.semi_major_axis_m = -mu / (2.0 * o.specific_energy_J_kg);
  const T p = hn * hn / mu;
  o.periapsis_radius_m = p / (1.0 + o.eccentricity);
  o.apoapsis_radius_m = o.eccentricity < 1.0 ? T(p / (1.0 - o.eccentricity))
                                             : T(std::numeric_limits<double>::infinity());
  const T cos_i = h.z() / hn;
  o.inclination_rad = acos(cos_i > 1.0 ? T(1.0) : cos_i < -1.0 ? T(-1.0) : cos_i);
  const V3 node = V3(T(0.0), T(0.0), T(1.0)).cross(h);
  const T nn = node.norm();
  const double small = 1e-12;
  const bool inclined = nn > small * hn;
  o.raan_rad = inclined ? T(atan2(node.y(), node.x())) : T(0.0);
  if (o.raan_rad < 0.0) o.raan_rad += 2 * kPi;
  const V3 nref = inclined ? V3(node / nn) : V3(T(1.0), T(0.0), T(0.0));
  const V3 hhat = h / hn;
  if (o.eccentricity > 1e-10) {
    const V3 eh = ev / o.eccentricity;
    o.arg_perigee_rad = atan2(hhat.dot(nref.cross(eh)), nref.dot(eh));
    o.true_anomaly_rad = atan2(hhat.dot(eh.cross(r)), eh.dot(r));
  } else {  // circular: argument of latitude in the true anomaly, perigee argument 0
    o.arg_perigee_rad = 0.0;
    o.true_anomaly_rad = atan2(hhat.dot(nref.cross(r)), nref.dot(r));
  }
  if (o.arg_perigee_rad < 0.0) o.arg_perigee_rad += 2 * kPi;
  if (o.true_anomaly_rad < 0.0) o.true_anomaly_rad += 2 * kPi;
  return o;
}

}  // namespace mslv
