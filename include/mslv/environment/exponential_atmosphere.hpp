#pragma once
/// Piecewise exponential density (paper eq. 4g, corrected), temperature from US76.

#include <cmath>
#include <string>
#include <vector>

#include "mslv/core/errors.hpp"
#include "mslv/environment/us76_atmosphere.hpp"

namespace mslv {

/// One layer: rho = density_kgpm3 * exp(-alt / scale_height_m) for alt > base_alt_m.
/// The density is the layer's value extrapolated to alt = 0, as in Zarchan's fit.
struct ExponentialLayer {
  double base_alt_m = 0.0;
  double density_kgpm3 = 1.225;
  double scale_height_m = 7500.0;
};

/// rho(h) from exponential layers; p and T are not part of the fit (the paper's troposphere-only
/// pressure formula fails above 44.3 km), so T is the US76 temperature and p = rho R T with
/// R = R*/M0: a consistent air state at every altitude.
class ExponentialAtmosphere final : public Atmosphere {
 public:
  /// The paper's model (eq. 4g) in SI, with the corrected upper coefficient 1.7523 kg/m^3.
  static std::vector<ExponentialLayer> paper_layers() {
    return {{0.0, 1.2256, 9144.0}, {9144.0, 1.7523, 6705.6}};
  }

  explicit ExponentialAtmosphere(std::vector<ExponentialLayer> layers = paper_layers())
      : layers_(std::move(layers)) {
    if (layers_.empty()) throw ConfigError("exponential atmosphere needs at least one layer");
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const auto& l = layers_[i];
      if (!(l.density_kgpm3 > 0.0) || !(l.scale_height_m > 0.0))
        throw ConfigError("exponential atmosphere layer " + std::to_string(i + 1) +
                          ": density and scale height must be > 0");
      if (i > 0 && !(l.base_alt_m > layers_[i - 1].base_alt_m))
        throw ConfigError("exponential atmosphere layer " + std::to_string(i + 1) +
                          ": base altitudes must increase");
    }
  }

  MSLV_ATMOSPHERE_OVERRIDES
  /// The layer bases above the first: the fit is not continuous there (0.7 % at 9144 m for the
  /// paper's layers).
  std::vector<double> discontinuity_altitudes_m() const override {
    std::vector<double> z;
    for (std::size_t i = 1; i < layers_.size(); ++i) z.push_back(layers_[i].base_alt_m);
    return z;
  }

  const std::vector<ExponentialLayer>& layers() const { return layers_; }

 private:
  template <class T>
  AtmosphereSampleT<T> evaluate(const T& alt_m) const {
    using std::exp;
    std::size_t i = 0;
    while (i + 1 < layers_.size() && alt_m > layers_[i + 1].base_alt_m) ++i;  // a base belongs below
    AtmosphereSampleT<T> s = us76_.sample(alt_m);
    const T r_air = s.pressure_Pa / s.density_kgpm3;  // R T_M of US76
    s.density_kgpm3 = layers_[i].density_kgpm3 * exp(-alt_m / layers_[i].scale_height_m);
    s.pressure_Pa = s.density_kgpm3 * r_air;
    return s;  // speed of sound unchanged: sqrt(1.4 p / rho) depends on T only
  }
  std::vector<ExponentialLayer> layers_;
  Us76Atmosphere us76_;
};

}  // namespace mslv
