#include "vofleet/fields.hpp"

#include <string>

#include "vofleet/error.hpp"

namespace vofleet {
namespace detail {

void check_number(const std::string& name, Check check, double max, double value) {
  switch (check) {
    case Check::none: return;
    case Check::finite: require_finite(name, value); break;
    case Check::positive: require_positive(name, value); break;
    case Check::non_negative: require_non_negative(name, value); break;
    case Check::non_positive:
      require_finite(name, value);
      if (value > 0.0) throw ConfigError(name, "must be <= 0", value);
      break;
    case Check::positive_or_inf: require_positive_or_inf(name, value); break;
    case Check::unit_interval:
      require_finite(name, value);
      if (!(value >= 0.0 && value <= 1.0)) throw ConfigError(name, "must be in [0, 1]", value);
      break;
    case Check::at_least_1:
    case Check::at_least_2:
    case Check::at_least_3: {
      const double least = check == Check::at_least_1 ? 1.0 : check == Check::at_least_2 ? 2.0 : 3.0;
      require_finite(name, value);
      if (value < least) throw ConfigError(name, "must be >= " + format_number(least), value);
      break;
    }
  }
  if (value > max) throw ConfigError(name, "must be <= " + format_number(max), value);
}

void check_whole_number(const std::string& name, Check check, double max, long long value) {
  switch (check) {
    case Check::none: return;
    case Check::at_least_1: require_at_least(name, value, 1); break;
    case Check::at_least_2: require_at_least(name, value, 2); break;
    case Check::at_least_3: require_at_least(name, value, 3); break;
    case Check::positive: require_at_least(name, value, 1); break;
    case Check::non_negative: require_at_least(name, value, 0); break;
    default: break;
  }
  if (static_cast<double>(value) > max) {
    throw ConfigError(name, "must be <= " + format_number(max), std::to_string(value));
  }
}

}  // namespace detail
}  // namespace vofleet
