// C++ exceptions -> the typed Python exceptions of mslv.errors (message kept intact).
#include <cstdio>
#include <exception>

#include "bindings.hpp"
#include "mslv/core/errors.hpp"

namespace mslv_py {

namespace {
void set_mslv_error(const char* cls_name, const std::string& message, const py::dict& kwargs) {
  py::object cls = py::module_::import("mslv.errors").attr(cls_name);
  py::object err = cls(message, **kwargs);
  PyErr_SetObject(cls.ptr(), err.ptr());
}
}  // namespace

void raise_mslv_error(const char* cls_name, const std::string& message, const py::dict& kwargs) {
  set_mslv_error(cls_name, message, kwargs);
  throw py::error_already_set();
}

void raise_callback_error(PyCallbackState& state) {
  py::object exc = state.error;
  state.error = py::none();
  if (!exc || exc.is_none()) {
    raise_mslv_error("SimulationError", "steering callback failed", py::dict(py::arg("time_s") = state.error_t_s));
  }
  if (PyErr_GivenExceptionMatches(exc.ptr(), PyExc_KeyboardInterrupt) ||
      PyErr_GivenExceptionMatches(exc.ptr(), PyExc_SystemExit)) {
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc.ptr())), exc.ptr());
    throw py::error_already_set();
  }
  const std::string type_name = py::str(py::type::handle_of(exc).attr("__name__"));
  const std::string text = py::str(exc);
  char t[64];
  std::snprintf(t, sizeof t, "%.6f", state.error_t_s);
  py::object cls = py::module_::import("mslv.errors").attr("SimulationError");
  py::object err = cls("steering callback raised " + type_name + (text.empty() ? "" : ": " + text) +
                           " (at t = " + t + " s)",
                       py::arg("time_s") = state.error_t_s);
  err.attr("__cause__") = exc;
  PyErr_SetObject(cls.ptr(), err.ptr());
  throw py::error_already_set();
}

void bind_errors(py::module_& /*m*/) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mslv::ConfigError& e) {
      set_mslv_error("ConfigError", e.what(),
                       py::dict(py::arg("file") = e.file(), py::arg("key") = e.key(), py::arg("line") = e.line(),
                                py::arg("detail") = e.detail()));
    } catch (const mslv::IntegrationError& e) {
      set_mslv_error("SimulationError", e.what(), py::dict(py::arg("time_s") = e.time_s()));
    } catch (const mslv::Error& e) {
      set_mslv_error("Error", e.what(), py::dict());
    } catch (const CallbackError& e) {
      // only reaches here if a binding forgot to translate it with its state
      set_mslv_error("SimulationError", e.what(), py::dict());
    }
  });
}

}  // namespace mslv_py
