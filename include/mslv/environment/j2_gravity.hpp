#pragma once
/// Point mass plus the zonal harmonics J2, J3 and J4.

#include <cmath>

#include "mslv/environment/gravity.hpp"

namespace mslv {

/// From U = mu/r [1 - sum_{n=2..4} J_n (R/r)^n P_n(sin lat)] (geocentric latitude):
/// g_r = mu/r^2 [1 - sum (n + 1) J_n (R/r)^n P_n(s)] (towards the centre),
/// g_N = -mu/r^2 cos lat sum J_n (R/r)^n P_n'(s) (north), with P_2 = (3s^2 - 1)/2, P_3 = (5s^3 - 3s)/2,
/// P_4 = (35s^4 - 30s^2 + 3)/8. With J3 = J4 = 0 the J2 terms are evaluated as before they were added.
class J2Gravity final : public Gravity {
 public:
  J2Gravity(double mu_m3ps2, double radius_m, double j2, double j3 = 0.0, double j4 = 0.0)
      : mu_(mu_m3ps2), radius_m_(radius_m), j2_(j2), j3_(j3), j4_(j4) {}
  MSLV_GRAVITY_OVERRIDES
  GravitySample at_trig(double r_m, double, double sin_lat, double cos_lat) const override {
    return evaluate_trig(r_m, sin_lat, cos_lat);
  }
  GravitySampleT<AutoDiff> at_trig(const AutoDiff& r_m, const AutoDiff&, const AutoDiff& sin_lat,
                                   const AutoDiff& cos_lat) const override {
    return evaluate_trig(r_m, sin_lat, cos_lat);
  }

 private:
  template <class T>
  GravitySampleT<T> evaluate(const T& r_m, const T& lat_rad) const {
    using std::cos;
    using std::sin;
    return evaluate_trig(r_m, T(sin(lat_rad)), T(cos(lat_rad)));
  }
  /// `s`, `c`: sine and cosine of the geocentric latitude.
  template <class T>
  GravitySampleT<T> evaluate_trig(const T& r_m, const T& s, const T& c) const {
    const T g = mu_ / (r_m * r_m);
    const T q = radius_m_ / r_m;
    const T k = j2_ * q * q;
    GravitySampleT<T> out{g * (1.0 - 1.5 * k * (3.0 * s * s - 1.0)), -3.0 * g * k * s * c};
    if (j3_ != 0.0 || j4_ != 0.0) {
      const T q3 = q * q * q, q4 = q3 * q, s2 = s * s;
      const T p3 = 0.5 * (5.0 * s2 * s - 3.0 * s), dp3 = 0.5 * (15.0 * s2 - 3.0);
      const T p4 = (35.0 * s2 * s2 - 30.0 * s2 + 3.0) / 8.0, dp4 = 0.5 * (35.0 * s2 * s - 15.0 * s);
      out.radial_mps2 -= g * (4.0 * j3_ * q3 * p3 + 5.0 * j4_ * q4 * p4);
      out.north_mps2 -= g * c * (j3_ * q3 * dp3 + j4_ * q4 * dp4);
    }
    return out;
  }
  double mu_, radius_m_, j2_, j3_, j4_;
};

}  // namespace mslv
