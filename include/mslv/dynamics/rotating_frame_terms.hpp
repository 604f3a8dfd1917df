#pragma once
/// Gravity, centrifugal and Coriolis terms of the flight-path equations (DESIGN 4.2).
/// Shared by the equations of motion and by the steering solver that inverts the gamma equation.

#include <cmath>

#include "mslv/core/autodiff.hpp"

namespace mslv {

/// Non-thrust, non-aerodynamic accelerations in the velocity frame [m/s^2]:
/// dV/dt = F_V/m + along, V dgamma/dt = F_N/m + normal, V cos(gamma) dchi/dt = F_S/m + side.
template <class T>
struct RotatingFrameTermsT {
  T along = 0.0, normal = 0.0, side = 0.0;
};
using RotatingFrameTerms = RotatingFrameTermsT<double>;

/// Evaluates the terms for r [m], lat [rad], V [m/s], gamma, chi [rad], gravity g_r (towards
/// the centre) and g_N (north) [m/s^2], Earth rotation omega [rad/s].
/// T is double or AutoDiff.
template <class T>
RotatingFrameTermsT<T> rotating_frame_terms(const T& r, const T& lat, const T& v, const T& gamma,
                                            const T& chi, const T& g_r, const T& g_n, double omega) {
  using std::cos;
  using std::sin;
  using std::tan;
  const T sg = sin(gamma), cg = cos(gamma);
  const T sc = sin(chi), cc = cos(chi);
  const T sl = sin(lat), cl = cos(lat);
  const T w2r = omega * omega * r;
  RotatingFrameTermsT<T> t;
  t.along = -g_r * sg + g_n * cg * cc + w2r * cl * (sg * cl - cg * sl * cc);
  t.normal = -g_r * cg - g_n * sg * cc + (v * v / r) * cg + 2.0 * omega * v * cl * sc +
             w2r * cl * (cg * cl + sg * sl * cc);
  t.side = -g_n * sc + (v * v / r) * cg * cg * sc * tan(lat) -
           2.0 * omega * v * (sg * cl * cc - cg * sl) + w2r * sl * cl * sc;
  return t;
}

}  // namespace mslv
