#pragma once
/// Constant drag coefficient (e.g. the Curtis gravity-turn example, C_D = 0.5).

#include "mslv/vehicle/aerodynamics.hpp"

namespace mslv {

class ConstantAerodynamics final : public Aerodynamics {
 public:
  explicit ConstantAerodynamics(double cd, Lift lift = {}) : cd_(cd), lift_(std::move(lift)) {}
  MSLV_AERODYNAMICS_OVERRIDES

 private:
  template <class T>
  T cd(const T&, const T&) const { return T(cd_); }
  double cd_;
  Lift lift_;
};

}  // namespace mslv
