#pragma once
/// Tabulated aerodynamics: C_D(M) or C_D(M, alpha), linear, clamped at the table ends.

#include <variant>

#include "mslv/vehicle/aerodynamics.hpp"

namespace mslv {

class TableAerodynamics final : public Aerodynamics {
 public:
  /// C_D against Mach only.
  explicit TableAerodynamics(Table1D cd_vs_mach, Lift lift = {})
      : cd_(std::move(cd_vs_mach)), lift_(std::move(lift)) {}
  /// C_D against Mach (rows) and angle of attack in radians (columns).
  explicit TableAerodynamics(Table2D cd_vs_mach_alpha, Lift lift = {})
      : cd_(std::move(cd_vs_mach_alpha)), lift_(std::move(lift)) {}
  MSLV_AERODYNAMICS_OVERRIDES

 private:
  template <class T>
  T cd(const T& mach, const T& alpha_rad) const {
    if (const auto* t = std::get_if<Table1D>(&cd_)) return (*t)(mach);
    return std::get<Table2D>(cd_)(mach, alpha_rad);
  }
  std::variant<Table1D, Table2D> cd_;
  Lift lift_;
};

}  // namespace mslv
