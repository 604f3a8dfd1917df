#pragma once
/// Thrust-axis attitude (pitch and yaw in the local horizontal frame) tabulated against time.

#include <algorithm>
#include <cmath>

#include "mslv/core/interpolation.hpp"
#include "mslv/guidance/steering.hpp"

namespace mslv {

/// Pitch theta(t) above the local horizontal and yaw psi(t) (azimuth from north) of the thrust
/// axis, linear in time, held at the ends. alpha and beta follow from projecting the axis
/// u = (cos th cos psi, cos th sin psi, sin th) [north, east, up] on the velocity frame:
/// sin(alpha) = u . e_N, tan(beta) = (u . e_S) / (u . e_V).
class AttitudeTable final : public Steering {
 public:
  /// `yaw_rad` empty: the axis stays in the plane of the velocity (beta = 0).
  AttitudeTable(Table1D pitch_rad, Table1D yaw_rad) : pitch_(std::move(pitch_rad)), yaw_(std::move(yaw_rad)) {}

  SteeringCommand command(const SteeringInput& in) const override {
    const double th = pitch_(in.t_s);
    const double psi = yaw_.empty() ? in.chi_rad : yaw_(in.t_s);
    const double un = std::cos(th) * std::cos(psi), ue = std::cos(th) * std::sin(psi), uu = std::sin(th);
    const double sg = std::sin(in.gamma_rad), cg = std::cos(in.gamma_rad);
    const double sc = std::sin(in.chi_rad), cc = std::cos(in.chi_rad);
    const double along_v = un * cg * cc + ue * cg * sc + uu * sg;
    const double along_n = -un * sg * cc - ue * sg * sc + uu * cg;
    const double along_s = -un * sc + ue * cc;
    SteeringCommand c;
    c.alpha_rad = std::asin(std::clamp(along_n, -1.0, 1.0));
    c.beta_rad = std::atan2(along_s, along_v);
    return c;
  }

 private:
  Table1D pitch_, yaw_;
};

}  // namespace mslv
