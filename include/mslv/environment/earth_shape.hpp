#pragma once
/// The Earth's figure for altitude and latitude (docs/theory.md 1.1): a sphere of radius a, or an
/// oblate ellipsoid of equatorial radius a and flattening f (WGS-84: a = 6378137 m,
/// f = 1/298.257223563). Positions stay geocentric (r, geocentric latitude); these functions give
/// the geodetic latitude and the height above the ellipsoid, and back. T is double or AutoDiff.

#include <cmath>

#include "mslv/core/autodiff.hpp"

namespace mslv {

/// WGS-84 flattening [-] (NIMA TR8350.2: 1/f = 298.257223563).
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;

template <class T>
struct GeodeticPointT {
  T lat_rad = 0.0;  ///< geodetic latitude: the angle of the ellipsoid's normal to the equator
  T alt_m = 0.0;    ///< height above the ellipsoid along that normal
};

/// Geodetic latitude and height of the point at distance `r_m` from the centre and geocentric
/// latitude `lat_c_rad`, on the ellipsoid (a, f). f = 0: the sphere (lat_c, r - a), exactly.
/// Closed form of Heikkinen (1982) in the meridian plane (p = r cos lat_c, z = r sin lat_c):
/// exact in exact arithmetic, no iteration; valid away from the centre (r > a/100).
template <class T>
GeodeticPointT<T> geodetic_from_geocentric(const T& r_m, const T& lat_c_rad, double a, double f) {
  using std::atan2;
  using std::cos;
  using std::pow;
  using std::sin;
  using std::sqrt;
  if (f == 0.0) return {lat_c_rad, T(r_m - a)};
  const double b = a * (1.0 - f), e2 = f * (2.0 - f), ep2 = e2 / ((1.0 - f) * (1.0 - f));
  const T p = r_m * cos(lat_c_rad), z = r_m * sin(lat_c_rad);
  const T F = 54.0 * b * b * z * z;
  const T G = p * p + (1.0 - e2) * z * z - e2 * (a * a - b * b);
  const T c = e2 * e2 * F * p * p / (G * G * G);
  // At c = 0 (the equator, the poles) sqrt's derivative would be 0 * inf: the root is 0 there.
  const T root = value_of(c) > 0.0 ? T(sqrt(c * c + 2.0 * c)) : T(0.0 * c);
  const T s = pow(T(1.0 + c + root), 1.0 / 3.0);
  const T k = s + 1.0 / s + 1.0;
  const T P = F / (3.0 * k * k * G * G);
  const T Q = sqrt(1.0 + 2.0 * e2 * e2 * P);
  const T r0 = -P * e2 * p / (1.0 + Q) +
               sqrt(0.5 * a * a * (1.0 + 1.0 / Q) - P * (1.0 - e2) * z * z / (Q * (1.0 + Q)) - 0.5 * P * p * p);
  const T dp = p - e2 * r0;
  const T U = sqrt(dp * dp + z * z);
  const T V = sqrt(dp * dp + (1.0 - e2) * z * z);
  const T z0 = b * b * z / (a * V);
  return {atan2(T(z + ep2 * z0), p), T(U * (1.0 - b * b / (a * V)))};
}

/// Distance from the centre and geocentric latitude of geodetic latitude `lat_d_rad` and height
/// `alt_m` on the ellipsoid (a, f): with N = a / sqrt(1 - e^2 sin^2 lat_d),
/// p = (N + h) cos lat_d, z = (N (1 - e^2) + h) sin lat_d.
template <class T>
void geocentric_from_geodetic(const T& lat_d_rad, const T& alt_m, double a, double f, T& r_m, T& lat_c_rad) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (f == 0.0) {
    r_m = a + alt_m;
    lat_c_rad = lat_d_rad;
    return;
  }
  const double e2 = f * (2.0 - f);
  const T s = sin(lat_d_rad);
  const T n = a / sqrt(1.0 - e2 * s * s);
  const T p = (n + alt_m) * cos(lat_d_rad), z = (n * (1.0 - e2) + alt_m) * s;
  r_m = sqrt(p * p + z * z);
  lat_c_rad = atan2(z, p);
}

}  // namespace mslv
