#pragma once
/// A saved point of a flight (Simulation::save_state): restored, the flight continues
/// bit-identically to the one that was saved. docs/testbed.md, "Snapshots".
///
/// The integrator's step history (the Nordsieck array, the step size and order, the error
/// weights, the root-finding brackets) is not in the state (CVODES keeps it in private memory
/// with no copy operation; mslv's engine follows CVODES step for step), and a flight
/// restarted from its state vector alone takes different steps. A snapshot therefore records
/// what determines the flight: the mission, the free parameters and every host call that acted
/// on it (set_command with a new command, advance_to, run), and restoring replays them into
/// fresh models and integrator. The engine is deterministic, so the replay reproduces every bit;
/// restore_state checks that it did (time, state, phase, status) and throws if not, which can
/// only happen when an external steering callback is not a pure function of its input.
///
/// A snapshot is a value: copies are cheap (the call log is shared in immutable chunks of 1024
/// calls plus a copied tail) and may be restored on any thread, concurrently.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mslv/core/state.hpp"
#include "mslv/guidance/sampled_command.hpp"
#include "mslv/simulation/mission.hpp"
#include "mslv/simulation/status.hpp"

namespace mslv {

namespace detail {
/// One host call that acted on a flight.
struct HostCall {
  enum class Kind { kSetCommand, kAdvance } kind = Kind::kAdvance;
  SampledCommand command;  ///< kSetCommand
  double target_s = 0.0;   ///< kAdvance (infinity: run())
  bool threw = false;      ///< the call ended in an exception (replayed, and the exception ignored)
};

/// Append-only log of host calls: full chunks are frozen and shared between copies.
class HostLog {
 public:
  static constexpr std::size_t kChunk = 1024;
  void push(const HostCall& c) {
    tail_.push_back(c);
    if (tail_.size() == kChunk) {
      chunks_.push_back(std::make_shared<const std::vector<HostCall>>(std::move(tail_)));
      tail_ = {};
    }
  }
  std::size_t size() const { return chunks_.size() * kChunk + tail_.size(); }
  template <class F>
  void for_each(F&& f) const {
    for (const auto& c : chunks_)
      for (const HostCall& h : *c) f(h);
    for (const HostCall& h : tail_) f(h);
  }

 private:
  std::vector<std::shared_ptr<const std::vector<HostCall>>> chunks_;
  std::vector<HostCall> tail_;
};
}  // namespace detail

class Snapshot {
 public:
  double time_s() const { return t_s_; }
  const StateVector& state() const { return x_; }
  int phase_index() const { return phase_; }
  Status status() const { return status_; }
  const Mission& mission() const { return *mission_; }
  /// Host calls the restore replays.
  std::size_t calls() const { return log_.size(); }

 private:
  friend class Simulation;
  std::shared_ptr<const Mission> mission_;
  std::vector<std::string> parameters_;
  detail::HostLog log_;
  double t_s_ = 0.0;
  StateVector x_{};
  int phase_ = 0;
  Status status_ = Status::kRunning;
};

}  // namespace mslv
