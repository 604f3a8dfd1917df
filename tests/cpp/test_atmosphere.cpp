// US76 against ../shared/reference/us76.md; the exponential and table models.
#include <cmath>
#include <vector>

#include "catch_compat.hpp"
#include "mslv/environment/exponential_atmosphere.hpp"
#include "mslv/environment/table_atmosphere.hpp"
#include "mslv/environment/us76_atmosphere.hpp"

using namespace mslv;
using Catch::Matchers::WithinRel;

namespace {
struct Row { double z_km, T, p, rho, a; };
// Reference values (computed from the defining equations, cross-checked with handbooks).
const std::vector<Row> kUs76 = {
    {0, 288.150, 101325, 1.22500, 340.29},      {5, 255.676, 54048.3, 0.736429, 320.55},
    {11, 216.774, 22699.9, 0.364801, 295.15},   {20, 216.650, 5529.29, 0.0889097, 295.07},
    {32, 228.490, 889.061, 0.0135551, 303.02},  {47, 269.684, 115.851, 1.49652e-3, 329.21},
    {51, 270.650, 70.4580, 9.06902e-4, 329.80}, {71, 216.846, 4.47956, 7.19652e-5, 295.20},
    {80, 198.639, 1.05247, 1.84580e-5, 282.54}, {86, 186.867, 0.373380, 6.95782e-6, 274.10}};
}  // namespace

TEST_CASE("US76 matches the reference table 0-86 km", "[atmosphere][us76]") {
  const Us76Atmosphere atm;
  for (const Row& r : kUs76) {
    const AtmosphereSample s = atm.sample(r.z_km * 1000.0);
    INFO("z = " << r.z_km << " km");
    CHECK_THAT(s.temperature_K, WithinRel(r.T, 2e-5));
    CHECK_THAT(s.pressure_Pa, WithinRel(r.p, 2e-5));
    CHECK_THAT(s.density_kgpm3, WithinRel(r.rho, 2e-5));
    CHECK_THAT(s.speed_of_sound_mps, WithinRel(r.a, 2e-5));
  }
}

TEST_CASE("US76 above 86 km: tabulated points, standard temperatures, no NaN to 2000 km", "[atmosphere][us76]") {
  const Us76Atmosphere atm;
  // Points of the 1976 tables (density kg/m^3, kinetic temperature K).
  CHECK_THAT(atm.sample(100e3).density_kgpm3, WithinRel(5.604e-7, 1e-9));
  CHECK_THAT(atm.sample(100e3).temperature_K, WithinRel(195.08, 1e-4));
  CHECK_THAT(atm.sample(120e3).temperature_K, WithinRel(360.0, 1e-9));
  CHECK_THAT(atm.sample(300e3).density_kgpm3, WithinRel(1.916e-11, 1e-9));
  CHECK_THAT(atm.sample(500e3).temperature_K, WithinRel(999.24, 1e-4));
  CHECK_THAT(atm.sample(1000e3).density_kgpm3, WithinRel(3.561e-15, 1e-9));
  // Continuous across 86 km (layer formula below, table above).
  const AtmosphereSample lo = atm.sample(86e3 - 1e-6), hi = atm.sample(86e3 + 1e-6);
  CHECK_THAT(hi.density_kgpm3, WithinRel(lo.density_kgpm3, 1e-3));
  CHECK_THAT(hi.pressure_Pa, WithinRel(lo.pressure_Pa, 1e-3));
  double prev = atm.sample(0).density_kgpm3;
  for (double z = 500.0; z <= 2000e3; z += 500.0) {
    const AtmosphereSample s = atm.sample(z);
    INFO("z = " << z);
    REQUIRE(std::isfinite(s.density_kgpm3));
    REQUIRE(std::isfinite(s.pressure_Pa));
    REQUIRE(std::isfinite(s.speed_of_sound_mps));
    REQUIRE(s.density_kgpm3 > 0.0);
    REQUIRE(s.density_kgpm3 < prev);  // strictly decreasing with altitude
    prev = s.density_kgpm3;
  }
}

TEST_CASE("exponential atmosphere: the paper's corrected coefficients", "[atmosphere]") {
  const ExponentialAtmosphere atm;  // paper layers
  CHECK_THAT(atm.sample(0.0).density_kgpm3, WithinRel(1.2256, 1e-12));
  CHECK_THAT(atm.sample(5000.0).density_kgpm3, WithinRel(1.2256 * std::exp(-5000.0 / 9144.0), 1e-12));
  CHECK_THAT(atm.sample(30e3).density_kgpm3, WithinRel(1.7523 * std::exp(-30e3 / 6705.6), 1e-12));
  // The upper layer's base density is the paper's 0.0034 slug/ft^3 (1 slug/ft^3 = 515.378818 kg/m^3),
  // to the 5 digits the model keeps.
  CHECK_THAT(atm.sample(30e3).density_kgpm3 / std::exp(-30e3 / 6705.6), WithinRel(0.0034 * 515.378818, 1e-4));
  // The two layers meet within 1 % at 9144 m (Zarchan's fit).
  CHECK_THAT(atm.sample(9144.0 - 1e-9).density_kgpm3, WithinRel(atm.sample(9144.0).density_kgpm3, 1e-2));
  // p and T stay physical where the paper's pressure formula fails (above 44.3 km).
  const AtmosphereSample s = atm.sample(60e3);
  CHECK(s.pressure_Pa > 0.0);
  CHECK_THAT(s.pressure_Pa / s.density_kgpm3, WithinRel(Us76Atmosphere().sample(60e3).pressure_Pa /
                                                            Us76Atmosphere().sample(60e3).density_kgpm3, 1e-12));
}

TEST_CASE("table atmosphere reproduces isothermal layers exactly and extends above its top", "[atmosphere]") {
  const double H = 7000.0;
  std::vector<double> z = {0, 10e3, 20e3}, rho, p, T = {250, 250, 250};
  for (double zi : z) {
    rho.push_back(1.2 * std::exp(-zi / H));
    p.push_back(1.2 * std::exp(-zi / H) * 287.0 * 250.0);
  }
  const TableAtmosphere atm(z, rho, p, T);
  CHECK_THAT(atm.sample(3333.0).density_kgpm3, WithinRel(1.2 * std::exp(-3333.0 / H), 1e-12));
  CHECK_THAT(atm.sample(50e3).density_kgpm3, WithinRel(1.2 * std::exp(-50e3 / H), 1e-12));
  CHECK_THAT(atm.sample(-100.0).density_kgpm3, WithinRel(1.2, 1e-12));
  CHECK_THAT(atm.sample(5e3).speed_of_sound_mps, WithinRel(std::sqrt(1.4 * 287.0 * 250.0), 1e-12));
  CHECK_THROWS_AS(TableAtmosphere({0, 0}, {1, 1}, {1, 1}, {1, 1}), ConfigError);
}
