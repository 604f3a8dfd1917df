#pragma once
/// Steering interface: what a law sees and what it commands.

namespace mslv {

/// The state and flight conditions a steering law may use. Angles in radians, SI otherwise.
struct SteeringInput {
  double t_s = 0.0;              ///< mission elapsed time
  double phase_time_s = 0.0;     ///< time since the current phase began
  double r_m = 0.0, lon_rad = 0.0, lat_rad = 0.0;
  double alt_m = 0.0;
  double speed_mps = 0.0;        ///< Earth-relative speed V
  double gamma_rad = 0.0;        ///< flight-path angle
  double chi_rad = 0.0;          ///< heading
  double mass_kg = 0.0;
  double mass_fraction = 0.0;    ///< mu = 1 - m / m_0i of the burning stage
  double mass_fraction_rate_ps = 0.0;  ///< dmu/dt = mdot / m_0i
  double mach = 0.0;
  double q_Pa = 0.0;
  double thrust_N = 0.0;         ///< thrust at full throttle
};

/// What the law asks for.
struct SteeringCommand {
  enum class Mode {
    kAttitude,        ///< fly alpha, beta as given
    kFlightPathRate,  ///< realise d(gamma)/dt = gamma_rate_radps; alpha is solved by the dynamics
    kHold             ///< vertical rise: gamma and chi frozen, alpha = beta = 0
  };
  Mode mode = Mode::kAttitude;
  double alpha_rad = 0.0;        ///< angle of attack, positive turning the velocity up
  double beta_rad = 0.0;         ///< sideslip/yaw angle, positive towards increasing heading
  double throttle = 1.0;         ///< scales vacuum thrust and mass flow, in [0, 1]
  double gamma_rate_radps = 0.0; ///< for kFlightPathRate
  double alpha_max_rad = 0.0;    ///< for kFlightPathRate: |alpha| limit (0 = none)
};

/// A steering law. Instances are immutable while they fly (built at the start of their phase)
/// and thread-safe.
class Steering {
 public:
  virtual ~Steering() = default;
  virtual SteeringCommand command(const SteeringInput& in) const = 0;
};

}  // namespace mslv
