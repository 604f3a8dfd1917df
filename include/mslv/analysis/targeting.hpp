#pragma once
/// Targeting: free mission parameters (key paths, with bounds) moved until end conditions on
/// the flight are met (e.g. perigee = apogee = 500 km, an inclination). A damped Newton
/// (Levenberg-Marquardt) iteration on the exact Jacobian of a sensitivity run; each accepted
/// point's run gives the next Jacobian for free. See docs/targeting.md.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mslv/analysis/sensitivity.hpp"
#include "mslv/simulation/mission.hpp"

namespace mslv {

/// A mission field the solver may move, with bounds in the path's unit.
struct FreeParameter {
  std::string path;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

/// An end condition: `output` must equal `value` to within `tolerance` (output units; 0 =
/// the default of docs/targeting.md: 100 m for altitudes and lengths, 0.01 m/s, 1e-4 deg,
/// 1e-6 for eccentricity, 0.01 kg, 1 Pa, 1 ms).
struct TargetCondition {
  FlightOutput output = FlightOutput::kPerigeeAltitude;
  double value = 0.0;
  double tolerance = 0.0;
};

struct TargetOptions {
  int max_iterations = 30;
  /// Jacobian: exact (sensitivity run) or forward differences (one plain run per parameter;
  /// for comparison, bench/).
  enum class Jacobian { kExact, kFiniteDifference } jacobian = Jacobian::kExact;
  double initial_damping = 1e-3;  ///< Levenberg-Marquardt lambda at the start
};

/// One iteration as reported to the progress callback and kept in the history.
struct TargetIteration {
  int iteration = 0;
  Eigen::VectorXd parameters;     ///< in the paths' units
  Eigen::VectorXd outputs;        ///< the targeted outputs
  Eigen::VectorXd residuals;      ///< outputs - targets, in output units
  double scaled_norm = 0.0;       ///< |residual / tolerance| (converged at <= 1 per condition)
  double step_norm = 0.0;         ///< scaled size of the step that led here
  double damping = 0.0;
  std::string status;             ///< the flight's ending (status_name)
};

struct TargetResult {
  bool converged = false;
  std::string message;            ///< what was reached, or why not (with the shortfall)
  Mission mission;                ///< the mission with the solved parameters
  std::vector<TargetIteration> history;
  SensitivityReport report;       ///< outputs (and Jacobian) at the solution
  int runs = 0;                   ///< flights simulated
  double cpu_time_s = 0.0;        ///< of those flights
};

/// Solves. Throws ConfigError for bad paths, bounds, tolerances or an unknown output (before
/// any run); IntegrationError if a flight's integration fails. An unreachable target is not an
/// exception: `converged` is false and `message` says how close the best flight came.
TargetResult solve_targets(const Mission& mission, const std::vector<FreeParameter>& free,
                           const std::vector<TargetCondition>& conditions, const TargetOptions& options = {},
                           const std::function<void(const TargetIteration&)>& progress = {});

/// Solves the mission's own [target] section (Mission::target; options.max_iterations from it).
/// Throws ConfigError when the mission has none.
TargetResult solve_targets(const Mission& mission, TargetOptions options = {},
                           const std::function<void(const TargetIteration&)>& progress = {});

/// Default tolerance of an output (see TargetCondition).
double default_target_tolerance(FlightOutput output);

}  // namespace mslv
