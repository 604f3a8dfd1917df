#pragma once
/// Gravity turn: zero angle of attack and sideslip; gravity bends the path.

#include "mslv/guidance/steering.hpp"

namespace mslv {

class GravityTurn final : public Steering {
 public:
  SteeringCommand command(const SteeringInput&) const override { return {}; }
};

}  // namespace mslv
