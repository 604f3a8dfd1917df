#pragma once
/// The paper's drag correlation C_D(M) (eq. 4f), reconstructed.

#include <cmath>

#include "mslv/vehicle/aerodynamics.hpp"

namespace mslv {

/// C_D = 0.25 (1 + M^2) for M < 1.3 and 0.765 / sqrt(M) for M >= 1.3 (the branches meet to 0.23 %,
/// peak 0.6725 just below M = 1.3). The printed 0.765/M^2 and "C_Dmax = 0.067" are garbles.
class PaperDragCorrelation final : public Aerodynamics {
 public:
  explicit PaperDragCorrelation(Lift lift = {}) : lift_(std::move(lift)) {}
  template <class T>
  static T cd(const T& mach) {
    using std::sqrt;
    return mach < 1.3 ? T(0.25 * (1.0 + mach * mach)) : T(0.765 / sqrt(mach));
  }
  MSLV_AERODYNAMICS_OVERRIDES
  /// The branches meet to 0.23 % only: C_D jumps at M = 1.3.
  std::vector<double> discontinuity_machs() const override { return {1.3}; }

 private:
  template <class T>
  static T cd(const T& mach, const T&) { return cd(mach); }
  Lift lift_;
};

}  // namespace mslv
