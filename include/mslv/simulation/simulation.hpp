#pragma once
/// The executive every front end drives: load a Mission, then run() or step with advance_to().

#include <memory>
#include <string>
#include <vector>

#include "mslv/analysis/linearisation.hpp"
#include "mslv/analysis/navigation_state.hpp"
#include "mslv/core/state.hpp"
#include "mslv/dynamics/flight_conditions.hpp"
#include "mslv/guidance/external_steering.hpp"
#include "mslv/guidance/sampled_command.hpp"
#include "mslv/simulation/mission.hpp"
#include "mslv/simulation/mission_parameters.hpp"
#include "mslv/simulation/snapshot.hpp"
#include "mslv/simulation/status.hpp"
#include "mslv/simulation/trajectory.hpp"

namespace mslv {

/// Forward sensitivities of a flight with respect to free mission parameters (key paths),
/// carried through every event: the total derivative of the state where the flight ended (an
/// ending event moves with the parameters, and its time derivative is included) and of the
/// maximum dynamic pressure. Derivatives are per unit of each path (per degree for `_deg`).
struct FlightSensitivities {
  std::vector<MissionParameter> parameters;   ///< the free parameters, in column order
  /// d(final state)/d(parameters), kStateSize x n (rows in core/state.hpp order).
  Eigen::Matrix<double, kStateSize, Eigen::Dynamic> final_state;
  Eigen::RowVectorXd final_time_s;            ///< d(t_final)/d(parameters) [s per unit]
  Eigen::RowVectorXd max_q_Pa;                ///< d(max q)/d(parameters) [Pa per unit]
  Eigen::RowVectorXd min_jettison_alt_m;      ///< d(lowest jettison altitude)/d(parameters) [m per unit]
  Eigen::RowVectorXd max_axial_accel_g;       ///< d(max axial load factor)/d(parameters) [g per unit]
  Eigen::RowVectorXd max_alpha_rad;           ///< d(max total angle of attack)/d(parameters) [rad per unit]
  Eigen::RowVectorXd max_q_alpha_Pa_rad;      ///< d(max q alpha)/d(parameters) [Pa rad per unit]
};

/// One flight. Owns its models, integrator and outputs; holds no global state, so any number
/// may run concurrently on different threads. Not itself thread-safe.
class Simulation {
 public:
  /// Validates and builds the models. `external` serves phases whose steering law is
  /// "external" (required if any is). Throws ConfigError.
  explicit Simulation(Mission mission, SteeringCallback external = {});
  /// A flight that also integrates the sensitivities of its state to the mission fields at
  /// `parameters` (key paths, see mission_parameters.hpp; at most kMaxDerivatives). Requires the
  /// flight-path formulation and no external steering. Throws ConfigError for a bad path, a
  /// field that is not differentiable, or a repeated path.
  Simulation(Mission mission, const std::vector<std::string>& parameters);
  /// The flight of `snapshot`, restored (as restore_state); `external` serves its external
  /// phases and must be the same pure function the saved flight used.
  explicit Simulation(const Snapshot& snapshot, SteeringCallback external = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  /// Flies to the end of the flight plan (or another ending). Throws IntegrationError.
  Status run();
  /// Flies until mission time `t_s` or an ending, whichever comes first; recording grid rows
  /// and events on the way. Returns the status (kRunning if not finished).
  Status advance_to(double t_s);
  /// Sets the command a phase with steering law "sampled" flies, held until the next call (a
  /// testbed's zero-order hold: call it at each tick, then advance_to the next). While such a
  /// phase flies, advance_to never integrates past its target; a changed command restarts the
  /// integrator there, an unchanged one costs no restart (the ticks still cut steps). Before the
  /// first call the command is alpha = beta = 0 at full throttle (the row at t = 0, recorded at
  /// construction, shows that). Throws ConfigError for a value out of range.
  void set_command(const SampledCommand& command);
  const SampledCommand& command() const;
  /// How many set_command calls changed the command while a sampled phase flew (the first
  /// command, replacing the default at t = 0, counts).
  long command_changes() const;

  /// Saves this flight at time_s(): restore_state(snapshot), on this or any Simulation, puts it
  /// back so that it continues bit-identically (snapshot.hpp). Cost: a copy of the host-call
  /// log's tail (at most 1023 calls) and of the mission (once per Simulation).
  Snapshot save_state() const;
  /// Replaces this flight by the one saved in `snapshot` (its mission, parameters and calls; the
  /// external steering callback stays this Simulation's). Cost: building the models and
  /// replaying the flight from t = 0. Throws ConfigError (key "snapshot") if the replay does not
  /// reproduce the saved state; this Simulation is then unchanged.
  void restore_state(const Snapshot& snapshot);

  double time_s() const;
  /// Flight-path state at time_s() (see core/state.hpp for the layout).
  const StateVector& state() const;
  /// Derived quantities (air, forces, steering) at time_s().
  FlightConditions flight_conditions() const;
  /// Position, velocity, attitude and specific force at time_s() in the frames a testbed reads
  /// (geodetic, ECI, ECEF, NED, body; analysis/navigation_state.hpp).
  NavigationState navigation() const;
  /// The equations of motion linearised at time_s() about state(): A = df/dx and B = df/du
  /// open loop, and A with the phase's law feeding back (analysis/linearisation.hpp). The first
  /// call makes the vehicle in AutoDiff numbers and keeps it: like the rest of this class, not to
  /// be called on one Simulation from two threads at once.
  Linearisation linearisation() const;
  /// The same about another state `x` at time_s() in the current segment, with the command `u`
  /// (alpha, beta, throttle) held, or the one realised at `x` when `u` is null.
  Linearisation linearisation(const StateVector& x, const std::array<double, kInputSize>* u = nullptr) const;
  int phase_index() const;            ///< 0-based into mission().flight.phases
  const std::string& phase_name() const;
  int stage_index() const;            ///< 0-based lowest attached stage
  Status status() const;
  bool finished() const { return status() != Status::kRunning; }

  const Trajectory& trajectory() const;
  /// Events of the flight, in time order (the last one ends the flight).
  const std::vector<EventRecord>& events() const;
  /// The event table of the outputs: events() followed by the impact of each dropped body that
  /// reached the ground (trigger "drop_impact", in separation order; see Summary::drops).
  std::vector<EventRecord> event_table() const;
  /// Summary of the flight so far (final once finished()).
  Summary summary() const;
  const Mission& mission() const;
  /// Sensitivities of the flight so far (final once finished()); throws ConfigError when the
  /// Simulation was built without parameters.
  FlightSensitivities sensitivities() const;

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
