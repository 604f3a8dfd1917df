#pragma once
/// Constant drag coefficient (e.g. the Curtis gravity-turn example, C_D = 0.5).

#include "mslv/vehicle/aerodynamics.hpp"

namespace mslv {

class ConstantAerodynamics final : public Aerodynamics {
 public:
  explicit ConstantAerodynamics(double cd, LiftSlope lift = {}) : cd_(cd), lift_(std::move(lift)) {}
  double drag_coefficient(double, double) const override { return cd_; }
  double lift_slope_per_rad(double mach) const override { return lift_(mach); }

 private:
  double cd_;
  LiftSlope lift_;
};

}  // namespace mslv
