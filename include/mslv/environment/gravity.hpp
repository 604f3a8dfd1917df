#pragma once
/// Gravity interface: acceleration split into radial and northward parts.

#include "mslv/core/autodiff.hpp"

namespace mslv {

/// Gravitational acceleration at a point [m/s^2]: `radial_mps2` towards the Earth's centre,
/// `north_mps2` along the local north (zero for spherically symmetric models).
template <class T>
struct GravitySampleT {
  T radial_mps2 = 0.0;
  T north_mps2 = 0.0;
};
using GravitySample = GravitySampleT<double>;

/// A gravity model. Immutable and thread-safe. Each model writes its formulas once as a
/// template `evaluate<T>` and overrides both overloads with it.
class Gravity {
 public:
  virtual ~Gravity() = default;
  /// Gravity at distance `r_m` from the centre and geocentric latitude `lat_rad`.
  virtual GravitySample at(double r_m, double lat_rad) const = 0;
  /// The same, with derivatives.
  virtual GravitySampleT<AutoDiff> at(const AutoDiff& r_m, const AutoDiff& lat_rad) const = 0;
  /// The same, given the sine and cosine of the latitude (the flight conditions have them): a
  /// model that needs them overrides these to skip its own; by default they are not used.
  virtual GravitySample at_trig(double r_m, double lat_rad, double sin_lat, double cos_lat) const {
    (void)sin_lat, (void)cos_lat;
    return at(r_m, lat_rad);
  }
  virtual GravitySampleT<AutoDiff> at_trig(const AutoDiff& r_m, const AutoDiff& lat_rad, const AutoDiff& sin_lat,
                                           const AutoDiff& cos_lat) const {
    (void)sin_lat, (void)cos_lat;
    return at(r_m, lat_rad);
  }
};

#define MSLV_GRAVITY_OVERRIDES                                                                 \
  GravitySample at(double r_m, double lat_rad) const override { return evaluate(r_m, lat_rad); } \
  GravitySampleT<AutoDiff> at(const AutoDiff& r_m, const AutoDiff& lat_rad) const override {  \
    return evaluate(r_m, lat_rad);                                                             \
  }

}  // namespace mslv
