#pragma once
/// Aerodynamics interface: drag coefficient and lift of one stage's configuration.

#include <utility>
#include <vector>

#include "mslv/core/autodiff.hpp"
#include "mslv/core/interpolation.hpp"

namespace mslv {

/// Lift of an axisymmetric stack, shared by the drag models (docs/theory.md 7.1): either a
/// lift-curve slope against Mach, C_L = C_Lalpha(M) alpha, or a table C_L(M, alpha) for alpha
/// >= 0 (linear in both, held beyond its ends), odd in alpha. Sideslip uses the same curve: the
/// normal force C_L(M, alpha_t) q S lies in the plane of the total angle of attack alpha_t.
class Lift {
 public:
  Lift() = default;
  /// C_L = slope(M) alpha (one knot = constant; empty = no lift).
  explicit Lift(Table1D slope_per_rad_vs_mach) : slope_(std::move(slope_per_rad_vs_mach)) {}
  /// C_L(M, alpha) for alpha >= 0 [rad] (rows Mach, columns alpha; C_L(M, 0) = 0).
  explicit Lift(Table2D cl_vs_mach_alpha) : table_(std::move(cl_vs_mach_alpha)) {}
  /// Linear in alpha: lift = slope q S alpha, side force = slope q S beta.
  bool linear() const { return table_.empty(); }
  /// dC_L/dalpha at zero angle of attack [1/rad].
  template <class T>
  T slope(const T& mach) const {
    if (!linear()) return (table_(mach, T(kSlopeStep_rad)) - table_(mach, T(0.0))) / kSlopeStep_rad;
    return slope_.empty() ? T(0.0) : slope_(mach);
  }
  /// C_L at total angle of attack `alpha_total_rad` >= 0.
  template <class T>
  T coefficient(const T& mach, const T& alpha_total_rad) const {
    return linear() ? T(slope(mach) * alpha_total_rad) : table_(mach, alpha_total_rad);
  }
  /// dC_L/dalpha at `alpha_total_rad` >= 0 (a table's slope in the cell above it).
  template <class T>
  T coefficient_slope(const T& mach, const T& alpha_total_rad) const {
    if (linear()) return slope(mach);
    return (table_(mach, T(alpha_total_rad + kSlopeStep_rad)) - table_(mach, alpha_total_rad)) / kSlopeStep_rad;
  }

 private:
  static constexpr double kSlopeStep_rad = 1e-7;
  Table1D slope_;
  Table2D table_;
};

/// Aerodynamic coefficients of the stack flying on a given stage, referred to that stage's
/// reference area. Immutable and thread-safe. Each model writes its drag once as a template
/// `cd<T>(mach, alpha)` and overrides both overloads with it; lift is a shared `Lift`.
class Aerodynamics {
 public:
  virtual ~Aerodynamics() = default;
  /// Drag coefficient C_D [-] at Mach `mach` and total angle of attack `alpha_rad` (>= 0).
  virtual double drag_coefficient(double mach, double alpha_rad) const = 0;
  virtual AutoDiff drag_coefficient(const AutoDiff& mach, const AutoDiff& alpha_rad) const = 0;
  /// The lift model (and, in sideslip, the side force's).
  virtual const Lift& lift() const = 0;
  /// Lift-curve slope dC_L/dalpha at zero angle of attack [1/rad] at Mach `mach`.
  double lift_slope_per_rad(double mach) const { return lift().slope(mach); }
  AutoDiff lift_slope_per_rad(const AutoDiff& mach) const { return lift().slope(mach); }
  /// Mach numbers where the coefficients jump (none for a continuous model); the executive
  /// restarts the integrator there.
  virtual std::vector<double> discontinuity_machs() const { return {}; }
};

#define MSLV_AERODYNAMICS_OVERRIDES                                                            \
  double drag_coefficient(double mach, double alpha_rad) const override { return cd(mach, alpha_rad); } \
  AutoDiff drag_coefficient(const AutoDiff& mach, const AutoDiff& alpha_rad) const override {  \
    return cd(mach, alpha_rad);                                                                \
  }                                                                                            \
  const Lift& lift() const override { return lift_; }

}  // namespace mslv
