#pragma once
/// Subsonic-turn angle-of-attack program alpha(t).

#include <cmath>

#include "mslv/guidance/steering.hpp"

namespace mslv {

/// alpha = -4 alpha_m z (1 - z), z = exp(-a (t - t1)) for t >= t1, else 0. |alpha| peaks at
/// alpha_m at t1 + ln 2 / a and decays to zero; the negative sign turns the velocity down.
template <class T>
class AlphaProgramT final : public SteeringT<T> {
 public:
  AlphaProgramT(const T& alpha_m_rad, const T& a_ps, const T& t1_s) : alpha_m_(alpha_m_rad), a_(a_ps), t1_(t1_s) {}
  T alpha(const T& t_s) const {
    using std::exp;
    if (t_s < t1_) return T(0.0);
    const T z = exp(-a_ * (t_s - t1_));
    return -4.0 * alpha_m_ * z * (1.0 - z);
  }
  SteeringCommandT<T> command(const SteeringInputT<T>& in) const override {
    SteeringCommandT<T> c;
    c.alpha_rad = alpha(in.t_s);
    return c;
  }

 private:
  T alpha_m_, a_, t1_;
};
using AlphaProgram = AlphaProgramT<double>;

}  // namespace mslv
