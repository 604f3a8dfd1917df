#pragma once
/// Numeric mission fields named by key path (DESIGN 8): the one way to name an input for free
/// parameters, targets, sensitivities, sweeps and dispersions. Paths are the mission file's keys
/// with 1-based array indices, as error messages print them: `launch.azimuth_deg`,
/// `vehicle.stage[2].propellant_mass_kg`, `flight.phase[2].steering.gamma_end_deg`,
/// `flight.phase[4].end.duration_s`, `flight.jettison[1].when.heat_flux_below_W_m2`.

#include <string>
#include <vector>

#include "mslv/simulation/mission.hpp"

namespace mslv {

/// One numeric field of a Mission.
struct MissionParameter {
  std::string path;              ///< key path, e.g. "vehicle.stage[2].propellant_mass_kg"
  std::string unit;              ///< unit of the path's value: "deg", "kg", "m", "s", "-", ...
  double value = 0.0;            ///< current value, in `unit`
  double per_unit = 1.0;         ///< d(stored field)/d(value): pi/180 for degrees (stored in radians), else 1
  bool differentiable = false;   ///< sensitivities with respect to it are available
  const double* field = nullptr; ///< the stored field, inside the Mission it was found in
};

/// Every numeric field of `mission` with its current value, in file order.
std::vector<MissionParameter> mission_parameters(const Mission& mission);
/// The field at `path`. Throws ConfigError (key = the path) for an unknown or non-numeric path,
/// naming the nearest valid path.
MissionParameter find_parameter(const Mission& mission, const std::string& path);
/// Value at `path` in the path's unit.
double get_parameter(const Mission& mission, const std::string& path);
/// Sets the field at `path` to `value` (in the path's unit; non-finite values are refused).
/// The mission is validated when a Simulation is built from it.
void set_parameter(Mission& mission, const std::string& path, double value);
/// Sets the fields at `paths` to `values[k]` in one walk over the mission (what a batch run
/// does: cheaper than one set_parameter per path). Throws as set_parameter.
void set_parameters(Mission& mission, const std::vector<std::string>& paths, const double* values);

}  // namespace mslv
