#pragma once
/// Tabulated aerodynamics: C_D(M) or C_D(M, alpha), linear, clamped at the table ends.

#include <variant>

#include "mslv/vehicle/aerodynamics.hpp"

namespace mslv {

class TableAerodynamics final : public Aerodynamics {
 public:
  /// C_D against Mach only.
  explicit TableAerodynamics(Table1D cd_vs_mach, LiftSlope lift = {})
      : cd_(std::move(cd_vs_mach)), lift_(std::move(lift)) {}
  /// C_D against Mach (rows) and angle of attack in radians (columns).
  explicit TableAerodynamics(Table2D cd_vs_mach_alpha, LiftSlope lift = {})
      : cd_(std::move(cd_vs_mach_alpha)), lift_(std::move(lift)) {}

  double drag_coefficient(double mach, double alpha_rad) const override {
    if (const auto* t = std::get_if<Table1D>(&cd_)) return (*t)(mach);
    return std::get<Table2D>(cd_)(mach, alpha_rad);
  }
  double lift_slope_per_rad(double mach) const override { return lift_(mach); }

 private:
  std::variant<Table1D, Table2D> cd_;
  LiftSlope lift_;
};

}  // namespace mslv
