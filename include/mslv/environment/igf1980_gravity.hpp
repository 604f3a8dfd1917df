#pragma once
/// The paper's gravity (eq. 5a-5b): 1980 International Gravity Formula, inverse-square in height.

#include <cmath>

#include "mslv/environment/gravity.hpp"

namespace mslv {

/// g = g0(lat) (R/r)^2, radial, with g0(lat) the IGF-1980 closed form (Somigliana):
/// 9.7803267715 (1 + 0.001931851353 sin^2 lat) / sqrt(1 - 0.0066943800229 sin^2 lat).
/// (The paper prints a garbled series; see docs/theory.md.)
class Igf1980Gravity final : public Gravity {
 public:
  explicit Igf1980Gravity(double reference_radius_m) : radius_m_(reference_radius_m) {}
  /// Surface gravity at latitude `lat_rad` [m/s^2].
  template <class T>
  static T surface_gravity(const T& lat_rad) {
    using std::sin;
    using std::sqrt;
    const T sl = sin(lat_rad);
    const T s2 = sl * sl;
    return 9.7803267715 * (1.0 + 0.001931851353 * s2) / sqrt(1.0 - 0.0066943800229 * s2);
  }
  MSLV_GRAVITY_OVERRIDES

 private:
  template <class T>
  GravitySampleT<T> evaluate(const T& r_m, const T& lat_rad) const {
    const T k = radius_m_ / r_m;
    return {surface_gravity(lat_rad) * k * k, T(0.0)};
  }
  double radius_m_;
};

}  // namespace mslv
