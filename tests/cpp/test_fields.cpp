// The field tables (fields.hpp): the values a table appends (the planners' shared-grid key) and
// the checks it derives.
#include <gtest/gtest.h>

#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "vofleet/controller.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/error.hpp"
#include "vofleet/fields.hpp"
#include "vofleet/vo_params.hpp"

namespace {

using vofleet::append_field_values;
using vofleet::for_each_field;

template <class S>
std::vector<double> values_of(const S& s) {
  std::vector<double> out;
  append_field_values(s, out);
  return out;
}

// A value of the field's type other than `old` (a bool flipped, an enumerator moved on, a number
// changed).
template <class T>
T other_than(T old) {
  if constexpr (std::is_same_v<T, bool>) {
    return !old;
  } else if constexpr (std::is_enum_v<T>) {
    return static_cast<T>(static_cast<std::underlying_type_t<T>>(old) + 1);
  } else if constexpr (std::is_integral_v<T>) {
    return old + 1;
  } else {
    return old == 0.0 || old == std::numeric_limits<T>::infinity() ? 0.25 : old * 0.5;
  }
}

// Every field of S shows in its appended values: changing any one changes them, and only at its
// own place, so that a cache keyed on them (VoPlanner's shared grid) tells every setting apart.
template <class S>
void expect_every_field_in_the_key() {
  const S base{};
  const std::vector<double> key = values_of(base);
  std::size_t index = 0;
  for_each_field<S>([&](const auto& f) {
    S changed = base;
    changed.*(f.member) = other_than(base.*(f.member));
    const std::vector<double> other = values_of(changed);
    ASSERT_EQ(other.size(), key.size()) << f.name;
    for (std::size_t k = 0; k < key.size(); ++k) {
      if (k == index) {
        EXPECT_NE(other[k], key[k]) << f.name;
      } else {
        EXPECT_EQ(other[k], key[k]) << f.name << " changed the value of field " << k;
      }
    }
    ++index;
  });
  EXPECT_EQ(index, key.size());
}

TEST(FieldTables, EveryFieldOfThePlannerAndTheDriveIsInTheGridKey) {
  expect_every_field_in_the_key<vofleet::VoParams>();
  expect_every_field_in_the_key<vofleet::DiffDriveParams>();
  expect_every_field_in_the_key<vofleet::ControllerConfig>();
}

TEST(FieldTables, ChecksNameTheFirstFieldOutOfRangeInDeclarationOrder) {
  vofleet::VoParams p;
  p.weight_slot = -1.0;
  p.horizon_s = 0.0;  // declared before weight_slot
  try {
    vofleet::check_fields(p, "robots[3].vo");
    ADD_FAILURE() << "no ConfigError";
  } catch (const vofleet::ConfigError& e) {
    EXPECT_EQ(e.field(), "robots[3].vo.horizon_s");
    EXPECT_EQ(std::string(e.what()), "robots[3].vo.horizon_s: must be > 0, got 0");
  }
}

TEST(FieldTables, AControllerConfigChecksItsOwnFieldsAfterTheRobotsParameters) {
  vofleet::ControllerConfig c;
  c.max_polygon_vertices = 2;
  EXPECT_THROW(
      {
        try {
          c.validate("c");
        } catch (const vofleet::ConfigError& e) {
          EXPECT_EQ(std::string(e.what()), "c.max_polygon_vertices: must be >= 3, got 2");
          throw;
        }
      },
      vofleet::ConfigError);
  c.max_polygon_vertices = 3;
  c.speed_spread = 0.6;
  c.radius_m = -1.0;
  try {
    c.validate("c");
    ADD_FAILURE() << "no ConfigError";
  } catch (const vofleet::ConfigError& e) {
    EXPECT_EQ(e.field(), "c.radius_m");
  }
}

}  // namespace
