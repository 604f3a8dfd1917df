#pragma once
/// The vehicle: a stack of stages, a payload and items jettisoned in flight.

#include <memory>
#include <string>
#include <vector>

#include "mslv/vehicle/aerodynamics.hpp"
#include "mslv/vehicle/propulsion.hpp"

namespace mslv {

/// One stage. Its reference area and aerodynamics apply while it is the lowest stage.
/// T is double, or AutoDiff for a sensitivity run (derivatives with respect to free parameters).
template <class T>
struct StageT {
  std::string name;
  T inert_mass_kg = 0.0;               ///< structure, dropped at separation (with any residual)
  T propellant_mass_kg = 0.0;
  T reference_area_m2 = 0.0;           ///< S for q S C_D while this stage is the lowest
  EngineT<T> engine;
  std::shared_ptr<const Aerodynamics> aerodynamics;
  T cd_scale = 1.0;                    ///< multiplies the aerodynamics' C_D (a dispersion of the drag)
};

/// A mass carried until a jettison event (fairing, interstage, adapter).
template <class T>
struct JettisonItemT {
  std::string name;
  T mass_kg = 0.0;
};

template <class T>
struct VehicleT {
  std::vector<StageT<T>> stages;       ///< bottom (first to burn) to top
  T payload_mass_kg = 0.0;
  std::vector<JettisonItemT<T>> jettison_items;

  /// Lift-off mass [kg]: all stages with propellant, payload and jettison items.
  T liftoff_mass_kg() const {
    T m = payload_mass_kg;
    for (const auto& s : stages) m += s.inert_mass_kg + s.propellant_mass_kg;
    for (const auto& j : jettison_items) m += j.mass_kg;
    return m;
  }
};

using Stage = StageT<double>;
using JettisonItem = JettisonItemT<double>;
using Vehicle = VehicleT<double>;

}  // namespace mslv
