#include "vofleet/fields.hpp"

#include <cmath>
#include <sstream>

namespace vofleet {
namespace detail {

namespace {

std::string bound_text(double bound) {
  std::ostringstream out;
  out.precision(12);
  out << bound;
  return out.str();
}

}  // namespace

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
      require_finite(name, value);
      if (value < (check == Check::at_least_1 ? 1.0 : 2.0)) {
        throw ConfigError(name, check == Check::at_least_1 ? "must be >= 1" : "must be >= 2", value);
      }
      break;
  }
  if (value > max) throw ConfigError(name, "must be <= " + bound_text(max), value);
}

void check_whole_number(const std::string& name, Check check, double max, long long value) {
  switch (check) {
    case Check::none: return;
    case Check::at_least_1: require_at_least(name, value, 1); break;
    case Check::at_least_2: require_at_least(name, value, 2); break;
    case Check::positive: require_at_least(name, value, 1); break;
    case Check::non_negative: require_at_least(name, value, 0); break;
    default: break;
  }
  if (static_cast<double>(value) > max) {
    throw ConfigError(name, "must be <= " + bound_text(max), std::to_string(value));
  }
}

}  // namespace detail
}  // namespace vofleet
