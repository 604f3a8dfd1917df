// Aerodynamic heating indicators (environment/aeroheating.hpp) against the 1976 standard and
// their definitions, and the summary's heat-flux maxima against the trajectory's own columns.
#include <algorithm>
#include <cmath>

#include "catch_compat.hpp"
#include "mslv/environment/aeroheating.hpp"
#include "mslv/environment/us76_atmosphere.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace mslv;
using Catch::Matchers::WithinRel;

TEST_CASE("mean free path and Knudsen number: the standard's sea-level values", "[aeroheating]") {
  const AtmosphereSample air = Us76Atmosphere().sample(0.0);
  // US76 Table I at 0 m: number density 2.5470e25 m^-3, mean free path 6.6332e-8 m.
  CHECK_THAT(air.pressure_Pa / (kBoltzmann_JpK * air.temperature_K), WithinRel(2.5470e25, 2e-5));
  CHECK_THAT(mean_free_path_m(air), WithinRel(6.6332e-8, 2e-5));
  CHECK_THAT(knudsen_number(air, 2.0), WithinRel(6.6332e-8 / 2.0, 2e-5));
  // A disc of 1 m^2 has the diameter 2 / sqrt(pi).
  CHECK_THAT(reference_length_m(1.0), WithinRel(2.0 / std::sqrt(kPi), 1e-15));
}

TEST_CASE("heat fluxes: free-molecular and Sutton-Graves by their definitions", "[aeroheating]") {
  // rho = 1e-3 kg/m^3, V = 2 km/s: rho V^3 / 2 = 4 MW/m^2; Sutton-Graves with R_n = 0.5 m:
  // 1.7415e-4 sqrt(2e-3) 8e9 = 62 305.80 W/m^2 (Sutton and Graves 1971, the constant for air).
  CHECK_THAT(free_molecular_heat_flux_Wpm2(1e-3, -2000.0), WithinRel(4.0e6, 1e-15));
  CHECK_THAT(stagnation_heat_flux_Wpm2(1e-3, 2000.0, 0.5), WithinRel(62305.80, 1e-6));
  // Halving the nose radius raises the flux by sqrt(2).
  CHECK_THAT(stagnation_heat_flux_Wpm2(1e-3, 2000.0, 0.25), WithinRel(62305.80 * std::sqrt(2.0), 1e-6));
}

TEST_CASE("summary heat-flux maxima: each in its flow regime, and at least the rows' maximum there", "[aeroheating]") {
  for (const char* name : {"mslv_default.toml", "vega.toml"}) {
    Mission m = load_mission(mslv_test::source_path(std::string("data/missions/") + name));
    m.vehicle.nose_radius_m = 0.4;
    m.output.dt_s = 0.01;  // rows every 10 ms: the maxima seen by direct evaluation
    Simulation sim(m);
    sim.run();
    const Summary s = sim.summary();
    const Trajectory& tr = sim.trajectory();
    const auto& kn = tr.column("knudsen");
    const auto& fm = tr.column("heat_flux_W_m2");
    const auto& sg = tr.column("stagnation_heat_flux_W_m2");
    const auto& rho = tr.column("density_kg_m3");
    const auto& v = tr.column("speed_m_s");
    double fm_rows = 0.0, sg_rows = 0.0, worst_fm_in_continuum = 0.0;
    for (std::size_t i = 0; i < kn.size(); ++i) {
      // the column is the formula of the row's own air and speed
      REQUIRE_THAT(sg[i], WithinRel(1.7415e-4 * std::sqrt(rho[i] / 0.4) * std::pow(std::abs(v[i]), 3), 1e-12));
      if (kn[i] >= 0.01) fm_rows = std::max(fm_rows, fm[i]);
      else { sg_rows = std::max(sg_rows, sg[i]); worst_fm_in_continuum = std::max(worst_fm_in_continuum, fm[i]); }
    }
    INFO(name << ": free-molecular max " << s.max_heat_flux_Wpm2.value << " at " << s.max_heat_flux_Wpm2.alt_m
              << " m (rows " << fm_rows << "), stagnation max " << s.max_stagnation_heat_flux_Wpm2.value << " (rows "
              << sg_rows << ")");
    // Located between rows (on the regime boundary for the free-molecular flux), so at least
    // the rows' maximum, and within what 10 ms can change it.
    CHECK(s.max_heat_flux_Wpm2.value >= fm_rows);
    CHECK(s.max_heat_flux_Wpm2.value <= 1.005 * fm_rows);  // rho falls 0.2 % per 10 ms there
    CHECK(s.max_stagnation_heat_flux_Wpm2.value >= sg_rows);
    CHECK(s.max_stagnation_heat_flux_Wpm2.value <= 1.0001 * sg_rows);
    // The free-molecular flux's maximum is in rarefied air (above about 85 km), far below the
    // continuum values the old summary reported (tens of MW/m^2 low in the atmosphere).
    CHECK(s.max_heat_flux_Wpm2.alt_m > 80e3);
    CHECK(s.max_heat_flux_Wpm2.value < 0.01 * worst_fm_in_continuum);
    CHECK(s.max_stagnation_heat_flux_Wpm2.alt_m < 80e3);
  }
}
