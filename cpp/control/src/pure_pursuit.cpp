#include "vofleet/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vofleet/error.hpp"

namespace vofleet {

namespace {
constexpr double half_pi = 1.57079632679489661923;
}

void PurePursuitParams::validate(const std::string& prefix) const { check_fields(*this, prefix); }

Twist steer_towards(const Pose2& pose, const Vec2& target, double time_constant_s,
                    const DiffDriveParams& drive, double speed_distance_m) {
  const Vec2 to_target = target - pose.position();
  const double d = to_target.norm();
  if (!(d > 1e-12)) return {};
  // eq (3), corrected: the bearing is atan2 and the robot's own heading is subtracted.
  const double alpha = wrap_angle(std::atan2(to_target.y(), to_target.x()) - pose.theta);
  if (std::abs(alpha) > half_pi) {
    // Behind the robot eq (4) would drive away from the target: turn towards it first.
    return clamp_to_limits({0.0, std::copysign(drive.w_max_radps, alpha)}, drive);
  }
  // eq (4): v = min(d / t, v_max), w = 2 v sin(alpha) / Ld with Ld the distance to the target.
  const double speed_d = speed_distance_m >= 0.0 ? speed_distance_m : d;
  const double v = std::min(speed_d / time_constant_s, drive.v_max_mps);
  const double w = 2.0 * v * std::sin(alpha) / d;
  return clamp_to_limits({v, w}, drive);
}

PurePursuit::PurePursuit(std::vector<Vec2> path, PurePursuitParams params)
    : path_(std::move(path)), params_(params) {
  params_.validate();
  if (path_.empty()) throw ConfigError("path", "needs at least one waypoint", "an empty path");
  for (std::size_t i = 0; i < path_.size(); ++i) {
    if (!is_finite(path_[i])) {
      throw ConfigError("path[" + std::to_string(i) + "]", "must be finite", "a non-finite point");
    }
  }
}

void PurePursuit::set_params(const PurePursuitParams& params) {
  params.validate();
  params_ = params;
}

void PurePursuit::reset() {
  segment_ = 0;
  returning_ = false;
  reached_ = false;
}

Vec2 PurePursuit::lookahead_point(const Vec2& position) {
  const std::size_t segments = path_.size() - 1;
  if (segments == 0) return path_.front();
  // Project the robot on the path, searching forwards from the current segment over a
  // window of two look-ahead distances, so that a path that doubles back is taken in order.
  double best_dist = std::numeric_limits<double>::infinity();
  std::size_t best_seg = segment_;
  double best_t = 0.0;
  double searched = 0.0;
  for (std::size_t j = segment_; j < segments; ++j) {
    const Vec2 a = path_[j], ab = path_[j + 1] - path_[j];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((position - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double dist = (a + t * ab - position).norm();
    if (dist < best_dist) {
      best_dist = dist;
      best_seg = j;
      best_t = t;
    }
    // The current segment and the next are always searched; beyond them, only as far as two
    // look-ahead distances past the current segment's end.
    if (j > segment_) searched += std::sqrt(len2);
    if (j > segment_ && searched > 2.0 * params_.lookahead_m + best_dist) break;
  }
  segment_ = best_seg;
  // Walk the look-ahead distance along the path from the projection.
  Vec2 point = path_[best_seg] + best_t * (path_[best_seg + 1] - path_[best_seg]);
  double remaining = params_.lookahead_m;
  for (std::size_t j = best_seg; j < segments; ++j) {
    const Vec2 end = path_[j + 1];
    const double left = (end - point).norm();
    if (left >= remaining) return point + (end - point) * (remaining / left);
    remaining -= left;
    point = end;
  }
  return path_.back();
}

PursuitCommand PurePursuit::update(const Pose2& pose, const DiffDriveParams& drive) {
  PursuitCommand out;
  const Vec2 position = pose.position();
  out.distance_to_goal_m = (path_.back() - position).norm();
  if (!is_finite(pose)) {
    out.target = path_.back();
    out.reached = reached_;
    return out;  // a stop
  }
  if (!reached_ && out.distance_to_goal_m <= params_.goal_tolerance_m &&
      segment_ + 2 >= path_.size()) {
    reached_ = true;
  }
  out.reached = reached_;
  if (reached_) {
    out.target = path_.back();
    // Station keeping: moved off the goal (avoiding those that pass), drive back until within
    // the tolerance again.
    const double keep = params_.station_keeping_m;
    returning_ = keep > 0.0 && out.distance_to_goal_m > (returning_ ? params_.goal_tolerance_m : keep);
    if (returning_) out.command = steer_towards(pose, out.target, params_.time_constant_s, drive);
    return out;
  }
  out.target = lookahead_point(position);
  out.command = steer_towards(pose, out.target, params_.time_constant_s, drive);
  return out;
}

}  // namespace vofleet
