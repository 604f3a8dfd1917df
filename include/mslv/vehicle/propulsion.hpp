#pragma once
/// Rocket motor: vacuum thrust (constant or a curve), back-pressure loss, mass flow.

#include <algorithm>

#include "mslv/core/interpolation.hpp"

namespace mslv {

/// One stage's motor (paper eqs. 6a-6c, 8).
/// T(h) = max(0, T_vac(t) - eps_n A_e p_a(h)); mdot = T_vac(t) / (Isp_vac g0).
struct Engine {
  double isp_vac_s = 0.0;              ///< vacuum specific impulse [s]
  double nozzle_exit_area_m2 = 0.0;    ///< A_e [m^2]
  double exit_area_factor = 1.0;       ///< eps_n, nozzle exit-area uncertainty factor [-]
  Table1D thrust_vac_N;                ///< T_vac against burn time [s]; one knot = constant

  /// Vacuum thrust `burn_time_s` after ignition [N] (held at the curve's last value after it).
  double thrust_vac(double burn_time_s) const { return thrust_vac_N(burn_time_s); }
  /// Thrust at ambient pressure `p_a` [N], never negative.
  double thrust(double thrust_vac_N_now, double ambient_pressure_Pa) const {
    return std::max(0.0, thrust_vac_N_now - exit_area_factor * nozzle_exit_area_m2 * ambient_pressure_Pa);
  }
  /// Propellant mass flow for a vacuum thrust [kg/s].
  double mass_flow(double thrust_vac_N_now, double g0_mps2) const {
    return thrust_vac_N_now / (isp_vac_s * g0_mps2);
  }
};

}  // namespace mslv
