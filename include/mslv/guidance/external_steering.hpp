#pragma once
/// Steering supplied by the host (a testbed's guidance in the loop).

#include <functional>
#include <utility>

#include "mslv/guidance/steering.hpp"

namespace mslv {

/// Called from the right-hand side, possibly many times per step and at trial states: it must be
/// a pure function of its input (no side effects that change its answers), and thread-safe if the
/// simulation runs on another thread. An exception it throws ends the run: it propagates out of
/// run() / advance_to() unchanged (rethrown after CVODE returns).
using SteeringCallback = std::function<SteeringCommand(const SteeringInput&)>;

class ExternalSteering final : public Steering {
 public:
  explicit ExternalSteering(SteeringCallback cb) : cb_(std::move(cb)) {}
  SteeringCommand command(const SteeringInput& in) const override { return cb_(in); }

 private:
  SteeringCallback cb_;
};

}  // namespace mslv
