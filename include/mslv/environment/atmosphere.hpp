#pragma once
/// Atmosphere interface: state of the air at a geometric altitude.

namespace mslv {

/// Air state at one altitude. SI: kg/m^3, Pa, K, m/s.
struct AtmosphereSample {
  double density_kgpm3 = 0.0;
  double pressure_Pa = 0.0;
  double temperature_K = 0.0;
  double speed_of_sound_mps = 0.0;  ///< sqrt(1.4 p / rho) (paper eq. 4f)
};

/// An atmosphere model. Implementations are immutable and thread-safe; `sample` never returns
/// NaN and never throws for any finite altitude (models extend themselves smoothly).
class Atmosphere {
 public:
  virtual ~Atmosphere() = default;
  /// Air at geometric altitude `alt_m` above the reference sphere [m].
  virtual AtmosphereSample sample(double alt_m) const = 0;
};

}  // namespace mslv
