// The one exception type of the core: a configuration value that is out of range.
// Per-step functions never throw; they return a status instead.
#pragma once

#include <stdexcept>
#include <string>

namespace vofleet {

/// Thrown by `validate()` and constructors when a configuration value is wrong.
/// The message names the field, what is expected and the value, for example
/// `robots[2].slot.distance_m: must be > 0, got -1.5`.
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(const std::string& field, const std::string& expectation, const std::string& got);
  ConfigError(const std::string& field, const std::string& expectation, double got);

  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

/// Validation helpers: each throws ConfigError naming `field` when the check fails.
void require_finite(const std::string& field, double value);
void require_positive(const std::string& field, double value);      ///< finite and > 0
void require_non_negative(const std::string& field, double value);  ///< finite and >= 0
/// > 0; +infinity allowed (meaning "no limit").
void require_positive_or_inf(const std::string& field, double value);
void require_at_least(const std::string& field, long long value, long long minimum);

/// A number as the messages write it: 12 significant digits, or nan, inf, -inf.
std::string format_number(double value);

/// `prefix` joined to `name` with a dot, or `name` alone when the prefix is empty.
std::string join_field(const std::string& prefix, const std::string& name);

}  // namespace vofleet
