#pragma once
/// Steering interface: what a law sees and what it commands.

#include "mslv/core/autodiff.hpp"

namespace mslv {

/// The state and flight conditions a steering law may use. Angles in radians, SI otherwise.
/// T is double, or AutoDiff in a sensitivity run.
template <class T>
struct SteeringInputT {
  T t_s = 0.0;                   ///< mission elapsed time
  T phase_time_s = 0.0;          ///< time since the current phase began
  T r_m = 0.0, lon_rad = 0.0, lat_rad = 0.0;
  /// Geodetic minus geocentric latitude [rad] (0 on a sphere): the local vertical of the
  /// ellipsoid is the geocentric one tilted north by this angle.
  T vertical_tilt_rad = 0.0;
  T alt_m = 0.0;
  T speed_mps = 0.0;             ///< Earth-relative speed V
  T gamma_rad = 0.0;             ///< flight-path angle
  T chi_rad = 0.0;               ///< heading
  T mass_kg = 0.0;
  T mass_fraction = 0.0;         ///< mu = 1 - m / m_0i of the burning stage
  T mass_fraction_rate_ps = 0.0; ///< dmu/dt = mdot / m_0i
  T mach = 0.0;
  T q_Pa = 0.0;
  T thrust_N = 0.0;              ///< thrust at full throttle
};
using SteeringInput = SteeringInputT<double>;

/// How a command is realised.
enum class SteeringMode {
  kAttitude,        ///< fly alpha, beta as given
  kFlightPathRate,  ///< realise d(gamma)/dt = gamma_rate_radps; alpha is solved by the dynamics
  kHold             ///< vertical rise: gamma and chi frozen, alpha = beta = 0
};

/// What the law asks for.
template <class T>
struct SteeringCommandT {
  using Mode = SteeringMode;
  Mode mode = Mode::kAttitude;
  T alpha_rad = 0.0;             ///< angle of attack, positive turning the velocity up
  T beta_rad = 0.0;              ///< sideslip/yaw angle, positive towards increasing heading
  T throttle = 1.0;              ///< scales vacuum thrust and mass flow, in [0, 1]
  T gamma_rate_radps = 0.0;      ///< for kFlightPathRate
  T alpha_max_rad = 0.0;         ///< for kFlightPathRate: |alpha| limit (0 = none)
};
using SteeringCommand = SteeringCommandT<double>;

/// A steering law. Instances are immutable while they fly (built at the start of their phase)
/// and thread-safe. Laws are templates on the scalar (double, AutoDiff): one formula for plain
/// runs and sensitivities.
template <class T>
class SteeringT {
 public:
  virtual ~SteeringT() = default;
  virtual SteeringCommandT<T> command(const SteeringInputT<T>& in) const = 0;
};
using Steering = SteeringT<double>;

}  // namespace mslv
