#include "bind_fields.hpp"

namespace vofleet_py {

std::string range_text(vofleet::Check check, double max) {
  using vofleet::Check;
  std::string out;
  switch (check) {
    case Check::none: break;
    case Check::finite: out = "finite"; break;
    case Check::positive: out = "> 0"; break;
    case Check::non_negative: out = ">= 0"; break;
    case Check::non_positive: out = "<= 0"; break;
    case Check::positive_or_inf: out = "> 0, inf = no limit"; break;
    case Check::at_least_1: out = ">= 1"; break;
    case Check::at_least_2: out = ">= 2"; break;
    case Check::at_least_3: out = ">= 3"; break;
    case Check::unit_interval: out = "in [0, 1]"; break;
  }
  if (std::isfinite(max)) {
    out += (out.empty() ? "<= " : ", <= ") + vofleet::format_number(max);
  }
  return out;
}

}  // namespace vofleet_py
