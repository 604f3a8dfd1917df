#pragma once
/// Instantaneous impact point (IIP): where the vehicle would come down if its engine stopped
/// now and it coasted in a vacuum on the Keplerian orbit of its current state, onto the sphere
/// of radius R rotating at omega (docs/outputs.md, column iip_lat_deg). Range safety's usual
/// definition; drag and the gravity harmonics are left out, so it is an estimate (the dropped
/// bodies' impact points, simulation/drop_body.hpp, are flown with both).

#include <algorithm>
#include <cmath>
#include <limits>

#include "mslv/core/constants.hpp"
#include "mslv/core/frames.hpp"

namespace mslv {

struct ImpactPoint {
  bool valid = false;  ///< false: the orbit does not reach the ground (or is not elliptic)
  double lat_rad = std::numeric_limits<double>::quiet_NaN();
  double lon_rad = std::numeric_limits<double>::quiet_NaN();  ///< Earth-fixed, in (-pi, pi]
  double time_to_impact_s = std::numeric_limits<double>::quiet_NaN();
};

/// IIP of inertial state `s` at mission time `t_s` (the frames of core/frames.hpp: Earth-fixed
/// longitude = inertial longitude - omega t). At or below the surface: the point below.
/// Kepler's equation in the eccentric anomaly E, taken from the vectors without trigonometry:
/// e cos E0 = 1 - r0/a, e sin E0 = r.v / sqrt(mu a); at r = R, e cos Ei = 1 - R/a on the
/// descending branch (sin Ei < 0); the time of flight from the mean anomalies' difference; the
/// impact position r f + v g with Lagrange's coefficients of Ei - E0 (docs/outputs.md).
inline ImpactPoint instantaneous_impact_point(const InertialState& s, double t_s, double mu, double radius_m,
                                              double omega_radps) {
  ImpactPoint ip;
  const Eigen::Vector3d& r = s.r_I;
  const Eigen::Vector3d& v = s.v_I;
  const double r0 = r.norm();
  auto at = [&](const Eigen::Vector3d& p, double tof) {
    ip.valid = true;
    ip.lat_rad = std::asin(p.z() / p.norm());
    ip.lon_rad = std::remainder(std::atan2(p.y(), p.x()) - omega_radps * (t_s + tof), 2.0 * kPi);
    ip.time_to_impact_s = tof;
    return ip;
  };
  if (!(r0 > radius_m)) return at(r, 0.0);
  const Eigen::Vector3d h = r.cross(v);
  const double h2 = h.squaredNorm();
  if (!(h2 > 0.0)) return ip;  // radial motion: no orbit plane (the vertical rise); no estimate
  const double p = h2 / mu;
  const double e = (v.cross(h) / mu - r / r0).norm();
  if (!(e < 1.0) || !(e > 1e-12)) return ip;  // escape, or circular: no descent to the ground
  if (!(p / (1.0 + e) < radius_m)) return ip;  // perigee above the ground
  // The semi-major axis from the energy (vis-viva), not p / (1 - e^2): near a vertical flight e
  // is within 1e-10 of 1 and that difference would carry no digits.
  const double a = 1.0 / (2.0 / r0 - v.squaredNorm() / mu);
  if (!(a > 0.0)) return ip;
  const double ec0 = 1.0 - r0 / a, es0 = r.dot(v) / std::sqrt(mu * a);  // e cos E0, e sin E0
  double E0 = std::atan2(es0, ec0);
  if (E0 < 0.0) E0 += 2.0 * kPi;  // [0, 2 pi), as the descending crossing's (pi, 2 pi)
  const double eci = 1.0 - radius_m / a;  // e cos Ei
  const double cos_i = std::max(-1.0, std::min(1.0, eci / e));
  const double Ei = 2.0 * kPi - std::acos(cos_i);
  if (!(Ei > E0)) return at(r, 0.0);  // numerically at the surface already
  const double esi = -e * std::sqrt((1.0 - cos_i) * (1.0 + cos_i));  // e sin Ei
  const double n = std::sqrt(mu / (a * a * a));
  const double tof = ((Ei - E0) - (esi - es0)) / n;
  // cos and sin of Ei - E0 from the two anomalies' e cos and e sin (over e^2).
  const double e2 = e * e;
  const double cos_d = (eci * ec0 + esi * es0) / e2, sin_d = (esi * ec0 - eci * es0) / e2;
  const double f = 1.0 - a / r0 * (1.0 - cos_d), g = (sin_d - (esi - es0)) / n;
  return at(f * r + g * v, tof);
}

}  // namespace mslv
