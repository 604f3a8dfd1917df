#pragma once
/// The executive every front end drives: load a Mission, then run() or step with advance_to().

#include <memory>
#include <string>
#include <vector>

#include "mslv/core/state.hpp"
#include "mslv/dynamics/flight_conditions.hpp"
#include "mslv/guidance/external_steering.hpp"
#include "mslv/simulation/mission.hpp"
#include "mslv/simulation/status.hpp"
#include "mslv/simulation/trajectory.hpp"

namespace mslv {

/// One flight. Owns its models, integrator and outputs; holds no global state, so any number
/// may run concurrently on different threads. Not itself thread-safe.
class Simulation {
 public:
  /// Validates and builds the models. `external` serves phases whose steering law is
  /// "external" (required if any is). Throws ConfigError.
  explicit Simulation(Mission mission, SteeringCallback external = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  /// Flies to the end of the flight plan (or another ending). Throws IntegrationError.
  Status run();
  /// Flies until mission time `t_s` or an ending, whichever comes first; recording grid rows
  /// and events on the way. Returns the status (kRunning if not finished).
  Status advance_to(double t_s);

  double time_s() const;
  /// Flight-path state at time_s() (see core/state.hpp for the layout).
  const StateVector& state() const;
  /// Derived quantities (air, forces, steering) at time_s().
  FlightConditions flight_conditions() const;
  int phase_index() const;            ///< 0-based into mission().flight.phases
  const std::string& phase_name() const;
  int stage_index() const;            ///< 0-based lowest attached stage
  Status status() const;
  bool finished() const { return status() != Status::kRunning; }

  const Trajectory& trajectory() const;
  const std::vector<EventRecord>& events() const;
  /// Summary of the flight so far (final once finished()).
  Summary summary() const;
  const Mission& mission() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience: builds a Simulation and runs it.
inline Simulation simulate(const Mission& mission, SteeringCallback external = {}) {
  Simulation sim(mission, std::move(external));
  sim.run();
  return sim;
}

}  // namespace mslv
