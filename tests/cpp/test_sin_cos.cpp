// mslv::sin_cos (core/sin_cos.hpp) against libm's sin and cos, which glibc rounds correctly in
// all but rare cases: the error in units in the last place of the libm value.
#include <cmath>
#include <limits>
#include <random>

#include "catch_compat.hpp"
#include "mslv/core/sin_cos.hpp"

using namespace mslv;

namespace {
/// |a - b| in units in the last place of b (of the smallest normal for tiny b).
double ulps(double a, double b) {
  const double unit = std::max(std::abs(std::nextafter(b, 2.0 * std::abs(b) + 1.0) - b),
                               std::numeric_limits<double>::min() * std::numeric_limits<double>::epsilon());
  return std::abs(a - b) / unit;
}
}  // namespace

TEST_CASE("sin_cos is within one unit in the last place of libm", "[sin_cos]") {
  std::mt19937_64 rng(20261218);
  double worst_s = 0.0, worst_c = 0.0, at_s = 0.0, at_c = 0.0;
  long above_half = 0, n = 0;
  auto check = [&](double x) {
    double s = 0.0, c = 0.0;
    sin_cos(x, s, c);
    const double es = ulps(s, std::sin(x)), ec = ulps(c, std::cos(x));
    if (es > worst_s) { worst_s = es; at_s = x; }
    if (ec > worst_c) { worst_c = ec; at_c = x; }
    above_half += (es > 0.5) + (ec > 0.5);
    ++n;
  };
  // The right-hand side's angles (gamma, chi, latitude, alpha, beta: within a few pi), and wider.
  for (double scale : {1e-8, 1e-3, 0.1, 1.0, 4.0, 10.0, 63.9}) {
    std::uniform_real_distribution<double> u(-scale, scale);
    for (int i = 0; i < 200000; ++i) check(u(rng));
  }
  // Near the multiples of pi/2 and pi/4, where the reduction cancels and the quadrant changes.
  for (int k = -80; k <= 80; ++k) {
    double x = k * (0.25 * 3.14159265358979323846);
    for (int j = 0; j < 40; ++j) {
      check(x);
      check(-x);
      x = std::nextafter(x, 1e9);
    }
  }
  INFO("worst sin " << worst_s << " ulp at " << at_s << ", worst cos " << worst_c << " ulp at " << at_c << ", "
                    << above_half << " of " << 2 * n << " above half a unit");
  CHECK(worst_s <= 1.0);
  CHECK(worst_c <= 1.0);
  // Signed zero, exact values, and the libm fallback beyond 1e5 rad and for non-finite x.
  double s = 1.0, c = 0.0;
  sin_cos(-0.0, s, c);
  CHECK((s == 0.0 && std::signbit(s) && c == 1.0));
  sin_cos(0.5 * 3.14159265358979323846, s, c);
  CHECK(s == 1.0);
  CHECK(c == std::cos(0.5 * 3.14159265358979323846));  // 6.1e-17: pi/2 is not a double
  for (double big : {64.0, -100.0, 3e5}) {
    sin_cos(big, s, c);
    CHECK((s == std::sin(big) && c == std::cos(big)));
  }
  sin_cos(std::numeric_limits<double>::quiet_NaN(), s, c);
  CHECK((std::isnan(s) && std::isnan(c)));
  sin_cos(std::numeric_limits<double>::infinity(), s, c);
  CHECK((std::isnan(s) && std::isnan(c)));
}
