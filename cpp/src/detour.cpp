#include "vofleet/detour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vofleet/error.hpp"

namespace vofleet {

namespace {
constexpr double half_pi = 1.57079632679489661923;

double segment_obstacle_distance(const StaticObstacle& o, const Vec2& a, const Vec2& b) {
  if (o.kind == StaticObstacle::Kind::circle) {
    return std::max(0.0, point_segment_distance(o.circle.center, a, b) - o.circle.radius_m);
  }
  return segment_polygon_distance(o.polygon, a, b);
}

/// Angle (rad, relative to `reference`) of the tangent from the origin to a disc of radius r
/// centred at `q`, on the side `side` (+1 left, -1 right); also its length.
double tangent_angle(const Vec2& q, double r, double reference, int side, double& length) {
  const double d = q.norm();
  const double spread = d > r ? std::asin(r / d) : half_pi;
  length = d > r ? std::sqrt(d * d - r * r) : 0.0;
  return wrap_angle(std::atan2(q.y(), q.x()) - reference) + side * spread;
}
}  // namespace

void DetourParams::validate(const std::string& prefix) const {
  require_non_negative(join_field(prefix, "extra_clearance_m"), extra_clearance_m);
  require_positive(join_field(prefix, "min_distance_m"), min_distance_m);
}

Vec2 detour_target(const Vec2& position, const Vec2& target,
                   const std::vector<StaticObstacle>& statics, double clearance_m,
                   const DetourParams& params, DetourState& state) {
  if (!params.enabled || !is_finite(position) || !is_finite(target)) return target;
  const Vec2 to_target = target - position;
  const double target_dist = to_target.norm();
  if (target_dist < 1e-9) return target;
  // The nearest obstacle that blocks the straight line to near the target (the last stretch,
  // as long as the detour clearance, is left to the planner: a target beside an obstacle must
  // not make the robot circle it) and does not hold the target itself.
  const double r = clearance_m + params.extra_clearance_m;
  if (target_dist <= r) return target;
  const Vec2 stop_short = target - to_target * (r / target_dist);
  int blocking = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < statics.size(); ++i) {
    const StaticObstacle& o = statics[i];
    if (segment_obstacle_distance(o, position, stop_short) >= clearance_m) continue;
    if (point_obstacle_distance(o, target) <= 0.0) continue;
    const double d = point_obstacle_distance(o, position);
    if (d < nearest) {
      nearest = d;
      blocking = static_cast<int>(i);
    }
  }
  if (blocking < 0) {
    state = DetourState{};
    return target;
  }
  const StaticObstacle& o = statics[static_cast<std::size_t>(blocking)];
  const double reference = std::atan2(to_target.y(), to_target.x());
  // The widest tangent on each side over the obstacle's vertices (or its circle).
  double left = -std::numeric_limits<double>::infinity(), right = -left;
  double left_len = 0.0, right_len = 0.0;
  auto consider = [&](const Vec2& centre, double radius) {
    double len = 0.0;
    const double a_left = tangent_angle(centre - position, radius, reference, +1, len);
    if (a_left > left) { left = a_left; left_len = len; }
    const double a_right = tangent_angle(centre - position, radius, reference, -1, len);
    if (a_right < right) { right = a_right; right_len = len; }
  };
  if (o.kind == StaticObstacle::Kind::circle) {
    consider(o.circle.center, o.circle.radius_m + r);
  } else {
    for (const Vec2& v : o.polygon.vertices) consider(v, r);
  }
  left = std::min(left, 2.0 * half_pi);
  right = std::max(right, -2.0 * half_pi);
  int side = std::abs(left) <= std::abs(right) ? +1 : -1;
  if (state.obstacle == blocking && state.side != 0) side = state.side;
  state = DetourState{blocking, side};
  const double angle = reference + (side > 0 ? left : right);
  const double length = std::max(side > 0 ? left_len : right_len, params.min_distance_m);
  return position + length * Vec2(std::cos(angle), std::sin(angle));
}

}  // namespace vofleet
