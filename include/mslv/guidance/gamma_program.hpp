#pragma once
/// Flight-path-angle program gamma(mu) (paper eq. 7, after He Linshu 2007).

#include "mslv/guidance/steering.hpp"

namespace mslv {

/// gamma = gamma_start for mu < mu1; gamma_end + (gamma_start - gamma_end) ((mu - mu2)/(mu1 - mu2))^2
/// for mu1 <= mu < mu2 (the turn starts at mu1 at its full rate); gamma_end for mu >= mu2. Commands the rate
/// d(gamma)/dt = dgamma/dmu * dmu/dt + (gamma_program - gamma) / tracking_time_s,
/// which the dynamics realise by solving the angle of attack; with a consistent start the
/// tracking term stays zero and the vehicle follows the program exactly.
/// The rate jumps where the turn starts (mu1) and ends (mu2). In flight the executive fixes
/// the branch (`Parameters::branch`) and restarts the integrator at each of those crossings
/// (root finding on mu), so the right-hand side never switches inside a step.
template <class T>
class GammaProgramT final : public SteeringT<T> {
 public:
  struct Parameters {
    T mu1 = 0.0, mu2 = 1.0;
    T gamma_start_rad = 0.0, gamma_end_rad = 0.0;
    T alpha_max_rad = 0.0;     ///< 0 = no limit
    T tracking_time_s = 2.0;
    /// Which piece applies: 0 before the turn, 1 turning, 2 after it; -1 chooses by mu (as a
    /// plain function of mu, e.g. for plots).
    int branch = -1;
  };
  explicit GammaProgramT(const Parameters& p) : p_(p) {}

  /// Branch that applies at mass fraction mu (the fixed one when set).
  int branch(const T& mu) const {
    if (p_.branch >= 0) return p_.branch;
    return mu < p_.mu1 ? 0 : mu >= p_.mu2 ? 2 : 1;
  }
  /// Programmed flight-path angle at mass fraction mu [rad].
  T gamma(const T& mu) const {
    switch (branch(mu)) {
      case 0: return p_.gamma_start_rad;
      case 2: return p_.gamma_end_rad;
      default: {
        const T z = (mu - p_.mu2) / (p_.mu1 - p_.mu2);
        return p_.gamma_end_rad + (p_.gamma_start_rad - p_.gamma_end_rad) * z * z;
      }
    }
  }
  /// d(gamma)/d(mu) of the program [rad].
  T slope(const T& mu) const {
    if (branch(mu) != 1) return T(0.0);  // the turn starts at mu1 with its full rate
    const T d = p_.mu1 - p_.mu2;
    return 2.0 * (p_.gamma_start_rad - p_.gamma_end_rad) * (mu - p_.mu2) / (d * d);
  }
  SteeringCommandT<T> command(const SteeringInputT<T>& in) const override {
    SteeringCommandT<T> c;
    c.mode = SteeringMode::kFlightPathRate;
    c.gamma_rate_radps = slope(in.mass_fraction) * in.mass_fraction_rate_ps +
                         (gamma(in.mass_fraction) - in.gamma_rad) / p_.tracking_time_s;
    c.alpha_max_rad = p_.alpha_max_rad;
    return c;
  }
  const Parameters& parameters() const { return p_; }

 private:
  Parameters p_;
};
using GammaProgram = GammaProgramT<double>;

}  // namespace mslv
