#pragma once
/// Builds the physical models a Mission's configuration names.

#include <memory>
#include <vector>

#include "mslv/environment/environment.hpp"
#include "mslv/guidance/external_steering.hpp"
#include "mslv/guidance/sampled_command.hpp"
#include "mslv/simulation/mission.hpp"
#include "mslv/vehicle/vehicle.hpp"

namespace mslv {

std::shared_ptr<const Atmosphere> make_atmosphere(const AtmosphereConfig& config);
std::shared_ptr<const Gravity> make_gravity(const GravityConfig& config, const EarthConstants& earth);
/// The wind of `config`, or nullptr for calm air. Throws ConfigError for bad turbulence settings.
std::shared_ptr<const Wind> make_wind(const WindConfig& config);
Environment make_environment(const Mission& mission);
/// Gravitational parameter for Keplerian elements and apogee/perigee triggers [m^3/s^2]:
/// g0 R^2 for inverse_square gravity (e.g. Curtis), the Earth's mu otherwise.
double keplerian_mu(const Mission& mission);
std::shared_ptr<const Aerodynamics> make_aerodynamics(const AerodynamicsConfig& config);

/// The free parameters of a sensitivity run as the model builders see them: the address of
/// each configuration number that is free, its derivative direction and d(number)/d(parameter)
/// (the unit conversion: a parameter given in degrees moves a field in radians by pi/180).
struct ParameterSeeds {
  struct Seed {
    const double* field = nullptr;
    int index = 0;
    double per_unit = 1.0;
  };
  std::vector<Seed> seeds;
  int count = 0;  ///< number of derivative directions
  /// `field` as an AutoDiff: seeded in its direction if it is free, a constant otherwise.
  AutoDiff operator()(const double& field) const {
    AutoDiff a(field, derivative_zeros(count));
    for (const Seed& s : seeds)
      if (s.field == &field) a.derivatives()(s.index) += s.per_unit;
    return a;
  }
};

Vehicle make_vehicle(const VehicleConfig& config);
/// The vehicle with AutoDiff numbers: free parameters carry their derivative directions.
VehicleT<AutoDiff> make_vehicle(const VehicleConfig& config, const ParameterSeeds& seeds);

/// Context a steering law is instantiated in when its phase begins.
template <class T>
struct SteeringStartT {
  T t_s = 0.0;
  T gamma_rad = 0.0;                ///< flight-path angle as the phase begins (after any kick)
  const SteeringCallback* external = nullptr;
  const SampledCommand* sampled = nullptr;  ///< the host's held command (law "sampled")
  int branch = -1;                  ///< piece of a gamma(mu) program in force (see GammaProgramT)
};
using SteeringStart = SteeringStartT<double>;
std::unique_ptr<Steering> make_steering(const SteeringConfig& config, const SteeringStart& start);
/// The law with AutoDiff numbers. Throws ConfigError for an external law (a host callback
/// cannot be differentiated).
std::unique_ptr<SteeringT<AutoDiff>> make_steering(const SteeringConfig& config, const SteeringStartT<AutoDiff>& start,
                                                   const ParameterSeeds& seeds);

}  // namespace mslv
