#pragma once
// Shared declarations of the pybind11 module mslv._core (one bind_<area>.cpp per area).
// Bindings include only public mslv headers (no SUNDIALS, no TOML parser).

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "mslv/guidance/external_steering.hpp"
#include "mslv/simulation/mission.hpp"
#include "mslv/simulation/simulation.hpp"

namespace py = pybind11;

// Lists inside a Mission are bound as opaque, list-like types so that `stages[0].isp_vac_s = x`
// edits the mission itself (a converted Python list would be a copy and the edit would be lost).
PYBIND11_MAKE_OPAQUE(std::vector<mslv::StageConfig>)
PYBIND11_MAKE_OPAQUE(std::vector<mslv::JettisonItemConfig>)
PYBIND11_MAKE_OPAQUE(std::vector<mslv::PhaseConfig>)
PYBIND11_MAKE_OPAQUE(std::vector<mslv::Trigger>)
PYBIND11_MAKE_OPAQUE(std::vector<mslv::JettisonEventConfig>)
PYBIND11_MAKE_OPAQUE(std::vector<mslv::ExponentialLayer>)

namespace mslv_py {

void bind_errors(py::module_& m);
void bind_mission(py::module_& m);
void bind_guidance(py::module_& m);
void bind_simulation(py::module_& m);
void bind_io(py::module_& m);
void bind_analysis(py::module_& m);

/// The Python steering function of one Simulation and the first exception it raised. The
/// Python objects are touched only with the GIL held; the C++ side copies only the shared_ptr.
struct PyCallbackState {
  py::object fn;
  py::object error;   ///< exception instance raised by fn (None if none)
  double error_t_s = 0.0;
  ~PyCallbackState() {
    if (!Py_IsInitialized()) {  // interpreter gone: leak rather than touch it
      fn.release();
      error.release();
      return;
    }
    py::gil_scoped_acquire gil;
    fn = py::object();
    error = py::object();
  }
};

/// Thrown through the C++ core when the Python steering function raised; the Python exception
/// itself stays in PyCallbackState (it must not travel while the GIL is released).
struct CallbackError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Wraps a Python callable as a SteeringCallback that acquires the GIL for each call.
mslv::SteeringCallback make_steering_callback(const std::shared_ptr<PyCallbackState>& state);

/// Raises the Python error for a failed callback: KeyboardInterrupt/SystemExit as they are,
/// anything else as mslv.SimulationError with the original as __cause__. Always throws.
[[noreturn]] void raise_callback_error(PyCallbackState& state);

/// Raises mslv.errors.<cls_name>(message, **kwargs) as the current Python error. Always throws.
[[noreturn]] void raise_mslv_error(const char* cls_name, const std::string& message, const py::dict& kwargs);

/// The Python-facing simulation: the C++ Simulation plus the Python steering function it calls.
/// After a failure (IntegrationError, callback exception) CVODE's state is undefined, so any
/// further stepping is refused.
struct PySimulation {
  std::shared_ptr<PyCallbackState> callback;  // declared first: outlives `sim`, whose callbacks share it
  std::unique_ptr<mslv::Simulation> sim;
  std::string failure;                        // non-empty once a run failed
};

/// Adds a read/write property `name` in degrees over a member stored in radians.
template <class T, class C>
void def_degrees(py::class_<C>& cls, const char* name, double T::*member, const char* doc) {
  cls.def_property(
      name, [member](const C& c) { return c.*member * 180.0 / mslv::kPi; },
      [member](C& c, double deg) { c.*member = deg * mslv::kPi / 180.0; }, doc);
}

/// `T(**kwargs)`: default-constructs, then sets each keyword as an attribute (properties do
/// the conversions); an unknown keyword is a TypeError naming the class.
template <class T, class... Extra>
void def_kwargs_init(py::class_<T, Extra...>& cls) {
  cls.def(py::init([](const py::kwargs& kwargs) {
            auto obj = std::make_unique<T>();
            if (kwargs.size() > 0) {
              py::object type = py::type::of<T>();
              py::object self = py::cast(obj.get(), py::return_value_policy::reference);
              for (auto item : kwargs) {
                const std::string key = py::str(item.first);
                if (!py::hasattr(type, key.c_str()) || key.rfind("_", 0) == 0)
                  throw py::type_error(std::string(py::str(type.attr("__name__"))) +
                                       "() got an unexpected keyword argument '" + key + "'");
                py::setattr(self, item.first, item.second);
              }
            }
            return obj;
          }),
          "Creates the object with its defaults, then sets each keyword argument as an attribute.");
}

}  // namespace mslv_py
