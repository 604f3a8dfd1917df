#pragma once
// The two formulations flying one mission, and the check that they agree (tests of models that
// both formulations share: wind, the ellipsoid).
#include <cmath>
#include <utility>

#include "catch_compat.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/simulation/simulation.hpp"

namespace mslv_test {

/// `m` flown in formulation `f` (a copy of the mission).
inline mslv::Simulation fly_in(mslv::Mission m, mslv::IntegratorSettings::Formulation f) {
  m.integrator.formulation = f;
  mslv::Simulation s(std::move(m));
  s.run();
  return s;
}

/// Same status and events (times within 1e-4 s), final inertial positions within `dr_m` and
/// speeds within `dv_mps`.
inline void check_formulations_agree(const mslv::Simulation& fp, const mslv::Simulation& in, double dr_m = 1.0,
                                     double dv_mps = 1e-3) {
  using namespace mslv;
  REQUIRE(in.status() == fp.status());
  REQUIRE(in.events().size() == fp.events().size());
  for (std::size_t k = 0; k < fp.events().size(); ++k)
    CHECK(std::abs(in.events()[k].t_s - fp.events()[k].t_s) < 1e-4);
  const double w = fp.mission().earth.rotation_radps;
  auto inertial = [&](const Simulation& s) {
    const StateVector& x = s.state();
    return inertial_from_flight_path(s.time_s(), x[kRadius], x[kLongitude], x[kLatitude], x[kSpeed],
                                     x[kFlightPathAngle], x[kHeading], w);
  };
  CHECK((inertial(fp).r_I - inertial(in).r_I).norm() < dr_m);
  CHECK(std::abs(fp.state()[kSpeed] - in.state()[kSpeed]) < dv_mps);
}

}  // namespace mslv_test
