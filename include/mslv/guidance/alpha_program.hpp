#pragma once
/// Subsonic-turn angle-of-attack program alpha(t).

#include <cmath>

#include "mslv/guidance/steering.hpp"

namespace mslv {

/// alpha = -4 alpha_m z (1 - z), z = exp(-a (t - t1)) for t >= t1, else 0. |alpha| peaks at
/// alpha_m at t1 + ln 2 / a and decays to zero; the negative sign turns the velocity down.
class AlphaProgram final : public Steering {
 public:
  AlphaProgram(double alpha_m_rad, double a_ps, double t1_s) : alpha_m_(alpha_m_rad), a_(a_ps), t1_(t1_s) {}
  double alpha(double t_s) const {
    if (t_s < t1_) return 0.0;
    const double z = std::exp(-a_ * (t_s - t1_));
    return -4.0 * alpha_m_ * z * (1.0 - z);
  }
  SteeringCommand command(const SteeringInput& in) const override {
    SteeringCommand c;
    c.alpha_rad = alpha(in.t_s);
    return c;
  }

 private:
  double alpha_m_, a_, t1_;
};

}  // namespace mslv
