// The flight executive: phases, events, integrator restarts, recording.
#include "mslv/simulation/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>

#include "mslv/analysis/orbit.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/dynamics/flight_path_eom.hpp"
#include "mslv/dynamics/inertial_eom.hpp"
#include "mslv/simulation/integrator.hpp"
#include "mslv/simulation/model_factory.hpp"

namespace mslv {
namespace {

/// A root function of the current segment and what it means.
struct RootSpec {
  enum class Source { kPhaseEnd, kDepletion, kJettison, kImpact, kStall };
  Source source = Source::kPhaseEnd;
  Trigger trigger;
  int jettison_event = -1;
};

int direction_of(Trigger::Kind k) {
  switch (k) {
    case Trigger::Kind::kDuration:
    case Trigger::Kind::kTime:
    case Trigger::Kind::kAltitude:
    case Trigger::Kind::kSpeed:
    case Trigger::Kind::kApogeeAltitude:
    case Trigger::Kind::kPerigeeAltitude:
      return +1;
    default:
      return -1;
  }
}

/// A number for messages, with `digits` decimals.
std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

struct Simulation::Impl final : OdeSystem {
  Mission mission;
  SteeringCallback external;
  Environment env;
  double orbit_mu = 0.0;   // gravitational parameter of the Keplerian elements (model_factory.hpp)
  Vehicle vehicle;
  std::unique_ptr<Steering> steering;
  FlightSegment seg;

  std::vector<double> propellant_left_kg, ignition_time_s, ignition_mass_kg;
  std::vector<char> ignited, item_attached, jettison_fired;
  int phase = 0, stage = 0;

  double t = 0.0;          // time of the published state
  StateVector x{};
  double t_int = 0.0;      // integrator's time (>= t)
  StateVector x_int{};     // integrator's state, in the variables of the formulation
  bool inertial_form = false;   // formulation: inertial Cartesian (else flight-path)
  double hold_heading = 0.0;  // heading held by the current vertical-rise phase
  bool holding = false;       // the current phase is a vertical rise
  bool zero_attitude = false; // the current law flies alpha = beta = 0 (gravity turn, or the plan is over)
  enum class Pending { kNone, kRoot, kStop } pending = Pending::kNone;

  std::vector<RootSpec> roots_spec;
  std::vector<int> root_dirs, roots_found;
  std::unique_ptr<Integrator> integrator;

  Trajectory trajectory;
  std::vector<EventRecord> events;
  long next_row = 1;
  Status status = Status::kRunning;
  std::string message;

  Extremum max_q, max_g, max_heat;
  double step_start_q = 0.0, step_start_heat = 0.0;  // loads at the start of the integrator's step
  bool step_start_loads_valid = false;
  double t_step_start = 0.0;
  long steps_taken = 0;  // start of the integrator's last step (dense output valid after it)
  double first_alpha_limited_t = -1.0;
  long alpha_limited_rows = 0;
  double initial_inertial_speed = 0.0;
  double cpu_s = 0.0;

  // ---- OdeSystem ----------------------------------------------------------------------
  void rhs(double tt, const double* y, double* ydot) override {
    if (!inertial_form) {
      const FlightConditions fc = compute_flight_conditions(kinematic_state(tt, y), seg, env);
      flight_path_derivatives(fc, env, ydot);
      return;
    }
    StateVector yi;
    std::copy(y, y + kStateSize, yi.begin());
    const StateVector x_fp = flight_path(tt, yi);
    const FlightConditions fc = compute_flight_conditions(kinematic_state(tt, x_fp.data()), seg, env);
    inertial_derivatives(fc, env, yi, ydot);
  }

  void roots(double tt, const double* y, double* g) override {
    if (!inertial_form) {
      for (std::size_t i = 0; i < roots_spec.size(); ++i) g[i] = root_value(roots_spec[i], tt, y);
      return;
    }
    StateVector yi;
    std::copy(y, y + kStateSize, yi.begin());
    const StateVector x_fp = flight_path(tt, yi);
    for (std::size_t i = 0; i < roots_spec.size(); ++i) g[i] = root_value(roots_spec[i], tt, x_fp.data());
  }

  /// Flight-path view of an integrator state (identity for the flight-path formulation). In a
  /// vertical rise the inertial form is constrained to the local vertical: gamma is 90 deg, the
  /// heading the held one and the speed signed (negative when falling back), as in the
  /// flight-path form.
  StateVector flight_path(double tt, const StateVector& y) const {
    if (!inertial_form) return y;
    StateVector x_fp = flight_path_state_from_inertial(tt, y, env.earth.rotation_radps, hold_heading);
    if (holding) {
      x_fp[kSpeed] *= std::sin(x_fp[kFlightPathAngle]);
      x_fp[kFlightPathAngle] = 0.5 * kPi;
      x_fp[kHeading] = hold_heading;
    }
    return x_fp;
  }
  /// Integrator state of a flight-path state.
  StateVector integrator_state(double tt, const StateVector& x_fp) const {
    return inertial_form ? inertial_state_from_flight_path(tt, x_fp, env.earth.rotation_radps) : x_fp;
  }
  /// Dense output at `tt`, in flight-path variables.
  StateVector interpolate_flight_path(double tt) const {
    StateVector y{};
    integrator->interpolate(tt, y.data());
    return flight_path(tt, y);
  }

  double root_value(const RootSpec& rs, double tt, const double* y) const {
    const double alt = y[kRadius] - env.earth.radius_m;
    const double v = y[kSpeed];
    const double val = rs.trigger.value;
    switch (rs.trigger.kind) {
      case Trigger::Kind::kDepletion: return y[kMass] - seg.burnout_mass_kg;
      case Trigger::Kind::kDuration: return tt - (seg.phase_start_time_s + val);
      case Trigger::Kind::kTime: return tt - val;
      case Trigger::Kind::kAltitude: return alt - val;
      case Trigger::Kind::kSpeed: return v - val;
      case Trigger::Kind::kDynamicPressureBelow:
        return 0.5 * env.atmosphere->sample(alt).density_kgpm3 * v * v - val;
      case Trigger::Kind::kHeatFluxBelow:
        return 0.5 * env.atmosphere->sample(alt).density_kgpm3 * std::abs(v) * v * v - val;
      case Trigger::Kind::kApogee: return std::sin(y[kFlightPathAngle]);
      case Trigger::Kind::kApogeeAltitude: {
        const OrbitElements o = orbit_elements(inertial(tt, y), orbit_mu);
        const double ra = std::isfinite(o.apoapsis_radius_m) ? o.apoapsis_radius_m : 1e15;
        return ra - env.earth.radius_m - val;
      }
      case Trigger::Kind::kPerigeeAltitude: {
        const OrbitElements o = orbit_elements(inertial(tt, y), orbit_mu);
        return o.periapsis_radius_m - env.earth.radius_m - val;
      }
      case Trigger::Kind::kImpact: return alt - (val - 1e-3);  // 1 mm margin: rounding on the pad
      case Trigger::Kind::kStall: return v - val;
    }
    return 1.0;
  }

  InertialState inertial(double tt, const double* y) const {
    return inertial_from_flight_path(tt, y[kRadius], y[kLongitude], y[kLatitude], y[kSpeed],
                                     y[kFlightPathAngle], y[kHeading], env.earth.rotation_radps);
  }

  // ---- set-up --------------------------------------------------------------------------
  Impl(Mission m, SteeringCallback ext) : mission(std::move(m)), external(std::move(ext)) {
    try {
      validate(mission);
    } catch (const ConfigError& e) {  // edited after loading (code, --dt): name the file, no line
      if (mission.source_file.empty() || !e.file().empty()) throw;
      throw ConfigError(e.detail(), mission.source_file, e.key(), 0);
    }
    for (std::size_t i = 0; i < mission.flight.phases.size(); ++i)
      if (std::holds_alternative<ExternalSteeringConfig>(mission.flight.phases[i].steering) && !external)
        throw ConfigError("steering law 'external' needs a callback given to the Simulation", mission.source_file,
                          "flight.phase[" + std::to_string(i + 1) + "].steering.law");
    env = make_environment(mission);
    orbit_mu = keplerian_mu(mission);
    vehicle = make_vehicle(mission.vehicle);
    const std::size_t ns = vehicle.stages.size();
    for (const auto& s : vehicle.stages) propellant_left_kg.push_back(s.propellant_mass_kg);
    ignition_time_s.assign(ns, 0.0);
    ignition_mass_kg.assign(ns, 0.0);
    ignited.assign(ns, 0);
    item_attached.assign(vehicle.jettison_items.size(), 1);
    jettison_fired.assign(mission.flight.jettison_events.size(), 0);

    const LaunchSite& ls = mission.launch;
    x.fill(0.0);
    x[kRadius] = env.earth.radius_m + ls.altitude_m;
    x[kLongitude] = ls.longitude_rad;
    x[kLatitude] = ls.latitude_rad;
    x[kSpeed] = ls.speed_mps;
    x[kFlightPathAngle] = ls.flight_path_angle_rad;
    x[kHeading] = ls.azimuth_rad;
    x[kMass] = vehicle.liftoff_mass_kg();
    initial_inertial_speed = inertial(0.0, x.data()).v_I.norm();

    inertial_form = mission.integrator.formulation == IntegratorSettings::Formulation::kInertial;
    hold_heading = ls.azimuth_rad;
    std::vector<double> atol(kStateSize);
    for (std::size_t i = 0; i < kStateSize; ++i)
      atol[i] = mission.integrator.rtol * mission.integrator.atol_scale * (inertial_form ? kInertialStateScale[i] : kStateScale[i]);
    atol[kMass] *= std::max(1.0, 1e-3 * x[kMass]);
    integrator = std::make_unique<Integrator>(*this, kStateSize, mission.integrator, atol);

    begin_phase();
    if (status == Status::kRunning && ls.speed_mps == 0.0) check_liftoff();
    if (status == Status::kRunning || trajectory.rows() == 0) record_row(0);
  }

  void check_liftoff() {
    const FlightConditions fc = conditions(t, x);
    StateVector xd{};
    flight_path_derivatives(fc, env, xd.data());
    if (xd[kSpeed] > 0.0) return;
    const double weight = x[kMass] * fc.gravity.radial_mps2;
    status = Status::kNoLiftoff;
    message = "cannot lift off: thrust " + fixed(fc.thrust_N, 0) + " N against weight " +
              fixed(weight, 0) + " N (T/W = " + fixed(fc.thrust_N / weight, 3) +
              ") in phase '" + phase_cfg().name + "'";
  }

  const PhaseConfig& phase_cfg() const { return mission.flight.phases[static_cast<std::size_t>(phase)]; }

  FlightConditions conditions(double tt, const StateVector& y) const {
    return compute_flight_conditions(kinematic_state(tt, y.data()), seg, env);
  }

  void begin_phase() {
    const PhaseConfig& p = phase_cfg();
    const auto s = static_cast<std::size_t>(stage);
    x[kFlightPathAngle] -= p.pitch_kick_rad;
    holding = std::holds_alternative<VerticalRiseConfig>(p.steering);
    zero_attitude = std::holds_alternative<GravityTurnConfig>(p.steering);
    if (holding) hold_heading = x[kHeading];
    seg.phase_start_time_s = t;
    seg.thrusting = p.thrust;
    seg.stage = &vehicle.stages[s];
    if (p.thrust && !ignited[s]) {
      ignited[s] = 1;
      ignition_time_s[s] = t;
      ignition_mass_kg[s] = x[kMass];
    }
    seg.ignition_time_s = ignited[s] ? ignition_time_s[s] : t;
    seg.stage_ignition_mass_kg = ignited[s] ? ignition_mass_kg[s] : x[kMass];
    seg.burnout_mass_kg = x[kMass] - propellant_left_kg[s];
    SteeringStart start{t, x[kFlightPathAngle], &external};
    steering = make_steering(p.steering, start);
    seg.steering = steering.get();

    roots_spec.clear();
    bool immediate = false;
    Trigger immediate_trigger;
    for (const Trigger& tr : p.end) {
      roots_spec.push_back({RootSpec::Source::kPhaseEnd, tr, -1});
      const bool passed = (tr.kind == Trigger::Kind::kDuration && tr.value <= 0.0) ||
                          (tr.kind == Trigger::Kind::kTime && tr.value <= t);
      if (passed && !immediate) { immediate = true; immediate_trigger = tr; }
    }
    if (p.thrust) {
      roots_spec.push_back({RootSpec::Source::kDepletion, {Trigger::Kind::kDepletion, 0.0}, -1});
      if (propellant_left_kg[s] <= 0.0 && !immediate) {
        immediate = true;
        immediate_trigger = {Trigger::Kind::kDepletion, 0.0};
      }
    }
    for (std::size_t j = 0; j < mission.flight.jettison_events.size(); ++j)
      if (!jettison_fired[j])
        roots_spec.push_back({RootSpec::Source::kJettison, mission.flight.jettison_events[j].when, static_cast<int>(j)});
    roots_spec.push_back({RootSpec::Source::kImpact, {Trigger::Kind::kImpact, mission.flight.impact_altitude_m}, -1});
    if (!std::holds_alternative<VerticalRiseConfig>(p.steering))
      roots_spec.push_back({RootSpec::Source::kStall, {Trigger::Kind::kStall, 1.0}, -1});
    restart_integrator();
    if (immediate) {
      const auto before = snapshot();
      end_phase(trigger_name(immediate_trigger.kind), before);
    }
  }

  struct Snapshot {
    FlightConditions fc;
    StateVector xdot{};
    const std::string* phase_name = nullptr;
    int stage = 0;
  };
  Snapshot snapshot() const {
    Snapshot sn;
    sn.fc = conditions(t, x);
    flight_path_derivatives(sn.fc, env, sn.xdot.data());
    sn.phase_name = &phase_cfg().name;
    sn.stage = stage + 1;
    return sn;
  }

  EventRecord make_record(const std::string& name, const std::string& trigger, const Snapshot& before) const {
    EventRecord e;
    e.name = name;
    e.trigger = trigger;
    e.t_s = t;
    e.phase_before = *before.phase_name;
    e.stage_before = before.stage;
    e.alt_m = before.fc.alt_m;
    e.speed_mps = x[kSpeed];
    e.gamma_rad = before.fc.x.gamma_rad;
    e.downrange_m = x[kDownrange];
    e.mass_before_kg = before.fc.x.mass_kg;
    e.alpha_before_rad = before.fc.alpha_rad;
    e.gamma_rate_before_radps = before.xdot[kFlightPathAngle];
    e.thrust_before_N = before.fc.thrust_N;
    return e;
  }

  void complete_record(EventRecord& e) const {
    e.mass_after_kg = x[kMass];
    e.stage_after = stage + 1;
    const Snapshot after = snapshot();
    e.phase_after = status == Status::kRunning ? *after.phase_name : "";
    e.alpha_after_rad = after.fc.alpha_rad;
    e.gamma_rate_after_radps = after.xdot[kFlightPathAngle];
    e.thrust_after_N = after.fc.thrust_N;
  }

  void drop_item(std::size_t item) {
    if (!item_attached[item]) return;
    item_attached[item] = 0;
    const double mu_before = 1.0 - x[kMass] / seg.stage_ignition_mass_kg;
    x[kMass] -= vehicle.jettison_items[item].mass_kg;
    seg.burnout_mass_kg -= vehicle.jettison_items[item].mass_kg;
    // The mass fraction measures propellant burned: keep it continuous across the drop, so a
    // gamma(mu) program does not jump.
    seg.stage_ignition_mass_kg = x[kMass] / (1.0 - mu_before);
    const auto s = static_cast<std::size_t>(stage);
    if (ignited[s]) ignition_mass_kg[s] = seg.stage_ignition_mass_kg;
  }

  std::size_t item_index(const std::string& name) const {
    for (std::size_t i = 0; i < vehicle.jettison_items.size(); ++i)
      if (vehicle.jettison_items[i].name == name) return i;
    return 0;  // validated: cannot happen
  }

  /// Ends the current phase (actions, next phase or end of the plan).
  void end_phase(const std::string& trigger, const Snapshot& before) {
    const PhaseConfig& p = phase_cfg();
    const auto s = static_cast<std::size_t>(stage);
    if (seg.thrusting) propellant_left_kg[s] = std::max(0.0, x[kMass] - seg.burnout_mass_kg);
    EventRecord rec = make_record(p.name + " end", trigger, before);
    for (const auto& item : p.jettison) drop_item(item_index(item));
    if (p.separate) {
      x[kMass] -= vehicle.stages[s].inert_mass_kg + propellant_left_kg[s];
      propellant_left_kg[s] = 0.0;
      ++stage;
      rec.name = p.name + " end, " + vehicle.stages[s].name + " separation";
    }
    const std::size_t event_index = events.size();
    if (p.terminate || static_cast<std::size_t>(phase) + 1 >= mission.flight.phases.size()) {
      finish_plan();
      complete_record(rec);
      events.push_back(std::move(rec));
      return;
    }
    ++phase;
    events.push_back(rec);
    begin_phase();  // may recurse through immediate endings, appending later events
    complete_record(events[event_index]);
  }

  void finish_plan() {
    // The flight plan is over: engine off, no steering, the stack as it now is (final rows).
    seg.thrusting = false;
    seg.stage = &vehicle.stages[static_cast<std::size_t>(stage)];
    steering = make_steering(GravityTurnConfig{}, {t, x[kFlightPathAngle], nullptr});
    seg.steering = steering.get();
    holding = false;
    zero_attitude = true;
    const OrbitElements o = orbit_elements(inertial(t, x.data()), orbit_mu);
    const double hp = o.periapsis_radius_m - env.earth.radius_m;
    const bool closed = o.eccentricity < 1.0;
    status = closed && hp > mission.flight.min_perigee_altitude_m ? Status::kOrbit : Status::kSuborbital;
    message = status == Status::kOrbit
                  ? "orbit reached: perigee " + fixed(hp / 1000.0, 3) + " km, apogee " +
                        fixed((o.apoapsis_radius_m - env.earth.radius_m) / 1000.0, 3) + " km"
                  : "flight plan completed without orbit: perigee altitude " + fixed(hp / 1000.0, 1) +
                        " km (orbit needs > " + fixed(mission.flight.min_perigee_altitude_m / 1000.0, 1) + " km)";
  }

  // ---- stepping ------------------------------------------------------------------------
  void handle_root() {
    const Snapshot before = snapshot();
    track_extrema_at(before.fc, before.xdot);
    const std::size_t first_event = events.size();
    record_row(static_cast<int>(first_event) + 1, &before, -1);
    bool phase_ended = false;
    std::string phase_trigger;
    for (std::size_t i = 0; i < roots_spec.size(); ++i) {
      if (roots_found[i] == 0) continue;
      const RootSpec& rs = roots_spec[i];
      switch (rs.source) {
        case RootSpec::Source::kImpact:
          if (status == Status::kRunning) {
            status = Status::kImpact;
            message = "ground impact at t = " + fixed(t, 3) + " s, downrange " +
                      fixed(x[kDownrange] / 1000.0, 3) + " km, in phase '" + phase_cfg().name + "'";
            EventRecord e = make_record("impact", "impact", before);
            complete_record(e);
            events.push_back(e);
          }
          break;
        case RootSpec::Source::kStall:
          if (status == Status::kRunning) {
            status = Status::kStalled;
            message = "speed fell below 1 m/s at t = " + fixed(t, 3) + " s, altitude " +
                      fixed(before.fc.alt_m / 1000.0, 3) + " km, in phase '" + phase_cfg().name +
                      "': the vehicle falls back";
            EventRecord e = make_record("stall", "stall", before);
            complete_record(e);
            events.push_back(e);
          }
          break;
        case RootSpec::Source::kJettison: {
          const auto j = static_cast<std::size_t>(rs.jettison_event);
          jettison_fired[j] = 1;
          const std::string& item = mission.flight.jettison_events[j].item;
          EventRecord e = make_record("jettison " + item, trigger_name(rs.trigger.kind), before);
          drop_item(item_index(item));
          e.mass_after_kg = x[kMass];
          events.push_back(e);
          break;
        }
        case RootSpec::Source::kPhaseEnd:
        case RootSpec::Source::kDepletion:
          if (!phase_ended) {
            phase_ended = true;
            phase_trigger = trigger_name(rs.trigger.kind);
          }
          break;
      }
    }
    if (status == Status::kRunning) {
      if (phase_ended) {
        end_phase(phase_trigger, before);
      } else {  // jettison only: restart with the new mass and without the fired root
        restart_same_phase();
      }
    }
    for (std::size_t e = first_event; e < events.size(); ++e)
      if (events[e].phase_after.empty() && status == Status::kRunning) complete_record(events[e]);
    record_row(static_cast<int>(first_event) + 1, nullptr, +1);
  }

  /// Re-initialises the integrator after a jettison (mass jump), keeping the phase.
  void restart_same_phase() {
    std::vector<RootSpec> kept;
    for (const auto& rs : roots_spec)
      if (rs.source != RootSpec::Source::kJettison || !jettison_fired[static_cast<std::size_t>(rs.jettison_event)])
        kept.push_back(rs);
    roots_spec = kept;
    restart_integrator();
  }

  /// Restarts the integrator at (t, x) with the current root functions: every discontinuity
  /// (phase change, separation, jettison) goes through here.
  void restart_integrator() {
    root_dirs.clear();
    for (const auto& rs : roots_spec) root_dirs.push_back(direction_of(rs.trigger.kind));
    roots_found.assign(roots_spec.size(), 0);
    x_int = integrator_state(t, x);
    integrator->reset(t, x_int.data(), root_dirs);
    t_int = t;
    pending = Pending::kNone;
    step_start_loads_valid = false;
  }

  void track_extrema_at(const FlightConditions& fc, const StateVector&) {
    double axial = 0.0, normal = 0.0;
    body_accelerations(fc, axial, normal);
    const double g = axial / mission.earth.g0_mps2;
    if (g > max_g.value) max_g = {g, fc.x.t_s, fc.alt_m};
    if (fc.q_Pa > max_q.value) max_q = {fc.q_Pa, fc.x.t_s, fc.alt_m};
    if (fc.heat_flux_Wpm2 > max_heat.value) max_heat = {fc.heat_flux_Wpm2, fc.x.t_s, fc.alt_m};
    if (fc.alpha_limited && first_alpha_limited_t < 0.0) first_alpha_limited_t = fc.x.t_s;
  }

  /// Dynamic pressure and free-molecular heat flux [Pa, W/m^2] and altitude of a flight-path state.
  void air_loads(const StateVector& xs, double& q, double& heat, double& alt) const {
    alt = xs[kRadius] - env.earth.radius_m;
    const double v = xs[kSpeed];
    q = 0.5 * env.atmosphere->sample(alt).density_kgpm3 * v * v;
    heat = q * std::abs(v);
  }

  /// After each step: maxima of q and heat flux over the step. Sampled at the step's end and
  /// middle (dense output); when the middle beats both ends the peak is inside the step and is
  /// located by golden-section search on the dense output (robust at kinks such as the
  /// tropopause, where q has no smooth vertex).
  void track_step_maxima() {
    const double t0 = t_step_start, t1 = t_int;
    double q1 = 0.0, h1 = 0.0, a1 = 0.0, qm = 0.0, hm = 0.0, am = 0.0;
    air_loads(flight_path(t1, x_int), q1, h1, a1);
    const double tm = 0.5 * (t0 + t1);
    // Out of the air (both ends below 1e-6 of the maxima so far) there is no peak worth finding.
    const bool negligible = std::max(q1, step_start_q) < 1e-6 * max_q.value &&
                            std::max(h1, step_start_heat) < 1e-6 * max_heat.value;
    if (negligible && step_start_loads_valid) {
      step_start_q = q1;
      step_start_heat = h1;
      return;
    }
    if (t1 > t0) air_loads(interpolate_flight_path(tm), qm, hm, am);
    auto keep = [](Extremum& e, double v, double tt, double alt) {
      if (v > e.value) e = {v, tt, alt};
    };
    keep(max_q, q1, t1, a1);
    keep(max_heat, h1, t1, a1);
    if (t1 <= t0 || !step_start_loads_valid) {
      step_start_q = q1;
      step_start_heat = h1;
      step_start_loads_valid = true;
      return;
    }
    auto refine = [&](Extremum& e, double v0, double vm, double v1, bool heat_flux) {
      if (!(vm > v0 && vm > v1)) {
        keep(e, vm, tm, am);
        return;
      }
      const double g = 0.5 * (std::sqrt(5.0) - 1.0);
      double a = t0, b = t1, c = b - g * (b - a), d = a + g * (b - a);
      auto f = [&](double tt, double& alt) {
        double q = 0.0, h = 0.0;
        air_loads(interpolate_flight_path(tt), q, h, alt);
        return heat_flux ? h : q;
      };
      double alt_c = 0.0, alt_d = 0.0;
      double fc = f(c, alt_c), fd = f(d, alt_d);
      for (int it = 0; it < 60 && (b - a) > 1e-9 * std::max(1.0, std::abs(b)); ++it) {
        if (fc > fd) { b = d; d = c; fd = fc; alt_d = alt_c; c = b - g * (b - a); fc = f(c, alt_c); }
        else { a = c; c = d; fc = fd; alt_c = alt_d; d = a + g * (b - a); fd = f(d, alt_d); }
      }
      if (fc > fd) keep(e, fc, c, alt_c); else keep(e, fd, d, alt_d);
    };
    refine(max_q, step_start_q, qm, q1, false);
    refine(max_heat, step_start_heat, hm, h1, true);
    step_start_q = q1;
    step_start_heat = h1;
  }

  /// `side`: -1 the row just before an event, +1 just after, 0 a grid row (sets the difference).
  void record_row(int event_id, const Snapshot* given = nullptr, int side = 0) {
    Snapshot local;
    const Snapshot& sn = given ? *given : (local = snapshot(), local);
    TrajectoryRow row;
    row.fc = &sn.fc;
    row.x = &x;
    row.xdot = &sn.xdot;
    row.phase = phase + 1;
    row.stage = stage + 1;
    row.event = event_id;
    row.inertial_speed_mps = inertial(t, x.data()).v_I.norm();
    row.pitch_rate_radps = pitch_rate(sn, side);
    row.g0_mps2 = mission.earth.g0_mps2;
    trajectory.append(row);
    if (sn.fc.alpha_limited) ++alpha_limited_rows;
    track_extrema_at(sn.fc, sn.xdot);
  }

  /// d(pitch)/dt along the trajectory by a finite difference on the flow [rad/s]: central on
  /// grid rows, one-sided at events so it never straddles the discontinuity.
  double pitch_rate(const Snapshot& sn, int side) const {
    if (sn.fc.hold()) return 0.0;
    if (zero_attitude) return sn.xdot[kFlightPathAngle];  // alpha = beta = 0: pitch = gamma
    const double h = 1e-3;
    const double hp = side < 0 ? 0.0 : h, hm = side > 0 ? 0.0 : h;
    StateVector xp = x, xm = x;
    for (std::size_t i = 0; i < kStateSize; ++i) {
      xp[i] += hp * sn.xdot[i];
      xm[i] -= hm * sn.xdot[i];
    }
    const double thp = hp > 0 ? pitch_angle(conditions(t + hp, xp)) : pitch_angle(sn.fc);
    const double thm = hm > 0 ? pitch_angle(conditions(t - hm, xm)) : pitch_angle(sn.fc);
    return (thp - thm) / (hp + hm);
  }

  double grid_time(long k) const { return static_cast<double>(k) * mission.output.dt_s; }

  Status advance_to(double target) {
    const double c0 = thread_cpu_seconds();
    target = std::min(target, mission.flight.max_time_s);
    while (status == Status::kRunning) {
      if (t_int > t) {
        const double t_end = std::min(t_int, target);
        while (grid_time(next_row) <= t_end) {
          const double tg = grid_time(next_row++);
          if (tg <= t) continue;
          t = tg;
          x = tg == t_int ? flight_path(t_int, x_int) : interpolate_flight_path(tg);
          record_row(0);
        }
        if (t_end == t_int) { t = t_int; x = flight_path(t_int, x_int); }
        else if (t != t_end) { t = t_end; x = interpolate_flight_path(t_end); }
        if (t == t_int && pending == Pending::kRoot) {
          pending = Pending::kNone;
          handle_root();
        } else if (t == t_int && pending == Pending::kStop) {
          pending = Pending::kNone;
          status = Status::kTimeLimit;
          message = "time limit flight.max_time_s = " + fixed(mission.flight.max_time_s, 1) +
                    " s reached in phase '" + phase_cfg().name + "'";
          if (trajectory.column("t_s").back() != t) record_row(0);
        }
        if (t >= target) break;
        continue;
      }
      if (t >= target) break;
      t_step_start = t_int;
      if (++steps_taken > mission.integrator.max_steps)
        throw IntegrationError("more than integrator.max_steps = " + std::to_string(mission.integrator.max_steps) +
                                   " steps (tolerance too tight, or a stiff or singular flight; try method = \"bdf\")",
                               t_int);
      const auto outcome = integrator->step(mission.flight.max_time_s, t_int, x_int.data(), roots_found);
      for (double v : x_int)
        if (!std::isfinite(v)) throw IntegrationError("state became non-finite", t_int);
      track_step_maxima();
      pending = outcome == Integrator::Outcome::kRoot ? Pending::kRoot
                : outcome == Integrator::Outcome::kStop ? Pending::kStop : Pending::kNone;
    }
    cpu_s += thread_cpu_seconds() - c0;
    return status;
  }

  Summary summary() const {
    Summary s;
    s.status = status;
    s.message = message;
    s.t_final_s = t;
    s.final_phase = phase_cfg().name;
    s.alt_m = x[kRadius] - env.earth.radius_m;
    s.lat_rad = x[kLatitude];
    s.lon_rad = x[kLongitude];
    s.speed_mps = x[kSpeed];
    const InertialState is = inertial(t, x.data());
    s.inertial_speed_mps = is.v_I.norm();
    s.gamma_rad = x[kFlightPathAngle];
    s.chi_rad = x[kHeading];
    s.mass_kg = x[kMass];
    s.downrange_m = x[kDownrange];
    s.orbit = orbit_elements(is, orbit_mu);
    s.perigee_alt_m = s.orbit.periapsis_radius_m - env.earth.radius_m;
    s.apogee_alt_m = s.orbit.apoapsis_radius_m - env.earth.radius_m;
    s.losses.ideal_mps = x[kIdealDeltaV];
    s.losses.gravity_mps = x[kLossGravity];
    s.losses.drag_mps = x[kLossDrag];
    s.losses.steering_mps = x[kLossSteering];
    s.losses.back_pressure_mps = x[kLossBackPressure];
    s.losses.frame_mps = x[kFrameDeltaV];
    s.losses.relative_speed_gain_mps = x[kSpeed] - mission.launch.speed_mps;
    s.losses.inertial_speed_gain_mps = s.inertial_speed_mps - initial_inertial_speed;
    s.max_q_Pa = max_q;
    s.max_axial_accel_g = max_g;
    s.max_heat_flux_Wpm2 = max_heat;
    s.first_alpha_limited_t_s = first_alpha_limited_t;
    s.alpha_limited_rows = alpha_limited_rows;
    s.integrator = integrator->stats();
    s.cpu_time_s = cpu_s;
    return s;
  }
};

Simulation::Simulation(Mission mission, SteeringCallback external)
    : impl_(std::make_unique<Impl>(std::move(mission), std::move(external))) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

Status Simulation::run() { return impl_->advance_to(std::numeric_limits<double>::infinity()); }
Status Simulation::advance_to(double t_s) { return impl_->advance_to(t_s); }
double Simulation::time_s() const { return impl_->t; }
const StateVector& Simulation::state() const { return impl_->x; }
FlightConditions Simulation::flight_conditions() const { return impl_->conditions(impl_->t, impl_->x); }
int Simulation::phase_index() const { return impl_->phase; }
const std::string& Simulation::phase_name() const { return impl_->phase_cfg().name; }
int Simulation::stage_index() const { return impl_->stage; }
Status Simulation::status() const { return impl_->status; }
const Trajectory& Simulation::trajectory() const { return impl_->trajectory; }
const std::vector<EventRecord>& Simulation::events() const { return impl_->events; }
Summary Simulation::summary() const { return impl_->summary(); }
const Mission& Simulation::mission() const { return impl_->mission; }

}  // namespace mslv
