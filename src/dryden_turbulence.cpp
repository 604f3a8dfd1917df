// Frozen Dryden turbulence (include/mslv/environment/dryden_turbulence.hpp).
#include "mslv/environment/dryden_turbulence.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"

namespace mslv {
namespace {

/// Uniform in [0, 1) from 53 random bits: the same numbers on every platform and library.
double uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

/// x with F(x) = u, 0 <= u < F(x_max), by bisection on [0, x_max] (F increases).
double inverse_fraction(double u, double x_max) {
  double lo = 0.0, hi = x_max;
  for (int i = 0; i < 200 && hi - lo > 1e-14 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (DrydenTurbulence::variance_fraction(mid) < u ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double DrydenTurbulence::variance_fraction(double x) {
  if (!(x > 0.0)) return 0.0;
  return (2.0 * std::atan(x) - x / (1.0 + x * x)) / kPi;
}

double DrydenTurbulence::synthesised_variance() const {
  const double x_max = 2.0 * kPi * spec_.scale_length_m / spec_.min_wavelength_m;
  return spec_.sigma_mps * spec_.sigma_mps * variance_fraction(x_max);
}

DrydenTurbulence::DrydenTurbulence(const DrydenTurbulenceSpec& spec) : spec_(spec) {
  auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw ConfigError(std::string("turbulence: ") + what + " must be positive and finite, got " + std::to_string(v));
  };
  positive(spec.sigma_mps, "sigma_m_s");
  positive(spec.scale_length_m, "scale_length_m");
  positive(spec.min_wavelength_m, "min_wavelength_m");
  positive(spec.top_alt_m, "top_alt_m");
  if (spec.modes < 1 || spec.modes > 100000) throw ConfigError("turbulence: modes must be 1 to 100000");
  const double L = spec.scale_length_m;
  const double x_max = 2.0 * kPi * L / spec.min_wavelength_m;
  const double f_max = variance_fraction(x_max);
  const auto n = static_cast<std::size_t>(spec.modes);
  amplitude_ = spec.sigma_mps * std::sqrt(2.0 * f_max / static_cast<double>(n));
  std::mt19937_64 gen(spec.seed);
  omega_.resize(n);
  phase_[0].resize(n);
  phase_[1].resize(n);
  for (std::size_t k = 0; k < n; ++k) {  // one frequency per equal-variance bin, a phase per component
    omega_[k] = inverse_fraction((static_cast<double>(k) + uniform(gen)) / static_cast<double>(n) * f_max, x_max) / L;
    phase_[0][k] = 2.0 * kPi * uniform(gen);
    phase_[1][k] = 2.0 * kPi * uniform(gen);
  }

  // The grid: eight nodes per shortest wavelength, the top on a node.
  top_m_ = spec.top_alt_m;
  taper_m_ = std::min(2.0 * L, 0.5 * top_m_);
  const auto cells = static_cast<std::size_t>(std::ceil(top_m_ / (spec.min_wavelength_m / 8.0)));
  step_m_ = top_m_ / static_cast<double>(cells);
  north_.resize(cells + 1);
  east_.resize(cells + 1);
  std::vector<Node>* out[2] = {&north_, &east_};
  for (int c = 0; c < 2; ++c) {
    for (std::size_t k = 0; k < n; ++k) {
      // cos and sin of omega h + phase advanced node by node (a rotation), restarted every 64 nodes.
      const double w = omega_[k], dc = std::cos(w * step_m_), ds = std::sin(w * step_m_);
      double co = 0.0, si = 0.0;
      for (std::size_t i = 0; i <= cells; ++i) {
        if (i % 64 == 0) {
          const double arg = w * static_cast<double>(i) * step_m_ + phase_[c][k];
          co = std::cos(arg);
          si = std::sin(arg);
        } else {
          const double next_co = co * dc - si * ds;
          si = si * dc + co * ds;
          co = next_co;
        }
        (*out[c])[i].value += amplitude_ * co;
        (*out[c])[i].slope -= amplitude_ * w * si;
      }
    }
    for (std::size_t i = 0; i <= cells; ++i) {  // the raised-cosine fade below the top
      const double h = static_cast<double>(i) * step_m_, start = top_m_ - taper_m_;
      if (h <= start) continue;
      const double arg = kPi * (h - start) / taper_m_;
      const double fade = 0.5 * (1.0 + std::cos(arg)), fade_slope = -0.5 * kPi / taper_m_ * std::sin(arg);
      Node& node = (*out[c])[i];
      node.slope = node.slope * fade + node.value * fade_slope;
      node.value *= fade;
    }
  }
}

double DrydenTurbulence::exact(int component, double alt_m) const {
  const std::vector<double>& phase = phase_[component == 0 ? 0 : 1];
  double sum = 0.0;
  for (std::size_t k = 0; k < omega_.size(); ++k) sum += std::cos(omega_[k] * alt_m + phase[k]);
  return amplitude_ * sum;
}

}  // namespace mslv
