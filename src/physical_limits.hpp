#pragma once
// The physical ranges a mission's values must lie in, in one place: validate() checks them on
// every mission, and the loader checks the ones that come from tables per row (so that the
// message names the table's line) and the diameters it turns into areas. Generous for any launch
// vehicle (and planet) that can be flown; tight enough that nothing inside the models overflows.
// docs/mission-format.md and docs/reliability.md list them.

namespace mslv::limits {

constexpr double kMaxMass_kg = 1e7;          // 10 000 t (Saturn V: 2 900 t)
constexpr double kMaxThrust_N = 1e9;         // 30 x Saturn V
constexpr double kMaxArea_m2 = 1e3;          // a 35 m diameter
constexpr double kMaxDiameter_m = 35.0;      // pi d^2 / 4 stays within kMaxArea_m2
constexpr double kMaxIsp_s = 1e4;            // electric propulsion
constexpr double kMaxAcceleration_g = 1e3;   // at burn-out, on any stage
constexpr double kMinFinalMass_kg = 1e-3;
constexpr double kMaxDragCoefficient = 100.0;
constexpr double kMaxLiftSlope_per_rad = 100.0;  // |dC_L/dalpha|
// Atmosphere tables (per row).
constexpr double kMinTableAltitude_m = -1e6, kMaxTableAltitude_m = 1e9;
constexpr double kMaxDensity_kgpm3 = 1e3;
constexpr double kMaxPressure_Pa = 1e8;
constexpr double kMaxTemperature_K = 1e5;

}  // namespace mslv::limits
