#pragma once
/// The vehicle: a stack of stages, a payload and items jettisoned in flight.

#include <memory>
#include <string>
#include <vector>

#include "mslv/vehicle/aerodynamics.hpp"
#include "mslv/vehicle/propulsion.hpp"

namespace mslv {

/// One stage. Its reference area and aerodynamics apply while it is the lowest stage.
struct Stage {
  std::string name;
  double inert_mass_kg = 0.0;          ///< structure, dropped at separation (with any residual)
  double propellant_mass_kg = 0.0;
  double reference_area_m2 = 0.0;      ///< S for q S C_D while this stage is the lowest
  Engine engine;
  std::shared_ptr<const Aerodynamics> aerodynamics;
};

/// A mass carried until a jettison event (fairing, interstage, adapter).
struct JettisonItem {
  std::string name;
  double mass_kg = 0.0;
};

struct Vehicle {
  std::vector<Stage> stages;           ///< bottom (first to burn) to top
  double payload_mass_kg = 0.0;
  std::vector<JettisonItem> jettison_items;

  /// Lift-off mass [kg]: all stages with propellant, payload and jettison items.
  double liftoff_mass_kg() const {
    double m = payload_mass_kg;
    for (const auto& s : stages) m += s.inert_mass_kg + s.propellant_mass_kg;
    for (const auto& j : jettison_items) m += j.mass_kg;
    return m;
  }
};

}  // namespace mslv
