#pragma once
/// Vertical rise (DESIGN 4.4): gamma and heading held, zero angle of attack.

#include "mslv/guidance/steering.hpp"

namespace mslv {

class VerticalRise final : public Steering {
 public:
  SteeringCommand command(const SteeringInput&) const override {
    SteeringCommand c;
    c.mode = SteeringCommand::Mode::kHold;
    return c;
  }
};

}  // namespace mslv
