// The stepping executive (include/mslv/simulation/simulation.hpp), its status, events and
// flight conditions. The GIL is released while C++ integrates; run() integrates in chunks and
// checks for Ctrl-C between them.
#include <cstdio>
#include <cstring>
#include <sstream>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include "bindings.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/core/state.hpp"
#include "mslv/dynamics/flight_conditions.hpp"
#include "mslv/io/output_writers.hpp"
#include "mslv/simulation/status.hpp"
#include "mslv/simulation/trajectory.hpp"

namespace mslv_py {
namespace {
using namespace mslv;

constexpr double kRunChunk_s = 10.0;  // mission time between two Ctrl-C checks in run()

/// Flight-path state with named accessors (core/state.hpp layout).
struct PyState {
  StateVector x{};
};
/// A snapshot and whether the flight it saved had already failed (PySimulation::failure).
struct PySnapshot {
  Snapshot snap;
  std::string failure;
};

double rad2deg(double r) { return r * 180.0 / kPi; }

Simulation& checked(PySimulation& s) {
  if (!s.failure.empty())
    raise_mslv_error("SimulationError", "the simulation failed earlier and cannot continue: " + s.failure, py::dict());
  return *s.sim;
}

Status advance(PySimulation& s, double t_s) {
  Simulation& sim = checked(s);
  try {
    py::gil_scoped_release nogil;
    return sim.advance_to(t_s);
  } catch (const CallbackError& e) {
    s.failure = e.what();
    raise_callback_error(*s.callback);
  } catch (const std::exception& e) {
    s.failure = e.what();
    throw;
  }
}

Status run(PySimulation& s) {
  Simulation& sim = checked(s);
  for (;;) {
    const Status st = advance(s, sim.time_s() + kRunChunk_s);
    if (st != Status::kRunning) return st;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C: KeyboardInterrupt
  }
}

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(double));
  return a;
}

py::dict trajectory_dict(const Trajectory& t) {
  py::dict d;
  const auto& names = t.names();
  const auto& cols = t.columns();
  for (std::size_t i = 0; i < names.size(); ++i) d[py::str(names[i])] = to_array(cols[i]);
  return d;
}

std::string summary_text(const PySimulation& s) {
  std::ostringstream os;
  write_summary_json(os, s.sim->summary(), s.sim->mission());
  return os.str();
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::enum_<Status>(m, "Status", "How a flight ended (running = not yet).")
      .value("running", Status::kRunning)
      .value("orbit", Status::kOrbit)
      .value("suborbital", Status::kSuborbital)
      .value("impact", Status::kImpact)
      .value("stalled", Status::kStalled)
      .value("time_limit", Status::kTimeLimit)
      .value("no_liftoff", Status::kNoLiftoff);

  py::class_<EventRecord> ev(m, "EventRecord",
                             "One event (phase end, separation, jettison, termination); values before/after the jump.");
  ev.def_readonly("name", &EventRecord::name, "Event name, e.g. 'S1 turn end, S1 separation'.")
      .def_readonly("trigger", &EventRecord::trigger, "Trigger that fired (file name of the kind).")
      .def_readonly("t_s", &EventRecord::t_s, "Event time [s].")
      .def_readonly("phase_before", &EventRecord::phase_before)
      .def_readonly("phase_after", &EventRecord::phase_after, "Phase after the event ('' if the flight ended).")
      .def_readonly("stage_before", &EventRecord::stage_before, "1-based lowest attached stage before.")
      .def_readonly("stage_after", &EventRecord::stage_after, "1-based lowest attached stage after.")
      .def_readonly("alt_m", &EventRecord::alt_m, "Altitude [m].")
      .def_readonly("speed_mps", &EventRecord::speed_mps, "Earth-relative speed [m/s].")
      .def_readonly("gamma_rad", &EventRecord::gamma_rad, "Flight-path angle just before [rad].")
      .def_readonly("downrange_m", &EventRecord::downrange_m, "Downrange [m] (an impact: range from the pad).")
      .def_readonly("lat_rad", &EventRecord::lat_rad, "Latitude [rad]: geocentric on a sphere, geodetic on WGS-84.")
      .def_readonly("lon_rad", &EventRecord::lon_rad, "Longitude [rad].")
      .def_readonly("mass_before_kg", &EventRecord::mass_before_kg)
      .def_readonly("mass_after_kg", &EventRecord::mass_after_kg)
      .def_readonly("alpha_before_rad", &EventRecord::alpha_before_rad)
      .def_readonly("alpha_after_rad", &EventRecord::alpha_after_rad)
      .def_readonly("gamma_rate_before_radps", &EventRecord::gamma_rate_before_radps)
      .def_readonly("gamma_rate_after_radps", &EventRecord::gamma_rate_after_radps)
      .def_readonly("thrust_before_N", &EventRecord::thrust_before_N)
      .def_readonly("thrust_after_N", &EventRecord::thrust_after_N)
      .def_property_readonly("gamma_deg", [](const EventRecord& e) { return rad2deg(e.gamma_rad); }, "[deg]")
      .def_property_readonly("lat_deg", [](const EventRecord& e) { return rad2deg(e.lat_rad); }, "[deg]")
      .def_property_readonly("lon_deg", [](const EventRecord& e) { return rad2deg(e.lon_rad); },
                             "Longitude [deg], continuous along the flight (not wrapped: events.csv and "
                             "events_to_pandas() wrap it to [-180, 180]).")
      .def_property_readonly("alpha_before_deg", [](const EventRecord& e) { return rad2deg(e.alpha_before_rad); })
      .def_property_readonly("alpha_after_deg", [](const EventRecord& e) { return rad2deg(e.alpha_after_rad); })
      .def("__repr__", [](const EventRecord& e) {
        std::ostringstream os;
        os << "EventRecord('" << e.name << "', t_s=" << e.t_s << ", alt_m=" << e.alt_m << ")";
        return os.str();
      });

  py::class_<PyState> st(m, "State", "Flight-path state (read-only). Radians, SI; the loss integrals in m/s.");
  st.def_property_readonly("r_m", [](const PyState& s) { return s.x[kRadius]; }, "Distance from the Earth's centre [m].")
      .def_property_readonly("lon_rad", [](const PyState& s) { return s.x[kLongitude]; }, "Longitude [rad].")
      .def_property_readonly("lat_rad", [](const PyState& s) { return s.x[kLatitude]; }, "Geocentric latitude [rad].")
      .def_property_readonly("speed_mps", [](const PyState& s) { return s.x[kSpeed]; }, "Earth-relative speed [m/s].")
      .def_property_readonly("gamma_rad", [](const PyState& s) { return s.x[kFlightPathAngle]; }, "Flight-path angle [rad].")
      .def_property_readonly("chi_rad", [](const PyState& s) { return s.x[kHeading]; }, "Heading [rad].")
      .def_property_readonly("mass_kg", [](const PyState& s) { return s.x[kMass]; }, "Mass [kg].")
      .def_property_readonly("downrange_m", [](const PyState& s) { return s.x[kDownrange]; }, "Downrange [m].")
      .def_property_readonly("loss_gravity_mps", [](const PyState& s) { return s.x[kLossGravity]; })
      .def_property_readonly("loss_drag_mps", [](const PyState& s) { return s.x[kLossDrag]; })
      .def_property_readonly("loss_steering_mps", [](const PyState& s) { return s.x[kLossSteering]; })
      .def_property_readonly("loss_back_pressure_mps", [](const PyState& s) { return s.x[kLossBackPressure]; })
      .def_property_readonly("ideal_delta_v_mps", [](const PyState& s) { return s.x[kIdealDeltaV]; })
      .def_property_readonly("frame_delta_v_mps", [](const PyState& s) { return s.x[kFrameDeltaV]; })
      .def_property_readonly("lat_deg", [](const PyState& s) { return rad2deg(s.x[kLatitude]); })
      .def_property_readonly("lon_deg", [](const PyState& s) { return rad2deg(s.x[kLongitude]); })
      .def_property_readonly("gamma_deg", [](const PyState& s) { return rad2deg(s.x[kFlightPathAngle]); })
      .def_property_readonly("chi_deg", [](const PyState& s) { return rad2deg(s.x[kHeading]); })
      .def("to_numpy", [](const PyState& s) { return to_array(std::vector<double>(s.x.begin(), s.x.end())); },
           "The raw state vector (core/state.hpp order).")
      .def("__repr__", [](const PyState& s) {
        std::ostringstream os;
        os << "State(r_m=" << s.x[kRadius] << ", speed_mps=" << s.x[kSpeed] << ", gamma_deg="
           << rad2deg(s.x[kFlightPathAngle]) << ", mass_kg=" << s.x[kMass] << ")";
        return os.str();
      });

  py::class_<KinematicState>(m, "KinematicState", "Kinematic state in flight-path variables (radians, SI).")
      .def_readonly("t_s", &KinematicState::t_s)
      .def_readonly("r_m", &KinematicState::r_m)
      .def_readonly("lon_rad", &KinematicState::lon_rad)
      .def_readonly("lat_rad", &KinematicState::lat_rad)
      .def_readonly("speed_mps", &KinematicState::speed_mps)
      .def_readonly("gamma_rad", &KinematicState::gamma_rad)
      .def_readonly("chi_rad", &KinematicState::chi_rad)
      .def_readonly("mass_kg", &KinematicState::mass_kg);
  py::class_<AtmosphereSample>(m, "AtmosphereSample", "Air at one altitude.")
      .def_readonly("density_kgpm3", &AtmosphereSample::density_kgpm3, "[kg/m^3]")
      .def_readonly("pressure_Pa", &AtmosphereSample::pressure_Pa, "[Pa]")
      .def_readonly("temperature_K", &AtmosphereSample::temperature_K, "[K]")
      .def_readonly("speed_of_sound_mps", &AtmosphereSample::speed_of_sound_mps, "[m/s]");
  py::class_<GravitySample>(m, "GravitySample", "Gravity: radial (towards the centre) and northward [m/s^2].")
      .def_readonly("radial_mps2", &GravitySample::radial_mps2)
      .def_readonly("north_mps2", &GravitySample::north_mps2);
  py::class_<FlightConditions>(m, "FlightConditions",
                               "Everything derived from one state: air, gravity, thrust, steering, forces (read-only).")
      .def_readonly("x", &FlightConditions::x, "KinematicState.")
      .def_readonly("alt_m", &FlightConditions::alt_m, "Altitude [m] (above the ellipsoid on WGS-84).")
      .def_readonly("geodetic_lat_rad", &FlightConditions::geodetic_lat_rad,
                    "Geodetic latitude [rad] (the geocentric one on a sphere).")
      .def_readonly("air", &FlightConditions::air, "AtmosphereSample.")
      .def_readonly("mach", &FlightConditions::mach, "Mach number [-].")
      .def_readonly("q_Pa", &FlightConditions::q_Pa, "Dynamic pressure [Pa].")
      .def_readonly("heat_flux_Wpm2", &FlightConditions::heat_flux_Wpm2, "Free-molecular heat flux [W/m^2].")
      .def_readonly("gravity", &FlightConditions::gravity, "GravitySample.")
      .def_readonly("thrust_vac_N", &FlightConditions::thrust_vac_N, "Vacuum thrust times throttle [N].")
      .def_readonly("thrust_N", &FlightConditions::thrust_N, "Thrust at ambient pressure [N].")
      .def_readonly("mass_flow_kgps", &FlightConditions::mass_flow_kgps, "[kg/s]")
      .def_readonly("throttle", &FlightConditions::throttle, "[-]")
      .def_readonly("mass_fraction", &FlightConditions::mass_fraction, "mu = 1 - m/m_0i [-].")
      .def_readonly("mode", &FlightConditions::mode, "SteeringCommand.Mode flown.")
      .def_readonly("alpha_rad", &FlightConditions::alpha_rad, "Angle of attack [rad].")
      .def_readonly("beta_rad", &FlightConditions::beta_rad, "Sideslip [rad].")
      .def_readonly("alpha_limited", &FlightConditions::alpha_limited)
      .def_readonly("cd", &FlightConditions::cd)
      .def_readonly("cl_alpha_per_rad", &FlightConditions::cl_alpha_per_rad,
                    "C_L / alpha [1/rad]: the lift-curve slope, or with a lift table the secant C_L(alpha_t) / alpha_t")
      .def_readonly("aero_alpha_rad", &FlightConditions::aero_alpha_rad,
                    "Angle of attack against the air-relative velocity [rad] (alpha_rad in calm air).")
      .def_readonly("aero_beta_rad", &FlightConditions::aero_beta_rad, "Sideslip against the air [rad].")
      .def_property_readonly("airspeed_mps", [](const FlightConditions& f) { return f.air_velocity.speed_mps; },
                             "|v - w| [m/s].")
      .def_property_readonly("wind_north_mps", [](const FlightConditions& f) { return f.wind.north_mps; },
                             "Wind towards the north [m/s].")
      .def_property_readonly("wind_east_mps", [](const FlightConditions& f) { return f.wind.east_mps; },
                             "Wind towards the east [m/s].")
      .def_readonly("drag_N", &FlightConditions::drag_N)
      .def_readonly("lift_N", &FlightConditions::lift_N)
      .def_readonly("side_force_N", &FlightConditions::side_force_N)
      .def_readonly("force_along_N", &FlightConditions::force_along_N, "F_V [N].")
      .def_readonly("force_normal_N", &FlightConditions::force_normal_N, "F_N [N].")
      .def_readonly("force_side_N", &FlightConditions::force_side_N, "F_S [N].")
      .def_property_readonly("alpha_deg", [](const FlightConditions& f) { return rad2deg(f.alpha_rad); })
      .def_property_readonly("pitch_rad", [](const FlightConditions& f) { return pitch_angle(f); },
                             "Thrust-axis elevation above the local horizontal [rad].")
      .def_property_readonly(
          "axial_accel_mps2",
          [](const FlightConditions& f) {
            double axial = 0.0, normal = 0.0;
            body_accelerations(f, axial, normal);
            return axial;
          },
          "Sensed acceleration along the thrust axis [m/s^2].");
  auto vec3 = [](const Eigen::Vector3d& v) { return to_array({v.x(), v.y(), v.z()}); };
  auto quat = [](const Eigen::Quaterniond& q) { return to_array({q.w(), q.x(), q.y(), q.z()}); };
  py::class_<NavigationState>(m, "NavigationState",
                              "Position, velocity, attitude and specific force in the frames a testbed reads\n"
                              "(docs/testbed.md, Outputs): ECI (x through Greenwich at t = 0), ECEF, NED of the\n"
                              "local (geodetic) vertical, body (x along the thrust axis). Read-only.")
      .def_readonly("t_s", &NavigationState::t_s, "Mission time [s].")
      .def_readonly("lat_rad", &NavigationState::lat_rad, "Geodetic latitude (geocentric on a sphere) [rad].")
      .def_readonly("lon_rad", &NavigationState::lon_rad, "Longitude in (-pi, pi] [rad].")
      .def_readonly("alt_m", &NavigationState::alt_m, "Height above the ellipsoid (sphere) [m].")
      .def_property_readonly("lat_deg", [](const NavigationState& n) { return rad2deg(n.lat_rad); })
      .def_property_readonly("lon_deg", [](const NavigationState& n) { return rad2deg(n.lon_rad); })
      .def_property_readonly("r_eci_m", [=](const NavigationState& n) { return vec3(n.r_eci_m); }, "[m], shape (3,).")
      .def_property_readonly("v_eci_mps", [=](const NavigationState& n) { return vec3(n.v_eci_mps); },
                             "Inertial velocity [m/s].")
      .def_property_readonly("r_ecef_m", [=](const NavigationState& n) { return vec3(n.r_ecef_m); }, "[m].")
      .def_property_readonly("v_ecef_mps", [=](const NavigationState& n) { return vec3(n.v_ecef_mps); },
                             "Earth-relative velocity in ECEF axes [m/s].")
      .def_property_readonly("v_ned_mps", [=](const NavigationState& n) { return vec3(n.v_ned_mps); },
                             "Earth-relative velocity, north/east/down [m/s].")
      .def_property_readonly("q_ned_from_body", [=](const NavigationState& n) { return quat(n.q_ned_from_body); },
                             "Attitude quaternion [w, x, y, z] (scalar first): v_ned = q v_body q*.")
      .def_property_readonly("q_eci_from_body", [=](const NavigationState& n) { return quat(n.q_eci_from_body); },
                             "Attitude quaternion against ECI [w, x, y, z].")
      .def_readonly("roll_rad", &NavigationState::roll_rad, "3-2-1 Euler roll against NED [rad].")
      .def_readonly("pitch_rad", &NavigationState::pitch_rad, "Euler pitch: elevation of the thrust axis [rad].")
      .def_readonly("yaw_rad", &NavigationState::yaw_rad, "Euler yaw: azimuth of the thrust axis from north [rad].")
      .def_property_readonly("roll_deg", [](const NavigationState& n) { return rad2deg(n.roll_rad); })
      .def_property_readonly("pitch_deg", [](const NavigationState& n) { return rad2deg(n.pitch_rad); })
      .def_property_readonly("yaw_deg", [](const NavigationState& n) { return rad2deg(n.yaw_rad); })
      .def_property_readonly("specific_force_body_mps2",
                             [=](const NavigationState& n) { return vec3(n.specific_force_body_mps2); },
                             "What an accelerometer measures (thrust and aerodynamic force per unit mass), body axes\n"
                             "[m/s^2].")
      .def("__repr__", [](const NavigationState& n) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "NavigationState(t_s=%.3f, lat_deg=%.6f, lon_deg=%.6f, alt_m=%.1f, pitch_deg=%.2f, yaw_deg=%.2f)",
                      n.t_s, rad2deg(n.lat_rad), rad2deg(n.lon_rad), n.alt_m, rad2deg(n.pitch_rad), rad2deg(n.yaw_rad));
        return std::string(buf);
      });

  py::class_<PySnapshot>(m, "Snapshot",
                         "A saved point of a flight (Simulation.save_state): restore_state puts it back on any\n"
                         "Simulation and the flight continues bit-identically (docs/testbed.md, Snapshots).")
      .def_property_readonly("t_s", [](const PySnapshot& p) { return p.snap.time_s(); }, "Mission time saved [s].")
      .def_property_readonly("state", [](const PySnapshot& p) { return PyState{p.snap.state()}; }, "State saved.")
      .def_property_readonly("phase_index", [](const PySnapshot& p) { return p.snap.phase_index(); })
      .def_property_readonly("status", [](const PySnapshot& p) { return p.snap.status(); })
      .def_property_readonly("mission", [](const PySnapshot& p) { return p.snap.mission(); }, "The mission (a copy).")
      .def_property_readonly("calls", [](const PySnapshot& p) { return p.snap.calls(); },
                             "Host calls (commands, advances) a restore replays.")
      .def("__repr__", [](const PySnapshot& p) {
        return "Snapshot(t_s=" + std::to_string(p.snap.time_s()) + ", phase_index=" + std::to_string(p.snap.phase_index()) +
               ", calls=" + std::to_string(p.snap.calls()) + ")";
      });

  py::class_<PySimulation>(m, "Simulation",
                           "One flight, stepped from Python: advance_to(t) / state / flight_conditions() in a loop,\n"
                           "or run(). Not thread-safe itself; different Simulations may run on different threads.")
      .def(py::init([](const Mission& mission, py::object steering) {
             auto s = std::make_unique<PySimulation>();
             s->callback = std::make_shared<PyCallbackState>();
             s->callback->error = py::none();
             SteeringCallback cb;
             if (!steering.is_none()) {
               if (!PyCallable_Check(steering.ptr())) throw py::type_error("steering must be callable or None");
               s->callback->fn = steering;
               cb = make_steering_callback(s->callback);
             }
             s->sim = std::make_unique<Simulation>(mission, std::move(cb));
             return s;
           }),
           py::arg("mission"), py::arg("steering") = py::none(),
           "Validates `mission` (a copy is taken) and builds the models. `steering(SteeringInput) ->\n"
           "SteeringCommand | (alpha_rad, beta_rad, throttle)` serves phases with ExternalSteeringConfig.\n"
           "Raises ConfigError.")
      .def("run", &run,
           "Flies to the end of the flight plan (or another ending) and returns the Status. The GIL is\n"
           "released while C++ integrates; Ctrl-C raises KeyboardInterrupt. Raises SimulationError.")
      .def("advance_to", &advance, py::arg("t_s"),
           "Flies until mission time t_s [s] or an ending; returns the Status (running if not finished).")
      .def(
          "set_command",
          [](PySimulation& s, std::optional<double> alpha_deg, std::optional<double> beta_deg,
             std::optional<double> pitch_deg, std::optional<double> yaw_deg, double throttle) {
            SampledCommand c;
            const bool attitude = pitch_deg.has_value() || yaw_deg.has_value();
            if (attitude && (alpha_deg || beta_deg))
              throw ConfigError("set_command: give alpha_deg/beta_deg or pitch_deg/yaw_deg, not both", "", "command");
            if (attitude && !(pitch_deg && yaw_deg))
              throw ConfigError("set_command: an attitude needs both pitch_deg and yaw_deg", "", "command");
            c.kind = attitude ? SampledCommand::Kind::kAttitude : SampledCommand::Kind::kAngles;
            c.alpha_rad = alpha_deg.value_or(0.0) * kDegToRad;
            c.beta_rad = beta_deg.value_or(0.0) * kDegToRad;
            c.pitch_rad = pitch_deg.value_or(0.0) * kDegToRad;
            c.yaw_rad = yaw_deg.value_or(0.0) * kDegToRad;
            c.throttle = throttle;
            // Range errors in the units given (C++ checks again, in radians).
            auto in_deg = [](const char* name, std::optional<double> v, double limit) {
              if (v && !(std::abs(*v) <= limit))
                throw ConfigError("set_command: " + std::string(name) + " = " + py::str(py::float_(*v)).cast<std::string>() +
                                      "; it must be finite, |" + name + "| <= " + py::str(py::float_(limit)).cast<std::string>(),
                                  "", "command");
            };
            in_deg("alpha_deg", alpha_deg, 180.0);
            in_deg("beta_deg", beta_deg, 180.0);
            in_deg("pitch_deg", pitch_deg, 90.0);
            in_deg("yaw_deg", yaw_deg, 1e9);
            if (!(throttle >= 0.0 && throttle <= 1.0))
              throw ConfigError("set_command: throttle = " + py::str(py::float_(throttle)).cast<std::string>() +
                                    "; it must be between 0 and 1", "", "command");
            checked(s).set_command(c);
          },
          py::kw_only(), py::arg("alpha_deg") = py::none(), py::arg("beta_deg") = py::none(),
          py::arg("pitch_deg") = py::none(), py::arg("yaw_deg") = py::none(), py::arg("throttle") = 1.0,
          "Sets the command a phase with steering law \"sampled\" holds until the next call (a testbed's\n"
          "zero-order hold): the thrust axis by alpha_deg/beta_deg against the Earth-relative velocity, or\n"
          "by pitch_deg (above the local horizontal) and yaw_deg (azimuth from north), and the throttle.\n"
          "Call it at each tick, then advance_to the next: the integrator stops at every target while a\n"
          "sampled phase flies and restarts there when the command changed. Raises ConfigError.")
      .def_property_readonly("command_changes", [](PySimulation& s) { return s.sim->command_changes(); },
                             "set_command calls that changed the command while a sampled phase flew.")
      .def_property_readonly("time_s", [](PySimulation& s) { return s.sim->time_s(); }, "Mission time [s].")
      .def_property_readonly("state", [](PySimulation& s) { return PyState{s.sim->state()}; },
                             "State at time_s (a copy).")
      .def("flight_conditions", [](PySimulation& s) { return checked(s).flight_conditions(); },
           "FlightConditions at time_s (calls the steering law once).")
      .def("navigation", [](PySimulation& s) { return checked(s).navigation(); },
           "NavigationState at time_s: geodetic, ECI/ECEF/NED position and velocity, attitude, specific force.")
      .def(
          "linearise",
          [](PySimulation& s, std::optional<std::vector<double>> x, std::optional<std::vector<double>> u) {
            const Simulation& sim = checked(s);
            StateVector xs = sim.state();
            if (x) {
              if (x->size() != kStateSize)
                throw ConfigError("linearise: x must have " + std::to_string(kStateSize) + " values (mslv.STATE_NAMES), got " +
                                  std::to_string(x->size()));
              std::copy(x->begin(), x->end(), xs.begin());
            }
            std::array<double, kInputSize> us{};
            if (u) {
              if (u->size() != kInputSize)
                throw ConfigError("linearise: u must have 3 values (alpha_rad, beta_rad, throttle), got " + std::to_string(u->size()));
              std::copy(u->begin(), u->end(), us.begin());
            }
            const Linearisation L = sim.linearisation(xs, u ? &us : nullptr);
            py::dict d;
            d["t_s"] = L.t_s;
            d["phase_index"] = L.phase_index;
            d["stage_index"] = L.stage_index;
            d["mode"] = L.mode == SteeringMode::kHold ? "hold" : "attitude";
            d["x"] = to_array(std::vector<double>(L.x.begin(), L.x.end()));
            d["xdot"] = to_array(std::vector<double>(L.xdot.begin(), L.xdot.end()));
            d["u"] = to_array(std::vector<double>(L.u.begin(), L.u.end()));
            d["A"] = Eigen::MatrixXd(L.A);
            d["B"] = Eigen::MatrixXd(L.B);
            d["A_closed"] = Eigen::MatrixXd(L.A_closed);
            d["specific_force_body_mps2"] = to_array({L.specific_force_body_mps2.x(), L.specific_force_body_mps2.y(),
                                                      L.specific_force_body_mps2.z()});
            d["C_imu"] = Eigen::MatrixXd(L.C_imu);
            d["D_imu"] = Eigen::MatrixXd(L.D_imu);
            d["C_imu_closed"] = Eigen::MatrixXd(L.C_imu_closed);
            d["closed_loop"] = L.closed_loop;
            return d;
          },
          py::arg("x") = py::none(), py::arg("u") = py::none(),
          "The equations of motion linearised at time_s (docs/linearisation.md): a dict with A = df/dx\n"
          "(14 x 14, the order of mslv.STATE_NAMES) and B = df/du (14 x 3, u = alpha_rad,\n"
          "beta_rad, throttle) with the command held, A_closed with the phase's steering law feeding\n"
          "back (NaN unless closed_loop), x, xdot = f(t, x, u), u, mode ('attitude' or 'hold'),\n"
          "specific_force_body_mps2 (an IMU's output) with C_imu = its d/dx (3 x 14), D_imu = d/du and\n"
          "C_imu_closed,\n"
          "phase_index, stage_index. x: another state to linearise about (same time and segment);\n"
          "u: the command to hold (default: the one realised at x). Exact (automatic differentiation).")
      .def("save_state", [](PySimulation& s) { return PySnapshot{s.sim->save_state(), s.failure}; },
           "Snapshot of the flight at time_s (cheap: no copy of the trajectory).")
      .def(
          "restore_state",
          [](PySimulation& s, const PySnapshot& p) {
            // The replay may call the steering function again, including a call that raised in
            // the saved flight (whose error the replay then ignores): start and end clean.
            s.callback->error = py::none();
            try {
              py::gil_scoped_release nogil;
              s.sim->restore_state(p.snap);
            } catch (const CallbackError&) {
              raise_callback_error(*s.callback);
            }
            s.callback->error = py::none();
            s.failure = p.failure;
          },
          py::arg("snapshot"),
          "Replaces this flight by the one saved in `snapshot` (its mission; this Simulation's steering\n"
          "function), which then continues bit-identically. Costs a replay from t = 0. Raises ConfigError\n"
          "if the replay does not reproduce the saved state (a steering function that is not pure).")
      .def_property_readonly("phase_index", [](PySimulation& s) { return s.sim->phase_index(); }, "0-based phase.")
      .def_property_readonly("phase_name", [](PySimulation& s) { return s.sim->phase_name(); })
      .def_property_readonly("stage_index", [](PySimulation& s) { return s.sim->stage_index(); },
                             "0-based lowest attached stage.")
      .def_property_readonly("status", [](PySimulation& s) { return s.sim->status(); })
      .def_property_readonly("finished", [](PySimulation& s) { return s.sim->finished(); })
      .def_property_readonly("mission", [](PySimulation& s) { return s.sim->mission(); }, "The mission flown (a copy).")
      .def_property_readonly("trajectory_rows", [](PySimulation& s) { return s.sim->trajectory().rows(); })
      .def_property_readonly("trajectory_names", [](PySimulation& s) { return s.sim->trajectory().names(); },
                             "Column names, in CSV order.")
      .def("trajectory", [](PySimulation& s) { return trajectory_dict(s.sim->trajectory()); },
           "The recorded time series: {column name: numpy.ndarray} (copies), names with units.")
      .def("trajectory_column", [](PySimulation& s, const std::string& name) { return to_array(s.sim->trajectory().column(name)); },
           py::arg("name"), "One column as a numpy array (a copy). Raises ConfigError for an unknown name.")
      .def_property_readonly("events", [](PySimulation& s) { return s.sim->events(); }, "List of EventRecord (copies).")
      .def_property_readonly("event_table", [](PySimulation& s) { return s.sim->event_table(); },
                             "events followed by the dropped bodies' impacts (what events.csv holds).")
      .def("summary", [](PySimulation& s) { return py::module_::import("json").attr("loads")(summary_text(s)); },
           "The summary as a dict, with the fields of summary.json (degrees, SI; None for non-finite).")
      .def("summary_json", &summary_text, "The summary as JSON text (what mslv-run --summary writes).")
      .def_property_readonly("failed", [](PySimulation& s) { return !s.failure.empty(); },
                             "True once a run raised: the simulation cannot continue.");
}

}  // namespace mslv_py
