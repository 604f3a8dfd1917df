#pragma once
/// Many flights of one mission with parameter changes, keeping only their end-of-flight outputs:
/// sweeps and campaigns at the cost of the bare integration, on every core.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mslv/analysis/sensitivity.hpp"
#include "mslv/simulation/status.hpp"

namespace mslv {

/// Options of run_batch.
struct BatchOptions {
  int threads = 0;  ///< worker threads; 0 = one per hardware thread (never more than the runs)
  /// Called on the calling thread about every `progress_interval_s` with the runs finished and
  /// the total, and once more at the end unless the last report already had them all; returning
  /// false stops the batch (runs not started are left not flown, with the error "not flown:
  /// stopped") and no report follows. Empty: no reports.
  std::function<bool(std::size_t done, std::size_t total)> progress;
  double progress_interval_s = 0.5;  ///< > 0 and <= 1e6 [s]
};

/// Results of run_batch, one row per run (in the order of the value rows).
struct BatchResult {
  std::vector<std::string> parameters;  ///< the key paths, columns of the values
  Eigen::MatrixXd values;               ///< runs x parameters, as given
  /// runs x kFlightOutputCount end-of-flight outputs (FlightOutput order); NaN for a run that
  /// could not be flown.
  Eigen::MatrixXd outputs;
  std::vector<Status> status;           ///< how each run ended (kRunning: not flown, see error)
  std::vector<std::string> error;       ///< "" or why the run could not be flown (bad value, failed integration)
  std::vector<long> steps;              ///< integrator steps of each run
  std::vector<char> alpha_limited;      ///< 1: a steering law held alpha at its alpha_max somewhere
  std::vector<std::vector<DropImpact>> drops;  ///< where each run's dropped bodies came down (Summary::drops)
  Eigen::VectorXd cpu_time_s;           ///< CPU time of each run (building the Simulation and flying it)
  double wall_time_s = 0.0;             ///< of the whole batch
  int threads = 0;                      ///< worker threads used (0 for an empty batch)
  std::size_t failed() const;           ///< runs with an error
};

/// Flies `mission` once per row of `values` (runs x parameters.size()), with the field at each
/// key path set to that row's value (in the path's unit), no trajectory kept
/// (output.record_trajectory = false). Each run is its own Simulation on a worker thread; a run
/// whose values are invalid or whose integration fails is recorded with its error and the batch
/// goes on. Throws ConfigError before any run for an unknown path or a shape mismatch. The results
/// do not depend on the number of threads.
BatchResult run_batch(const Mission& mission, const std::vector<std::string>& parameters,
                      const Eigen::MatrixXd& values, const BatchOptions& options = {});

}  // namespace mslv
