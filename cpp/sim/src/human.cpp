#include "vofleet/sim/human.hpp"

#include <algorithm>
#include <cmath>

#include "vofleet/error.hpp"

namespace vofleet {

const char* to_string(HumanModel model) {
  switch (model) {
    case HumanModel::constant: return "constant";
    case HumanModel::waypoints: return "waypoints";
    case HumanModel::social_force: return "social_force";
  }
  return "unknown";
}

void SocialForceParams::validate(const std::string& prefix) const { check_fields(*this, prefix); }

void HumanConfig::validate(const std::string& prefix) const {
  check_fields(*this, prefix);
  require_finite(join_field(prefix, "start.x"), start.x());
  require_finite(join_field(prefix, "start.y"), start.y());
  require_finite(join_field(prefix, "velocity.x"), velocity.x());
  require_finite(join_field(prefix, "velocity.y"), velocity.y());
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const std::string field = join_field(prefix, "waypoints[" + std::to_string(i) + "]");
    require_finite(field + ".x", waypoints[i].x());
    require_finite(field + ".y", waypoints[i].y());
  }
  switch (model) {
    case HumanModel::constant:
      if (!waypoints.empty()) {
        throw ConfigError(join_field(prefix, "model"), "must be waypoints or social_force to walk waypoints",
                          "constant with " + std::to_string(waypoints.size()) + " waypoints");
      }
      break;
    case HumanModel::waypoints:
      if (waypoints.empty()) {
        throw ConfigError(join_field(prefix, "waypoints"), "must not be empty for model waypoints", "none");
      }
      break;
    case HumanModel::social_force: {
      social.validate(join_field(prefix, "social"));
      const double desired = waypoints.empty() ? velocity.norm() : speed_mps;
      if (desired > social.max_speed_mps) {
        throw ConfigError(join_field(prefix, "social.max_speed_mps"),
                          "must be >= the desired speed " + std::to_string(desired) + " m/s",
                          social.max_speed_mps);
      }
      break;
    }
  }
}

Human::Human(HumanConfig config) : config_(std::move(config)), position_(config_.start) {
  config_.validate();
  if (config_.model == HumanModel::social_force) {
    velocity_ = Vec2::Zero();  // it starts standing and accelerates with the driving force
  } else {
    aim();
  }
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

void Human::step(double dt_s) { step(dt_s, HumanSurroundings{}); }

void Human::step(double dt_s, const HumanSurroundings& around) {
  if (config_.model == HumanModel::social_force) {
    step_social(dt_s, around);
    return;
  }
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

Vec2 Human::desired_velocity() const {
  if (config_.model != HumanModel::social_force) return velocity_;
  if (config_.waypoints.empty()) return config_.velocity;
  const Vec2 to_next = config_.waypoints[next_] - position_;
  const double d = to_next.norm();
  if (d < 1e-12) return Vec2::Zero();
  const bool last = next_ + 1 == config_.waypoints.size() && !(config_.loop && config_.waypoints.size() > 1);
  // Arriving at the last waypoint: slow down to stand on it.
  const double speed = last ? std::min(config_.speed_mps, d / config_.social.relaxation_time_s) : config_.speed_mps;
  return to_next * (speed / d);
}

Vec2 Human::social_force(const HumanSurroundings& around) const {
  if (config_.model != HumanModel::social_force) return Vec2::Zero();
  const SocialForceParams& p = config_.social;
  const Vec2 desired = desired_velocity();
  Vec2 force = (desired - velocity_) / p.relaxation_time_s;
  // The field of view looks along the desired direction; a human with none (standing at its
  // goal) minds every side alike.
  const double desired_speed = desired.norm();
  const bool has_heading = desired_speed > 1e-9;
  const Vec2 heading = has_heading ? Vec2(desired / desired_speed) : Vec2(Vec2::Zero());
  // A disc of radius r at c, seen from here: A exp((r_ij - d_ij) / B) n_ij w(phi).
  auto disc_repulsion = [&](const Vec2& center, double radius_m, double strength, double range) {
    const Vec2 away = position_ - center;
    const double d = away.norm();
    const double r = config_.radius_m + radius_m;
    if (d < 1e-12 || d - r > p.interaction_range_m) return;  // coincident: no direction to push
    const Vec2 n = away / d;
    // cos phi: the angle between the heading and the direction to the other, which is -n.
    const double w = has_heading ? p.anisotropy + (1.0 - p.anisotropy) * (1.0 - heading.dot(n)) / 2.0 : 1.0;
    force += strength * std::exp((r - d) / range) * w * n;
  };
  for (std::size_t j = 0; j < around.human_count; ++j) {
    if (j == around.self) continue;
    disc_repulsion(around.humans[j].position, around.humans[j].radius_m, p.human_strength_mps2, p.human_range_m);
  }
  if (config_.notices_robots) {
    for (std::size_t k = 0; k < around.robot_count; ++k) {
      disc_repulsion(around.robots[k].position, around.robots[k].radius_m, p.robot_strength_mps2, p.robot_range_m);
    }
  }
  for (std::size_t o = 0; o < around.static_count; ++o) {
    const BoundaryPoint b = nearest_boundary_point(around.statics[o], position_);
    if (b.signed_distance_m - config_.radius_m > p.interaction_range_m) continue;
    force += p.obstacle_strength_mps2 * std::exp((config_.radius_m - b.signed_distance_m) / p.obstacle_range_m) * b.normal;
  }
  return force;
}

void Human::step_social(double dt_s, const HumanSurroundings& around) {
  const SocialForceParams& p = config_.social;
  // Semi-implicit Euler: the velocity from the force at t, then the position with the new
  // velocity; the clamp keeps a deep overlap (an exponential push) from launching anyone.
  Vec2 v = velocity_ + social_force(around) * dt_s;
  const double speed = v.norm();
  if (speed > p.max_speed_mps) v *= p.max_speed_mps / speed;
  if (!is_finite(v)) v = Vec2::Zero();
  velocity_ = v;
  position_ += velocity_ * dt_s;
  // Intermediate waypoints are passed within the tolerance; the last one (not looping) stays
  // the goal, which desired_velocity() slows down to.
  const std::size_t n = config_.waypoints.size();
  if (n == 0) return;
  const bool looping = config_.loop && n > 1;
  if ((next_ + 1 < n || looping) && (config_.waypoints[next_] - position_).norm() < p.waypoint_tolerance_m) {
    next_ = next_ + 1 < n ? next_ + 1 : 0;
  }
}

}  // namespace vofleet
