#pragma once
/// Point-mass (inverse-square) gravity.

#include "mslv/environment/gravity.hpp"

namespace mslv {

/// g = mu / r^2, radial. `from_surface(g0, R)` gives the same law as g0 (R/r)^2 (Curtis form).
class PointMassGravity final : public Gravity {
 public:
  explicit PointMassGravity(double mu_m3ps2) : mu_(mu_m3ps2) {}
  static PointMassGravity from_surface(double g0_mps2, double radius_m) {
    return PointMassGravity(g0_mps2 * radius_m * radius_m);
  }
  MSLV_GRAVITY_OVERRIDES
  double mu_m3ps2() const { return mu_; }

 private:
  template <class T>
  GravitySampleT<T> evaluate(const T& r_m, const T&) const { return {mu_ / (r_m * r_m), T(0.0)}; }
  double mu_;
};

}  // namespace mslv
