#pragma once
/// Thrust-axis attitude (pitch and yaw in the local horizontal frame) tabulated against time.

#include <algorithm>
#include <cmath>

#include "mslv/core/interpolation.hpp"
#include "mslv/guidance/steering.hpp"

namespace mslv {

/// alpha and beta that point the thrust axis at pitch `th` above the local horizontal (the
/// ellipsoid's on a WGS-84 Earth) and azimuth `psi` from north: the axis
/// u = (cos th cos psi, cos th sin psi, sin th) [north, east, up] projected on the velocity
/// frame, sin(alpha) = u . e_N, tan(beta) = (u . e_S) / (u . e_V).
/// `in_plane`: psi is the velocity's heading and the axis stays in its vertical plane, at the
/// elevation th' above the geocentric horizontal that is th above the ellipsoid's:
/// sin th = A sin th' + B cos th' (A = cos delta, B = cos chi sin delta, delta the tilt).
template <class T>
SteeringCommandT<T> attitude_command(const T& th, const T& psi, const SteeringInputT<T>& in, bool in_plane = false) {
  using std::asin;
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  T un = cos(th) * cos(psi), ue = cos(th) * sin(psi), uu = sin(th);
  if (in_plane && !is_exact_zero(in.vertical_tilt_rad)) {
    const T a = cos(in.vertical_tilt_rad), b = cos(psi) * sin(in.vertical_tilt_rad);
    T ratio = sin(th) / sqrt(a * a + b * b);
    if (ratio > 1.0) ratio = T(1.0);
    if (ratio < -1.0) ratio = T(-1.0);
    const T elevation = asin(ratio), offset = atan2(b, a);
    const T th_c = elevation - offset;
    un = cos(th_c) * cos(psi);
    ue = cos(th_c) * sin(psi);
    uu = sin(th_c);
  } else if (!is_exact_zero(in.vertical_tilt_rad)) {  // pitch and yaw in the ellipsoid's local frame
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

/// Pitch theta(t) and yaw psi(t) of the thrust axis (attitude_command), linear in time, held at
/// the ends.
template <class T>
class AttitudeTableT final : public SteeringT<T> {
 public:
  /// `yaw_rad` empty: the axis stays in the plane of the velocity (beta = 0).
  AttitudeTableT(Table1D pitch_rad, Table1D yaw_rad) : pitch_(std::move(pitch_rad)), yaw_(std::move(yaw_rad)) {}

  SteeringCommandT<T> command(const SteeringInputT<T>& in) const override {
    return attitude_command(T(pitch_(in.t_s)), yaw_.empty() ? in.chi_rad : T(yaw_(in.t_s)), in, yaw_.empty());
  }

 private:
  Table1D pitch_, yaw_;
};
using AttitudeTable = AttitudeTableT<double>;

}  // namespace mslv
