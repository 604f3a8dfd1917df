#pragma once
/// Frozen Dryden turbulence: a seeded random horizontal wind field that depends on altitude only
/// (docs/theory.md 5.5). Each horizontal component is a Gaussian field with the Dryden transverse
/// spectrum (MIL-F-8785C) in the vertical coordinate,
///   Phi(Omega) = sigma^2 (L / pi) (1 + 3 L^2 Omega^2) / (1 + L^2 Omega^2)^2   (Omega >= 0, rad/m),
/// whose autocorrelation is R(xi) = sigma^2 exp(-xi / L) (1 - xi / (2 L)). It is synthesised as a
/// sum of cosines whose frequencies are drawn inside equal-variance bins of the spectrum below a
/// shortest wavelength, sampled once on a grid (value and exact slope) and interpolated by cubic
/// Hermite polynomials, so that the right-hand side reads a smooth field at the cost of one cell
/// look-up. Above `top_alt_m - taper` the field fades to zero with a raised cosine.

#include <cmath>
#include <cstdint>
#include <vector>

#include "mslv/core/autodiff.hpp"

namespace mslv {

struct DrydenTurbulenceSpec {
  double sigma_mps = 1.0;           ///< sigma, the intensity of each horizontal component [m/s]
  double scale_length_m = 533.4;    ///< L [m] (1750 ft, MIL-F-8785C above 2000 ft)
  double min_wavelength_m = 100.0;  ///< shortest wavelength synthesised [m]
  double top_alt_m = 20000.0;       ///< the field is zero above [m]
  std::uint64_t seed = 1;
  int modes = 128;                  ///< cosines per component
};

class DrydenTurbulence {
 public:
  /// Throws ConfigError for a non-positive sigma, L, wavelength or top altitude.
  explicit DrydenTurbulence(const DrydenTurbulenceSpec& spec);

  /// North and east components at altitude `alt_m` [m/s] (zero above the top; the value at 0 m
  /// below it).
  template <class T>
  void at(const T& alt_m, T& north_mps, T& east_mps) const {
    const double h = value_of(alt_m);
    if (!(h < top_m_)) {
      north_mps = T(0.0);
      east_mps = T(0.0);
      return;
    }
    if (!(h > 0.0)) {
      north_mps = T(north_.front().value);
      east_mps = T(east_.front().value);
      return;
    }
    const double u = h / step_m_;
    std::size_t i = static_cast<std::size_t>(u);
    if (i + 1 >= north_.size()) i = north_.size() - 2;
    const T s = (alt_m - static_cast<double>(i) * step_m_) / step_m_;
    north_mps = hermite(north_[i], north_[i + 1], s);
    east_mps = hermite(east_[i], east_[i + 1], s);
  }

  /// The synthesised sum itself at `alt_m`, without the grid or the taper (component 0 north,
  /// 1 east) [m/s]: what the grid samples (tests).
  double exact(int component, double alt_m) const;
  /// Fraction of sigma^2 below normalised frequency x = L Omega: F(x) = (2 atan x - x / (1 + x^2)) / pi.
  static double variance_fraction(double x);
  /// The variance the synthesis holds: sigma^2 F(2 pi L / min_wavelength) [m^2/s^2].
  double synthesised_variance() const;
  const DrydenTurbulenceSpec& spec() const { return spec_; }

 private:
  struct Node {
    double value = 0.0, slope = 0.0;  ///< [m/s], [1/s per m of altitude]
  };
  template <class T>
  T hermite(const Node& a, const Node& b, const T& s) const {
    const T s2 = s * s, s3 = s2 * s;
    return (2.0 * s3 - 3.0 * s2 + 1.0) * a.value + (s3 - 2.0 * s2 + s) * (step_m_ * a.slope) +
           (-2.0 * s3 + 3.0 * s2) * b.value + (s3 - s2) * (step_m_ * b.slope);
  }

  DrydenTurbulenceSpec spec_;
  double step_m_ = 1.0, top_m_ = 0.0, taper_m_ = 0.0;
  std::vector<double> omega_, phase_[2];  ///< per mode: rad/m; phase per component [rad]
  double amplitude_ = 0.0;                ///< of each cosine [m/s]
  std::vector<Node> north_, east_;
};

}  // namespace mslv
