#pragma once
/// Steering supplied by the host (a testbed's guidance in the loop).

#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/guidance/steering.hpp"

namespace mslv {

/// Called from the right-hand side, possibly many times per step and at trial states: it must be
/// a pure function of its input (no side effects that change its answers), and thread-safe if the
/// simulation runs on another thread. An exception it throws ends the run: it propagates out of
/// run() / advance_to() unchanged (with CVODES, rethrown after CVode returns).
using SteeringCallback = std::function<SteeringCommand(const SteeringInput&)>;

class ExternalSteering final : public Steering {
 public:
  explicit ExternalSteering(SteeringCallback cb) : cb_(std::move(cb)) {}
  /// The callback's command, checked: finite angles (|alpha|, |beta| <= pi), throttle in [0, 1].
  /// Anything else throws ConfigError (key "steering") naming the value and the time.
  SteeringCommand command(const SteeringInput& in) const override {
    SteeringCommand c = cb_(in);
    check(c, in.t_s);
    return c;
  }
  static void check(const SteeringCommand& c, double t_s) {
    auto bad = [&](const char* what, double v, const char* allowed) {
      throw ConfigError("the steering callback returned " + std::string(what) + " = " + std::to_string(v) + " at t = " +
                            std::to_string(t_s) + " s; it must be " + allowed,
                        "", "steering");
    };
    if (!(c.throttle >= 0.0 && c.throttle <= 1.0)) bad("throttle", c.throttle, "between 0 and 1");
    if (!(std::abs(c.alpha_rad) <= kPi)) bad("alpha_rad", c.alpha_rad, "finite, |alpha| <= pi");
    if (!(std::abs(c.beta_rad) <= kPi)) bad("beta_rad", c.beta_rad, "finite, |beta| <= pi");
    if (!std::isfinite(c.gamma_rate_radps)) bad("gamma_rate_rad_s", c.gamma_rate_radps, "finite");
    if (!(c.alpha_max_rad >= 0.0 && c.alpha_max_rad <= kPi)) bad("alpha_max_rad", c.alpha_max_rad, "between 0 and pi");
  }

 private:
  SteeringCallback cb_;
};

}  // namespace mslv
