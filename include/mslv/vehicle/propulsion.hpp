#pragma once
/// Rocket motor: vacuum thrust (constant or a curve), back-pressure loss, mass flow.

#include <algorithm>

#include "mslv/core/autodiff.hpp"
#include "mslv/core/interpolation.hpp"

namespace mslv {

/// One stage's motor (paper eqs. 6a-6c, 8).
/// T(h) = max(0, T_vac(t) - eps_n A_e p_a(h)); mdot = T_vac(t) / (Isp_vac g0).
/// T is double, or AutoDiff when the motor's numbers are free parameters of a sensitivity run.
template <class T>
struct EngineT {
  T isp_vac_s = 0.0;                   ///< vacuum specific impulse [s]
  T nozzle_exit_area_m2 = 0.0;         ///< A_e [m^2]
  T exit_area_factor = 1.0;            ///< eps_n, nozzle exit-area uncertainty factor [-]
  Table1D thrust_vac_N;                ///< T_vac against burn time [s]; one knot = constant
  /// Multiplies the curve: the stage's thrust_scale / burn_time_scale, with the derivative of a
  /// free constant thrust.
  T thrust_scale = 1.0;
  T time_scale = 1.0;                  ///< the stage's burn_time_scale: the curve runs k times slower

  /// Vacuum thrust `burn_time_s` after ignition [N] (held at the curve's last value after it).
  T thrust_vac(const T& burn_time_s) const {
    return thrust_scale * thrust_vac_N(time_scale == 1.0 ? burn_time_s : T(burn_time_s / time_scale));
  }
  /// Thrust at ambient pressure `p_a` [N], never negative.
  T thrust(const T& thrust_vac_N_now, const T& ambient_pressure_Pa) const {
    const T t = thrust_vac_N_now - exit_area_factor * nozzle_exit_area_m2 * ambient_pressure_Pa;
    return t > 0.0 ? t : T(0.0);
  }
  /// Propellant mass flow for a vacuum thrust [kg/s].
  T mass_flow(const T& thrust_vac_N_now, double g0_mps2) const {
    return thrust_vac_N_now / (isp_vac_s * g0_mps2);
  }
};
using Engine = EngineT<double>;

}  // namespace mslv
