// mslv._core: the compiled part of the mslv Python package. Thin bindings of the public C++
// API; the Pythonic layer (simulate, Result, dict missions, plots, CLI) is in python/mslv/.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "Compiled core of mslv (use the mslv package, not this module directly).";
  m.attr("__version__") = MSLV_VERSION;
  mslv_py::bind_errors(m);
  mslv_py::bind_mission(m);
  mslv_py::bind_guidance(m);
  mslv_py::bind_simulation(m);
  mslv_py::bind_io(m);
  mslv_py::bind_analysis(m);
}
