#pragma once
/// The scalar types the models are written for: `double` for plain runs, `AutoDiff` (forward-mode
/// automatic differentiation, Eigen's AutoDiffScalar) for sensitivities and Jacobians. Each model
/// is written once as a template and instantiated for both (DESIGN 8: one model, many scalars).

#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace mslv {

/// Most derivative directions an AutoDiff carries (free parameters of one sensitivity run). Eight
/// keeps the arithmetic cheap: sixteen made every sensitivity run about 40 % slower.
inline constexpr int kMaxDerivatives = 8;
/// Derivative vector: kMaxDerivatives entries, fixed size (no heap, no size checks, vectorised);
/// directions beyond a run's parameter count stay zero.
using DerivativeVector = Eigen::Matrix<double, kMaxDerivatives, 1>;
/// A value with its derivatives with respect to the free parameters.
using AutoDiff = Eigen::AutoDiffScalar<DerivativeVector>;

/// No derivative (any direction count `n` <= kMaxDerivatives).
inline DerivativeVector derivative_zeros(int /*n*/) { return DerivativeVector::Zero(); }
/// Derivative `v` in direction `j` only.
inline DerivativeVector derivative_direction(int j, double v) {
  DerivativeVector d = DerivativeVector::Zero();
  d(j) = v;
  return d;
}
/// The first `v.size()` directions from `v`, the rest zero.
inline DerivativeVector derivative_from(const Eigen::VectorXd& v) {
  DerivativeVector d = DerivativeVector::Zero();
  d.head(v.size()) = v;
  return d;
}

inline double value_of(double x) { return x; }
inline double value_of(const AutoDiff& x) { return x.value(); }
/// Zero with no derivative either (a double: zero).
inline bool is_exact_zero(double x) { return x == 0.0; }
inline bool is_exact_zero(const AutoDiff& x) { return x.value() == 0.0 && (x.derivatives().array() == 0.0).all(); }

/// Derivative `j` of `x` (zero for a constant, whose derivative vector is empty).
inline double derivative_of(const AutoDiff& x, int j) { return x.derivatives()(j); }

/// `value` with derivative vector `d` (length n).
inline AutoDiff make_autodiff(double value, const DerivativeVector& d) { return AutoDiff(value, d); }

}  // namespace mslv
