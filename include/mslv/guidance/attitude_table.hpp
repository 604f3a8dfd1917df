#pragma once
/// Thrust-axis attitude (pitch and yaw in the local horizontal frame) tabulated against time.

#include <algorithm>
#include <cmath>

#include "mslv/core/interpolation.hpp"
#include "mslv/guidance/steering.hpp"

namespace mslv {

/// Pitch theta(t) above the local horizontal (the ellipsoid's, on a WGS-84 Earth) and yaw psi(t)
/// (azimuth from north) of the thrust axis, linear in time, held at the ends. alpha and beta follow from projecting the axis
/// u = (cos th cos psi, cos th sin psi, sin th) [north, east, up] on the velocity frame:
/// sin(alpha) = u . e_N, tan(beta) = (u . e_S) / (u . e_V).
template <class T>
class AttitudeTableT final : public SteeringT<T> {
 public:
  /// `yaw_rad` empty: the axis stays in the plane of the velocity (beta = 0).
  AttitudeTableT(Table1D pitch_rad, Table1D yaw_rad) : pitch_(std::move(pitch_rad)), yaw_(std::move(yaw_rad)) {}

  SteeringCommandT<T> command(const SteeringInputT<T>& in) const override {
    using std::asin;
    using std::atan2;
    using std::cos;
    using std::sin;
    const T th = pitch_(in.t_s);
    const T psi = yaw_.empty() ? in.chi_rad : yaw_(in.t_s);
    T un = cos(th) * cos(psi), ue = cos(th) * sin(psi), uu = sin(th);
    if (value_of(in.vertical_tilt_rad) != 0.0) {  // pitch and yaw in the ellipsoid's local frame
      const T st = sin(in.vertical_tilt_rad), ct = cos(in.vertical_tilt_rad);
      const T n_d = un;
      un = n_d * ct + uu * st;
      uu = uu * ct - n_d * st;
    }
    const T sg = sin(in.gamma_rad), cg = cos(in.gamma_rad);
    const T sc = sin(in.chi_rad), cc = cos(in.chi_rad);
    const T along_v = un * cg * cc + ue * cg * sc + uu * sg;
    const T along_n = -un * sg * cc - ue * sg * sc + uu * cg;
    const T along_s = -un * sc + ue * cc;
    SteeringCommandT<T> c;
    c.alpha_rad = asin(along_n > 1.0 ? T(1.0) : along_n < -1.0 ? T(-1.0) : along_n);
    c.beta_rad = atan2(along_s, along_v);
    return c;
  }

 private:
  Table1D pitch_, yaw_;
};
using AttitudeTable = AttitudeTableT<double>;

}  // namespace mslv
