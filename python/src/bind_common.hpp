// Shared pieces of the vofleet._core binding: one init function per area, the converters
// between lists of points and (N, 2) numpy arrays, and the template helper that gives every
// plain struct its __repr__ and pickle support from one list of field names.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "vofleet/types.hpp"

namespace vofleet {
struct CollisionCounts;
}  // namespace vofleet

namespace vofleet_py {

namespace py = pybind11;

// One per area, called by module.cpp in this order: the later areas use the earlier types
// as default arguments, which pybind11 converts when the function is defined.
void init_kinematics(py::module_& m);
void init_geometry(py::module_& m);
void init_control(py::module_& m);
void init_planner(py::module_& m);
void init_formation(py::module_& m);
void init_controller(py::module_& m);
void init_human(py::module_& m);
void init_collisions(py::module_& m);
void init_world(py::module_& m);
void init_results(py::module_& m);
void init_simulation(py::module_& m);
void init_neighbours(py::module_& m);

/// {robot_robot, robot_human, robot_static, total} as plain ints: CollisionCounts.to_dict, and
/// the collisions of the metrics' dicts (sim/bind_collisions.cpp).
py::dict counts_to_dict(const vofleet::CollisionCounts& c);

// ---- points <-> (N, 2) arrays ----------------------------------------------------------

/// A fresh (N, 2) float64 array of the points. `writeable = false` marks it as a snapshot
/// of a configuration field, so that `cfg.path[0, 0] = 1` fails instead of changing a copy.
inline py::array_t<double> points_to_array(const std::vector<vofleet::Vec2>& points,
                                           bool writeable = true) {
  const auto n = static_cast<py::ssize_t>(points.size());
  py::array_t<double> out(std::vector<py::ssize_t>{n, 2});
  auto view = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    view(i, 0) = points[static_cast<std::size_t>(i)].x();
    view(i, 1) = points[static_cast<std::size_t>(i)].y();
  }
  if (!writeable) out.attr("flags").attr("writeable") = false;
  return out;
}

/// Any (N, 2) array-like (numpy array, list of pairs, empty sequence) as points. Wrong
/// shapes and non-numbers raise ValueError naming `field`; finiteness is left to validate().
inline std::vector<vofleet::Vec2> points_from_python(const py::handle& obj, const std::string& field) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Array arr;
  try {
    arr = py::cast<Array>(py::module_::import("numpy").attr("asarray")(obj, py::arg("dtype") = "float64"));
  } catch (py::error_already_set& e) {
    throw py::value_error(field + ": expected an (N, 2) array-like of points, " +
                          "could not convert: " + std::string(py::str(e.value())));
  }
  if (arr.size() == 0) return {};
  if (arr.ndim() != 2 || arr.shape(1) != 2) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < arr.ndim(); ++d) {
      shape += (d ? ", " : "") + std::to_string(arr.shape(d));
    }
    shape += arr.ndim() == 1 ? ",)" : ")";
    throw py::value_error(field + ": expected an (N, 2) array-like of points, got shape " + shape);
  }
  const auto view = arr.unchecked<2>();
  std::vector<vofleet::Vec2> points(static_cast<std::size_t>(view.shape(0)));
  for (py::ssize_t i = 0; i < view.shape(0); ++i) {
    points[static_cast<std::size_t>(i)] = vofleet::Vec2(view(i, 0), view(i, 1));
  }
  return points;
}

// ---- 1-D series <-> arrays -------------------------------------------------------------

template <class T>
py::array_t<T> vector_to_array(const std::vector<T>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  auto view = out.template mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < view.shape(0); ++i) view(i) = values[static_cast<std::size_t>(i)];
  return out;
}

template <class T>
std::vector<T> vector_from_python(const py::handle& obj, const std::string& field) {
  using Array = py::array_t<T, py::array::c_style | py::array::forcecast>;
  Array arr;
  try {
    arr = py::cast<Array>(obj);
  } catch (py::cast_error&) {
    throw py::value_error(field + ": expected a 1-D array-like of numbers");
  }
  if (arr.size() == 0) return {};
  if (arr.ndim() != 1) throw py::value_error(field + ": expected a 1-D array-like of numbers");
  const auto view = arr.template unchecked<1>();
  std::vector<T> values(static_cast<std::size_t>(view.shape(0)));
  for (py::ssize_t i = 0; i < view.shape(0); ++i) values[static_cast<std::size_t>(i)] = view(i);
  return values;
}

/// A read-write property over a std::vector<T> member, seen from Python as a 1-D array copy.
template <class C, class T>
void def_series(py::class_<C>& cls, const char* name, std::vector<T> C::*member, const char* doc) {
  const std::string field = cls.attr("__name__").template cast<std::string>() + "." + name;
  cls.def_property(
      name, [member](const C& c) { return vector_to_array(c.*member); },
      [member, field](C& c, const py::handle& values) {
        c.*member = vector_from_python<T>(values, field);
      },
      doc);
}

// ---- plain structs: __repr__ and pickle from their field names --------------------------

/// `Name(a=1.0, b=array([0., 0.]))`, reading each field through its Python attribute so
/// that nested structs, enums and arrays show as Python shows them.
inline std::string fields_repr(const py::handle& self, const char* type_name,
                               const std::vector<const char*>& fields) {
  std::string out = std::string(type_name) + "(";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ", ";
    out += fields[i];
    out += "=";
    out += std::string(py::repr(self.attr(fields[i])));
  }
  return out + ")";
}

/// Adds __repr__ listing `fields`, and pickling through a dict of those fields (a default
/// object is built and each field assigned, so the state survives fields being added).
/// `fields` must name every field, each a readable and writable attribute.
template <class T, class... Options>
void add_struct_protocols(py::class_<T, Options...>& cls, std::vector<const char*> fields,
                          bool picklable = true) {
  std::string name = cls.attr("__name__").template cast<std::string>();
  cls.def("__repr__", [name, fields](const py::object& self) {
    return fields_repr(self, name.c_str(), fields);
  });
  if (!picklable) return;
  cls.def(py::pickle(
      [fields](const py::object& self) {
        py::dict state;
        for (const char* f : fields) state[f] = self.attr(f);
        return state;
      },
      [fields](const py::dict& state) {
        T value{};
        // A non-owning Python view of `value`, so that each field goes through its setter
        // (and its checks) exactly as a user's assignment would.
        py::object view = py::cast(&value, py::return_value_policy::reference);
        for (auto item : state) py::setattr(view, item.first, item.second);
        return value;
      }));
}

}  // namespace vofleet_py
