#include "vofleet/human.hpp"

#include "vofleet/error.hpp"

namespace vofleet {

void HumanConfig::validate(const std::string& prefix) const {
  require_positive(join_field(prefix, "radius_m"), radius_m);
  require_finite(join_field(prefix, "start.x"), start.x());
  require_finite(join_field(prefix, "start.y"), start.y());
  require_finite(join_field(prefix, "velocity.x"), velocity.x());
  require_finite(join_field(prefix, "velocity.y"), velocity.y());
  require_non_negative(join_field(prefix, "speed_mps"), speed_mps);
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const std::string field = join_field(prefix, "waypoints[" + std::to_string(i) + "]");
    require_finite(field + ".x", waypoints[i].x());
    require_finite(field + ".y", waypoints[i].y());
  }
}

Human::Human(HumanConfig config) : config_(std::move(config)), position_(config_.start) {
  config_.validate();
  aim();
}

void Human::aim() {
  if (config_.waypoints.empty()) {
    velocity_ = config_.velocity;
    return;
  }
  if (stopped_) {
    velocity_ = Vec2::Zero();
    return;
  }
  const Vec2 to_next = config_.waypoints[next_] - position_;
  const double d = to_next.norm();
  velocity_ = d > 1e-12 ? Vec2(to_next * (config_.speed_mps / d)) : Vec2(Vec2::Zero());
}

void Human::step(double dt_s) {
  if (config_.waypoints.empty()) {
    position_ += config_.velocity * dt_s;
    return;
  }
  double budget = config_.speed_mps * dt_s;  // distance to walk this step (m)
  const std::size_t n = config_.waypoints.size();
  // Bounded: a loop of coincident waypoints must not spin for ever.
  for (std::size_t hops = 0; !stopped_ && budget > 0.0 && hops <= 2 * n; ++hops) {
    const Vec2 to_next = config_.waypoints[next_] - position_;
    const double d = to_next.norm();
    if (d > budget) {
      position_ += to_next * (budget / d);
      break;
    }
    position_ = config_.waypoints[next_];
    budget -= d;
    if (next_ + 1 < n) {
      ++next_;
    } else if (config_.loop && n > 1) {
      next_ = 0;
    } else {
      stopped_ = true;
    }
  }
  aim();
}

}  // namespace vofleet
