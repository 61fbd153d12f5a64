#include "vofleet/error.hpp"

#include <cmath>
#include <sstream>

namespace vofleet {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

ConfigError::ConfigError(const std::string& field, const std::string& expectation,
                         const std::string& got)
    : std::invalid_argument(field + ": " + expectation + ", got " + got), field_(field) {}

ConfigError::ConfigError(const std::string& field, const std::string& expectation, double got)
    : ConfigError(field, expectation, format_number(got)) {}

void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value)) throw ConfigError(field, "must be a finite number", value);
}

void require_positive(const std::string& field, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) throw ConfigError(field, "must be > 0", value);
}

void require_non_negative(const std::string& field, double value) {
  if (!std::isfinite(value) || !(value >= 0.0)) throw ConfigError(field, "must be >= 0", value);
}

void require_positive_or_inf(const std::string& field, double value) {
  if (std::isnan(value) || !(value > 0.0)) {
    throw ConfigError(field, "must be > 0 (inf for no limit)", value);
  }
}

void require_at_least(const std::string& field, long long value, long long minimum) {
  if (value < minimum) {
    throw ConfigError(field, "must be >= " + std::to_string(minimum), std::to_string(value));
  }
}

std::string join_field(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

}  // namespace vofleet
