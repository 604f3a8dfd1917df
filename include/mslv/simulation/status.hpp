#pragma once
/// How a flight ended, the events met on the way, and the run summary.

#include <limits>
#include <string>
#include <vector>

#include "mslv/analysis/orbit.hpp"
#include "mslv/simulation/integrator.hpp"

namespace mslv {

/// Expected endings of a flight (failures of the numerics are IntegrationError instead).
enum class Status {
  kRunning,     ///< not finished yet (stepping API)
  kOrbit,       ///< flight plan completed, perigee above flight.min_perigee_altitude_m
  kSuborbital,  ///< flight plan completed, perigee below it
  kImpact,      ///< altitude fell through flight.impact_altitude_m
  kStalled,     ///< speed fell below 1 m/s outside the vertical rise (falls back)
  kTimeLimit,   ///< flight.max_time_s reached
  kNoLiftoff    ///< thrust below weight on the pad
};

inline const char* status_name(Status s) {
  switch (s) {
    case Status::kRunning: return "running";
    case Status::kOrbit: return "orbit";
    case Status::kSuborbital: return "suborbital";
    case Status::kImpact: return "impact";
    case Status::kStalled: return "stalled";
    case Status::kTimeLimit: return "time_limit";
    case Status::kNoLiftoff: return "no_liftoff";
  }
  return "?";
}

/// One event: a phase ending, a stage separating, an item jettisoned, the flight terminating;
/// in the event table also a dropped body reaching the ground (Simulation::event_table).
/// "before"/"after" values bracket the discontinuity (the paper's hidden jump at separation).
struct EventRecord {
  std::string name;                 ///< e.g. "stage1 burn end", "jettison fairing"
  std::string trigger;              ///< trigger that fired (trigger_name)
  double t_s = 0.0;
  std::string phase_before, phase_after;
  int stage_before = 0, stage_after = 0;  ///< 1-based; 0 = none
  double alt_m = 0.0, speed_mps = 0.0, gamma_rad = 0.0, downrange_m = 0.0;
  double lat_rad = 0.0, lon_rad = 0.0;  ///< latitude geocentric on a sphere, geodetic on an ellipsoid (as alt_m)
  double mass_before_kg = 0.0, mass_after_kg = 0.0;
  double alpha_before_rad = 0.0, alpha_after_rad = 0.0;
  double gamma_rate_before_radps = 0.0, gamma_rate_after_radps = 0.0;
  double thrust_before_N = 0.0, thrust_after_N = 0.0;
};

/// Delta-v budget [m/s], closed in the Earth-relative frame:
/// relative speed gain = ideal - gravity - drag - steering - back-pressure + frame terms.
struct LossBudget {
  double ideal_mps = 0.0, gravity_mps = 0.0, drag_mps = 0.0, steering_mps = 0.0, back_pressure_mps = 0.0;
  /// Of gravity_mps, what accrued in coasting phases (engine off); gravity_mps minus it is the
  /// loss of the burns, the figure published loss budgets give.
  double gravity_coast_mps = 0.0;
  double frame_mps = 0.0;                ///< rotating-frame (centrifugal) and north-gravity terms of dV/dt
  double relative_speed_gain_mps = 0.0;  ///< V at the end minus V at the start
  double inertial_speed_gain_mps = 0.0;  ///< |v_I| at the end minus at the start (for reference)
  /// Integration error of the budget (zero up to the tolerance).
  double residual_mps() const {
    return ideal_mps - gravity_mps - drag_mps - steering_mps - back_pressure_mps + frame_mps - relative_speed_gain_mps;
  }
};

/// Where a body the vehicle left behind (a spent stage, a jettisoned item) came down, flown
/// ballistically from its separation state to altitude 0 (simulation/drop_body.hpp).
struct DropImpact {
  std::string name;   ///< the stage's or item's name
  std::string kind;   ///< "stage" or "item"
  double separation_t_s = 0.0, separation_alt_m = 0.0;
  /// The rest of the state it separated with: position, Earth-relative speed and direction.
  double separation_lat_rad = 0.0, separation_lon_rad = 0.0, separation_speed_mps = 0.0;
  double separation_gamma_rad = 0.0, separation_chi_rad = 0.0;
  double mass_kg = 0.0, area_m2 = 0.0;
  double cd = std::numeric_limits<double>::quiet_NaN();  ///< constant C_D flown; NaN: the stage's own model
  bool impacted = false;   ///< reached the ground (else see message; the values below are NaN)
  std::string message;     ///< why it did not (orbit, time limit, failed integration), "" if it did
  double t_s = std::numeric_limits<double>::quiet_NaN();  ///< impact time (mission clock)
  double lat_rad = std::numeric_limits<double>::quiet_NaN(), lon_rad = std::numeric_limits<double>::quiet_NaN();
  double speed_mps = std::numeric_limits<double>::quiet_NaN();  ///< Earth-relative speed at impact
  double gamma_rad = std::numeric_limits<double>::quiet_NaN();  ///< flight-path angle at impact
  /// Great-circle distance from the launch site to the impact point, on the sphere [m].
  double range_m = std::numeric_limits<double>::quiet_NaN();
};

struct Extremum {
  double value = 0.0, t_s = 0.0, alt_m = 0.0;
};

struct Summary {
  Status status = Status::kRunning;
  std::string message;
  double t_final_s = 0.0;
  std::string final_phase;
  // state at the end of the flight (injection when status == kOrbit); altitude and latitude
  // above the sphere, or geodetic on an ellipsoid
  double alt_m = 0.0, lat_rad = 0.0, lon_rad = 0.0, speed_mps = 0.0, inertial_speed_mps = 0.0;
  double gamma_rad = 0.0, chi_rad = 0.0, mass_kg = 0.0, downrange_m = 0.0;
  OrbitElements orbit;
  double perigee_alt_m = 0.0, apogee_alt_m = 0.0;
  /// With a launch epoch (launch.epoch_utc, else "" and NaN): the node's right ascension from
  /// the mean equinox of date [rad] and the local mean solar time of the ascending node [h].
  std::string epoch_utc;
  double raan_of_date_rad = std::numeric_limits<double>::quiet_NaN();
  double ltan_h = std::numeric_limits<double>::quiet_NaN();
  LossBudget losses;
  Extremum max_q_Pa, max_axial_accel_g;
  /// Maximum free-molecular heat flux where the flow is rarefied (Knudsen >= 0.01), and maximum
  /// stagnation-point (Sutton-Graves) heat flux where it is continuum [W/m^2].
  Extremum max_heat_flux_Wpm2, max_stagnation_heat_flux_Wpm2;
  /// Maxima of the total angle of attack [rad] and of q times it [Pa rad], sampled at output
  /// rows and events (the path constraints of docs/targeting.md).
  Extremum max_alpha_rad, max_q_alpha_Pa_rad;
  /// Lowest altitude at which an item (fairing, ...) was jettisoned [m]; +infinity if none was.
  double min_jettison_alt_m = std::numeric_limits<double>::infinity();
  double first_alpha_limited_t_s = -1.0;  ///< first time alpha hit alpha_max (-1: never)
  long alpha_limited_rows = 0;
  double alpha_limited_s = 0.0;  ///< time between consecutive output rows both at the limit [s]
  IntegratorStats integrator;
  double cpu_time_s = 0.0;
  /// Drop points of the bodies left behind, in the order they separated (empty when
  /// output.drop_impacts is off, and until the flight has finished).
  std::vector<DropImpact> drops;
  /// Once finished: what looks wrong in the plan (a stage never ignited, a plan ended short of
  /// orbit with propellant left, a jettison item never dropped, alpha at its limit for long, an orbit ended inside
  /// the atmosphere), one sentence each; docs/outputs.md.
  std::vector<std::string> warnings;
};

}  // namespace mslv
