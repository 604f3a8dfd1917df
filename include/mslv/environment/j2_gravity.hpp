#pragma once
/// Point mass plus the J2 zonal harmonic.

#include <cmath>

#include "mslv/environment/gravity.hpp"

namespace mslv {

/// From U = mu/r [1 - J2 (R/r)^2 (3 sin^2 lat - 1)/2]:
/// g_r = mu/r^2 [1 - 1.5 J2 (R/r)^2 (3 sin^2 lat - 1)] (towards the centre),
/// g_N = -3 mu/r^2 J2 (R/r)^2 sin lat cos lat (north; pulls towards the equator).
class J2Gravity final : public Gravity {
 public:
  J2Gravity(double mu_m3ps2, double radius_m, double j2) : mu_(mu_m3ps2), radius_m_(radius_m), j2_(j2) {}
  MSLV_GRAVITY_OVERRIDES

 private:
  template <class T>
  GravitySampleT<T> evaluate(const T& r_m, const T& lat_rad) const {
    using std::cos;
    using std::sin;
    const T g = mu_ / (r_m * r_m);
    const T k = j2_ * (radius_m_ / r_m) * (radius_m_ / r_m);
    const T s = sin(lat_rad), c = cos(lat_rad);
    return {g * (1.0 - 1.5 * k * (3.0 * s * s - 1.0)), -3.0 * g * k * s * c};
  }
  double mu_, radius_m_, j2_;
};

}  // namespace mslv
