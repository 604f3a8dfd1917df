#pragma once
/// Linear interpolation tables with clamped ends (no extrapolation).

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "mslv/core/autodiff.hpp"
#include "mslv/core/errors.hpp"

namespace mslv {

/// y(x) by linear interpolation on strictly increasing knots; clamped outside [x0, xn].
class Table1D {
 public:
  Table1D() = default;
  /// Throws ConfigError (naming `what`) unless x is strictly increasing, sizes match, >= 1 knot.
  Table1D(std::vector<double> x, std::vector<double> y, const std::string& what = "table")
      : x_(std::move(x)), y_(std::move(y)) {
    if (x_.empty() || x_.size() != y_.size())
      throw ConfigError(what + ": needs at least one point and as many y as x values (got " +
                        std::to_string(x_.size()) + " x, " + std::to_string(y_.size()) + " y)");
    for (std::size_t i = 0; i < x_.size(); ++i) {
      if (!std::isfinite(x_[i]) || !std::isfinite(y_[i]))
        throw ConfigError(what + ": non-finite value at point " + std::to_string(i + 1));
      if (i > 0 && !(x_[i] > x_[i - 1]))
        throw ConfigError(what + ": abscissae must be strictly increasing (point " +
                          std::to_string(i + 1) + ": " + std::to_string(x_[i]) + " after " +
                          std::to_string(x_[i - 1]) + ")");
    }
  }
  /// Interpolated value; constant beyond the first and last knots; NaN for a NaN argument.
  /// Throws ConfigError when the table has no knots.
  double operator()(double x) const { return evaluate(x); }
  AutoDiff operator()(const AutoDiff& x) const { return evaluate(x); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  bool empty() const { return x_.empty(); }
  /// The value of a one-knot (constant) table, writable; nullptr for a curve.
  double* constant_value() { return y_.size() == 1 ? &y_[0] : nullptr; }

 private:
  template <class T>
  T evaluate(const T& x) const {
    if (x_.empty()) throw ConfigError("interpolation table has no knots");
    const double xv = value_of(x);
    if (std::isnan(xv)) return T(xv);
    if (xv <= x_.front()) return T(y_.front());
    if (xv >= x_.back()) return T(y_.back());
    const auto it = std::upper_bound(x_.begin(), x_.end(), xv);
    const std::size_t i = static_cast<std::size_t>(it - x_.begin()) - 1;
    const T w = (x - x_[i]) / (x_[i + 1] - x_[i]);
    return y_[i] + w * (y_[i + 1] - y_[i]);
  }
  std::vector<double> x_, y_;
};

/// z(x, y) by bilinear interpolation on a rectangular grid; clamped outside it.
/// `z` is row-major: z[i * y.size() + j] = z(x_i, y_j).
class Table2D {
 public:
  Table2D() = default;
  Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> z,
          const std::string& what = "table")
      : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)) {
    if (x_.empty() || y_.empty() || z_.size() != x_.size() * y_.size())
      throw ConfigError(what + ": grid of " + std::to_string(x_.size()) + " x " +
                        std::to_string(y_.size()) + " needs as many values (got " +
                        std::to_string(z_.size()) + ")");
    check_increasing(x_, what + " (rows)");
    check_increasing(y_, what + " (columns)");
  }
  /// Interpolated value; NaN for a NaN argument; throws ConfigError for an empty table.
  double operator()(double x, double y) const { return evaluate(x, y); }
  AutoDiff operator()(const AutoDiff& x, const AutoDiff& y) const { return evaluate(x, y); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }  ///< row-major values
  bool empty() const { return z_.empty(); }

 private:
  static void check_increasing(const std::vector<double>& v, const std::string& what) {
    for (std::size_t i = 1; i < v.size(); ++i)
      if (!(v[i] > v[i - 1]))
        throw ConfigError(what + ": knots must be strictly increasing (knot " +
                          std::to_string(i + 1) + ")");
  }
  /// Interval of `x` in `v` and the weight of its upper knot (0 outside the grid: clamped).
  template <class T>
  static std::size_t locate(const std::vector<double>& v, const T& x, T& w) {
    const double xv = value_of(x);
    if (v.size() == 1 || xv <= v.front()) { w = T(0.0); return 0; }
    if (xv >= v.back()) { w = T(0.0); return v.size() - 1; }
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), xv) - v.begin()) - 1;
    w = (x - v[i]) / (v[i + 1] - v[i]);
    return i;
  }
  template <class T>
  T evaluate(const T& x, const T& y) const {
    if (z_.empty()) throw ConfigError("interpolation grid has no values");
    if (std::isnan(value_of(x)) || std::isnan(value_of(y))) return T(std::nan(""));
    T wx(0.0), wy(0.0);
    const std::size_t i = locate(x_, x, wx), j = locate(y_, y, wy);
    const std::size_t n = y_.size();
    const std::size_t i1 = std::min(i + 1, x_.size() - 1), j1 = std::min(j + 1, n - 1);
    const double z00 = z_[i * n + j], z01 = z_[i * n + j1];
    const double z10 = z_[i1 * n + j], z11 = z_[i1 * n + j1];
    return (1.0 - wx) * ((1.0 - wy) * z00 + wy * z01) + wx * ((1.0 - wy) * z10 + wy * z11);
  }
  std::vector<double> x_, y_, z_;
};

}  // namespace mslv
