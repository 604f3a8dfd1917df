#pragma once
/// A command a host sets at its ticks and the vehicle holds in between (zero-order hold): the
/// steering law "sampled" (docs/testbed.md). The executive stops the integrator at every
/// advance_to() target while such a phase flies and restarts it cleanly when the command changes,
/// so no integration step meets the jump blind.

#include <cmath>
#include <string>

#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/guidance/attitude_table.hpp"
#include "mslv/guidance/steering.hpp"

namespace mslv {

struct SampledCommand {
  enum class Kind {
    kAngles,    ///< alpha_rad, beta_rad: the thrust axis against the Earth-relative velocity (section 2)
    kAttitude,  ///< pitch_rad, yaw_rad: the thrust axis in the local horizontal frame
  };
  Kind kind = Kind::kAngles;
  double alpha_rad = 0.0, beta_rad = 0.0;
  double pitch_rad = 0.0;  ///< elevation above the local horizontal (the ellipsoid's on WGS-84)
  double yaw_rad = 0.0;    ///< azimuth from north towards east
  double throttle = 1.0;   ///< 0..1, as a steering law's throttle (the phase's own limits still apply)

  /// The same command flown: kind, throttle and the two angles the kind uses.
  bool operator==(const SampledCommand& o) const {
    if (kind != o.kind || throttle != o.throttle) return false;
    return kind == Kind::kAngles ? alpha_rad == o.alpha_rad && beta_rad == o.beta_rad
                                 : pitch_rad == o.pitch_rad && yaw_rad == o.yaw_rad;
  }
  bool operator!=(const SampledCommand& o) const { return !(*this == o); }

  /// Throws ConfigError (key "command") for a value out of range, naming it.
  void check() const {
    auto bad = [](const char* what, double v, const char* allowed) {
      throw ConfigError("set_command: " + std::string(what) + " = " + std::to_string(v) + "; it must be " + allowed, "",
                        "command");
    };
    if (!(throttle >= 0.0 && throttle <= 1.0)) bad("throttle", throttle, "between 0 and 1");
    if (!(std::abs(alpha_rad) <= kPi)) bad("alpha_rad", alpha_rad, "finite, |alpha| <= pi");
    if (!(std::abs(beta_rad) <= kPi)) bad("beta_rad", beta_rad, "finite, |beta| <= pi");
    if (!(std::abs(pitch_rad) <= 0.5 * kPi)) bad("pitch_rad", pitch_rad, "finite, |pitch| <= pi/2");
    if (!std::isfinite(yaw_rad)) bad("yaw_rad", yaw_rad, "finite");
  }
};

/// Flies the command the executive holds (it outlives the law).
class SampledSteering final : public Steering {
 public:
  explicit SampledSteering(const SampledCommand* held) : held_(held) {}
  SteeringCommand command(const SteeringInput& in) const override {
    const SampledCommand& h = *held_;
    SteeringCommand c = h.kind == SampledCommand::Kind::kAttitude ? attitude_command(h.pitch_rad, h.yaw_rad, in)
                                                                   : SteeringCommand{};
    if (h.kind == SampledCommand::Kind::kAngles) {
      c.alpha_rad = h.alpha_rad;
      c.beta_rad = h.beta_rad;
    }
    c.throttle = h.throttle;
    return c;
  }

 private:
  const SampledCommand* held_;
};

}  // namespace mslv
