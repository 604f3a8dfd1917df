#pragma once
/// Builds the physical models a Mission's configuration names.

#include <memory>

#include "mslv/environment/environment.hpp"
#include "mslv/guidance/external_steering.hpp"
#include "mslv/simulation/mission.hpp"
#include "mslv/vehicle/vehicle.hpp"

namespace mslv {

std::shared_ptr<const Atmosphere> make_atmosphere(const AtmosphereConfig& config);
std::shared_ptr<const Gravity> make_gravity(const GravityConfig& config, const EarthConstants& earth);
Environment make_environment(const Mission& mission);
/// Gravitational parameter for Keplerian elements and apogee/perigee triggers [m^3/s^2]:
/// g0 R^2 for inverse_square gravity (e.g. Curtis), the Earth's mu otherwise.
double keplerian_mu(const Mission& mission);
std::shared_ptr<const Aerodynamics> make_aerodynamics(const AerodynamicsConfig& config);
Vehicle make_vehicle(const VehicleConfig& config);

/// Context a steering law is instantiated in when its phase begins.
struct SteeringStart {
  double t_s = 0.0;
  double gamma_rad = 0.0;           ///< flight-path angle as the phase begins (after any kick)
  const SteeringCallback* external = nullptr;
};
std::unique_ptr<Steering> make_steering(const SteeringConfig& config, const SteeringStart& start);

}  // namespace mslv
