#include "vofleet/detour.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "vofleet/error.hpp"

namespace vofleet {

namespace {
constexpr double half_pi = 1.57079632679489661923;

/// Angle (rad, relative to `reference`) of the tangent from the origin to a disc of radius r
/// centred at `q`, on the side `side` (+1 left, -1 right); also its length.
double tangent_angle(const Vec2& q, double r, double reference, int side, double& length) {
  const double d = q.norm();
  const double spread = d > r ? std::asin(r / d) : half_pi;
  length = d > r ? std::sqrt(d * d - r * r) : 0.0;
  return wrap_angle(std::atan2(q.y(), q.x()) - reference) + side * spread;
}
}  // namespace

void DetourParams::validate(const std::string& prefix) const { check_fields(*this, prefix); }

Vec2 detour_target(const Vec2& position, const Vec2& target,
                   const std::vector<StaticObstacle>& statics,
                   const std::vector<DetourDisc>& discs, double clearance_m,
                   const DetourParams& params, DetourState& state) {
  return detour_target(position, target, statics.data(), statics.size(), discs.data(), discs.size(),
                       clearance_m, params, state);
}

Vec2 detour_target(const Vec2& position, const Vec2& target, const StaticObstacle* statics,
                   std::size_t static_count, const DetourDisc* discs, std::size_t disc_count,
                   double clearance_m, const DetourParams& params, DetourState& state) {
  if (!params.enabled || !is_finite(position) || !is_finite(target)) return target;
  const Vec2 to_target = target - position;
  const double target_dist = to_target.norm();
  if (target_dist < 1e-9) return target;
  // The nearest obstacle that blocks the straight line to near the target (the last stretch,
  // as long as the detour clearance, is left to the planner: a target beside an obstacle must
  // not make the robot circle it).
  const double r = clearance_m + params.extra_clearance_m;
  if (target_dist <= r) return target;
  const Vec2 stop_short = target - to_target * (r / target_dist);
  int blocking = -1;
  bool blocking_disc = false;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < static_count; ++i) {
    const StaticObstacle& o = statics[i];
    const double along = segment_obstacle_distance(o, position, stop_short);
    if (along >= clearance_m) continue;
    // A robot already within the clearance (pressed to a wall) is not blocked by the wall it
    // drives along or away from, only by a way that leads closer to it than now: else every
    // way is blocked and the detour sends it along the wall to the wall's far corner.
    const double d = point_obstacle_distance(o, position);
    if (d < clearance_m && along >= d - 1e-9) continue;
    if (d < nearest) {
      nearest = d;
      blocking = static_cast<int>(i);
    }
  }
  const DetourDisc* disc = nullptr;
  for (std::size_t k = 0; k < disc_count; ++k) {
    const DetourDisc& dd = discs[k];
    // A look-ahead point inside a standing robot does not excuse it: it is in the way.
    if (point_segment_distance(dd.center, position, stop_short) - dd.radius_m >= clearance_m) continue;
    // Nor is a disc behind or beside the robot, however close: the way leads away from it. (Else
    // robots pressed together in a jam each see the others block every way, also the way out,
    // and each steers across the press.)
    if ((dd.center - position).dot(to_target) <= 0.0) continue;
    const double d = (position - dd.center).norm() - dd.radius_m;
    if (d < nearest) {
      nearest = d;
      disc = &dd;
    }
  }
  if (disc != nullptr) {
    blocking = disc->id;
    blocking_disc = true;
  }
  if (blocking < 0 && disc == nullptr) {
    // The side chosen for the last obstacle is kept (not reset), so that an obstacle that stops
    // blocking for a step, then blocks again, is passed on the same side.
    return target;
  }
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
  int members = 0;  // of the group of standing discs gone round
  if (disc != nullptr) {
    // Standing discs that leave no gap the robot fits through (their discs grown by the detour
    // clearance overlap) are gone round as one: the blocking disc and every one linked to it.
    // Small (the nearest max_neighbours), so the closure is a plain fixed point.
    std::uint32_t in_group = 0;
    const std::size_t count = std::min<std::size_t>(disc_count, 32);
    const auto self = static_cast<std::size_t>(disc - discs);
    if (self < count) in_group |= 1u << self;
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t a = 0; a < count; ++a) {
        if (in_group & (1u << a)) continue;
        for (std::size_t b = 0; b < count; ++b) {
          if (!(in_group & (1u << b))) continue;
          const double gap = (discs[a].center - discs[b].center).norm() - discs[a].radius_m - discs[b].radius_m;
          if (gap < 2.0 * r) {
            in_group |= 1u << a;
            grew = true;
            break;
          }
        }
      }
    }
    if (self >= count) {
      consider(disc->center, disc->radius_m + r);
      ++members;
    }
    for (std::size_t a = 0; a < count; ++a) {
      if (!(in_group & (1u << a))) continue;
      consider(discs[a].center, discs[a].radius_m + r);
      ++members;
    }
  } else {
    const StaticObstacle& o = statics[static_cast<std::size_t>(blocking)];
    if (o.kind == StaticObstacle::Kind::circle) {
      consider(o.circle.center, o.circle.radius_m + r);
    } else {
      for (const Vec2& v : o.polygon.vertices) consider(v, r);
    }
  }
  left = std::min(left, 2.0 * half_pi);
  right = std::max(right, -2.0 * half_pi);
  // The side that deviates less; within a few degrees, keep right (pass with the obstacle on
  // the left), so that two robots facing each other in mirror image choose consistent sides
  // rather than sides decided by rounding. Round a jam, always right (keep_right_round_groups).
  constexpr double tie_rad = 0.05;
  const bool roundabout = params.keep_right_round_groups && members >= 2;
  int side = !roundabout && std::abs(left) + tie_rad < std::abs(right) ? +1 : -1;
  if (state.obstacle == blocking && state.disc == blocking_disc && state.side != 0) side = state.side;
  state = DetourState{blocking, blocking_disc, side};
  const double angle = reference + (side > 0 ? left : right);
  const double length = std::max(side > 0 ? left_len : right_len, params.min_distance_m);
  return position + length * Vec2(std::cos(angle), std::sin(angle));
}

}  // namespace vofleet
