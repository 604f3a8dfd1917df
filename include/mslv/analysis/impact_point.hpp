#pragma once
/// Instantaneous impact point (IIP): where the vehicle would come down if its engine stopped
/// now and it coasted in a vacuum on the Keplerian orbit of its current state, onto the sphere
/// of radius R rotating at omega (docs/outputs.md, column iip_lat_deg). Range safety's usual
/// definition; drag and the gravity harmonics are left out, so it is an estimate (the dropped
/// bodies' impact points, simulation/drop_body.hpp, are flown with both).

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
  const Eigen::Vector3d e_vec = v.cross(h) / mu - r / r0;
  const double e = e_vec.norm();
  if (!(e < 1.0) || !(e > 1e-12)) return ip;  // escape, or circular: no descent to the ground
  const double c = (p / radius_m - 1.0) / e;  // cos of the true anomaly at r = R
  if (!(c > -1.0 && c < 1.0)) return ip;      // perigee above the ground
  // True anomaly now, in [0, 2 pi), from the eccentricity vector and the radial velocity.
  const Eigen::Vector3d h_hat = h / std::sqrt(h2);
  const Eigen::Vector3d p_hat = e_vec / e, q_hat = h_hat.cross(p_hat);
  double nu0 = std::atan2(r.dot(q_hat), r.dot(p_hat));
  if (nu0 < 0.0) nu0 += 2.0 * kPi;
  const double nu_i = 2.0 * kPi - std::acos(c);  // the descending crossing of r = R
  if (!(nu_i > nu0)) return at(r, 0.0);           // numerically at the surface already
  const double a = p / (1.0 - e * e);
  auto mean_anomaly = [&](double nu) {
    const double E = 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(0.5 * nu), std::sqrt(1.0 + e) * std::cos(0.5 * nu));
    return E - e * std::sin(E);  // wrapped below: only the difference matters
  };
  double dm = mean_anomaly(nu_i) - mean_anomaly(nu0);
  while (dm < 0.0) dm += 2.0 * kPi;
  const double tof = dm / std::sqrt(mu / (a * a * a));
  const double r_i = p / (1.0 + e * std::cos(nu_i));
  const Eigen::Vector3d pos = r_i * (std::cos(nu_i) * p_hat + std::sin(nu_i) * q_hat);
  return at(pos, tof);
}

}  // namespace mslv
