#pragma once
/// Bodies the vehicle leaves behind (spent stages, jettisoned items), flown from their
/// separation state to the ground as ballistic flights of their own: the same Earth,
/// atmosphere, gravity and integrator as the vehicle, in the inertial formulation (no
/// singularity when the fall turns vertical), no thrust and no lift (docs/monte-carlo.md).

#include <string>

#include "mslv/core/state.hpp"
#include "mslv/simulation/mission.hpp"
#include "mslv/simulation/status.hpp"

namespace mslv {

/// A body as it left the vehicle.
struct DroppedBody {
  std::string name, kind;  ///< kind: "stage" or "item"
  double t_s = 0.0;        ///< separation time (mission clock)
  StateVector x{};         ///< vehicle state at separation (flight-path layout; the mass is ignored)
  double mass_kg = 0.0;
  double area_m2 = 0.0;
  AerodynamicsConfig aerodynamics;  ///< its drag model (lift is not flown)
  double cd = 0.0;         ///< the constant C_D in `aerodynamics`, NaN when it is a stage's own model
};

/// Flights of dropped bodies end at altitude 0 or after this long (an orbiting body).
inline constexpr double kDropMaxFlightTime_s = 6.0 * 3600.0;

/// The mission of `body`'s flight to the ground (its clock starts at separation).
Mission drop_mission(const Mission& parent, const DroppedBody& body);
/// Flies `body` to the ground and reports where it came down. Never throws for a body that
/// cannot be flown (the DropImpact says why).
DropImpact fly_drop_body(const Mission& parent, const DroppedBody& body);

}  // namespace mslv
