// Python references into a Mission that can never dangle (see lifetime.hpp).
#include "lifetime.hpp"

namespace mslv_py {

void expose(mslv::ExponentialAtmosphereConfig& v, Exposed& out) {
  expose_self(v, out);
  expose(v.layers, out);
}
void expose(mslv::AerodynamicsConfig& v, Exposed& out) {
  expose_self(v, out);
  expose(v.drag, out);
}
void expose(mslv::StageConfig& v, Exposed& out) {
  expose_self(v, out);
  expose(v.aerodynamics, out);
}
void expose(mslv::VehicleConfig& v, Exposed& out) {
  expose_self(v, out);
  expose(v.stages, out);
  expose(v.jettison_items, out);
}
void expose(mslv::PhaseConfig& v, Exposed& out) {
  expose_self(v, out);
  expose(v.steering, out);
  expose(v.end, out);
}
void expose(mslv::JettisonEventConfig& v, Exposed& out) {
  expose_self(v, out);
  expose_self(v.when, out);
}
void expose(mslv::FlightPlan& v, Exposed& out) {
  expose_self(v, out);
  expose(v.phases, out);
  expose(v.jettison_events, out);
}
void expose(mslv::Mission& v, Exposed& out) {
  expose_self(v, out);
  expose_self(v.earth, out);
  expose_self(v.launch, out);
  expose(v.atmosphere, out);
  expose(v.gravity, out);
  expose(v.vehicle, out);
  expose(v.flight, out);
  expose_self(v.integrator, out);
  expose_self(v.output, out);
}

std::size_t list_index(std::ptrdiff_t i, std::size_t size, bool for_insert) {
  const auto n = static_cast<std::ptrdiff_t>(size);
  if (for_insert) {  // Python's list.insert clamps
    if (i < 0) i = std::max<std::ptrdiff_t>(0, i + n);
    return static_cast<std::size_t>(std::min(i, n));
  }
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw py::index_error("list index out of range");
  return static_cast<std::size_t>(i);
}

HeldReferences::~HeldReferences() {
  // An exception between take and place: put the objects back where they were.
  for (const Held& h : held_) py::detail::register_instance(h.inst, h.old_ptr, h.tinfo);
}

void HeldReferences::take(const Exposed& objects) {
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const py::detail::type_info* tinfo = py::detail::get_type_info(*objects[k].type);
    if (tinfo == nullptr) continue;  // not a bound class: Python never holds one
    for (;;) {
      py::handle h = py::detail::get_object_handle(objects[k].ptr, tinfo);
      if (!h) break;
      auto* inst = reinterpret_cast<py::detail::instance*>(h.ptr());
      held_.push_back({inst, tinfo, k, objects[k].ptr});  // first: if it throws, nothing was taken
      py::detail::deregister_instance(inst, objects[k].ptr, tinfo);
    }
  }
}

void HeldReferences::place(const Exposed& objects, py::handle keep_alive) {
  // The keep-alive links first (they may allocate, and throw): until all are made, every object
  // still points where it did and the destructor puts it back there.
  if (keep_alive)
    for (const Held& h : held_) py::detail::keep_alive_impl(py::handle(reinterpret_cast<PyObject*>(h.inst)), keep_alive);
  std::vector<Held> held;
  held.swap(held_);
  for (const Held& h : held) {  // no allocation beyond the registry's own node
    void* ptr = objects.at(h.index).ptr;
    h.inst->get_value_and_holder(h.tinfo).value_ptr() = ptr;
    py::detail::register_instance(h.inst, ptr, h.tinfo);
  }
}

}  // namespace mslv_py
