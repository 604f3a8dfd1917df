// The US76 upper atmosphere as the library carries it: the profile that
// src/us76_upper_integration.cpp integrates from the standard's equations, computed once at build
// time (src/tools/us76_table_gen.cpp writes us76_upper_table.inc, exact to the last bit) and
// compiled in here, so that a process pays nothing for it. tests/cpp/test_atmosphere.cpp checks
// that this table is the integration's result, bit for bit.
#include "mslv/environment/us76_atmosphere.hpp"

#include <iterator>

namespace mslv {
namespace {

#include "us76_upper_table.inc"

}  // namespace

const Us76UpperProfile& us76_upper_profile() {
  static const Us76UpperProfile profile = [] {
    Us76UpperProfile p;
    p.cells.reserve(std::size(kUpperCells));
    for (const auto& v : kUpperCells) {
      Us76UpperProfile::Cell c;
      c.ln_rho = {v[0], v[1]};
      c.dln_rho = {v[2], v[3]};
      c.ln_p = {v[4], v[5]};
      c.dln_p = {v[6], v[7]};
      p.cells.push_back(c);
    }
    p.number_density_m3.reserve(std::size(kUpperNumberDensity));
    for (const auto& n : kUpperNumberDensity) p.number_density_m3.push_back({n[0], n[1], n[2], n[3], n[4], n[5]});
    p.hydrogen_tau_integral = kUpperHydrogenTau;
    p.hydrogen_flux_integral_m3 = kUpperHydrogenFlux_m3;
    return p;
  }();
  return profile;
}

}  // namespace mslv
