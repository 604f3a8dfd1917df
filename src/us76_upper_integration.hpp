#pragma once
// The US76 upper atmosphere integrated from the standard's equations (src/us76_upper_integration.cpp).
// Not part of the library: the build tool src/tools/us76_table_gen.cpp runs it once and the
// library carries its result (us76_upper_profile()); the tests compile it too, to check that the
// table is this integration's result bit for bit.
#include "mslv/environment/us76_atmosphere.hpp"

namespace mslv {

/// The profile integrated afresh (RK4, 62.5 m steps to 150 km, 500 m above; a few milliseconds).
Us76UpperProfile integrate_us76_upper_profile();

}  // namespace mslv
