// US76 against the published U.S. Standard Atmosphere 1976 tables; the exponential and table models.
#include <algorithm>
#include <cmath>
#include <vector>

#include "catch_compat.hpp"
#include "mslv/environment/exponential_atmosphere.hpp"
#include "mslv/environment/table_atmosphere.hpp"
#include "mslv/environment/us76_atmosphere.hpp"
#include "us76_upper_integration.hpp"  // src/: the build-time integration

using namespace mslv;
using Catch::Matchers::WithinAbs;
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

namespace {
// The 1976 standard's printed tables above 86 km (NOAA-S/T 76-1562, Table I): geometric
// altitude [km], density [kg/m^3, 4 significant digits], pressure [Pa, 5 digits]. The model
// computes these from the number densities; it never reads them.
struct UpperRow { double z_km, rho, p; };
const std::vector<UpperRow> kUpper = {
    {86, 6.958e-6, 3.7338e-1},   {90, 3.416e-6, 1.8359e-1},   {95, 1.393e-6, 7.5966e-2},
    {100, 5.604e-7, 3.2011e-2},  {110, 9.708e-8, 7.1042e-3},  {120, 2.222e-8, 2.5382e-3},
    {130, 8.152e-9, 1.2505e-3},  {140, 3.831e-9, 7.2028e-4},  {150, 2.076e-9, 4.5422e-4},
    {160, 1.233e-9, 3.0395e-4},  {180, 5.194e-10, 1.5271e-4}, {200, 2.541e-10, 8.4736e-5},
    {250, 6.073e-11, 2.4767e-5}, {300, 1.916e-11, 8.7704e-6}, {400, 2.803e-12, 1.4518e-6},
    {500, 5.215e-13, 3.0236e-7}, {600, 1.137e-13, 8.2130e-8}, {700, 3.070e-14, 3.1908e-8},
    {800, 1.136e-14, 1.7036e-8}, {900, 5.759e-15, 1.0873e-8}, {1000, 3.561e-15, 7.5138e-9}};
}  // namespace

TEST_CASE("US76 above 86 km from the standard's equations: its printed tables to their digits", "[atmosphere][us76]") {
  const Us76Atmosphere atm;
  int rho_digits = 0, p_digits = 0;
  for (const UpperRow& r : kUpper) {
    const AtmosphereSample s = atm.sample(r.z_km * 1000.0);
    INFO("z = " << r.z_km << " km: rho " << s.density_kgpm3 << " (table " << r.rho << "), p " << s.pressure_Pa
                << " (table " << r.p << ")");
    // 35 of the 42 values to half a unit of their last printed digit; the other seven by 1-2
    // units: p at 110, 200, 500, 600, 700 and 1000 km (at most 4.7e-5 relative, at 1000 km)
    // and rho at 700 km (3.0695e-14 against 3.070e-14, 1.7e-4). A 5 m integration step
    // changes none of these digits (docs/theory.md, US76 above 86 km).
    const double rho_half_unit = 0.5e-3 * std::pow(10.0, std::floor(std::log10(r.rho))) * 1.0001;
    const double p_half_unit = 0.5e-4 * std::pow(10.0, std::floor(std::log10(r.p))) * 1.0001;
    CHECK(std::abs(s.density_kgpm3 - r.rho) <= std::max(rho_half_unit, 2e-4 * r.rho));
    CHECK(std::abs(s.pressure_Pa - r.p) <= std::max(p_half_unit, 5e-5 * r.p));
    if (std::abs(s.density_kgpm3 - r.rho) <= rho_half_unit) ++rho_digits;
    if (std::abs(s.pressure_Pa - r.p) <= p_half_unit) ++p_digits;
  }
  INFO(rho_digits << " densities and " << p_digits << " pressures to half a unit of their last digit");
  CHECK(rho_digits >= 20);
  CHECK(p_digits >= 15);
  CHECK_THAT(atm.sample(100e3).temperature_K, WithinRel(195.08, 1e-4));
  CHECK_THAT(atm.sample(120e3).temperature_K, WithinRel(360.0, 1e-9));
  CHECK_THAT(atm.sample(500e3).temperature_K, WithinRel(999.24, 1e-4));
}

TEST_CASE("US76 upper atmosphere: the table compiled into the library is the integration's result, bit for bit", "[atmosphere][us76]") {
  // The build integrates the profile once (src/tools/us76_table_gen.cpp) and compiles it in as
  // hexadecimal literals; here the same equations are integrated again in this process.
  const Us76UpperProfile& table = us76_upper_profile();
  const Us76UpperProfile fresh = integrate_us76_upper_profile();
  REQUIRE(table.cells.size() == fresh.cells.size());
  REQUIRE(table.cells.size() == Us76UpperProfile::kFineCells + 850);  // 1 km cells from 150 to 1000 km
  REQUIRE(table.number_density_m3.size() == table.cells.size() + 1);
  int differing = 0;
  for (std::size_t i = 0; i < table.cells.size(); ++i) {
    const auto& a = table.cells[i];
    const auto& b = fresh.cells[i];
    for (int e = 0; e < 2; ++e)
      differing += (a.ln_rho[e] != b.ln_rho[e]) + (a.dln_rho[e] != b.dln_rho[e]) + (a.ln_p[e] != b.ln_p[e]) +
                   (a.dln_p[e] != b.dln_p[e]);
  }
  for (std::size_t i = 0; i < table.number_density_m3.size(); ++i)
    for (int g = 0; g < 6; ++g) differing += table.number_density_m3[i][g] != fresh.number_density_m3[i][g];
  CHECK(differing == 0);
  CHECK(table.hydrogen_tau_integral == fresh.hydrogen_tau_integral);
  CHECK(table.hydrogen_flux_integral_m3 == fresh.hydrogen_flux_integral_m3);
  // The table is the standard's profile, not any numbers: ln(rho) at 86 km (the first cell's
  // bottom) against the standard's 6.958e-6 kg/m^3 (Table I), and at 1000 km (3.561e-15).
  CHECK_THAT(std::exp(table.cells.front().ln_rho[0]), WithinRel(6.958e-6, 1e-3));
  CHECK_THAT(std::exp(table.cells.back().ln_rho[1]), WithinRel(3.561e-15, 1e-3));
}

TEST_CASE("US76 upper atmosphere: the hydrogen integrals the standard tabulates, and its 86 km composition", "[atmosphere][us76]") {
  const Us76UpperProfile& p = us76_upper_profile();
  // The standard's constants (section 1.3.2): tau(500 km) = 0.40463343 and the flux integral
  // 9.8776951e10 m^-3, computed here by the integration itself.
  // Measured: 0.4046251 (2.1e-5 below) and 9.87886e10 (1.2e-4 above); both converged in the
  // integration step, so the difference is in how the standard evaluated them.
  CHECK_THAT(p.hydrogen_tau_integral, WithinRel(0.40463343, 3e-5));
  CHECK_THAT(p.hydrogen_flux_integral_m3, WithinRel(9.8776951e10, 2e-4));
  // Mean molecular weight at 86 km is the sea-level one corrected by M/M0 = 0.999579 (Table 8).
  const auto& n = p.number_density_m3.front();
  const double m[6] = {28.0134, 15.9994, 31.9988, 39.948, 4.0026, 1.00797};
  double sn = 0.0, snm = 0.0;
  for (int i = 0; i < 6; ++i) { sn += n[i]; snm += n[i] * m[i]; }
  CHECK_THAT(snm / sn, WithinRel(28.9644 * 0.999579, 2e-6));
}

TEST_CASE("US76 density slope in closed form: the sample's own derivative, from below at corners", "[atmosphere][us76]") {
  const Us76Atmosphere atm;
  auto rho = [&](double z) { return atm.sample(z).density_kgpm3; };
  // Against a central difference of the sample (2 cm: truncation and rounding both below 1e-9
  // of the slope), away from the corners: the layers, the 86-150 km cells, the 1 km cells and
  // the extrapolation above 1000 km.
  int checked = 0;
  for (double z = -4000.0; z < 1.2e6; z += z < 150e3 ? 773.3 : 7919.7) {
    const double h = 0.01;
    double slope = 0.0;
    const AtmosphereSample s = atm.sample_with_density_slope(z, slope);
    CHECK(s.density_kgpm3 == rho(z));  // the same sample as sample()
    INFO("z = " << z);
    CHECK_THAT(slope, WithinRel((rho(z + h) - rho(z - h)) / (2.0 * h), 1e-7));
    ++checked;
  }
  CHECK(checked > 300);
  // At the tropopause (11 km geopotential, where the lapse rate goes from -6.5 K/km to 0) the
  // slope is the layer below's: the backward difference's, not the forward one's.
  const double z_trop = 11000.0 * Us76Atmosphere::kR0_m / (Us76Atmosphere::kR0_m - 11000.0);
  double z11 = z_trop;
  while (Us76Atmosphere::kR0_m * z11 / (Us76Atmosphere::kR0_m + z11) < 11000.0) z11 = std::nextafter(z11, 1e9);
  while (Us76Atmosphere::kR0_m * std::nextafter(z11, 0.0) / (Us76Atmosphere::kR0_m + std::nextafter(z11, 0.0)) >= 11000.0)
    z11 = std::nextafter(z11, 0.0);  // the first altitude in the isothermal layer
  double at = 0.0;
  atm.sample_with_density_slope(z11, at);
  const double d = 1e-3, backward = (rho(z11) - rho(z11 - d)) / d, forward = (rho(z11 + d) - rho(z11)) / d;
  CHECK_THAT(at, WithinRel(backward, 1e-6));
  CHECK(std::abs(forward - backward) > 0.05 * std::abs(backward));  // there is a corner to take a side of
  // On an upper cell node (130 km) the cell below's end slope, which the interpolant continues.
  double node = 0.0;
  atm.sample_with_density_slope(130e3, node);
  CHECK_THAT(node, WithinRel((rho(130e3) - rho(130e3 - d)) / d, 1e-6));
  // Below -5 km the model is clamped: no slope.
  double clamped = 1.0;
  atm.sample_with_density_slope(-6000.0, clamped);
  CHECK(clamped == 0.0);
}

TEST_CASE("US76 at 110 km: the standard's temperature step moves the pressure, not the density", "[atmosphere][us76]") {
  // The standard's elliptical segment (91-110 km) ends at 263.1905 - 76.3232 sqrt(1 - (19/19.9429)^2)
  // = 239.99973 K, the linear one starts at 240 K: with the number densities continuous, p = n k T
  // steps by that ratio (-1.14e-6) and rho = sum(n m) / N_A does not. The interpolation cell below
  // 110 km must end on the elliptical segment's values (it used to take the linear one's, and
  // missed the standard by up to 1.1e-6 in pressure over its last 250 m cell).
  const Us76Atmosphere atm;
  const double b = 19000.0 / 19942.9, t_below = 263.1905 - 76.3232 * std::sqrt(1.0 - b * b);
  const AtmosphereSample lo = atm.sample(std::nextafter(110e3, 0.0)), hi = atm.sample(110e3);
  CHECK_THAT(lo.temperature_K, WithinRel(t_below, 1e-12));
  CHECK_THAT(hi.temperature_K, WithinRel(240.0, 1e-12));
  CHECK_THAT(lo.pressure_Pa / hi.pressure_Pa, WithinAbs(t_below / 240.0, 1e-10));
  CHECK_THAT(lo.density_kgpm3, WithinRel(hi.density_kgpm3, 1e-10));
}

TEST_CASE("US76 above 86 km: continuous, smooth, decreasing, no NaN to 2000 km", "[atmosphere][us76]") {
  const Us76Atmosphere atm;
  // Continuous across 86 km (layer formula below, the number densities above).
  const AtmosphereSample lo = atm.sample(86e3 - 1e-6), hi = atm.sample(86e3 + 1e-6);
  CHECK_THAT(hi.density_kgpm3, WithinRel(lo.density_kgpm3, 2e-5));
  CHECK_THAT(hi.pressure_Pa, WithinRel(lo.pressure_Pa, 2e-5));
  // Smooth between the cells: the interpolant's slope is continuous at every cell boundary
  // (except the standard's own kink at 100 km and the onset of H at 150 km).
  for (double z = 86e3 + Us76UpperProfile::kFineCell_m; z < 1000e3;
       z += z < 150e3 ? Us76UpperProfile::kFineCell_m : Us76UpperProfile::kCoarseCell_m) {
    if (z == 100e3 || z == 150e3) continue;
    const double d = 1e-3;
    const double below = std::log(atm.sample(z).density_kgpm3 / atm.sample(z - d).density_kgpm3) / d;
    const double above = std::log(atm.sample(z + d).density_kgpm3 / atm.sample(z).density_kgpm3) / d;
    INFO("z = " << z);
    REQUIRE(std::abs(above - below) <= 1e-4 * std::abs(below) + 1e-9);
  }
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
