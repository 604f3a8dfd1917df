#pragma once
// Shared by the fuzz targets: a capped run of a mission that loaded, so that whatever the loader
// accepts is also flown (briefly) under the sanitizers.
#include <algorithm>

#include "mslv/core/errors.hpp"
#include "mslv/simulation/mission.hpp"
#include "mslv/simulation/simulation.hpp"

namespace mslv_fuzz {

/// Flies `m` for at most 2 000 steps and 2 000 s of mission time; every mslv::Error is an
/// accepted ending (the input was bad in a way only the flight shows), anything else escapes.
inline void capped_run(mslv::Mission m) {
  m.integrator.max_steps = std::min<long>(m.integrator.max_steps, 2000);
  m.flight.max_time_s = std::min(m.flight.max_time_s, 2000.0);
  m.output.dt_s = std::max(m.output.dt_s, 10.0);
  for (auto& p : m.flight.phases)  // a fuzzed mission cannot name a Python steering function
    if (std::holds_alternative<mslv::ExternalSteeringConfig>(p.steering)) p.steering = mslv::GravityTurnConfig{};
  try {
    mslv::Simulation sim(m);
    sim.run();
    (void)sim.summary();
  } catch (const mslv::Error&) {
  }
}

}  // namespace mslv_fuzz
