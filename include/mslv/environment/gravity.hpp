#pragma once
/// Gravity interface: acceleration split into radial and northward parts.

namespace mslv {

/// Gravitational acceleration at a point [m/s^2]: `radial_mps2` towards the Earth's centre,
/// `north_mps2` along the local north (zero for spherically symmetric models).
struct GravitySample {
  double radial_mps2 = 0.0;
  double north_mps2 = 0.0;
};

/// A gravity model. Immutable and thread-safe.
class Gravity {
 public:
  virtual ~Gravity() = default;
  /// Gravity at distance `r_m` from the centre and geocentric latitude `lat_rad`.
  virtual GravitySample at(double r_m, double lat_rad) const = 0;
};

}  // namespace mslv
