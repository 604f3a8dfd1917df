#pragma once
/// The paper's drag correlation C_D(M) (eq. 4f), reconstructed.

#include <cmath>

#include "mslv/vehicle/aerodynamics.hpp"

namespace mslv {

/// C_D = 0.25 (1 + M^2) for M < 1.3 and 0.765 / sqrt(M) for M >= 1.3 (the branches meet to 0.23 %,
/// peak 0.6725 just below M = 1.3). The printed 0.765/M^2 and "C_Dmax = 0.067" are garbles.
class PaperDragCorrelation final : public Aerodynamics {
 public:
  explicit PaperDragCorrelation(LiftSlope lift = {}) : lift_(std::move(lift)) {}
  static double cd(double mach) {
    return mach < 1.3 ? 0.25 * (1.0 + mach * mach) : 0.765 / std::sqrt(mach);
  }
  double drag_coefficient(double mach, double) const override { return cd(mach); }
  double lift_slope_per_rad(double mach) const override { return lift_(mach); }

 private:
  LiftSlope lift_;
};

}  // namespace mslv
