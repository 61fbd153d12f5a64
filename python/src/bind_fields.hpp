// The binding of a parameter struct, derived from its field table (vofleet/fields.hpp): a
// constructor taking every field as a keyword with the struct's default, one attribute per
// field with its doc, unit and range as docstring, __repr__, pickling, and a static
// `fields()` that describes the table to Python (the scenario reader and docs/scenarios.md are
// built from it). A field added to the table appears in all of these.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "bind_common.hpp"
#include "vofleet/fields.hpp"

namespace vofleet_py {

/// The values a field of `check` and `max` takes, as its docstring says them: "> 0", ...
std::string range_text(vofleet::Check check, double max);

template <class F>
std::string field_doc(const F& f) {
  std::string out = f.doc;
  if (std::string(f.unit) != "-") out += " (" + std::string(f.unit) + ")";
  const std::string range = range_text(f.check, f.max);
  if (!range.empty()) out += "; " + range;
  return out;
}

template <class T>
constexpr const char* field_kind() {
  if constexpr (std::is_same_v<T, bool>) {
    return "bool";
  } else if constexpr (std::is_enum_v<T>) {
    return "choice";
  } else if constexpr (std::is_integral_v<T>) {
    return "int";
  } else {
    static_assert(std::is_floating_point_v<T>, "a field is a number, a bool or an enum");
    return "float";
  }
}

namespace detail {

template <class S, class Tuple, std::size_t... I, class... Options>
void def_keyword_init(py::class_<S, Options...>& cls, const Tuple& fields, std::index_sequence<I...>) {
  const S defaults{};
  cls.def(py::init([fields](typename std::tuple_element_t<I, Tuple>::Type... values) {
            S s{};
            ((s.*(std::get<I>(fields).member) = values), ...);
            return s;
          }),
          (py::arg(std::get<I>(fields).name) = defaults.*(std::get<I>(fields).member))...);
}

template <class S, class Tuple, class... PartArgs, std::size_t... I, class... Options, class PartTuple>
void def_parts_init(py::class_<S, Options...>& cls, const Tuple& fields, S (*build)(PartArgs...),
                    std::index_sequence<I...>, const PartTuple& part_args) {
  const S defaults{};
  std::apply(
      [&](const auto&... part_arg) {
        cls.def(py::init([fields, build](PartArgs... parts, typename std::tuple_element_t<I, Tuple>::Type... values) {
                  S s = build(std::forward<PartArgs>(parts)...);
                  ((s.*(std::get<I>(fields).member) = values), ...);
                  return s;
                }),
                py::kw_only(), part_arg...,
                (py::arg(std::get<I>(fields).name) = defaults.*(std::get<I>(fields).member))...);
      },
      part_args);
}

}  // namespace detail

/// The attributes of the fields of `cls`'s table (doc, unit and range as docstrings) and the
/// static `fields()` describing the table; returns the fields' names.
template <class S, class... Options>
std::vector<const char*> def_field_attributes(py::class_<S, Options...>& cls) {
  std::vector<const char*> names;
  vofleet::for_each_field<S>([&](const auto& f) {
    cls.def_readwrite(f.name, f.member, field_doc(f).c_str());
    names.push_back(f.name);
  });
  cls.def_static(
      "fields",
      []() {
        py::list out;
        vofleet::for_each_field<S>([&](const auto& f) {
          using T = typename std::decay_t<decltype(f)>::Type;
          py::dict d;
          d["name"] = f.name;
          d["kind"] = field_kind<T>();
          d["unit"] = f.unit;
          d["check"] = vofleet::to_string(f.check);
          d["max"] = f.max;
          d["file_limit"] = f.file_limit;
          d["doc"] = f.doc;
          if constexpr (std::is_enum_v<T>) {
            // The enum's Python class (py::type::of<T> takes class types only).
            d["choices"] = py::type::of(py::cast(T{}));
          } else {
            d["choices"] = py::none();
          }
          out.append(d);
        });
        return out;
      },
      "The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), "
      "in declaration order.");
  return names;
}

/// Everything of `cls` that its struct's field table gives (see the file's comment).
template <class S, class... Options>
void def_fields(py::class_<S, Options...>& cls) {
  constexpr auto fields = S::fields();
  detail::def_keyword_init(cls, fields, std::make_index_sequence<std::tuple_size_v<decltype(fields)>>{});
  add_struct_protocols(cls, def_field_attributes(cls));
}

/// The same for a struct that holds more than its field table: names, lists, poses, parameter
/// structs (its parts). `build` makes the struct from the parts, given first, as the keywords
/// `part_args` (a tuple of py::arg or py::arg_v, one per part, in build's order); the table's
/// fields follow as keywords with the struct's defaults; every argument is a keyword. The
/// parts' attributes are bound by the caller; `__repr__` and pickling cover parts and fields.
template <class S, class... Options, class... PartArgs, class... Args>
void def_fields_with_parts(py::class_<S, Options...>& cls, S (*build)(PartArgs...),
                           const std::tuple<Args...>& part_args) {
  static_assert(sizeof...(PartArgs) == sizeof...(Args), "one keyword per part");
  constexpr auto fields = S::fields();
  detail::def_parts_init(cls, fields, build, std::make_index_sequence<std::tuple_size_v<decltype(fields)>>{},
                         part_args);
  std::vector<const char*> names = std::apply([](const auto&... a) { return std::vector<const char*>{a.name...}; },
                                              part_args);
  for (const char* name : def_field_attributes(cls)) names.push_back(name);
  add_struct_protocols(cls, names);
}

}  // namespace vofleet_py
