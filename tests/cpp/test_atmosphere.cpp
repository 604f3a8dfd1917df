#include "catch_compat.hpp"
#include "mslv/environment/us76_atmosphere.hpp"
TEST_CASE("placeholder") { REQUIRE(mslv::Us76Atmosphere().sample(0).density_kgpm3 > 1.2); }
