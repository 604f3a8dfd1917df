#pragma once
/// The sine and cosine of one angle together, for the right-hand side's angles (docs/theory.md
/// 13.4). libm's sincos costs about 100 instructions a call and the flight conditions take three
/// per evaluation (gamma, chi, latitude); this one costs about 40 and is within one unit in the
/// last place of libm's values for |x| < 64 rad (tests/cpp/test_sin_cos.cpp: about a third of the
/// results differ from libm's by one unit, none by more).
///
/// Method (Cody and Waite): x = k pi/2 + r with k the nearest integer to x 2/pi and r taken with
/// pi/2 in three parts (the first two of 33 bits, so that k times each is exact for |k| < 2^20;
/// the three together within 1e-37 of pi/2), |r| <= pi/4; then Taylor polynomials of sin r to
/// r^17 and cos r to r^18 (truncation below 1e-19), and the quadrant k mod 4. Beyond 64 rad
/// (ten turns: no angle of the state, which the equations keep in a turn or two) the reduction's
/// rounding would reach two units, so there, and for non-finite x, std::sin and std::cos.

#include <cmath>

#include "mslv/core/autodiff.hpp"

namespace mslv {

inline void sin_cos(double x, double& s, double& c) {
  if (!(std::abs(x) < 64.0)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  if (std::abs(x) < 0x1p-27) {  // sin x = x and cos x = 1 to the last bit (and sin -0 = -0)
    s = x;
    c = 1.0;
    return;
  }
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kP1 = 0x1.921fb54400000p+0, kP2 = 0x1.0b4611a600000p-34, kP3 = 0x1.3198a2e037073p-69;
  constexpr double kRound = 0x1.8p52;  // adding and subtracting it rounds to the nearest integer
  const double kd = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - kd * kP1) - kd * kP2) - kd * kP3;
  const double z = r * r;
  // 1/n! with alternating signs, rounded to double.
  const double sr = r + r * z * (-1.0 / 6.0 + z * (8.333333333333333e-3 + z * (-1.984126984126984e-4 +
                    z * (2.7557319223985893e-6 + z * (-2.505210838544172e-8 + z * (1.6059043836821613e-10 +
                    z * (-7.647163731819816e-13 + z * 2.8114572543455206e-15)))))));
  const double cr = 1.0 + z * (-0.5 + z * (4.1666666666666664e-2 + z * (-1.388888888888889e-3 +
                    z * (2.48015873015873e-5 + z * (-2.755731922398589e-7 + z * (2.08767569878681e-9 +
                    z * (-1.1470745597729725e-11 + z * (4.779477332387385e-14 + z * -1.5619206968586225e-16))))))));
  switch (static_cast<long>(kd) & 3) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

/// The same for AutoDiff numbers (their own sin and cos).
inline void sin_cos(const AutoDiff& x, AutoDiff& s, AutoDiff& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

}  // namespace mslv
