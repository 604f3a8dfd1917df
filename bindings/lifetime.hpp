#pragma once
// Python references into a Mission that can never dangle.
//
// Nested mission objects are handed to Python by reference (`m.vehicle.stages[0].isp_vac_s = x`
// edits the mission). A C++ reference into a std::vector element or a std::variant alternative
// dies when the vector reallocates or the variant switches, so every binding that changes the
// shape of a mission goes through this file, which keeps the Python objects to Python's own
// semantics:
//  - an object that leaves the mission (a list element deleted or replaced, a member or a model
//    variant assigned a new value) is *detached*: the Python object is re-pointed at a copy of its
//    old value that it owns, as a Python object removed from a list lives on;
//  - an object that stays in the mission but moves (the vector reallocated on append, elements
//    shifted by insert or delete) is *relocated*: the Python object is re-pointed at its new address.
// `expose()` lists, in a fixed order, every object of a bound class inside a value that Python can
// hold; the pybind11 instance registry finds the Python objects at those addresses. Tables
// (Table1D, Table2D) are returned by value, so they are never referenced.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <variant>
#include <vector>

#include <pybind11/typing.h>

#include "bindings.hpp"

namespace mslv_py {

/// One object of a bound class inside a mission value: its address and C++ type.
struct ExposedObject {
  void* ptr;
  const std::type_info* type;
};
using Exposed = std::vector<ExposedObject>;

// Classes with bound objects inside them (declared first so that the templates below find them).
void expose(mslv::ExponentialAtmosphereConfig& v, Exposed& out);
void expose(mslv::AerodynamicsConfig& v, Exposed& out);
void expose(mslv::StageConfig& v, Exposed& out);
void expose(mslv::VehicleConfig& v, Exposed& out);
void expose(mslv::PhaseConfig& v, Exposed& out);
void expose(mslv::JettisonEventConfig& v, Exposed& out);
void expose(mslv::FlightPlan& v, Exposed& out);
void expose(mslv::Mission& v, Exposed& out);

template <class T>
void expose_self(T& v, Exposed& out) {
  out.push_back({static_cast<void*>(&v), &typeid(T)});
}

// Leaf classes: nothing bound inside them.
template <class T>
void expose(T& v, Exposed& out) {
  expose_self(v, out);
}
template <class... A>
void expose(std::variant<A...>& v, Exposed& out) {
  std::visit([&](auto& alt) { expose(alt, out); }, v);
}
template <class T>
void expose(std::vector<T>& v, Exposed& out) {
  expose_self(v, out);
  for (auto& e : v) expose(e, out);
}
template <class T>
Exposed exposed_objects(T& v) {
  Exposed out;
  expose(v, out);
  return out;
}

/// Python objects found at exposed addresses, taken out of pybind11's registry until `place`.
class HeldReferences {
 public:
  HeldReferences() = default;
  HeldReferences(const HeldReferences&) = delete;
  HeldReferences& operator=(const HeldReferences&) = delete;
  HeldReferences(HeldReferences&&) = default;
  ~HeldReferences();
  /// Takes every Python object referring to one of `objects`, remembering which.
  void take(const Exposed& objects);
  bool empty() const { return held_.empty(); }
  /// Re-points each taken object at the same entry of `objects` (the same value's exposure, so
  /// the same shape as at take) and registers it there; `keep_alive` (if set) is made to
  /// outlive each of them.
  void place(const Exposed& objects, py::handle keep_alive = py::handle());

 private:
  struct Held {
    py::detail::instance* inst;
    const py::detail::type_info* tinfo;
    std::size_t index;
    void* old_ptr;
  };
  std::vector<Held> held_;
};

/// Detaches every Python object inside `value` (which is about to be overwritten or destroyed):
/// each is re-pointed into one copy of `value` that they keep alive together.
template <class T>
void detach(T& value) {
  HeldReferences held;
  held.take(exposed_objects(value));
  if (held.empty()) return;  // nothing refers into it: no copy
  auto* copy = new T(value);
  py::capsule owner(copy, [](void* p) { delete static_cast<T*>(p); });
  held.place(exposed_objects(*copy), owner);
}

/// Runs `change` on `v` (an insert, erase or reallocation) keeping each element's Python objects on
/// that element: `new_index(i)` is where old element i is afterwards. Elements that leave must
/// have been detached before.
template <class T, class Change, class NewIndex>
void relocate_elements(std::vector<T>& v, Change&& change, NewIndex&& new_index) {
  std::vector<HeldReferences> held(v.size());
  bool any = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    held[i].take(exposed_objects(v[i]));
    any = any || !held[i].empty();
  }
  change();
  if (!any) return;
  for (std::size_t i = 0; i < held.size(); ++i)
    if (!held[i].empty()) held[i].place(exposed_objects(v.at(new_index(i))));
}

/// Python object referring to `v` inside `parent` (kept alive by it).
template <class T>
py::object reference_into(T& v, py::handle parent) {
  return py::cast(&v, py::return_value_policy::reference_internal, parent);
}

/// `target = v`, detaching the Python objects inside the old value first (`v` may itself be one
/// of them: it is copied before).
template <class M>
void assign_detaching(M& target, const M& v) {
  M value = v;
  detach(target);
  target = std::move(value);
}

/// Read/write property over a member of a bound class type reached by `access(C&) -> M&`: the
/// getter returns a reference (edits stick), the setter detaches the old value's Python objects
/// before assigning.
template <class C, class Access>
void def_member_at(py::class_<C>& cls, const char* name, Access access, const char* doc) {
  using M = std::remove_reference_t<decltype(access(std::declval<C&>()))>;
  cls.def_property(
      name, [access](C& c) -> M& { return access(c); },  // def_property returns it reference_internal
      [access](C& c, const M& v) { assign_detaching(access(c), v); }, doc);
}

/// def_member_at for a data member.
template <class C, class M>
void def_member(py::class_<C>& cls, const char* name, M C::*member, const char* doc) {
  def_member_at(cls, name, [member](C& c) -> M& { return c.*member; }, doc);
}

/// Read/write property over a member returned by value (tables: Python never edits them in place).
template <class C, class M>
void def_value(py::class_<C>& cls, const char* name, M C::*member, const char* doc) {
  cls.def_property(
      name, [member](const C& c) { return M(c.*member); }, [member](C& c, const M& v) { c.*member = v; }, doc);
}

/// Read/write property over a std::variant member: the getter returns the held alternative by
/// reference, the setter (any alternative) detaches the old one first.
template <class C, class V>
void def_variant(py::class_<C>& cls, const char* name, V C::*member, const char* doc) {
  cls.def_property(
      name,
      [member](py::object self) -> py::object {
        return std::visit([&](auto& alt) { return reference_into(alt, self); }, self.cast<C&>().*member);
      },
      [member](C& c, const V& v) { assign_detaching(c.*member, v); }, doc);
}

/// Python index `i` (negative from the end) into a list of `size`; IndexError when outside.
std::size_t list_index(std::ptrdiff_t i, std::size_t size, bool for_insert = false);

/// A Python list-like class over std::vector<T> whose elements are references into the vector
/// (edits stick) and stay valid through every change of the list (see the top of this file).
/// A Python list converts to it implicitly (a copy of its elements).
template <class T>
void bind_list(py::module_& m, const char* name, const char* doc) {
  using List = std::vector<T>;
  py::class_<List> cls(m, name, doc);
  cls.def(py::init<>())
      .def(py::init([](const py::iterable& items) {
             List v;
             for (py::handle h : items) v.push_back(h.cast<T>());
             return v;
           }),
           py::arg("items"), "A list of copies of `items`.")
      .def("__len__", [](const List& v) { return v.size(); })
      .def("__bool__", [](const List& v) { return !v.empty(); })
      .def(
          "__getitem__",
          [](List& v, std::ptrdiff_t i) -> T& { return v[list_index(i, v.size())]; },
          py::return_value_policy::reference_internal, py::arg("index"), "The element by reference: edits stick.")
      .def(
          "__getitem__",
          [](const List& v, const py::slice& slice) {
            std::size_t start = 0, stop = 0, step = 0, n = 0;
            if (!slice.compute(v.size(), &start, &stop, &step, &n)) throw py::error_already_set();
            List out;
            for (std::size_t k = 0; k < n; ++k, start += step) out.push_back(v[start]);
            return out;
          },
          py::arg("slice"), "Copies of the elements in `slice`.")
      .def(
          "__setitem__",
          [](List& v, std::ptrdiff_t i, const T& x) { assign_detaching(v[list_index(i, v.size())], x); },
          py::arg("index"), py::arg("value"))
      .def(
          "__delitem__",
          [](List& v, std::ptrdiff_t i) {
            const std::size_t k = list_index(i, v.size());
            detach(v[k]);
            relocate_elements(v, [&] { v.erase(v.begin() + static_cast<std::ptrdiff_t>(k)); },
                              [k](std::size_t j) { return j < k ? j : j - 1; });
          },
          py::arg("index"))
      .def(
          "pop",
          [](List& v, std::ptrdiff_t i) {
            const std::size_t k = list_index(i, v.size());
            T value = v[k];
            detach(v[k]);
            relocate_elements(v, [&] { v.erase(v.begin() + static_cast<std::ptrdiff_t>(k)); },
                              [k](std::size_t j) { return j < k ? j : j - 1; });
            return value;
          },
          py::arg("index") = -1, "Removes the element at `index` and returns it (a copy, no longer in the list).")
      .def(
          "insert",
          [](List& v, std::ptrdiff_t i, const T& x) {
            const std::size_t k = list_index(i, v.size(), true);
            T value = x;
            relocate_elements(v, [&] { v.insert(v.begin() + static_cast<std::ptrdiff_t>(k), std::move(value)); },
                              [k](std::size_t j) { return j < k ? j : j + 1; });
          },
          py::arg("index"), py::arg("value"), "Inserts a copy of `value` before `index`.")
      .def(
          "append",
          [](List& v, const T& x) {
            T value = x;
            relocate_elements(v, [&] { v.push_back(std::move(value)); }, [](std::size_t j) { return j; });
          },
          py::arg("value"), "Appends a copy of `value`.")
      .def(
          "extend",
          [](List& v, const py::iterable& items) {
            List more;
            for (py::handle h : items) more.push_back(h.cast<T>());
            relocate_elements(v, [&] { v.insert(v.end(), more.begin(), more.end()); },
                              [](std::size_t j) { return j; });
          },
          py::arg("items"), "Appends copies of `items`.")
      .def(
          "clear",
          [](List& v) {
            for (auto& e : v) detach(e);
            v.clear();
          },
          "Removes every element.")
      .def(
          "__iter__",
          [](py::object self) -> py::typing::Iterator<T> {
            List& v = self.cast<List&>();
            py::list items;
            for (auto& e : v) items.append(reference_into(e, self));
            return py::iter(items);
          },
          "Iterates over the elements by reference.")
      .def("__repr__", [name](py::object self) {
        py::list items;
        for (py::handle e : self) items.append(e);
        return std::string(name) + "(" + std::string(py::repr(items)) + ")";
      });
  py::implicitly_convertible<py::list, List>();
}

}  // namespace mslv_py
