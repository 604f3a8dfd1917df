// Steering interface (include/mslv/guidance/steering.hpp): what a Python steering function sees
// and returns, and the adapter that lets the C++ core call it.
#include "bindings.hpp"
#include "mslv/guidance/steering.hpp"

namespace mslv_py {
namespace {
using namespace mslv;

SteeringCommand to_command(const py::handle& r) {
  if (py::isinstance<SteeringCommand>(r)) return r.cast<SteeringCommand>();
  if (py::isinstance<py::tuple>(r) || py::isinstance<py::list>(r)) {
    const py::sequence seq = r.cast<py::sequence>();
    if (seq.size() >= 1 && seq.size() <= 3) {
      SteeringCommand c;
      c.mode = SteeringCommand::Mode::kAttitude;
      c.alpha_rad = seq[0].cast<double>();
      if (seq.size() > 1) c.beta_rad = seq[1].cast<double>();
      if (seq.size() > 2) c.throttle = seq[2].cast<double>();
      return c;
    }
  }
  throw py::type_error("steering function must return a SteeringCommand or a tuple (alpha_rad[, beta_rad[, throttle]]), got " +
                       std::string(py::str(py::type::handle_of(r).attr("__name__"))));
}
}  // namespace

SteeringCallback make_steering_callback(const std::shared_ptr<PyCallbackState>& state) {
  // Copies of the std::function share `state`; no Python object is copied without the GIL.
  return [state](const SteeringInput& in) -> SteeringCommand {
    py::gil_scoped_acquire gil;
    if (state->error && !state->error.is_none())  // an earlier call failed: stop at once
      throw CallbackError("steering callback failed");
    try {
      py::object r = state->fn(in);
      return to_command(r);
    } catch (py::error_already_set& e) {
      state->error = e.value();
      state->error_t_s = in.t_s;
      throw CallbackError("steering callback raised an exception");
    } catch (const py::cast_error& e) {
      state->error = py::module_::import("builtins").attr("TypeError")(std::string("steering function result: ") + e.what());
      state->error_t_s = in.t_s;
      throw CallbackError(e.what());
    } catch (const py::type_error& e) {
      state->error = py::module_::import("builtins").attr("TypeError")(e.what());
      state->error_t_s = in.t_s;
      throw CallbackError(e.what());
    }
  };
}

void bind_guidance(py::module_& m) {
  py::class_<SteeringInput> in(m, "SteeringInput",
                               "What a steering function is given (read-only). Angles in radians, SI otherwise.");
  in.def(py::init<>())
      .def_readonly("t_s", &SteeringInput::t_s, "Mission elapsed time [s].")
      .def_readonly("phase_time_s", &SteeringInput::phase_time_s, "Time since the current phase began [s].")
      .def_readonly("r_m", &SteeringInput::r_m, "Distance from the Earth's centre [m].")
      .def_readonly("lon_rad", &SteeringInput::lon_rad, "Longitude [rad].")
      .def_readonly("lat_rad", &SteeringInput::lat_rad, "Geocentric latitude [rad].")
      .def_readonly("vertical_tilt_rad", &SteeringInput::vertical_tilt_rad,
                    "Geodetic minus geocentric latitude [rad] (0 on a sphere): the ellipsoid's vertical is the\n"
                    "geocentric one tilted north by this angle.")
      .def_readonly("alt_m", &SteeringInput::alt_m, "Altitude [m].")
      .def_readonly("speed_mps", &SteeringInput::speed_mps, "Earth-relative speed V [m/s].")
      .def_readonly("gamma_rad", &SteeringInput::gamma_rad, "Flight-path angle [rad].")
      .def_readonly("chi_rad", &SteeringInput::chi_rad, "Heading from north towards east [rad].")
      .def_readonly("mass_kg", &SteeringInput::mass_kg, "Vehicle mass [kg].")
      .def_readonly("mass_fraction", &SteeringInput::mass_fraction, "mu = 1 - m / m_0i of the burning stage [-].")
      .def_readonly("mass_fraction_rate_ps", &SteeringInput::mass_fraction_rate_ps, "dmu/dt [1/s].")
      .def_readonly("mach", &SteeringInput::mach, "Mach number [-].")
      .def_readonly("q_Pa", &SteeringInput::q_Pa, "Dynamic pressure [Pa].")
      .def_readonly("thrust_N", &SteeringInput::thrust_N, "Thrust at full throttle [N].")
      .def_property_readonly("gamma_deg", [](const SteeringInput& s) { return s.gamma_rad * 180.0 / kPi; },
                             "Flight-path angle [deg].");

  py::class_<SteeringCommand> cmd(m, "SteeringCommand",
                                  "What a steering function returns: SteeringCommand(alpha_rad=..., beta_rad=..., throttle=...).");
  py::enum_<SteeringCommand::Mode>(cmd, "Mode", "How the command is flown.")
      .value("attitude", SteeringCommand::Mode::kAttitude, "fly alpha_rad, beta_rad as given")
      .value("flight_path_rate", SteeringCommand::Mode::kFlightPathRate,
             "realise d(gamma)/dt = gamma_rate_radps; alpha solved by the dynamics")
      .value("hold", SteeringCommand::Mode::kHold, "gamma and heading frozen, alpha = beta = 0");
  cmd.def(py::init([](SteeringCommand::Mode mode, double alpha, double beta, double throttle, double gamma_rate,
                      double alpha_max) {
            SteeringCommand c;
            c.mode = mode;
            c.alpha_rad = alpha;
            c.beta_rad = beta;
            c.throttle = throttle;
            c.gamma_rate_radps = gamma_rate;
            c.alpha_max_rad = alpha_max;
            return c;
          }),
          py::kw_only(), py::arg("mode") = SteeringCommand::Mode::kAttitude, py::arg("alpha_rad") = 0.0,
          py::arg("beta_rad") = 0.0, py::arg("throttle") = 1.0, py::arg("gamma_rate_radps") = 0.0,
          py::arg("alpha_max_rad") = 0.0)
      .def_readwrite("mode", &SteeringCommand::mode, "SteeringCommand.Mode.")
      .def_readwrite("alpha_rad", &SteeringCommand::alpha_rad, "Angle of attack, positive turning the velocity up [rad].")
      .def_readwrite("beta_rad", &SteeringCommand::beta_rad, "Sideslip/yaw angle, positive towards increasing heading [rad].")
      .def_readwrite("throttle", &SteeringCommand::throttle, "Scales vacuum thrust and mass flow, in [0, 1].")
      .def_readwrite("gamma_rate_radps", &SteeringCommand::gamma_rate_radps, "For mode flight_path_rate [rad/s].")
      .def_readwrite("alpha_max_rad", &SteeringCommand::alpha_max_rad, "For flight_path_rate: |alpha| limit [rad] (0 = none).");
}

}  // namespace mslv_py
