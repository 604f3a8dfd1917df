#pragma once
/// The Earth the vehicle flies over: shape constants, atmosphere, gravity and wind together.

#include <memory>

#include "mslv/core/constants.hpp"
#include "mslv/environment/atmosphere.hpp"
#include "mslv/environment/gravity.hpp"
#include "mslv/environment/wind.hpp"

namespace mslv {

/// Spherical rotating Earth. `rotation_radps = 0` gives a non-rotating Earth.
struct EarthConstants {
  double radius_m = kEarthRadius_m;
  double mu_m3ps2 = kEarthMu_m3ps2;
  double rotation_radps = kEarthRotation_radps;
  double g0_mps2 = kG0_mps2;  ///< converts specific impulse to exhaust speed
};

/// Aggregate handed to the dynamics. Models are shared read-only (immutable, thread-safe).
struct Environment {
  EarthConstants earth;
  std::shared_ptr<const Atmosphere> atmosphere;
  std::shared_ptr<const Gravity> gravity;
  std::shared_ptr<const Wind> wind;  ///< nullptr: calm air (the air co-rotates with the Earth)
};

}  // namespace mslv
