// The VO planner's parameters: their check beyond the field table's (vo_params.hpp).
#include "vofleet/vo_params.hpp"

#include "vofleet/error.hpp"

namespace vofleet {

const char* to_string(Reciprocity reciprocity) {
  switch (reciprocity) {
    case Reciprocity::vo: return "vo";
    case Reciprocity::rvo: return "rvo";
    case Reciprocity::hrvo: return "hrvo";
  }
  return "unknown";
}

void VoParams::validate(const std::string& prefix) const {
  check_fields(*this, prefix);
  if (static_cast<long long>(linear_samples) * angular_samples > 1000000) {
    throw ConfigError(join_field(prefix, "linear_samples"), "times angular_samples must be <= 1000000",
                      static_cast<double>(linear_samples) * angular_samples);
  }
  if (slot_lookahead_s > horizon_s) {
    throw ConfigError(join_field(prefix, "slot_lookahead_s"), "must be <= horizon_s", slot_lookahead_s);
  }
  if (reciprocity != Reciprocity::vo && reciprocity != Reciprocity::rvo && reciprocity != Reciprocity::hrvo) {
    throw ConfigError(join_field(prefix, "reciprocity"), "must be vo, rvo or hrvo",
                      static_cast<double>(static_cast<int>(reciprocity)));
  }
}

}  // namespace vofleet
