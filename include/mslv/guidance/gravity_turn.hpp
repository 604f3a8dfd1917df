#pragma once
/// Gravity turn: zero angle of attack and sideslip; gravity bends the path.

#include "mslv/guidance/steering.hpp"

namespace mslv {

template <class T>
class GravityTurnT final : public SteeringT<T> {
 public:
  SteeringCommandT<T> command(const SteeringInputT<T>&) const override { return {}; }
};
using GravityTurn = GravityTurnT<double>;

}  // namespace mslv
