// The flight executive: phases, events, integrator restarts, recording.
#include "mslv/simulation/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>

#include "mslv/analysis/impact_point.hpp"
#include "mslv/analysis/orbit.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/dynamics/flight_path_eom.hpp"
#include "mslv/dynamics/inertial_eom.hpp"
#include "mslv/environment/aeroheating.hpp"
#include "mslv/environment/earth_orientation.hpp"
#include "mslv/simulation/drop_body.hpp"
#include "mslv/simulation/integrator.hpp"
#include "mslv/simulation/mission_parameters.hpp"
#include "mslv/simulation/model_factory.hpp"
#include "cpu_time.hpp"

namespace mslv {
namespace {

/// A root function of the current segment and what it means.
struct RootSpec {
  /// kSwitch: a steering law's own discontinuity (gamma(mu) starting or ending its turn). The
  /// integrator restarts there, so no step straddles it and sensitivities get its jump; it is
  /// not an event of the flight (no record, no rows).
  enum class Source { kPhaseEnd, kDepletion, kJettison, kImpact, kStall, kSwitch };
  Source source = Source::kPhaseEnd;
  Trigger trigger;
  int jettison_event = -1;
  const double* value_field = nullptr;  ///< the mission's trigger value (a free parameter may move it)
  bool spent = false;                   ///< a switch that has fired (removed at the restart)
};

/// What the executive changes at events besides the state, in the scalar T: double for the
/// flight, AutoDiff for its sensitivities. The same functions below act on both, so the jump
/// conditions of the sensitivities are the executive's own bookkeeping, differentiated.
template <class T>
struct Book {
  FlightSegmentT<T> seg;
  std::vector<T> propellant_left_kg, ignition_time_s, ignition_mass_kg;  ///< per stage
};

/// Configures the segment of a phase beginning at time t with state x on stage s.
template <class T>
void start_segment(Book<T>& b, const VehicleT<T>& v, std::size_t s, bool thrust, bool ignites_now, bool ignited,
                   const T& t, const T* x) {
  b.seg.phase_start_time_s = t;
  b.seg.thrusting = thrust;
  b.seg.stage = &v.stages[s];
  if (ignites_now) {
    b.ignition_time_s[s] = t;
    b.ignition_mass_kg[s] = x[kMass];
  }
  b.seg.ignition_time_s = ignited ? b.ignition_time_s[s] : t;
  b.seg.stage_ignition_mass_kg = ignited ? b.ignition_mass_kg[s] : x[kMass];
  b.seg.burnout_mass_kg = x[kMass] - b.propellant_left_kg[s];
}

/// Drops `dm` (a jettisoned item) while stage s flies. The mass fraction measures propellant
/// burned: it stays continuous across the drop, so a gamma(mu) program does not jump.
template <class T>
void drop_mass(Book<T>& b, std::size_t s, bool ignited, T* x, const T& dm) {
  const T mu_before = 1.0 - x[kMass] / b.seg.stage_ignition_mass_kg;
  x[kMass] -= dm;
  b.seg.burnout_mass_kg -= dm;
  b.seg.stage_ignition_mass_kg = x[kMass] / (1.0 - mu_before);
  if (ignited) b.ignition_mass_kg[s] = b.seg.stage_ignition_mass_kg;
}

/// At the end of a burning phase: the propellant stage s has left.
template <class T>
void record_residual(Book<T>& b, std::size_t s, const T* x) {
  const T left = x[kMass] - b.seg.burnout_mass_kg;
  b.propellant_left_kg[s] = left > 0.0 ? left : T(0.0);
}

/// Separation of stage s: its inert mass and residual propellant leave the stack.
template <class T>
void separate_stage(Book<T>& b, const VehicleT<T>& v, std::size_t s, T* x) {
  x[kMass] -= v.stages[s].inert_mass_kg + b.propellant_left_kg[s];
  b.propellant_left_kg[s] = 0.0;
}

int direction_of(Trigger::Kind k) {
  switch (k) {
    case Trigger::Kind::kDuration:
    case Trigger::Kind::kTime:
    case Trigger::Kind::kAltitude:
    case Trigger::Kind::kSpeed:
    case Trigger::Kind::kApogeeAltitude:
    case Trigger::Kind::kPerigeeAltitude:
    case Trigger::Kind::kMassFraction:
      return +1;
    case Trigger::Kind::kAltitudeCrossing:
    case Trigger::Kind::kMachCrossing:
      return 0;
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

using detail::thread_cpu_seconds;

}  // namespace

struct Simulation::Impl final : OdeSystem {
  Mission mission;
  SteeringCallback external;
  SampledCommand held_command;       // what a "sampled" phase flies (Simulation::set_command)
  long command_changes = 0;          // set_command calls that changed it (each a restart)
  Environment env;
  double orbit_mu = 0.0;   // gravitational parameter of the Keplerian elements (model_factory.hpp)
  Vehicle vehicle;
  std::unique_ptr<Steering> steering;
  SteeringStart steering_start;      // how the current phase's law was started (rebuilt at its switches)
  Book<double> book;
  std::vector<char> ignited, item_attached, jettison_fired;
  std::vector<double> separation_residual_kg;  ///< per stage: propellant it took away (NaN: attached)
  std::vector<DroppedBody> dropped;  ///< bodies left behind, in order, flown to the ground at the end
  std::vector<DropImpact> drops;
  bool drops_flown = false;
  int phase = 0, stage = 0;

  double t = 0.0;          // time of the published state
  StateVector x{};
  double t_int = 0.0;      // integrator's time (>= t)
  StateVector x_int{};     // integrator's state, in the variables of the formulation
  std::vector<double> y_int;            // integrator's vector: x_int, then the sensitivities
  mutable std::vector<double> y_dense;  // scratch for dense output
  bool inertial_form = false;   // formulation: inertial Cartesian (else flight-path)
  double hold_heading = 0.0;  // heading held by the current vertical-rise phase
  bool holding = false;       // the current phase is a vertical rise
  bool roots_read_radius_latitude_speed = false;  // the phase's root functions (reads_radius_latitude_speed)
  bool zero_attitude = false; // the current law flies alpha = beta = 0 (gravity turn, or the plan is over)
  bool plan_finished = false; // finish_plan() ran: a gravity turn with the engine off flies on
  mutable std::unique_ptr<VehicleT<AutoDiff>> vehicle_lin;  // the vehicle in constant AutoDiff (linearise)
  enum class Pending { kNone, kRoot, kStop } pending = Pending::kNone;

  std::vector<RootSpec> roots_spec;
  std::vector<int> root_dirs, roots_found;
  std::unique_ptr<Integrator> integrator;

  Trajectory trajectory;
  std::vector<EventRecord> events;
  long next_row = 1;
  bool records_pitch_rate = true, records_inertial_speed = true, records_iip = true;  // output.columns asks for them
  long rows_sampled = 0;   // grid and event rows sampled (recorded unless output.record_trajectory is off)
  double last_row_t = -std::numeric_limits<double>::infinity();
  Status status = Status::kRunning;
  std::string message;

  Extremum max_q, max_g, max_heat, max_stagnation_heat;
  double min_jettison_alt = std::numeric_limits<double>::infinity();
  Extremum max_alpha, max_q_alpha;
  double load_rates_t = -1.0;               // time of load_rates (the last step's end)
  std::array<double, 3> load_rates{};       // rates of q [Pa/s] and the two heat fluxes [W/m^2/s] there
  double load_knudsen = 0.0;                // Knudsen number there
  double t_step_start = 0.0;
  long steps_taken = 0;  // start of the integrator's last step (dense output valid after it)
  double first_alpha_limited_t = -1.0;
  long alpha_limited_rows = 0;
  double alpha_limited_s = 0.0;  // time between consecutive rows both at the limit
  double last_limited_row_t = std::numeric_limits<double>::quiet_NaN();
  double initial_inertial_speed = 0.0;
  // The gravity loss of the coasting phases (the integral's growth while the engine is off):
  // the summary splits the loss into burns and coasts.
  double gravity_loss_coast = 0.0, phase_gravity_loss_start = 0.0;
  bool phase_open = false;
  double cpu_s = 0.0;

  // ---- sensitivities (np > 0): the same flight in AutoDiff -------------------------------
  // Between events the integrator carries S = dx/dp at fixed time after x (y_int[n + j n + i]
  // = dx_i/dp_j). At an event, x_ad is the state as a function of the parameters with the
  // event's own motion included (derivative S + f tau_p), t_ad the event time; the executive's
  // jumps act on them as on x, and the integrator restarts from S = dx_ad/dp - f+ tau_p.
  int np = 0;
  std::vector<MissionParameter> sens_params;
  ParameterSeeds seeds;
  VehicleT<AutoDiff> vehicle_ad;
  std::unique_ptr<SteeringT<AutoDiff>> steering_ad;
  SteeringStartT<AutoDiff> steering_start_ad;
  Book<AutoDiff> book_ad;
  std::array<AutoDiff, kStateSize> x_ad;
  AutoDiff t_ad;
  DerivativeVector max_q_grad;
  double max_q_grad_t = -1.0;  // time max_q_grad belongs to
  DerivativeVector min_jettison_alt_grad;
  DerivativeVector max_g_grad, max_alpha_grad, max_q_alpha_grad;

  // ---- OdeSystem ----------------------------------------------------------------------
  void rhs(double tt, const double* y, double* ydot) override {
    if (!inertial_form) {
      const FlightConditions fc = compute_flight_conditions(kinematic_state(tt, y), book.seg, env);
      flight_path_derivatives(fc, env, ydot);
      return;
    }
    StateVector yi;
    std::copy(y, y + kStateSize, yi.begin());
    FlightPathPoint p;
    const StateVector x_fp = flight_path(tt, yi, &p);
    const KinematicState k = kinematic_state(tt, x_fp.data());
    // The sines of the conversion, except in a vertical rise (gamma and heading are replaced).
    const FlightConditions fc =
        holding ? compute_flight_conditions(k, book.seg, env) : compute_flight_conditions(k, p.trig, book.seg, env);
    inertial_derivatives(fc, env, yi, p.basis, ydot);
  }

  void roots(double tt, const double* y, double* g) override {
    if (!inertial_form) return flight_path_roots(tt, y, g);
    StateVector x_fp;
    std::copy(y, y + kStateSize, x_fp.begin());
    if (roots_read_radius_latitude_speed && !holding) {  // as flight_path gives them; the angles unread
      const Eigen::Vector3d r_I(y[kPosX], y[kPosY], y[kPosZ]), v_I(y[kVelX], y[kVelY], y[kVelZ]);
      geocentric_radius_latitude(r_I, x_fp[kRadius], x_fp[kLatitude]);
      x_fp[kSpeed] = earth_relative_velocity(r_I, v_I, env.earth.rotation_radps).norm();
    } else {
      x_fp = flight_path(tt, x_fp);
    }
    flight_path_roots(tt, x_fp.data(), g);
  }
  /// The root functions at flight-path state `y` (the one place root_value is called from).
  void flight_path_roots(double tt, const double* y, double* g) const {
    for (std::size_t i = 0; i < roots_spec.size(); ++i) g[i] = root_value(roots_spec[i], tt, y);
  }

  /// Flight-path view of an integrator state (identity for the flight-path formulation). In a
  /// vertical rise the inertial form is constrained to the local vertical: gamma is 90 deg, the
  /// heading the held one and the speed signed (negative when falling back), as in the
  /// flight-path form. `point`: the conversion's basis and sines (inertial form only).
  StateVector flight_path(double tt, const StateVector& y, FlightPathPoint* point = nullptr) const {
    if (!inertial_form) return y;
    StateVector x_fp = flight_path_state_from_inertial(tt, y, env.earth.rotation_radps, hold_heading, point);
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
    integrator->interpolate(tt, y_dense.data(), Integrator::Part::kStateOnly);
    StateVector y{};
    std::copy(y_dense.begin(), y_dense.begin() + kStateSize, y.begin());
    return flight_path(tt, y);
  }

  /// Whether root_value of `kind` reads nothing of a flight-path state but its time, radius,
  /// latitude, speed, mass and integrals (so an inertial state need not be converted whole).
  bool reads_radius_latitude_speed(Trigger::Kind kind) const {
    switch (kind) {
      case Trigger::Kind::kDepletion: case Trigger::Kind::kDuration: case Trigger::Kind::kTime:
      case Trigger::Kind::kAltitude: case Trigger::Kind::kSpeed: case Trigger::Kind::kImpact:
      case Trigger::Kind::kStall: case Trigger::Kind::kMassFraction: case Trigger::Kind::kAltitudeCrossing:
        return true;
      case Trigger::Kind::kDynamicPressureBelow: case Trigger::Kind::kHeatFluxBelow: case Trigger::Kind::kMachCrossing:
        return !env.wind;  // the airspeed is |V| in calm air
      case Trigger::Kind::kApogee: case Trigger::Kind::kApogeeAltitude: case Trigger::Kind::kPerigeeAltitude:
        return false;
    }
    return false;
  }

  double root_value(const RootSpec& rs, double tt, const double* y) const {
    return root_value_t<double>(rs, tt, y, book.seg, rs.trigger.value);
  }
  /// Root function of `rs` at (tt, y) in segment `sg` with trigger value `val` (T: double or AutoDiff).
  template <class T>
  T root_value_t(const RootSpec& rs, const T& tt, const T* y, const FlightSegmentT<T>& sg, const T& val) const {
    using std::abs;
    using std::sin;
    const T alt = env.earth.altitude_m(y[kRadius], y[kLatitude]);
    const T& v = y[kSpeed];
    switch (rs.trigger.kind) {
      case Trigger::Kind::kDepletion: return y[kMass] - sg.burnout_mass_kg;
      case Trigger::Kind::kDuration: return tt - (sg.phase_start_time_s + val);
      case Trigger::Kind::kTime: return tt - val;
      case Trigger::Kind::kAltitude: return alt - val;
      case Trigger::Kind::kSpeed: return v - val;
      case Trigger::Kind::kDynamicPressureBelow: return dynamic_pressure(y, alt) - val;
      case Trigger::Kind::kHeatFluxBelow: {
        if (!env.wind) return 0.5 * env.atmosphere->sample(alt).density_kgpm3 * abs(v) * v * v - val;
        const T va = airspeed(y, alt);
        return 0.5 * env.atmosphere->sample(alt).density_kgpm3 * va * va * va - val;
      }
      case Trigger::Kind::kApogee: return sin(y[kFlightPathAngle]);
      case Trigger::Kind::kApogeeAltitude: {
        const OrbitElementsT<T> o = orbit_elements(inertial(tt, y), orbit_mu);
        const T ra = std::isfinite(value_of(o.apoapsis_radius_m)) ? o.apoapsis_radius_m : T(1e15);
        return ra - env.earth.radius_m - val;
      }
      case Trigger::Kind::kPerigeeAltitude: {
        const OrbitElementsT<T> o = orbit_elements(inertial(tt, y), orbit_mu);
        return o.periapsis_radius_m - env.earth.radius_m - val;
      }
      case Trigger::Kind::kImpact: return alt - (val - 1e-3);  // 1 mm margin: rounding on the pad
      case Trigger::Kind::kStall: return v - val;
      case Trigger::Kind::kMassFraction: return 1.0 - y[kMass] / sg.stage_ignition_mass_kg - val;
      case Trigger::Kind::kAltitudeCrossing: return alt - val;
      case Trigger::Kind::kMachCrossing: return airspeed(y, alt) / env.atmosphere->sample(alt).speed_of_sound_mps - val;
    }
    return T(1.0);
  }

  /// q = rho V_a^2 / 2 of flight-path state `y` at altitude `alt` [Pa] (V_a = V in calm air).
  template <class T>
  T dynamic_pressure(const T* y, const T& alt) const {
    const T rho = env.atmosphere->sample(alt).density_kgpm3;
    if (!env.wind) return 0.5 * rho * y[kSpeed] * y[kSpeed];
    const T va = airspeed(y, alt);
    return 0.5 * rho * va * va;
  }

  /// Airspeed |v - w| of flight-path state `y` at altitude `alt` [m/s] (|V| in calm air).
  template <class T>
  T airspeed(const T* y, const T& alt) const {
    using std::abs;
    using std::cos;
    using std::sin;
    if (!env.wind) return abs(y[kSpeed]);
    const T &g = y[kFlightPathAngle], &c = y[kHeading];
    return air_velocity(y[kSpeed], T(sin(g)), T(cos(g)), T(sin(c)), T(cos(c)), env.wind->at(alt)).speed_mps;
  }

  template <class T>
  InertialStateT<T> inertial(const T& tt, const T* y) const {
    return inertial_from_flight_path(tt, y[kRadius], y[kLongitude], y[kLatitude], y[kSpeed],
                                     y[kFlightPathAngle], y[kHeading], env.earth.rotation_radps);
  }

  // ---- sensitivities -------------------------------------------------------------------
  void init_sensitivities(const std::vector<std::string>& paths) {
    const std::string& file = mission.source_file;
    if (inertial_form_requested())
      throw ConfigError("sensitivities need integrator.formulation = \"flight_path\"", file, "integrator.formulation");
    for (std::size_t i = 0; i < mission.flight.phases.size(); ++i)
      if (std::holds_alternative<SampledSteeringConfig>(mission.flight.phases[i].steering))
        throw ConfigError("sensitivities are not available through a 'sampled' steering law (the host's commands "
                          "cannot be differentiated)", file, "flight.phase[" + std::to_string(i + 1) + "].steering.law");
    if (static_cast<int>(paths.size()) > kMaxDerivatives)
      throw ConfigError("at most " + std::to_string(kMaxDerivatives) + " free parameters (got " +
                        std::to_string(paths.size()) + ")", file);
    for (std::size_t j = 0; j < paths.size(); ++j) {
      MissionParameter p = find_parameter(mission, paths[j]);  // fields inside this->mission
      if (!p.differentiable)
        throw ConfigError("sensitivities with respect to this field are not available (it is a model or numerical "
                          "setting, not a vehicle, launch, steering or event number)", file, p.path);
      for (const auto& q : sens_params)
        if (q.field == p.field) throw ConfigError("free parameter given twice", file, p.path);
      seeds.seeds.push_back({p.field, static_cast<int>(j), p.per_unit});
      sens_params.push_back(std::move(p));
    }
    np = static_cast<int>(paths.size());
    seeds.count = np;
    vehicle_ad = make_vehicle(mission.vehicle, seeds);
    book_ad.propellant_left_kg.clear();
    for (const auto& st : vehicle_ad.stages) book_ad.propellant_left_kg.push_back(st.propellant_mass_kg);
    book_ad.ignition_time_s.assign(vehicle_ad.stages.size(), AutoDiff(0.0, derivative_zeros(np)));
    book_ad.ignition_mass_kg.assign(vehicle_ad.stages.size(), AutoDiff(0.0, derivative_zeros(np)));
    const LaunchSite& ls = mission.launch;
    for (auto& v : x_ad) v = AutoDiff(0.0, derivative_zeros(np));
    geocentric_from_geodetic(seeds(ls.latitude_rad), seeds(ls.altitude_m), env.earth.radius_m, env.earth.flattening,
                             x_ad[kRadius], x_ad[kLatitude]);
    x_ad[kLongitude] = seeds(ls.longitude_rad);
    x_ad[kSpeed] = seeds(ls.speed_mps);
    x_ad[kFlightPathAngle] = seeds(ls.flight_path_angle_rad);
    x_ad[kHeading] = seeds(ls.azimuth_rad);
    x_ad[kMass] = vehicle_ad.liftoff_mass_kg();
    t_ad = AutoDiff(0.0, derivative_zeros(np));
    max_q_grad = derivative_zeros(np);
    min_jettison_alt_grad = derivative_zeros(np);
    max_g_grad = max_alpha_grad = max_q_alpha_grad = derivative_zeros(np);
  }
  bool inertial_form_requested() const {
    return mission.integrator.formulation == IntegratorSettings::Formulation::kInertial;
  }

  /// dx_i/dp at fixed time from an integrator vector (x, then one column of S per parameter).
  DerivativeVector sensitivity_row(const double* y, std::size_t i) const {
    DerivativeVector d = derivative_zeros(np);
    for (int j = 0; j < np; ++j) d(j) = y[kStateSize * (1 + static_cast<std::size_t>(j)) + i];
    return d;
  }
  DerivativeVector sensitivity_row(const std::vector<double>& y, std::size_t i) const { return sensitivity_row(y.data(), i); }
  /// The state at fixed time as AutoDiff: value and derivative dx/dp from an integrator vector.
  std::array<AutoDiff, kStateSize> state_with_sensitivities(const std::vector<double>& y) const {
    std::array<AutoDiff, kStateSize> xa;
    for (std::size_t i = 0; i < kStateSize; ++i) xa[i] = AutoDiff(y[i], sensitivity_row(y, i));
    return xa;
  }

  /// Right-hand side of the sensitivities: one AutoDiff evaluation of the same model gives
  /// df/dx S + df/dp (the forward sensitivity equations) for every column together.
  void sensitivity_rhs(double tt, const double* y, double* ydot) override {
    std::array<AutoDiff, kStateSize> xa, xd;
    for (std::size_t i = 0; i < kStateSize; ++i) xa[i] = AutoDiff(y[i], sensitivity_row(y, i));
    const FlightConditionsT<AutoDiff> fc = compute_flight_conditions(kinematic_state(AutoDiff(tt), xa.data()), book_ad.seg, env);
    flight_path_derivatives(fc, env, xd.data());
    for (std::size_t i = 0; i < kStateSize; ++i) {
      ydot[i] = xd[i].value();
      for (int j = 0; j < np; ++j) ydot[kStateSize * (1 + static_cast<std::size_t>(j)) + i] = derivative_of(xd[i], j);
    }
  }

  /// At a root: the event time's derivative tau_p = -(dg/dp at fixed t) / (dg/dt along the
  /// flow), from the root function's own AutoDiff gradient, and the state as it arrives at
  /// the moving event, x_ad = x + (S + f- tau_p) dp. `f_minus` is the flow just before.
  void begin_event_sensitivities(const StateVector& f_minus) {
    const std::array<AutoDiff, kStateSize> xs = state_with_sensitivities(y_int);
    DerivativeVector tau_p = derivative_zeros(np);
    for (std::size_t i = 0; i < roots_spec.size(); ++i) {
      if (roots_found[i] == 0) continue;
      const RootSpec& rs = roots_spec[i];
      const AutoDiff val = rs.value_field ? seeds(*rs.value_field) : AutoDiff(rs.trigger.value);
      const AutoDiff g = root_value_t<AutoDiff>(rs, AutoDiff(t), xs.data(), book_ad.seg, val);
      // dg/dt along the flow: one derivative direction, time and the state moving with f-.
      std::array<AutoDiff, kStateSize> xf;
      for (std::size_t k = 0; k < kStateSize; ++k) xf[k] = AutoDiff(x[k], derivative_direction(0, f_minus[k]));
      FlightSegmentT<AutoDiff> frozen;  // the segment's numbers as constants
      frozen.ignition_time_s = AutoDiff(book.seg.ignition_time_s);
      frozen.stage_ignition_mass_kg = AutoDiff(book.seg.stage_ignition_mass_kg);
      frozen.burnout_mass_kg = AutoDiff(book.seg.burnout_mass_kg);
      frozen.phase_start_time_s = AutoDiff(book.seg.phase_start_time_s);
      const AutoDiff gt = root_value_t<AutoDiff>(rs, AutoDiff(t, derivative_direction(0, 1.0)), xf.data(), frozen,
                                                 AutoDiff(value_of(val)));
      const double g_dot = derivative_of(gt, 0);
      if (g_dot != 0.0 && std::isfinite(g_dot))
        for (int j = 0; j < np; ++j) tau_p(j) = -derivative_of(g, j) / g_dot;
      break;  // simultaneous roots share the time: the first one found defines its motion
    }
    t_ad = AutoDiff(t, tau_p);
    for (std::size_t k = 0; k < kStateSize; ++k) {
      DerivativeVector d = sensitivity_row(y_int, k);
      d += f_minus[k] * tau_p;
      x_ad[k] = AutoDiff(x[k], d);
    }
  }

  /// Sensitivities at fixed time after a restart: S+ = dx_ad/dp - f+ tau_p (f+ the flow of the
  /// new segment), written after the state in y_int.
  void restart_sensitivities() {
    const FlightConditions fc = conditions(t, x);
    StateVector f_plus{};
    flight_path_derivatives(fc, env, f_plus.data());
    for (std::size_t i = 0; i < kStateSize; ++i)
      for (int j = 0; j < np; ++j)
        y_int[kStateSize * (1 + static_cast<std::size_t>(j)) + i] =
            derivative_of(x_ad[i], j) - f_plus[i] * derivative_of(t_ad, j);
  }

  /// Integrator vector at `tt` within the last step (the current one at t_int).
  const std::vector<double>& integrator_vector_at(double tt) const {
    if (tt == t_int) return y_int;
    integrator->interpolate(tt, y_dense.data());
    return y_dense;
  }

  /// d(max q)/dp. Where q has a smooth maximum it is stationary, and the derivative at fixed
  /// time is the total one (envelope theorem). The maximum may instead sit on a corner of q:
  /// at an event (the event's own motion applies: x_ad), or at a kink of the atmosphere (US76
  /// layer boundaries, e.g. the tropopause): there the maximum moves with the altitude of the
  /// corner, tau_p = -(dr/dp) / (dr/dt), and the one-sided density slope drops out.
  void update_max_q_sensitivity() {
    max_q_grad_t = max_q.t_s;
    std::array<AutoDiff, kStateSize> xa;
    if (max_q.t_s == t && t == value_of(t_ad)) {
      xa = x_ad;  // at an event
    } else {
      const std::vector<double>& y = integrator_vector_at(max_q.t_s);
      StateVector xs{}, f{};
      std::copy(y.begin(), y.begin() + kStateSize, xs.begin());
      flight_path_derivatives(conditions(max_q.t_s, xs), env, f.data());
      // dq/dt along the flow, to tell a smooth maximum (zero) from a corner.
      std::array<AutoDiff, kStateSize> xf;
      for (std::size_t k = 0; k < kStateSize; ++k) xf[k] = AutoDiff(xs[k], derivative_direction(0, f[k]));
      const double q_dot = derivative_of(dynamic_pressure(xf), 0);
      // a corner: q changes by more than 1e-6 of itself per second there
      const bool corner = std::abs(q_dot) > 1e-6 * max_q.value && f[kRadius] != 0.0;
      DerivativeVector tau_p = derivative_zeros(np);
      if (corner) tau_p = -sensitivity_row(y, kRadius) / f[kRadius];
      for (std::size_t k = 0; k < kStateSize; ++k) xa[k] = AutoDiff(xs[k], DerivativeVector(sensitivity_row(y, k) + f[k] * tau_p));
    }
    max_q_grad = dynamic_pressure(xa).derivatives();
  }
  /// Derivatives of the maxima sampled at rows and events (axial load, total angle of attack,
  /// q alpha) where one was just found, at the current time t. At an event the state and the
  /// segment move with the event (x_ad, t_ad, the pre- or post-jump segment in force when it is
  /// recorded); at a grid row the sampled maximum is the value at that fixed time, so its
  /// derivative is the fixed-time one (docs/targeting.md 2.3).
  void update_row_extrema_sensitivity(bool g_new, bool alpha_new, bool q_alpha_new) {
    std::array<AutoDiff, kStateSize> xa;
    AutoDiff ta;
    if (t == value_of(t_ad)) {
      xa = x_ad;
      ta = t_ad;
    } else {
      xa = state_with_sensitivities(integrator_vector_at(t));
      ta = AutoDiff(t, derivative_zeros(np));
    }
    const FlightConditionsT<AutoDiff> fc = compute_flight_conditions(kinematic_state(ta, xa.data()), book_ad.seg, env);
    if (g_new) max_g_grad = (axial_acceleration(fc) / mission.earth.g0_mps2).derivatives();
    const AutoDiff alpha_total = total_angle_of_attack(fc.aero_alpha_rad, fc.aero_beta_rad);
    if (alpha_new) max_alpha_grad = alpha_total.derivatives();
    if (q_alpha_new) max_q_alpha_grad = (fc.q_Pa * alpha_total).derivatives();
  }

  /// q = rho V_a^2 / 2 of a flight-path state (V_a = V in calm air).
  AutoDiff dynamic_pressure(const std::array<AutoDiff, kStateSize>& xa) const {
    return dynamic_pressure(xa.data(), AutoDiff(env.earth.altitude_m(xa[kRadius], xa[kLatitude])));
  }

  FlightSensitivities sensitivities() const {
    if (np == 0)
      throw ConfigError("this Simulation integrates no sensitivities: build it with a list of parameters");
    FlightSensitivities out;
    out.parameters = sens_params;
    out.final_state.resize(kStateSize, np);
    out.final_time_s = Eigen::RowVectorXd::Zero(np);
    out.max_q_Pa.resize(np);
    out.min_jettison_alt_m.resize(np);
    out.max_axial_accel_g.resize(np);
    out.max_alpha_rad.resize(np);
    out.max_q_alpha_Pa_rad.resize(np);
    // A flight that ended at an event ends where the event is: its time moves with the
    // parameters (x_ad). Otherwise (time limit, or stepping) the time is fixed.
    const bool at_event = status != Status::kRunning && status != Status::kTimeLimit;
    const std::vector<double>& y = integrator_vector_at(t);
    for (int j = 0; j < np; ++j) {
      for (std::size_t i = 0; i < kStateSize; ++i)
        out.final_state(static_cast<Eigen::Index>(i), j) =
            at_event ? derivative_of(x_ad[i], j) : y[kStateSize * (1 + static_cast<std::size_t>(j)) + i];
      if (at_event) out.final_time_s(j) = derivative_of(t_ad, j);
      out.max_q_Pa(j) = max_q_grad(j);
      out.min_jettison_alt_m(j) = min_jettison_alt_grad(j);
      out.max_axial_accel_g(j) = max_g_grad(j);
      out.max_alpha_rad(j) = max_alpha_grad(j);
      out.max_q_alpha_Pa_rad(j) = max_q_alpha_grad(j);
    }
    return out;
  }

  // ---- set-up --------------------------------------------------------------------------
  // ---- snapshots (snapshot.hpp): the host calls that acted on the flight -------------------
  detail::HostLog host_log;
  std::vector<std::string> parameter_paths;
  mutable std::shared_ptr<const Mission> mission_copy;  // shared by the snapshots, made at the first
  mutable std::once_flag mission_copy_made;              // (save_state is const: thread-safe)

  /// The flight of a snapshot: fresh models, the host calls replayed (Simulation::restore_state).
  static std::unique_ptr<Impl> replayed(const Snapshot& snapshot, SteeringCallback external) {
    if (!snapshot.mission_)
      throw ConfigError("restore_state: the snapshot is empty (not made by save_state)", "", "snapshot");
    auto fresh = std::make_unique<Impl>(*snapshot.mission_, std::move(external), snapshot.parameters_);
    fresh->mission_copy = snapshot.mission_;
    snapshot.log_.for_each([&](const detail::HostCall& c) {
      auto call = [&] {
        if (c.kind == detail::HostCall::Kind::kSetCommand) fresh->set_command(c.command);
        else fresh->advance_to(c.target_s);
      };
      if (!c.threw) {
        call();
        return;
      }
      try {
        call();
      } catch (...) {  // the saved flight threw here too
      }
    });
    const bool same = fresh->t == snapshot.t_s_ && fresh->x == snapshot.x_ && fresh->phase == snapshot.phase_ &&
                      fresh->status == snapshot.status_;
    if (!same)
      throw ConfigError("restore_state: replaying the snapshot's " + std::to_string(snapshot.log_.size()) +
                            " calls reached t = " + fixed(fresh->t, 6) + " s, not the saved state at t = " +
                            fixed(snapshot.t_s_, 6) + " s: an external steering callback that is not a pure "
                            "function of its input?",
                        "", "snapshot");
    fresh->host_log = snapshot.log_;
    return fresh;
  }

  Impl(Mission m, SteeringCallback ext, const std::vector<std::string>& parameters = {})
      : mission(std::move(m)), external(std::move(ext)), parameter_paths(parameters) {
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
    for (const auto& s : vehicle.stages) book.propellant_left_kg.push_back(s.propellant_mass_kg);
    book.ignition_time_s.assign(ns, 0.0);
    book.ignition_mass_kg.assign(ns, 0.0);
    if (!parameters.empty()) init_sensitivities(parameters);
    ignited.assign(ns, 0);
    separation_residual_kg.assign(ns, std::numeric_limits<double>::quiet_NaN());
    item_attached.assign(vehicle.jettison_items.size(), 1);
    jettison_fired.assign(mission.flight.jettison_events.size(), 0);

    const LaunchSite& ls = mission.launch;
    x.fill(0.0);
    // The launch site's latitude and altitude are geodetic on an ellipsoid; the state is geocentric.
    geocentric_from_geodetic(ls.latitude_rad, ls.altitude_m, env.earth.radius_m, env.earth.flattening, x[kRadius],
                             x[kLatitude]);
    x[kLongitude] = ls.longitude_rad;
    x[kSpeed] = ls.speed_mps;
    x[kFlightPathAngle] = ls.flight_path_angle_rad;
    x[kHeading] = ls.azimuth_rad;
    x[kMass] = vehicle.liftoff_mass_kg();
    initial_inertial_speed = inertial(0.0, x.data()).v_I.norm();

    trajectory.select(mission.output.columns);
    // A launch to orbit on a 1 s grid is some 500-1500 rows: room for them at once rather than
    // a dozen regrowths of every column.
    if (mission.output.record_trajectory) trajectory.reserve(1024);
    records_pitch_rate = trajectory.records("pitch_rate_deg_s");
    records_inertial_speed = trajectory.records("inertial_speed_m_s");
    records_iip = trajectory.records("iip_lat_deg") || trajectory.records("iip_lon_deg");
    inertial_form = mission.integrator.formulation == IntegratorSettings::Formulation::kInertial;
    hold_heading = ls.azimuth_rad;
    std::vector<double> atol(kStateSize);
    for (std::size_t i = 0; i < kStateSize; ++i)
      atol[i] = mission.integrator.rtol * mission.integrator.atol_scale * (inertial_form ? kInertialStateScale[i] : kStateScale[i]);
    atol[kMass] *= std::max(1.0, 1e-3 * x[kMass]);
    if (!mission.integrator.integrals_in_error_test)
      for (std::size_t i = kDownrange; i < kStateSize; ++i) atol[i] = std::numeric_limits<double>::infinity();
    // Sensitivity columns: atol_i / |p_j| (a change of the parameter by its own size moves x_i
    // by the state's absolute tolerance), as CVODES scales them.
    for (int j = 0; j < np; ++j) {
      const double pbar = std::abs(sens_params[static_cast<std::size_t>(j)].value) > 0.0
                              ? std::abs(sens_params[static_cast<std::size_t>(j)].value) : 1.0;
      for (std::size_t i = 0; i < kStateSize; ++i) atol.push_back(atol[i] / pbar);
    }
    y_int.assign(atol.size(), 0.0);
    y_dense.assign(atol.size(), 0.0);
    integrator = std::make_unique<Integrator>(*this, kStateSize, mission.integrator, atol, np);

    begin_phase();
    if (status == Status::kRunning && ls.speed_mps == 0.0) check_liftoff();
    if (status == Status::kRunning || rows_sampled == 0) record_row(0);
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

  /// (Re)builds the current phase's steering law from its start (and its AutoDiff twin).
  void build_steering() {
    const PhaseConfig& p = phase_cfg();
    steering = make_steering(p.steering, steering_start);
    book.seg.steering = steering.get();
    if (np > 0) {
      steering_ad = make_steering(p.steering, steering_start_ad, seeds);
      book_ad.seg.steering = steering_ad.get();
    }
  }

  const PhaseConfig& phase_cfg() const { return mission.flight.phases[static_cast<std::size_t>(phase)]; }

  FlightConditions conditions(double tt, const StateVector& y) const {
    return compute_flight_conditions(kinematic_state(tt, y.data()), book.seg, env);
  }

  /// A = df/dx, B = df/du and the closed-loop A at (t, xs) in the current segment, by one
  /// AutoDiff evaluation each of the right-hand side the integrator flies (analysis/
  /// linearisation.hpp). `u_held`: the command held open loop (default: the one realised at xs).
  Linearisation linearise(const StateVector& xs, const std::array<double, kInputSize>* u_held) const {
    Linearisation L;
    L.t_s = t;
    L.phase_index = phase;
    L.stage_index = stage;
    L.x = xs;
    const FlightConditions fc = conditions(t, xs);
    L.mode = fc.mode == SteeringMode::kHold ? SteeringMode::kHold : SteeringMode::kAttitude;
    // The law's own throttle is held, not the realised one: the phase's schedule and
    // thrust-acceleration limit then act inside the evaluation (with the limit's dependence on
    // mass and pressure in A), as they do in flight.
    L.u = u_held ? *u_held : std::array<double, kInputSize>{fc.alpha_rad, fc.beta_rad, fc.commanded_throttle};
    // The segment with constant AutoDiff numbers (no parameter directions: the derivative
    // directions are the state's and the inputs'); the vehicle in AutoDiff is made once.
    if (!vehicle_lin) vehicle_lin = std::make_unique<VehicleT<AutoDiff>>(make_vehicle(mission.vehicle, ParameterSeeds{}));
    FlightSegmentT<AutoDiff> seg;
    seg.stage = &vehicle_lin->stages[static_cast<std::size_t>(stage)];
    seg.thrusting = book.seg.thrusting;
    seg.ignition_time_s = AutoDiff(book.seg.ignition_time_s);
    seg.stage_ignition_mass_kg = AutoDiff(book.seg.stage_ignition_mass_kg);
    seg.burnout_mass_kg = AutoDiff(book.seg.burnout_mass_kg);
    seg.phase_start_time_s = AutoDiff(book.seg.phase_start_time_s);
    seg.max_thrust_accel_mps2 = book.seg.max_thrust_accel_mps2;
    seg.throttle_curve = book.seg.throttle_curve;

    struct Held final : SteeringT<AutoDiff> {  // the open-loop command: u, seeded or not
      SteeringCommandT<AutoDiff> c;
      SteeringCommandT<AutoDiff> command(const SteeringInputT<AutoDiff>&) const override { return c; }
    };
    // One evaluation with the law `law`: the state seeded in directions 0..6 (r .. m) when
    // `seed_x`; a held command seeds the inputs in directions 0..2 (8 directions do not hold both).
    Eigen::Matrix<AutoDiff, 3, 1> fb;  // the specific force in body axes (an IMU's output)
    auto evaluate = [&](bool seed_x, const SteeringT<AutoDiff>& law, std::array<AutoDiff, kStateSize>& xd) {
      std::array<AutoDiff, kStateSize> xa;
      for (std::size_t i = 0; i < kStateSize; ++i)
        xa[i] = AutoDiff(xs[i], seed_x && i <= kMass ? derivative_direction(static_cast<int>(i), 1.0) : derivative_zeros(0));
      FlightSegmentT<AutoDiff> sg = seg;
      sg.steering = &law;
      const FlightConditionsT<AutoDiff> f = compute_flight_conditions(kinematic_state(AutoDiff(t), xa.data()), sg, env);
      flight_path_derivatives(f, env, xd.data());
      fb = specific_force_body(f);
    };
    auto held = [&](bool seed_u) {
      Held h;
      h.c.mode = L.mode;
      for (int k = 0; k < kInputSize; ++k) {
        const AutoDiff v(L.u[static_cast<std::size_t>(k)], seed_u ? derivative_direction(k, 1.0) : derivative_zeros(0));
        (k == 0 ? h.c.alpha_rad : k == 1 ? h.c.beta_rad : h.c.throttle) = v;
      }
      return h;
    };
    std::array<AutoDiff, kStateSize> xd;
    const Held fixed = held(false), seeded = held(true);
    evaluate(true, fixed, xd);
    for (std::size_t i = 0; i < kStateSize; ++i) {
      L.xdot[i] = xd[i].value();
      for (int j = 0; j <= static_cast<int>(kMass); ++j) L.A(static_cast<Eigen::Index>(i), j) = derivative_of(xd[i], j);
    }
    for (int i = 0; i < 3; ++i) {
      L.specific_force_body_mps2(i) = fb(i).value();
      for (int j = 0; j <= static_cast<int>(kMass); ++j) L.C_imu(i, j) = derivative_of(fb(i), j);
    }
    evaluate(false, seeded, xd);
    for (std::size_t i = 0; i < kStateSize; ++i)
      for (int k = 0; k < kInputSize; ++k) L.B(static_cast<Eigen::Index>(i), k) = derivative_of(xd[i], k);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < kInputSize; ++k) L.D_imu(i, k) = derivative_of(fb(i), k);
    // Closed loop: the phase's law (a gravity turn once the plan is over), rebuilt in AutoDiff
    // from the start it was built with. Python and host-sampled laws cannot be differentiated.
    std::unique_ptr<SteeringT<AutoDiff>> law;
    const SteeringStartT<AutoDiff> start{AutoDiff(steering_start.t_s), AutoDiff(steering_start.gamma_rad), nullptr,
                                         nullptr, steering_start.branch};
    try {
      law = plan_finished ? make_steering(GravityTurnConfig{}, start, ParameterSeeds{})
                          : make_steering(phase_cfg().steering, start, ParameterSeeds{});
    } catch (const ConfigError&) {
      law.reset();
    }
    if (law) {
      evaluate(true, *law, xd);
      for (std::size_t i = 0; i < kStateSize; ++i)
        for (int j = 0; j <= static_cast<int>(kMass); ++j) L.A_closed(static_cast<Eigen::Index>(i), j) = derivative_of(xd[i], j);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j <= static_cast<int>(kMass); ++j) L.C_imu_closed(i, j) = derivative_of(fb(i), j);
      L.closed_loop = true;
    } else {
      L.A_closed.setConstant(std::numeric_limits<double>::quiet_NaN());
      L.C_imu_closed.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    return L;
  }

  /// The first quantity of the right-hand side at (tt, x) [flight-path state] that is not finite,
  /// as "name = value", or "" when all are (or when evaluating them fails): what a failed step
  /// reports instead of CVODE's flag. Steering laws are pure functions of their input (an
  /// external one by contract), so evaluating it once more changes nothing.
  std::string non_finite_quantity(double tt, const StateVector& x) const noexcept {
    try {
      return non_finite_quantity_or_throw(tt, x);
    } catch (...) {
      return "";
    }
  }
  std::string non_finite_quantity_or_throw(double tt, const StateVector& x) const {
    for (std::size_t i = 0; i < kStateSize; ++i)
      if (!std::isfinite(x[i])) return "state " + non_finite_text(kStateNames[i], x[i]);
    const FlightConditions fc = conditions(tt, x);
    if (std::string q = first_non_finite(fc); !q.empty()) return q;
    StateVector xdot{};
    flight_path_derivatives(fc, env, xdot.data());
    for (std::size_t i = 0; i < kStateSize; ++i)
      if (!std::isfinite(xdot[i])) return "the rate of " + non_finite_text(kStateNames[i], xdot[i]);
    return "";
  }

  void begin_phase() {
    const PhaseConfig& p = phase_cfg();
    const auto s = static_cast<std::size_t>(stage);
    phase_gravity_loss_start = x[kLossGravity];
    phase_open = true;
    x[kFlightPathAngle] -= p.pitch_kick_rad;
    holding = std::holds_alternative<VerticalRiseConfig>(p.steering);
    zero_attitude = std::holds_alternative<GravityTurnConfig>(p.steering);
    if (holding) hold_heading = x[kHeading];
    const bool ignites_now = p.thrust && !ignited[s];
    if (ignites_now) ignited[s] = 1;
    start_segment(book, vehicle, s, p.thrust, ignites_now, ignited[s] != 0, t, x.data());
    book.seg.max_thrust_accel_mps2 = p.max_thrust_accel_g * mission.earth.g0_mps2;
    book.seg.throttle_curve = p.throttle_curve ? &*p.throttle_curve : nullptr;
    // A gamma(mu) program flies one branch at a time; root finding on mu switches them.
    const GammaProgramConfig* program = std::get_if<GammaProgramConfig>(&p.steering);
    const double mu_now = 1.0 - x[kMass] / book.seg.stage_ignition_mass_kg;
    const int branch = program ? (mu_now < program->mu1 ? 0 : mu_now < program->mu2 ? 1 : 2) : -1;
    steering_start = SteeringStart{t, x[kFlightPathAngle], &external, &held_command, branch};
    if (np > 0) {
      x_ad[kFlightPathAngle] -= seeds(p.pitch_kick_rad);
      start_segment(book_ad, vehicle_ad, s, p.thrust, ignites_now, ignited[s] != 0, t_ad, x_ad.data());
      book_ad.seg.max_thrust_accel_mps2 = book.seg.max_thrust_accel_mps2;
      book_ad.seg.throttle_curve = book.seg.throttle_curve;
      steering_start_ad = SteeringStartT<AutoDiff>{t_ad, x_ad[kFlightPathAngle], nullptr, nullptr, branch};
    }
    build_steering();

    roots_spec.clear();
    bool immediate = false;
    Trigger immediate_trigger;
    for (const Trigger& tr : p.end) {
      roots_spec.push_back({RootSpec::Source::kPhaseEnd, tr, -1, &tr.value});
      const bool passed = (tr.kind == Trigger::Kind::kDuration && tr.value <= 0.0) ||
                          (tr.kind == Trigger::Kind::kTime && tr.value <= t);
      if (passed && !immediate) { immediate = true; immediate_trigger = tr; }
    }
    if (program && p.thrust) {  // the program's rate jumps where its turn starts (mu1) and ends (mu2)
      if (branch == 0) roots_spec.push_back({RootSpec::Source::kSwitch, {Trigger::Kind::kMassFraction, program->mu1}, -1, &program->mu1});
      if (branch <= 1) roots_spec.push_back({RootSpec::Source::kSwitch, {Trigger::Kind::kMassFraction, program->mu2}, -1, &program->mu2});
    }
    // Jumps of the environment and aerodynamic models: restarts, not events.
    for (const double z : env.atmosphere->discontinuity_altitudes_m())
      roots_spec.push_back({RootSpec::Source::kSwitch, {Trigger::Kind::kAltitudeCrossing, z}, -1});
    for (const double mach : book.seg.stage->aerodynamics->discontinuity_machs())
      roots_spec.push_back({RootSpec::Source::kSwitch, {Trigger::Kind::kMachCrossing, mach}, -1});
    if (p.thrust) {
      roots_spec.push_back({RootSpec::Source::kDepletion, {Trigger::Kind::kDepletion, 0.0}, -1});
      if (book.propellant_left_kg[s] <= 0.0 && !immediate) {
        immediate = true;
        immediate_trigger = {Trigger::Kind::kDepletion, 0.0};
      }
    }
    for (std::size_t j = 0; j < mission.flight.jettison_events.size(); ++j)
      if (!jettison_fired[j])
        roots_spec.push_back({RootSpec::Source::kJettison, mission.flight.jettison_events[j].when, static_cast<int>(j),
                              &mission.flight.jettison_events[j].when.value});
    roots_spec.push_back({RootSpec::Source::kImpact, {Trigger::Kind::kImpact, mission.flight.impact_altitude_m}, -1});
    if (!std::holds_alternative<VerticalRiseConfig>(p.steering))
      roots_spec.push_back({RootSpec::Source::kStall, {Trigger::Kind::kStall, 1.0}, -1});
    roots_read_radius_latitude_speed = std::all_of(roots_spec.begin(), roots_spec.end(), [&](const RootSpec& rs) {
      return reads_radius_latitude_speed(rs.trigger.kind);
    });
    restart_integrator();
    if (immediate) {
      const auto before = moment();
      end_phase(trigger_name(immediate_trigger.kind), before);
    }
  }

  /// The flight conditions and state derivatives at the current time (what an event record and a
  /// row are made from).
  struct Moment {
    FlightConditions fc;
    StateVector xdot{};
    const std::string* phase_name = nullptr;
    int stage = 0;
  };
  Moment moment() const {
    Moment sn;
    sn.fc = conditions(t, x);
    flight_path_derivatives(sn.fc, env, sn.xdot.data());
    sn.phase_name = &phase_cfg().name;
    sn.stage = stage + 1;
    return sn;
  }

  EventRecord make_record(const std::string& name, const std::string& trigger, const Moment& before) const {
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
    e.lat_rad = before.fc.geodetic_lat_rad;
    e.lon_rad = x[kLongitude];
    e.mass_before_kg = before.fc.x.mass_kg;
    e.alpha_before_rad = before.fc.alpha_rad;
    e.gamma_rate_before_radps = before.xdot[kFlightPathAngle];
    e.thrust_before_N = before.fc.thrust_N;
    return e;
  }

  void complete_record(EventRecord& e) const {
    e.mass_after_kg = x[kMass];
    e.stage_after = stage + 1;
    const Moment after = moment();
    e.phase_after = status == Status::kRunning ? *after.phase_name : "";
    e.alpha_after_rad = after.fc.alpha_rad;
    e.gamma_rate_after_radps = after.xdot[kFlightPathAngle];
    e.thrust_after_N = after.fc.thrust_N;
  }

  void drop_item(std::size_t item) {
    if (!item_attached[item]) return;
    item_attached[item] = 0;
    // Jettisons happen at events, where x_ad holds the state moving with the event.
    const double alt = env.earth.altitude_m(x[kRadius], x[kLatitude]);
    if (alt < min_jettison_alt) {
      min_jettison_alt = alt;
      if (np > 0) min_jettison_alt_grad = env.earth.altitude_m(x_ad[kRadius], x_ad[kLatitude]).derivatives();
    }
    const auto s = static_cast<std::size_t>(stage);
    const JettisonItemConfig& ic = mission.vehicle.jettison_items[item];
    DroppedBody body{ic.name, "item", t, x, ic.mass_kg, ic.drop.area_m2.value_or(mission.vehicle.stages[s].reference_area_m2),
                     {}, ic.drop.cd.value_or(1.0)};
    body.aerodynamics.drag = ConstantDragConfig{body.cd};
    dropped.push_back(std::move(body));
    drop_mass(book, s, ignited[s] != 0, x.data(), vehicle.jettison_items[item].mass_kg);
    if (np > 0) drop_mass(book_ad, s, ignited[s] != 0, x_ad.data(), vehicle_ad.jettison_items[item].mass_kg);
  }

  std::size_t item_index(const std::string& name) const {
    for (std::size_t i = 0; i < vehicle.jettison_items.size(); ++i)
      if (vehicle.jettison_items[i].name == name) return i;
    return 0;  // validated: cannot happen
  }

  /// Ends the current phase (actions, next phase or end of the plan).
  void end_phase(const std::string& trigger, const Moment& before) {
    const PhaseConfig& p = phase_cfg();
    const auto s = static_cast<std::size_t>(stage);
    EventRecord rec = make_record(p.name + " end", trigger, before);
    if (!book.seg.thrusting) gravity_loss_coast += x[kLossGravity] - phase_gravity_loss_start;
    phase_open = false;
    if (book.seg.thrusting) {  // before any item drops (they move the burnout mass too)
      record_residual(book, s, x.data());
      if (np > 0) record_residual(book_ad, s, x_ad.data());
    }
    for (const auto& item : p.jettison) drop_item(item_index(item));
    if (p.separate) {
      const StageConfig& sc = mission.vehicle.stages[s];
      DroppedBody body{sc.name, "stage", t, x, sc.inert_mass_kg + book.propellant_left_kg[s],
                       sc.drop.area_m2.value_or(sc.reference_area_m2), sc.aerodynamics,
                       sc.drop.cd.value_or(std::numeric_limits<double>::quiet_NaN())};
      if (sc.drop.cd) {  // the body's own C_D replaces the model and its scale
        body.aerodynamics.drag = ConstantDragConfig{*sc.drop.cd};
        body.aerodynamics.cd_scale = 1.0;
      }
      dropped.push_back(std::move(body));
      separation_residual_kg[s] = book.propellant_left_kg[s];
      separate_stage(book, vehicle, s, x.data());
      if (np > 0) separate_stage(book_ad, vehicle_ad, s, x_ad.data());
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
    plan_finished = true;
    book.seg.thrusting = false;
    book.seg.stage = &vehicle.stages[static_cast<std::size_t>(stage)];
    steering = make_steering(GravityTurnConfig{}, {t, x[kFlightPathAngle], nullptr});
    book.seg.steering = steering.get();
    if (np > 0) {
      book_ad.seg.thrusting = false;
      book_ad.seg.stage = &vehicle_ad.stages[static_cast<std::size_t>(stage)];
      steering_ad = make_steering(GravityTurnConfig{}, SteeringStartT<AutoDiff>{t_ad, x_ad[kFlightPathAngle], nullptr}, seeds);
      book_ad.seg.steering = steering_ad.get();
    }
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
    const Moment before = moment();
    if (np > 0) begin_event_sensitivities(before.xdot);
    // Switches: the law's (gamma program at mu1, mu2) move it to its next branch and do not recur;
    // a model's crossing (a density or C_D jump) may recur. Neither is an event of the flight.
    bool only_switches = true;
    int law_switches = 0;
    for (std::size_t i = 0; i < roots_spec.size(); ++i) {
      if (roots_found[i] == 0) continue;
      if (roots_spec[i].source != RootSpec::Source::kSwitch) {
        only_switches = false;
      } else if (roots_spec[i].trigger.kind == Trigger::Kind::kMassFraction) {
        roots_spec[i].spent = true;
        ++law_switches;
      }
    }
    if (law_switches > 0) {  // also when an event coincides: a jettison keeps the phase and its law
      steering_start.branch += law_switches;
      steering_start_ad.branch += law_switches;
      build_steering();
    }
    if (only_switches) {
      restart_same_phase();
      return;
    }
    track_extrema_at(before.fc, loads(before.fc));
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
        case RootSpec::Source::kSwitch:
          break;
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
      if (!rs.spent &&
          (rs.source != RootSpec::Source::kJettison || !jettison_fired[static_cast<std::size_t>(rs.jettison_event)]))
        kept.push_back(rs);
    roots_spec = kept;
    restart_integrator();
  }

  bool sampled_phase() const { return std::holds_alternative<SampledSteeringConfig>(phase_cfg().steering); }

  void end_at_time_limit() {
    status = Status::kTimeLimit;
    message = "time limit flight.max_time_s = " + fixed(mission.flight.max_time_s, 1) + " s reached in phase '" +
              phase_cfg().name + "'";
    if (last_row_t != t) record_row(0);
  }

  /// A new held command from the host. Unchanged: nothing happens. Changed while a sampled phase
  /// flies: the integrator restarts at the current time (the dense-output state if the last step
  /// went past it), so that no step straddles the jump and no history from before it is used.
  /// (Keeping CVODE's history across the jump took fewer steps but missed the tolerance by two
  /// orders of magnitude; starting with the last step's size took more steps than CVODE's own
  /// estimate: docs/testbed.md.)
  void set_command(const SampledCommand& c) {
    c.check();
    if (c == held_command) return;
    held_command = c;
    if (status != Status::kRunning || !sampled_phase() || !integrator) return;
    ++command_changes;
    if (t_int != t) x = interpolate_flight_path(t);  // the part of the step beyond t is discarded
    restart_integrator();
  }

  /// Restarts the integrator at (t, x) with the current root functions: every discontinuity
  /// (phase change, separation, jettison, a changed held command) goes through here.
  void restart_integrator() {
    root_dirs.clear();
    for (const auto& rs : roots_spec) root_dirs.push_back(direction_of(rs.trigger.kind));
    roots_found.assign(roots_spec.size(), 0);
    x_int = integrator_state(t, x);
    std::copy(x_int.begin(), x_int.end(), y_int.begin());
    if (np > 0) restart_sensitivities();
    integrator->reset(t, y_int.data(), root_dirs);
    t_int = t;
    pending = Pending::kNone;
    load_rates_t = -1.0;
  }

  /// The loads tracked per step and their time derivatives at one time: dynamic pressure [Pa],
  /// free-molecular and stagnation-point heat flux [W/m^2], with the altitude and the Knudsen
  /// number that says which heat flux applies (environment/aeroheating.hpp).
  struct AirLoads {
    std::array<double, 3> value{}, rate{};  // q, free-molecular flux, stagnation flux
    double alt = 0.0, knudsen = 0.0;
  };
  enum Load { kDynamicPressure = 0, kFreeMolecularFlux = 1, kStagnationFlux = 2 };
  /// Row and event samples of the maxima; `l` = loads(fc).
  void track_extrema_at(const FlightConditions& fc, const AirLoads& l) {
    double axial = 0.0, normal = 0.0;
    body_accelerations(fc, axial, normal);
    const double g = axial / mission.earth.g0_mps2;
    const double alpha_total = total_angle_of_attack(fc.aero_alpha_rad, fc.aero_beta_rad);
    const double q_alpha = fc.q_Pa * alpha_total;
    const bool new_g = g > max_g.value, new_alpha = alpha_total > max_alpha.value, new_qa = q_alpha > max_q_alpha.value;
    if (new_g) max_g = {g, fc.x.t_s, fc.alt_m};
    if (new_alpha) max_alpha = {alpha_total, fc.x.t_s, fc.alt_m};
    if (new_qa) max_q_alpha = {q_alpha, fc.x.t_s, fc.alt_m};
    if (np > 0 && (new_g || new_alpha || new_qa)) update_row_extrema_sensitivity(new_g, new_alpha, new_qa);
    update_load_maxima(l, fc.x.t_s);
    if (fc.alpha_limited && first_alpha_limited_t < 0.0) first_alpha_limited_t = fc.x.t_s;
  }

  /// Characteristic length of the vehicle now (the lowest attached stage's reference diameter).
  double body_length_m() const { return reference_length_m(vehicle.stages[static_cast<std::size_t>(stage)].reference_area_m2); }
  /// Whether the free-molecular flux (rarefied flow) or the stagnation-point flux (continuum)
  /// is the heat-flux measure at Knudsen number `kn`.
  static bool rarefied(double kn) { return kn >= kRarefiedKnudsen; }

  /// Loads (no rates) of air `air` at altitude `alt` met at speed `v`.
  AirLoads loads(const AtmosphereSample& air, double alt, double v) const {
    AirLoads l;
    l.alt = alt;
    l.value[kDynamicPressure] = 0.5 * air.density_kgpm3 * v * v;
    l.value[kFreeMolecularFlux] = free_molecular_heat_flux_Wpm2(air.density_kgpm3, v);
    l.value[kStagnationFlux] = stagnation_heat_flux_Wpm2(air.density_kgpm3, v, mission.vehicle.nose_radius_m);
    l.knudsen = knudsen_number(air, body_length_m());
    return l;
  }
  AirLoads loads(const FlightConditions& fc) const {
    return loads(fc.air, fc.alt_m, env.wind ? fc.air_velocity.speed_mps : fc.x.speed_mps);
  }
  /// Loads (no rates) of a flight-path state.
  AirLoads air_loads(const StateVector& xs) const {
    const double alt = env.earth.altitude_m(xs[kRadius], xs[kLatitude]);
    return loads(env.atmosphere->sample(alt), alt, env.wind ? airspeed(xs.data(), alt) : xs[kSpeed]);
  }

  /// Loads and their time derivatives [per second] from the dense output at `tt` (the
  /// interpolant's derivative: no model call; in the inertial form, with wind (whose airspeed also
  /// depends on gamma, chi and the wind's gradient) or on an ellipsoid (geodetic height), a central
  /// difference on the interpolant).
  AirLoads air_load_rates(double tt) const {
    if (inertial_form || env.wind || env.earth.flattening != 0.0) {
      const double dt = 1e-6 * (t_int - t_step_start);
      const double tp = std::min(tt + dt, t_int), tm = std::max(tt - dt, t_step_start);
      AirLoads l = air_loads(interpolate_flight_path(tt));
      const AirLoads lp = air_loads(interpolate_flight_path(tp)), lm = air_loads(interpolate_flight_path(tm));
      for (std::size_t k = 0; k < 3; ++k) l.rate[k] = tp > tm ? (lp.value[k] - lm.value[k]) / (tp - tm) : 0.0;
      return l;
    }
    double r = 0.0, v = 0.0;
    if (tt == t_int) {
      r = x_int[kRadius];
      v = x_int[kSpeed];
    } else {
      integrator->interpolate(tt, y_dense.data(), Integrator::Part::kStateOnly);
      r = y_dense[kRadius];
      v = y_dense[kSpeed];
    }
    integrator->interpolate_rate(tt, y_dense.data(), Integrator::Part::kStateOnly);
    const double r_dot = y_dense[kRadius], v_dot = y_dense[kSpeed];
    AirLoads l;
    l.alt = r - env.earth.radius_m;
    // d(rho)/dh one-sided from below (the side an ascent arrives from at a layer boundary).
    double rho_slope = 0.0;
    const AtmosphereSample air = env.atmosphere->sample_with_density_slope(l.alt, rho_slope);
    const double rho = air.density_kgpm3;
    const double rho_rate = rho_slope * r_dot;
    const double av = std::abs(v), av_dot = v < 0.0 ? -v_dot : v_dot;
    const double q = 0.5 * rho * v * v, q_rate = 0.5 * rho_rate * v * v + rho * v * v_dot;
    l.value[kDynamicPressure] = q;
    l.rate[kDynamicPressure] = q_rate;
    l.value[kFreeMolecularFlux] = q * av;
    l.rate[kFreeMolecularFlux] = q_rate * av + q * av_dot;
    // k sqrt(rho / R_n) |V|^3: d/dt = k / sqrt(R_n) (rho' |V|^3 / (2 sqrt(rho)) + 3 sqrt(rho) V^2 |V|')
    const double c = kSuttonGravesAir / std::sqrt(mission.vehicle.nose_radius_m), root = std::sqrt(rho);
    l.value[kStagnationFlux] = c * root * av * av * av;
    l.rate[kStagnationFlux] = root > 0.0 ? c * (0.5 * rho_rate / root * av * av * av + 3.0 * root * av * av * av_dot) : 0.0;
    l.knudsen = knudsen_number(air, body_length_m());
    return l;
  }

  /// Keeps `l`'s loads at time `tt` where they are the new maxima: q always, each heat flux
  /// only in its regime (free-molecular in rarefied flow, stagnation-point in the continuum).
  void update_load_maxima(const AirLoads& l, double tt) {
    if (l.value[kDynamicPressure] > max_q.value) max_q = {l.value[kDynamicPressure], tt, l.alt};
    const bool rare = rarefied(l.knudsen);
    if (rare && l.value[kFreeMolecularFlux] > max_heat.value) max_heat = {l.value[kFreeMolecularFlux], tt, l.alt};
    if (!rare && l.value[kStagnationFlux] > max_stagnation_heat.value)
      max_stagnation_heat = {l.value[kStagnationFlux], tt, l.alt};
  }

  /// After each step: maxima of q and the heat fluxes over the step. A maximum inside the step
  /// is where the load's rate changes from rising to falling: it is bracketed by the rates at the
  /// step's ends (dense output) and located by bisection on the rate, which also finds a
  /// maximum on a corner of the load (a kink of the atmosphere such as the tropopause).
  void track_step_maxima() {
    const double t0 = t_step_start, t1 = t_int;
    const AirLoads end = air_load_rates(t1);
    update_load_maxima(end, t1);
    // The rates at the step's start: the previous step's end unless the integrator restarted.
    const bool have_start = load_rates_t == t0;
    const std::array<double, 3> start_rates = have_start ? load_rates : std::array<double, 3>{};
    const double start_knudsen = load_knudsen;
    load_rates_t = t1;
    load_rates = end.rate;
    load_knudsen = end.knudsen;
    if (!(t1 > t0)) return;
    AirLoads start;
    if (have_start) {
      start.rate = start_rates;
      start.knudsen = start_knudsen;
    } else {
      start = air_load_rates(t0);
    }
    const std::array<double, 3>& rate0 = start.rate;
    // A step across the rarefied/continuum boundary: each heat flux's maximum over its regime
    // may sit on the boundary, so the crossing is located (bisection on the Knudsen number).
    if (rarefied(start.knudsen) != rarefied(end.knudsen)) {
      double a = t0, b = t1;
      const bool rare_a = rarefied(start.knudsen);
      for (int it = 0; it < 200 && (b - a) > 1e-12 * std::max(1.0, std::abs(b)); ++it) {
        const double m = 0.5 * (a + b);
        (rarefied(air_loads(interpolate_flight_path(m)).knudsen) == rare_a ? a : b) = m;
      }
      update_load_maxima(air_loads(interpolate_flight_path(a)), a);  // each side of the boundary
      update_load_maxima(air_loads(interpolate_flight_path(b)), b);
    }
    for (int k = 0; k < 3; ++k) {
      if (!(rate0[k] > 0.0 && end.rate[k] < 0.0)) continue;
      double a = t0, b = t1;
      for (int it = 0; it < 200 && (b - a) > 1e-12 * std::max(1.0, std::abs(b)); ++it) {
        const double m = 0.5 * (a + b);
        (air_load_rates(m).rate[k] > 0.0 ? a : b) = m;
      }
      const double tm = 0.5 * (a + b);
      const AirLoads l = air_load_rates(tm);
      AirLoads only = l;  // this load's maximum only: the others were not located here
      for (int j = 0; j < 3; ++j)
        if (j != k) only.value[j] = -std::numeric_limits<double>::infinity();
      update_load_maxima(only, tm);
    }
  }

  /// Counts a row (grid or event) at which alpha is at its limit, and the time since the previous
  /// row when that one was too (an event's two rows add nothing).
  void count_alpha_limited(bool limited) {
    if (!limited) {
      last_limited_row_t = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    ++alpha_limited_rows;
    if (std::isfinite(last_limited_row_t)) alpha_limited_s += t - last_limited_row_t;
    last_limited_row_t = t;
  }

  /// `side`: -1 the row just before an event, +1 just after, 0 a grid row (sets the difference).
  void record_row(int event_id, const Moment* given = nullptr, int side = 0) {
    ++rows_sampled;
    last_row_t = t;
    if (!mission.output.record_trajectory) {  // the row's samples of the maxima (no derivatives needed), nothing kept
      FlightConditions local_fc;
      const FlightConditions& fc = given ? given->fc : (local_fc = conditions(t, x), local_fc);
      count_alpha_limited(fc.alpha_limited);
      track_extrema_at(fc, loads(fc));
      if (np > 0 && max_q.t_s != max_q_grad_t) update_max_q_sensitivity();
      return;
    }
    Moment local;
    const Moment& sn = given ? *given : (local = moment(), local);
    TrajectoryRow row;
    row.fc = &sn.fc;
    row.x = &x;
    row.xdot = &sn.xdot;
    row.phase = phase + 1;
    row.stage = stage + 1;
    row.event = event_id;
    if (records_inertial_speed || records_iip) {
      const InertialState is = inertial(t, x.data());
      row.inertial_speed_mps = is.v_I.norm();
      if (records_iip) {
        const ImpactPoint ip = instantaneous_impact_point(is, t, orbit_mu, env.earth.radius_m, env.earth.rotation_radps);
        row.iip_lat_rad = ip.lat_rad;
        row.iip_lon_rad = ip.lon_rad;
      }
    }
    if (records_pitch_rate) row.pitch_rate_radps = pitch_rate(sn, side);
    row.g0_mps2 = mission.earth.g0_mps2;
    const AirLoads l = loads(sn.fc);
    row.knudsen = l.knudsen;
    row.stagnation_heat_flux_Wpm2 = l.value[kStagnationFlux];
    trajectory.append(row);
    count_alpha_limited(sn.fc.alpha_limited);
    track_extrema_at(sn.fc, l);
    if (np > 0 && max_q.t_s != max_q_grad_t) update_max_q_sensitivity();
  }

  /// d(pitch)/dt along the trajectory by a finite difference on the flow [rad/s]: central on
  /// grid rows, one-sided at events so it never straddles the discontinuity.
  double pitch_rate(const Moment& sn, int side) const {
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

  /// The error for integrator.max_steps exceeded, with the likely cause: a flight path near the
  /// vertical outside a vertical rise (the flight-path equations' singularity, where the heading
  /// is undefined), else a tolerance too tight or a stiff flight.
  IntegrationError too_many_steps() const {
    const std::string head = "more than integrator.max_steps = " + std::to_string(mission.integrator.max_steps) +
                             " steps in phase '" + phase_cfg().name + "'";
    const double gamma_deg = x[kFlightPathAngle] * kRadToDeg;
    if (!holding && std::abs(gamma_deg) > 89.9 && mission.integrator.formulation == IntegratorSettings::Formulation::kFlightPath)
      return IntegrationError(head + ": the flight path has turned back to the vertical (gamma = " + fixed(gamma_deg, 3) +
                                  " deg), where the flight-path equations are singular; steer the velocity away "
                                  "from it (a negative angle of attack pitches it down), or fly integrator."
                                  "formulation = \"inertial\"",
                              t_int);
    return IntegrationError(head + " (tolerance too tight, or a stiff flight; try method = \"bdf\")", t_int);
  }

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
          // A root exactly at the time limit: the flight ends there (it would not move on).
          if (status == Status::kRunning && t >= mission.flight.max_time_s) end_at_time_limit();
        } else if (t == t_int && pending == Pending::kStop) {
          pending = Pending::kNone;
          end_at_time_limit();
        }
        if (t >= target) break;
        continue;
      }
      if (t >= target) break;
      // A sampled phase stops at the target: within rounding of it there is nothing to step
      // (CVODE refuses a first step shorter than its round-off after a restart).
      const bool sampled = sampled_phase();
      const double t_stop = sampled ? std::min(target, mission.flight.max_time_s) : mission.flight.max_time_s;
      if (sampled && t_stop - t_int <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t_stop)))
        break;
      t_step_start = t_int;
      if (++steps_taken > mission.integrator.max_steps) throw too_many_steps();
      Integrator::Outcome outcome;
      const double t_accepted = t_int;  // the step may move t_int before it fails
      try {
        // A held command may change at the target: no step goes past it while one is flown.
        outcome = integrator->step(t_stop, t_int, y_int.data(), roots_found);
      } catch (const IntegrationError& e) {
        // Name the quantity that went non-finite at the last accepted state, when one did.
        const std::string q = non_finite_quantity(t_accepted, flight_path(t_accepted, x_int));
        if (q.empty()) throw;
        throw IntegrationError("the equations of motion are not finite in phase '" + phase_cfg().name + "': " + q +
                                   " (an input out of its physical range? " + e.what() + ")",
                               t_accepted);
      }
      std::copy(y_int.begin(), y_int.begin() + kStateSize, x_int.begin());
      for (double v : x_int)
        if (!std::isfinite(v)) {
          const std::string q = non_finite_quantity(t_int, flight_path(t_int, x_int));
          throw IntegrationError("the state became non-finite in phase '" + phase_cfg().name + "': " + q, t_int);
        }
      if (mission.output.step_maxima) track_step_maxima();
      if (np > 0 && max_q.t_s != max_q_grad_t) update_max_q_sensitivity();
      // kStop at a sampled phase's target (before max_time_s) is the tick, not the time limit.
      const bool time_limit = outcome == Integrator::Outcome::kStop && t_int >= mission.flight.max_time_s;
      pending = outcome == Integrator::Outcome::kRoot ? Pending::kRoot : time_limit ? Pending::kStop : Pending::kNone;
    }
    if (status != Status::kRunning && !drops_flown) fly_drops();
    cpu_s += thread_cpu_seconds() - c0;
    return status;
  }

  /// After the flight: every dropped body to the ground.
  void fly_drops() {
    drops_flown = true;
    if (!mission.output.drop_impacts) return;
    for (const DroppedBody& b : dropped) drops.push_back(fly_drop_body(mission, b));
  }

  Summary summary() const {
    Summary s;
    s.status = status;
    s.message = message;
    s.t_final_s = t;
    s.final_phase = phase_cfg().name;
    s.alt_m = env.earth.altitude_m(x[kRadius], x[kLatitude]);
    s.lat_rad = geodetic_from_geocentric(x[kRadius], x[kLatitude], env.earth.radius_m, env.earth.flattening).lat_rad;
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
    s.epoch_utc = mission.launch.epoch_utc;
    std::string why;
    if (const auto jd0 = parse_utc_julian_date(mission.launch.epoch_utc, why); jd0 && !mission.launch.epoch_utc.empty()) {
      // The inertial x axis is Greenwich at lift-off: the node's right ascension of date adds
      // the sidereal time then; the node's local time is taken at the end of the flight.
      const bool inclined = s.orbit.inclination_rad > 0.0 && s.orbit.inclination_rad < kPi;
      if (inclined) {
        s.raan_of_date_rad = std::fmod(s.orbit.raan_rad + greenwich_mean_sidereal_time_rad(*jd0), 2.0 * kPi);
        s.ltan_h = local_time_of_ascending_node_h(s.raan_of_date_rad, *jd0 + t / 86400.0);
      }
    }
    s.losses.ideal_mps = x[kIdealDeltaV];
    s.losses.gravity_mps = x[kLossGravity];
    s.losses.gravity_coast_mps =
        gravity_loss_coast + (phase_open && !book.seg.thrusting ? x[kLossGravity] - phase_gravity_loss_start : 0.0);
    s.losses.drag_mps = x[kLossDrag];
    s.losses.steering_mps = x[kLossSteering];
    s.losses.back_pressure_mps = x[kLossBackPressure];
    s.losses.frame_mps = x[kFrameDeltaV];
    s.losses.relative_speed_gain_mps = x[kSpeed] - mission.launch.speed_mps;
    s.losses.inertial_speed_gain_mps = s.inertial_speed_mps - initial_inertial_speed;
    s.max_q_Pa = max_q;
    s.max_axial_accel_g = max_g;
    s.max_heat_flux_Wpm2 = max_heat;
    s.max_stagnation_heat_flux_Wpm2 = max_stagnation_heat;
    s.min_jettison_alt_m = min_jettison_alt;
    s.max_alpha_rad = max_alpha;
    s.max_q_alpha_Pa_rad = max_q_alpha;
    s.first_alpha_limited_t_s = first_alpha_limited_t;
    s.alpha_limited_rows = alpha_limited_rows;
    s.alpha_limited_s = alpha_limited_s;
    s.integrator = integrator->stats();
    s.cpu_time_s = cpu_s;
    s.drops = drops;
    if (status != Status::kRunning) s.warnings = plan_warnings(s);  // the plan as flown, once finished
    return s;
  }

  /// What looks wrong in a finished flight's plan (Summary::warnings, docs/outputs.md).
  std::vector<std::string> plan_warnings(const Summary& s) const {
    std::vector<std::string> w;
    const bool plan_done = s.status == Status::kOrbit || s.status == Status::kSuborbital;
    for (std::size_t i = 0; i < vehicle.stages.size(); ++i) {
      const StageConfig& sc = mission.vehicle.stages[i];
      if (!ignited[i]) {
        if (plan_done || std::isfinite(separation_residual_kg[i]))
          w.push_back("stage '" + sc.name + "' never ignited: its " + fixed(sc.propellant_mass_kg, 1) +
                      " kg of propellant were never used (no phase with thrust = true flew on it" +
                      (std::isfinite(separation_residual_kg[i]) ? ", and it was separated)" : ")"));
        continue;
      }
      // Propellant left in the stage that ended a plan short of orbit: a longer burn might have
      // reached it. (A cut-off that leaves a reserve on the way to orbit, or before a
      // separation, is a design choice: not warned about.)
      if (s.status == Status::kSuborbital && static_cast<int>(i) == stage && !std::isfinite(separation_residual_kg[i])) {
        const double left = book.propellant_left_kg[i];
        if (left > 0.01 * sc.propellant_mass_kg && left > 1.0)
          w.push_back("the flight plan ended short of orbit with " + fixed(left, 1) + " kg (" +
                      fixed(100.0 * left / sc.propellant_mass_kg, 1) + " %) of the propellant of stage '" + sc.name +
                      "' unburned");
      }
    }
    if (plan_done)
      for (std::size_t j = 0; j < vehicle.jettison_items.size(); ++j)
        if (item_attached[j]) {
          const std::string& name = vehicle.jettison_items[j].name;
          bool has_trigger = false;
          for (const auto& e : mission.flight.jettison_events) has_trigger = has_trigger || e.item == name;
          for (const auto& p : mission.flight.phases)
            for (const auto& i : p.jettison) has_trigger = has_trigger || i == name;
          w.push_back("jettison item '" + name + "' (" + fixed(vehicle.jettison_items[j].mass_kg, 1) +
                      " kg) was never dropped: " +
                      (has_trigger ? "its trigger never fired" : "no phase and no [[flight.jettison]] drops it"));
        }
    if (s.alpha_limited_s >= 10.0)
      w.push_back("the angle of attack was at its limit (alpha_max) for " + fixed(s.alpha_limited_s, 0) +
                  " s (between output rows, the first at t = " + fixed(s.first_alpha_limited_t_s, 1) +
                  " s): the steering asked for more turn than the limit allows");
    if (s.status == Status::kOrbit && s.alt_m < 100e3)
      w.push_back("the flight plan ended at " + fixed(s.alt_m / 1e3, 1) +
                  " km, inside the atmosphere: drag will bring the orbit down (perigee " +
                  fixed(s.perigee_alt_m / 1e3, 1) + " km)");
    return w;
  }
};

Simulation::Simulation(Mission mission, SteeringCallback external)
    : impl_(std::make_unique<Impl>(std::move(mission), std::move(external))) {}
Simulation::Simulation(Mission mission, const std::vector<std::string>& parameters)
    : impl_(std::make_unique<Impl>(std::move(mission), SteeringCallback{}, parameters)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

Status Simulation::run() { return advance_to(std::numeric_limits<double>::infinity()); }
Status Simulation::advance_to(double t_s) {
  detail::HostCall call;
  call.kind = detail::HostCall::Kind::kAdvance;
  call.target_s = t_s;
  try {
    const Status s = impl_->advance_to(t_s);
    impl_->host_log.push(call);
    return s;
  } catch (...) {
    call.threw = true;
    impl_->host_log.push(call);
    throw;
  }
}
void Simulation::set_command(const SampledCommand& command) {
  command.check();  // a rejected command changes nothing and is not recorded
  if (command == impl_->held_command) return;
  detail::HostCall call;
  call.kind = detail::HostCall::Kind::kSetCommand;
  call.command = command;
  try {
    impl_->set_command(command);  // the restart may fail after the command changed
    impl_->host_log.push(call);
  } catch (...) {
    call.threw = true;
    impl_->host_log.push(call);
    throw;
  }
}

Snapshot Simulation::save_state() const {
  Snapshot s;
  std::call_once(impl_->mission_copy_made, [this] {
    if (!impl_->mission_copy) impl_->mission_copy = std::make_shared<const Mission>(impl_->mission);
  });
  s.mission_ = impl_->mission_copy;
  s.parameters_ = impl_->parameter_paths;
  s.log_ = impl_->host_log;
  s.t_s_ = impl_->t;
  s.x_ = impl_->x;
  s.phase_ = impl_->phase;
  s.status_ = impl_->status;
  return s;
}

void Simulation::restore_state(const Snapshot& snapshot) { impl_ = Impl::replayed(snapshot, impl_->external); }

Simulation::Simulation(const Snapshot& snapshot, SteeringCallback external)
    : impl_(Impl::replayed(snapshot, std::move(external))) {}
const SampledCommand& Simulation::command() const { return impl_->held_command; }
long Simulation::command_changes() const { return impl_->command_changes; }
double Simulation::time_s() const { return impl_->t; }
const StateVector& Simulation::state() const { return impl_->x; }
FlightConditions Simulation::flight_conditions() const { return impl_->conditions(impl_->t, impl_->x); }
NavigationState Simulation::navigation() const {
  return navigation_state(flight_conditions(), impl_->env.earth.rotation_radps);
}
Linearisation Simulation::linearisation() const { return impl_->linearise(impl_->x, nullptr); }
Linearisation Simulation::linearisation(const StateVector& x, const std::array<double, kInputSize>* u) const {
  return impl_->linearise(x, u);
}
int Simulation::phase_index() const { return impl_->phase; }
const std::string& Simulation::phase_name() const { return impl_->phase_cfg().name; }
int Simulation::stage_index() const { return impl_->stage; }
Status Simulation::status() const { return impl_->status; }
const Trajectory& Simulation::trajectory() const { return impl_->trajectory; }
const std::vector<EventRecord>& Simulation::events() const { return impl_->events; }
std::vector<EventRecord> Simulation::event_table() const {
  std::vector<EventRecord> out = impl_->events;
  for (const DropImpact& d : impl_->drops) {
    if (!d.impacted) continue;
    EventRecord e;
    e.name = "impact " + d.name;
    e.trigger = "drop_impact";
    e.t_s = d.t_s;
    e.speed_mps = d.speed_mps;
    e.gamma_rad = d.gamma_rad;
    e.lat_rad = d.lat_rad;
    e.lon_rad = d.lon_rad;
    e.downrange_m = d.range_m;
    e.mass_before_kg = e.mass_after_kg = d.mass_kg;
    out.push_back(e);
  }
  return out;
}
Summary Simulation::summary() const { return impl_->summary(); }
const Mission& Simulation::mission() const { return impl_->mission; }
FlightSensitivities Simulation::sensitivities() const { return impl_->sensitivities(); }

}  // namespace mslv
