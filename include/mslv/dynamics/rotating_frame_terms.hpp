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
/// The same from the sines and cosines of gamma, chi and lat (sg, cg, sc, cc, sl, cl), as the
/// flight conditions hold them.
template <class T>
RotatingFrameTermsT<T> rotating_frame_terms(const T& r, const T& v, const T& sg, const T& cg, const T& sc,
                                            const T& cc, const T& sl, const T& cl, const T& g_r, const T& g_n,
                                            double omega) {
  const T w2r = omega * omega * r;
  const T v2r = v * v / r;
  RotatingFrameTermsT<T> t;
  t.along = -g_r * sg + g_n * cg * cc + w2r * cl * (sg * cl - cg * sl * cc);
  t.normal = -g_r * cg - g_n * sg * cc + v2r * cg + 2.0 * omega * v * cl * sc + w2r * cl * (cg * cl + sg * sl * cc);
  t.side = -g_n * sc + v2r * cg * cg * sc * (sl / cl) - 2.0 * omega * v * (sg * cl * cc - cg * sl) +
           w2r * sl * cl * sc;
  return t;
}
template <class T>
RotatingFrameTermsT<T> rotating_frame_terms(const T& r, const T& lat, const T& v, const T& gamma,
                                            const T& chi, const T& g_r, const T& g_n, double omega) {
  using std::cos;
  using std::sin;
  return rotating_frame_terms<T>(r, v, sin(gamma), cos(gamma), sin(chi), cos(chi), sin(lat), cos(lat), g_r, g_n,
                                 omega);
}

}  // namespace mslv
