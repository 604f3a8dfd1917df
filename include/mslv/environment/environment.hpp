#pragma once
/// The Earth the vehicle flies over: shape constants, atmosphere, gravity and wind together.

#include <memory>

#include "mslv/core/constants.hpp"
#include "mslv/environment/earth_shape.hpp"
#include "mslv/environment/atmosphere.hpp"
#include "mslv/environment/gravity.hpp"
#include "mslv/environment/wind.hpp"

namespace mslv {

/// Rotating Earth: a sphere of `radius_m`, or (flattening > 0) an oblate ellipsoid of that
/// equatorial radius for altitudes and latitudes (earth_shape.hpp). `rotation_radps = 0` gives
/// a non-rotating Earth.
struct EarthConstants {
  double radius_m = kEarthRadius_m;
  double flattening = 0.0;  ///< f = (a - b) / a; 0 = sphere, kWgs84Flattening = WGS-84
  double mu_m3ps2 = kEarthMu_m3ps2;
  double rotation_radps = kEarthRotation_radps;
  double g0_mps2 = kG0_mps2;  ///< converts specific impulse to exhaust speed

  /// Height above the Earth's surface (sphere or ellipsoid) of the point at `r_m` from the
  /// centre and geocentric latitude `lat_rad` [m].
  template <class T>
  T altitude_m(const T& r_m, const T& lat_rad) const {
    if (flattening == 0.0) return r_m - radius_m;
    return geodetic_from_geocentric(r_m, lat_rad, radius_m, flattening).alt_m;
  }
};

/// Aggregate handed to the dynamics. Models are shared read-only (immutable, thread-safe).
struct Environment {
  EarthConstants earth;
  std::shared_ptr<const Atmosphere> atmosphere;
  std::shared_ptr<const Gravity> gravity;
  std::shared_ptr<const Wind> wind;  ///< nullptr: calm air (the air co-rotates with the Earth)
};

}  // namespace mslv
