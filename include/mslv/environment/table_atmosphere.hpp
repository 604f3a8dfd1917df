#pragma once
/// Tabulated atmosphere: density, pressure and temperature against altitude.

#include <cmath>
#include <string>
#include <vector>

#include "mslv/core/constants.hpp"
#include "mslv/core/interpolation.hpp"
#include "mslv/environment/atmosphere.hpp"

namespace mslv {

/// Altitude rows with density, pressure and temperature. Between rows density and pressure are
/// interpolated log-linearly (exact for an isothermal layer) and temperature linearly. Below the
/// first row values are held; above the last row density and pressure continue with the scale
/// heights of the last interval and the temperature is held, so the model never fails.
class TableAtmosphere final : public Atmosphere {
 public:
  TableAtmosphere(std::vector<double> alt_m, const std::vector<double>& density_kgpm3,
                  const std::vector<double>& pressure_Pa, std::vector<double> temperature_K,
                  const std::string& what = "atmosphere table") {
    if (alt_m.size() < 2)
      throw ConfigError(what + ": needs at least two altitude rows");
    if (density_kgpm3.size() != alt_m.size() || pressure_Pa.size() != alt_m.size() || temperature_K.size() != alt_m.size())
      throw ConfigError(what + ": altitude, density, pressure and temperature need the same number of rows");
    std::vector<double> log_rho, log_p;
    for (std::size_t i = 0; i < alt_m.size(); ++i) {
      if (!(density_kgpm3[i] > 0.0) || !(pressure_Pa[i] > 0.0) || !(temperature_K[i] > 0.0))
        throw ConfigError(what + ": row " + std::to_string(i + 1) +
                          ": density, pressure and temperature must be > 0");
      log_rho.push_back(std::log(density_kgpm3[i]));
      log_p.push_back(std::log(pressure_Pa[i]));
    }
    const std::size_t n = alt_m.size();
    top_alt_m_ = alt_m[n - 1];
    rho_slope_ = (log_rho[n - 1] - log_rho[n - 2]) / (alt_m[n - 1] - alt_m[n - 2]);
    p_slope_ = (log_p[n - 1] - log_p[n - 2]) / (alt_m[n - 1] - alt_m[n - 2]);
    log_rho_ = Table1D(alt_m, log_rho, what);
    log_p_ = Table1D(alt_m, log_p, what);
    temperature_ = Table1D(std::move(alt_m), std::move(temperature_K), what);
  }

  MSLV_ATMOSPHERE_OVERRIDES

 private:
  template <class T>
  AtmosphereSampleT<T> evaluate(const T& alt_m) const {
    using std::exp;
    using std::sqrt;
    AtmosphereSampleT<T> s;
    const T above = alt_m > top_alt_m_ ? T(alt_m - top_alt_m_) : T(0.0);
    s.density_kgpm3 = exp(log_rho_(alt_m) + rho_slope_ * above);
    s.pressure_Pa = exp(log_p_(alt_m) + p_slope_ * above);
    s.temperature_K = temperature_(alt_m);
    s.speed_of_sound_mps = sqrt(kGammaAir * s.pressure_Pa / s.density_kgpm3);
    return s;
  }
  Table1D log_rho_, log_p_, temperature_;
  double top_alt_m_ = 0.0, rho_slope_ = 0.0, p_slope_ = 0.0;
};

}  // namespace mslv
