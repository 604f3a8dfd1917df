#pragma once
/// U.S. Standard Atmosphere 1976, 0 to 1000 km (and a smooth tail beyond).

#include <array>
#include <cmath>

#include "mslv/core/constants.hpp"
#include "mslv/environment/atmosphere.hpp"

namespace mslv {

/// US76. Below 86 km: the seven geopotential layers with the 80-86 km molecular-weight
/// correction of the kinetic temperature. Above 86 km: the standard's closed-form kinetic
/// temperature, with density and pressure interpolated log-linearly between the 1976 table
/// values (86-1000 km) and extended with the last scale height above 1000 km.
/// Below -5 km the sea-level layer formula is clamped at -5 km.
class Us76Atmosphere final : public Atmosphere {
 public:
  static constexpr double kR0_m = 6356766.0;            ///< effective Earth radius of US76
  static constexpr double kRstar = 8314.32;             ///< J/(kmol K)
  static constexpr double kM0 = 28.9644;                ///< kg/kmol
  static constexpr double kG0 = 9.80665;                ///< m/s^2

  Us76Atmosphere() {
    base_p_[0] = 101325.0;
    for (int b = 0; b < 7; ++b) {
      const double dh = kHb[b + 1] - kHb[b];
      base_p_[b + 1] = layer_pressure(b, base_p_[b], dh);
    }
    // The upper table starts from the layer model's own 86 km values: continuous by construction.
    upper_rho_ = kUpperRho;
    upper_p_ = kUpperP;
    const AtmosphereSample top = lower(86000.0);
    upper_rho_[0] = top.density_kgpm3;
    upper_p_[0] = top.pressure_Pa;
    for (std::size_t i = 0; i < kUpperZ.size(); ++i) {
      log_rho_[i] = std::log(upper_rho_[i]);
      log_p_[i] = std::log(upper_p_[i]);
    }
  }

  MSLV_ATMOSPHERE_OVERRIDES

  /// Kinetic temperature above 86 km from the standard's closed forms [K]; z in km.
  template <class T>
  static T upper_temperature(const T& z_km) {
    using std::exp;
    using std::sqrt;
    if (z_km < 91.0) return T(186.8673);
    if (z_km < 110.0) {
      const T u = (z_km - 91.0) / -19.9429;
      return 263.1905 - 76.3232 * sqrt(1.0 - u * u);
    }
    if (z_km < 120.0) return 240.0 + 12.0 * (z_km - 110.0);
    const double r0 = kR0_m / 1000.0;
    const T xi = (z_km - 120.0) * (r0 + 120.0) / (r0 + z_km);
    return 1000.0 - (1000.0 - 360.0) * exp(-0.01875 * xi);
  }

 private:
  template <class T>
  AtmosphereSampleT<T> evaluate(const T& alt_m) const {
    using std::exp;
    using std::sqrt;
    const T z = alt_m < -5000.0 ? T(-5000.0) : alt_m;
    if (z <= 86000.0) return lower(z);
    AtmosphereSampleT<T> s;
    const T zk = z / 1000.0;
    s.temperature_K = upper_temperature(zk);
    std::size_t i = 0;
    while (i + 2 < kUpperZ.size() && zk >= kUpperZ[i + 1]) ++i;
    const T w = (zk - kUpperZ[i]) / (kUpperZ[i + 1] - kUpperZ[i]);  // > 1 above 1000 km
    s.density_kgpm3 = exp(log_rho_[i] + w * (log_rho_[i + 1] - log_rho_[i]));
    s.pressure_Pa = exp(log_p_[i] + w * (log_p_[i + 1] - log_p_[i]));
    s.speed_of_sound_mps = sqrt(kGammaAir * s.pressure_Pa / s.density_kgpm3);
    return s;
  }

  /// The seven geopotential layers, valid up to 86 km geometric.
  template <class T>
  AtmosphereSampleT<T> lower(const T& z) const {
    using std::sqrt;
    const T h = kR0_m * z / (kR0_m + z);  // geopotential altitude
    int b = 0;
    while (b < 6 && h >= kHb[b + 1]) ++b;
    const T tm = kTb[b] + kLb[b] * (h - kHb[b]);  // molecular-scale temperature
    AtmosphereSampleT<T> s;
    s.pressure_Pa = layer_pressure(b, base_p_[b], T(h - kHb[b]));
    s.density_kgpm3 = s.pressure_Pa * kM0 / (kRstar * tm);
    s.temperature_K = tm * molecular_weight_ratio(z);
    s.speed_of_sound_mps = sqrt(kGammaAir * s.pressure_Pa / s.density_kgpm3);
    return s;
  }

  template <class T>
  static T layer_pressure(int b, double pb, const T& dh) {
    using std::exp;
    using std::pow;
    const double k = kG0 * kM0 / kRstar;  // K/m
    if (kLb[b] == 0.0) return pb * exp(-k * dh / kTb[b]);
    const T ratio = kTb[b] / (kTb[b] + kLb[b] * dh);
    return pb * pow(ratio, k / kLb[b]);
  }
  /// M/M0 between 80 and 86 km (US76 Table 8), 1 below.
  template <class T>
  static T molecular_weight_ratio(const T& z_m) {
    if (z_m <= 80000.0) return T(1.0);
    static constexpr std::array<double, 13> kRatio = {
        1.0, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
        0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579};
    const T u = (z_m - 80000.0) / 500.0;
    const std::size_t i = u >= 12.0 ? 11 : static_cast<std::size_t>(value_of(u));
    const T w = u - static_cast<double>(i);
    return kRatio[i] + w * (kRatio[i + 1] - kRatio[i]);
  }

  static constexpr std::array<double, 8> kHb = {0.0, 11000.0, 20000.0, 32000.0,
                                                47000.0, 51000.0, 71000.0, 84852.0};
  static constexpr std::array<double, 8> kTb = {288.15, 216.65, 216.65, 228.65,
                                                270.65, 270.65, 214.65, 186.946};
  static constexpr std::array<double, 8> kLb = {-0.0065, 0.0, 0.001, 0.0028,
                                                0.0, -0.0028, -0.002, 0.0};
  // US76 tabulated values above 86 km: geometric altitude [km], density [kg/m^3], pressure [Pa].
  static constexpr std::array<double, 21> kUpperZ = {86, 90, 95, 100, 110, 120, 130, 140, 150, 160, 180,
                                                     200, 250, 300, 400, 500, 600, 700, 800, 900, 1000};
  static constexpr std::array<double, 21> kUpperRho = {
      6.958e-6, 3.416e-6, 1.393e-6, 5.604e-7, 9.708e-8, 2.222e-8, 8.152e-9,
      3.831e-9, 2.076e-9, 1.233e-9, 5.194e-10, 2.541e-10, 6.073e-11, 1.916e-11,
      2.803e-12, 5.215e-13, 1.137e-13, 3.070e-14, 1.136e-14, 5.759e-15, 3.561e-15};
  static constexpr std::array<double, 21> kUpperP = {
      3.7338e-1, 1.8359e-1, 7.5966e-2, 3.2011e-2, 7.1042e-3, 2.5382e-3, 1.2505e-3,
      7.2028e-4, 4.5422e-4, 3.0395e-4, 1.5271e-4, 8.4736e-5, 2.4767e-5, 8.7704e-6,
      1.4518e-6, 3.0236e-7, 8.2130e-8, 3.1908e-8, 1.7036e-8, 1.0873e-8, 7.5138e-9};

  std::array<double, 8> base_p_{};
  std::array<double, 21> upper_rho_{}, upper_p_{}, log_rho_{}, log_p_{};
};

}  // namespace mslv
