#pragma once
/// Aerodynamic heating indicators (docs/theory.md 5.4): the flow regime by the Knudsen number,
/// the rarefied-flow (free-molecular) heat flux and the continuum stagnation-point heat flux of
/// Sutton and Graves.

#include <cmath>
#include <limits>

#include "mslv/core/constants.hpp"
#include "mslv/environment/atmosphere.hpp"

namespace mslv {

constexpr double kAirCollisionDiameter_m = 3.65e-10;   ///< US76's effective collision diameter of air
constexpr double kBoltzmann_JpK = 1.380622e-23;        ///< US76's Boltzmann constant
constexpr double kSuttonGravesAir = 1.7415e-4;         ///< Sutton-Graves constant for air [kg^0.5/m]
/// Knudsen number at and above which the flow is rarefied (slip, transition, free molecular) and
/// the free-molecular flux is the heat-flux measure; below it, the continuum estimate.
constexpr double kRarefiedKnudsen = 0.01;

/// Mean free path of air [m]: k T / (sqrt(2) pi sigma^2 p) (US76 eq. 19 with n = p / (k T)).
inline double mean_free_path_m(const AtmosphereSample& air) {
  if (!(air.pressure_Pa > 0.0)) return std::numeric_limits<double>::infinity();
  return kBoltzmann_JpK * air.temperature_K /
         (std::sqrt(2.0) * kPi * kAirCollisionDiameter_m * kAirCollisionDiameter_m * air.pressure_Pa);
}

/// Knudsen number of a body of characteristic length `length_m` [-].
inline double knudsen_number(const AtmosphereSample& air, double length_m) {
  return mean_free_path_m(air) / length_m;
}

/// Free-molecular heat flux rho |V|^3 / 2 [W/m^2]: the whole kinetic-energy flux of the oncoming
/// air, exact for full accommodation in free-molecular flow and an upper bound in the transition
/// regime (the launcher manuals' "free-molecular aerothermal flux" for fairing jettison).
inline double free_molecular_heat_flux_Wpm2(double density_kgpm3, double speed_mps) {
  const double v = std::abs(speed_mps);
  return 0.5 * density_kgpm3 * v * v * v;
}

/// Convective heat flux at a stagnation point of nose radius `nose_radius_m` in continuum flow,
/// Sutton and Graves (1971): k sqrt(rho / R_n) |V|^3 [W/m^2].
inline double stagnation_heat_flux_Wpm2(double density_kgpm3, double speed_mps, double nose_radius_m) {
  const double v = std::abs(speed_mps);
  return kSuttonGravesAir * std::sqrt(density_kgpm3 / nose_radius_m) * v * v * v;
}

/// Characteristic length of a body of reference area S: the diameter of a disc of that area [m].
inline double reference_length_m(double reference_area_m2) { return std::sqrt(4.0 * reference_area_m2 / kPi); }

}  // namespace mslv
