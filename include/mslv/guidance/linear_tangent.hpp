#pragma once
/// Linear- and bilinear-tangent steering: the optimal-control law of a vacuum burn.

#include <cmath>

#include "mslv/guidance/steering.hpp"

namespace mslv {

/// The thrust axis stays in the vertical plane of the velocity with its pitch above the local
/// horizontal given by tan(theta) = (tan(theta_0) + a tau) / (1 + b tau), tau the time since
/// the phase began: b = 0 is the linear-tangent law (optimal for a flat Earth in uniform
/// gravity), b != 0 the bilinear-tangent law (its spherical-Earth extension). The angle of
/// attack flown is alpha = theta - gamma.
template <class T>
class LinearTangentT final : public SteeringT<T> {
 public:
  /// `start_s`: time the phase began; pitch_start_rad in (-90, 90) deg; a, b [1/s].
  LinearTangentT(const T& start_s, const T& pitch_start_rad, const T& a_per_s, const T& b_per_s)
      : start_(start_s), tan0_(tan_of(pitch_start_rad)), a_(a_per_s), b_(b_per_s) {}
  /// Pitch of the thrust axis above the local horizontal at mission time t [rad].
  T pitch(const T& t_s) const {
    using std::atan2;
    const T tau = t_s - start_;
    return atan2(T(tan0_ + a_ * tau), T(1.0 + b_ * tau));
  }
  SteeringCommandT<T> command(const SteeringInputT<T>& in) const override {
    SteeringCommandT<T> c;
    c.alpha_rad = pitch(in.t_s) - in.gamma_rad;
    return c;
  }

 private:
  static T tan_of(const T& x) {
    using std::tan;
    return tan(x);
  }
  T start_, tan0_, a_, b_;
};
using LinearTangent = LinearTangentT<double>;

}  // namespace mslv
