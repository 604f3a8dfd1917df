#pragma once
/// U.S. Standard Atmosphere 1976, 0 to 1000 km (and a smooth tail beyond).

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "mslv/core/constants.hpp"
#include "mslv/environment/atmosphere.hpp"

namespace mslv {

/// The standard's upper atmosphere (86-1000 km), integrated from its defining equations
/// (src/us76_upper_integration.cpp) once, when the library is built, and carried as data: per cell (125 m up to 150 km, 1 km above), ln(rho) and
/// ln(p) and their altitude derivatives at both ends (each end as seen from inside the cell:
/// the profile has a kink at 100 km and atomic hydrogen starts at 150 km).
struct Us76UpperProfile {
  static constexpr double kBase_m = 86000.0, kTop_m = 1000000.0, kSplit_m = 150000.0;
  static constexpr double kFineCell_m = 125.0, kCoarseCell_m = 1000.0;
  static constexpr std::size_t kFineCells = 512;  ///< (kSplit_m - kBase_m) / kFineCell_m
  struct Cell {
    std::array<double, 2> ln_rho{}, dln_rho{}, ln_p{}, dln_p{};  ///< [bottom, top]; slopes per m
  };
  std::vector<Cell> cells;
  /// Number densities of N2, O, O2, Ar, He, H at each cell boundary from 86 km up [1/m^3].
  std::vector<std::array<double, 6>> number_density_m3;
  /// The hydrogen integrals the standard tabulates as constants (tau from 150 to 500 km and the
  /// flux integral), as this integration computes them.
  double hydrogen_tau_integral = 0.0, hydrogen_flux_integral_m3 = 0.0;
};
/// The profile the library carries (no integration at run time: the first call copies the
/// compiled-in table).
const Us76UpperProfile& us76_upper_profile();

/// US76. Below 86 km: the seven geopotential layers with the 80-86 km molecular-weight
/// correction of the kinetic temperature. 86-1000 km: the standard's kinetic temperature in
/// closed form and density and pressure from its number densities of N2, O, O2, Ar, He and H
/// (us76_upper_profile), interpolated by cubic Hermite polynomials in ln(rho) and ln(p) with
/// their exact slopes; above 1000 km ln(rho) and ln(p) continue with their 1000 km slopes.
/// Below -5 km the sea-level layer formula is clamped at -5 km.
class Us76Atmosphere final : public Atmosphere {
 public:
  static constexpr double kR0_m = 6356766.0;            ///< effective Earth radius of US76
  static constexpr double kRstar = 8314.32;             ///< J/(kmol K)
  static constexpr double kM0 = 28.9644;                ///< kg/kmol
  static constexpr double kG0 = 9.80665;                ///< m/s^2

  Us76Atmosphere() : upper_(&us76_upper_profile()) {
    base_p_[0] = 101325.0;
    for (int b = 0; b < 7; ++b) {
      const double dh = kHb[b + 1] - kHb[b];
      base_p_[b + 1] = layer_pressure(b, base_p_[b], dh);
    }
  }

  /// The two parts of the standard meet at 86 km with a jump of 8e-6 in density and 1.1e-5 in
  /// pressure; atomic hydrogen starts at 150 km (7e-6 in pressure).
  std::vector<double> discontinuity_altitudes_m() const override { return {86000.0, 150000.0}; }

  MSLV_ATMOSPHERE_OVERRIDES
  /// The slope in closed form: d(ln rho)/dh = -(g0 M0 / R* + L_b) / T_M in a geopotential layer
  /// (times dh/dz = (r0 / (r0 + z))^2), the Hermite interpolant's own derivative above 86 km.
  AtmosphereSample sample_with_density_slope(double alt_m, double& density_slope_kgpm4) const override {
    return evaluate(alt_m, &density_slope_kgpm4);
  }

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
  /// The sample at `alt_m`; with `density_slope` (doubles only), d(rho)/dz there from below.
  template <class T>
  AtmosphereSampleT<T> evaluate(const T& alt_m, double* density_slope = nullptr) const {
    using std::exp;
    using std::sqrt;
    const bool clamped = alt_m < -5000.0;
    const T z = clamped ? T(-5000.0) : alt_m;
    if (z <= 86000.0) {
      const AtmosphereSampleT<T> s = lower(z, clamped ? nullptr : density_slope);
      if (density_slope && clamped) *density_slope = 0.0;  // constant below -5 km
      return s;
    }
    AtmosphereSampleT<T> s;
    s.temperature_K = upper_temperature(T(z / 1000.0));
    using P = Us76UpperProfile;
    const std::size_t last = upper_->cells.size() - 1;
    if (!(value_of(z) < P::kTop_m)) {  // beyond the standard (or NaN): the last slopes
      const Us76UpperProfile::Cell& c = upper_->cells[last];
      const T dz = z - Us76UpperProfile::kTop_m;
      s.density_kgpm3 = exp(c.ln_rho[1] + c.dln_rho[1] * dz);
      s.pressure_Pa = exp(c.ln_p[1] + c.dln_p[1] * dz);
      if (density_slope) *density_slope = value_of(s.density_kgpm3) * c.dln_rho[1];
    } else {
      const bool fine = value_of(z) < P::kSplit_m;
      const double z0 = fine ? P::kBase_m : P::kSplit_m, h = fine ? P::kFineCell_m : P::kCoarseCell_m;
      const double u = (value_of(z) - z0) / h;  // in [0, cells of the part), finite
      const std::size_t i = std::min(last, (fine ? 0 : P::kFineCells) + static_cast<std::size_t>(u));
      const Us76UpperProfile::Cell& c = upper_->cells[i];
      const T w = (z - z0) / h - static_cast<double>(i - (fine ? 0 : P::kFineCells));
      const T w2 = w * w, w1 = 1.0 - w;
      const T h00 = (1.0 + 2.0 * w) * w1 * w1, h10 = w * w1 * w1, h01 = w2 * (3.0 - 2.0 * w), h11 = w2 * (w - 1.0);
      s.density_kgpm3 = exp(h00 * c.ln_rho[0] + h10 * (h * c.dln_rho[0]) + h01 * c.ln_rho[1] + h11 * (h * c.dln_rho[1]));
      s.pressure_Pa = exp(h00 * c.ln_p[0] + h10 * (h * c.dln_p[0]) + h01 * c.ln_p[1] + h11 * (h * c.dln_p[1]));
      if (density_slope) {
        const double v = value_of(w), rho = value_of(s.density_kgpm3);
        if (v == 0.0 && i > 0) {  // on a node: the cell below's end (the slope kinks at 100 km)
          *density_slope = rho * upper_->cells[i - 1].dln_rho[1];
        } else {
          const double d00 = 6.0 * v * (v - 1.0), d10 = (3.0 * v - 4.0) * v + 1.0, d11 = (3.0 * v - 2.0) * v;
          *density_slope = rho * ((d00 * (c.ln_rho[0] - c.ln_rho[1]) + d11 * (h * c.dln_rho[1])) / h + d10 * c.dln_rho[0]);
        }
      }
    }
    s.speed_of_sound_mps = sqrt(kGammaAir * s.pressure_Pa / s.density_kgpm3);
    return s;
  }

  /// The seven geopotential layers, valid up to 86 km geometric.
  template <class T>
  AtmosphereSampleT<T> lower(const T& z, double* density_slope = nullptr) const {
    using std::sqrt;
    const T h = kR0_m * z / (kR0_m + z);  // geopotential altitude
    int b = 0;
    while (b < 6 && h >= kHb[b + 1]) ++b;
    const T tm = kTb[b] + kLb[b] * (h - kHb[b]);  // molecular-scale temperature
    AtmosphereSampleT<T> s;
    s.pressure_Pa = layer_pressure(b, base_p_[b], T(h - kHb[b]));
    s.density_kgpm3 = s.pressure_Pa * kM0 / (kRstar * tm);
    if (density_slope) {  // on a layer's base, the lapse rate of the layer below
      const double lapse = b > 0 && value_of(h) == kHb[b] ? kLb[b - 1] : kLb[b];
      const double dh_dz = kR0_m / (kR0_m + value_of(z));
      *density_slope = -value_of(s.density_kgpm3) * (kG0 * kM0 / kRstar + lapse) / value_of(tm) * dh_dz * dh_dz;
    }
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
  const Us76UpperProfile* upper_;
  std::array<double, 8> base_p_{};
};

}  // namespace mslv
