// One declaration per parameter: each parameter struct lists its fields once, next to the
// struct, in a table of Field entries (name, member, unit, constraint, one-line doc), returned
// by a static constexpr `fields()`. Everything else is derived from that table: the struct's
// validate() (check_fields), the binding's keywords, attributes, docstrings and pickling, the
// scenario reader's keys and their checks, docs/scenarios.md and the type stub.
//
//   struct PurePursuitParams {
//     double lookahead_m = 1.0;
//     static constexpr auto fields() {
//       return std::make_tuple(
//           field("lookahead_m", &PurePursuitParams::lookahead_m, "m", Check::positive,
//                 "Ld in eq (4): the target point is this far ahead on the path"));
//     }
//   };
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "vofleet/error.hpp"

namespace vofleet {

/// The largest radius, margin or robot dimension a scenario file may give (m): the `file_limit`
/// of those fields (python/vofleet/schema.py's RADIUS_MAX_M is this value).
inline constexpr double radius_file_limit_m = 100.0;

/// Which values a parameter takes (the lower end of its range; Field::max gives an upper one).
enum class Check {
  none,             ///< no constraint (a switch, an enumeration)
  finite,           ///< any finite number
  positive,         ///< finite and > 0
  non_negative,     ///< finite and >= 0
  non_positive,     ///< finite and <= 0
  positive_or_inf,  ///< > 0, +inf meaning "no limit"
  at_least_1,       ///< a whole number >= 1
  at_least_2,       ///< a whole number >= 2
  at_least_3,       ///< a whole number >= 3
  unit_interval,    ///< finite, in [0, 1]
};

/// The check's name as the scenario reader and the documentation spell it.
constexpr const char* to_string(Check check) {
  switch (check) {
    case Check::none: return "none";
    case Check::finite: return "finite";
    case Check::positive: return "positive";
    case Check::non_negative: return "non_negative";
    case Check::non_positive: return "non_positive";
    case Check::positive_or_inf: return "positive_or_inf";
    case Check::at_least_1: return "at_least_1";
    case Check::at_least_2: return "at_least_2";
    case Check::at_least_3: return "at_least_3";
    case Check::unit_interval: return "unit_interval";
  }
  return "none";
}

/// One parameter of struct S: a member of type T (double, a whole number, bool or an enum).
template <class S, class T>
struct Field {
  using Struct = S;
  using Type = T;
  const char* name;
  T S::*member;
  const char* unit;  ///< "m", "s", "m/s", "rad", "-" (no unit), ...
  Check check;
  const char* doc;   ///< one line, without the unit and the range (those are derived)
  /// The largest value validate() accepts (+inf: no upper bound beyond the check's).
  double max = std::numeric_limits<double>::infinity();
  /// The largest magnitude a scenario file may give (0: the plausible bound of its unit,
  /// python/vofleet/schema.py's UNIT_LIMITS). Checked by the file reader only: the core
  /// computes with any value validate() accepts.
  double file_limit = 0.0;

  constexpr Field with_max(double value) const {
    Field f = *this;
    f.max = value;
    return f;
  }
  constexpr Field with_file_limit(double value) const {
    Field f = *this;
    f.file_limit = value;
    return f;
  }
};

template <class S, class T>
constexpr Field<S, T> field(const char* name, T S::*member, const char* unit, Check check, const char* doc) {
  return Field<S, T>{name, member, unit, check, doc};
}

/// Calls fn(field) for every field of S, in declaration order.
template <class S, class Fn>
constexpr void for_each_field(Fn&& fn) {
  std::apply([&](const auto&... f) { (fn(f), ...); }, S::fields());
}

namespace detail {
void check_number(const std::string& name, Check check, double max, double value);
void check_whole_number(const std::string& name, Check check, double max, long long value);

template <class S, class F>
void check_field(const S& value, const std::string& prefix, const F& f) {
  using T = typename F::Type;
  if constexpr (std::is_floating_point_v<T>) {
    detail::check_number(join_field(prefix, f.name), f.check, f.max, value.*(f.member));
  } else if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    const T v = value.*(f.member);
    long long whole = 0;
    if constexpr (std::is_unsigned_v<T>) {
      // An unsigned value past the largest long long (a seed) is >= every lower bound.
      constexpr auto top = std::numeric_limits<long long>::max();
      whole = static_cast<unsigned long long>(v) > static_cast<unsigned long long>(top) ? top
                                                                                          : static_cast<long long>(v);
    } else {
      whole = static_cast<long long>(v);
    }
    detail::check_whole_number(join_field(prefix, f.name), f.check, f.max, whole);
  }
}
}  // namespace detail

/// Throws ConfigError naming `prefix.field` for the first field of `table` (a tuple of Field
/// of S or of a base of S) outside its range in `value`, in the table's order.
template <class S, class Table>
void check_field_table(const S& value, const std::string& prefix, const Table& table) {
  std::apply([&](const auto&... fs) { (detail::check_field(value, prefix, fs), ...); }, table);
}

/// Throws ConfigError naming `prefix.field` for the first field of `value` outside its range,
/// in declaration order (the checks a struct's validate() begins with).
template <class S>
void check_fields(const S& value, const std::string& prefix) {
  check_field_table(value, prefix, S::fields());
}

/// Appends every field of `value` to `out` as a number, in declaration order (a bool as 0 or 1,
/// an enumeration as its underlying value, a whole number past 2^53 rounded): a key that
/// changes with any field, for caches of what a struct's values determine.
template <class S>
void append_field_values(const S& value, std::vector<double>& out) {
  for_each_field<S>([&](const auto& f) {
    using T = typename std::decay_t<decltype(f)>::Type;
    if constexpr (std::is_enum_v<T>) {
      out.push_back(static_cast<double>(static_cast<std::underlying_type_t<T>>(value.*(f.member))));
    } else {
      out.push_back(static_cast<double>(value.*(f.member)));
    }
  });
}

}  // namespace vofleet
