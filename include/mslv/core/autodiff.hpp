#pragma once
/// The scalar types the models are written for: `double` for plain runs, `AutoDiff` (forward-mode
/// automatic differentiation, Eigen's AutoDiffScalar) for sensitivities and Jacobians. Each model
/// is written once as a template and instantiated for both (DESIGN 8: one model, many scalars).

#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace mslv {

/// Most derivative directions an AutoDiff carries (free parameters of one sensitivity run).
inline constexpr int kMaxDerivatives = 16;
/// Derivative vector: dynamic length up to kMaxDerivatives, stored inline (no heap allocation).
using DerivativeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDerivatives, 1>;
/// A value with its derivatives with respect to the free parameters.
using AutoDiff = Eigen::AutoDiffScalar<DerivativeVector>;

inline double value_of(double x) { return x; }
inline double value_of(const AutoDiff& x) { return x.value(); }

/// Derivative `j` of `x` (zero for a constant, whose derivative vector is empty).
inline double derivative_of(const AutoDiff& x, int j) {
  return j < x.derivatives().size() ? x.derivatives()(j) : 0.0;
}

/// `value` with derivative vector `d` (length n).
inline AutoDiff make_autodiff(double value, const DerivativeVector& d) { return AutoDiff(value, d); }

}  // namespace mslv
