#pragma once
/// Gravity, centrifugal and Coriolis terms of the flight-path equations (DESIGN 4.2).
/// Shared by the equations of motion and by the steering solver that inverts the gamma equation.

#include <cmath>

namespace mslv {

/// Non-thrust, non-aerodynamic accelerations in the velocity frame [m/s^2]:
/// dV/dt = F_V/m + along, V dgamma/dt = F_N/m + normal, V cos(gamma) dchi/dt = F_S/m + side.
struct RotatingFrameTerms {
  double along = 0.0, normal = 0.0, side = 0.0;
};

/// Evaluates the terms for r [m], lat [rad], V [m/s], gamma, chi [rad], gravity g_r (towards
/// the centre) and g_N (north) [m/s^2], Earth rotation omega [rad/s].
inline RotatingFrameTerms rotating_frame_terms(double r, double lat, double v, double gamma,
                                               double chi, double g_r, double g_n, double omega) {
  const double sg = std::sin(gamma), cg = std::cos(gamma);
  const double sc = std::sin(chi), cc = std::cos(chi);
  const double sl = std::sin(lat), cl = std::cos(lat);
  const double w2r = omega * omega * r;
  RotatingFrameTerms t;
  t.along = -g_r * sg + g_n * cg * cc + w2r * cl * (sg * cl - cg * sl * cc);
  t.normal = -g_r * cg - g_n * sg * cc + (v * v / r) * cg + 2.0 * omega * v * cl * sc +
             w2r * cl * (cg * cl + sg * sl * cc);
  t.side = -g_n * sc + (v * v / r) * cg * cg * sc * std::tan(lat) -
           2.0 * omega * v * (sg * cl * cc - cg * sl) + w2r * sl * cl * sc;
  return t;
}

}  // namespace mslv
