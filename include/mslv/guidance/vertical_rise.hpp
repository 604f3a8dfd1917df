#pragma once
/// Vertical rise (DESIGN 4.4): gamma and heading held, zero angle of attack.

#include "mslv/guidance/steering.hpp"

namespace mslv {

template <class T>
class VerticalRiseT final : public SteeringT<T> {
 public:
  SteeringCommandT<T> command(const SteeringInputT<T>&) const override {
    SteeringCommandT<T> c;
    c.mode = SteeringMode::kHold;
    return c;
  }
};
using VerticalRise = VerticalRiseT<double>;

}  // namespace mslv
