#pragma once
/// Aerodynamics interface: drag coefficient and lift-curve slope of one stage's configuration.

#include <vector>

#include "mslv/core/autodiff.hpp"
#include "mslv/core/interpolation.hpp"

namespace mslv {

/// Aerodynamic coefficients of the stack flying on a given stage, referred to that stage's
/// reference area. Immutable and thread-safe. Each model writes its formulas once as templates
/// `cd<T>(mach, alpha)` and `slope<T>(mach)` and overrides both overloads with them.
class Aerodynamics {
 public:
  virtual ~Aerodynamics() = default;
  /// Drag coefficient C_D [-] at Mach `mach` and total angle of attack `alpha_rad` (>= 0).
  virtual double drag_coefficient(double mach, double alpha_rad) const = 0;
  virtual AutoDiff drag_coefficient(const AutoDiff& mach, const AutoDiff& alpha_rad) const = 0;
  /// Lift-curve slope dC_L/dalpha [1/rad] at Mach `mach`; the side force uses the same slope.
  virtual double lift_slope_per_rad(double mach) const = 0;
  virtual AutoDiff lift_slope_per_rad(const AutoDiff& mach) const = 0;
  /// Mach numbers where the coefficients jump (none for a continuous model); the executive
  /// restarts the integrator there.
  virtual std::vector<double> discontinuity_machs() const { return {}; }
};

#define MSLV_AERODYNAMICS_OVERRIDES                                                            \
  double drag_coefficient(double mach, double alpha_rad) const override { return cd(mach, alpha_rad); } \
  AutoDiff drag_coefficient(const AutoDiff& mach, const AutoDiff& alpha_rad) const override {  \
    return cd(mach, alpha_rad);                                                                \
  }                                                                                            \
  double lift_slope_per_rad(double mach) const override { return lift_(mach); }               \
  AutoDiff lift_slope_per_rad(const AutoDiff& mach) const override { return lift_(mach); }

/// Lift-curve slope against Mach shared by the drag models (one knot = constant; empty = 0).
class LiftSlope {
 public:
  LiftSlope() = default;
  explicit LiftSlope(Table1D slope_per_rad_vs_mach) : table_(std::move(slope_per_rad_vs_mach)) {}
  double operator()(double mach) const { return table_.empty() ? 0.0 : table_(mach); }
  AutoDiff operator()(const AutoDiff& mach) const { return table_.empty() ? AutoDiff(0.0) : table_(mach); }

 private:
  Table1D table_;
};

}  // namespace mslv
