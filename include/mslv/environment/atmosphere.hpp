#pragma once
/// Atmosphere interface: state of the air at a geometric altitude.

#include <vector>

#include "mslv/core/autodiff.hpp"

namespace mslv {

/// Air state at one altitude. SI: kg/m^3, Pa, K, m/s. T is double or AutoDiff.
template <class T>
struct AtmosphereSampleT {
  T density_kgpm3 = 0.0;
  T pressure_Pa = 0.0;
  T temperature_K = 0.0;
  T speed_of_sound_mps = 0.0;  ///< sqrt(1.4 p / rho) (paper eq. 4f)
};
using AtmosphereSample = AtmosphereSampleT<double>;

/// An atmosphere model. Implementations are immutable and thread-safe; `sample` never returns
/// NaN and never throws for any finite altitude (models extend themselves smoothly). Each model
/// writes its formulas once as a template and overrides both overloads with it.
class Atmosphere {
 public:
  virtual ~Atmosphere() = default;
  /// Air at geometric altitude `alt_m` above the reference sphere [m].
  virtual AtmosphereSample sample(double alt_m) const = 0;
  /// The same, with derivatives with respect to whatever `alt_m` carries.
  virtual AtmosphereSampleT<AutoDiff> sample(const AutoDiff& alt_m) const = 0;
  /// Air at `alt_m` and d(density)/d(altitude) there [kg/m^4], one-sided from below where the
  /// slope has a corner (the side an ascent arrives from). This default takes a backward
  /// difference over 1 mm; a model with the slope in closed form overrides it.
  virtual AtmosphereSample sample_with_density_slope(double alt_m, double& density_slope_kgpm4) const {
    const double dh = 1e-3;
    const AtmosphereSample s = sample(alt_m);
    density_slope_kgpm4 = (s.density_kgpm3 - sample(alt_m - dh).density_kgpm3) / dh;
    return s;
  }
  /// Altitudes where the model's density jumps [m] (none for a continuous model). The
  /// executive restarts the integrator there, so no step straddles a jump.
  virtual std::vector<double> discontinuity_altitudes_m() const { return {}; }
};

/// Overrides both `sample` overloads of an Atmosphere with the class's `evaluate<T>` template.
#define MSLV_ATMOSPHERE_OVERRIDES                                                              \
  AtmosphereSample sample(double alt_m) const override { return evaluate(alt_m); }            \
  AtmosphereSampleT<AutoDiff> sample(const AutoDiff& alt_m) const override { return evaluate(alt_m); }

}  // namespace mslv
